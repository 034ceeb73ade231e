"""Push candidates from the occupancy belief (paper Sec. II-F), and their parametrization ζ.

All positions are in the shelf frame S (metres): x right, y into the shelf, z up from the
board. A push moves the fingertip frame (centre between the closed fingertips) along a
horizontal straight line at ``push_height`` with the gripper pointing into the shelf
(+y_S, orientation :data:`R_SF_PUSH`).

**Push band.** The voxel layers whose centres lie within ``band_half_height`` of the push
height (at least the layer containing it). Per column [x, y] the band is

- *occupied* if any band voxel is confident-occupied (p(occ) >= ``confidence``),
- *free* if every band voxel is confident-free (p(occ) <= 1 - ``confidence``),
- *unknown* otherwise.

**Frontier as seen from the shelf entry.** A column is a frontier point when it is free, an
unknown column lies within ``frontier_radius`` of it in x and in y (a square neighbourhood;
one voxel gives the classic 8-neighbour frontier), and it is reachable from the front: no
occupied column lies between the opening (y = 0) and it along +y_S in the same x. The
default radius exceeds the gripper's half-width (0.045 m), so that start points beside an
object's shadow can pass the gripper collision test below; with a one-voxel radius the
gripper would overlap the object that casts the shadow. Frontier points also keep the
gripper clear of the side and back walls (:meth:`PushSamplerConfig.push_area`).

**Front faces, the authors' start points** (``start_points: front_faces``, after
``shelf_gym``'s push sampler). A column is a start point when it lies ``front_gap`` in front
(along -y_S) of the first occupied band column met from the opening in its x, inside the
push area: the gripper starts just before the face of confidently occupied space that the
entry sees, and pushes it (with ``target_radius`` 0.06 m, at an occupied column within 6 cm,
as the authors aim theirs).

**Sampling.** Start points (frontier points by default) are visited in a seeded random
order (uniform sampling without replacement) until ``k`` candidates are found. A start
point is kept when the gripper's collision geometry (body cylinder, fingers, camera
housing) posed there, voxelized exactly on voxel centres (:func:`gripper_footprint`), and
extruded along -y_S back to the opening (the corridor the gripper enters through) covers no
confident-occupied voxel.
The arm behind the gripper is left to the motion planner and the swept volume. Its target is a
likely-occupied column (band max p(occ) > ``likely_occupied``) within ``target_radius`` of
the start in the xy plane, in a direction between ``min_push_angle_deg`` and
``max_push_angle_deg`` from +y_S, drawn uniformly; the push direction points at it. The
length is uniform in [``min_length``, ``max_length``] and clipped to
:meth:`PushSamplerConfig.push_area`; a start whose clipped length falls below ``min_length``
is dropped.

**ζ** (:func:`encode_push`): the swept-volume mask plus one-hot start and end voxels.

**Plans.** :class:`PushPlan`, the motion plan a planned candidate carries, is defined here
with :class:`PushCandidate`; :mod:`~msdm_drake.planning.push_motion` makes the plans (it
imports this module, never the reverse) and re-exports the name.
"""

import functools
import logging
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import DiagramBuilder
from pydrake.trajectories import CompositeTrajectory
from scipy.ndimage import binary_dilation

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.swept_volume import Primitive, RobotGeometry, voxelize
from msdm_drake.scene.robot import X_TOOL0_FINGERTIP, add_ur5_with_gripper
from msdm_drake.scene.shelf import WORKSPACE_MAX, WORKSPACE_MIN

if TYPE_CHECKING:
    from msdm_drake.learning.object_motion import MotionField

_log = logging.getLogger(__name__)

#: Orientation of the fingertip frame F (= tool0 axes) in S while pushing: the tool axis z_F
#: along +y_S (into the shelf), y_F along -z_S (the camera housing, on tool0's -y side, is
#: above the fingers), x_F along +x_S.
R_SF_PUSH = RotationMatrix(np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]]))


