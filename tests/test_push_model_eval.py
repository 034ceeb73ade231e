"""The diagnostics of ``experiments/evaluate_push_model.py``: error counts split by whether the
truth changed in the push, and the IoU at other read thresholds."""

import numpy as np
import pytest
from repo_scripts import load_script

evaluate_push_model = load_script("experiments/evaluate_push_model.py")


def test_error_counts_split_the_voxels_by_whether_the_push_changed_them():
    # Four voxels: an object moved from voxel 0 to voxel 1; voxel 2 stayed occupied, 3 free.
    gt_pre = np.array([True, False, True, False])
    gt_post = np.array([False, True, True, False])
    # "Nothing moved": still sees the object at 0, misses it at 1, and wrongly fills voxel 3.
    p_occ = np.array([0.9, 0.2, 0.8, 0.7])
    counts = evaluate_push_model.error_counts(p_occ, gt_pre, gt_post)
    assert counts == {"changed_tp": 0, "changed_fp": 1, "changed_fn": 1,
                      "unchanged_tp": 1, "unchanged_fp": 1, "unchanged_fn": 0}


def test_threshold_ious_read_the_map_at_each_threshold():
    gt_post = np.array([True, True, False, False])
    p_occ = np.array([0.9, 0.42, 0.35, 0.1])
    ious = evaluate_push_model.threshold_ious(p_occ, gt_post)
    assert ious["iou_at_0.55"] == pytest.approx(0.5)
    assert ious["iou_at_0.4"] == pytest.approx(1.0)
    assert ious["iou_at_0.3"] == pytest.approx(2 / 3)
    assert set(ious) == {f"iou_at_{t}" for t in evaluate_push_model.THRESHOLDS}
