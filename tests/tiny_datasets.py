"""Tiny training datasets for the trainers' tests: shards drawn from a sampler, and their
manifest."""

import json
from collections.abc import Callable
from pathlib import Path

from msdm_drake.mapping.belief import NUM_CLASSES


def write_dataset(root: Path, prefix: str, sample: Callable[[], object], write_shard,
                  write_manifest, grid, num_views: int, count: int = 8) -> Path:
    """``count`` shards ``PREFIX_00000.npz``, ... of ``sample()`` (the shard's arrays, or
    ``(arrays, record)`` with a record written beside the shard as ``.json``), then the
    manifest; returns ``root``."""
    names = []
    for i in range(count):
        name = f"{prefix}_{i:05d}.npz"
        drawn = sample()
        arrays, record = drawn if isinstance(drawn, tuple) else (drawn, None)
        write_shard(root / name, **arrays)
        if record is not None:
            (root / name.replace(".npz", ".json")).write_text(json.dumps(record))
        names.append(name)
    write_manifest(root, voxel_size=grid.voxel_size, shape=grid.shape, num_classes=NUM_CLASSES,
                   num_views=num_views, shards=names)
    return root
