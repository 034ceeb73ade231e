"""``msdm scene check``: validate a scene file and report what the candidate views see."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.scene.scene_file import Scene, load_scene
from msdm_drake.scene.station import ShelfStation


def visible_pixels(scene: Scene, station: ShelfStation | None = None) -> np.ndarray:
    """[num objects] pixels showing each object, summed over all candidate views.

    ``station`` must have ``label_mode="object"``; by default one is built for ``scene``.
    """
    if station is None:
        station = ShelfStation(scene, label_mode="object")
    else:
        station.set_scene(scene)
    return station.renderer.object_visible_pixels().sum(axis=0)


def check_scene_file(path: str | Path, voxel_size: float = 0.01) -> dict:
    """Loads and validates ``path`` (MsdmError on any problem) and reports on it.

    Returns ``{"file", "name", "valid", "objects", "voxel_size", "occupied_voxels", "views",
    "visible_pixels": [{"index", "class", "pixels"}]}``.
    """
    scene = load_scene(path)
    grid = VoxelGrid(voxel_size)
    gt = ground_truth(scene, grid)
    station = ShelfStation(scene, label_mode="object")
    pixels = visible_pixels(scene, station) if scene.objects else np.zeros(0, int)
    return {
        "file": str(path), "name": scene.name, "valid": True, "objects": len(scene.objects),
        "voxel_size": voxel_size, "occupied_voxels": int(gt.occupancy.sum()),
        "views": len(station.views),
        "visible_pixels": [{"index": i, "class": o.class_name, "pixels": int(p)}
                           for i, (o, p) in enumerate(zip(scene.objects, pixels))],
    }
