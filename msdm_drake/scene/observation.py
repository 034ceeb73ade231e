"""One posed RGB-D + semantic observation from the wrist camera."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform


@dataclass(frozen=True)
class Observation:
    """What the wrist camera saw from one view.

    Attributes:
        depth: (H, W) float32 depth along the camera's optical axis (Drake's camera frame C:
            x right, y down, z forward), metres. Pixels with no return are ``inf`` (too far),
            ``0`` (too near) or ``NaN`` (invalid); consumers must handle all three.
        label: (H, W) int16 class ids (docs/design.md ids, 1..14); 0 where the pixel shows no
            object (shelf, robot, background or nothing).
        K: (3, 3) pinhole intrinsics, pixels.
        X_WC: pose of the camera frame C in the world frame W.
        X_WS: pose of the shelf frame S in the world frame W (the grid's frame).
        view: index of the candidate view this came from, or -1 for an arbitrary pose.
    """

    depth: np.ndarray
    label: np.ndarray
    K: np.ndarray
    X_WC: RigidTransform
    X_WS: RigidTransform
    view: int = -1

    @property
    def X_SC(self) -> RigidTransform:
        """Pose of the camera frame C in the shelf frame S."""
        return self.X_WS.inverse().multiply(self.X_WC)
