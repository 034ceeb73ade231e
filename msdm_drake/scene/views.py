"""The finite candidate view set V: wrist-camera poses in front of the shelf opening.

Each view is a camera position on a grid in the shelf frame S in front of the opening
(``y_S < 0``), looking at a point inside the shelf, with the image upright (the camera's x
axis horizontal). A view is kept when a collision-free UR5 inverse-kinematics solution on
the home posture branch puts the camera frame C there (:func:`compute_views`); unreachable
views are dropped with a warning naming them.

IK for all views takes seconds, so :func:`load_views` caches the joint configurations: the
package ships ``default_views.npz`` for the default placement and configuration, and other
placements/configurations are cached under ``$MSDM_CACHE_DIR/views/<key>.npz``, the key being
a hash of everything the solution depends on. On load every cached q is checked by forward
kinematics (camera pose within tolerance) and a clearance query; a view that fails is solved
again.
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

import hashlib
import json
import os
import tempfile
import warnings
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.systems.framework import Context, Diagram, DiagramBuilder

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
_FORMAT = 1
#: IK seeds per view besides the neighbours' solutions, and their spread about Q_HOME, rad.
IK_SEEDS = 12
IK_SEED_SPREAD = 0.6


@dataclass
class ViewSetConfig:
    """The candidate view grid, in the shelf frame S (metres).

    Camera positions are every combination of ``x_S`` × ``y_S`` × ``z_S``. A camera at x_S
    looks at the point ``(target_x_gain · x_S, target_y_S, target_z_S)`` inside the shelf
    (gain < 1 turns side views inwards).

    Attributes:
        min_distance: clearance the IK enforces between every pair of robot / shelf
            geometries, metres.
        position_tolerance: camera position tolerance (half-width of a box), metres.
        angle_tolerance: camera orientation tolerance, rad.
    """

    x_S: list[float] = field(default_factory=lambda: [-0.3, -0.18, -0.06, 0.06, 0.18, 0.3])
    y_S: list[float] = field(default_factory=lambda: [-0.3, -0.15])
    z_S: list[float] = field(default_factory=lambda: [0.1, 0.25, 0.4])
    target_x_gain: float = 1.0
    target_y_S: float = 0.2
    target_z_S: float = 0.2
    min_distance: float = 0.01
    position_tolerance: float = 1e-3
    angle_tolerance: float = 1e-3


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


def view_specs(config: ViewSetConfig) -> list[ViewSpec]:
    """Every requested view of the grid, ordered by y_S, then z_S, then x_S."""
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
    add_shelf(plant, placement.X_WS)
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
    then with :func:`~msdm_drake.scene.robot.ik_seeds`. Failed views are retried while
    others got solved. Unreachable views are left out with a warning.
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
            if q is None:
                failed.append(spec)
            else:
                solved[spec.name] = q
        if len(failed) == len(pending):
            break
        pending = failed
    for spec in pending:
        warnings.warn(f"candidate view {spec.name}: no collision-free IK solution; dropped")
    return {n: q for n, q in solved.items() if only is None or n in only}


def views_cache_file(placement: ShelfPlacement, config: ViewSetConfig) -> Path:
    """The user cache file of the views for ``placement`` and ``config``."""
    return cache_root() / "views" / f"{views_key(placement, config)}.npz"


def views_key(placement: ShelfPlacement, config: ViewSetConfig) -> str:
    """Hash of everything the view solutions depend on."""
    blob = json.dumps({
        "format": _FORMAT,
        "placement": [round(v, 6) for v in placement.xyz],
        "config": asdict(config),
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

    Looks in ``$MSDM_CACHE_DIR/views/<key>.npz``, then :data:`DEFAULT_VIEWS_FILE`; checks
    each cached q with :func:`view_is_reached` and solves views that are missing or fail
    (then writes the user cache). Views no IK solution reaches are dropped with a warning.
    ``model``, when given, must be built for ``placement``.
    """
    model = model or make_kinematic_model(placement)
    key = views_key(placement, config)
    user_file = views_cache_file(placement, config)
    specs = view_specs(config)
    cached = _read(user_file, key) or _read(DEFAULT_VIEWS_FILE, key) or _Cached({}, set())
    solutions = {s.name: cached.solutions[s.name] for s in specs
                 if s.name in cached.solutions
                 and view_is_reached(model, s, cached.solutions[s.name], config)}
    todo = {s.name for s in specs} - set(solutions) - cached.dropped
    for name in sorted(cached.dropped):
        warnings.warn(f"candidate view {name}: no collision-free IK solution; dropped")
    if todo:
        solved = compute_views(placement, config, model, only=todo, known=solutions)
        solutions.update(solved)
        save_views_file(user_file, key, solutions, cached.dropped | (todo - set(solved)))
    kept = [s for s in specs if s.name in solutions]
    q = np.array([solutions[s.name] for s in kept]).reshape(-1, 6)
    return CandidateViews(tuple(s.name for s in kept), q,
                          tuple(model.camera_pose(qk) for qk in q), placement.X_WS)


def write_default_views() -> CandidateViews:
    """Solves the default views from scratch and rewrites :data:`DEFAULT_VIEWS_FILE`.

    Run after changing the robot model, the camera mount, ``Q_HOME``, the default placement
    or :class:`ViewSetConfig`'s defaults:
    ``python -c "from msdm_drake.scene.views import write_default_views as w; w()"``.
    """
    placement, config = ShelfPlacement(), ViewSetConfig()
    model = make_kinematic_model(placement)
    solutions = compute_views(placement, config, model)
    dropped = {s.name for s in view_specs(config)} - set(solutions)
    save_views_file(DEFAULT_VIEWS_FILE, views_key(placement, config), solutions, dropped)
    return load_views(placement, config, model)
