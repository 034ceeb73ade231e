"""Metrics against hand-computed small examples."""

import numpy as np
import pytest

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.metrics import (
    evaluate_belief,
    expected_calibration_error,
    occupancy_iou,
    reliability_bins,
    semantic_mece,
    semantic_miou,
)


def test_ece_hand_computed():
    p = np.array([0.05, 0.05, 0.95, 0.95, 0.55])
    y = np.array([0, 1, 1, 1, 0])
    # bin 0: |0.05 - 0.5| * 2/5, bin 9: |0.95 - 1| * 2/5, bin 5: |0.55 - 0| * 1/5
    assert expected_calibration_error(p, y) == pytest.approx(0.18 + 0.02 + 0.11)


def test_reliability_bins():
    bins = reliability_bins(np.array([0.0, 0.1, 0.15, 0.999, 1.0]), np.array([0, 0, 1, 1, 1]))
    np.testing.assert_allclose(bins.edges, np.linspace(0, 1, 11))
    assert bins.count.tolist() == [1, 2, 0, 0, 0, 0, 0, 0, 0, 2]
    assert bins.mean_p[1] == pytest.approx(0.125) and bins.accuracy[1] == pytest.approx(0.5)
    assert np.isnan(bins.mean_p[2]) and np.isnan(bins.accuracy[2])
    assert bins.accuracy[9] == 1.0
    assert bins.ece == pytest.approx((0.0 + 2 * 0.375 + 2 * (1 - 0.9995)) / 5)


def test_reliability_bins_reject_bad_input():
    with pytest.raises(MsdmError):
        reliability_bins(np.array([0.5, 1.5]), np.array([0, 1]))
    with pytest.raises(MsdmError):
        reliability_bins(np.array([np.nan]), np.array([0]))
    with pytest.raises(MsdmError):
        reliability_bins(np.array([0.5]), np.array([0, 1]))


def test_perfect_predictions():
    gt = np.zeros((4, 3, 2), bool)
    gt[1, 1, :] = True
    assert occupancy_iou(gt.astype(float), gt) == 1.0
    assert expected_calibration_error(gt.astype(float), gt) == 0.0
    assert occupancy_iou(np.zeros((2, 2)), np.zeros((2, 2), bool)) == 1.0  # both empty
    sem = np.array([[0, 1], [2, 2]])
    assert semantic_miou(sem, sem) == 1.0
    assert semantic_mece(np.eye(NUM_CLASSES)[sem], sem) == 0.0


def test_iou_and_miou_hand_computed():
    p = np.array([0.9, 0.6, 0.5, 0.1])
    gt = np.array([True, False, True, False])
    assert occupancy_iou(p, gt) == pytest.approx(1 / 3)  # P = {0, 1}, G = {0, 2}
    pred = np.array([0, 0, 1, 1, 2])
    gt_sem = np.array([0, 1, 1, 1, 3])
    # class 0: 1/2, class 1: 2/3, class 2: 0/1, class 3: 0/1
    assert semantic_miou(pred, gt_sem) == pytest.approx((0.5 + 2 / 3) / 4)


def test_semantic_mece_averages_classes_present_in_ground_truth():
    gt = np.array([0, 0, 1, 1])
    probs = np.full((4, NUM_CLASSES), 0.0)
    probs[:, 0] = [0.95, 0.95, 0.05, 0.05]
    probs[:, 1] = [0.05, 0.05, 0.55, 0.55]
    probs[:, 5] = [0.0, 0.0, 0.4, 0.4]  # class 5 is absent from gt: ignored
    ece0 = expected_calibration_error(probs[:, 0], gt == 0)
    ece1 = expected_calibration_error(probs[:, 1], gt == 1)
    assert semantic_mece(probs, gt) == pytest.approx((ece0 + ece1) / 2)
    assert ece0 == pytest.approx(0.05) and ece1 == pytest.approx(0.5 * 0.05 + 0.5 * 0.45)


