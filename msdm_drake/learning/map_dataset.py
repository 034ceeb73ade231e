"""The map dataset (format ``msdm-maps/1``): reader, torch Dataset and shard writer.

Layout of a dataset directory::

    manifest.json      {"format": "msdm-maps/1",
                        "voxel_size": 0.01,            # m
                        "shape": [80, 40, 40],         # grid voxels X, Y, Z
                        "num_classes": 15,             # semantic labels, background included
                        "num_views": 24,               # V, views stored per scene
                        "shards": ["scene_00000.npz", ...]}   # one per scene, relative names
    scene_00000.npz    one scene (np.savez_compressed), arrays in the grid's [x, y, z] order:
        gt_occ  uint8   (X, Y, Z)     1 where the voxel centre is inside an object
        gt_sem  uint8   (X, Y)        class of the highest occupied voxel, 0 if none
        hits    float16 (V, X, Y, Z)  per view: naive occupied evidence (counts) of that view
        free    float16 (V, X, Y, Z)  per view: naive free evidence (counts)
        sem     float16 (V, X, Y, K)  per view: semantic evidence (counts) per column and class
        views   int16   (V,)          the candidate-view index each row was taken from

The per-view evidence is what the naive update of one observation adds to a prior of zero
(``naive_update.Evidence`` of that view alone). Write shards with ``write_map_shard`` and the
manifest with ``write_manifest`` (both atomic: a temporary file, then ``os.replace``), so an
interrupted generator never leaves a half-written file under a final name.

``MapDataset`` yields, per scene, a random sequence of ``l`` views, ``l`` uniform in
``[1, min(max_views, V)]``, drawn without replacement from a generator seeded by
``(seed, epoch, scene index)``; with ``augment`` it mirrors the scene in x (x -> -x in S, a
flip of the x axis of every array) with probability 1/2. Scenes are split into train and
validation sets by a seeded permutation (``split_scenes``).

The manifest functions take the dataset format, and the shard helpers (``save_npz_atomic``,
``load_npz``, ``to_float16``, ``draw_sequence``), ``SequenceDataset`` and the DataLoader's
``collate`` are shared with the push dataset (``push_dataset``, format ``msdm-pushes/1``).
"""

from __future__ import annotations

import json
import os
import zipfile
import zlib
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch.utils.data import Dataset

from msdm_drake.errors import MsdmError
from msdm_drake.files import atomic_write, write_text_atomic
from msdm_drake.learning.format_json import read_format_json

MAPS_FORMAT = "msdm-maps/1"
MANIFEST_NAME = "manifest.json"
_FLOAT16_MAX = float(np.finfo(np.float16).max)


@dataclass(frozen=True)
class MapManifest:
    """The parsed ``manifest.json`` of a map (or push) dataset; one shard per scene (push)."""

    directory: Path
    voxel_size: float
    shape: tuple[int, int, int]
    num_classes: int
    num_views: int
    shards: tuple[str, ...]
    generation: dict | None = None


@dataclass(frozen=True)
class MapSequence:
    """One training item: a scene's ground truth and ``l`` views of evidence (float32 tensors).

    Attributes:
        gt_occ: (X, Y, Z) 0/1.
        gt_sem: (X, Y) int64 class ids.
        hits, free: (l, X, Y, Z) counts.
        sem: (l, X, Y, K) counts.
        scene: index of the scene in the manifest.
    """

    gt_occ: torch.Tensor
    gt_sem: torch.Tensor
    hits: torch.Tensor
    free: torch.Tensor
    sem: torch.Tensor
    scene: int


@dataclass(frozen=True)
class MapBatch:
    """A batch of sequences padded to the longest one, batch first.

    Attributes:
        gt_occ: (B, X, Y, Z); gt_sem: (B, X, Y) int64.
        hits, free: (B, L, X, Y, Z); sem: (B, L, X, Y, K); zero after a sequence ends.
        valid: (B, L) bool, True for the real steps of each sequence.
    """

    gt_occ: torch.Tensor
    gt_sem: torch.Tensor
    hits: torch.Tensor
    free: torch.Tensor
    sem: torch.Tensor
    valid: torch.Tensor


def write_manifest(directory: str | os.PathLike, *, voxel_size: float,
                   shape: tuple[int, int, int], num_classes: int, num_views: int,
                   shards: list[str], dataset_format: str = MAPS_FORMAT,
                   generation: dict | None = None) -> Path:
    """Write ``directory/manifest.json`` atomically; return its path.

    ``generation``: the generator's parameters that every shard shares (JSON-able; recorded
    as ``"generation"``, checked by :func:`check_generation` when a run resumes).
    """
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    manifest = {"format": dataset_format, "voxel_size": float(voxel_size),
                "shape": [int(n) for n in shape], "num_classes": int(num_classes),
                "num_views": int(num_views), "shards": [str(s) for s in shards]}
    if generation is not None:
        manifest["generation"] = json.loads(json.dumps(generation))
    return write_text_atomic(directory / MANIFEST_NAME, json.dumps(manifest, indent=2) + "\n")


