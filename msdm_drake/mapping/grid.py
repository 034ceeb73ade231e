"""The voxel grid over the shelf workspace, in the shelf frame S.

Frame S (see docs/design.md): origin at the centre of the board's front edge on the board's top
surface; x to the right, y into the shelf, z up. The mapped box is
x in [-0.4, 0.4] m, y in [0, 0.4] m, z in [0, 0.4] m. Arrays are indexed ``[x, y, z]`` in 3D
and ``[x, y]`` for the top-down semantic map.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from msdm_drake.errors import MsdmError
from msdm_drake.scene.shelf import WORKSPACE_MAX, WORKSPACE_MIN

#: Smallest and largest voxel edge, metres (2.5 mm: 320 x 160 x 160 voxels).
VOXEL_SIZE_RANGE = (0.0025, 0.1)


@dataclass(frozen=True)
class VoxelGrid:
    """A dense axis-aligned grid over the workspace box.

    Attributes:
        voxel_size: edge length of a cubic voxel, metres (1 cm default; 5 mm works too).
    """

    voxel_size: float = 0.01

    def __post_init__(self):
        lo, hi = VOXEL_SIZE_RANGE
        if not lo <= self.voxel_size <= hi:  # also refuses NaN
            raise MsdmError(f"voxel size {self.voxel_size} m is not between {lo} and {hi} m")
        extent = (WORKSPACE_MAX - WORKSPACE_MIN) / self.voxel_size
        if not np.all(np.abs(extent - np.round(extent)) < 1e-6):
            raise MsdmError(
                f"voxel size {self.voxel_size} m does not divide the 0.8 x 0.4 x 0.4 m workspace"
            )

    @property
    def shape(self) -> tuple[int, int, int]:
        """Number of voxels along x, y, z."""
        n = np.round((WORKSPACE_MAX - WORKSPACE_MIN) / self.voxel_size).astype(int)
        return int(n[0]), int(n[1]), int(n[2])

    @property
    def lower(self) -> np.ndarray:
        """Lower corner of the grid in S, metres."""
        return WORKSPACE_MIN.copy()

    def axis_centres(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Voxel-centre coordinates along x, y and z in S, metres."""
        return tuple(
            WORKSPACE_MIN[a] + (np.arange(n) + 0.5) * self.voxel_size
            for a, n in enumerate(self.shape)
        )

    def centres(self) -> np.ndarray:
        """All voxel centres in S as an array of shape ``shape + (3,)``, metres."""
        xs, ys, zs = self.axis_centres()
        return np.stack(np.meshgrid(xs, ys, zs, indexing="ij"), axis=-1)

    def index_of(self, p_S: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Integer voxel indices of points ``p_S`` (..., 3) and a mask of those inside the grid."""
        idx = np.floor((np.asarray(p_S) - WORKSPACE_MIN) / self.voxel_size).astype(np.int64)
        inside = np.all((idx >= 0) & (idx < np.array(self.shape)), axis=-1)
        return idx, inside
