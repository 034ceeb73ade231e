"""Reference OIG: a plain Python loop over views, rays and voxels (slow, for checking).

It computes exactly the quantity of :mod:`msdm_drake.planning.information_gain` (same pixel
rays, depth range, shelf-opening rule, :data:`MIN_SEGMENT` and per-voxel maximum over the
rays of a set of views) by a different route, in float64: each ray is cut at every grid
plane found by scanning all planes of the grid, the cuts are sorted, and each piece longer
than :data:`MIN_SEGMENT` belongs to the voxel holding its midpoint. The tests compare the fast
evaluators with it on coarse grids and large strides; :func:`benchmark_information_gain` of
the fast module times it on one view.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from pydrake.math import RigidTransform

from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.information_gain import MIN_SEGMENT
from msdm_drake.scene.camera import WristCameraConfig


def _ray_voxels(grid: VoxelGrid, o: list[float], d: list[float], depth_min: float,
                depth_max: float) -> list[int]:
    """Flat indices of the voxels one ray crosses, in order (empty if it does not count)."""
    n, lo, vs = grid.shape, [float(x) for x in grid.lower], grid.voxel_size
    hi = [lo[a] + n[a] * vs for a in range(3)]
    t_in, t_out = [-math.inf] * 3, [math.inf] * 3
    for a in range(3):
        if d[a] == 0.0:
            if not lo[a] <= o[a] <= hi[a]:
                return []
        else:
            t1, t2 = (lo[a] - o[a]) / d[a], (hi[a] - o[a]) / d[a]
            t_in[a], t_out[a] = min(t1, t2), max(t1, t2)
    inside = all(lo[a] <= o[a] <= hi[a] for a in range(3))
    if not inside and not (d[1] > 0.0 and t_in[1] >= max(t_in)):
        return []  # enters through a board of the shelf, not through the opening
    t0, t1 = max(max(t_in), depth_min), min(min(t_out), depth_max)
    if t1 - t0 <= MIN_SEGMENT:
        return []
    cuts = [t0, t1]
    for a in range(3):
        if d[a] != 0.0:
            for m in range(n[a] + 1):
                t = (lo[a] + m * vs - o[a]) / d[a]
                if t0 < t < t1:
                    cuts.append(t)
    cuts.sort()
    voxels = []
    for ta, tb in zip(cuts, cuts[1:]):
        if tb - ta <= MIN_SEGMENT:
            continue
        mid = 0.5 * (ta + tb)
        i = [min(max(math.floor((o[a] + d[a] * mid - lo[a]) / vs), 0), n[a] - 1)
             for a in range(3)]
        voxels.append((i[0] * n[1] + i[1]) * n[2] + i[2])
    return voxels


def reference_visibility(grid: VoxelGrid, X_SC: RigidTransform, p_occ: np.ndarray,
                         camera: WristCameraConfig = WristCameraConfig(),
                         stride: int = 8) -> dict[int, float]:
    """Flat voxel index -> visibility from one view (max over its rays), for crossed voxels.

    ``p_occ``: (X, Y, Z) occupancy probabilities in S. ``X_SC``: camera pose in S.
    """
    p = np.asarray(p_occ, float).ravel().tolist()
    K = camera.K()
    fx, fy, cx, cy = K[0, 0], K[1, 1], K[0, 2], K[1, 2]
    R = X_SC.rotation().matrix().tolist()
    o = X_SC.translation().tolist()
    n_u, n_v = camera.width // stride, camera.height // stride
    best: dict[int, float] = {}
    for j in range(n_v):
        for i in range(n_u):
            u = cx + (i - (n_u - 1) / 2) * stride
            v = cy + (j - (n_v - 1) / 2) * stride
            ray_C = [(u - cx) / fx, (v - cy) / fy, 1.0]
            d = [sum(R[r][c] * ray_C[c] for c in range(3)) for r in range(3)]
            visible = 1.0
            for k in _ray_voxels(grid, o, d, camera.depth_min, camera.depth_max):
                if visible > best.get(k, 0.0):
                    best[k] = visible
                visible *= 1.0 - p[k]
    return best


def reference_information_gain(grid: VoxelGrid, views: Sequence[RigidTransform],
                               p_occ: np.ndarray,
                               camera: WristCameraConfig = WristCameraConfig(),
                               stride: int = 8) -> float:
    """OIG of the set of views ``views`` (camera poses in S), nats, with non-redundant rays."""
    p = np.asarray(p_occ, float).ravel().tolist()
    best: dict[int, float] = {}
    for X_SC in views:
        for k, visible in reference_visibility(grid, X_SC, p_occ, camera, stride).items():
            best[k] = max(best.get(k, 0.0), visible)
    gain = 0.0
    for k, visible in best.items():
        q = p[k]
        h = -(q * math.log(q) if q > 0 else 0.0) - ((1 - q) * math.log(1 - q) if q < 1 else 0.0)
        gain += h * visible
    return gain
