"""UR5 motion plans for push candidates: approach, entry, push and retreat.

Frames: W is the robot base frame, S the shelf frame (``model.X_WS``). During the entry and
the push the fingertip frame F keeps the push orientation :data:`R_SF_PUSH` (tool axis
along +y_S, horizontal) at the candidate's height.

A plan has four segments, each starting and ending at rest:

1. **approach**: from the current configuration (e.g. the last view) to the pre-push
   configuration (fingertip at ``pre_push_S``, in front of the opening). This part is outside
   the shelf, so it is first tried as a joint-space cubic (no optimization), checked for
   clearance every ``check_step`` rad, then as the cubic to the 2π-equivalent pre-push
   configuration nearest the current one (joints have ±2π limits; one of the 33 default
   views needs it: its wrist would swing through the arm); only if both fail is it solved
   with ``KinematicTrajectoryOptimization`` and collision constraints.
2. **entry**: straight into the shelf along +y_S, from the pre-push pose to the push start.
3. **push**: straight from the start to the end.
4. **retreat**: the push and the entry retraced backwards, ``retreat_speedup`` times faster
   (the same path, so the joints stay within ``retreat_speedup · velocity_fraction`` of
   their limits), so that the arm leaves through the space it came in by (known free, or
   already pushed clear). Backing away from what it pushed drags nothing along, and the
   retreat was the longest segment (about 45 % of a plan's time at the original timing).

The in-shelf segments (entry, push) are each one ``KinematicTrajectoryOptimization`` (cubic
B-spline, ``num_control_points``) with joint position and velocity bounds, a duration cost
and a path-energy cost, fixed end configurations at rest, and, at ``num_path_samples``
interior normalized times, a ``MinimumDistanceLowerBoundConstraint`` (robot vs. shelf and
robot vs. itself; objects are not in the plant) and three ``PositionConstraint`` objects: the
fingertip and two gripper points ``orientation_lever`` behind and above it each stay within
``line_tolerance`` of a line parallel to the segment, which holds both the line and the
orientation. Two measured choices (1 cm pushes beside a box, 20 segments):

- KTO's path-*length* cost (an L2 norm per control-point difference) is not differentiable
  where the at-rest ends make differences vanish; SNOPT then stalled (10 of 20 solved,
  0.85 s median). The path-*energy* cost, the smooth bound ∫|ṙ(s)|² ds >= length², solved
  19 of 20 in 0.05 s.
- An ``OrientationConstraint`` with a small angle bound has a vanishing gradient at the
  exact orientation (the guess); the lever points keep the gradients informative (20 of 20,
  tail 0.1 s instead of 1.2 s).

Each optimization is warm-started with a B-spline fitted to a differential-IK path along
the line (Gauss–Newton steps on the fingertip pose from the start configuration).

Before any optimization the end configurations are solved by IK (pre-push, start, end) and
checked collision-free against the shelf: an unreachable pose or one only reachable in
collision drops the candidate with a reason. After optimization the in-shelf segments are
sampled densely and checked for clearance and for the fingertip's distance to the lines.
"""

import statistics
import time
from dataclasses import dataclass

import numpy as np
from pydrake.math import BsplineBasis, RigidTransform, RotationMatrix
from pydrake.multibody.inverse_kinematics import (
    MinimumDistanceLowerBoundConstraint,
    PositionConstraint,
)
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.planning import KinematicTrajectoryOptimization
from pydrake.solvers import IpoptSolver, SnoptSolver, Solve, SolverOptions
from pydrake.trajectories import BsplineTrajectory, CompositeTrajectory

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.push_sampler import (  # PushPlan: defined there, re-exported here.
    R_SF_PUSH,
    PushCandidate,
    PushPlan,
    PushSamplerConfig,
    box_scene_belief,
    sample_pushes,
)
from msdm_drake.planning.swept_volume import robot_geometry, swept_volume
from msdm_drake.scene.robot import Q_HOME, arm_position_indices, ik_seeds, solve_frame_ik
from msdm_drake.scene.shelf import ShelfPlacement
from msdm_drake.scene.views import KinematicModel, make_kinematic_model

#: Shortest segment duration, seconds (a zero-length joint motion still gets a valid spline).
_MIN_DURATION = 0.1
#: Gauss–Newton steps per waypoint of the differential-IK warm start.
_NEWTON_STEPS = 2
#: Segment names of a plan, in time order.
SEGMENTS = ("approach", "entry", "push", "retreat")