#: Push candidates a sampling call draws unless told otherwise (the agents: ``k_pushes``).
DEFAULT_PUSH_CANDIDATES = 10
#: Values of ``PushSamplerConfig.start_points``.
START_POINTS = ("frontier", "front_faces")


@dataclass
class PushSamplerConfig:
    """Push sampling parameters (metres, in S unless stated).

    How many candidates are sampled is the caller's (``sample_pushes``' ``k``; the agents'
    ``policy.k_pushes``).

    Attributes:
        min_length: shortest push, metres (paper: 50 mm).
        max_length: longest push, metres (paper: 150 mm).
        push_height: fingertip height above the board top (z_S) during the push, metres.
            The gripper body (radius 0.0375 m) must clear the board by ``wall_clearance``.
        band_half_height: half-height of the push band around ``push_height``, metres.
        confidence: p(occ) at or above which a voxel is confident-occupied (an obstacle of
            the collision check, a wall of the frontier); at or below ``1 - confidence`` it is
            confident-free. It reads the mean alone, unlike the completion threshold
            ``belief.CONFIDENT_BELIEF``, and on purpose: a voxel at p = 0.8 is already
            treated as an obstacle, however little evidence backs it.
        frontier_radius: a free column within this distance (x and y) of an unknown column
            is a frontier point, metres.
        likely_occupied: p(occ) above which a column is a push target.
        target_radius: radius around the start, in the xy plane, in which targets are
            drawn, metres.
        max_push_angle_deg: largest angle between the push direction and +y_S, degrees
            (90: forward or sideways, never back towards the opening).
        min_push_angle_deg: smallest such angle, degrees (0: straight into the shelf
            allowed; e.g. 45: only oblique and sideways pushes, which shift an occluding row
            across the line of sight rather than deeper along it).
        standoff: the pre-push fingertip position lies this far in front of the opening,
            at y_S = -standoff, metres.
        start_points: ``"frontier"`` (default) or ``"front_faces"`` (module docstring).
        front_gap: with ``front_faces``, how far in front of the face the fingertip starts, m.
        wall_clearance: smallest gap between the gripper and the board, walls and top at
            the start and end of a push, metres.
    """

    min_length: float = 0.05
    max_length: float = 0.15
    push_height: float = 0.05
    band_half_height: float = 0.01
    confidence: float = 0.8
    frontier_radius: float = 0.06
    likely_occupied: float = 0.5
    target_radius: float = 0.15
    max_push_angle_deg: float = 90.0
    min_push_angle_deg: float = 0.0
    standoff: float = 0.05
    start_points: str = "frontier"
    front_gap: float = 0.02
    wall_clearance: float = 0.01

    def validate(self, clear_height: float | None = None) -> None:
        """Raise :class:`MsdmError` unless the parameters are consistent and, when
        ``clear_height`` (m) is given, the gripper fits under the top of a compartment that
        tall (the episode and the data generators check it against their station)."""
        if not 0 < self.min_length <= self.max_length:
            raise MsdmError(f"push sampler: need 0 < min_length <= max_length, got "
                            f"{self.min_length} and {self.max_length}")
        if not 0.0 <= self.min_push_angle_deg <= self.max_push_angle_deg <= 180.0:
            raise MsdmError(f"push sampler: need 0 <= min_push_angle_deg <= max_push_angle_deg "
                            f"<= 180, got {self.min_push_angle_deg} and "
                            f"{self.max_push_angle_deg}")
        if not 0.5 < self.confidence < 1.0:
            raise MsdmError(f"push sampler: confidence {self.confidence} is not in (0.5, 1)")
        if self.start_points not in START_POINTS:
            raise MsdmError(f"push sampler: start_points {self.start_points!r} is not one of "
                            f"{', '.join(START_POINTS)}")
        if not (np.isfinite(self.front_gap) and self.front_gap >= 0.0):
            raise MsdmError(f"push sampler: front_gap must be a finite length >= 0 m, got "
                            f"{self.front_gap}")
        lower, upper = gripper_extent_S()
        if self.push_height + lower[2] < self.wall_clearance:
            raise MsdmError(f"push sampler: push_height {self.push_height} m leaves the gripper "
                            f"{self.push_height + lower[2]:.4f} m above the board; it needs "
                            f"wall_clearance {self.wall_clearance} m")
        if (clear_height is not None
                and self.push_height + upper[2] > clear_height - self.wall_clearance):
            raise MsdmError(f"push sampler: push_height {self.push_height} m puts the gripper "
                            f"into the shelf's top (clear height {clear_height:g} m)")

    def push_area(self) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper (x, y) corners the fingertip stays within, metres.

        The gripper keeps ``wall_clearance`` from the side and back walls.
        """
        lower, upper = gripper_extent_S()
        c = self.wall_clearance
        return (np.array([WORKSPACE_MIN[0] - lower[0] + c, WORKSPACE_MIN[1]]),
                np.array([WORKSPACE_MAX[0] - upper[0] - c, WORKSPACE_MAX[1] - upper[1] - c]))


@dataclass(eq=False)
class PushPlan:
    """A planned push (made by :class:`~msdm_drake.planning.push_motion.PushPlanner`).

    Attributes:
        trajectory: arm configuration q(t) (6 rows, rad; joint order of ``UR5_JOINT_NAMES``),
            a ``CompositeTrajectory`` of cubic B-splines starting at t = 0 s.
        segments: time range (t0, t1) in seconds of each segment of
            :data:`~msdm_drake.planning.push_motion.SEGMENTS`.
        q_pre_push: configuration with the fingertip at the pre-push point, rad.
        q_start: configuration at the push start, rad.
        q_end: configuration at the push end, rad.
        approach_optimized: whether the approach needed trajectory optimization (False:
            the joint-space cubic was collision-free).
        max_line_deviation: largest fingertip distance from the entry and push lines at the
            checked times, metres.
        min_clearance: smallest robot–shelf / robot–robot signed distance at the checked
            times of all segments, capped at ``min_distance``, metres.
        planning_time: wall-clock seconds spent on the motion plan.
    """

    trajectory: CompositeTrajectory
    segments: dict[str, tuple[float, float]]
    q_pre_push: np.ndarray
    q_start: np.ndarray
    q_end: np.ndarray
    approach_optimized: bool
    max_line_deviation: float
    min_clearance: float
    planning_time: float


@dataclass(eq=False)
class PushCandidate:
    """One push θ: the fingertip moves from ``start_S`` to ``end_S`` at ``height``.

    Attributes:
        start_S: (3,) push start, metres, in S (z = ``height``).
        end_S: (3,) push end, metres, in S.
        pre_push_S: (3,) fingertip position before entering the shelf, (x of the start,
            -standoff, height), metres, in S.
        direction: (3,) unit push direction in S (z = 0).
        length: push length, metres.
        height: fingertip height above the board, metres.
        target_S: (3,) the likely-occupied point the push aims at, metres, in S.
        plan_ok: None until planned; then whether a motion plan was found.
        reason: why planning failed (empty when it succeeded or was not tried).
        planning_time: seconds spent planning this candidate (swept volume included).
        plan: the motion plan (:class:`PushPlan`) when ``plan_ok``.
        swept: bool grid [x, y, z] of the voxels the robot sweeps, when ``plan_ok``.
        prior_motion: the motion field of v_a's planar prior for this push over the belief
            it was sampled on, when the ``max_moved_objects`` filter rolled it out
            (:class:`~msdm_drake.learning.object_motion.MotionField`); v_a reuses it.
    """

    start_S: np.ndarray
    end_S: np.ndarray
    pre_push_S: np.ndarray
    direction: np.ndarray
    length: float
    height: float
    target_S: np.ndarray
    plan_ok: bool | None = None
    reason: str = ""
    planning_time: float = 0.0
    plan: "PushPlan | None" = None
    swept: np.ndarray | None = None
    prior_motion: "MotionField | None" = None

    @classmethod
    def between(cls, start_S, end_S, standoff: float = PushSamplerConfig.standoff,
                target_S=None) -> "PushCandidate":
        """The push from ``start_S`` to ``end_S`` (metres, in S, equal heights), entering
        from ``standoff`` in front of the opening; it aims at ``target_S`` (default: the end).
        """
        start, end = np.asarray(start_S, float), np.asarray(end_S, float)
        if abs(start[2] - end[2]) > 1e-9 or np.allclose(start, end):
            raise ValueError(f"push from {start} to {end}: need distinct points at one height")
        length = float(np.linalg.norm(end - start))
        return cls(start_S=start, end_S=end,
                   pre_push_S=np.array([start[0], -standoff, start[2]]),
                   direction=(end - start) / length, length=length, height=float(start[2]),
                   target_S=end.copy() if target_S is None else np.asarray(target_S, float))


@functools.lru_cache(maxsize=1)
def gripper_primitives_F() -> tuple[Primitive, ...]:
    """The gripper's collision geometries attached to the fingertip frame F."""
    plant, scene_graph = AddMultibodyPlantSceneGraph(DiagramBuilder(), 0.0)
    handles = add_ur5_with_gripper(plant, scene_graph)
    plant.Finalize()
    geometry = RobotGeometry.from_plant(plant, scene_graph.model_inspector(),
                                        handles.model_instance,
                                        (handles.gripper_body.name(),))
    X_FB = X_TOOL0_FINGERTIP.inverse().GetAsMatrix4()  # The gripper body frame is tool0.
    return tuple(p.moved(X_FB) for p in geometry.primitives)


