"""Where each column's content came from in a push: the true motion field of the objects.

For every (x, y) column of the grid after a push, the in-plane displacement ``d`` from the
point its content stood at before the push: the post-push column at ``c`` holds the pre-push
content at ``c - d`` (a backward warp, as ``push_prior`` shoves its corridor, and
``push_prior.warp_belief`` applies any such field). This module computes the true ``d`` from
the scene before and after a push: the archived ``experiments/push_ceiling.py`` (git tag
``archive/research-log``) warps the belief by it to measure what a v_a that knew where every
object went would reach, and
``push_dataset.PushDataset(motion=True)`` serves it beside each push.

* A column that an object occupies after the push (the object of its highest occupied voxel,
  as the top-down semantic map reads it) came from that object's motion: every occupied
  voxel of the object in the column is mapped back through the object's rigid motion
  ``X_SO_before X_SO_after^-1`` (3D, so toppling counts), and ``d`` is the column centre
  minus the mean (x, y) of those points.
* A column empty both before and after the push has ``d = 0`` (free space stays free).
* A column empty after the push but occupied before (vacated, or left by an object that
  left the workspace) has no source: it is marked unknown (``known`` False).

Metres in the shelf frame S; arrays in the grid's ``[x, y]`` order.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth, top_label, top_occupied
from msdm_drake.scene.scene_file import Scene, scene_from_dict


@dataclass(frozen=True)
class MotionField:
    """Attributes:
    displacement: float32 (X, Y, 2), d of the module docstring, m, in S.
    known: bool (X, Y), False where a column has no source (vacated).
    """

    displacement: np.ndarray
    known: np.ndarray


def motion_field(before: Scene, after: Scene, kept: list[int] | tuple[int, ...],
                 grid: VoxelGrid) -> MotionField:
    """The true motion field of a push (module docstring).

    Args:
        before, after: the scene before and after the push (poses in S).
        kept: for each object of ``after``, its index in ``before`` (the push outcome's
            ``kept``; objects that left the workspace are missing from ``after``).
        grid: the voxel grid.
    """
    if len(kept) != len(after.objects):
        raise MsdmError(f"push motion: {len(after.objects)} objects after the push but "
                        f"{len(kept)} indices in kept")
    xs, ys, zs = grid.axis_centres()
    gt_before, gt_after = ground_truth(before, grid), ground_truth(after, grid)
    displacement = np.zeros(grid.shape[:2] + (2,), dtype=np.float32)
    occupied_after = gt_after.occupancy.any(axis=2)
    known = ~(gt_before.occupancy.any(axis=2) & ~occupied_after)
    top_object = top_label(gt_after.objects, top_occupied(gt_after.occupancy), -1)
    for k, index in enumerate(kept):
        X_before_after = before.objects[index].X_SO.multiply(after.objects[k].X_SO.inverse())
        T = X_before_after.GetAsMatrix4()
        voxels = np.argwhere((gt_after.objects == k) & (top_object == k)[..., None])
        if len(voxels) == 0:
            continue
        p_after = np.stack((xs[voxels[:, 0]], ys[voxels[:, 1]], zs[voxels[:, 2]]), axis=1)
        p_before = p_after @ T[:3, :3].T + T[:3, 3]
        columns, inverse = np.unique(voxels[:, :2], axis=0, return_inverse=True)
        inverse = inverse.reshape(-1)
        counts = np.bincount(inverse)
        source = np.stack([np.bincount(inverse, p_before[:, a]) / counts for a in (0, 1)], 1)
        centre = np.stack((xs[columns[:, 0]], ys[columns[:, 1]]), axis=1)
        displacement[columns[:, 0], columns[:, 1]] = centre - source
    return MotionField(displacement, known)


def push_motion_field(record_path: str | Path, grid: VoxelGrid) -> MotionField:
    """The motion field of one recorded push, from its ``push_<i>.json`` record (the scenes
    before and after and the outcome's ``kept``, written by ``msdm generate pushes``)."""
    record_path = Path(record_path)
    try:
        record = json.loads(record_path.read_text())
        before = scene_from_dict(record["scene_before"], f"{record_path} scene_before")
        after = scene_from_dict(record["scene_after"], f"{record_path} scene_after")
        kept = [int(k) for k in record["outcome"]["kept"]]
    except FileNotFoundError as e:
        raise MsdmError(f"push record {record_path} is missing: the motion field needs the "
                        f"scenes before and after the push") from e
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise MsdmError(f"push record {record_path} cannot be read: {e}") from e
    return motion_field(before, after, kept, grid)
