"""Settles a scene with a short Drake simulation, so that every object rests where physics puts it.

The objects are dropped from :attr:`SettleConfig.drop_height` above their scene poses onto the
shelf (welded at ``X_WS = I``, so W = S here) and simulated by a discrete MultibodyPlant until
every object on the board is slower than the rest tolerances, or :attr:`SettleConfig.max_time`.

Contact is *hydroelastic* (every geometry compliant, by SceneGraph's default proximity
properties): Drake's default point contact gives one contact point per geometry pair, on which
flat-bottomed boxes and cans rock and never come to rest (measured: 0.1-0.5 m/s after 1 s).

Then, in order, an object is removed (and reported with the reason) when it

1. fell off the shelf (its origin is more than :data:`FALLEN_DEPTH` below the board's top),
2. ends outside the compartment's clear interior (widened by
   ``scene_geometry.BOUNDS_TOLERANCE``),
3. is still moving when ``max_time`` is up, or
4. interpenetrates another object by more than ``scene_geometry.PENETRATION_TOLERANCE``
   (hydroelastic contact lets objects sink into each other by a fraction of a millimetre;
   of a deeper pair the higher object is removed).

Removing an object may take away another's support, so after any removal of an object that
was still on the shelf the remaining objects are settled again from their settled poses, up
to :attr:`SettleConfig.max_rounds` rounds in all (removals in the last round are not followed
by another settle). The result passes ``scene_geometry.find_geometry_problems``.
"""

import dataclasses
import time
from collections.abc import Iterable
from typing import NamedTuple

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from msdm_drake.scene.catalog import DEFAULT_CATALOG, Catalog
from msdm_drake.scene.contact import (
    add_contact_plant,
    compliant_scene_graph_config,
    sap_plant_config,
)
from msdm_drake.scene.objects import (
    add_scene_objects,
    object_poses_in_shelf,
    set_object_poses,
)
from msdm_drake.scene.sampler import SamplerConfig, sample_scene
from msdm_drake.scene.scene_file import Scene, SceneObject
from msdm_drake.scene.scene_geometry import (
    BOUNDS_TOLERANCE,
    drop_interpenetrating,
    object_bounds_S,
)
from msdm_drake.scene.shelf import TALL_CLEAR_HEIGHT, WORKSPACE_MIN, add_shelf, workspace_max

#: An object whose origin is this far below the board's top (z in S) has fallen off, metres.
FALLEN_DEPTH = 0.02


@dataclasses.dataclass
class SettleConfig:
    """How a scene is settled.

    Attributes:
        time_step: discrete plant step, seconds.
        drop_height: how far above its scene pose each object starts, metres.
        max_time: most simulated time per round, seconds.
        min_time: least simulated time per round before it may stop, seconds.
        check_interval: simulated time between rest checks, seconds.
        rest_speed: an object rests when the speed of its origin is below this, m/s ...
        rest_angular_speed: ... and its angular speed below this, rad/s.
        hydroelastic_modulus: of every geometry, Pa.
        resolution_hint: hydroelastic mesh resolution of cylinders, metres.
        max_rounds: most settle rounds (see the module docstring).
    """

    time_step: float = 0.002
    drop_height: float = 0.003
    max_time: float = 1.0
    min_time: float = 0.1
    check_interval: float = 0.05
    rest_speed: float = 0.005
    rest_angular_speed: float = 0.05
    hydroelastic_modulus: float = 1e7
    resolution_hint: float = 0.01
    max_rounds: int = 3


@dataclasses.dataclass(frozen=True)
class RemovedObject:
    """An object that settling removed.

    Attributes:
        index: its index in the scene given to :func:`settle_scene`.
        object: it as given (pose before settling).
        reason: why it was removed, one line.
    """

    index: int
    object: SceneObject
    reason: str


@dataclasses.dataclass(frozen=True)
class SettleResult:
    """A settled scene and what settling removed.

    Attributes:
        scene: the remaining objects at their settled poses in S, in their original order.
        removed: the removed objects, in the order they were removed.
        kept: for each object of ``scene``, its index in the scene given.
        sim_time: simulated time over all rounds, seconds.
    """

    scene: Scene
    removed: tuple[RemovedObject, ...]
    kept: tuple[int, ...]
    sim_time: float


def _to_scene_object(obj: SceneObject, X_SO: RigidTransform) -> SceneObject:
    rpy_deg = np.rad2deg(RollPitchYaw(X_SO.rotation()).vector())
    return SceneObject(obj.class_name, tuple(float(v) for v in X_SO.translation()),
                       tuple(float(v) for v in rpy_deg), obj.scale)