@functools.lru_cache(maxsize=1)
def gripper_extent_S() -> tuple[np.ndarray, np.ndarray]:
    """Bounding box of the gripper relative to the fingertip while pushing, in S axes, m."""
    R = R_SF_PUSH.matrix()
    points = np.concatenate([(p.vertices_G @ p.X_BG[:3, :3].T + p.X_BG[:3, 3]) @ R.T
                             for p in gripper_primitives_F()])
    return points.min(0), points.max(0)


@functools.lru_cache(maxsize=8)
def _gripper_stamp(grid: VoxelGrid, height: float) -> np.ndarray:
    """(N, 3) voxels of the gripper in push pose as [x offset, y offset, z index] from the
    fingertip's voxel column. Exact for every fingertip on a column centre at ``height``:
    moving by whole voxels moves the voxel centres with it."""
    xs, ys, _ = grid.axis_centres()
    i0, j0 = grid.shape[0] // 2, grid.shape[1] - 1  # The gripper extends along -y_S only.
    X_SF = RigidTransform(R_SF_PUSH, [xs[i0], ys[j0], height]).GetAsMatrix4()
    mask = np.zeros(grid.shape, bool)
    for primitive in gripper_primitives_F():
        voxelize(grid, primitive, X_SF @ primitive.X_BG, mask)
    return np.argwhere(mask) - [i0, j0, 0]


