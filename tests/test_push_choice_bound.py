"""experiments/push_choice_bound.py: the per-scene better of two agents, by scene set."""

import pytest
from repo_scripts import load_script

from msdm_drake.eval.results import dumps

bound_script = load_script("experiments/push_choice_bound.py")


def _record(agent, scene, iou, seed=0, scene_set="handcrafted", budget=10, status="ok"):
    return {"scene": scene, "agent": agent, "budget": budget, "seed": seed, "status": status,
            "scene_set": scene_set, "steps": [], "final": {"occ_iou": iou}}


def test_the_oracle_takes_the_better_episode_of_each_scene(tmp_path):
    path = tmp_path / "r.jsonl"
    records = [
        _record("msm", "a", 0.8), _record("msdm", "a", 0.9),              # msdm wins
        _record("msm", "b", 0.7), _record("msdm", "b", 0.6),              # msdm loses
        _record("msm", "c", 0.5), _record("msdm", "c", 0.502),            # within the margin
        _record("msm", "d", 0.5, seed=0), _record("msm", "d", 0.7, seed=1),  # repeats: 0.6
        _record("msdm", "d", 0.65),
        _record("msdm", "e", 1.0),                                        # msm never ran it
        _record("msdm", "a", 0.0, budget=5),                              # another budget
        _record("msdm", "b", 0.0, seed=1, status="failed"),               # a failed run
        _record("msm", "r", 0.4, scene_set="random"), _record("msdm", "r", 0.3,
                                                              scene_set="random"),
    ]
    path.write_text("".join(dumps(r) + "\n" for r in records))
    first = bound_script.agent_values(f"{path}:msm", 10, "occ_iou")
    second = bound_script.agent_values(f"{path}:msdm", 10, "occ_iou")
    out = bound_script.bound(first, second, margin=0.005)
    hc = out["handcrafted"]
    assert hc["scenes"] == 4
    assert hc["first"] == pytest.approx((0.8 + 0.7 + 0.5 + 0.6) / 4)
    assert hc["second"] == pytest.approx((0.9 + 0.6 + 0.502 + 0.65) / 4)
    assert hc["oracle"] == pytest.approx((0.9 + 0.7 + 0.502 + 0.65) / 4)
    assert (hc["second_wins"], hc["second_losses"]) == (2, 1)
    assert out["random"]["oracle"] == pytest.approx(0.4)
    with pytest.raises(SystemExit, match="no records of agent 'vpp'"):
        bound_script.agent_values(f"{path}:vpp", 10, "occ_iou")
    with pytest.raises(SystemExit, match="expected RESULTS.jsonl:AGENT"):
        bound_script.agent_values(str(path), 10, "occ_iou")
