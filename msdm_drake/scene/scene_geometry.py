"""Geometric validity of a scene: every object inside the shelf, no two interpenetrating."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import DiagramBuilder

from msdm_drake.errors import MsdmError
from msdm_drake.scene.catalog import DEFAULT_CATALOG, Catalog, ObjectClass
from msdm_drake.scene.objects import Scene, SceneObject, add_scene_objects, set_object_poses
from msdm_drake.scene.shelf import TALL_CLEAR_HEIGHT, WORKSPACE_MIN, workspace_max

#: Slack on the shelf bounds, metres (objects may touch walls and board).
BOUNDS_TOLERANCE = 0.002
#: Penetration depth above which two objects interpenetrate, metres.
PENETRATION_TOLERANCE = 0.001


def hull_points_O(cls: ObjectClass, scale: float = 1.0, n_circle: int = 32) -> np.ndarray:
    """Points on the outer surface that bound the object (box corners, cylinder rims), in O."""
    if cls.mesh is not None:
        import trimesh

        return np.asarray(trimesh.load(cls.mesh, force="mesh").vertices) * scale
    pts = []
    angles = np.linspace(0, 2 * np.pi, n_circle, endpoint=False)
    for p in cls.scaled_parts(scale):
        c, (dx, dy, dz) = np.asarray(p.xyz), p.size
        if p.kind == "box":
            offs = np.array([[sx * dx, sy * dy, sz * dz] for sx in (-.5, .5) for sy in (-.5, .5)
                             for sz in (-.5, .5)])
        else:
            ring = np.stack([dx / 2 * np.cos(angles), dx / 2 * np.sin(angles)], axis=1)
            offs = np.concatenate([np.c_[ring, np.full(n_circle, -dz / 2)],
                                   np.c_[ring, np.full(n_circle, dz / 2)]])
        pts.append(c + offs)
    return np.concatenate(pts)


def object_bounds_S(obj: SceneObject, catalog: Catalog = DEFAULT_CATALOG):
    """Axis-aligned bounds (lower, upper) of an object in S, metres."""
    cls = catalog.by_name(obj.class_name)
    p_S = obj.X_SO.multiply(hull_points_O(cls, obj.scale).T).T
    return p_S.min(axis=0), p_S.max(axis=0)


def find_geometry_problems(scene: Scene, catalog: Catalog = DEFAULT_CATALOG,
                           clear_height: float = TALL_CLEAR_HEIGHT) -> list[str]:
    """Every geometric problem of the scene in a compartment ``clear_height`` tall, one
    message each (empty when valid)."""
    problems = []
    top = workspace_max(clear_height)
    for i, obj in enumerate(scene.objects):
        lo, hi = object_bounds_S(obj, catalog)
        below, above = WORKSPACE_MIN - lo, hi - top
        if np.any(below > BOUNDS_TOLERANCE) or np.any(above > BOUNDS_TOLERANCE):
            axis = "xyz"[int(np.argmax(np.maximum(below, above)))]
            problems.append(f"{scene.describe(i)}: outside the shelf along {axis} "
                            f"(extends over [{lo.round(3).tolist()}, {hi.round(3).tolist()}] m)")
    for i, j, depth in penetrating_pairs(scene, catalog):
        problems.append(f"{scene.describe(i)} and {scene.describe(j)}: interpenetrate by "
                        f"{depth * 1000:.1f} mm")
    return problems


def penetrating_pairs(scene: Scene, catalog: Catalog = DEFAULT_CATALOG):
    """Pairs ``(i, j, depth)`` of objects that interpenetrate by more than the tolerance."""
    if len(scene.objects) < 2:
        return []
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
    bodies = add_scene_objects(plant, scene, catalog)
    plant.Finalize()
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyContextFromRoot(context)
    set_object_poses(plant, plant_context, bodies, scene, RigidTransform())
    query = plant.get_geometry_query_input_port().Eval(plant_context)
    inspector = query.inspector()
    body_to_object = {b: i for i, b in enumerate(bodies)}
    worst: dict[tuple[int, int], float] = {}
    for pair in query.ComputePointPairPenetration():
        a = plant.GetBodyFromFrameId(inspector.GetFrameId(pair.id_A)).index()
        b = plant.GetBodyFromFrameId(inspector.GetFrameId(pair.id_B)).index()
        if pair.depth > PENETRATION_TOLERANCE:
            key = tuple(sorted((body_to_object[a], body_to_object[b])))
            worst[key] = max(worst.get(key, 0.0), pair.depth)
    return [(i, j, d) for (i, j), d in sorted(worst.items())]


def drop_interpenetrating(objects: Sequence[SceneObject], gone: dict[int, str],
                          reason: Callable[[int, float], str],
                          catalog: Catalog = DEFAULT_CATALOG) -> None:
    """Of every pair of ``objects`` (not already in ``gone``) that interpenetrate deeper than
    the tolerance, deepest pair first, adds the higher one (larger z) to ``gone`` (index ->
    ``reason(index of the lower one, depth in m)``), unless one of the two is gone already."""
    staying = [k for k in range(len(objects)) if k not in gone]
    pairs = penetrating_pairs(Scene(tuple(objects[k] for k in staying)), catalog)
    for i, j, depth in sorted(pairs, key=lambda p: -p[2]):
        a, b = staying[i], staying[j]
        if a in gone or b in gone:
            continue
        lower, higher = sorted((a, b), key=lambda k: objects[k].xyz[2])
        gone[higher] = reason(lower, depth)


def check_fits_under(scene: Scene, clear_height: float, catalog: Catalog = DEFAULT_CATALOG,
                     source="scene") -> None:
    """Raises :class:`MsdmError` for the first object that reaches above a compartment
    ``clear_height`` tall (by more than :data:`BOUNDS_TOLERANCE`)."""
    for i, obj in enumerate(scene.objects):
        top = object_bounds_S(obj, catalog)[1][2]
        if top > clear_height + BOUNDS_TOLERANCE:
            raise MsdmError(f"{source}: {scene.describe(i)} reaches {top:.3f} m, above the "
                            f"compartment's clear height {clear_height:g} m")


def check_scene_geometry(scene: Scene, catalog: Catalog = DEFAULT_CATALOG, source="scene",
                         clear_height: float = TALL_CLEAR_HEIGHT):
    """Raises :class:`MsdmError` with the first geometric problem of the scene in a
    compartment ``clear_height`` tall (:func:`find_geometry_problems`)."""
    problems = find_geometry_problems(scene, catalog, clear_height)
    if problems:
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        raise MsdmError(f"{source}: {problems[0]}{more}")