def gripper_footprint(grid: VoxelGrid, column: tuple[int, int], height: float) -> np.ndarray:
    """(N, 3) indices [x, y, z] of the voxels whose centres the gripper covers in push pose
    with its fingertip on the centre of voxel column ``column`` = (i, j) at ``height`` (m);
    voxels outside the grid are left out."""
    index = _gripper_stamp(grid, height) + [column[0], column[1], 0]
    return index[np.all((index >= 0) & (index < grid.shape), axis=1)]


def band_layers(grid: VoxelGrid, config: PushSamplerConfig) -> np.ndarray:
    """Indices of the z layers of the push band."""
    zs = grid.axis_centres()[2]
    half = max(config.band_half_height, grid.voxel_size / 2)
    return np.flatnonzero(np.abs(zs - config.push_height) <= half + 1e-9)


def frontier_mask(belief: Belief, config: PushSamplerConfig) -> np.ndarray:
    """Bool [x, y] map of the frontier points seen from the shelf entry (module docstring)."""
    grid = belief.grid
    p = belief.p_occupied()[:, :, band_layers(grid, config)]
    occupied = np.any(p >= config.confidence, axis=2)
    free = np.all(p <= 1.0 - config.confidence, axis=2)
    unknown = ~occupied & ~free
    reachable = np.cumsum(occupied, axis=1) == 0
    xs, ys, _ = grid.axis_centres()
    lower, upper = config.push_area()
    inside = (((xs >= lower[0]) & (xs <= upper[0]))[:, None]
              & ((ys >= lower[1]) & (ys <= upper[1]))[None, :])
    r = max(1, int(round(config.frontier_radius / grid.voxel_size)))
    near_unknown = binary_dilation(unknown, np.ones((2 * r + 1, 2 * r + 1), bool))
    return free & near_unknown & reachable & inside


