"""Map accuracy and calibration metrics of a :class:`~msdm_drake.mapping.belief.Belief`.

Ground truth follows docs/design.md: ``gt_occ`` is an (X, Y, Z) bool grid (voxel centre inside an
object), ``gt_sem`` an (X, Y) integer top-down map (class of the highest occupied voxel of the
column, 0 where the column is empty). All voxels / columns of the grid count.

Formulas (N = number of voxels or columns):

* occupancy IoU: ``|P & G| / |P | G|`` with P = (p(occupied) > 0.5), G = gt_occ; 1 when both
  are empty.
* semantic mIoU: mean over the classes c present in the prediction (argmax) or the ground
  truth of ``|pred == c & gt == c| / |pred == c | gt == c|``.
* ECE with B = 10 equal-width bins of p on [0, 1] (bin b holds b/B <= p < (b+1)/B, the last
  bin includes 1): ``sum_b (n_b / N) |mean p in b - fraction of positives in b|``.
* occupancy ECE: the ECE of p(occupied) against gt_occ.
* semantic mECE: for each class c present in the ground truth, the ECE of the one-vs-rest
  probability p_c against (gt_sem == c); averaged over those classes.
* the authors' occupancy figure (:func:`pooled_occupancy_iou`): the mean of the occupied and
  the free class IoU, each pooled over all voxels of a set of maps.
* hidden-object recall (:func:`hidden_object_recall`): of the objects no candidate view saw
  at the start, the share of their voxels mapped occupied and of their columns labelled with
  their class.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.ground_truth import top_label, top_occupied

#: Number of equal-width probability bins of the calibration metrics.
N_BINS = 10
#: The map metrics of :func:`evaluate_belief` (``completion`` aside), in the reports' order.
MAP_METRICS = ("occ_iou", "sem_miou", "occ_ece", "sem_mece")
#: Those of :data:`MAP_METRICS` where lower is better.
LOWER_IS_BETTER = ("occ_ece", "sem_mece")


@dataclass(frozen=True)
class ReliabilityBins:
    """Per-bin statistics of a reliability diagram.

    Attributes:
        edges: (n_bins + 1,) bin edges on [0, 1].
        count: (n_bins,) number of samples per bin.
        mean_p: (n_bins,) mean predicted probability per bin, NaN where the bin is empty.
        accuracy: (n_bins,) fraction of positive samples per bin, NaN where the bin is empty.
    """

    edges: np.ndarray
    count: np.ndarray
    mean_p: np.ndarray
    accuracy: np.ndarray

    @property
    def ece(self) -> float:
        """Expected calibration error ``sum_b (n_b / N) |mean_p_b - accuracy_b|``."""
        used = self.count > 0
        total = self.count.sum()
        if total == 0:
            raise MsdmError("calibration error of an empty sample")
        gap = np.abs(self.mean_p[used] - self.accuracy[used])
        return float(np.sum(self.count[used] * gap) / total)


def reliability_bins(p: np.ndarray, y: np.ndarray, n_bins: int = N_BINS) -> ReliabilityBins:
    """Bin the probabilities ``p`` (any shape, in [0, 1]) with binary labels ``y`` (same shape)."""
    p = np.asarray(p, dtype=np.float64).ravel()
    y = np.asarray(y).ravel()
    if p.shape != y.shape:
        raise MsdmError(f"reliability bins: {p.size} probabilities but {y.size} labels")
    if not np.all(np.isfinite(p)) or (p.size > 0 and (p.min() < 0 or p.max() > 1)):
        raise MsdmError("reliability bins: probabilities must be finite and within [0, 1]")
    b = np.minimum((p * n_bins).astype(np.int64), n_bins - 1)
    count = np.bincount(b, minlength=n_bins)
    sum_p = np.bincount(b, weights=p, minlength=n_bins)
    sum_y = np.bincount(b, weights=y.astype(np.float64), minlength=n_bins)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_p = np.where(count > 0, sum_p / count, np.nan)
        accuracy = np.where(count > 0, sum_y / count, np.nan)
    return ReliabilityBins(np.linspace(0.0, 1.0, n_bins + 1), count, mean_p, accuracy)


def expected_calibration_error(p: np.ndarray, y: np.ndarray, n_bins: int = N_BINS) -> float:
    """ECE of probabilities ``p`` against binary labels ``y`` (see the module docstring)."""
    return reliability_bins(p, y, n_bins).ece


def occupancy_iou(p_occ: np.ndarray, gt_occ: np.ndarray) -> float:
    """IoU of ``p_occ > 0.5`` with the ground-truth occupied voxels (1 when both are empty)."""
    pred = np.asarray(p_occ) > 0.5
    gt = np.asarray(gt_occ, dtype=bool)
    union = np.count_nonzero(pred | gt)
    return 1.0 if union == 0 else np.count_nonzero(pred & gt) / union


def semantic_miou(pred: np.ndarray, gt: np.ndarray) -> float:
    """Mean IoU over the classes present in the predicted or the ground-truth class map."""
    pred = np.asarray(pred, dtype=np.int64).ravel()
    gt = np.asarray(gt, dtype=np.int64).ravel()
    if pred.shape != gt.shape or pred.size == 0 or min(pred.min(), gt.min()) < 0:
        raise MsdmError("semantic mIoU: expected equally shaped, non-empty maps of class ids >= 0")
    n = max(NUM_CLASSES, int(pred.max()) + 1, int(gt.max()) + 1)
    inter = np.bincount(gt[pred == gt], minlength=n)
    union = np.bincount(pred, minlength=n) + np.bincount(gt, minlength=n) - inter
    present = union > 0
    return float(np.mean(inter[present] / union[present]))


def occupancy_ece(p_occ: np.ndarray, gt_occ: np.ndarray, n_bins: int = N_BINS) -> float:
    """ECE of p(occupied) against the ground-truth occupancy."""
    return expected_calibration_error(p_occ, np.asarray(gt_occ, dtype=bool), n_bins)


def semantic_mece(probs: np.ndarray, gt: np.ndarray, n_bins: int = N_BINS) -> float:
    """Mean one-vs-rest ECE of the class probabilities (X, Y, C) over classes present in ``gt``."""
    gt = np.asarray(gt)
    return float(
        np.mean([expected_calibration_error(probs[..., c], gt == c, n_bins) for c in np.unique(gt)])
    )


def evaluate_belief(belief: Belief, gt_occ: np.ndarray, gt_sem: np.ndarray) -> dict[str, float]:
    """All map metrics of ``belief`` against the ground truth.

    Returns:
        ``{"occ_iou", "sem_miou", "occ_ece", "sem_mece", "completion"}`` as floats; completion
        is :meth:`Belief.completion` and needs no ground truth.

    Raises:
        MsdmError: when the ground truth does not fit the belief's grid or holds unknown ids.
    """
    gt_occ = np.asarray(gt_occ)
    gt_sem = np.asarray(gt_sem)
    if gt_occ.shape != belief.alpha.shape or gt_occ.dtype != bool:
        raise MsdmError(
            f"ground-truth occupancy: expected bool {belief.alpha.shape}, "
            f"got {gt_occ.dtype} {gt_occ.shape}"
        )
    if gt_sem.shape != belief.sem.shape[:2] or not np.issubdtype(gt_sem.dtype, np.integer):
        raise MsdmError(
            f"ground-truth semantics: expected integer {belief.sem.shape[:2]}, "
            f"got {gt_sem.dtype} {gt_sem.shape}"
        )
    if gt_sem.size and (gt_sem.min() < 0 or gt_sem.max() >= NUM_CLASSES):
        raise MsdmError(f"ground-truth semantics: class ids must lie in 0..{NUM_CLASSES - 1}")
    p_occ = belief.p_occupied()
    return {
        "occ_iou": float(occupancy_iou(p_occ, gt_occ)),
        "sem_miou": semantic_miou(belief.sem_argmax(), gt_sem),
        "occ_ece": occupancy_ece(p_occ, gt_occ),
        "sem_mece": semantic_mece(belief.sem_probs(), gt_sem),
        "completion": belief.completion(),
    }


def occupancy_confusion(p_occ: np.ndarray, gt_occ: np.ndarray) -> list[int]:
    """``[tp, fp, fn, tn]`` voxel counts of the prediction p(occupied) > 0.5 against
    ``gt_occ``: the counts :func:`pooled_occupancy_iou` sums over a scene set."""
    pred, gt = np.asarray(p_occ) > 0.5, np.asarray(gt_occ, dtype=bool)
    tp = int(np.count_nonzero(pred & gt))
    fp = int(np.count_nonzero(pred & ~gt))
    fn = int(np.count_nonzero(~pred & gt))
    return [tp, fp, fn, int(gt.size) - tp - fp - fn]


def pooled_occupancy_iou(confusions) -> float:
    """The authors' occupancy figure: the mean of the occupied-class and the free-class IoU,
    each pooled over every voxel of every map in ``confusions`` (``[tp, fp, fn, tn]`` each,
    :func:`occupancy_confusion`). The mapped grid is the shelf's clear interior, their crop."""
    tp, fp, fn, tn = (int(v) for v in np.sum(np.asarray(confusions, dtype=np.int64), axis=0))
    occupied = tp / (tp + fp + fn) if tp + fp + fn else 1.0
    free = tn / (tn + fp + fn) if tn + fp + fn else 1.0
    return (occupied + free) / 2


def hidden_object_recall(belief: Belief, objects: np.ndarray, semantic: np.ndarray,
                         hidden) -> tuple[float | None, float | None]:
    """How much of the hidden objects the map found: ``(occupancy, semantics)``.

    Args:
        objects: (X, Y, Z) int, the ground truth's object index per voxel (-1: none).
        semantic: (X, Y) the ground truth's top-down class map.
        hidden: indices (into ``objects``) of the objects no candidate view saw at the start.

    Returns:
        The share of the hidden objects' voxels at p(occupied) > 0.5, and the share of their
        columns (those where a hidden object is the top object) whose most probable class is
        the ground truth's; None for a share of nothing (no hidden object, or none on top
        anywhere).
    """
    hidden = np.asarray(list(hidden), dtype=np.int64)
    mask = np.isin(objects, hidden) if hidden.size else np.zeros(objects.shape, bool)
    if not mask.any():
        return None, None
    occ = float(np.mean(belief.p_occupied()[mask] > 0.5))
    top = top_label(objects, top_occupied(objects >= 0), -1)
    columns = np.isin(top, hidden)
    if not columns.any():
        return occ, None
    return occ, float(np.mean(belief.sem_argmax()[columns] == np.asarray(semantic)[columns]))
