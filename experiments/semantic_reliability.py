"""Why v_o's semantics were less calibrated than the plain twin's: reliability bins, background
and object classes apart, after ``--views`` random views on v_o's validation scenes, and the
semantic mECE with separate evidence scales for background and objects (``--grid``).

    python experiments/semantic_reliability.py --completion /tmp/prev_vo/completion.pt \\
        --scenes 20                                         # the bins, about 1 min
    python experiments/semantic_reliability.py --completion /tmp/prev_vo/completion.pt \\
        --grid 1.5,2,2.5,3:1.5,2,2.5,3,4 --scenes 40        # the scale grid, about 10 min

With ``--grid`` v_o's own ``semantic_evidence_scale`` is set to 1 and the grid's two scales
are applied after every update instead. The scenes are the validation split of the weights'
training (the card's ``data_dir``, ``val_fraction``, ``split_seed``; the bins above came from
the v_o before the shipped one, kept as ``/tmp/prev_vo`` with its card).
"""

import argparse
import json

import numpy as np

from msdm_drake.eval.completion_eval import validation_evidence
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.mapping.belief import Belief, scaled_evidence
from msdm_drake.mapping.metrics import N_BINS, expected_calibration_error, reliability_bins


def _group_means(per_class: list[dict]) -> dict:
    """mECE, background ECE and mean object-class ECE over scenes."""
    return {"sem_mece": float(np.mean([np.mean(list(d.values())) for d in per_class])),
            "background": float(np.mean([d[0] for d in per_class if 0 in d])),
            "objects": float(np.mean([np.mean([v for c, v in d.items() if c])
                                      for d in per_class]))}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--completion", default="models/completion.pt")
    parser.add_argument("--plain", default="models/completion_plain.pt")
    parser.add_argument("--views", type=int, default=5)
    parser.add_argument("--scenes", type=int, default=20)
    parser.add_argument("--grid", help="BACKGROUND_SCALES:OBJECT_SCALES, comma-separated")
    args = parser.parse_args()
    models = {"v_o": CompletionModel.load(args.completion),
              "plain": CompletionModel.load(args.plain)}
    grid = []
    if args.grid:
        bg, obj = (tuple(float(x) for x in part.split(",")) for part in args.grid.split(":"))
        grid = [(b, o) for b in bg for o in obj]
        models["v_o"].semantic_evidence_scale = 1.0
    sums = {}  # (model, group) -> per-bin count, sum of p, sum of positives
    per_class = {name: [] for name in [*models, *grid]}
    for gt, evidence in validation_evidence(args.completion, args.views, args.scenes):
        runs = [(name, model, None) for name, model in models.items()]
        runs += [(scales, models["v_o"], scales) for scales in grid]
        for name, model, scales in runs:
            belief = Belief.prior(model.grid)
            for e in evidence:
                belief = model.update(belief, e)
                if scales is not None:
                    belief.sem[..., 0] = scaled_evidence(belief.sem[..., 0], scales[0])
                    belief.sem[..., 1:] = scaled_evidence(belief.sem[..., 1:], scales[1])
            probs = belief.sem_probs()
            per_class[name].append({int(c): expected_calibration_error(probs[..., c], gt == c)
                                    for c in np.unique(gt)})
            if scales is not None:
                continue
            for c in np.unique(gt):
                bins = reliability_bins(probs[..., c], gt == c)
                acc = sums.setdefault((name, "background" if c == 0 else "objects"),
                                      np.zeros((3, N_BINS)))
                acc += [bins.count, np.nan_to_num(bins.mean_p) * bins.count,
                        np.nan_to_num(bins.accuracy) * bins.count]
    out = {"scenes": len(per_class["v_o"]), "views": args.views,
           "ece": {str(k): _group_means(v) for k, v in per_class.items()}, "bins": {}}
    for (name, group), (count, sum_p, sum_y) in sums.items():
        used = count > 0
        out["bins"][f"{name} {group}"] = [
            {"bin": int(b), "count": int(count[b]), "mean_p": round(sum_p[b] / count[b], 4),
             "share_positive": round(sum_y[b] / count[b], 4)} for b in np.flatnonzero(used)]
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