@dataclass
class PushMotionConfig:
    """Push motion planning parameters.

    Attributes:
        min_distance: clearance between robot and shelf (and between robot links) that IK
            and trajectory optimization enforce, metres.
        line_tolerance: largest distance of the fingertip from the entry / push line at the
            constrained times, metres.
        orientation_lever: the push orientation is held by keeping two gripper points this
            far behind and above the fingertip within ``line_tolerance`` of lines parallel
            to the push (tilt ≲ 2 · line_tolerance / orientation_lever rad), metres.
        max_line_deviation: a plan whose fingertip strays farther from the lines at any
            checked time is rejected, metres.
        num_control_points: B-spline control points of each optimized segment.
        num_path_samples: interior normalized times with line, orientation and collision
            constraints per optimized segment.
        approach_control_points: B-spline control points of an optimized approach.
        approach_path_samples: interior normalized times with collision constraints of an
            optimized approach (it may move far: fewer let it cut corners between them).
        velocity_fraction: share of the joint velocity limits the plan may use.
        entry_speed: largest mean fingertip speed entering the shelf, m/s.
        push_speed: largest mean fingertip speed along the push, m/s.
        retreat_speedup: the retreat runs the push and the entry backwards this many times
            faster, in [1, 1 / velocity_fraction].
        max_segment_duration: longest optimized segment, seconds.
        check_step: largest joint motion between clearance checks, rad.
        ik_seeds: IK seeds besides the neighbouring solution (perturbations of ``Q_HOME``).
        max_iterations: SNOPT major / IPOPT iteration limit of one optimization.
        optimality_tolerance: SNOPT's major optimality tolerance. The costs only shape the
            motion, so a loose tolerance (feasibility keeps SNOPT's default 1e-6) halves
            the solve time.
    """

    min_distance: float = 0.005
    line_tolerance: float = 0.002
    orientation_lever: float = 0.1
    max_line_deviation: float = 0.005
    num_control_points: int = 6
    num_path_samples: int = 5
    approach_control_points: int = 10
    approach_path_samples: int = 20
    velocity_fraction: float = 0.5
    entry_speed: float = 0.2
    push_speed: float = 0.1
    retreat_speedup: float = 2.0
    max_segment_duration: float = 10.0
    check_step: float = 0.01
    ik_seeds: int = 4
    max_iterations: int = 300
    optimality_tolerance: float = 1e-3


class PushPlanningError(Exception):
    """A push candidate has no motion plan; the message is the reason."""


def _shifted(spline: BsplineTrajectory, t0: float) -> BsplineTrajectory:
    """``spline`` moved in time to start at ``t0``."""
    knots = np.asarray(spline.basis().knots()) - spline.start_time() + t0
    return BsplineTrajectory(BsplineBasis(spline.basis().order(), knots),
                             spline.control_points())


def _reversed(spline: BsplineTrajectory, t0: float, speedup: float = 1.0) -> BsplineTrajectory:
    """``spline`` run backwards in time, ``speedup`` times faster, starting at ``t0``."""
    knots = np.asarray(spline.basis().knots())
    knots = t0 + (knots[-1] - knots)[::-1] / speedup
    return BsplineTrajectory(BsplineBasis(spline.basis().order(), knots),
                             spline.control_points()[::-1])


def _cubic(q_a: np.ndarray, q_b: np.ndarray, duration: float) -> BsplineTrajectory:
    """The joint-space cubic from ``q_a`` to ``q_b`` at rest at both ends (a Bézier curve)."""
    basis = BsplineBasis(4, [0.0] * 4 + [duration] * 4)
    return BsplineTrajectory(basis, [q_a[:, None], q_a[:, None], q_b[:, None], q_b[:, None]])


