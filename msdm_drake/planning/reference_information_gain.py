"""Reference OIG: a plain Python loop over views, rays and voxels (slow, for checking), and
the benchmark of the fast evaluators against it.

It computes exactly the quantity of :mod:`msdm_drake.planning.information_gain` (same pixel
rays, depth range, shelf-opening rule, :data:`MIN_SEGMENT` and per-voxel maximum over the
rays of a set of views) by a different route, in float64: each ray is cut at every grid
plane found by scanning all planes of the grid, the cuts are sorted, and each piece longer
than :data:`MIN_SEGMENT` belongs to the voxel holding its midpoint. The tests compare the fast
evaluators with it on coarse grids and large strides; :func:`benchmark_information_gain`
times the fast evaluators (:class:`~msdm_drake.planning.information_gain.ViewRays`) and this
reference on one view. This module sits above the fast one (it imports it, never the
reverse).
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence

import numpy as np
import torch
from pydrake.math import RigidTransform
from pydrake.systems.sensors import CameraConfig

from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.information_gain import DEFAULT_RAY_STRIDE, MIN_SEGMENT, ViewRays
from msdm_drake.scene.camera import camera_K, wrist_camera_config
from msdm_drake.scene.views import ViewSetConfig, view_specs
from msdm_drake.timing import median_time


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
                         camera: CameraConfig | None = None,
                         stride: int = 8) -> dict[int, float]:
    """Flat voxel index -> visibility from one view (max over its rays), for crossed voxels.

    ``p_occ``: (X, Y, Z) occupancy probabilities in S. ``X_SC``: camera pose in S.
    """
    p = np.asarray(p_occ, float).ravel().tolist()
    camera = wrist_camera_config() if camera is None else camera
    K = camera_K(camera)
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
            for k in _ray_voxels(grid, o, d, camera.z_near, camera.z_far):
                if visible > best.get(k, 0.0):
                    best[k] = visible
                visible *= 1.0 - p[k]
    return best


def reference_information_gain(grid: VoxelGrid, views: Sequence[RigidTransform],
                               p_occ: np.ndarray,
                               camera: CameraConfig | None = None,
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


def benchmark_information_gain(voxel_size: float = 0.01, stride: int = DEFAULT_RAY_STRIDE,
                               X_SC: Sequence[RigidTransform] | None = None,
                               batch: int = 10, repeats: int = 5, device: str = "cpu",
                               seed: int = 0, reference: bool = True,
                               threads: int | None = None) -> dict:
    """Median wall times of the OIG evaluators (warm-up run excluded), seconds.

    Args:
        voxel_size: grid voxel size, metres.
        stride: ray stride, pixels.
        X_SC: camera poses in S; default the 36 requested poses of the default view grid
            (:func:`msdm_drake.scene.views.view_specs`, no IK needed).
        batch: number of beliefs of the batched evaluation (K predicted pushes).
        repeats: timed runs per figure (median reported).
        device: torch device.
        seed: seed of the random beliefs (Beta(0.5, 0.5) p_occ).
        reference: also time the per-ray Python reference on view 0 (one run) and report its
            relative difference from the fast OIG of that view.
        threads: torch CPU threads during the benchmark (restored afterwards); default the
            current setting.
    Returns:
        ``voxel_size``, ``stride``, ``views``, ``rays``, ``steps``, ``device``, ``threads`` and
        the seconds ``precompute_s`` (one build, not repeated), ``views_s`` (all single
        views), ``pairs_s`` (all pairs), ``batch_s`` (all views for ``batch`` beliefs); with
        ``reference``, ``reference_view_s`` and ``reference_rel_diff``.
    """
    previous_threads = torch.get_num_threads()
    torch.set_num_threads(threads or previous_threads)
    try:
        grid = VoxelGrid(voxel_size)
        poses = (list(X_SC) if X_SC is not None
                 else [spec.X_SC for spec in view_specs(ViewSetConfig())])
        start = time.perf_counter()
        rays = ViewRays.build(grid, poses, stride=stride, device=device)
        precompute = time.perf_counter() - start
        rng = np.random.default_rng(seed)
        p = torch.as_tensor(rng.beta(0.5, 0.5, (batch,) + grid.shape), dtype=torch.float32,
                            device=device)
        sync = torch.cuda.synchronize if rays.device.type == "cuda" else (lambda: None)
        result = {
            "voxel_size": voxel_size, "stride": stride, "views": rays.num_views,
            "rays": int(rays.rays_per_view.sum()), "steps": rays.num_steps,
            "device": str(rays.device), "threads": torch.get_num_threads(),
            "precompute_s": precompute,
            "views_s": median_time(lambda: rays.information_gain(p[0]), repeats, sync),
            "pairs_s": median_time(lambda: rays.pair_information_gain(p[0]), repeats, sync),
            "batch_s": median_time(lambda: rays.information_gain_batch(p), repeats, sync),
        }
        if reference:
            start = time.perf_counter()
            slow = reference_information_gain(grid, poses[:1], p[0].cpu().numpy(),
                                              stride=stride)
            result["reference_view_s"] = time.perf_counter() - start
            fast = float(rays.information_gain(p[0])[0])
            result["reference_rel_diff"] = abs(fast - slow) / max(slow, 1e-12)
        return result
    finally:
        torch.set_num_threads(previous_threads)
