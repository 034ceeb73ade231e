"""The finite candidate view set V: wrist-camera poses in front of the shelf opening.

Each view is a camera position in the shelf frame S in front of the opening (``y_S < 0``),
looking at a point inside the shelf, with the image upright (the camera's x axis
horizontal). Two layouts (:attr:`ViewSetConfig.layout`):

- ``grid``: every combination of ``x_S`` × ``y_S`` × ``z_S``, each camera looking at
  ``(target_x_gain · x_S, target_y_S, target_z_S)`` (36 views, up to 0.40 m above the board).
- ``arrays``: the authors' camera arrays (``shelf_gym``'s ``map_collection.py``): one curved
  ``array_grid`` sheet of cameras per aim point ``(x, array_target_y_S, array_target_z_S)``
  for x in ``array_target_x`` (theirs: three 10 × 10 sheets aimed at x = -0.3, 0, +0.3).
  Column i, row j of a sheet (u, v = i, j scaled to [-1, 1]) sits at
  ``x_S = 0.225 u + 9 sin(0.0125 u)`` (±0.34 m), ``z_S = target_z + 0.1 v`` (the cameras
  5-25 cm above the board at the default aim 0.15 m), and
  ``y_S = target_y - 0.45 - 0.1 sin(π i / (n-1)) sin(π j / (n-1))``: 0.45 m before the aim
  point at the sheet's edges, 0.55 m at its middle. The sheets differ only in where their
  cameras look, so their pitch stays within ±12.5° and their yaw reaches ≈ 55°.

A view is kept when a collision-free UR5 inverse-kinematics solution on
the home posture branch puts the camera frame C there (:func:`compute_views`); unreachable
views are dropped with a warning naming them.

IK for all views takes seconds (the 300 array views: ~2 min), so :func:`load_views` caches
the joint configurations: the package ships ``default_views.npz`` and ``array_views.npz`` for
the default placement with the default grid and the default arrays, and other
placements/configurations are cached under ``$MSDM_CACHE_DIR/views/<key>.npz``, the key being
a hash of everything the solution depends on. On load every cached q is checked by forward
kinematics (camera pose within tolerance) and a clearance query; a view that fails is solved
again.
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

import hashlib
import json
import math
import os
import tempfile
import warnings
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.systems.framework import Context, Diagram, DiagramBuilder

from msdm_drake.errors import MsdmError
from msdm_drake.scene.robot import (
    MODEL_VERSION,
    Q_HOME,
    X_TOOL0_CAMERA,
    Ur5Handles,
    add_ur5_with_gripper,
    cache_root,
    ik_seeds,
    solve_frame_ik,
)
from msdm_drake.scene.shelf import ShelfPlacement, add_shelf

#: The package's cached views for the default placement and :class:`ViewSetConfig`.
DEFAULT_VIEWS_FILE = Path(__file__).with_name("default_views.npz")
#: The package's cached views for the default placement and the default ``arrays`` layout.
ARRAY_VIEWS_FILE = Path(__file__).with_name("array_views.npz")
_FORMAT = 1
#: IK seeds per view besides the neighbours' solutions, and their spread about Q_HOME, rad.
IK_SEEDS = 12
IK_SEED_SPREAD = 0.6


#: View layouts (module docstring).
VIEW_LAYOUTS = ("grid", "arrays")
#: The authors' camera sheets: half their width's linear spread, their bow (the sheet's
#: radius, m, and the angle it spans at an edge, rad), distance from the aim point at an edge
#: and the extra depth of the middle, half their height, metres.
_SHEET_HALF_WIDTH = 0.225
_SHEET_RADIUS, _SHEET_EDGE_ANGLE = 9.0, 0.0125
_SHEET_DISTANCE, _SHEET_DOME = 0.45, 0.1
_SHEET_HALF_HEIGHT = 0.1


@dataclass
class ViewSetConfig:
    """The candidate views, in the shelf frame S (metres; module docstring).

    ``grid`` layout: camera positions are every combination of ``x_S`` × ``y_S`` × ``z_S``; a
    camera at x_S looks at the point ``(target_x_gain · x_S, target_y_S, target_z_S)`` inside
    the shelf (gain < 1 turns side views inwards).

    ``arrays`` layout: one ``array_grid`` = [columns, rows] sheet per aim point
    ``(x, array_target_y_S, array_target_z_S)``, x in ``array_target_x``.

    Attributes:
        min_distance: clearance the IK enforces between every pair of robot / shelf
            geometries, metres.
        position_tolerance: camera position tolerance (half-width of a box), metres.
        angle_tolerance: camera orientation tolerance, rad.
    """

    layout: str = "grid"
    x_S: list[float] = field(default_factory=lambda: [-0.3, -0.18, -0.06, 0.06, 0.18, 0.3])
    y_S: list[float] = field(default_factory=lambda: [-0.3, -0.15])
    z_S: list[float] = field(default_factory=lambda: [0.1, 0.25, 0.4])
    target_x_gain: float = 1.0
    target_y_S: float = 0.2
    target_z_S: float = 0.2
    min_distance: float = 0.01
    position_tolerance: float = 1e-3
    angle_tolerance: float = 1e-3
    array_target_x: list[float] = field(default_factory=lambda: [-0.3, 0.0, 0.3])
    array_target_y_S: float = 0.25
    array_target_z_S: float = 0.15
    array_grid: list[int] = field(default_factory=lambda: [10, 10])

    def validate(self) -> None:
        """Raise :class:`MsdmError` naming the first setting out of its range."""
        if self.layout not in VIEW_LAYOUTS:
            raise MsdmError(f"station.views.layout must be one of {', '.join(VIEW_LAYOUTS)}, "
                            f"got {self.layout!r}")
        if self.layout == "arrays":
            if len(self.array_grid) != 2 or min(self.array_grid) < 2 or max(
                    self.array_grid) > 50:
                raise MsdmError(f"station.views.array_grid must be [columns, rows], each 2 to "
                                f"50, got {self.array_grid}")
            if not self.array_target_x:
                raise MsdmError("station.views.array_target_x must name at least one aim "
                                "point")
        elif not (self.x_S and self.y_S and self.z_S):
            raise MsdmError("station.views: x_S, y_S and z_S must each hold a value")

    def key_fields(self) -> dict:
        """The settings the views depend on: the grid's own for ``grid`` (so that a grid's
        cache key is what it was before the arrays existed), every one for ``arrays``."""
        fields = asdict(self)
        if self.layout == "grid":
            for name in ("layout", "array_target_x", "array_target_y_S", "array_target_z_S",
                         "array_grid"):
                fields.pop(name)
        return fields


@dataclass(frozen=True)
class ViewSpec:
    """A requested view: its name and camera pose X_SC (Drake camera axes)."""

    name: str
    X_SC: RigidTransform


@dataclass(frozen=True)
class CandidateViews:
    """The reachable candidate views, in a fixed order (index k = view k).

    Attributes:
        names: view names, ``x<x_S>_y<y_S>_z<z_S>`` in centimetres.
        q: [V, 6] arm joint configurations, rad (joint order of ``UR5_JOINT_NAMES``).
        X_WC: camera poses in W that the configurations reach (forward kinematics).
        X_WS: the shelf pose the views were solved for.
    """

    names: tuple[str, ...]
    q: np.ndarray
    X_WC: tuple[RigidTransform, ...]
    X_WS: RigidTransform

    def __len__(self) -> int:
        return len(self.names)

    def X_SC(self, k: int) -> RigidTransform:
        """Camera pose of view ``k`` in the shelf frame S."""
        return self.X_WS.inverse().multiply(self.X_WC[k])

    def pitch_yaw_deg(self, k: int) -> tuple[float, float]:
        """View ``k``'s optical axis z_C in S as pitch (above the board's plane, + up) and
        yaw (from +y_S, into the shelf, towards +x_S), degrees."""
        d = self.X_SC(k).rotation().col(2)
        return (math.degrees(math.asin(np.clip(d[2], -1.0, 1.0))),
                math.degrees(math.atan2(d[0], d[1])))


def look_at(p_S, target_S) -> RigidTransform:
    """Camera pose X_SC at ``p_S`` with z_C towards ``target_S`` and x_C horizontal.

    The image is upright: y_C (image down) has a negative z_S component.
    """
    z = np.asarray(target_S, float) - np.asarray(p_S, float)
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    return RigidTransform(RotationMatrix(np.column_stack([x, np.cross(z, x), z])),
                          np.asarray(p_S, float))


def _sheet(n: int, k: int) -> float:
    """Index k of n scaled to [-1, 1]."""
    return 2.0 * k / (n - 1) - 1.0


def array_specs(config: ViewSetConfig) -> list[ViewSpec]:
    """The views of the ``arrays`` layout: sheet by sheet (aim point order), column by
    column, row by row; named ``a<sheet>_c<column>_r<row>``."""
    columns, rows = config.array_grid
    specs = []
    for a, x_target in enumerate(config.array_target_x):
        target = (x_target, config.array_target_y_S, config.array_target_z_S)
        for i in range(columns):
            u = _sheet(columns, i)
            x = _SHEET_HALF_WIDTH * u + _SHEET_RADIUS * np.sin(_SHEET_EDGE_ANGLE * u)
            for j in range(rows):
                v = _sheet(rows, j)
                dome = np.sin(np.pi * i / (columns - 1)) * np.sin(np.pi * j / (rows - 1))
                y = config.array_target_y_S - _SHEET_DISTANCE - _SHEET_DOME * dome
                z = (config.array_target_z_S + _SHEET_HALF_HEIGHT * v
                     - _SHEET_RADIUS * (1.0 - np.cos(_SHEET_EDGE_ANGLE * v)))
                specs.append(ViewSpec(f"a{a}_c{i}_r{j}", look_at((x, y, z), target)))
    return specs


def view_specs(config: ViewSetConfig) -> list[ViewSpec]:
    """Every requested view: ``grid`` ordered by y_S, then z_S, then x_S; ``arrays`` by
    :func:`array_specs`."""
    if config.layout == "arrays":
        return array_specs(config)
    specs = []
    for y in config.y_S:
        for z in config.z_S:
            for x in config.x_S:
                target = (config.target_x_gain * x, config.target_y_S, config.target_z_S)
                name = f"x{round(x * 100):+d}_y{round(y * 100):+d}_z{round(z * 100):+d}"
                specs.append(ViewSpec(name, look_at((x, y, z), target)))
    return specs


@dataclass
class KinematicModel:
    """UR5 + gripper + shelf (no objects) in a continuous plant, for IK and checks."""

    diagram: Diagram
    context: Context
    plant: MultibodyPlant
    plant_context: Context
    handles: Ur5Handles
    X_WS: RigidTransform

    def set_q(self, q: np.ndarray) -> None:
        """Sets the arm configuration, rad."""
        self.plant.SetPositions(self.plant_context, self.handles.model_instance, q)

    def camera_pose(self, q: np.ndarray) -> RigidTransform:
        """X_WC at arm configuration ``q``."""
        self.set_q(q)
        return self.handles.camera.CalcPoseInWorld(self.plant_context)

    def clearance(self, q: np.ndarray, max_distance: float = 0.05) -> float:
        """Smallest signed distance between unfiltered geometry pairs at ``q``, metres.

        Pairs farther apart than ``max_distance`` are ignored (then returns
        ``max_distance``).
        """
        self.set_q(q)
        query = self.plant.get_geometry_query_input_port().Eval(self.plant_context)
        pairs = query.ComputeSignedDistancePairwiseClosestPoints(max_distance)
        return min([p.distance for p in pairs], default=max_distance)


def make_kinematic_model(placement: ShelfPlacement = ShelfPlacement()) -> KinematicModel:
    """Builds the arm + shelf model for ``placement`` (~0.1 s)."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
    handles = add_ur5_with_gripper(plant, scene_graph)
    add_shelf(plant, placement.X_WS, placement.clear_height)
    plant.Finalize()
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    model = KinematicModel(diagram, context, plant, plant.GetMyContextFromRoot(context),
                           handles, placement.X_WS)
    model.set_q(handles.q_home)
    return model


