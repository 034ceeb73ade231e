"""Held-out post-push metrics of a v_a weights file, per push, paired against "nothing moved",
the geometric prior and (optionally) another v_a's saved run (issue #4's target).

The pushes: the validation split of ``msdm train push`` on ``--data`` (the same seeded split
of all its pushes), less the pushes an earlier, smaller split of the same dataset trained on
(``--also-held-out-from N``: the first N pushes split as ``msdm train push`` splits them), so
that two generations of v_a are compared on pushes neither saw. Each push's belief is built
by the shipped v_o from the validation's fixed view sequences, as in training, with the
split, views and batch of the training config (``--train-config``).

Besides the map metrics, each push's row holds two diagnostics per source: the voxel counts
of ``p > 0.5`` against the post-push truth (true / false positives, false negatives), split
by whether the voxel's true occupancy changed in the push, which says where a source's errors
are; and the occupancy IoU read at other thresholds than 0.5, which says whether a
differently calibrated model would score more.

With ``--all`` every push of ``--data`` is scored: a dataset no v_a trained on. The shipped
v_a's held-out figures (README, "Measured figures"; docs/research/pushes.md, the last section)
on 999 new-seed pushes, each run paired against the v_a before it (``git show
36adec8:models/push.pt``) scored the same way with ``--weights`` and ``--out
RUN_OF_THE_V_A_BEFORE.json`` (``runs/push_two_speed.pt`` is the file shipped as
``models/push.pt``, the same sha256; the default ``--weights`` scores it as well):

    msdm generate pushes --scenes 600 --seed 11000000 --out data/pushes_fresh4 --workers 2
    msdm generate pushes --scenes 200 --seed 6000000 --out data/pushes_test --workers 2
    msdm generate pushes --scenes 200 --seed 7000000 --out data/pushes_tune --workers 2
    python experiments/evaluate_push_model.py --all --data data/pushes_fresh4 \
        --against RUN_OF_THE_V_A_BEFORE.json --out experiments/model_evals/push_model_eval_fresh4.json
    python experiments/evaluate_push_model.py --all --data data/pushes_test \
        --against RUN_OF_THE_V_A_BEFORE.json --out experiments/model_evals/push_model_eval_two_speed_test.json
    python experiments/evaluate_push_model.py --all --data data/pushes_tune \
        --against RUN_OF_THE_V_A_BEFORE.json --out experiments/model_evals/push_model_eval_two_speed_tune.json

The runs of the earlier v_a generations (``--also-held-out-from``, their ``push_model_eval_*.json``
outputs and the commands that made them) are kept under the git tag ``archive/research-log``
(``git show 3edec78:experiments/evaluate_push_model.py``).
"""

import argparse
import json
from pathlib import Path

import numpy as np
import torch
from pydrake.common.yaml import yaml_load_typed
from torch.utils.data import DataLoader

from msdm_drake.eval.paired import paired_difference
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.map_dataset import split_scenes
from msdm_drake.learning.push_dataset import PushDataset, collate_pushes, read_push_manifest
from msdm_drake.learning.push_model import PushModel
from msdm_drake.learning.push_net import PushTensors
from msdm_drake.learning.train_push import PushTrainConfig, pre_push_beliefs
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.metrics import (
    LOWER_IS_BETTER,
    MAP_METRICS,
    evaluate_belief,
    occupancy_iou,
)

#: The post-push beliefs scored per push.
SOURCES = ("v_a", "nothing", "prior")
#: Read thresholds on p(occupied) at which the occupancy IoU is also reported, besides the map
#: metrics' ``occ_iou`` at 0.5 (runs made before this list lost 0.5 also hold ``iou_at_0.5``).
THRESHOLDS = (0.3, 0.4, 0.45, 0.55, 0.6)


def error_counts(p_occ: np.ndarray, gt_pre: np.ndarray, gt_post: np.ndarray) -> dict[str, int]:
    """Voxel counts of ``p_occ > 0.5`` against the post-push truth, split by whether the voxel's
    true occupancy changed in the push: ``{changed,unchanged}_{tp,fp,fn}``."""
    pred = p_occ > 0.5
    changed = gt_pre != gt_post
    counts = {}
    for region, mask in (("changed", changed), ("unchanged", ~changed)):
        counts[f"{region}_tp"] = int(np.count_nonzero(pred & gt_post & mask))
        counts[f"{region}_fp"] = int(np.count_nonzero(pred & ~gt_post & mask))
        counts[f"{region}_fn"] = int(np.count_nonzero(~pred & gt_post & mask))
    return counts


def threshold_ious(p_occ: np.ndarray, gt_post: np.ndarray) -> dict[str, float]:
    """Occupancy IoU read at each of :data:`THRESHOLDS`: ``{f"iou_at_{t}"}``."""
    return {f"iou_at_{t}": occupancy_iou((p_occ > t).astype(float), gt_post) for t in THRESHOLDS}


