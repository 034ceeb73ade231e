"""A planar rigid-body rollout of a push over the objects of a belief: v_a's motion prior.

The corridor prior (``push_prior``) shoves only what stands within 5 cm of the push line,
by one length; on the shelf a push also turns what it touches and shoves its neighbours
(77 % of the columns that truly move lie outside that corridor). This module plays the push
out in the top-down plane instead, with pymunk (Chipmunk2D), on the objects the belief shows:

* **Objects.** A column is occupied where some voxel's p(occupied) reaches ``OBJECT_P``;
  the occupied columns are cut into objects by the top-down map's most likely object class
  (4-connected components per class). Each object is one rigid body of unit-density columns
  (a column weighs its number of occupied voxels), its outline the cells on its border
  (shrunk by ``CELL_GAP`` so that neighbours do not start in contact). Only objects that
  come within ``SIMULATED_RADIUS`` of the fingertip's path are simulated.
* **Gripper.** The footprints of the gripper's collision geometries in push pose (fingers
  and gripper body, ``push_sampler.gripper_primitives_F``; the camera housing rides above
  every object) form one body that follows the commanded fingertip, which enters the shelf
  from the opening along +y_S at ``ENTRY_SPEED`` to the push start, then moves to the push
  end at ``PUSH_SPEED`` (the speeds of the executed push). It follows with a bounded force
  (``PUSHER_FORCE``), so that an object pinned against a wall stops the gripper instead of
  passing through the wall. A geometry touches an object only if the object rises above the
  geometry's lowest point.
* **Board and walls.** Each object slides on the board with Coulomb friction (``BOARD_MU``
  times its weight; the turning friction ``TURN_FRICTION`` times that force times its radius
  of gyration), and the shelf's side and back walls bound the plane. The front is open.

The result is the push's motion field (``object_motion.MotionField``, the same as the true
one): every column an object covers after the rollout takes the content of the column it
came from; a column an object left and no object covers is vacated (``known`` False).

Constants were chosen on the first 160 validation pushes of ``data/pushes_v2`` with the
shipped v_o's beliefs (the archived ``experiments/push_ceiling.py``, git tag
``archive/research-log``; ``PUSHER_FORCE`` was also compared on the 200 new-seed pushes of
``data/pushes_test``, see ``docs/research/pushes.md``), the speeds are the executed push's;
metres in S, arrays in the grid's ``[x, y]`` order, pymunk in centimetres and seconds. A
belief's objects are cut once (``belief_objects``, about 3 ms) for
all its candidate pushes; a rollout then takes about 6 ms on one core of the 2-core CPU.
"""

from __future__ import annotations

import contextlib
import functools
import gc
from dataclasses import dataclass

import numpy as np
import pymunk
from scipy import ndimage

from msdm_drake.learning.object_motion import MotionField
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import top_occupied
from msdm_drake.planning.push_motion import PushMotionConfig
from msdm_drake.planning.push_sampler import R_SF_PUSH, gripper_primitives_F
from msdm_drake.scene.robot import CAMERA_HOUSING

_CM = 100.0

#: p(occupied) from which a voxel makes its column part of an object.
OBJECT_P = 0.5
#: Share of a cell's edge its collision square keeps (neighbouring objects start apart).
CELL_GAP = 0.92
#: Board friction coefficient of every object; g in cm/s^2.
BOARD_MU = 0.5
_GRAVITY_CM = 981.0
#: Turning friction torque: this times the sliding friction force times the radius of gyration.
TURN_FRICTION = 0.3
#: Friction coefficient of object-object, object-gripper and object-wall contacts.
CONTACT_MU = 0.3
#: The gripper follows the commanded fingertip with at most this many times the force that
#: slides every simulated object at once (an object pinned to a wall stops it).
PUSHER_FORCE = 1.0
#: Gripper speed entering the shelf and along the push, cm/s: those of the executed pushes
#: (``PushMotionConfig``'s defaults, which made the push data).
ENTRY_SPEED = PushMotionConfig.entry_speed * _CM
PUSH_SPEED = PushMotionConfig.push_speed * _CM
#: Simulation step, s; solver iterations; settling steps after the push.
TIME_STEP = 1.0 / 60.0
ITERATIONS = 10
SETTLE_STEPS = 30
#: An object moves if its centre moved by this much (cm) or it turned by ``MIN_TURN`` (rad).
MIN_SHIFT = 0.3
MIN_TURN = np.radians(2.0)
#: Only objects with a column within this distance (m) of the fingertip's path are simulated.
SIMULATED_RADIUS = 0.15

