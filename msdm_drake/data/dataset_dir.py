"""The start shared by the dataset generators (``generate_maps``, ``generate_pushes``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from msdm_drake.learning.map_dataset import check_generation
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.scene.camera import camera_info
from msdm_drake.scene.station import StationConfig
from msdm_drake.scene.views import load_views


def world_record(station: StationConfig, views_per_scene: int | None) -> dict:
    """The world a dataset was made in, for its manifest's ``generation``: the compartment's
    clear height, the camera's image (size in pixels, focal lengths in pixels, depth range in
    metres), the candidate views' settings and how many of them each sample observes (None:
    all)."""
    camera, info = station.camera, camera_info(station.camera)
    return {"clear_height": float(station.clear_height),
            "camera": {"width": info.width(), "height": info.height(),
                       "focal_x": round(info.focal_x(), 6),
                       "focal_y": round(info.focal_y(), 6),
                       "z_near": camera.z_near, "z_far": camera.z_far},
            "views": station.views.key_fields(), "views_per_scene": views_per_scene}


def station_key(station: StationConfig) -> str:
    """A worker process's key for the station it built: the whole configuration as YAML
    (a worker rebuilds its station when the next job's key differs)."""
    from pydrake.common.yaml import yaml_dump_typed

    return yaml_dump_typed(station)


def observed_views(num_views: int, views_per_scene: int | None, seed: int) -> np.ndarray:
    """The sorted candidate views a scene of ``seed`` is observed from: all, or
    ``views_per_scene`` of them drawn without replacement."""
    if views_per_scene is None or views_per_scene >= num_views:
        return np.arange(num_views)
    rng = np.random.default_rng([seed, num_views])
    return np.sort(rng.choice(num_views, size=views_per_scene, replace=False))


def open_dataset_dir(out: str, dataset_format: str, voxel_size: float, generation: dict,
                     defaults: dict | None = None,
                     station: StationConfig | None = None) -> tuple[Path, VoxelGrid, int]:
    """Check the directory ``out`` for a run that generates (or completes) a dataset of
    ``dataset_format`` with ``generation`` (``map_dataset.check_generation``, ``defaults``
    for parameters older manifests lack), create it, and return it with the grid of
    ``voxel_size`` (metres) over the compartment of ``station`` and the number of its
    candidate views.

    Raises:
        MsdmError: ``out`` holds a dataset generated with other parameters.
    """
    station = station or StationConfig()
    out = Path(out)
    check_generation(out, dataset_format, voxel_size, generation, defaults)
    out.mkdir(parents=True, exist_ok=True)
    views = load_views(station.placement, station.views)
    return out, VoxelGrid(voxel_size, station.clear_height), len(views)