def _simulate(scene: Scene, config: SettleConfig, catalog: Catalog, clear_height: float):
    """Drops and simulates the objects; returns (settled scene, moving flags, sim time)."""
    builder = DiagramBuilder()
    plant, _ = add_contact_plant(builder, sap_plant_config(config.time_step),
                                 compliant_scene_graph_config(config.hydroelastic_modulus,
                                                              config.resolution_hint))
    add_shelf(plant, RigidTransform(), clear_height)
    bodies = add_scene_objects(plant, scene, catalog)
    plant.Finalize()
    simulator = Simulator(builder.Build())
    context = plant.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    dropped = Scene(tuple(dataclasses.replace(
        o, xyz=(o.xyz[0], o.xyz[1], o.xyz[2] + config.drop_height)) for o in scene.objects))
    set_object_poses(plant, context, bodies, dropped, RigidTransform())

    def moving() -> np.ndarray:
        flags = []
        for b in bodies:
            V = plant.EvalBodySpatialVelocityInWorld(context, plant.get_body(b))
            on_shelf = plant.EvalBodyPoseInWorld(context, plant.get_body(b)).translation()[2] > (
                -FALLEN_DEPTH)
            flags.append(on_shelf and (np.linalg.norm(V.translational()) > config.rest_speed or
                                       np.linalg.norm(V.rotational()) > config.rest_angular_speed))
        return np.array(flags, dtype=bool)

    t = 0.0
    while t < config.max_time - 1e-9:
        t = min(t + config.check_interval, config.max_time)
        simulator.AdvanceTo(t)
        if t >= config.min_time - 1e-9 and not moving().any():
            break
    poses = object_poses_in_shelf(plant, context, bodies, RigidTransform())
    settled = Scene(tuple(_to_scene_object(o, X) for o, X in zip(scene.objects, poses)))
    return settled, moving(), t


class ShelfExit(NamedTuple):
    """How an object has left the shelf: ``fallen`` (origin more than ``FALLEN_DEPTH`` below
    the board) or else outside the shelf's interior along ``axis`` by ``overshoot_m`` metres."""

    fallen: bool
    axis: str = ""
    overshoot_m: float = 0.0


def shelf_exit(obj: SceneObject, catalog: Catalog = DEFAULT_CATALOG,
               clear_height: float = TALL_CLEAR_HEIGHT) -> ShelfExit | None:
    """None while ``obj`` is on the shelf (within ``BOUNDS_TOLERANCE`` of the interior of a
    compartment ``clear_height`` tall)."""
    if obj.xyz[2] < -FALLEN_DEPTH:
        return ShelfExit(fallen=True)
    lo, hi = object_bounds_S(obj, catalog)
    out = np.maximum(WORKSPACE_MIN - lo, hi - workspace_max(clear_height))
    if np.any(out > BOUNDS_TOLERANCE):
        return ShelfExit(False, "xyz"[int(np.argmax(out))], float(out.max()))
    return None


def _problem(obj: SceneObject, moving: bool, catalog: Catalog, max_time: float,
             clear_height: float) -> str | None:
    """Why a settled object must go (rules 1-3 of the module docstring), or None."""
    left = shelf_exit(obj, catalog, clear_height)
    if left is not None:
        return "fell off the shelf" if left.fallen else (
            f"ended outside the shelf along {left.axis} by {left.overshoot_m * 1000:.0f} mm")
    if moving:
        return f"still moving after {max_time:g} s"
    return None


def settle_scene(scene: Scene, config: SettleConfig | None = None,
                 catalog: Catalog = DEFAULT_CATALOG,
                 clear_height: float = TALL_CLEAR_HEIGHT) -> SettleResult:
    """Settles ``scene`` (poses in S) in a compartment ``clear_height`` tall and removes
    objects that cannot stay (module docstring).

    Returns the settled scene (same name) with every removal and its reason. ``config``
    defaults to ``SettleConfig()``.
    """
    config = SettleConfig() if config is None else config
    kept = list(range(len(scene.objects)))
    current = list(scene.objects)
    removed: list[RemovedObject] = []
    sim_time = 0.0
    for _ in range(config.max_rounds):
        settled, moving, t = _simulate(Scene(tuple(current)), config, catalog, clear_height)
        sim_time += t
        gone = {}
        for k, obj in enumerate(settled.objects):
            reason = _problem(obj, bool(moving[k]), catalog, config.max_time, clear_height)
            if reason is not None:
                gone[k] = reason
        drop_interpenetrating(settled.objects, gone, lambda lower, depth: (
            f"interpenetrated object {kept[lower]} ({settled.objects[lower].class_name}) by "
            f"{depth * 1000:.1f} mm after settling"), catalog)
        for k in sorted(gone):
            removed.append(RemovedObject(kept[k], scene.objects[kept[k]], gone[k]))
        resettle = any(settled.objects[k].xyz[2] >= -FALLEN_DEPTH for k in gone)
        current = [o for k, o in enumerate(settled.objects) if k not in gone]
        kept = [i for k, i in enumerate(kept) if k not in gone]
        if not resettle:
            break
    return SettleResult(Scene(tuple(current), scene.name), tuple(removed), tuple(kept), sim_time)


def sample_settled_scene(kind: str | None, seed: int, n_objects: int | None = None,
                         sampler_config: SamplerConfig | None = None,
                         settle_config: SettleConfig | None = None,
                         catalog: Catalog = DEFAULT_CATALOG,
                         clear_height: float = TALL_CLEAR_HEIGHT) -> SettleResult:
    """:func:`~msdm_drake.scene.sampler.sample_scene`, then :func:`settle_scene`, for a
    compartment ``clear_height`` tall."""
    return settle_scene(sample_scene(kind, seed, n_objects, sampler_config, catalog,
                                     clear_height), settle_config, catalog, clear_height)


def benchmark_sample_and_settle(kind: str = "random", seeds: Iterable[int] = range(5),
                                n_objects: int = 15) -> list[tuple[int, int, float]]:
    """Wall time of :func:`sample_settled_scene` per seed: ``(seed, objects kept, seconds)``."""
    rows = []
    for seed in seeds:
        start = time.perf_counter()
        result = sample_settled_scene(kind, seed, n_objects)
        rows.append((seed, len(result.scene.objects), time.perf_counter() - start))
    return rows