def front_face_mask(belief: Belief, config: PushSamplerConfig) -> np.ndarray:
    """Bool [x, y] map of the start points ``front_gap`` in front of the first occupied band
    column seen from the opening in each x (module docstring, "Front faces")."""
    grid = belief.grid
    p = belief.p_occupied()[:, :, band_layers(grid, config)]
    occupied = np.any(p >= config.confidence, axis=2)
    has_face = occupied.any(axis=1)
    face = np.argmax(occupied, axis=1)  # First occupied y index per x.
    start = face - int(round(config.front_gap / grid.voxel_size)) - 1
    xs, ys, _ = grid.axis_centres()
    lower, upper = config.push_area()
    mask = np.zeros(grid.shape[:2], bool)
    rows = np.flatnonzero(has_face & (start >= 0) & (xs >= lower[0]) & (xs <= upper[0]))
    mask[rows, start[rows]] = True
    return mask & ((ys >= lower[1]) & (ys <= upper[1]))[None, :]


def start_mask(belief: Belief, config: PushSamplerConfig) -> np.ndarray:
    """Bool [x, y] map of the push start points of ``config.start_points``."""
    return (front_face_mask if config.start_points == "front_faces" else frontier_mask)(
        belief, config)


def frontier_points(belief: Belief, config: PushSamplerConfig) -> np.ndarray:
    """(N, 3) frontier points at the push height, metres, in S."""
    xs, ys, _ = belief.grid.axis_centres()
    i, j = np.nonzero(frontier_mask(belief, config))
    return np.column_stack([xs[i], ys[j], np.full(len(i), config.push_height)])


def _length_in_area(start: np.ndarray, direction: np.ndarray, lower, upper) -> float:
    """Largest t with start + t · direction inside the (x, y) box [lower, upper]."""
    t = np.inf
    for a in range(2):
        if direction[a] > 1e-12:
            t = min(t, (upper[a] - start[a]) / direction[a])
        elif direction[a] < -1e-12:
            t = min(t, (lower[a] - start[a]) / direction[a])
    return float(t)


