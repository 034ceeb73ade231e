"""Fit v_o's semantic evidence scale s on its validation scenes and write the calibrated weights.

The evidential semantic head is under-confident. ``CompletionModel`` multiplies every
update's semantic evidence by ``s`` (``calibration.semantic_evidence_scale`` of the weights
config); this picks the ``s`` of ``--scales`` with the lowest mean semantic mECE after
``--views`` random views, on the validation scenes of the model's own training split (the
card's ``data_dir``, ``val_fraction``, ``split_seed``; never the held-out test maps), and
writes the weights again with it, the card's fields kept and the fit added as
``calibration_fit``:

    python experiments/fit_semantic_scale.py --weights models/completion.pt \
        --out models/completion.pt                          # about 4 min on 2 cores
"""

import argparse
import json

import numpy as np

from msdm_drake.eval.completion_eval import validation_evidence, validation_scenes
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.weights import card_path
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.metrics import semantic_mece

#: Card fields that ``save_weights`` writes itself.
_WRITTEN = ("format", "weights_file", "sha256", "config")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--weights", default="models/completion.pt")
    parser.add_argument("--out", required=True)
    parser.add_argument("--views", type=int, default=5)
    parser.add_argument("--scales", default="1,1.5,2,2.5,3,4")
    args = parser.parse_args()
    model = CompletionModel.load(args.weights)
    card = json.loads(card_path(args.weights).read_text())
    training = card["training"]
    scales = [float(s) for s in args.scales.split(",")]
    mece = {s: [] for s in scales}
    split = validation_scenes(args.weights)
    for n, (gt_sem, evidence) in enumerate(validation_evidence(args.weights, args.views,
                                                               split=split)):
        for s in scales:
            model.semantic_evidence_scale = s
            belief = Belief.prior(model.grid)
            for e in evidence:
                belief = model.update(belief, e)
            mece[s].append(semantic_mece(belief.sem_probs(), gt_sem))
        print(f"scene {n + 1} of {len(split[1])}", flush=True)
    means = {s: float(np.mean(v)) for s, v in mece.items()}
    best = min(means, key=means.get)
    model.semantic_evidence_scale = best
    kept = {k: v for k, v in card.items() if k not in _WRITTEN}
    kept["calibration_fit"] = {
        "semantic_evidence_scale": best, "from_weights_sha256": card["sha256"],
        "scenes": f"{training['data_dir']} validation split ({len(mece[scales[0]])} scenes)",
        "views": args.views, "sem_mece_by_scale": {str(s): round(m, 5) for s, m in means.items()},
        "command": "python experiments/fit_semantic_scale.py"}
    model.save(args.out, kept)
    print(json.dumps(kept["calibration_fit"], indent=2))


if __name__ == "__main__":
    main()