def _solve_view(model: KinematicModel, X_WC: RigidTransform, seeds, config: ViewSetConfig):
    return solve_frame_ik(model.plant, model.plant_context, model.handles,
                          model.handles.camera, X_WC, seeds,
                          position_tolerance=config.position_tolerance,
                          angle_tolerance=config.angle_tolerance,
                          min_distance=config.min_distance)


def compute_views(
    placement: ShelfPlacement = ShelfPlacement(),
    config: ViewSetConfig = ViewSetConfig(),
    model: KinematicModel | None = None,
    only: set[str] | None = None,
    known: dict[str, np.ndarray] | None = None,
) -> dict[str, np.ndarray]:
    """Solves IK for the views (all, or the names in ``only``); returns name -> q.

    ``model``, when given, must be built for ``placement``.

    Views are solved outwards from the one nearest the home camera pose; each is seeded
    with the solutions of its three nearest solved neighbours (``known`` ones included),
    then with :func:`~msdm_drake.scene.robot.ik_seeds`. A solution counts only if
    :func:`view_is_reached` accepts it. Failed views are retried while others got solved.
    Unreachable views are left out with a warning.
    """
    model = model or make_kinematic_model(placement)
    specs = [s for s in view_specs(config) if only is None or s.name in only]
    p_home = placement.X_WS.inverse().multiply(model.camera_pose(Q_HOME)).translation()
    specs.sort(key=lambda s: float(np.linalg.norm(s.X_SC.translation() - p_home)))
    solved = dict(known or {})
    positions = {s.name: s.X_SC.translation() for s in view_specs(config)}
    pending = specs
    while pending:  # Retry failures while newly solved neighbours give new seeds.
        failed = []
        for spec in pending:
            p = spec.X_SC.translation()
            near = sorted(solved, key=lambda n: float(np.linalg.norm(positions[n] - p)))[:3]
            seeds = [solved[n] for n in near] + ik_seeds(IK_SEEDS, spread=IK_SEED_SPREAD)
            q = _solve_view(model, placement.X_WS.multiply(spec.X_SC), seeds, config)
            # The solver may end a little outside its tolerances; such a q would fail the
            # check on every load and be solved again each time.
            if q is None or not view_is_reached(model, spec, q, config):
                failed.append(spec)
            else:
                solved[spec.name] = q
        if len(failed) == len(pending):
            break
        pending = failed
    if pending:
        names = ", ".join(sorted(s.name for s in pending))
        warnings.warn(f"{len(pending)} candidate views have no collision-free IK solution and "
                      f"are dropped: {names}")
    return {n: q for n, q in solved.items() if only is None or n in only}