def sample_pushes(belief: Belief, config: PushSamplerConfig, seed: int | np.random.Generator,
                  k: int = DEFAULT_PUSH_CANDIDATES) -> list[PushCandidate]:
    """Up to ``k`` push candidates from ``belief`` (see the module docstring).

    Returns an empty list, and logs why at INFO level, when no frontier point yields a
    candidate. The same seed gives the same candidates.
    """
    grid = belief.grid
    config.validate(grid.height)
    rng = np.random.default_rng(seed)
    xs, ys, _ = grid.axis_centres()
    p_occ = belief.p_occupied()
    # blocked[x, y, z]: a confident-occupied voxel lies at some y' <= y in column (x, z). The
    # footprint extruded along -y_S to the opening meets an occupied voxel iff it covers a
    # blocked voxel.
    blocked = np.logical_or.accumulate(p_occ >= config.confidence, axis=1)
    likely = np.max(p_occ[:, :, band_layers(grid, config)], axis=2) > config.likely_occupied
    tx, ty = np.nonzero(likely)
    targets = np.column_stack([xs[tx], ys[ty]])
    lower, upper = config.push_area()
    cos_max = np.cos(np.radians(config.max_push_angle_deg))
    cos_min = np.cos(np.radians(config.min_push_angle_deg))
    fi, fj = np.nonzero(start_mask(belief, config))
    rejected = {"gripper hits confident-occupied voxels": 0, "no likely-occupied target": 0,
                "too short after clipping to the shelf": 0}
    candidates = []
    for n in rng.permutation(len(fi)):
        if len(candidates) == k:
            break
        start = np.array([xs[fi[n]], ys[fj[n]], config.push_height])
        if np.any(blocked[tuple(gripper_footprint(grid, (fi[n], fj[n]), start[2]).T)]):
            rejected["gripper hits confident-occupied voxels"] += 1
            continue
        offset = targets - start[:2]
        distance = np.linalg.norm(offset, axis=1)
        ok = ((distance > 1e-9) & (distance <= config.target_radius)
              & (offset[:, 1] >= cos_max * distance - 1e-9)
              & (offset[:, 1] <= cos_min * distance + 1e-9))
        if not np.any(ok):
            rejected["no likely-occupied target"] += 1
            continue
        m = rng.choice(np.flatnonzero(ok))
        direction = np.append(offset[m] / distance[m], 0.0)
        length = min(float(rng.uniform(config.min_length, config.max_length)),
                     _length_in_area(start, direction, lower, upper))
        if length < config.min_length:
            rejected["too short after clipping to the shelf"] += 1
            continue
        candidates.append(PushCandidate.between(start, start + length * direction,
                                                config.standoff,
                                                [*targets[m], config.push_height]))
    if not candidates:
        reasons = ", ".join(f"{v} {k}" for k, v in rejected.items() if v)
        _log.info("no push candidates: %d %s points at the push height%s", len(fi),
                  config.start_points, f" ({reasons})" if reasons else "")
    return candidates


def encode_push(candidate: PushCandidate, grid: VoxelGrid) -> dict[str, np.ndarray]:
    """The push parametrization ζ of a planned candidate, as arrays for a network.

    Returns:
        ``swept``: uint8 [x, y, z], 1 where the robot sweeps the voxel;
        ``start_map`` / ``end_map``: uint8 [x, y, z], one-hot at the start / end voxel;
        ``start_index`` / ``end_index``: int64 (3,) voxel indices [x, y, z];
        ``start_S`` / ``end_S``: float32 (3,) positions, metres, in S.
    """
    if candidate.swept is None:
        raise ValueError("encode_push: the candidate has no swept volume (plan it first)")
    out = {"swept": candidate.swept.astype(np.uint8)}
    for name, p in (("start", candidate.start_S), ("end", candidate.end_S)):
        index, _ = grid.index_of(p)
        index = np.clip(index, 0, np.array(grid.shape) - 1)
        one_hot = np.zeros(grid.shape, np.uint8)
        one_hot[tuple(index)] = 1
        out[f"{name}_map"] = one_hot
        out[f"{name}_index"] = index.astype(np.int64)
        out[f"{name}_S"] = np.asarray(p, np.float32)
    return out


def box_scene_belief(grid: VoxelGrid, box_min_S, box_max_S, confidence: float = 0.9) -> Belief:
    """A belief of one observed box: occupied inside, free in front, unknown behind.

    Voxels inside the box [``box_min_S``, ``box_max_S``] (metres, in S) have p(occ) =
    ``confidence``; voxels in front of it (y below the box's front face) and voxels beside
    and above it are free with p(occ) = 1 - ``confidence``; voxels behind it (its shadow as
    seen from the opening: within the box's x and z range, y beyond its back face) keep the
    prior 0.5. Used by the tests and the push-planning benchmark.
    """
    centres = grid.centres()
    lo, hi = np.asarray(box_min_S, float), np.asarray(box_max_S, float)
    inside = np.all((centres >= lo) & (centres <= hi), axis=-1)
    in_shadow = (np.all((centres[..., [0, 2]] >= lo[[0, 2]]) & (centres[..., [0, 2]] <= hi[[0, 2]]),
                        axis=-1) & (centres[..., 1] > hi[1]))
    belief = Belief.prior(grid)
    evidence = confidence / (1.0 - confidence)
    belief.alpha[inside] = evidence
    free = ~inside & ~in_shadow
    belief.beta[free] = evidence
    return belief
