"""Tiny training datasets for the trainers' tests: shards drawn from a sampler, and their
manifest."""

import json
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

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


def dataset_fixture(prefix: str, sample, write_shard, write_manifest, grid, num_views: int,
                    seed: int):
    """A module-scoped pytest fixture: the :func:`write_dataset` of ``sample(rng)`` (a
    generator seeded with ``seed``) in a fresh folder."""

    @pytest.fixture(scope="module")
    def dataset(tmp_path_factory):
        rng = np.random.default_rng(seed)
        return write_dataset(tmp_path_factory.mktemp(prefix), prefix, lambda: sample(rng),
                             write_shard, write_manifest, grid, num_views)

    return dataset


def epoch_pairs(plain, mirrored, epochs: int):
    """``(plain[i], mirrored[i])`` for every item of every epoch, both datasets set to it."""
    for epoch in range(epochs):
        plain.set_epoch(epoch)
        mirrored.set_epoch(epoch)
        for i in range(len(plain)):
            yield plain[i], mirrored[i]
