"""Hidden objects (no candidate view sees them), found by rendering and cached, and the
episode record's hidden-object recall."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from msdm_drake.eval import hidden_objects as hidden_module
from msdm_drake.eval.episode import run_episode
from msdm_drake.eval.hidden_objects import hidden_objects, visibility_key, visible_pixels
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.scene.camera import wrist_camera_config
from msdm_drake.scene.scene_file import load_scene
from msdm_drake.scene.station import StationConfig
from msdm_drake.scene.views import load_views

WALL = Path(__file__).parents[1] / "experiments" / "scenes" / "handcrafted" / "hc_00_wall.yaml"


def test_a_hidden_object_is_found_once_then_read_from_the_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("MSDM_CACHE_DIR", str(tmp_path))
    scene = load_scene(WALL)
    assert hidden_objects(scene) == (0,)  # The wall hides the object behind it.
    assert len(list((tmp_path / "visibility").glob("*.json"))) == 1

    def no_rendering(*args, **kwargs):
        raise AssertionError("rendered again")

    monkeypatch.setattr(hidden_module, "ShelfStation", no_rendering)
    pixels = visible_pixels(scene)
    assert pixels[0] == 0 and pixels[1:].min() > 0
    small = StationConfig(camera=wrist_camera_config())
    small.camera.width, small.camera.height = 320, 240
    assert visibility_key(scene, small) != visibility_key(scene, StationConfig())
    with pytest.raises(AssertionError, match="rendered again"):
        visible_pixels(scene, small)
    views = load_views()  # Other IK solutions of the same view settings: another key.
    moved = replace(views, q=views.q + 1e-3)
    assert visibility_key(scene, StationConfig(), views) != visibility_key(
        scene, StationConfig(), moved)
    with pytest.raises(AssertionError, match="rendered again"):
        visible_pixels(scene, views=moved)


def test_the_episode_record_carries_the_authors_metrics(tmp_path, monkeypatch):
    monkeypatch.setenv("MSDM_CACHE_DIR", str(tmp_path))
    record = run_episode(WALL, "random", 2, 0, kinematic_views=True)
    final = record["final"]
    assert final["hidden_objects"] == [0]
    assert sum(final["occ_confusion"]) == int(np.prod(VoxelGrid().shape))
    for entry in [*record["steps"], final]:
        assert 0.0 <= entry["hidden_occ_recall"] <= 1.0
        assert entry["hidden_sem_recall"] is None or 0.0 <= entry["hidden_sem_recall"] <= 1.0
        tp, fp, fn, _ = entry["occ_confusion"]
        assert entry["occ_iou"] == pytest.approx(tp / (tp + fp + fn))
