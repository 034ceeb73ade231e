"""OctoMap (``octomap-python``) on the same frame as the naive update, and the agreement.

:func:`frame_rays` turns one :class:`~msdm_drake.scene.observation.Observation` into the
point cloud OctoMap's ``insertPointCloud`` takes: every pixel with a return (finite positive
depth, or +inf = nothing within range) becomes the end point of its ray in the shelf frame S,
``p_S = X_SC (d K^-1 [u, v, 1])`` (depth d along z_C, metres); a +inf or farther-than-range
return is put at twice the range, so that with ``maxrange`` OctoMap inserts it as free space
up to the range and no hit, as the naive update does. NaN, 0 and negative depths are left out.

OctoMap's voxels are cubes whose faces lie at multiples of its resolution. The grid's faces
lie at multiples of the voxel size in S (its corner is (-0.4, 0, 0) m), so an OctoMap tree
fed points in S at the grid's voxel size has the grid's voxels; :func:`octomap_occupied`
reads its occupied leaves back into a grid (a leaf larger than one voxel covers all of them;
anything outside the grid is dropped).

OctoMap knows no labels: it also marks the shelf's boards and the robot where rays end on
them, which the naive update by design leaves free (label 0, see
:mod:`~msdm_drake.mapping.naive_update`). :func:`occupied_agreement` therefore compares the
occupied sets after removing the voxels that hold end points of label-0 pixels only.

``octomap`` is imported lazily: it is the optional ``bench`` extra
(``pip install -e ".[bench]"``).
"""

from __future__ import annotations

import numpy as np
from scipy.ndimage import binary_dilation

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.naive_update import MAX_RANGE, pixel_points_S
from msdm_drake.scene.observation import Observation


def import_octomap():
    """The ``octomap`` module, or :class:`MsdmError` saying how to install it."""
    try:
        import octomap
    except ImportError as error:
        raise MsdmError(f"OctoMap is not installed ({error}); install the bench extra: "
                        f"pip install -e \".[bench]\" (octomap-python)") from None
    return octomap


def frame_rays(obs: Observation, max_range: float = MAX_RANGE) -> tuple[np.ndarray, np.ndarray,
                                                                          np.ndarray]:
    """End points (P, 3) float64 in S (metres), the camera origin (3,) in S, and (P,) bool
    "the pixel shows an object" (label != 0) of every pixel with a return (module
    docstring)."""
    depth = np.asarray(obs.depth, np.float64)
    depth = depth[:, :, 0] if depth.ndim == 3 else depth
    label = np.asarray(obs.label)
    label = label[:, :, 0] if label.ndim == 3 else label
    with np.errstate(invalid="ignore"):
        keep = (depth > 0) & ~np.isnan(depth)
    d = np.where(np.isfinite(depth) & (depth <= max_range), depth, 2.0 * max_range)
    v, u = np.nonzero(keep)
    points = pixel_points_S(d, obs.K, obs.X_SC, v, u)
    return points, np.asarray(obs.X_SC.translation(), float), label[keep] != 0


def insert_frame(octomap, resolution: float, points: np.ndarray, origin: np.ndarray,
                 max_range: float = MAX_RANGE):
    """A new ``OcTree(resolution)`` with ``points`` inserted from ``origin`` (S, metres)."""
    tree = octomap.OcTree(resolution)
    tree.insertPointCloud(np.ascontiguousarray(points, np.float64),
                          np.ascontiguousarray(origin, np.float64), maxrange=max_range)
    return tree


def octomap_occupied(tree, grid: VoxelGrid) -> np.ndarray:
    """Bool grid ``grid.shape`` of the voxels inside OctoMap's occupied leaves."""
    out = np.zeros(grid.shape, bool)
    h = grid.voxel_size
    for leaf in tree.begin_leafs():
        if not tree.isNodeOccupied(leaf):
            continue
        half = 0.5 * leaf.getSize()
        low = np.asarray(leaf.getCoordinate(), float) - half
        first = np.maximum(np.round((low - grid.lower) / h).astype(int), 0)
        last = np.minimum(np.round((low + 2 * half - grid.lower) / h).astype(int), grid.shape)
        if np.all(first < last):
            out[first[0]:last[0], first[1]:last[1], first[2]:last[2]] = True
    return out


def _voxels_of(points: np.ndarray, grid: VoxelGrid) -> np.ndarray:
    """Bool grid of the voxels holding any of ``points`` (S, metres)."""
    out = np.zeros(grid.shape, bool)
    index, inside = grid.index_of(points)
    out[tuple(index[inside].T)] = True
    return out


def occupied_agreement(ours: np.ndarray, theirs: np.ndarray, points: np.ndarray,
                       on_object: np.ndarray, grid: VoxelGrid) -> dict:
    """Agreement of two occupied sets, after dropping from ``theirs`` the voxels that hold
    end points of non-object pixels only.

    Returns:
        ``iou`` (|A ∩ B| / |A ∪ B|), ``within_one_voxel`` (share of A ∪ B with a voxel of
        the other set in its 3 x 3 x 3 neighbourhood: the two sensor models put a surface
        into voxels up to one apart, see the module docstring of the bench), and the set
        sizes ``ours``, ``theirs``.

    Raises:
        MsdmError: when the grids differ in shape.
    """
    if ours.shape != theirs.shape or ours.shape != grid.shape:
        raise MsdmError(f"occupied sets of shapes {ours.shape}, {theirs.shape} on grid "
                        f"{grid.shape}")
    structure = _voxels_of(points[~on_object], grid) & ~_voxels_of(points[on_object], grid)
    theirs = theirs & ~structure
    union = int(np.count_nonzero(ours | theirs))
    cube = np.ones((3, 3, 3), bool)
    near = ((ours & binary_dilation(theirs, cube)) | (theirs & binary_dilation(ours, cube)))
    return {"iou": int(np.count_nonzero(ours & theirs)) / union if union else 1.0,
            "within_one_voxel": int(np.count_nonzero(near)) / union if union else 1.0,
            "ours": int(np.count_nonzero(ours)), "theirs": int(np.count_nonzero(theirs))}