def write_map_shard(path: str | os.PathLike, *, gt_occ: np.ndarray, gt_sem: np.ndarray,
                    hits: np.ndarray, free: np.ndarray, sem: np.ndarray,
                    views: np.ndarray) -> Path:
    """Write one scene's shard (format in the module docstring) atomically; return its path.

    Evidence is clipped to the float16 range. Shapes must agree with each other.
    """
    path = Path(path)
    if path.suffix != ".npz":
        raise MsdmError(f"map shard {path} must end in .npz")
    gt_occ, gt_sem = np.asarray(gt_occ), np.asarray(gt_sem)
    hits, free, sem, views = map(np.asarray, (hits, free, sem, views))
    if gt_occ.ndim != 3 or views.ndim != 1:
        raise MsdmError(f"map shard {path}: gt_occ must be (X, Y, Z) and views (V,), "
                        f"not {gt_occ.shape} and {views.shape}")
    x, y, z = gt_occ.shape
    v = views.shape[0]
    expected = {"gt_sem": (x, y), "hits": (v, x, y, z), "free": (v, x, y, z),
                "views": (v,)}
    for name, arr in (("gt_sem", gt_sem), ("hits", hits), ("free", free), ("views", views)):
        if arr.shape != expected[name]:
            raise MsdmError(f"map shard {path}: {name} has shape {arr.shape}, "
                            f"expected {expected[name]}")
    if sem.ndim != 4 or sem.shape[:3] != (v, x, y):
        raise MsdmError(f"map shard {path}: sem has shape {sem.shape}, expected ({v}, {x}, {y}, K)")

    return save_npz_atomic(path, dict(
        gt_occ=gt_occ.astype(np.uint8), gt_sem=gt_sem.astype(np.uint8), hits=to_float16(hits),
        free=to_float16(free), sem=to_float16(sem), views=views.astype(np.int16)))


def to_float16(a: np.ndarray) -> np.ndarray:
    """Evidence counts as float16, clipped to [0, float16 max]."""
    return np.clip(a, 0.0, _FLOAT16_MAX).astype(np.float16)


def save_npz_atomic(path: Path, arrays: dict[str, np.ndarray]) -> Path:
    """``np.savez_compressed`` to ``path`` atomically; return ``path``."""
    with atomic_write(path, "wb") as f:
        np.savez_compressed(f, **arrays)
    return path


def load_npz(path: Path, names: tuple[str, ...], what: str) -> dict[str, np.ndarray]:
    """The arrays ``names`` of an ``.npz`` file; ``MsdmError`` naming ``what`` if unreadable."""
    try:
        with np.load(path, allow_pickle=False) as npz:
            return {k: npz[k] for k in names}
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile, zlib.error) as e:
        raise MsdmError(f"{what} {path} is unreadable or incomplete ({e})") from e


def draw_sequence(seed: int, epoch: int, item: int, num_views: int, max_views: int,
                  augment: bool, min_views: int = 1) -> tuple[np.ndarray, bool]:
    """The views of one item's sequence and whether to mirror it, seeded by (seed, epoch, item).

    Returns ``(chosen, mirror)``: ``l`` distinct view rows, ``l`` uniform in
    ``[min(min_views, n), n]`` with ``n = min(max_views, num_views)``, and, with ``augment``,
    a fair coin (else False).
    """
    rng = np.random.default_rng([seed, epoch, item])
    longest = min(max_views, num_views)
    length = int(rng.integers(min(min_views, longest), longest + 1))
    chosen = rng.choice(num_views, size=length, replace=False)
    return chosen, augment and bool(rng.integers(2))


