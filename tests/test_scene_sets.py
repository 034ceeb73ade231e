"""``msdm scene sample-set``: scenes kept only with enough hidden objects, an index, reruns."""

import json

import pytest

from msdm_drake.errors import MsdmError
from msdm_drake.eval.hidden_objects import hidden_objects
from msdm_drake.eval.scene_sets import SceneSetJob, sample_scene_set
from msdm_drake.scene.scene_file import load_scene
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
