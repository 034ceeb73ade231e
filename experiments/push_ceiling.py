"""How far can a push model get on the held-out pushes? (issue #4's v_a target)

On the validation pushes of ``msdm train push`` (same split, same fixed view sequences), the
post-push occupancy IoU of:

* ``nothing``: the pre-push belief ("nothing moved", the baseline v_a must beat by 0.05);
* ``corridor``: the geometric prior v_a's residual starts from (``push_prior``);
* ``push_out``: a rigid-object rule: every connected blob of p > 0.5 voxels that the swept
  volume touches is shifted along the push, by whole voxels, until it clears the swept
  volume; the voxels it left swap alpha and beta, the swept voxels are freed as in
  ``push_prior``;
* ``planar``: the prior of a v_a trained with ``prior: planar``: the belief warped by a planar
  rigid-body rollout of the push over the belief's objects (``planar_rollout``), the swept
  voxels and the columns the objects left freed (``push_prior.planar_push_prior``);
* ``true_motion``: the belief warped by the true motion of the objects (``object_motion``:
  every column takes the content of the column it truly came from, ``warp_belief``), the
  swept voxels freed as in ``push_prior``, and every voxel of the columns the objects vacated
  made free with all its evidence (alpha 1, beta alpha + beta - 1): what a v_a that knew
  where every object went and what it left, and the shapes v_o gave them, would predict;
* ``true_motion_no_clearing``: the same without freeing the vacated columns (they keep their
  content): a perfect motion field, and no more;
* ``oracle``: the pre-push belief with every voxel whose occupancy truly changed set to the
  post-push truth (no push model can do better without also improving the map elsewhere);

each from the belief of the shipped v_o (``belief``) and from the pre-push ground truth
itself as a near-certain belief (``truth``).

    python experiments/push_ceiling.py > experiments/push_ceiling.json  # 4 min (400 pushes)

(``push_ceiling.json`` was made with the v_o the v_a before the shipped one was trained with,
before the two ``true_motion`` rules existed; ``push_ceiling_shipped_v_o.json`` is this
script with the shipped v_o.)
"""

import argparse
import json

import numpy as np
import torch
import torch.nn.functional as F
from scipy import ndimage
from torch.utils.data import DataLoader

from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.map_dataset import split_scenes
from msdm_drake.learning.push_dataset import (
    PushDataset,
    collate_pushes,
    read_push_manifest,
)
from msdm_drake.learning.push_prior import (
    KEEP,
    SWEPT_FREE,
    free_vacated,
    planar_push_prior,
    push_prior,
    warp_belief,
)
from msdm_drake.learning.train_push import pre_push_beliefs
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.metrics import occupancy_iou


def _shifted(mask: np.ndarray, di: int, dj: int) -> np.ndarray:
    out = np.zeros_like(mask)
    nx, ny = mask.shape[:2]
    out[max(di, 0):nx + min(di, 0), max(dj, 0):ny + min(dj, 0)] = \
        mask[max(-di, 0):nx + min(-di, 0), max(-dj, 0):ny + min(-dj, 0)]
    return out


def push_out(alpha, beta, swept, start, end, max_shift=20):
    """The rigid-object rule of the module docstring on one (X, Y, Z) belief."""
    occupied = alpha / (alpha + beta) > 0.5
    labels, _ = ndimage.label(occupied)
    u = (end[:2] - start[:2]) / np.linalg.norm(end[:2] - start[:2])
    sweep = swept > 0.5
    a, b = alpha.copy(), beta.copy()
    moves = []
    for c in np.unique(labels[sweep & occupied]):
        blob = labels == c
        for k in range(1, max_shift + 1):
            di, dj = (int(v) for v in np.round(k * u))
            if not (_shifted(blob, di, dj) & sweep).any():
                break
        moves.append((blob, di, dj))
    for blob, _, _ in moves:
        a[blob], b[blob] = beta[blob], alpha[blob]
    for blob, di, dj in moves:
        to = _shifted(blob, di, dj)
        a[to] = _shifted(np.where(blob, alpha, 0), di, dj)[to]
        b[to] = _shifted(np.where(blob, beta, 0), di, dj)[to]
    a = np.where(sweep, 1 + KEEP * (a - 1), a)
    return a, b + SWEPT_FREE * sweep


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="data/pushes_v2")
    parser.add_argument("--completion", default="models/completion.pt")
    args = parser.parse_args()
    manifest = read_push_manifest(args.data)
    _, val_ids = split_scenes(len(manifest.shards), 0.2, 0)
    grid = VoxelGrid(manifest.voxel_size)
    xs, ys, zs = (torch.as_tensor(c, dtype=torch.float32) for c in grid.axis_centres())
    v_o = CompletionModel.load(args.completion, grid)
    rows = {"belief": [], "truth": []}
    loader = DataLoader(PushDataset(args.data, val_ids, max_views=10, seed=0, motion=True),
                        batch_size=8, collate_fn=collate_pushes)
    with torch.no_grad():
        for batch in loader:
            belief = pre_push_beliefs(v_o, batch)
            truth = (1 + 100 * batch.gt_occ_pre, 1 + 100 * (1 - batch.gt_occ_pre),
                     1 + 100 * F.one_hot(batch.gt_sem_pre, belief.sem.shape[-1]).float())
            for source, (alpha, beta, sem) in (
                    ("belief", (belief.alpha, belief.beta, belief.sem)), ("truth", truth)):
                ca, cb, _ = push_prior(alpha, beta, sem, batch.swept, batch.start,
                                       batch.end, xs, ys, zs)
                pa, pb, _ = planar_push_prior(alpha, beta, sem, batch.swept, batch.start,
                                              batch.end, grid)
                planar = (pa / (pa + pb)).numpy()
                corridor = (ca / (ca + cb)).numpy()
                ma, mb, _ = warp_belief(alpha, beta, sem, batch.swept, batch.motion, xs, ys)
                moved = (ma / (ma + mb)).numpy()
                fa, fb, _ = free_vacated(ma, mb, sem, batch.motion_known > 0.5)
                moved_cleared = (fa / (fa + fb)).numpy()
                for i in range(alpha.shape[0]):
                    a, b = alpha[i].numpy(), beta[i].numpy()
                    pre = batch.gt_occ_pre[i].numpy() > 0.5
                    post = batch.gt_occ_post[i].numpy() > 0.5
                    p = a / (a + b)
                    oracle = np.where(pre != post, post, p)
                    oa, ob = push_out(a, b, batch.swept[i].numpy(), batch.start[i].numpy(),
                                      batch.end[i].numpy())
                    rows[source].append({
                        "nothing": occupancy_iou(p, post),
                        "corridor": occupancy_iou(corridor[i], post),
                        "push_out": occupancy_iou(oa / (oa + ob), post),
                        "planar": occupancy_iou(planar[i], post),
                        "true_motion": occupancy_iou(moved_cleared[i], post),
                        "true_motion_no_clearing": occupancy_iou(moved[i], post),
                        "oracle": occupancy_iou(oracle, post)})
    out = {source: {k: round(float(np.mean([r[k] for r in per_push])), 4) for k in per_push[0]}
           for source, per_push in rows.items()}
    out["pushes"] = len(rows["belief"])
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
