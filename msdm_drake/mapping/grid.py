"""The voxel grid over the shelf workspace, in the shelf frame S.

Frame S (see docs/design.md): origin at the centre of the board's front edge on the board's top
surface; x to the right, y into the shelf, z up. The mapped box is the compartment's clear
interior: x in [-0.4, 0.4] m, y in [0, 0.4] m, z in [0, h] m with h its clear height
(:attr:`VoxelGrid.height`). Arrays are indexed ``[x, y, z]`` in 3D and ``[x, y]`` for the
top-down semantic map.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from msdm_drake.errors import MsdmError
from msdm_drake.scene.shelf import (
    CLEAR_HEIGHT_RANGE,
    TALL_CLEAR_HEIGHT,
    WORKSPACE_MIN,
    workspace_max,
)

#: Smallest and largest voxel edge, metres (2.5 mm: 320 x 160 x 160 voxels).
VOXEL_SIZE_RANGE = (0.0025, 0.1)


@dataclass(frozen=True)
class VoxelGrid:
    """A dense axis-aligned grid over the compartment's clear interior.

    Attributes:
        voxel_size: edge length of a cubic voxel, metres (1 cm default; 5 mm works too).
        height: the compartment's clear height, metres (z of the grid's top face); stored as
            the whole number of voxels it holds times ``voxel_size``.
    """

    voxel_size: float = 0.01
    height: float = TALL_CLEAR_HEIGHT

    def __post_init__(self):
        lo, hi = VOXEL_SIZE_RANGE
        if not lo <= self.voxel_size <= hi:  # also refuses NaN
            raise MsdmError(f"voxel size {self.voxel_size} m is not between {lo} and {hi} m")
        low, high = CLEAR_HEIGHT_RANGE
        if not low <= self.height <= high:
            raise MsdmError(f"clear height {self.height} m is not between {low} and {high} m")
        extent = (workspace_max(self.height) - WORKSPACE_MIN) / self.voxel_size
        if not np.all(np.abs(extent - np.round(extent)) < 1e-6):
            raise MsdmError(
                f"voxel size {self.voxel_size} m does not divide the 0.8 x 0.4 x "
                f"{self.height:g} m workspace")
        object.__setattr__(self, "height", float(np.round(extent[2])) * self.voxel_size)

    @classmethod
    def of_shape(cls, voxel_size: float, shape) -> VoxelGrid:
        """The grid of ``voxel_size`` whose arrays have ``shape`` (its height from the z
        count); :class:`MsdmError` if x or y do not fit the compartment."""
        grid = cls(voxel_size, int(shape[2]) * voxel_size)
        if tuple(int(n) for n in shape) != grid.shape:
            raise MsdmError(f"arrays of shape {tuple(shape)} do not fit a {voxel_size} m grid "
                            f"(expected {grid.shape[:2]} in x, y)")
        return grid

    @property
    def upper(self) -> np.ndarray:
        """Upper corner of the grid in S, metres."""
        return workspace_max(self.height)

    @property
    def shape(self) -> tuple[int, int, int]:
        """Number of voxels along x, y, z."""
        n = np.round((self.upper - WORKSPACE_MIN) / self.voxel_size).astype(int)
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