def views_cache_file(placement: ShelfPlacement, config: ViewSetConfig) -> Path:
    """The user cache file of the views for ``placement`` and ``config``."""
    return cache_root() / "views" / f"{views_key(placement, config)}.npz"


def views_key(placement: ShelfPlacement, config: ViewSetConfig) -> str:
    """Hash of everything the view solutions depend on."""
    blob = json.dumps({
        "format": _FORMAT,
        "placement": [round(v, 6) for v in placement.xyz],
        "clear_height": round(placement.clear_height, 6),
        "config": config.key_fields(),
        "X_tool0_C": np.round(X_TOOL0_CAMERA.GetAsMatrix4(), 6).tolist(),
        "q_home": np.round(Q_HOME, 6).tolist(),
        "robot": MODEL_VERSION,
    }, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


@dataclass
class _Cached:
    """A views file's content: solutions by name, and the names known to be unreachable."""

    solutions: dict[str, np.ndarray]
    dropped: set[str]


def _read(path: Path, key: str) -> _Cached | None:
    try:
        with np.load(path) as data:
            if str(data["key"]) != key:
                return None
            return _Cached({str(n): np.array(q) for n, q in zip(data["names"], data["q"])},
                           {str(n) for n in data["dropped"]})
    except (OSError, KeyError, ValueError):
        return None


def save_views_file(path: Path, key: str, solutions: dict[str, np.ndarray],
                    dropped: set[str]) -> None:
    """Writes ``name -> q``, the dropped names and the key, atomically (safe with
    concurrent writers)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    names = sorted(solutions)
    fd, tmp = tempfile.mkstemp(prefix=".views-", suffix=".npz", dir=path.parent)
    with os.fdopen(fd, "wb") as f:
        np.savez(f, key=np.array(key), names=np.array(names, dtype=str),
                 q=np.array([solutions[n] for n in names]).reshape(-1, 6),
                 dropped=np.array(sorted(dropped), dtype=str))
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


def view_is_reached(model: KinematicModel, spec: ViewSpec, q: np.ndarray,
                    config: ViewSetConfig) -> bool:
    """Whether ``q`` puts the camera at the view (within twice the IK tolerances) with at
    least half the IK clearance."""
    X_error = model.camera_pose(q).InvertAndCompose(model.X_WS.multiply(spec.X_SC))
    return bool(np.linalg.norm(X_error.translation()) <= 2 * np.sqrt(3) * config.position_tolerance
                and X_error.rotation().ToAngleAxis().angle() <= 2 * config.angle_tolerance
                and model.clearance(q, config.min_distance) >= 0.5 * config.min_distance)


def load_views(
    placement: ShelfPlacement = ShelfPlacement(),
    config: ViewSetConfig = ViewSetConfig(),
    model: KinematicModel | None = None,
) -> CandidateViews:
    """The reachable candidate views for ``placement``, from a cache when possible.

    Looks in ``$MSDM_CACHE_DIR/views/<key>.npz``, then in the package's files
(:data:`DEFAULT_VIEWS_FILE`, :data:`ARRAY_VIEWS_FILE`); checks
    each cached q with :func:`view_is_reached` and solves views that are missing or fail
    (then writes the user cache). Views no IK solution reaches are dropped, with one warning
    when they are solved (the cache remembers them, and later loads drop them silently).
    ``model``, when given, must be built for ``placement``.
    """
    model = model or make_kinematic_model(placement)
    key = views_key(placement, config)
    user_file = views_cache_file(placement, config)
    specs = view_specs(config)
    cached = (_read(user_file, key) or _read(DEFAULT_VIEWS_FILE, key)
              or _read(ARRAY_VIEWS_FILE, key) or _Cached({}, set()))
    solutions = {s.name: cached.solutions[s.name] for s in specs
                 if s.name in cached.solutions
                 and view_is_reached(model, s, cached.solutions[s.name], config)}
    todo = {s.name for s in specs} - set(solutions) - cached.dropped
    if todo:
        solved = compute_views(placement, config, model, only=todo, known=solutions)
        solutions.update(solved)
        save_views_file(user_file, key, solutions, cached.dropped | (todo - set(solved)))
    kept = [s for s in specs if s.name in solutions]
    q = np.array([solutions[s.name] for s in kept]).reshape(-1, 6)
    return CandidateViews(tuple(s.name for s in kept), q,
                          tuple(model.camera_pose(qk) for qk in q), placement.X_WS)


def write_shipped_views() -> list[CandidateViews]:
    """Solves the package's views from scratch and rewrites :data:`DEFAULT_VIEWS_FILE` (the
    default grid) and :data:`ARRAY_VIEWS_FILE` (the default arrays).

    Run after changing the robot model, the camera mount, ``Q_HOME``, the default placement
    or :class:`ViewSetConfig`'s defaults:
    ``python -c "from msdm_drake.scene.views import write_shipped_views as w; w()"``.
    """
    placement = ShelfPlacement()
    model = make_kinematic_model(placement)
    out = []
    for path, config in ((DEFAULT_VIEWS_FILE, ViewSetConfig()),
                         (ARRAY_VIEWS_FILE, ViewSetConfig(layout="arrays"))):
        solutions = compute_views(placement, config, model)
        dropped = {s.name for s in view_specs(config)} - set(solutions)
        save_views_file(path, views_key(placement, config), solutions, dropped)
        out.append(load_views(placement, config, model))
    return out
