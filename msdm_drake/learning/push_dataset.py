"""The push dataset (format ``msdm-pushes/1``): shard writer, reader and torch Dataset.

One sample is one executed push (paper Sec. II-E.1): the ground truth before and after it,
the evidence of the views taken before it, and its parametrization zeta. Layout::

    manifest.json      {"format": "msdm-pushes/1",
                        "voxel_size": 0.01,            # m
                        "shape": [80, 40, 40],         # grid voxels X, Y, Z
                        "num_classes": 15,             # semantic labels, background included
                        "num_views": 24,               # V, pre-push views stored per sample
                        "shards": ["push_00000.npz", ...]}   # one per push, relative names
    push_00000.npz     one push (np.savez_compressed), arrays in the [x, y, z] order, S frame:
        gt_occ_pre, gt_occ_post  uint8   (X, Y, Z)     occupancy GT before / after the push
        gt_sem_pre, gt_sem_post  uint8   (X, Y)        top-down class GT before / after
        hits, free               float16 (V, X, Y, Z)  per pre-push view: naive evidence (counts)
        sem                      float16 (V, X, Y, K)  per pre-push view: semantic votes
        views                    int16   (V,)          candidate-view index of each row
        swept                    uint8   (X, Y, Z)     1 where the gripper / arm swept the voxel
        start, end               float32 (3,)          fingertip at push start / end, m, in S
        push_height              float32 ()            fingertip height above the board, m

The evidence is that of ``msdm-maps/1`` (``map_dataset``): what the naive update of one
observation adds to a prior of zero. ``write_push_shard`` and ``write_push_manifest`` write
atomically (a temporary file, then ``os.replace``).

``PushDataset`` yields, per push, ``l`` views (``l`` uniform in ``[1, min(max_views, V)]``,
without replacement, seeded by ``(seed, epoch, sample)``, as ``map_dataset.draw_sequence``),
zeta and both ground truths; with ``augment`` it mirrors x with probability 1/2: every array's
x axis is flipped and the x coordinates of ``start`` and ``end`` are negated (the grid spans
x in [-0.4, 0.4] m, so index i maps to X - 1 - i exactly when x maps to -x).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from msdm_drake.errors import MsdmError
from msdm_drake.learning.map_dataset import (
    MapManifest,
    SequenceDataset,
    collate,
    load_npz,
    read_manifest,
    save_npz_atomic,
    to_float16,
    write_manifest,
)
from msdm_drake.learning.object_motion import push_motion_field
from msdm_drake.mapping.grid import VoxelGrid

PUSHES_FORMAT = "msdm-pushes/1"
#: Arrays of a push shard, in the order of the module docstring.
SHARD_ARRAYS = ("gt_occ_pre", "gt_occ_post", "gt_sem_pre", "gt_sem_post", "hits", "free", "sem",
                "views", "swept", "start", "end", "push_height")


@dataclass(frozen=True)
class PushSequence:
    """One training item (float32 tensors unless noted), S frame, grid order.

    Attributes:
        gt_occ_pre, gt_occ_post: (X, Y, Z) 0/1 occupancy before / after the push.
        gt_sem_pre, gt_sem_post: (X, Y) int64 class ids before / after.
        hits, free: (l, X, Y, Z) pre-push evidence counts of the ``l`` drawn views.
        sem: (l, X, Y, K) semantic votes of those views.
        swept: (X, Y, Z) 0/1 voxels swept by the gripper / arm.
        start, end: (3,) fingertip at push start / end, metres.
        sample: index of the push in the manifest.
        motion, motion_known: with ``PushDataset(motion=True)``, the true motion field of the
            push (``object_motion``): (X, Y, 2) metres and (X, Y) 0/1; None otherwise.
    """

    gt_occ_pre: torch.Tensor
    gt_occ_post: torch.Tensor
    gt_sem_pre: torch.Tensor
    gt_sem_post: torch.Tensor
    hits: torch.Tensor
    free: torch.Tensor
    sem: torch.Tensor
    swept: torch.Tensor
    start: torch.Tensor
    end: torch.Tensor
    sample: int
    motion: torch.Tensor | None = None
    motion_known: torch.Tensor | None = None


@dataclass(frozen=True)
class PushBatch:
    """``PushSequence`` items stacked batch first, views zero-padded to the longest sequence.

    Attributes:
        gt_occ_pre, gt_occ_post, swept: (B, X, Y, Z); gt_sem_pre, gt_sem_post: (B, X, Y) int64.
        hits, free: (B, L, X, Y, Z); sem: (B, L, X, Y, K); zero after a sequence ends.
        valid: (B, L) bool, True for the real views of each sequence.
        start, end: (B, 3) metres, S.
        motion, motion_known: (B, X, Y, 2) metres and (B, X, Y), or None (``PushSequence``).
    """

    gt_occ_pre: torch.Tensor
    gt_occ_post: torch.Tensor
    gt_sem_pre: torch.Tensor
    gt_sem_post: torch.Tensor
    hits: torch.Tensor
    free: torch.Tensor
    sem: torch.Tensor
    valid: torch.Tensor
    swept: torch.Tensor
    start: torch.Tensor
    end: torch.Tensor
    motion: torch.Tensor | None = None
    motion_known: torch.Tensor | None = None


def write_push_manifest(directory: str | os.PathLike, *, voxel_size: float,
                        shape: tuple[int, int, int], num_classes: int, num_views: int,
                        shards: list[str], generation: dict | None = None) -> Path:
    """Write ``directory/manifest.json`` (format ``msdm-pushes/1``) atomically; its path
    (``generation`` as in ``map_dataset.write_manifest``)."""
    return write_manifest(directory, voxel_size=voxel_size, shape=shape,
                          num_classes=num_classes, num_views=num_views, shards=shards,
                          dataset_format=PUSHES_FORMAT, generation=generation)


def read_push_manifest(directory: str | os.PathLike) -> MapManifest:
    """Parse and check a push dataset's manifest; every shard it names must exist."""
    return read_manifest(directory, PUSHES_FORMAT)