def held_out_pushes(num_pushes: int, earlier: int | None, config: PushTrainConfig) -> list[int]:
    """The validation pushes of a ``num_pushes`` split that an ``earlier``-push split did not
    train on either (all of them when ``earlier`` is None)."""
    _, val = split_scenes(num_pushes, config.val_fraction, config.split_seed)
    if earlier is None:
        return val
    earlier_train, _ = split_scenes(earlier, config.val_fraction, config.split_seed)
    return sorted(set(val) - set(earlier_train))


def per_push_metrics(weights: str, completion: str, data: str, pushes: list[int],
                     config: PushTrainConfig) -> list[dict]:
    """``{f"{source}_{metric}"}`` for every push, sources :data:`SOURCES`: the map metrics,
    :func:`error_counts` and :func:`threshold_ious`."""
    manifest = read_push_manifest(data)
    grid = VoxelGrid(manifest.voxel_size, manifest.shape[2] * manifest.voxel_size)
    v_o = CompletionModel.load(completion, grid)
    v_o.net.eval()
    net = PushModel.load(weights, grid).net
    net.eval()
    rows = []
    loader = DataLoader(PushDataset(data, pushes, max_views=config.max_views, seed=config.seed),
                        batch_size=config.batch_size, collate_fn=collate_pushes)
    with torch.no_grad():
        for batch in loader:
            pre = pre_push_beliefs(v_o, batch)
            zeta = PushTensors(swept=batch.swept, start=batch.start, end=batch.end)
            out = net(pre, zeta)
            beliefs = {"v_a": out.belief, "nothing": pre, "prior": out.prior}
            for i in range(batch.valid.shape[0]):
                gt_occ = batch.gt_occ_post[i].numpy() > 0.5
                gt_pre = batch.gt_occ_pre[i].numpy() > 0.5
                gt_sem = batch.gt_sem_post[i].numpy()
                row = {}
                for source, b in beliefs.items():
                    belief = Belief(alpha=b.alpha[i].numpy(), beta=b.beta[i].numpy(),
                                    sem=b.sem[i].numpy(), voxel_size=manifest.voxel_size)
                    p_occ = belief.p_occupied()
                    m = evaluate_belief(belief, gt_occ, gt_sem)
                    m |= error_counts(p_occ, gt_pre, gt_occ) | threshold_ious(p_occ, gt_occ)
                    row.update({f"{source}_{k}": v for k, v in m.items() if k != "completion"})
                rows.append(row)
    return rows


def paired(first: list[dict], first_key: str, second: list[dict], second_key: str) -> dict:
    """Paired differences ``first - second`` per metric over the same pushes."""
    return {k: paired_difference(dict(enumerate(r[f"{first_key}_{k}"] for r in first)),
                                 dict(enumerate(r[f"{second_key}_{k}"] for r in second)),
                                 higher_is_better=k not in LOWER_IS_BETTER).to_dict()
            for k in MAP_METRICS}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--weights", default="models/push.pt")
    parser.add_argument("--completion", default="models/completion.pt")
    parser.add_argument("--data", default="data/pushes_v2")
    parser.add_argument("--train-config", default="experiments/train/push.yaml")
    parser.add_argument("--also-held-out-from", type=int,
                        help="N: leave out the pushes the first N pushes' split trained on")
    parser.add_argument("--all", action="store_true",
                        help="score every push of --data (a dataset no v_a trained on)")
    parser.add_argument("--against", help="an earlier run's --out of the same pushes")
    parser.add_argument("--out")
    args = parser.parse_args()
    config = yaml_load_typed(schema=PushTrainConfig, filename=args.train_config)
    num_pushes = len(read_push_manifest(args.data).shards)
    pushes = list(range(num_pushes)) if args.all else held_out_pushes(
        num_pushes, args.also_held_out_from, config)
    rows = per_push_metrics(args.weights, args.completion, args.data, pushes, config)
    result = {"weights": args.weights, "data": args.data, "pushes": pushes,
              "means": {k: float(np.mean([r[k] for r in rows])) for k in rows[0]},
              "paired": {"v_a - nothing": paired(rows, "v_a", rows, "nothing"),
                         "v_a - prior": paired(rows, "v_a", rows, "prior")},
              "rows": rows}
    if args.against:
        other = json.loads(Path(args.against).read_text())
        if other["pushes"] != pushes:
            raise SystemExit(f"{args.against} scored other pushes than these")
        result["paired"]["v_a - against"] = paired(rows, "v_a", other["rows"], "v_a")
        result["against"] = {"weights": other["weights"], "means": other["means"]}
    text = json.dumps(result, indent=1)
    if args.out:
        Path(args.out).write_text(text + "\n")
    print(json.dumps({k: v for k, v in result.items() if k not in ("rows", "pushes")}, indent=1))


if __name__ == "__main__":
    main()
