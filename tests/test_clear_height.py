"""The compartment's clear height: a station setting that sizes the shelf, the grid, the
scenes and the views."""

import json
import math

import numpy as np
import pytest
from pydrake.common.yaml import yaml_load_typed

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.scene.catalog import DEFAULT_CATALOG
from msdm_drake.scene.sampler import (
    HEADROOM,
    SamplerConfig,
    fits_upright,
    lowest_clear_height,
    sample_scene,
)
from msdm_drake.scene.scene_file import Scene, SceneObject
from msdm_drake.scene.scene_geometry import find_geometry_problems, object_bounds_S
from msdm_drake.scene.shelf import shelf_boxes
from msdm_drake.scene.station import ShelfStation, StationConfig
from msdm_drake.systems.episode_diagram import EpisodeConfig, load_episode_config, scenario_to_dict


def test_the_grid_spans_the_clear_height():
    grid = VoxelGrid(0.01, 0.31)
    assert grid.shape == (80, 40, 31) and grid.height == pytest.approx(0.31)
    assert VoxelGrid(0.01, 31 * 0.01) == grid  # Stored as whole voxels: one grid, one key.
    np.testing.assert_allclose(grid.upper, [0.4, 0.4, 0.31])
    assert VoxelGrid.of_shape(0.01, (80, 40, 31)) == grid
    assert Belief.prior(grid).grid == grid
    assert VoxelGrid(0.005, 0.31).shape == (160, 80, 62)
    with pytest.raises(MsdmError, match="does not divide"):
        VoxelGrid(0.01, 0.305)
    with pytest.raises(MsdmError, match="clear height"):
        VoxelGrid(0.01, 0.05)
    with pytest.raises(MsdmError, match="do not fit"):
        VoxelGrid.of_shape(0.01, (80, 41, 31))


def test_the_lowest_height_fits_every_class_upright_with_a_centimetre_to_spare():
    height = lowest_clear_height()
    tallest = max(max(c.height(s) for s in c.scales) for c in DEFAULT_CATALOG.classes)
    assert height == pytest.approx(0.31) and tallest + HEADROOM <= height < tallest + 0.02
    assert all(fits_upright(c, height) for c in DEFAULT_CATALOG.classes)
    assert load_episode_config(None, "authors").station.clear_height == height


def test_scenes_keep_to_the_classes_that_fit():
    for kind in ("random", "dense"):
        for seed in range(3):
            scene = sample_scene(kind, seed, clear_height=0.2)
            assert scene.objects
            for obj in scene.objects:
                assert object_bounds_S(obj)[1][2] <= 0.2, obj
    only_chips = SamplerConfig(class_weights={c.name: 0.0 for c in DEFAULT_CATALOG.classes
                                              if c.name != "chips_can"})
    assert sample_scene("random", 0, config=only_chips, clear_height=0.31).objects
    with pytest.raises(MsdmError, match="no class"):
        sample_scene("random", 0, config=only_chips, clear_height=0.2)


def test_the_station_is_built_to_the_height_and_refuses_what_does_not_fit():
    top = dict((name, (size, centre)) for name, size, centre in shelf_boxes(0.31))["top"]
    assert top[1][2] - top[0][2] / 2 == pytest.approx(0.31)  # The top board's underside.
    config = StationConfig(clear_height=0.31)
    chips = SceneObject("chips_can", (0.0, 0.2, 0.0), (0.0, 0.0, 0.0), 1.1)
    station = ShelfStation(Scene((chips,)), config)
    assert station.config.placement.clear_height == 0.31
    tall = SceneObject("chips_can", (0.0, 0.2, 0.0), (0.0, 0.0, 0.0), 1.1)
    low = StationConfig(clear_height=0.25)
    with pytest.raises(MsdmError, match="above the compartment's clear height 0.25 m"):
        ShelfStation(Scene((tall,)), low)
    assert find_geometry_problems(Scene((tall,)), clear_height=0.25)
    assert not find_geometry_problems(Scene((tall,)), clear_height=0.31)
    with pytest.raises(MsdmError, match="clear_height"):
        StationConfig(clear_height=0.9).validate()


def test_the_authors_world_has_its_grid_camera_views_and_stop_rule():
    config = load_episode_config(None, "authors")
    assert config.grid.shape == (80, 40, 31)
    assert config.station.views.layout == "arrays" and config.policy.stop.measure == "columns"
    camera = config.station.camera  # 640 x 480 with PyBullet's 58° vertical field of view.
    assert (camera.width, camera.height) == (640, 480)
    assert math.degrees(2 * math.atan(240 / camera.focal_y())) == pytest.approx(58.0)
    assert camera.focal_x() == pytest.approx(camera.focal_y())
    config.validate()


def test_the_authors_scenario_as_plain_values_keeps_the_camera_variant():
    """A batch's meta file keeps the scenario as plain values; the camera's field of view
    (a Drake variant, ``!FovDegrees``) keeps its tag, and the values read back as the same
    scenario."""
    config = load_episode_config(None, "authors")
    plain = scenario_to_dict(config)
    assert plain["station"]["camera"]["focal"] == {"_tag": "!FovDegrees", "y": 58.0}
    back = yaml_load_typed(schema=EpisodeConfig, data=json.dumps(plain))
    assert scenario_to_dict(back) == plain
