"""Voxelized swept volume of the UR5 + gripper along a joint trajectory, on the shelf grid (S).

Each robot collision geometry G becomes a convex :class:`Primitive` in its own frame:

- a box: its six faces (exact);
- a cylinder: its two caps and its round side (exact);
- a mesh or convex: the convex hull Drake's proximity queries use for it, as a polytope
  that contains the hull and lies within :data:`HULL_TOLERANCE` (2 mm) of it
  (:func:`outer_hull`): 60–120 facets instead of the UR5 links' 140–440, which makes the
  voxelization 2–4 times faster.

A voxel is marked when its **centre** lies inside a geometry at some sampled time. Every
vertical line of voxel centres crosses a convex geometry in one z interval, which is
computed in closed form, for all samples of a geometry at once.

The trajectory is sampled so that no point of any geometry that can touch the workspace box
moves more than half a voxel between consecutive samples: a coarse pass measures, per
interval, the largest displacement of the geometries' bounding vertices (a rigid motion
moves every point of a convex set no more than its farthest-moving vertex), and each
interval is subdivided accordingly. Geometries whose bounding box (grown by the interval's
motion) misses the workspace box are skipped, so the motion outside the shelf costs only
forward kinematics.
"""

from dataclasses import dataclass

import numpy as np
from pydrake.geometry import Box, Convex, Cylinder, Mesh, Role
from pydrake.math import RigidTransform
from pydrake.multibody.tree import BodyIndex
from scipy.spatial import ConvexHull, HalfspaceIntersection

from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.scene.shelf import WORKSPACE_MAX, WORKSPACE_MIN
from msdm_drake.scene.views import KinematicModel

#: Time step of the coarse pass over the trajectory, seconds.
COARSE_DT = 0.05
#: A mesh is voxelized as a polytope that contains its convex hull and lies within this
#: distance of it, metres (:func:`outer_hull`).
HULL_TOLERANCE = 0.002
#: Support directions (a Fibonacci sphere) that :func:`outer_hull` starts from.
INITIAL_DIRECTIONS = 14
#: Geometric tolerance, metres: voxel centres this close to a geometry's boundary are inside.
_EPS = 1e-9


def _fibonacci_directions(count: int) -> np.ndarray:
    """``count`` unit vectors spread evenly over the sphere."""
    i = np.arange(count) + 0.5
    z = 1.0 - 2.0 * i / count
    phi = np.pi * (1.0 + 5.0**0.5) * i
    r = np.sqrt(1.0 - z**2)
    return np.column_stack([r * np.cos(phi), r * np.sin(phi), z])


@dataclass(eq=False)
class Primitive:
    """One convex collision geometry G, in its own frame, rigidly attached to a body B.

    G is the intersection of the half-spaces ``n · p_G + d <= 0`` of ``planes`` and, for a
    cylinder, of the infinite cylinder ``x² + y² <= radius²`` about z_G.

    Attributes:
        name: the geometry's name in the SceneGraph.
        body_index: index of body B in the plant.
        X_BG: (4, 4) pose of G in B, metres.
        planes: (F, 4) outward unit normals n and offsets d, metres.
        radius: the cylinder's radius, metres; None for a polytope.
        vertices_G: (V, 3) points whose convex hull contains G (box corners, the corners of
            a cylinder's bounding box, the outer hull's vertices), metres.
    """

    name: str
    body_index: int
    X_BG: np.ndarray
    planes: np.ndarray
    radius: float | None
    vertices_G: np.ndarray

    def moved(self, X_CB: np.ndarray) -> "Primitive":
        """The same geometry attached to a frame C instead of B, given ``X_CB`` (4, 4)."""
        return Primitive(self.name, self.body_index, X_CB @ self.X_BG, self.planes,
                         self.radius, self.vertices_G)

    def z_intervals(self, X_SG: np.ndarray, x: np.ndarray, y: np.ndarray):
        """Where vertical lines cross G, for N poses at once.

        Args:
            X_SG: (N, 4, 4) poses of G in S.
            x, y: (N, A, B) coordinates in S of the lines, metres.

        Returns:
            (z_low, z_high), each (N, A, B), in S, metres; empty where z_low > z_high.
        """
        R, p = X_SG[:, :3, :3], X_SG[:, :3, 3]
        offset = np.stack([x - p[:, 0, None, None], y - p[:, 1, None, None],
                           np.broadcast_to(-p[:, 2, None, None], x.shape)], axis=-1)
        u = offset @ R[:, None]  # Line points at z_S = 0, in G, (N, A, B, 3).
        v = R[:, 2, :]  # z_S expressed in G, (N, 3).
        n, d = self.planes[:, :3], self.planes[:, 3]
        rate = (v @ n.T)[:, None, None, :]  # rate · z <= bound, (N, 1, 1, F).
        bound = -(u @ n.T + d)
        rising, falling = rate > _EPS, rate < -_EPS
        with np.errstate(divide="ignore", invalid="ignore"):
            z = bound / rate
        low = np.max(np.where(falling, z, -np.inf), axis=-1)
        high = np.min(np.where(rising, z, np.inf), axis=-1)
        outside = np.any(~rising & ~falling & (bound < -_EPS), axis=-1)
        if self.radius is not None:  # (u_x + z v_x)² + (u_y + z v_y)² <= r².
            a = (v[:, 0] ** 2 + v[:, 1] ** 2)[:, None, None]
            b = 2.0 * (u[..., 0] * v[:, None, None, 0] + u[..., 1] * v[:, None, None, 1])
            c = u[..., 0] ** 2 + u[..., 1] ** 2 - self.radius**2
            vertical = a < _EPS  # Axis along z_S: inside for all z or for none.
            disc = b**2 - 4.0 * a * c
            outside |= np.where(vertical, c > _EPS, disc < 0.0)
            root = np.sqrt(np.maximum(disc, 0.0))
            with np.errstate(divide="ignore", invalid="ignore"):
                low = np.where(vertical, low, np.maximum(low, (-b - root) / (2.0 * a)))
                high = np.where(vertical, high, np.minimum(high, (-b + root) / (2.0 * a)))
        return np.where(outside, np.inf, low), np.where(outside, -np.inf, high)


