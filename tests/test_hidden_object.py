"""experiments/hidden_object.py: scoring the final map on the object a handcrafted scene hides."""

import json
import sys
from pathlib import Path

import numpy as np
import pytest
from repo_scripts import load_script

from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.ground_truth import GroundTruth

hidden = load_script("experiments/hidden_object.py")
REPO = Path(__file__).resolve().parents[1]


def _truth():
    # Four columns of two voxels: object 0 (class 3) fills column 0, object 1 (class 5)
    # the bottom of columns 1 and 2, column 3 is empty.
    objects = np.full((4, 1, 2), -1, np.int16)
    objects[0, 0, :] = 0
    objects[1:3, 0, 0] = 1
    classes = np.where(objects == 0, 3, np.where(objects == 1, 5, 0)).astype(np.uint8)
    semantic = np.array([[3], [5], [5], [0]], np.uint8)
    return GroundTruth(occupancy=objects >= 0, classes=classes, objects=objects,
                       semantic=semantic)


def _belief(p_occ, sem_ids):
    p = np.asarray(p_occ, np.float32)
    sem = np.ones((4, 1, NUM_CLASSES), np.float32)
    for x, c in enumerate(sem_ids):
        sem[x, 0, c] = 10.0
    return Belief(alpha=10 * p, beta=10 * (1 - p), sem=sem, voxel_size=0.01)


def test_the_hidden_object_is_scored_apart_from_the_others():
    truth = _truth()
    p = np.full((4, 1, 2), 0.1)
    p[0, 0, 0] = 0.9    # half the hidden object held occupied
    p[1:3, 0, 0] = 0.8  # every voxel of the other object
    scores = hidden.object_recall(_belief(p, [0, 5, 2, 0]), truth)
    assert scores["hidden_occ_recall"] == 0.5
    assert scores["hidden_occ_p"] == pytest.approx(0.5)
    assert scores["hidden_sem_recall"] == 0.0  # column 0 called background
    assert scores["others_occ_recall"] == 1.0
    assert scores["others_sem_recall"] == 0.5  # column 2 called class 2
    found = hidden.object_recall(_belief(np.full((4, 1, 2), 0.9), [3, 5, 5, 0]), truth)
    assert found["hidden_occ_recall"] == 1.0 and found["hidden_sem_recall"] == 1.0


def test_a_hidden_object_that_left_the_shelf_has_no_scores():
    truth = _truth()
    truth.objects[truth.objects == 0] = -1
    truth.occupancy[0] = False
    truth.semantic[0] = 0
    scores = hidden.object_recall(_belief(np.full((4, 1, 2), 0.9), [0, 5, 5, 0]), truth)
    assert all(np.isnan(scores[k]) for k in ("hidden_occ_recall", "hidden_occ_p",
                                             "hidden_sem_recall"))
    assert scores["others_occ_recall"] == 1.0


def test_a_run_is_an_agent_a_config_and_settings_changed_in_it(monkeypatch):
    assert hidden.parse_run("msdm:diagrams/episode.yaml") == (
        "msdm", "diagrams/episode.yaml", {})
    for bad in ("msdm", ":diagrams/episode.yaml", "msdm:", "msdm:diagrams/episode.yaml:"):
        with pytest.raises(ValueError, match="is not 'agent:episode_config.yaml"):
            hidden.parse_run(bad)
    with pytest.raises(ValueError, match="setting 'gamma' is not key=value"):
        hidden.parse_run("msdm:diagrams/episode.yaml:gamma")
    monkeypatch.chdir(REPO)
    agent, config = hidden.run_config(
        "msdm:diagrams/episode.yaml:policy.max_moved_objects=0,policy.push_sampler.k=7")
    assert agent == "msdm" and config.policy.max_moved_objects == 0
    assert config.policy.push_sampler.k == 7 and config.planner.kinematic_views
    assert hidden.run_config("msm:diagrams/episode.yaml")[1].policy.max_moved_objects == 1
    for key in ("policy.no_such_setting", "policy.gamma.deeper", "nowhere.k"):
        with pytest.raises(ValueError, match=f"no setting '{key}'"):
            hidden.run_config(f"msdm:diagrams/episode.yaml:{key}=1")


