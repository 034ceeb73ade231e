"""``experiments/push_rate.py``: the push rate and its cost against msm, per setting."""

import pytest
from repo_scripts import load_script

push_rate = load_script("experiments/push_rate.py")


def _record(scene: str, iou: float, actions: list[str]) -> dict:
    return {"scene": scene, "final": {"occ_iou": iou, "sem_miou": 0.5},
            "steps": [{"action": a} for a in actions]}


def test_summary_counts_pushed_episodes_above_and_below_the_reference():
    reference = {"a": 0.80, "b": 0.80, "c": 0.80, "d": 0.80}
    records = [_record("a", 0.90, ["view", "push", "view"]),    # pushed, above
               _record("b", 0.70, ["push", "view"]),            # pushed, below
               _record("c", 0.803, ["view", "push", "view"]),   # pushed, within the margin
               _record("d", 0.60, ["view", "view"])]            # no push: not counted
    s = push_rate.summary(records, reference)
    assert s.pop("mean_occ_iou") == pytest.approx((0.90 + 0.70 + 0.803 + 0.60) / 4)
    assert s.pop("mean_sem_miou") == pytest.approx(0.5)
    assert s == {"episodes": 4, "pushed": 3, "pushed_above": 1, "pushed_below": 1}