def _box_corners(half: np.ndarray) -> np.ndarray:
    signs = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1], indexing="ij")).reshape(3, -1).T
    return signs * half


def _box_planes(half: np.ndarray) -> np.ndarray:
    return np.column_stack([np.concatenate([np.eye(3), -np.eye(3)]), -np.tile(half, 2)])


def outer_hull(points: np.ndarray, tolerance: float = HULL_TOLERANCE):
    """A polytope with few facets that contains the convex hull of ``points`` (V, 3) and
    lies within ``tolerance`` (metres) of it.

    Starts from the hull's support planes in :data:`INITIAL_DIRECTIONS` directions and adds
    the hull facets that the polytope's farthest vertices violate most, until no vertex
    lies farther than ``tolerance`` outside the hull.

    Returns:
        (planes (F, 4) as ``n · p + d <= 0``, the polytope's vertices (V', 3)).
    """
    facets = ConvexHull(points).equations
    n = _fibonacci_directions(INITIAL_DIRECTIONS)
    planes = np.column_stack([n, -np.max(points @ n.T, axis=0)])
    centre = points.mean(axis=0)
    while True:
        vertices = HalfspaceIntersection(planes, centre).intersections
        violation = vertices @ facets[:, :3].T + facets[:, 3]
        far = np.flatnonzero(violation.max(axis=1) > tolerance)
        if len(far) == 0:
            return planes, vertices
        planes = np.vstack([planes, facets[np.unique(violation[far].argmax(axis=1))]])


def _hull_points(shape) -> np.ndarray:
    surface = shape.GetConvexHull()
    return np.array([surface.vertex(i) for i in range(surface.num_vertices())])


def primitive_from_shape(name: str, body_index: int, X_BG: RigidTransform, shape) -> Primitive:
    """The :class:`Primitive` of a Drake ``Box``, ``Cylinder``, ``Mesh`` or ``Convex``."""
    X = X_BG.GetAsMatrix4()
    if isinstance(shape, Box):
        half = np.asarray(shape.size()) / 2
        return Primitive(name, body_index, X, _box_planes(half), None, _box_corners(half))
    if isinstance(shape, Cylinder):
        r, half_length = shape.radius(), shape.length() / 2
        caps = np.array([[0.0, 0.0, 1.0, -half_length], [0.0, 0.0, -1.0, -half_length]])
        return Primitive(name, body_index, X, caps, r, _box_corners(np.array([r, r, half_length])))
    if isinstance(shape, (Mesh, Convex)):
        planes, vertices = outer_hull(_hull_points(shape))
        return Primitive(name, body_index, X, planes, None, vertices)
    raise TypeError(f"geometry {name}: unsupported shape {type(shape).__name__}")