def test_the_views_that_count_are_those_after_the_last_executed_push():
    steps = [{"action": "view", "view": 3}, {"action": "push", "push": {}},
             {"action": "view", "view": 5},
             {"action": "push", "failed_push": "no plan", "view": 7},  # its fallback view
             {"action": "push", "push": {}, "failed_push": "aborted"},
             {"action": "view", "view": 9}]
    assert hidden.views_after_last_push(steps) == [5, 7, 9]
    assert hidden.views_after_last_push(steps[:1] + steps[2:4]) == [3, 5, 7]


def test_the_summary_pairs_every_run_with_the_first():
    def scores(recall, pushes, pixels):
        return {"hidden_occ_recall": recall, "hidden_occ_p": recall, "hidden_sem_recall": recall,
                "others_occ_recall": 1.0, "others_sem_recall": 1.0, "occ_iou": 0.8,
                "pushes": pushes, "hidden_visible_pixels": pixels,
                "hidden_pixels_taken": pixels and pixels // 2}

    nan = float("nan")  # what object_recall gives when the object left the shelf
    gone = {**scores(0.0, 1, None), "hidden_occ_recall": nan, "hidden_sem_recall": nan}
    rows = [{"scene": "a", "msm": scores(0.0, 0, 0), "msdm": scores(0.8, 1, 120)},
            {"scene": "b", "msm": scores(0.2, 0, 0), "msdm": scores(0.2, 0, 0)},
            {"scene": "c", "msm": scores(0.1, 0, 0), "msdm": gone}]  # pushed off the shelf
    out = hidden.summary(rows, ["msm", "msdm"])
    assert out["msm"]["hidden_found"] == 0 and out["msdm"]["hidden_found"] == 1
    assert out["msdm"]["episodes_with_push"] == 2
    assert (out["msdm"]["hidden_in_view"], out["msdm"]["hidden_left_shelf"]) == (1, 1)
    assert out["msdm"]["hidden_occ_recall"] == pytest.approx(0.5)  # scene c left out
    assert (out["msm"]["hidden_in_view"], out["msm"]["hidden_left_shelf"]) == (0, 0)
    assert (out["msdm"]["hidden_seen"], out["msm"]["hidden_seen"]) == (1, 0)
    diff = out["msdm"]["hidden_occ_recall_minus_reference"]
    assert diff["mean"] == pytest.approx(0.4) and (diff["better"], diff["ties"]) == (1, 1)
    assert out["msdm"]["occ_iou_minus_reference"]["n"] == 3
    assert "hidden_occ_recall_minus_reference" not in out["msm"]


def test_msm_on_a_handcrafted_scene_neither_sees_nor_maps_the_object_no_view_shows(tmp_path, monkeypatch):
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    (scenes / "hc_00_wall.yaml").write_text(
        (REPO / "experiments/scenes/handcrafted/hc_00_wall.yaml").read_text())
    out = tmp_path / "out.json"
    monkeypatch.chdir(REPO)
    monkeypatch.setattr(sys, "argv", ["hidden_object.py", "--scenes", str(scenes), "--runs",
                                      "msm:diagrams/episode.yaml", "--out", str(out)])
    assert hidden.main() == 0
    row = json.loads(out.read_text())["rows"][0]["msm:diagrams/episode.yaml"]
    assert row["hidden_occ_recall"] < 0.5 < row["others_occ_recall"]
    assert row["pushes"] == 0 and row["hidden_visible_pixels"] == row["hidden_pixels_taken"] == 0


def test_an_unreadable_run_config_is_named(tmp_path, monkeypatch):
    (tmp_path / "hc.yaml").write_text("")
    monkeypatch.setattr(sys, "argv", ["hidden_object.py", "--scenes", str(tmp_path), "--runs",
                                      "msm:nowhere.yaml", "--out", str(tmp_path / "o.json")])
    with pytest.raises(SystemExit, match="nowhere.yaml"):
        hidden.main()
