"""The shelf: board, side walls, back wall and top, welded to the world.

Frame S (docs/design.md): origin at the centre of the board's front edge on the board's top
surface; x to the right, y into the shelf, z up. The clear interior is
x in [-0.4, 0.4] m, y in [0, 0.4] m, z in [0, h] m, h the compartment's clear height
(:attr:`ShelfPlacement.clear_height`: 0.40 m by default, the tall compartment; the authors'
is ≈ 0.265 m); the boards are outside that box.

The world frame W is the UR5's base frame (z up). The shelf stands in front of the robot, its
opening facing it: S is W translated by :class:`ShelfPlacement` (0.6 m ahead by default, the
distance at which every candidate view is reachable without collision).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.geometry import (
    Box,
    RenderLabel,
    Rgba,
)
from pydrake.math import RigidTransform
from pydrake.multibody.plant import CoulombFriction, MultibodyPlant

from msdm_drake.scene.body_geometry import register_geometry

#: Board and wall thickness, metres.
THICKNESS = 0.02
#: The tall compartment's clear height, metres.
TALL_CLEAR_HEIGHT = 0.4
#: Smallest and largest clear height a compartment may have, metres.
CLEAR_HEIGHT_RANGE = (0.15, 0.6)
#: Interior width (x), depth (y) and clear height (z) of the tall compartment, metres.
INTERIOR = (0.8, 0.4, TALL_CLEAR_HEIGHT)
#: Lower corner of the clear interior (the mapped workspace) in S, metres.
WORKSPACE_MIN = np.array([-INTERIOR[0] / 2, 0.0, 0.0])
#: Upper corner of the tall compartment's clear interior in S, metres.
WORKSPACE_MAX = np.array([INTERIOR[0] / 2, INTERIOR[1], INTERIOR[2]])


def workspace_max(clear_height: float) -> np.ndarray:
    """Upper corner of the clear interior of a compartment of ``clear_height`` in S, metres."""
    return np.array([INTERIOR[0] / 2, INTERIOR[1], float(clear_height)])
#: Friction of the shelf's wood against objects.
SHELF_FRICTION = 0.5
#: Label image value of everything that is not an object (shelf, robot, background).
BACKGROUND_LABEL = RenderLabel(0)
_WOOD = Rgba(0.72, 0.58, 0.42, 1.0)


@dataclass(frozen=True)
class ShelfPlacement:
    """Where the shelf frame S sits in the world (robot base) frame W, and how tall its
    compartment is.

    Attributes:
        xyz: position of S's origin in W, metres (x right, y away from the robot, z up).
        clear_height: the compartment's clear height (board top to the top board's
            underside), metres.
    """

    xyz: tuple[float, float, float] = (0.0, 0.6, 0.0)
    clear_height: float = TALL_CLEAR_HEIGHT

    @property
    def X_WS(self) -> RigidTransform:
        return RigidTransform(np.array(self.xyz))


def shelf_boxes(clear_height: float = TALL_CLEAR_HEIGHT) -> list[
        tuple[str, tuple[float, float, float], tuple[float, float, float]]]:
    """The boards of a shelf whose compartment is ``clear_height`` tall as ``(name, size,
    centre in S)``, metres."""
    w, d, t = INTERIOR[0], INTERIOR[1], THICKNESS
    h = float(clear_height)
    return [
        ("board", (w + 2 * t, d + t, t), (0.0, (d + t) / 2, -t / 2)),
        ("top", (w + 2 * t, d + t, t), (0.0, (d + t) / 2, h + t / 2)),
        ("left_wall", (t, d + t, h), (-(w + t) / 2, (d + t) / 2, h / 2)),
        ("right_wall", (t, d + t, h), ((w + t) / 2, (d + t) / 2, h / 2)),
        ("back_wall", (w, t, h), (0.0, d + t / 2, h / 2)),
        ("legs", (w + 2 * t, d + t, 0.4), (0.0, (d + t) / 2, -t - 0.2)),
    ]


def add_shelf(plant: MultibodyPlant, X_WS: RigidTransform,
              clear_height: float = TALL_CLEAR_HEIGHT):
    """Welds the shelf, its compartment ``clear_height`` tall, into the plant's world body
    (before ``Finalize``).

    Its geometries have the background label.
    """
    world = plant.world_body()
    friction = CoulombFriction(SHELF_FRICTION, SHELF_FRICTION)
    for name, size, centre in shelf_boxes(clear_height):
        X_WG = X_WS.multiply(RigidTransform(np.array(centre)))
        register_geometry(plant, world, X_WG, Box(*size), Box(*size),
                          (f"shelf_{name}", f"shelf_{name}_visual"), _WOOD, BACKGROUND_LABEL,
                          friction)