@dataclass(eq=False)
class RobotGeometry:
    """The robot's collision geometries and the bodies that carry them.

    Attributes:
        primitives: every geometry, as a :class:`Primitive`.
        body_indices: the distinct bodies that carry them.
    """

    primitives: tuple[Primitive, ...]
    body_indices: tuple[int, ...]

    @classmethod
    def from_plant(cls, plant, inspector, model_instance,
                   body_names: tuple[str, ...] | None = None) -> "RobotGeometry":
        """The proximity geometries of ``model_instance`` (optionally only of ``body_names``)."""
        primitives = []
        for body_index in plant.GetBodyIndices(model_instance):
            if body_names is not None and plant.get_body(body_index).name() not in body_names:
                continue
            frame_id = plant.GetBodyFrameIdOrThrow(body_index)
            for geometry_id in inspector.GetGeometries(frame_id, Role.kProximity):
                primitives.append(primitive_from_shape(
                    inspector.GetName(geometry_id), int(body_index),
                    inspector.GetPoseInFrame(geometry_id), inspector.GetShape(geometry_id)))
        return cls(tuple(primitives), tuple(sorted({p.body_index for p in primitives})))


def robot_geometry(model: KinematicModel) -> RobotGeometry:
    """All collision geometries of the UR5 + gripper of ``model``."""
    inspector = model.plant.get_geometry_query_input_port().Eval(model.plant_context).inspector()
    return RobotGeometry.from_plant(model.plant, inspector, model.handles.model_instance)


def _vertices_S(primitive: Primitive, X_SG: np.ndarray) -> np.ndarray:
    """(N, V, 3) bounding vertices in S at the poses ``X_SG`` (N, 4, 4)."""
    return primitive.vertices_G @ X_SG[:, :3, :3].transpose(0, 2, 1) + X_SG[:, None, :3, 3]


def _touches_workspace(low: np.ndarray, high: np.ndarray, margin) -> np.ndarray:
    """Whether boxes [low, high] (..., 3) grown by ``margin`` meet the workspace box."""
    margin = np.asarray(margin)[..., None]
    return (np.all(low <= WORKSPACE_MAX + margin, axis=-1)
            & np.all(high >= WORKSPACE_MIN - margin, axis=-1))


def voxelize(grid: VoxelGrid, primitive: Primitive, X_SG: np.ndarray,
             out: np.ndarray | None = None) -> np.ndarray:
    """Marks the voxels whose centres lie inside ``primitive`` at any of the poses ``X_SG``.

    Args:
        grid: the workspace grid (frame S).
        primitive: the geometry.
        X_SG: (N, 4, 4) or (4, 4) poses of the geometry in S.
        out: bool grid ``grid.shape`` to mark into; a new one when None.

    Returns:
        ``out``.
    """
    if out is None:
        out = np.zeros(grid.shape, bool)
    X_SG = np.asarray(X_SG).reshape(-1, 4, 4)
    h, shape = grid.voxel_size, np.array(grid.shape)
    tol = _EPS / h  # Centres on the boundary are inside.
    vertices = _vertices_S(primitive, X_SG)
    first = np.maximum(np.ceil((vertices.min(1) - WORKSPACE_MIN) / h - 0.5 - tol), 0).astype(int)
    last = np.minimum(np.floor((vertices.max(1) - WORKSPACE_MIN) / h - 0.5 + tol), shape - 1)
    keep = np.all(first <= last, axis=1)
    if not np.any(keep):
        return out
    X_SG, first, last = X_SG[keep], first[keep], last[keep].astype(int)
    size = np.max(last - first + 1, axis=0)  # One window size for all poses.
    ix = first[:, 0, None] + np.arange(size[0])  # (N, A)
    iy = first[:, 1, None] + np.arange(size[1])  # (N, B)
    x = WORKSPACE_MIN[0] + (ix + 0.5) * h
    y = WORKSPACE_MIN[1] + (iy + 0.5) * h
    low, high = primitive.z_intervals(X_SG, np.broadcast_to(x[:, :, None], (len(x), *size[:2])),
                                      np.broadcast_to(y[:, None, :], (len(x), *size[:2])))
    k_low = np.maximum(np.ceil((low - WORKSPACE_MIN[2]) / h - 0.5 - tol), 0)
    k_high = np.minimum(np.floor((high - WORKSPACE_MIN[2]) / h - 0.5 + tol), shape[2] - 1)
    valid = (ix < shape[0])[:, :, None] & (iy < shape[1])[:, None, :] & (k_low <= k_high)
    n, a, b = np.nonzero(valid)
    # Union of the z runs per column: +1 at each run's start, -1 after its end, cumulated
    # over z within the window of all poses.
    lo = first.min(0)
    hi = np.minimum(first.max(0) + size, shape)
    runs = np.zeros((*(hi[:2] - lo[:2]), shape[2] + 1), np.int32)
    cx, cy = ix[n, a] - lo[0], iy[n, b] - lo[1]
    np.add.at(runs, (cx, cy, k_low[n, a, b].astype(int)), 1)
    np.add.at(runs, (cx, cy, k_high[n, a, b].astype(int) + 1), -1)
    out[lo[0]:hi[0], lo[1]:hi[1]] |= np.cumsum(runs, axis=2)[:, :, :-1] > 0
    return out