#: Wall thickness, cm.
_WALL = 5.0
#: Collision category of the objects; gripper geometry g has category 1 << (g + 2).
_OBJECT = 0b10


@functools.lru_cache(maxsize=1)
def gripper_footprint() -> tuple[tuple[np.ndarray, np.ndarray, float], ...]:
    """Per gripper geometry below the camera housing: its (x, y) lower and upper corners
    relative to the fingertip in push pose and its lowest point's height above the
    fingertip, metres, S axes."""
    R = R_SF_PUSH.matrix()
    boxes = []
    for p in gripper_primitives_F():
        points = (p.vertices_G @ p.X_BG[:3, :3].T + p.X_BG[:3, 3]) @ R.T
        lo, hi = points.min(0), points.max(0)
        if p.name.split("::")[-1] != CAMERA_HOUSING:
            boxes.append((lo[:2], hi[:2], float(lo[2])))
    return tuple(boxes)


def object_blobs(p_occ: np.ndarray, sem_probs: np.ndarray) -> tuple[np.ndarray, int]:
    """The objects of the module docstring: labels (X, Y) int, 0 off any object, 1..n."""
    occupied = (p_occ >= OBJECT_P).any(axis=2)
    cls = sem_probs[..., 1:].argmax(-1)
    labels = np.zeros(occupied.shape, dtype=int)
    n = 0
    for c in np.unique(cls[occupied]):
        blob, k = ndimage.label(occupied & (cls == c))
        labels[blob > 0] = blob[blob > 0] + n
        n += k
    return labels, n


@dataclass(frozen=True)
class BeliefObject:
    """One object of a belief as a rigid body, pymunk units (cm, S axes).

    Attributes:
        mass: its weight, the number of occupied voxels of its columns.
        moment: its moment of inertia about ``centre`` (each column a square of that weight).
        centre: (2,) its centre of mass, cm.
        top: the height of its highest occupied voxel's centre, m.
        boxes: the collision boxes of its border cells (module docstring), each the four
            corners (x, y) in the body frame, cm.
        cells: (N, 2) int, the grid's [x, y] indices of its columns.
    """

    mass: float
    moment: float
    centre: np.ndarray
    top: float
    boxes: tuple
    cells: np.ndarray


@dataclass(frozen=True)
class BeliefObjects:
    """A belief's objects, cut once and shared by all its candidate pushes.

    Attributes:
        labels: (X, Y) int, ``object_blobs``'s labels.
        objects: ``{label: BeliefObject}`` for every label 1..n.
    """

    labels: np.ndarray
    objects: dict


def belief_objects(p_occ: np.ndarray, sem_probs: np.ndarray, grid: VoxelGrid) -> BeliefObjects:
    """The objects (``object_blobs``) of a belief's (X, Y, Z) p(occupied) and (X, Y, K)
    class probabilities as rigid bodies."""
    labels, n = object_blobs(p_occ, sem_probs)
    xs, ys, zs = grid.axis_centres()
    occupied = p_occ >= OBJECT_P
    weight = occupied.sum(axis=2)
    top_index = top_occupied(occupied)
    top = np.where(top_index >= 0, zs[np.maximum(top_index, 0)], 0.0)
    step = grid.voxel_size * _CM
    runs = _border_runs(labels)
    objects = {}
    for k, window in enumerate(ndimage.find_objects(labels, n), start=1):
        inside = labels[window] == k
        cells = np.argwhere(inside) + [window[0].start, window[1].start]
        m = weight[window][inside].astype(float)
        cx, cy = xs[cells[:, 0]] * _CM, ys[cells[:, 1]] * _CM
        centre = np.array([np.average(cx, weights=m), np.average(cy, weights=m)])
        mass = float(m.sum())
        moment = float(np.sum(m * ((cx - centre[0]) ** 2 + (cy - centre[1]) ** 2))
                       + mass * step**2 / 6.0)
        objects[k] = BeliefObject(mass, moment, centre, float(top[window][inside].max()),
                                  _run_boxes(runs.get(k, ()), xs, ys, centre, step), cells)
    return BeliefObjects(labels, objects)