def write_push_shard(path: str | os.PathLike, *, gt_occ_pre: np.ndarray, gt_occ_post: np.ndarray,
                     gt_sem_pre: np.ndarray, gt_sem_post: np.ndarray, hits: np.ndarray,
                     free: np.ndarray, sem: np.ndarray, views: np.ndarray, swept: np.ndarray,
                     start: np.ndarray, end: np.ndarray, push_height: float) -> Path:
    """Write one push's shard (format in the module docstring) atomically; return its path.

    Evidence is clipped to the float16 range; ``swept`` is stored as 0/1. Shapes must agree
    with each other and ``start``, ``end`` and ``push_height`` must be finite.
    """
    path = Path(path)
    if path.suffix != ".npz":
        raise MsdmError(f"push shard {path} must end in .npz")
    arrays = dict(gt_occ_pre=gt_occ_pre, gt_occ_post=gt_occ_post, gt_sem_pre=gt_sem_pre,
                  gt_sem_post=gt_sem_post, hits=hits, free=free, sem=sem, views=views,
                  swept=swept, start=start, end=end, push_height=push_height)
    arrays = {k: np.asarray(v) for k, v in arrays.items()}
    if arrays["gt_occ_pre"].ndim != 3 or arrays["views"].ndim != 1 or arrays["sem"].ndim != 4:
        raise MsdmError(f"push shard {path}: gt_occ_pre must be (X, Y, Z), views (V,) and sem "
                        f"(V, X, Y, K), not {arrays['gt_occ_pre'].shape}, "
                        f"{arrays['views'].shape} and {arrays['sem'].shape}")
    _check_shapes(path, arrays, arrays["gt_occ_pre"].shape, arrays["views"].shape[0],
                  arrays["sem"].shape[-1])
    for name in ("start", "end", "push_height"):
        if not np.all(np.isfinite(arrays[name])):
            raise MsdmError(f"push shard {path}: {name} = {arrays[name]} is not finite")
    return save_npz_atomic(path, dict(
        gt_occ_pre=arrays["gt_occ_pre"].astype(np.uint8),
        gt_occ_post=arrays["gt_occ_post"].astype(np.uint8),
        gt_sem_pre=arrays["gt_sem_pre"].astype(np.uint8),
        gt_sem_post=arrays["gt_sem_post"].astype(np.uint8),
        hits=to_float16(arrays["hits"]), free=to_float16(arrays["free"]),
        sem=to_float16(arrays["sem"]), views=arrays["views"].astype(np.int16),
        swept=(arrays["swept"] != 0).astype(np.uint8), start=arrays["start"].astype(np.float32),
        end=arrays["end"].astype(np.float32),
        push_height=arrays["push_height"].astype(np.float32)))


