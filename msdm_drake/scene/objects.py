"""A scene's objects: the scene types, and adding the objects to a MultibodyPlant as free
rigid bodies.

:class:`SceneObject` (a catalog class, a pose in the shelf frame S, a scale) and
:class:`Scene` (a name and its objects) are defined here, below every module that reads,
checks or simulates scenes; :mod:`~msdm_drake.scene.scene_file` (reading and writing scene
files) re-exports them, and most code imports them from there.

Each object becomes one body whose body frame is the object frame O (origin at the centre of
its bottom face). Its geometries carry: proximity properties with the class's friction,
illustration colour, and perception properties whose ``("label", "id")`` is
``RenderLabel(class id)`` so that label images hold docs/design.md class ids.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydrake.geometry import (
    Box,
    Convex,
    Cylinder,
    Mesh,
    RenderLabel,
    Rgba,
)
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.math import SpatialVelocity
from pydrake.multibody.plant import CoulombFriction, MultibodyPlant
from pydrake.multibody.tree import BodyIndex, SpatialInertia, UnitInertia

from msdm_drake.scene.body_geometry import register_geometry
from msdm_drake.scene.catalog import DEFAULT_CATALOG, Catalog, ObjectClass, Part


@dataclass(frozen=True)
class SceneObject:
    """One object of a scene.

    Attributes:
        class_name: catalog class name.
        xyz: position of the object origin (centre of its bottom face) in S, metres.
        rpy_deg: roll, pitch, yaw of the object frame O in S, degrees.
        scale: uniform scale factor of the catalog geometry.
    """

    class_name: str
    xyz: tuple[float, float, float]
    rpy_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)
    scale: float = 1.0

    @property
    def X_SO(self) -> RigidTransform:
        """Pose of the object frame O in the shelf frame S."""
        return RigidTransform(RollPitchYaw(np.deg2rad(self.rpy_deg)), np.array(self.xyz))


@dataclass(frozen=True)
class Scene:
    """A shelf scene: a name and its objects."""

    objects: tuple[SceneObject, ...] = field(default_factory=tuple)
    name: str = ""

    def describe(self, i: int) -> str:
        """How messages name object ``i``."""
        return f"object {i} ({self.objects[i].class_name})"


def _shape(part: Part):
    if part.kind == "box":
        return Box(*part.size)
    return Cylinder(part.size[0] / 2, part.size[2])


def _spatial_inertia(cls: ObjectClass, scale: float) -> SpatialInertia:
    """Mass properties about the body origin, expressed in O (uniform density)."""
    parts = cls.scaled_parts(scale)
    total_volume = sum(p.volume() for p in parts)
    mass = cls.mass * scale**3
    M = SpatialInertia.Zero()
    for p in parts:
        m = mass * p.volume() / total_volume
        if p.kind == "box":
            G = UnitInertia.SolidBox(*p.size)
        else:
            G = UnitInertia.SolidCylinder(p.size[0] / 2, p.size[2], [0, 0, 1])
        Mp = SpatialInertia(m, np.zeros(3), G)
        M += Mp.Shift(-np.asarray(p.xyz))
    return M


def object_body_name(i: int, class_name: str) -> str:
    """Name of the body of scene object ``i``."""
    return f"object{i:02d}_{class_name}"


def add_scene_objects(
    plant: MultibodyPlant, scene: Scene, catalog: Catalog = DEFAULT_CATALOG
) -> list[BodyIndex]:
    """Adds every scene object as a free body (call before ``plant.Finalize()``).

    Returns the body indices in scene order. Poses are set later with
    :func:`set_object_poses`.
    """
    bodies = []
    for i, obj in enumerate(scene.objects):
        cls = catalog.by_name(obj.class_name)
        instance = plant.AddModelInstance(object_body_name(i, cls.name))
        body = plant.AddRigidBody(
            object_body_name(i, cls.name), instance, _spatial_inertia(cls, obj.scale)
        )
        friction = CoulombFriction(cls.friction, cls.friction)
        rgba = Rgba(*cls.color)
        if cls.mesh is not None:
            shapes = [(RigidTransform(), Mesh(str(cls.mesh), obj.scale),
                       Convex(str(cls.mesh), obj.scale))]
        else:
            shapes = [(RigidTransform(p.xyz), _shape(p), _shape(p))
                      for p in cls.scaled_parts(obj.scale)]
        for k, (X_OG, visual, collision) in enumerate(shapes):
            register_geometry(plant, body, X_OG, visual, collision,
                              (f"collision{k}", f"visual{k}"), rgba, RenderLabel(cls.id),
                              friction)
        bodies.append(body.index())
    return bodies


def set_default_object_poses(plant, bodies, scene: Scene, X_WS: RigidTransform) -> None:
    """Makes each object's scene pose (``X_WO = X_WS X_SO``) its default pose in ``plant``,
    so that every new context starts with the objects there (at rest)."""
    for index, obj in zip(bodies, scene.objects):
        plant.SetDefaultFloatingBaseBodyPose(plant.get_body(index), X_WS.multiply(obj.X_SO))


def set_object_poses(plant, plant_context, bodies, scene: Scene, X_WS: RigidTransform) -> None:
    """Puts each object at its scene pose (``X_WO = X_WS X_SO``), at rest."""
    for index, obj in zip(bodies, scene.objects):
        body = plant.get_body(index)
        plant.SetFreeBodyPose(plant_context, body, X_WS.multiply(obj.X_SO))
        plant.SetFreeBodySpatialVelocity(plant_context, body, SpatialVelocity.Zero())


def object_poses_in_shelf(plant, plant_context, bodies, X_WS: RigidTransform):
    """Current poses ``X_SO`` of the given bodies."""
    X_SW = X_WS.inverse()
    return [X_SW.multiply(plant.EvalBodyPoseInWorld(plant_context, plant.get_body(b)))
            for b in bodies]
