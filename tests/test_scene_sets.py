"""``msdm scene sample-set``: scenes kept only with enough hidden objects, an index, reruns."""

import json
from types import SimpleNamespace

import numpy as np
import pytest

from msdm_drake.errors import MsdmError
from msdm_drake.eval import scene_sets
from msdm_drake.eval.hidden_objects import hidden_objects, hidden_voxel_share
from msdm_drake.eval.scene_sets import SceneSetJob, sample_scene_set
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.scene.scene_file import Scene, SceneObject, load_scene
from msdm_drake.scene.station import StationConfig


def test_a_set_keeps_the_scenes_that_hide_enough_and_resumes(tmp_path, monkeypatch):
    monkeypatch.setenv("MSDM_CACHE_DIR", str(tmp_path / "cache"))
    out = tmp_path / "set"
    job = SceneSetJob(str(out), "hard", 2, 11, 1, StationConfig(), "default", max_tries=30)
    index = sample_scene_set(job)
    assert len(index["scenes"]) == 2 and index["tried"] >= 2
    for entry in index["scenes"]:
        scene = load_scene(out / entry["file"])
        assert entry["file"] == f"hard_{entry['seed']}.yaml"
        assert list(hidden_objects(scene)) == entry["hidden"] and len(entry["hidden"]) >= 1
        assert 0.0 < entry["hidden_voxel_share"] < 1.0
    assert sorted(p.name for p in out.glob("*.yaml")) == sorted(e["file"] for e in
                                                                index["scenes"])
    assert json.loads((out / "index.json").read_text()) == index
    assert sample_scene_set(job) == index  # A rerun finds the same set.
    with pytest.raises(MsdmError, match="other settings"):
        sample_scene_set(SceneSetJob(str(out), "hard", 2, 12, 1, StationConfig()))


def test_a_set_that_cannot_be_filled_says_so(tmp_path, monkeypatch):
    monkeypatch.setenv("MSDM_CACHE_DIR", str(tmp_path / "cache"))
    job = SceneSetJob(str(tmp_path / "set"), "random", 1, 0, 50, StationConfig(), max_tries=2)
    with pytest.raises(MsdmError, match="only 0 of 2 random scenes have 50 hidden objects"):
        sample_scene_set(job)
    with pytest.raises(MsdmError, match="kind"):
        sample_scene_set(SceneSetJob(str(tmp_path / "x"), "odd", 1, 0, 1, StationConfig()))
    with pytest.raises(MsdmError, match="min_hidden_share 1.5"):
        sample_scene_set(SceneSetJob(str(tmp_path / "x"), "hard", 1, 0, 1, StationConfig(),
                                     min_hidden_share=1.5))


def test_a_set_keeps_only_the_scenes_whose_hidden_objects_hold_enough(tmp_path, monkeypatch):
    """Seed 0 hides a tuna can, seed 1 a sugar box, each behind a visible master chef can;
    a share between theirs keeps seed 1 only (settling and rendering stubbed out)."""
    behind = {0: "tuna_fish_can", 1: "sugar_box"}
    scenes = {seed: Scene((SceneObject(name, (0.0, 0.3, 0.0)),
                           SceneObject("master_chef_can", (0.0, 0.1, 0.0))))
              for seed, name in behind.items()}
    monkeypatch.setattr(scene_sets, "sample_settled_scene",
                        lambda kind, seed, clear_height: SimpleNamespace(scene=scenes[seed]))
    monkeypatch.setattr(scene_sets, "ShelfStation", lambda *args, **kwargs: None)
    monkeypatch.setattr(scene_sets, "visible_pixels",
                        lambda scene, config, station: np.array([0, 100]))
    grid = VoxelGrid(0.01)
    share = {seed: hidden_voxel_share(ground_truth(scene, grid), [0])
             for seed, scene in scenes.items()}
    assert share[0] < share[1]
    bar = (share[0] + share[1]) / 2
    job = SceneSetJob(str(tmp_path / "set"), "hard", 1, 0, 1, StationConfig(), max_tries=2,
                      min_hidden_share=bar)
    index = sample_scene_set(job)
    assert [e["seed"] for e in index["scenes"]] == [1] and index["tried"] == 2
    assert index["scenes"][0]["hidden_voxel_share"] == round(share[1], 4)
    assert index["settings"]["min_hidden_share"] == bar
    assert not (tmp_path / "set" / "hard_0.yaml").exists()
