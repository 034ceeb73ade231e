"""Ground truth: voxel volumes match the analytic volumes of the built-in shapes."""

import numpy as np
import pytest

from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.scene.catalog import DEFAULT_CATALOG
from msdm_drake.scene.scene_file import Scene, SceneObject


def _surface_area(cls, scale):
    area = 0.0
    for p in cls.scaled_parts(scale):
        dx, dy, dz = p.size
        area += 2 * (dx * dy + dy * dz + dz * dx) if p.kind == "box" else (
            np.pi * dx * dz + 2 * np.pi * (dx / 2) ** 2)
    return area


@pytest.mark.parametrize("cls", DEFAULT_CATALOG.classes, ids=lambda c: c.name)
def test_volume_matches_analytic(cls):
    """Per pose the error is bounded by half a voxel layer over the surface; over random
    poses it averages out to within 2 % of the analytic volume."""
    grid = VoxelGrid(0.005)
    rng = np.random.default_rng(cls.id)
    errors = []
    for _ in range(8):
        scale = float(rng.choice(cls.scales))
        obj = SceneObject(cls.name, (rng.uniform(-0.1, 0.1), rng.uniform(0.12, 0.2), 0.0),
                          (0.0, 0.0, rng.uniform(0, 360)), scale)
        gt = ground_truth(Scene((obj,)), grid)
        measured = gt.occupancy.sum() * grid.voxel_size**3
        exact = cls.volume(scale)
        assert abs(measured - exact) <= _surface_area(cls, scale) * grid.voxel_size / 2
        errors.append((measured - exact) / exact)
    assert abs(np.mean(errors)) < 0.02


@pytest.mark.parametrize("voxel", [0.02, 0.01, 0.005])
def test_top_down_semantics_is_highest_class(voxel):
    grid = VoxelGrid(voxel)
    can = SceneObject("master_chef_can", (0.0, 0.2, 0.0))
    soup_on_top = SceneObject("tomato_soup_can", (0.0, 0.2, 0.139))
    gt = ground_truth(Scene((can, soup_on_top)), grid)
    ix, iy = grid.index_of(np.array([0.0, 0.2, 0.0]))[0][:2]
    assert gt.semantic[ix, iy] == 4
    ix, iy = grid.index_of(np.array([0.045, 0.2, 0.0]))[0][:2]  # outside the soup can only
    assert gt.semantic[ix, iy] == 1
    assert gt.semantic[0, 0] == 0
    assert set(np.unique(gt.classes)) == {0, 1, 4}
    assert gt.occupancy.shape == grid.shape and gt.semantic.shape == grid.shape[:2]


def test_objects_index_identifies_each_object():
    grid = VoxelGrid(0.01)
    scene = Scene((SceneObject("sugar_box", (-0.2, 0.1, 0.0)),
                   SceneObject("sugar_box", (0.2, 0.1, 0.0))))
    gt = ground_truth(scene, grid)
    assert set(np.unique(gt.objects)) == {-1, 0, 1}
    assert (gt.objects == 0).sum() == (gt.objects == 1).sum()