class _Kinematics:
    """Body poses in S at arm configurations, and the geometries' poses from them."""

    def __init__(self, model: KinematicModel, geometry: RobotGeometry):
        self.model, self.geometry = model, geometry
        self.X_SW = model.X_WS.inverse().GetAsMatrix4()
        self.bodies = [model.plant.get_body(BodyIndex(b)) for b in geometry.body_indices]
        rows = {b: k for k, b in enumerate(geometry.body_indices)}
        self.rows = np.array([rows[p.body_index] for p in geometry.primitives])
        self.X_BG = np.array([p.X_BG for p in geometry.primitives])

    def geometry_poses(self, trajectory, times: np.ndarray) -> np.ndarray:
        """(T, P, 4, 4) poses X_SG of every primitive at ``times``, seconds."""
        plant, context = self.model.plant, self.model.plant_context
        X_SB = np.empty((len(times), len(self.bodies), 4, 4))
        for i, t in enumerate(times):
            self.model.set_q(trajectory.value(t).ravel())
            for j, body in enumerate(self.bodies):
                X_SB[i, j] = plant.EvalBodyPoseInWorld(context, body).GetAsMatrix4()
        X_SB = self.X_SW @ X_SB
        return X_SB[:, self.rows] @ self.X_BG


def swept_volume(model: KinematicModel, geometry: RobotGeometry, trajectory, grid: VoxelGrid,
                 t_range: tuple[float, float] | None = None) -> np.ndarray:
    """Bool grid ``grid.shape`` of the voxels the robot's geometry sweeps along ``trajectory``.

    Args:
        model: the kinematic model whose plant evaluates forward kinematics (its context
            is changed).
        geometry: the geometries to sweep (:func:`robot_geometry` for the whole robot).
        trajectory: a Drake trajectory of the arm configuration q(t), rad.
        grid: the workspace grid (frame S).
        t_range: the time interval to sweep, seconds; the whole trajectory when None.

    Sampling keeps every geometry point's motion between samples below half a voxel.
    """
    t0, t1 = t_range or (trajectory.start_time(), trajectory.end_time())
    kinematics = _Kinematics(model, geometry)
    coarse = np.linspace(t0, t1, max(2, int(np.ceil((t1 - t0) / COARSE_DT)) + 1))
    X_SG = kinematics.geometry_poses(trajectory, coarse)
    motion = np.zeros(len(coarse) - 1)
    touches = np.zeros(len(coarse) - 1, bool)
    for k, primitive in enumerate(geometry.primitives):
        vertices = _vertices_S(primitive, X_SG[:, k])
        step = np.max(np.linalg.norm(np.diff(vertices, axis=0), axis=-1), axis=-1)
        low, high = vertices.min(1), vertices.max(1)
        near = (_touches_workspace(low[:-1], high[:-1], step)
                | _touches_workspace(low[1:], high[1:], step))
        motion = np.where(near, np.maximum(motion, step), motion)
        touches |= near
    half_voxel = grid.voxel_size / 2
    times = [np.linspace(coarse[i], coarse[i + 1], int(np.ceil(motion[i] / half_voxel)) + 1)
             for i in np.flatnonzero(touches)]
    out = np.zeros(grid.shape, bool)
    if not times:
        return out
    fine = np.unique(np.concatenate(times))
    X_SG = kinematics.geometry_poses(trajectory, fine)
    for k, primitive in enumerate(geometry.primitives):
        vertices = _vertices_S(primitive, X_SG[:, k])
        near = _touches_workspace(vertices.min(1), vertices.max(1), 0.0)
        if np.any(near):
            voxelize(grid, primitive, X_SG[near, k], out)
    return out