def _border_runs(labels: np.ndarray) -> dict:
    """``{label: [(j, first, last), ...]}``: the runs ``first..last`` along x of each object's
    border cells (a cell with a 4-neighbour off the object) in row j, by row, then by x."""
    padded = np.pad(labels, 1)
    interior = np.ones(labels.shape, dtype=bool)
    for neighbour in (padded[2:, 1:-1], padded[:-2, 1:-1], padded[1:-1, 2:], padded[1:-1, :-2]):
        interior &= neighbour == labels
    border = np.where((labels > 0) & ~interior, labels, 0)
    column = np.pad(border, ((1, 1), (0, 0)))                # (X + 2, Y), 0 around
    changes = column[1:] != column[:-1]                       # (X + 1, Y): a run starts or ends
    runs: dict = {}
    for j in np.flatnonzero(border.any(axis=0)):
        edges = np.flatnonzero(changes[:, j])
        for first, last in zip(edges[:-1], edges[1:] - 1):
            k = int(column[first + 1, j])
            if k:
                runs.setdefault(k, []).append((int(j), int(first), int(last)))
    return runs


def _run_boxes(runs, xs: np.ndarray, ys: np.ndarray, centre: np.ndarray,
               step: float) -> tuple:
    """The body-frame corners (cm) of one box per border run (``_border_runs``), each cell
    shrunk by ``CELL_GAP`` across the run."""
    half = 0.5 * step * CELL_GAP
    boxes = []
    for j, first, last in runs:
        y = ys[j] * _CM - centre[1]
        x0, x1 = xs[first] * _CM - centre[0] - half, xs[last] * _CM - centre[0] + half
        boxes.append(((x0, y - half), (x1, y - half), (x1, y + half), (x0, y + half)))
    return tuple(boxes)


