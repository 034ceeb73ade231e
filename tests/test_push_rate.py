"""``experiments/push_rate.py``: the push rate and its cost against msm, per setting, and the
best of the settings per scene."""

import pytest
from repo_scripts import load_script

push_rate = load_script("experiments/push_rate.py")


def _record(scene: str, iou: float, actions: list[str], executed: int | None = None,
            length: float = 0.1) -> dict:
    """A record whose push steps are ``length`` m long; with ``executed`` 0 they aborted."""
    pushes = actions.count("push") if executed is None else executed
    steps = [{"action": a} for a in actions]
    for step in steps:
        if step["action"] == "push":
            step["push"] = {"length": length}
            if not pushes:
                step["failed_push"] = "push aborted"
    return {"scene": scene, "final": {"occ_iou": iou, "sem_miou": 0.5, "pushes": pushes},
            "steps": steps}


def test_summary_counts_pushed_episodes_above_and_below_the_reference():
    reference = {"a": 0.80, "b": 0.80, "c": 0.80, "d": 0.80}
    records = [_record("a", 0.90, ["view", "push", "view"]),    # pushed, above
               _record("b", 0.70, ["push", "view"], 0),         # push aborted, below
               _record("c", 0.803, ["view", "push", "view"]),   # pushed, within the margin
               _record("d", 0.60, ["view", "view"])]            # no push: not counted
    s = push_rate.summary(records, reference)
    assert s.pop("mean_occ_iou") == pytest.approx((0.90 + 0.70 + 0.803 + 0.60) / 4)
    assert s.pop("mean_sem_miou") == pytest.approx(0.5)
    paired = s.pop("minus_reference")
    assert paired["mean"] == pytest.approx((0.10 - 0.10 + 0.003 - 0.20) / 4)
    assert (paired["n"], paired["better"], paired["worse"]) == (4, 2, 2)
    assert paired["low"] < paired["mean"] < paired["high"]
    assert s == {"episodes": 4, "pushed": 3, "executed": 2, "pushed_above": 1,
                 "pushed_below": 1}


def test_oracle_takes_the_best_executed_push_of_the_settings_per_scene():
    reference = {"a": 0.80, "b": 0.80, "c": 0.80}
    first = [_record("a", 0.70, ["push"], length=0.05), _record("b", 0.85, ["push"], 0),
             _record("c", 0.80, ["view"])]  # b aborted
    second = [_record("a", 0.82, ["push"], length=0.12), _record("b", 0.79, ["push"]),
              _record("c", 0.80, ["view"])]
    o = push_rate.oracle([first, second], reference)
    assert o.pop("best_push_mean_occ_iou") == pytest.approx((0.82 + 0.79 + 0.80) / 3)
    assert o.pop("best_mean_occ_iou") == pytest.approx((0.82 + 0.80 + 0.80) / 3)
    # a's shorter push is the worse one; b's only executed push is second's
    assert o.pop("shortest_push_mean_occ_iou") == pytest.approx((0.70 + 0.79 + 0.80) / 3)
    assert o == {"scenes_with_a_push": 2, "best_push_above": 1, "best_push_below": 1}
