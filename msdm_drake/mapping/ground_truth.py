"""Ground-truth occupancy and top-down semantics of a scene, on a voxel grid in S.

A voxel is occupied when its centre lies inside an object (the shelf structure is excluded).
The top-down semantic map holds, per (x, y) column, the class id of the highest occupied
voxel, and 0 (background) where the column is empty. For the built-in primitives the
point-in-shape test is exact; user meshes use trimesh's point-in-mesh test.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.scene.catalog import DEFAULT_CATALOG, Catalog
from msdm_drake.scene.scene_file import Scene
from msdm_drake.scene.scene_geometry import object_bounds_S


@dataclass(frozen=True)
class GroundTruth:
    """Attributes:
    occupancy: bool [x, y, z], True where the voxel centre is inside an object.
    classes: uint8 [x, y, z], class id of the object containing the centre, 0 elsewhere.
    objects: int16 [x, y, z], index of that object in the scene, -1 elsewhere.
    semantic: uint8 [x, y], top-down class map (highest occupied voxel's class, 0 if empty).
    """

    occupancy: np.ndarray
    classes: np.ndarray
    objects: np.ndarray
    semantic: np.ndarray


def top_occupied(occupancy: np.ndarray) -> np.ndarray:
    """(X, Y) int, the z index of each column's highest occupied voxel of an [x, y, z]
    occupancy; -1 in an empty column."""
    top = occupancy.shape[2] - 1 - np.argmax(occupancy[:, :, ::-1], axis=2)
    return np.where(occupancy.any(axis=2), top, -1)


def top_label(labels: np.ndarray, top: np.ndarray, empty: int) -> np.ndarray:
    """(X, Y) the label of each column's voxel ``top`` (``top_occupied``), ``empty`` where it
    is -1."""
    label = np.take_along_axis(labels, np.maximum(top, 0)[..., None], axis=2)[..., 0]
    return np.where(top >= 0, label, empty)


def _top_down(classes: np.ndarray) -> np.ndarray:
    return top_label(classes, top_occupied(classes > 0), 0).astype(np.uint8)


def ground_truth(scene: Scene, grid: VoxelGrid, catalog: Catalog = DEFAULT_CATALOG) -> GroundTruth:
    """Voxelises the scene's objects (poses in S) onto ``grid``."""
    xs, ys, zs = grid.axis_centres()
    objects = np.full(grid.shape, -1, dtype=np.int16)
    classes = np.zeros(grid.shape, dtype=np.uint8)
    for i, obj in enumerate(scene.objects):
        cls = catalog.by_name(obj.class_name)
        lo, hi = object_bounds_S(obj, catalog)
        sl = []
        for axis_centres, a, b in zip((xs, ys, zs), lo, hi):
            i0, i1 = np.searchsorted(axis_centres, [a, b + 1e-12])
            sl.append(slice(int(i0), int(i1)))
        if any(s.start >= s.stop for s in sl):
            continue
        p_S = np.stack(np.meshgrid(xs[sl[0]], ys[sl[1]], zs[sl[2]], indexing="ij"), axis=-1)
        X_OS = obj.X_SO.inverse()
        p_O = p_S @ X_OS.rotation().matrix().T + X_OS.translation()
        if cls.mesh is None:
            inside = cls.contains(p_O, obj.scale)
        else:
            inside = _mesh_contains(cls.mesh, obj.scale, p_O)
        block = objects[tuple(sl)]
        block[inside] = i
        classes[tuple(sl)][inside] = cls.id
    return GroundTruth(objects >= 0, classes, objects, _top_down(classes))


def _mesh_contains(mesh_path, scale: float, p_O: np.ndarray) -> np.ndarray:
    import trimesh

    mesh = trimesh.load(mesh_path, force="mesh")
    mesh.apply_scale(scale)
    flat = p_O.reshape(-1, 3)
    return mesh.contains(flat).reshape(p_O.shape[:-1])
