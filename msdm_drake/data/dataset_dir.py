"""The start shared by the dataset generators (``generate_maps``, ``generate_pushes``)."""

from __future__ import annotations

from pathlib import Path

from msdm_drake.learning.map_dataset import check_generation
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.scene.station import ShelfStation


def open_dataset_dir(out: str, dataset_format: str, voxel_size: float, generation: dict,
                     defaults: dict | None = None) -> tuple[Path, VoxelGrid, int]:
    """Check the directory ``out`` for a run that generates (or completes) a dataset of
    ``dataset_format`` with ``generation`` (``map_dataset.check_generation``, ``defaults``
    for parameters older manifests lack), create it, and return it with the grid of
    ``voxel_size`` (metres) and the number of the station's candidate views.

    Raises:
        MsdmError: ``out`` holds a dataset generated with other parameters.
    """
    out = Path(out)
    check_generation(out, dataset_format, voxel_size, generation, defaults)
    out.mkdir(parents=True, exist_ok=True)
    return out, VoxelGrid(voxel_size), len(ShelfStation().views)