def read_manifest(directory: str | os.PathLike,
                  dataset_format: str = MAPS_FORMAT) -> MapManifest:
    """Parse and check ``directory/manifest.json``; every shard it names must exist."""
    directory = Path(directory)
    path = directory / MANIFEST_NAME
    m = read_format_json(path, dataset_format, "manifest",
                         f"{dataset_format} dataset {directory} has no {MANIFEST_NAME}")
    try:
        manifest = MapManifest(
            directory=directory, voxel_size=float(m["voxel_size"]),
            shape=tuple(int(n) for n in m["shape"]), num_classes=int(m["num_classes"]),
            num_views=int(m["num_views"]), shards=tuple(str(s) for s in m["shards"]),
            generation=m.get("generation"))
    except (KeyError, TypeError, ValueError) as e:
        raise MsdmError(f"{path} lacks or mistypes a field ({e})") from e
    if manifest.generation is not None and not isinstance(manifest.generation, dict):
        raise MsdmError(f"{path}: generation must be an object")
    if len(manifest.shape) != 3 or manifest.num_views < 1 or not manifest.shards:
        raise MsdmError(f"{path} needs a 3-D shape, num_views >= 1 and at least one shard")
    for name in manifest.shards:
        if not (directory / name).is_file():
            raise MsdmError(f"{path} names shard {name}, which does not exist")
    return manifest


def check_generation(directory: str | os.PathLike, dataset_format: str, voxel_size: float,
                     generation: dict, defaults: dict | None = None) -> None:
    """Before a generator adds shards to ``directory``: raise :class:`MsdmError` when the
    manifest already there is of another format, another voxel size, or records (manifests
    written before ``generation`` existed do not) other generation parameters than
    ``generation``, naming each difference. A directory without a manifest passes.

    ``defaults``: the parameters' default values, nested as ``generation``. A parameter the
    recorded generation lacks (it predates the parameter) counts as its default there."""
    path = Path(directory) / MANIFEST_NAME
    if not path.is_file():
        return
    try:
        m = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise MsdmError(f"{path} is not valid JSON ({e}); use an empty directory") from e
    if not isinstance(m, dict) or m.get("format") != dataset_format:
        raise MsdmError(f"{directory} holds no {dataset_format} dataset; use another "
                        f"directory")
    wanted = {"voxel_size": float(voxel_size), **json.loads(json.dumps(generation))}
    # The defaults go through JSON as the recorded generation did (tuples become lists).
    recorded = _with_defaults(m.get("generation") or {}, json.loads(json.dumps(defaults or {})))
    recorded = {"voxel_size": m.get("voxel_size"), **recorded}
    keys = ["voxel_size"] + (sorted(wanted.keys() - {"voxel_size"})
                             if "generation" in m else [])
    differ = [f"{k} {recorded.get(k)!r} there, {wanted[k]!r} asked" for k in keys
              if recorded.get(k) != wanted[k]]
    if differ:
        raise MsdmError(f"{directory} was generated with other parameters ({'; '.join(differ)}):"
                        f" resume it with the same ones, or write to another directory")


def _with_defaults(recorded: dict, defaults: dict) -> dict:
    """``recorded`` with every key it lacks, at any depth, taken from ``defaults``."""
    out = dict(recorded)
    for key, value in defaults.items():
        if key not in out:
            out[key] = value
        elif isinstance(out[key], dict) and isinstance(value, dict):
            out[key] = _with_defaults(out[key], value)
    return out


def split_scenes(num_scenes: int, val_fraction: float, seed: int) -> tuple[list[int], list[int]]:
    """Scene indices (train, val) from a seeded permutation; at least one of each when
    ``0 < val_fraction < 1`` and there are two or more scenes."""
    order = np.random.default_rng(seed).permutation(num_scenes)
    n_val = int(round(num_scenes * val_fraction))
    if 0.0 < val_fraction < 1.0 and num_scenes >= 2:
        n_val = min(max(n_val, 1), num_scenes - 1)
    return sorted(order[n_val:].tolist()), sorted(order[:n_val].tolist())


class SequenceDataset(Dataset):
    """A torch Dataset of manifest samples, each served with a seeded view sequence per epoch
    (:func:`draw_sequence`); the base of ``MapDataset`` and ``push_dataset.PushDataset``.

    Attributes:
        manifest: the dataset's manifest.
        indices: manifest indices of the samples served, in order.
        max_views, seed, augment, min_views: the :func:`draw_sequence` parameters.
        epoch: the epoch whose sequences are drawn (``set_epoch``).
    """

    def __init__(self, manifest: MapManifest, indices: list[int] | None, *, max_views: int,
                 seed: int, augment: bool, what: str, min_views: int = 1):
        n = len(manifest.shards)
        self.manifest = manifest
        self.indices = list(range(n)) if indices is None else list(indices)
        if any(not 0 <= s < n for s in self.indices):
            raise MsdmError(f"{what} dataset {manifest.directory} has {n} samples; asked for "
                            f"{self.indices}")
        self.max_views = max_views
        self.min_views = min_views
        self.seed = seed
        self.augment = augment
        self.epoch = 0

    def set_epoch(self, epoch: int) -> None:
        """Draw the sequences of ``epoch`` (each epoch sees new sequences)."""
        self.epoch = epoch

    def __len__(self) -> int:
        return len(self.indices)

    def draw(self, index: int, num_views: int) -> tuple[np.ndarray, bool]:
        """:func:`draw_sequence` of manifest sample ``index`` in the current epoch."""
        return draw_sequence(self.seed, self.epoch, index, num_views, self.max_views,
                             self.augment, self.min_views)