class PushPlanner:
    """Plans push candidates on a :class:`~msdm_drake.scene.views.KinematicModel`.

    The model's context is changed by planning; give each planner its own model when
    planning concurrently.
    """

    def __init__(self, model: KinematicModel, config: PushMotionConfig | None = None,
                 grid: VoxelGrid = VoxelGrid()):
        config = config or PushMotionConfig()
        if not 1.0 <= config.retreat_speedup <= 1.0 / config.velocity_fraction:
            raise MsdmError(f"push motion: retreat_speedup {config.retreat_speedup} not in "
                            f"[1, 1 / velocity_fraction = {1.0 / config.velocity_fraction:g}]")
        self.model, self.config, self.grid = model, config, grid
        plant = model.plant
        indices = arm_position_indices(plant, model.handles)
        self._lower = plant.GetPositionLowerLimits()[indices]
        self._upper = plant.GetPositionUpperLimits()[indices]
        self._velocity = config.velocity_fraction * plant.GetVelocityUpperLimits()[indices]
        self._indices = indices
        self._geometry = robot_geometry(model)
        fit = BsplineBasis(4, config.num_control_points)
        self._fit_parameters = np.linspace(0.0, 1.0, 2 * config.num_control_points)
        #: Basis function values at the fit parameters, (parameters, control points).
        self._fit_basis = np.array([[fit.EvaluateBasisFunctionI(i, s)
                                     for i in range(fit.num_basis_functions())]
                                    for s in self._fit_parameters])
        self._R_WF = model.X_WS.rotation().multiply(R_SF_PUSH)
        self._seeds = ik_seeds(config.ik_seeds + 1, spread=0.6)[1:]
        sampler = PushSamplerConfig()
        centre = self._X_WF(np.array([0.0, -sampler.standoff, sampler.push_height]))
        q_centre = solve_frame_ik(model.plant, model.plant_context, model.handles,
                                  model.handles.fingertip, centre, ik_seeds(8, spread=0.6),
                                  min_distance=config.min_distance, stop_at_first=True)
        #: First IK seed of every pre-push pose: the one in front of the opening's centre.
        self._q_pre_seed = Q_HOME if q_centre is None else q_centre
        self._options = SolverOptions()
        self._options.SetOption(SnoptSolver.id(), "Major iterations limit",
                                config.max_iterations)
        self._options.SetOption(SnoptSolver.id(), "Major optimality tolerance",
                                config.optimality_tolerance)
        self._options.SetOption(IpoptSolver.id(), "max_iter", config.max_iterations)

    # Poses and IK.

    def _X_WF(self, p_S: np.ndarray) -> RigidTransform:
        return RigidTransform(self._R_WF, self.model.X_WS.multiply(np.asarray(p_S, float)))

    def _ik(self, name: str, p_S: np.ndarray, seeds: list[np.ndarray]) -> np.ndarray:
        """A collision-free configuration with the fingertip at ``p_S`` in push orientation."""
        m, d = self.model, self.config.min_distance
        X_WF = self._X_WF(p_S)
        q = solve_frame_ik(m.plant, m.plant_context, m.handles, m.handles.fingertip, X_WF,
                           seeds, min_distance=None, stop_at_first=True)
        if q is None:
            raise PushPlanningError(f"{name} unreachable")
        clearance = m.clearance(q, d)
        if clearance >= d:
            return q
        q = solve_frame_ik(m.plant, m.plant_context, m.handles, m.handles.fingertip, X_WF,
                           [q, *seeds], min_distance=d, stop_at_first=True)
        if q is None:
            raise PushPlanningError(f"{name} in collision with shelf "
                                    f"(clearance {clearance:.3f} m at the IK solution)")
        return q

    # Checks.

    def _check_times(self, trajectory) -> np.ndarray:
        """Uniform times along ``trajectory`` about ``check_step`` rad of joint motion apart
        (the largest joint step over 49 coarse intervals, refined accordingly)."""
        t0, t1 = trajectory.start_time(), trajectory.end_time()
        q = np.array([trajectory.value(t).ravel() for t in np.linspace(t0, t1, 50)])
        step = float(np.max(np.abs(np.diff(q, axis=0))))
        return np.linspace(t0, t1, max(2, int(np.ceil(49 * step / self.config.check_step)) + 1))

    def _min_clearance(self, trajectory) -> float:
        """Smallest signed distance along ``trajectory`` (pairs beyond ``min_distance`` are
        reported as ``min_distance``), metres."""
        d = self.config.min_distance
        return min(self.model.clearance(trajectory.value(t).ravel(), d)
                   for t in self._check_times(trajectory))

    def _check_line(self, trajectory, a_S: np.ndarray, b_S: np.ndarray) -> tuple[float, float]:
        """Smallest clearance (as :meth:`_min_clearance`) and largest fingertip distance from
        the segment a–b (S) along ``trajectory``, metres."""
        m, d = self.model, self.config.min_distance
        X_SW = m.X_WS.inverse()
        direction = (b_S - a_S) / np.linalg.norm(b_S - a_S)
        clearance, deviation = d, 0.0
        for t in self._check_times(trajectory):
            clearance = min(clearance, m.clearance(trajectory.value(t).ravel(), d))  # Sets q.
            p = X_SW.multiply(m.handles.fingertip.CalcPoseInWorld(
                m.plant_context).translation()) - a_S
            deviation = max(deviation, float(np.linalg.norm(p - p.dot(direction) * direction)))
        return clearance, deviation

    # Segments.

    def _new_optimization(self, q_a, q_b, min_duration: float, guess: np.ndarray):
        """A KTO from ``q_a`` to ``q_b`` at rest, with bounds and costs, warm-started with
        the control points ``guess`` (control points, 6) on [0, 1]."""
        c = self.config
        kto = KinematicTrajectoryOptimization(6, len(guess), 4)
        kto.AddPositionBounds(self._lower, self._upper)
        kto.AddVelocityBounds(-self._velocity, self._velocity)
        kto.AddDurationConstraint(min_duration, c.max_segment_duration)
        kto.AddDurationCost(1.0)
        kto.AddPathEnergyCost(1.0)
        zeros = np.zeros(6)
        for s, q in ((0.0, q_a), (1.0, q_b)):
            kto.AddPathPositionConstraint(q, q, s)
            kto.AddPathVelocityConstraint(zeros, zeros, s)
        basis = kto.basis()
        knots = np.asarray(basis.knots())
        # Duration at which the guess's velocity control points respect the bounds.
        span = (knots[4:4 + len(guess) - 1] - knots[1:len(guess)])[:, None]
        speed = np.max(np.abs(3.0 * np.diff(guess, axis=0) / span) / self._velocity)
        duration = min(max(min_duration, 1.05 * speed), c.max_segment_duration)
        kto.SetInitialGuess(BsplineTrajectory(BsplineBasis(basis.order(), knots * duration),
                                              [q[:, None] for q in guess]))
        return kto

    def _line_guess(self, q_a, q_b, a_S, b_S) -> np.ndarray:
        """Control points (num_control_points, 6) on [0, 1] of a motion along the line
        a → b (S) in push orientation, at rest at ``q_a`` and ``q_b``.

        Configurations along the line come from differential IK from ``q_a`` (Gauss–Newton
        steps on the fingertip pose error) with the fingertip advancing by the smoothstep
        3s² - 2s³ of uniform s; the control points fit them in the least-squares sense.
        """
        m = self.model
        plant, context, F = m.plant, m.plant_context, m.handles.fingertip
        s = self._fit_parameters
        q, waypoints = q_a.copy(), []
        for w in 3 * s**2 - 2 * s**3:
            X_WT = self._X_WF(a_S + w * (b_S - a_S))
            for _ in range(_NEWTON_STEPS):
                m.set_q(q)
                X_WF = F.CalcPoseInWorld(context)
                rotation = X_WT.rotation().multiply(X_WF.rotation().inverse()).ToAngleAxis()
                error = np.concatenate([rotation.axis() * rotation.angle(),
                                        X_WT.translation() - X_WF.translation()])
                J = plant.CalcJacobianSpatialVelocity(context, JacobianWrtVariable.kQDot, F,
                                                      np.zeros(3), plant.world_frame(),
                                                      plant.world_frame())[:, self._indices]
                q = np.clip(q + np.linalg.lstsq(J, error, rcond=None)[0],
                            self._lower, self._upper)
            waypoints.append(q.copy())
        waypoints[0], waypoints[-1] = q_a, q_b
        points = np.linalg.lstsq(self._fit_basis, np.array(waypoints), rcond=None)[0]
        points[:2], points[-2:] = q_a, q_b  # At rest at both ends.
        return points

    def _solve(self, kto, name: str) -> BsplineTrajectory:
        result = Solve(kto.prog(), solver_options=self._options)
        if not result.is_success():
            raise PushPlanningError(f"trajopt failed ({name}): "
                                    f"{result.get_solution_result().name}")
        return kto.ReconstructTrajectory(result)

    def _collision_constraint(self):
        return MinimumDistanceLowerBoundConstraint(self.model.plant, self.config.min_distance,
                                                   self.model.plant_context, None, 0.05)

    def _line_segment(self, name: str, q_a, q_b, a_S, b_S, speed: float) -> BsplineTrajectory:
        """Optimized motion with the fingertip on the straight line a → b (frame S)."""
        c, m = self.config, self.model
        plant, context = m.plant, m.plant_context
        length = float(np.linalg.norm(b_S - a_S))
        guess = self._line_guess(q_a, q_b, a_S, b_S)
        kto = self._new_optimization(q_a, q_b, max(length / speed, _MIN_DURATION), guess)
        x = m.X_WS.rotation().multiply((b_S - a_S) / length)
        y = np.cross([0.0, 0.0, 1.0], x)
        R_WL = RotationMatrix(np.column_stack([x, y, np.cross(x, y)]))
        X_WL = RigidTransform(R_WL, m.X_WS.multiply(a_S))
        tol = np.full(3, c.line_tolerance)
        constraints = [self._collision_constraint()]
        # The fingertip, and two points a lever arm behind it along the tool axis and above
        # it, each stay within line_tolerance of a line parallel to a → b (frame L: x along
        # the line, z up). The two lever points hold the push orientation.
        lever = c.orientation_lever
        for p_FQ in (np.zeros(3), np.array([0.0, 0.0, -lever]), np.array([0.0, -lever, 0.0])):
            p_LQ0 = R_WL.inverse().multiply(self._R_WF.multiply(p_FQ))
            constraints.append(PositionConstraint(
                plant, plant.world_frame(), X_WL, p_LQ0 - tol, p_LQ0 + tol + [length, 0, 0],
                m.handles.fingertip, p_FQ, context))
        for s in np.linspace(0.0, 1.0, c.num_path_samples + 2)[1:-1]:
            for constraint in constraints:
                kto.AddPathPositionConstraint(constraint, s)
        return self._solve(kto, name)

    def _approach(self, q_current: np.ndarray, push_configurations: list[np.ndarray]
                  ) -> tuple[BsplineTrajectory, bool, np.ndarray]:
        """A collision-free motion from ``q_current`` to the first of ``push_configurations``
        (pre-push, start, end).

        Tries, in order: the joint-space cubic; the cubic to the 2π-equivalent pre-push
        configuration nearest ``q_current`` (when the push configurations stay within the
        joint limits so shifted); an optimization with collision constraints towards the
        last of these. Returns the motion, whether it was optimized, and the 2π joint
        offsets (rad) that the push configurations must take.
        """
        c, q_pre = self.config, push_configurations[0]
        shift = 2 * np.pi * np.round((q_current - q_pre) / (2 * np.pi))
        shifts = [np.zeros(6)]
        if np.any(shift) and all(np.all((q + shift >= self._lower) & (q + shift <= self._upper))
                                 for q in push_configurations):
            shifts.append(shift)
        for shift in shifts:
            q_b = q_pre + shift
            duration = max(float(np.max(1.5 * np.abs(q_b - q_current) / self._velocity)),
                           _MIN_DURATION)
            cubic = _cubic(q_current, q_b, duration)
            if self._min_clearance(cubic) >= c.min_distance:
                return cubic, False, shift
        points = np.linspace(0.0, 1.0, c.approach_control_points)[:, None]
        kto = self._new_optimization(q_current, q_b, _MIN_DURATION,
                                     q_current + points * (q_b - q_current))
        clear = self._collision_constraint()
        for s in np.linspace(0.0, 1.0, c.approach_path_samples + 2)[1:-1]:
            kto.AddPathPositionConstraint(clear, s)
        return self._solve(kto, "approach"), True, shift

    # Planning.

    def plan(self, candidate: PushCandidate, q_current: np.ndarray) -> PushPlan:
        """The motion plan of ``candidate`` from the arm configuration ``q_current`` (rad).

        Raises:
            PushPlanningError: with the reason when there is none.
        """
        started = time.perf_counter()
        c, m = self.config, self.model
        q_current = np.asarray(q_current, float)
        if m.clearance(q_current, c.min_distance) < 0.0:
            raise PushPlanningError("current configuration in collision")
        pre, start, end = candidate.pre_push_S, candidate.start_S, candidate.end_S
        q_pre = self._ik("pre-push pose", pre, [self._q_pre_seed, *self._seeds])
        q_start = self._ik("push start", start, [q_pre, *self._seeds])
        q_end = self._ik("push end", end, [q_start, *self._seeds])
        approach, optimized, shift = self._approach(q_current, [q_pre, q_start, q_end])
        q_pre, q_start, q_end = q_pre + shift, q_start + shift, q_end + shift
        entry = self._line_segment("entry", q_pre, q_start, pre, start, c.entry_speed)
        push = self._line_segment("push", q_start, q_end, start, end, c.push_speed)
        (entry_clearance, entry_deviation), (push_clearance, push_deviation) = (
            self._check_line(entry, pre, start), self._check_line(push, start, end))
        deviation = max(entry_deviation, push_deviation)
        if deviation > c.max_line_deviation:
            raise PushPlanningError(f"fingertip leaves the push line by {deviation * 1e3:.1f} mm")
        clearance = min(entry_clearance, push_clearance,
                        self._min_clearance(approach) if optimized else c.min_distance)
        if clearance < 0.5 * c.min_distance:
            raise PushPlanningError(f"trajectory clearance {clearance * 1e3:.1f} mm between "
                                    f"constrained samples")
        pieces, segments, t = [], {}, 0.0
        for name, spline in (("approach", approach), ("entry", entry), ("push", push)):
            pieces.append(_shifted(spline, t))
            segments[name] = (t, pieces[-1].end_time())
            t = pieces[-1].end_time()
        retreat_start = t
        for spline in (push, entry):
            pieces.append(_reversed(spline, t, c.retreat_speedup))
            t = pieces[-1].end_time()
        segments["retreat"] = (retreat_start, t)
        return PushPlan(CompositeTrajectory(pieces), segments, q_pre, q_start, q_end, optimized,
                        deviation, clearance, time.perf_counter() - started)

    def plan_candidates(self, candidates: list[PushCandidate],
                        q_current: np.ndarray) -> list[PushCandidate]:
        """Plans every candidate, fills its planning fields, returns those with a plan.

        A planned candidate gets ``plan`` and ``swept`` (the voxels the robot sweeps over
        the approach, entry and push; the retreat retraces them); a failed one gets
        ``plan_ok = False`` and the ``reason``.
        """
        for candidate in candidates:
            started = time.perf_counter()
            try:
                plan = self.plan(candidate, q_current)
            except PushPlanningError as error:
                candidate.plan_ok, candidate.reason = False, str(error)
            else:
                candidate.plan_ok, candidate.reason, candidate.plan = True, "", plan
                candidate.swept = swept_volume(self.model, self._geometry, plan.trajectory,
                                               self.grid, (0.0, plan.segments["push"][1]))
            candidate.planning_time = time.perf_counter() - started
        return [c for c in candidates if c.plan_ok]


