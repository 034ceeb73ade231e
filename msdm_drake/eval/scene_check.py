"""``msdm scene check``: validate a scene file and report what the candidate views see."""

from __future__ import annotations

from pathlib import Path


from msdm_drake.eval.hidden_objects import hidden_indices, hidden_voxel_share, visible_pixels
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.scene.scene_file import load_scene
from msdm_drake.scene.station import ShelfStation, StationConfig


def check_scene_file(path: str | Path, voxel_size: float = 0.01,
                     config: StationConfig | None = None) -> dict:
    """Loads and validates ``path`` (MsdmError on any problem) and reports on it, with the
    candidate views of ``config`` (default: the default station's).

    Returns ``{"file", "name", "valid", "objects", "voxel_size", "occupied_voxels", "views",
    "visible_pixels": [{"index", "class", "pixels"}], "hidden_objects": [index, ...],
    "hidden_voxel_share"}``: the objects no view shows in any pixel, and the share of the
    ground-truth occupied voxels that belong to them.
    """
    scene = load_scene(path)
    config = config or StationConfig()
    grid = VoxelGrid(voxel_size)
    gt = ground_truth(scene, grid)
    station = ShelfStation(scene, config, label_mode="object")
    pixels = visible_pixels(scene, config, station=station)
    hidden = hidden_indices(pixels)
    return {
        "file": str(path), "name": scene.name, "valid": True, "objects": len(scene.objects),
        "voxel_size": voxel_size, "occupied_voxels": int(gt.occupancy.sum()),
        "views": len(station.views),
        "visible_pixels": [{"index": i, "class": o.class_name, "pixels": int(p)}
                           for i, (o, p) in enumerate(zip(scene.objects, pixels))],
        "hidden_objects": hidden,
        "hidden_voxel_share": hidden_voxel_share(gt, hidden),
    }
