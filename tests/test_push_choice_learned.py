"""experiments/push_choice_learned.py: features of a push step, the ridge fit and the choice."""

import numpy as np
import pytest
from repo_scripts import load_script

from msdm_drake.eval.results import dumps

learned = load_script("experiments/push_choice_learned.py")


def _record(scene, iou, length, failed=False):
    push = {"action": "push", "completion": 0.9,
            "push": {"start": [0.0, 0.0, 0.05], "end": [length * 0.6, length * 0.8, 0.05],
                     "length": length},
            "decision": {"values": {"view_gain": 100.0, "view_pair_gain": 200.0,
                                    "push_gain": 150.0, "push_candidates": 4.0}}}
    if failed:
        push["failed_push"] = "push aborted"
    return {"scene": scene, "agent": "msdm", "budget": 10, "seed": 0, "status": "ok",
            "steps": [{"action": "view", "completion": 0.8}, push],
            "final": {"occ_iou": iou}}


def test_the_features_are_those_of_the_first_executed_push():
    x = learned.features(_record("a", 0.8, 0.1))
    assert len(x) == len(learned.FEATURES)
    named = dict(zip(learned.FEATURES, x))
    assert named["length"] == 0.1 and named["angle_from_y"] == pytest.approx(36.87, abs=0.01)
    assert named["gain_over_view_pair"] == 0.75 and named["gain_over_view"] == 1.5
    assert named["step"] == 1 and named["completion_before"] == 0.8
    assert learned.features(_record("a", 0.8, 0.1, failed=True)) is None


def test_a_ridge_fit_recovers_a_linear_target_and_the_choice_follows_it():
    rng = np.random.default_rng(0)
    x = rng.normal(size=(200, 3))
    y = 0.5 - 2.0 * x[:, 0] + 0.1 * rng.normal(size=200)
    model = learned.fit_ridge(x, y, ridge=1.0)
    assert model(np.array([[1.0, 0.0, 0.0]]))[0] == pytest.approx(-1.5, abs=0.05)
    # two scenes, two ranks each: the choice takes the predicted best, not the lowest rank
    samples = [("a", 0, None, -0.01), ("a", 1, None, 0.02), ("b", 0, None, 0.03),
               ("b", 2, None, 0.01)]
    out = learned.choices(samples, np.array([0.0, 1.0, 0.0, 1.0]))
    assert out == {"scenes": 2, "learned": pytest.approx(0.015),
                   "lowest_rank": pytest.approx(0.01), "hindsight": pytest.approx(0.025)}


def test_a_folder_gives_one_sample_per_pushing_episode_against_its_msm(tmp_path):
    msm = [{**_record(s, 0.8, 0.1), "agent": "msm", "steps": []} for s in "ab"]
    (tmp_path / "msm.jsonl").write_text("".join(dumps(r) + "\n" for r in msm))
    (tmp_path / "msdm_x.jsonl").write_text(dumps(_record("a", 0.85, 0.1)) + "\n"
                                           + dumps(_record("b", 0.7, 0.1, failed=True)) + "\n")
    (tmp_path / "msdm_x_r2.jsonl").write_text(dumps(_record("b", 0.75, 0.05)) + "\n")
    for name, rank in (("msdm_x", 0), ("msdm_x_r2", 2)):  # as push_rate.py writes them
        (tmp_path / f"{name}_episode.yaml").write_text(f"policy:\n  last_push_rank: {rank}\n")
    samples = learned.folder_samples(tmp_path)
    assert [(s, r, round(t, 3)) for s, r, _, t in samples] == [("a", 0, 0.05), ("b", 2, -0.05)]