@contextlib.contextmanager
def _without_cyclic_gc():
    """Python's cyclic garbage collector paused: pymunk's bodies and shapes refer to each other,
    and the collections their creation triggers cost a quarter of a rollout."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


@dataclass(frozen=True)
class PlanarRollout:
    """One push played out over a belief's objects.

    Attributes:
        field: the push's motion field (module docstring).
        moved: the labels of the objects it moves (by ``MIN_SHIFT`` or ``MIN_TURN``).
        moved_columns: (X, Y) bool, the columns those objects cover before or after it.
    """

    field: MotionField
    moved: frozenset[int]
    moved_columns: np.ndarray


def rollout_push(objects: BeliefObjects, start: np.ndarray, end: np.ndarray,
                 grid: VoxelGrid) -> PlanarRollout:
    """The planar rollout of the push (module docstring).

    Args:
        objects: the belief's objects before the push, ``belief_objects(...)`` (one belief's
            objects serve all its candidate pushes).
        start, end: (3,) fingertip at the push start and end, m, in S (z: its height).
    """
    xs, ys, _ = grid.axis_centres()
    with _without_cyclic_gc():
        moved = _moved(_simulate(objects, start, end, grid))
        field, moved_columns = _motion_field(objects, moved, xs, ys, grid.voxel_size)
        return PlanarRollout(field, frozenset(moved), moved_columns)


def _simulate(objects: BeliefObjects, start: np.ndarray, end: np.ndarray,
              grid: VoxelGrid) -> dict:
    """The simulated objects after the push: ``{label: (body, centre before, cm)}``."""
    xs, ys, _ = grid.axis_centres()
    space = pymunk.Space()
    space.iterations = ITERATIONS
    _add_walls(space, xs, ys, grid.voxel_size)
    waypoints = (np.array([start[0], ys[0] - 0.5 * grid.voxel_size]), start[:2], end[:2])
    near = _path_distance(xs, ys, waypoints) <= SIMULATED_RADIUS
    bodies = _add_objects(space, objects, near, float(start[2]))
    _push(space, sum(body.mass for body, _ in bodies.values()) or 1.0, waypoints)
    return bodies


def _moved(bodies: dict) -> dict:
    """The bodies (``_simulate``'s) that moved by ``MIN_SHIFT`` or turned by ``MIN_TURN``."""
    return {k: (body, centre) for k, (body, centre) in bodies.items()
            if np.linalg.norm(np.asarray(body.position) - centre) >= MIN_SHIFT
            or abs(body.angle) >= MIN_TURN}


def _add_objects(space: pymunk.Space, objects: BeliefObjects, near: np.ndarray,
                 tip_height: float) -> dict:
    """The objects with a column in ``near`` as bodies with board friction:
    ``{label: (body, centre before the push, cm)}``."""
    labels = objects.labels
    bodies = {}
    for k in np.unique(labels[near & (labels > 0)]):
        o = objects.objects[int(k)]
        body = pymunk.Body(o.mass, o.moment)
        body.position = tuple(o.centre)
        touched_by = sum(1 << (g + 2) for g, (_, _, low) in enumerate(gripper_footprint())
                         if o.top >= tip_height + low)
        shape_filter = pymunk.ShapeFilter(categories=_OBJECT | touched_by,
                                          mask=_OBJECT | touched_by)
        boxes = [pymunk.Poly(body, corners) for corners in o.boxes]
        for box in boxes:
            box.friction = CONTACT_MU
            box.filter = shape_filter
        space.add(body, *boxes)
        _add_board_friction(space, body, o.mass, o.moment)
        bodies[int(k)] = (body, o.centre)
    return bodies


def _push(space: pymunk.Space, total_mass: float, waypoints) -> None:
    """Drive the gripper through ``waypoints`` (m, in S: the opening, the push start and the
    push end) at ``ENTRY_SPEED``, then ``PUSH_SPEED``, and let the objects settle."""
    target = pymunk.Body(body_type=pymunk.Body.KINEMATIC)       # the commanded fingertip
    pusher = pymunk.Body(total_mass, float("inf"))             # the gripper, never turning
    grip = pymunk.PivotJoint(target, pusher, (0.0, 0.0), (0.0, 0.0))
    grip.max_force = PUSHER_FORCE * BOARD_MU * total_mass * _GRAVITY_CM
    space.add(target, pusher, grip)
    for g, (lo, hi, _) in enumerate(gripper_footprint()):
        lo, hi = lo * _CM, hi * _CM
        box = pymunk.Poly(pusher, [(lo[0], lo[1]), (hi[0], lo[1]), (hi[0], hi[1]),
                                   (lo[0], hi[1])])
        box.friction = CONTACT_MU
        box.filter = pymunk.ShapeFilter(categories=1 << (g + 2), mask=1 << (g + 2))
        space.add(box)
    target.position = pusher.position = tuple(waypoints[0] * _CM)
    for a, b, speed in zip(waypoints[:-1], waypoints[1:], (ENTRY_SPEED, PUSH_SPEED)):
        length = np.linalg.norm(b - a) * _CM
        grip.max_bias = 2.0 * speed
        if length > 1e-6:
            target.velocity = tuple((b - a) * _CM / length * speed)
            for _ in range(int(np.ceil(length / speed / TIME_STEP))):
                space.step(TIME_STEP)
        target.position = tuple(b * _CM)
    target.velocity = (0.0, 0.0)
    for _ in range(SETTLE_STEPS):
        space.step(TIME_STEP)


def _path_distance(xs: np.ndarray, ys: np.ndarray, waypoints) -> np.ndarray:
    """(X, Y) distance, m, from each column centre to the fingertip's path."""
    p = np.stack(np.meshgrid(xs, ys, indexing="ij"), axis=-1)
    distance = np.full(p.shape[:2], np.inf)
    for a, b in zip(waypoints[:-1], waypoints[1:]):
        ab = b - a
        t = np.clip(((p - a) @ ab) / max(float(ab @ ab), 1e-12), 0.0, 1.0)
        distance = np.minimum(distance, np.linalg.norm(p - a - t[..., None] * ab, axis=-1))
    return distance


def _add_walls(space: pymunk.Space, xs: np.ndarray, ys: np.ndarray, voxel: float) -> None:
    """The shelf's side and back walls, ``_WALL`` thick outside the workspace."""
    x0, x1 = (xs[0] - 0.5 * voxel) * _CM, (xs[-1] + 0.5 * voxel) * _CM
    y0, y1 = (ys[0] - 0.5 * voxel) * _CM, (ys[-1] + 0.5 * voxel) * _CM
    t = _WALL
    for lx, ly, hx, hy in ((x0 - t, y0 - 50.0, x0, y1 + t), (x1, y0 - 50.0, x1 + t, y1 + t),
                           (x0 - t, y1, x1 + t, y1 + t)):
        wall = pymunk.Poly(space.static_body, [(lx, ly), (hx, ly), (hx, hy), (lx, hy)])
        wall.friction = CONTACT_MU
        space.add(wall)


def _add_board_friction(space: pymunk.Space, body: pymunk.Body, mass: float,
                        moment: float) -> None:
    """Coulomb friction with the board: velocity constraints to the static body whose force
    and torque are capped (no position correction)."""
    force = BOARD_MU * mass * _GRAVITY_CM
    slide = pymunk.PivotJoint(space.static_body, body, (0.0, 0.0), (0.0, 0.0))
    turn = pymunk.GearJoint(space.static_body, body, 0.0, 1.0)
    slide.max_bias = turn.max_bias = 0.0
    slide.max_force = force
    turn.max_force = TURN_FRICTION * force * np.sqrt(moment / mass)
    space.add(slide, turn)


def _motion_field(objects: BeliefObjects, moved: dict, xs: np.ndarray, ys: np.ndarray,
                  voxel: float) -> tuple[MotionField, np.ndarray]:
    """Every column a moved object (``_moved``'s) covers takes the content of its preimage's
    column; also the (X, Y) columns the moved objects cover before or after the push."""
    labels = objects.labels
    displacement = np.zeros(labels.shape + (2,), dtype=np.float32)
    covered = np.zeros(labels.shape, dtype=bool)
    left = np.zeros(labels.shape, dtype=bool)
    for k, (body, centre) in moved.items():
        shift = np.asarray(body.position) - centre
        cells = objects.objects[k].cells
        c, s = np.cos(body.angle), np.sin(body.angle)
        before = centre / _CM
        window = _destination_window(cells, c, s, before, shift / _CM, xs, ys, voxel)
        px, py = np.meshgrid(xs[window[0]], ys[window[1]], indexing="ij")
        qx, qy = px - before[0] - shift[0] / _CM, py - before[1] - shift[1] / _CM
        bx, by = c * qx + s * qy + before[0], -s * qx + c * qy + before[1]
        i = np.round((bx - xs[0]) / voxel).astype(int)
        j = np.round((by - ys[0]) / voxel).astype(int)
        on_grid = (i >= 0) & (i < len(xs)) & (j >= 0) & (j < len(ys))
        hit = np.zeros(px.shape, dtype=bool)
        hit[on_grid] = labels[i[on_grid], j[on_grid]] == k
        displacement[window][hit] = np.stack(((px - bx)[hit], (py - by)[hit]), axis=-1)
        covered[window] |= hit
        left[cells[:, 0], cells[:, 1]] = True
    return MotionField(displacement, ~(left & ~covered)), left | covered


def _destination_window(cells: np.ndarray, c: float, s: float, before: np.ndarray,
                        shift: np.ndarray, xs: np.ndarray, ys: np.ndarray,
                        voxel: float) -> tuple[slice, slice]:
    """The (X, Y) index window that holds every column an object (its ``cells``) covers once
    turned by the angle of cosine ``c`` and sine ``s`` about ``before`` and moved by ``shift``
    (m): its cells' new centres' bounds, two cells wider on each side."""
    dx, dy = xs[cells[:, 0]] - before[0], ys[cells[:, 1]] - before[1]
    nx, ny = c * dx - s * dy + before[0] + shift[0], s * dx + c * dy + before[1] + shift[1]
    window = []
    for new, axis in ((nx, xs), (ny, ys)):
        lo = int(np.floor((new.min() - axis[0]) / voxel)) - 2
        hi = int(np.ceil((new.max() - axis[0]) / voxel)) + 3
        window.append(slice(max(lo, 0), max(min(hi, len(axis)), 0)))
    return tuple(window)
