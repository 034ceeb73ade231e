"""Fit v_o's occupancy and semantic evidence scales on its validation scenes; write the weights.

The evidential heads are under-confident. ``CompletionModel`` multiplies every update's
occupancy evidence by ``s_o`` and its semantic evidence by ``s``
(``calibration.occupancy_evidence_scale`` and ``calibration.semantic_evidence_scale`` of the
weights config). This picks ``s_o`` among ``--occupancy-scales`` by the lowest occupancy ECE
(the mean over scenes, as episode records report it; the semantic scale held at the weights'
own), then
``s`` among ``--semantic-scales`` by the lowest mean semantic mECE (at the chosen ``s_o``),
after ``--views`` random views, on the validation scenes of the model's own training split
(the card's ``data_dir``, ``val_fraction``, ``split_seed``; never the held-out test maps). It
writes the weights again with both, the card's fields kept and the fit added as
``calibration_fit``:

    python experiments/fit_evidence_scales.py --weights models/authors/completion.pt \
        --out models/authors/completion.pt                  # about 5 min on 2 cores
"""

import argparse
import json

import numpy as np

from msdm_drake.eval.completion_eval import validation_evidence, validation_scenes
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.map_dataset import load_npz
from msdm_drake.learning.weights import card_path
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.metrics import occupancy_ece, semantic_mece

#: Card fields that ``save_weights`` writes itself.
_WRITTEN = ("format", "weights_file", "sha256", "config")


def _beliefs(model: CompletionModel, scenes: list) -> list[Belief]:
    out = []
    for _, evidence in scenes:
        belief = Belief.prior(model.grid)
        for e in evidence:
            belief = model.update(belief, e)
        out.append(belief)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--weights", default="models/completion.pt")
    parser.add_argument("--out", required=True)
    parser.add_argument("--views", type=int, default=5)
    parser.add_argument("--occupancy-scales", default="1,1.1,1.2,1.25,1.3,1.4,1.5")
    parser.add_argument("--semantic-scales", default="1,1.5,2,2.5,3,4")
    args = parser.parse_args()
    model = CompletionModel.load(args.weights)
    card = json.loads(card_path(args.weights).read_text())
    training = card["training"]
    manifest, val_ids = split = validation_scenes(args.weights)
    scenes = list(validation_evidence(args.weights, args.views, split=split))
    gt_occ = [load_npz(manifest.directory / manifest.shards[i], ("gt_occ",), "map shard")
              ["gt_occ"] for i in val_ids]
    occ_ece = {}
    for s_o in (float(v) for v in args.occupancy_scales.split(",")):
        model.occupancy_evidence_scale = s_o
        occ_ece[s_o] = float(np.mean([occupancy_ece(b.p_occupied(), gt) for b, gt
                                      in zip(_beliefs(model, scenes), gt_occ)]))
        print(f"occupancy scale {s_o}: ECE {occ_ece[s_o]:.5f}", flush=True)
    model.occupancy_evidence_scale = min(occ_ece, key=occ_ece.get)
    mece = {}
    for s in (float(v) for v in args.semantic_scales.split(",")):
        model.semantic_evidence_scale = s
        mece[s] = float(np.mean([semantic_mece(b.sem_probs(), gt_sem) for b, (gt_sem, _)
                                 in zip(_beliefs(model, scenes), scenes)]))
        print(f"semantic scale {s}: mECE {mece[s]:.5f}", flush=True)
    model.semantic_evidence_scale = min(mece, key=mece.get)
    kept = {k: v for k, v in card.items() if k not in _WRITTEN}
    kept["calibration_fit"] = {
        "occupancy_evidence_scale": model.occupancy_evidence_scale,
        "semantic_evidence_scale": model.semantic_evidence_scale,
        "from_weights_sha256": card["sha256"],
        "scenes": f"{training['data_dir']} validation split ({len(scenes)} scenes)",
        "views": args.views,
        "occ_ece_by_scale": {str(s): round(m, 5) for s, m in occ_ece.items()},
        "sem_mece_by_scale": {str(s): round(m, 5) for s, m in mece.items()},
        "command": "python experiments/fit_evidence_scales.py"}
    model.save(args.out, kept)
    print(json.dumps(kept["calibration_fit"], indent=2))


if __name__ == "__main__":
    main()
