"""Collision-free joint-space motions of the UR5 between two configurations.

Used between views and from the end of a push back to a view. All configurations are the six
arm joints q (rad, joint order of ``UR5_JOINT_NAMES``); the shelf lives in the
:class:`~msdm_drake.scene.views.KinematicModel` (arm + gripper + shelf, no objects).

:meth:`ArmMotionPlanner.plan` tries, in order:

1. **direct**: the straight joint-space segment from ``q_a`` to ``q_b``, at rest at both
   ends, timed by a synchronized trapezoidal velocity profile (:func:`rest_to_rest`): every
   joint accelerates, cruises and decelerates together, the slowest one at ``speed_factor``
   of its velocity limit and at ``acceleration_limit`` (a triangle when the move is too short
   to reach that speed). Against a cubic of the same peak velocity it arrives in
   ``Δq / v + v / a`` instead of ``1.5 Δq / v`` (about a quarter sooner for the big wrist
   turns between views).
2. **via** each safe intermediate configuration in turn (by default ``Q_HOME``, the posture
   every view and push is solved around): two such motions, stopping at the intermediate.

Each route is tried towards the goal, then towards its 2π-equivalents (joints with ±2π limits
turned a full revolution, the same physical pose), nearest first: some views (the top-left one) are
reached from everywhere else only by turning a wrist the other way round, the straight
interpolation folding the arm into itself. (The collision-constrained
``KinematicTrajectoryOptimization`` of the push planner fails from there.)

Every piece moves along the straight joint-space segment between its ends
(``q(t) = q_a + s(t) (q_b - q_a)``, s from 0 to 1), so checking the segment's clearance
checks the motion exactly.

A candidate motion is accepted when its clearance (smallest signed distance between
unfiltered robot/shelf and robot/robot geometry pairs), checked at samples at most
``check_step`` rad of joint motion apart, is at least ``min(min_clearance, clearance at
q_a, clearance at q_b)``: it never goes nearer than the threshold, or than its own ends
where these already are nearer (the end of a push retreat, just in front of the opening).

The result is a ``PiecewisePolynomial`` (piecewise cubic) starting at ``t0`` seconds.
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

import copy
import itertools
from dataclasses import dataclass
from typing import Sequence

import numpy as np
from pydrake.trajectories import PiecewisePolynomial

from msdm_drake.errors import MsdmError
from msdm_drake.scene.robot import Q_HOME, arm_position_indices
from msdm_drake.scene.views import KinematicModel


@dataclass
class ArmMotionConfig:
    """Joint-space motion parameters (load with ``yaml_load_typed``).

    Attributes:
        speed_factor: share of each joint's velocity limit the motion may reach, in (0, 1].
        acceleration_limit: largest joint acceleration, rad/s² (every joint; the UR5's
            joints allow several times more).
        min_duration: shortest motion, seconds.
        check_step: largest joint motion between clearance checks, rad.
        min_clearance: smallest robot–shelf / robot–robot signed distance, metres (see the
            module docstring for ends that are nearer).
    """

    speed_factor: float = 0.5
    acceleration_limit: float = 8.0
    min_duration: float = 0.3
    check_step: float = 0.02
    min_clearance: float = 0.005

    def validate(self) -> None:
        """Raise :class:`MsdmError` unless every value is in its range."""
        if not 0.0 < self.speed_factor <= 1.0:
            raise MsdmError(f"arm motion config: speed_factor must be in (0, 1], got "
                            f"{self.speed_factor}")
        for name in ("acceleration_limit", "min_duration", "check_step"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value > 0.0):
                raise MsdmError(f"arm motion config: {name} must be a positive number, "
                                f"got {value}")


class ArmMotionError(Exception):
    """No collision-free motion between two configurations; the message says why."""


@dataclass(frozen=True)
class ArmMotion:
    """A planned motion.

    Attributes:
        trajectory: q(t), 6 rows, rad, from ``start_time`` to ``end_time`` (at rest there).
        route: ``"direct"`` or ``"via <k>"`` (through the k-th intermediate).
        clearance: smallest checked signed distance along the motion, metres.
        goal: the final configuration: the requested one or a 2π-equivalent, rad.
    """

    trajectory: PiecewisePolynomial
    route: str
    clearance: float
    goal: np.ndarray


def rest_to_rest(q_a: np.ndarray, q_b: np.ndarray, t0: float, duration: float,
                 acceleration: float) -> PiecewisePolynomial:
    """The straight joint-space motion from ``q_a`` at ``t0`` to ``q_b`` at ``t0 +
    duration``, at rest at both ends, with a trapezoidal velocity profile.

    The path parameter s(t) accelerates at the constant ``acceleration`` (1/s², of s) for
    ``t_a``, cruises, and decelerates for ``t_a``, where ``acceleration t_a (duration - t_a)
    = 1``; ``duration`` must be at least ``2 / sqrt(acceleration)`` (the triangle). Each
    phase is a cubic Hermite piece, which reproduces the quadratic and linear phases exactly.
    """
    q_a, q_b = np.asarray(q_a, float), np.asarray(q_b, float)
    T, A = float(duration), float(acceleration)
    t_a = 0.5 * (T - np.sqrt(max(T * T - 4.0 / A, 0.0)))
    s_a, v = 0.5 * A * t_a * t_a, A * t_a
    if T - 2.0 * t_a > 1e-9:
        breaks, s, ds = [0.0, t_a, T - t_a, T], [0.0, s_a, 1.0 - s_a, 1.0], [0.0, v, v, 0.0]
    else:
        breaks, s, ds = [0.0, 0.5 * T, T], [0.0, 0.5, 1.0], [0.0, v, 0.0]
    dq = q_b - q_a
    return PiecewisePolynomial.CubicHermite(
        t0 + np.array(breaks), np.column_stack([q_a + si * dq for si in s]),
        np.column_stack([di * dq for di in ds]))


def _concatenate(pieces: Sequence[PiecewisePolynomial]) -> PiecewisePolynomial:
    trajectory = copy.copy(pieces[0])
    for piece in pieces[1:]:
        trajectory.ConcatenateInTime(piece)
    return trajectory


class ArmMotionPlanner:
    """Plans :class:`ArmMotion` s on a :class:`KinematicModel` (whose context it changes)."""

    def __init__(self, model: KinematicModel, config: ArmMotionConfig = ArmMotionConfig()):
        config.validate()
        self.model, self.config = model, config
        plant = model.plant
        indices = arm_position_indices(plant, model.handles)
        self.velocity_limits = plant.GetVelocityUpperLimits()[indices]
        self._lower = plant.GetPositionLowerLimits()[indices]
        self._upper = plant.GetPositionUpperLimits()[indices]

    def profile(self, q_a: np.ndarray, q_b: np.ndarray, speed_factor: float | None = None,
                min_duration: float | None = None) -> tuple[float, float]:
        """Duration (s) and path acceleration (1/s²) of the trapezoidal motion q_a → q_b:
        the shortest within ``speed_factor`` of the velocity limits and the config's
        ``acceleration_limit``, and at least ``min_duration`` (both default to the config's).
        """
        c = self.config
        factor = c.speed_factor if speed_factor is None else speed_factor
        shortest = c.min_duration if min_duration is None else min_duration
        dq = np.abs(np.asarray(q_b, float) - np.asarray(q_a, float))
        moving = dq > 1e-12
        if not np.any(moving):
            return shortest, 4.0 / max(shortest, 1e-6) ** 2
        V = float(np.min(factor * self.velocity_limits[moving] / dq[moving]))  # of s, 1/s
        A = float(np.min(c.acceleration_limit / dq[moving]))  # of s, 1/s²
        fastest = 1.0 / V + V / A if V * V / A <= 1.0 else 2.0 / np.sqrt(A)
        return max(fastest, shortest), A

    def clearance(self, trajectory, required: float = -np.inf) -> float:
        """Smallest signed distance at samples at most ``check_step`` rad apart, metres
        (pairs beyond ``min_clearance`` count as ``min_clearance``).

        The samples are visited coarse to fine (every 2^k-th first); the first one below
        ``required`` is returned at once (a colliding route is rejected early).
        """
        c = self.config
        t0, t1 = trajectory.start_time(), trajectory.end_time()
        coarse = np.array([trajectory.value(t).ravel() for t in np.linspace(t0, t1, 33)])
        step = float(np.max(np.abs(np.diff(coarse, axis=0))))
        n = max(2, int(np.ceil(32 * step / c.check_step)) + 1)
        times = np.linspace(t0, t1, n)
        order, seen, stride = [], np.zeros(n, bool), 1 << int(np.log2(n))
        while stride:
            picked = np.flatnonzero(~seen & (np.arange(n) % stride == 0))
            order.extend(picked)
            seen[picked] = True
            stride //= 2
        smallest = np.inf
        for i in order:
            smallest = min(smallest, self.model.clearance(trajectory.value(times[i]).ravel(),
                                                          c.min_clearance))
            if smallest < required:
                break
        return smallest

    def goals(self, q_a: np.ndarray, q_b: np.ndarray) -> list[np.ndarray]:
        """``q_b`` itself, then its equivalents (joints shifted by ±2π within the limits),
        nearest ``q_a`` first (by the largest joint motion, then the total).

        The requested configuration comes first so that the arm ends exactly at a view's
        ``q`` whenever it can (policies recognise views by their configuration).
        """
        options = [[v for v in (q - 2 * np.pi, q + 2 * np.pi) if lo <= v <= hi] + [q]
                   for q, lo, hi in zip(q_b, self._lower, self._upper)]
        others = [np.array(g) for g in itertools.product(*options)][:-1]
        others.sort(key=lambda g: (round(float(np.max(np.abs(g - q_a))), 9),
                                   float(np.sum(np.abs(g - q_a)))))
        return [q_b, *others]

    def plan(self, q_a: np.ndarray, q_b: np.ndarray, t0: float = 0.0,
             via: Sequence[np.ndarray] = (Q_HOME,), speed_factor: float | None = None,
             min_duration: float | None = None) -> ArmMotion:
        """A collision-free motion from ``q_a`` (at ``t0`` s) to ``q_b``, both at rest.

        Args:
            via: safe intermediate configurations tried after the direct motion.
            speed_factor, min_duration: override the config's for this motion (each piece
                lasts :meth:`profile`'s duration).

        Raises:
            ArmMotionError: an end is in collision, or no route is clear.
        """
        c, m = self.config, self.model
        q_a, q_b = np.asarray(q_a, float), np.asarray(q_b, float)
        ends = [m.clearance(q, c.min_clearance) for q in (q_a, q_b)]
        for name, value in zip(("start", "goal"), ends):
            if value < 0.0:
                raise ArmMotionError(f"{name} configuration in collision "
                                     f"(signed distance {value * 1e3:.1f} mm)")
        required = min(c.min_clearance, *ends) - 1e-6

        def segment(qa, qb, t):
            duration, acceleration = self.profile(qa, qb, speed_factor, min_duration)
            return rest_to_rest(qa, qb, t, duration, acceleration)

        for goal in self.goals(q_a, q_b):
            direct = segment(q_a, goal, t0)
            clearance = self.clearance(direct, required)
            if clearance >= required:
                return ArmMotion(direct, "direct", clearance, goal)
        for k, q_via in enumerate(via):
            q_via = np.asarray(q_via, float)
            first = segment(q_a, q_via, t0)
            first_clearance = self.clearance(first, required)
            if first_clearance < required:
                continue
            for goal in self.goals(q_via, q_b):
                second = segment(q_via, goal, first.end_time())
                clearance = min(first_clearance, self.clearance(second, required))
                if clearance >= required:
                    return ArmMotion(_concatenate([first, second]), f"via {k}", clearance, goal)
        raise ArmMotionError(f"no collision-free motion: every direct and via route comes "
                             f"within {required * 1e3:.1f} mm of the shelf or the arm")


def retrace(trajectory, t_from: float, q_now: np.ndarray, t0: float = 0.0,
            sample_period: float = 0.05) -> PiecewisePolynomial:
    """The way back along ``trajectory`` from its time ``t_from`` to its start.

    Starts at ``q_now`` at ``t0`` (the arm may lag the trajectory), then passes the
    trajectory's configurations at ``sample_period`` s spacing in reverse, with the original
    timing (the path back is the one just swept, hence collision-free in the kinematic sense),
    ending at rest at ``trajectory.value(start_time)``.
    """
    start = trajectory.start_time()
    n = max(1, int(np.ceil((t_from - start) / sample_period)))
    times = np.linspace(t_from, start, n + 1)[1:]
    points = [np.asarray(q_now, float)] + [trajectory.value(t).ravel() for t in times]
    breaks = t0 + np.concatenate([[0.0], t_from - times])
    if breaks[-1] - breaks[0] < sample_period:  # Hardly started: a short move back.
        breaks = t0 + np.linspace(0.0, sample_period, len(breaks))
    return PiecewisePolynomial.CubicWithContinuousSecondDerivatives(
        breaks, np.column_stack(points), np.zeros(6), np.zeros(6))