def test_evaluate_prior_and_confident_beliefs():
    grid = VoxelGrid(0.01)
    gt_occ = np.zeros(grid.shape, bool)
    gt_occ[10:20, 5:15, 0:10] = True
    gt_sem = np.zeros(grid.shape[:2], np.uint8)
    gt_sem[10:20, 5:15] = 3
    prior = evaluate_belief(Belief.prior(grid), gt_occ, gt_sem)
    assert set(prior) == {"occ_iou", "sem_miou", "occ_ece", "sem_mece", "completion"}
    assert prior["occ_iou"] == 0.0  # p = 0.5 is not > 0.5
    assert prior["occ_ece"] == pytest.approx(0.5 - gt_occ.mean())
    assert prior["completion"] == 0.0
    share3 = (gt_sem == 3).mean()
    # one-vs-rest: every column says p_c = 1/15, the positives are the class's share
    want = (abs(1 / 15 - (1 - share3)) + abs(1 / 15 - share3)) / 2
    assert prior["sem_mece"] == pytest.approx(want)

    good = Belief.prior(grid)
    good.alpha[gt_occ] = 1e6
    good.beta[~gt_occ] = 1e6
    good.sem[gt_sem == 3, 3] = 1e7
    good.sem[gt_sem == 0, 0] = 1e7
    m = evaluate_belief(good, gt_occ, gt_sem)
    assert m["occ_iou"] == 1.0 and m["sem_miou"] == 1.0 and m["completion"] == 1.0
    assert m["occ_ece"] < 1e-5 and m["sem_mece"] < 1e-5


def test_evaluate_rejects_mismatched_ground_truth():
    grid = VoxelGrid(0.01)
    b = Belief.prior(grid)
    gt_sem = np.zeros(grid.shape[:2], np.uint8)
    with pytest.raises(MsdmError, match="occupancy"):
        evaluate_belief(b, np.zeros((2, 2, 2), bool), gt_sem)
    with pytest.raises(MsdmError, match="occupancy"):
        evaluate_belief(b, np.zeros(grid.shape, np.uint8), gt_sem)
    with pytest.raises(MsdmError, match="semantics"):
        evaluate_belief(b, np.zeros(grid.shape, bool), gt_sem + 20)


def test_occupancy_confusion_and_the_authors_pooled_figure():
    from msdm_drake.mapping.metrics import occupancy_confusion, pooled_occupancy_iou

    gt = np.array([True, True, False, False, False, False])
    p = np.array([0.9, 0.2, 0.7, 0.1, 0.1, 0.5])  # 0.5 is not > 0.5: free.
    assert occupancy_confusion(p, gt) == [1, 1, 1, 3]
    # Occupied IoU 1 / 3, free IoU 3 / 5.
    assert pooled_occupancy_iou([[1, 1, 1, 3]]) == pytest.approx((1 / 3 + 3 / 5) / 2)
    # Pooled: the counts add up before the ratios, unlike a mean of per-map IoUs.
    pooled = pooled_occupancy_iou([[1, 1, 1, 3], [10, 0, 0, 90]])
    assert pooled == pytest.approx((11 / 13 + 93 / 95) / 2)


def test_hidden_object_recall_counts_voxels_and_top_columns():
    from msdm_drake.mapping.metrics import hidden_object_recall

    grid = VoxelGrid(0.1)  # 8 x 4 x 4
    objects = np.full(grid.shape, -1, np.int16)
    objects[1, 1, 0:2] = 0  # Hidden object 0: two voxels, on top of its column.
    objects[5, 2, 0] = 1    # Object 1, under object 2: never on top.
    objects[5, 2, 1] = 2
    semantic = np.zeros(grid.shape[:2], np.uint8)
    semantic[1, 1], semantic[5, 2] = 3, 4
    belief = Belief.prior(grid)
    belief.alpha[1, 1, 0] = 20.0  # One of object 0's two voxels found.
    belief.sem[1, 1, 3] = 50.0    # Its column labelled with its class.
    assert hidden_object_recall(belief, objects, semantic, [0]) == (0.5, 1.0)
    assert hidden_object_recall(belief, objects, semantic, []) == (None, None)
    occ, sem = hidden_object_recall(belief, objects, semantic, [1])
    assert occ == 0.0 and sem is None  # Object 1 is on top nowhere.