def read_push_shard(manifest: MapManifest, sample: int) -> dict[str, np.ndarray]:
    """The arrays of push ``sample`` (``SHARD_ARRAYS``), checked against the manifest."""
    path = manifest.directory / manifest.shards[sample]
    arrays = load_npz(path, SHARD_ARRAYS, "push shard")
    num_views = arrays["views"].shape[0] if arrays["views"].ndim == 1 else -1
    if num_views < 1:
        raise MsdmError(f"push shard {path} holds no views")
    _check_shapes(path, arrays, manifest.shape, num_views, manifest.num_classes)
    return arrays


def _check_shapes(path: Path, arrays: dict[str, np.ndarray], shape: tuple[int, int, int],
                  num_views: int, num_classes: int) -> None:
    """``MsdmError`` naming the first array whose shape does not follow from the others."""
    x, y, z = shape
    expected = {"gt_occ_pre": (x, y, z), "gt_occ_post": (x, y, z), "gt_sem_pre": (x, y),
                "gt_sem_post": (x, y), "hits": (num_views, x, y, z), "free": (num_views, x, y, z),
                "sem": (num_views, x, y, num_classes), "views": (num_views,), "swept": (x, y, z),
                "start": (3,), "end": (3,), "push_height": ()}
    for name, want in expected.items():
        if arrays[name].shape != want:
            raise MsdmError(f"push shard {path}: {name} has shape {arrays[name].shape}, "
                            f"expected {want}")


class PushDataset(SequenceDataset):
    """Pushes with seeded view sequences (see the module docstring); items are ``PushSequence``."""

    def __init__(self, directory: str | os.PathLike, samples: list[int] | None = None, *,
                 max_views: int = 10, seed: int = 0, augment: bool = False,
                 min_views: int = 1, motion: bool = False):
        """
        Args:
            directory, max_views, min_views, seed, augment: as ``map_dataset.MapDataset``.
            samples: manifest indices of the pushes to serve (all when None).
            motion: also serve each push's true motion field, from the ``push_<i>.json``
                record beside its shard (``object_motion.push_motion_field``).
        """
        super().__init__(read_push_manifest(directory), samples, max_views=max_views,
                         seed=seed, augment=augment, what="push", min_views=min_views)
        self.motion = motion
        self.grid = (VoxelGrid.of_shape(self.manifest.voxel_size, self.manifest.shape)
                     if motion else None)

    def __getitem__(self, i: int) -> PushSequence:
        sample = self.indices[i]
        a = read_push_shard(self.manifest, sample)
        chosen, mirror = self.draw(sample, a["views"].shape[0])

        def tensor(arr: np.ndarray, x_axis: int, dtype=torch.float32) -> torch.Tensor:
            arr = np.flip(arr, axis=x_axis) if mirror else arr
            return torch.from_numpy(np.ascontiguousarray(arr)).to(dtype)

        def point(p: np.ndarray) -> torch.Tensor:
            p = p.astype(np.float32) * (np.array([-1.0, 1.0, 1.0], np.float32) if mirror else 1.0)
            return torch.from_numpy(p)

        motion = known = None
        if self.motion:
            field = push_motion_field(
                (self.manifest.directory / self.manifest.shards[sample]).with_suffix(".json"),
                self.grid)
            flip = np.array([-1.0, 1.0], np.float32) if mirror else 1.0
            motion, known = tensor(field.displacement * flip, 0), tensor(field.known, 0)
        return PushSequence(
            gt_occ_pre=tensor(a["gt_occ_pre"], 0), gt_occ_post=tensor(a["gt_occ_post"], 0),
            gt_sem_pre=tensor(a["gt_sem_pre"], 0, torch.int64),
            gt_sem_post=tensor(a["gt_sem_post"], 0, torch.int64),
            hits=tensor(a["hits"][chosen], 1), free=tensor(a["free"][chosen], 1),
            sem=tensor(a["sem"][chosen], 1), swept=tensor(a["swept"], 0),
            start=point(a["start"]), end=point(a["end"]), sample=sample, motion=motion,
            motion_known=known,
        )


def collate_pushes(items: list[PushSequence]) -> PushBatch:
    """Stack ``PushSequence`` items into a ``PushBatch``, zero-padding shorter sequences
    (``map_dataset.collate``; ``motion`` and ``motion_known`` None unless the items have
    them)."""
    return collate(items, PushBatch)