class MapDataset(SequenceDataset):
    """Sequences of views per scene (see the module docstring); items are ``MapSequence``."""

    def __init__(self, directory: str | os.PathLike, scenes: list[int] | None = None, *,
                 max_views: int = 10, seed: int = 0, augment: bool = False,
                 min_views: int = 1):
        """
        Args:
            directory: the dataset directory (holding ``manifest.json``).
            scenes: manifest indices of the scenes to serve (all when None).
            max_views: the longest sequence, ``l <= min(max_views, V)``.
            min_views: the shortest sequence (where the sample has that many views).
            seed: seeds the view sequences and mirroring together with epoch and scene.
            augment: mirror x with probability 1/2.
        """
        super().__init__(read_manifest(directory), scenes, max_views=max_views, seed=seed,
                         augment=augment, what="map", min_views=min_views)

    def __getitem__(self, i: int) -> MapSequence:
        scene = self.indices[i]
        arrays = self._load(scene)
        chosen, mirror = self.draw(scene, arrays["views"].shape[0])

        def tensor(a: np.ndarray, x_axis: int, dtype=torch.float32) -> torch.Tensor:
            a = np.flip(a, axis=x_axis) if mirror else a
            return torch.from_numpy(np.ascontiguousarray(a)).to(dtype)

        return MapSequence(
            gt_occ=tensor(arrays["gt_occ"], 0),
            gt_sem=tensor(arrays["gt_sem"], 0, torch.int64),
            hits=tensor(arrays["hits"][chosen], 1),
            free=tensor(arrays["free"][chosen], 1),
            sem=tensor(arrays["sem"][chosen], 1),
            scene=scene,
        )

    def _load(self, scene: int) -> dict[str, np.ndarray]:
        """The arrays of one shard, checked against the manifest."""
        m = self.manifest
        path = m.directory / m.shards[scene]
        arrays = load_npz(path, ("gt_occ", "gt_sem", "hits", "free", "sem", "views"), "map shard")
        x, y, z = m.shape
        v = arrays["views"].shape[0]
        expected = {"gt_occ": (x, y, z), "gt_sem": (x, y), "hits": (v, x, y, z),
                    "free": (v, x, y, z), "sem": (v, x, y, m.num_classes)}
        for name, shape in expected.items():
            if arrays[name].shape != shape:
                raise MsdmError(f"map shard {path}: {name} has shape {arrays[name].shape}, "
                                f"the manifest implies {shape}")
        if v < 1:
            raise MsdmError(f"map shard {path} holds no views")
        return arrays


#: Item fields that hold one row per view of the sequence (padded by :func:`collate`).
SEQUENCE_FIELDS = ("hits", "free", "sem")


def collate(items: list, batch_type: type) -> Any:
    """Stack dataset items (``MapSequence``, ``push_dataset.PushSequence``) into a
    ``batch_type`` (``MapBatch``, ``push_dataset.PushBatch``) field by field, batch first:
    the ``SEQUENCE_FIELDS`` zero-padded to the longest sequence, ``valid`` (B, L) True for
    the real views of each item, every other field stacked (None where the first item's is
    None)."""
    longest = max(item.hits.shape[0] for item in items)

    def padded(name: str) -> torch.Tensor:
        out = []
        for item in items:
            a = getattr(item, name)
            out.append(torch.cat((a, a.new_zeros((longest - a.shape[0],) + a.shape[1:]))))
        return torch.stack(out)

    def stacked(name: str) -> torch.Tensor | None:
        if getattr(items[0], name) is None:
            return None
        return torch.stack([getattr(item, name) for item in items])

    valid = torch.zeros(len(items), longest, dtype=torch.bool)
    for b, item in enumerate(items):
        valid[b, : item.hits.shape[0]] = True
    return batch_type(**{
        f.name: valid if f.name == "valid" else padded(f.name) if f.name in SEQUENCE_FIELDS
        else stacked(f.name) for f in fields(batch_type)})


def collate_sequences(items: list[MapSequence]) -> MapBatch:
    """Stack ``MapSequence`` items into a ``MapBatch``, zero-padding shorter sequences
    (:func:`collate`)."""
    return collate(items, MapBatch)