def benchmark_push_planning(k: int = 10, repeats: int = 3, seed: int = 0) -> dict:
    """Median timings of sampling and planning ``k`` pushes on a one-box belief (1 cm grid).

    The belief is :func:`~msdm_drake.planning.push_sampler.box_scene_belief` of a box at
    S x in [-0.05, 0.05], y in [0.1, 0.2], z in [0, 0.12] m; the arm starts at ``Q_HOME``.
    Returns seconds: ``sampling_s`` and ``total_s`` (sampling + planning all k) per repeat,
    ``motion_s`` and ``swept_s`` per candidate, plus the candidate and success counts.
    """
    grid = VoxelGrid(0.01)
    started = time.perf_counter()
    planner = PushPlanner(make_kinematic_model(ShelfPlacement()), grid=grid)
    setup = time.perf_counter() - started
    belief = box_scene_belief(grid, [-0.05, 0.1, 0.0], [0.05, 0.2, 0.12])
    config = PushSamplerConfig()
    sampling, totals, motion, swept, counts, planned = [], [], [], [], [], []
    for r in range(repeats):
        started = time.perf_counter()
        candidates = sample_pushes(belief, config, seed + r, k)
        sampling.append(time.perf_counter() - started)
        ok = planner.plan_candidates(candidates, Q_HOME)
        totals.append(time.perf_counter() - started)
        counts.append(len(candidates))
        planned.append(len(ok))
        motion += [c.plan.planning_time for c in ok]
        swept += [c.planning_time - c.plan.planning_time for c in ok]
    return {"k": k, "repeats": repeats, "setup_s": setup, "sampling_s": _median(sampling),
            "total_s": _median(totals), "motion_s": _median(motion), "swept_s": _median(swept),
            "candidates": _median(counts), "planned": _median(planned)}


def _median(values: list[float]) -> float:
    return statistics.median(values) if values else float("nan")
