"""Registering a body's geometry: one collision shape and one visual shape that Meshcat
draws (illustration) and the camera sees (perception, with a render label)."""

from __future__ import annotations

from pydrake.geometry import (
    GeometryInstance,
    IllustrationProperties,
    PerceptionProperties,
    RenderLabel,
    Rgba,
    Shape,
)
from pydrake.math import RigidTransform
from pydrake.multibody.plant import CoulombFriction, MultibodyPlant


def register_geometry(plant: MultibodyPlant, body, X_BG: RigidTransform, visual: Shape,
                      collision: Shape, names: tuple[str, str], rgba: Rgba, label: RenderLabel,
                      friction: CoulombFriction) -> None:
    """Registers ``collision`` and ``visual`` at ``X_BG`` (pose in the body frame B, m) on
    ``body`` (before ``Finalize``).

    Args:
        names: the collision and the visual geometry's names.
        rgba: the visual's diffuse colour, for Meshcat and the camera alike.
        label: the visual's render label (the label image's value where it is seen).
        friction: the collision geometry's Coulomb friction.
    """
    collision_name, visual_name = names
    plant.RegisterCollisionGeometry(body, X_BG, collision, collision_name, friction)
    instance = GeometryInstance(X_BG, visual, visual_name)
    illustration = IllustrationProperties()
    illustration.AddProperty("phong", "diffuse", rgba)
    instance.set_illustration_properties(illustration)
    perception = PerceptionProperties()
    perception.AddProperty("phong", "diffuse", rgba)
    perception.AddProperty("label", "id", label)
    instance.set_perception_properties(perception)
    plant.RegisterVisualGeometry(body, instance)
