"""Can what a policy knows when it pushes tell the good last pushes from the bad ones? A
leave-one-set-out ridge regression over the ranked-push batches of ``push_rate.py``.

    B=data/rank_batches
    python experiments/push_choice_learned.py hc=$B/hc_k10 hc=$B/hc_k20 \\
        tuning=$B/tuning_k10 tuning=$B/tuning_k20 new=$B/check_k10 new=$B/check_k20 \\
        random=$B/random_k20 --out experiments/push_choice_learned.json

Each ``GROUP=DIR`` is a folder that ``push_rate.py --last-push-ranks ... --keep DIR`` wrote
(above: the runs of ``experiments/push_rate_last_push_rank{,_k20}_hc.json``,
``..._rank{,_k20}_tune.json``, ``push_rate_cautious{,_k20}_check.json`` and
``push_rate_last_push_rank_k20_random.json``, each with ``--keep``):
its ``msdm*.jsonl`` batches (one per rank, read from the ``policy.last_push_rank`` of the
``*_episode.yaml`` that ``push_rate.py`` writes beside each) and
its ``msm.jsonl`` (or, if it has none, msm's episodes at budget 10 in
``experiments/results/fig3.jsonl``). Every episode with an executed push is one sample: the
features of its first executed push as the policy saw them (:data:`FEATURES`: the push's
length, direction and position, its gain and the gain over the views', the candidates left,
the step and the map's completion before it) and, as the target, its final occupancy IoU
minus msm's on the scene. For each group the model is fitted on the other groups' samples
(standardised features, ridge ``--ridge``) and, per scene and folder of the held-out group,
chooses among the ranks' pushing episodes the one it predicts best. The output gives per
folder the rank correlation of the predictions with the targets and the mean target of that
choice, of the lowest rank that pushed (Eq. 3's own choice where rank 0 pushed) and of the
best in hindsight, over the scenes with a push.
"""

import argparse
import sys
from pathlib import Path

import numpy as np
import yaml
from scipy.stats import spearmanr

from msdm_drake.eval.results import (
    executed_pushes,
    latest_records,
    read_results,
    write_json_atomic,
)

#: The features of a push step (``features``), in order.
FEATURES = ("length", "angle_from_y", "start_x", "start_y", "end_y", "push_gain",
            "gain_over_view_pair", "gain_over_view", "candidates", "candidates_dropped",
            "step", "completion_before")
FIG3 = Path(__file__).resolve().parent / "results" / "fig3.jsonl"


def features(record: dict) -> list[float] | None:
    """The :data:`FEATURES` of the episode's first executed push (None without one)."""
    steps = record["steps"]
    pushed = executed_pushes(steps)
    if not pushed:
        return None
    i = pushed[0]
    push, values = steps[i]["push"], steps[i]["decision"]["values"]
    dx, dy = push["end"][0] - push["start"][0], push["end"][1] - push["start"][1]
    gain = values.get("push_gain", 0.0)
    return [push["length"], float(np.degrees(np.arctan2(abs(dx), dy))), push["start"][0],
            push["start"][1], push["end"][1], gain, gain / max(values["view_pair_gain"], 1.0),
            gain / max(values["view_gain"], 1.0), values.get("push_candidates", 0.0),
            values.get("push_candidates_moving_too_many", 0.0), float(i),
            steps[i - 1]["completion"] if i else 0.0]


def folder_samples(folder: Path) -> list[tuple[str, int, list[float], float]]:
    """``(scene, rank, features, final IoU - msm's)`` of every pushing episode in ``folder``."""
    reference = folder / "msm.jsonl"
    msm = {r["scene"]: r["final"]["occ_iou"]
           for r in latest_records(read_results(reference if reference.exists() else FIG3).records)
           if r["agent"] == "msm" and r["budget"] == 10}
    samples = []
    for path in sorted(folder.glob("msdm*.jsonl")):
        scenario = yaml.safe_load(path.with_name(f"{path.stem}_episode.yaml").read_text())
        rank = int(scenario["policy"].get("last_push_rank", 0))
        for r in latest_records(read_results(path).records):
            x = features(r)
            if x is not None:
                samples.append((r["scene"], rank, x, r["final"]["occ_iou"] - msm[r["scene"]]))
    return samples


def fit_ridge(x: np.ndarray, y: np.ndarray, ridge: float):
    """A predictor fitted by ridge regression on standardised features (intercept free)."""
    mean, scale = x.mean(axis=0), x.std(axis=0) + 1e-9
    z = np.c_[np.ones(len(x)), (x - mean) / scale]
    penalty = ridge * np.eye(z.shape[1])
    penalty[0, 0] = 0.0
    w = np.linalg.solve(z.T @ z + penalty, z.T @ y)
    return lambda q: np.c_[np.ones(len(q)), (np.asarray(q, float) - mean) / scale] @ w


def choices(samples: list, predicted: np.ndarray) -> dict:
    """Mean target over the scenes of: the predicted best, the lowest rank, the true best."""
    by_scene: dict[str, list] = {}
    for (scene, rank, _, target), p in zip(samples, predicted):
        by_scene.setdefault(scene, []).append((rank, float(p), target))
    return {"scenes": len(by_scene),
            "learned": float(np.mean([max(v, key=lambda e: e[1])[2] for v in by_scene.values()])),
            "lowest_rank": float(np.mean([min(v)[2] for v in by_scene.values()])),
            "hindsight": float(np.mean([max(e[2] for e in v) for v in by_scene.values()]))}


def leave_one_group_out(folders: list[tuple[str, Path]], ridge: float) -> list[dict]:
    """Per folder: the model fitted on the other groups' samples, and its choice there."""
    samples = {path: folder_samples(path) for _, path in folders}
    out = []
    for group, path in folders:
        train = [s for g, p in folders if g != group for s in samples[p]]
        test = samples[path]
        if not train or not test:
            raise SystemExit(f"push_choice_learned: no samples to fit or to test for {path}")
        model = fit_ridge(np.array([s[2] for s in train], float),
                          np.array([s[3] for s in train]), ridge)
        predicted = model([s[2] for s in test])
        rho = spearmanr(predicted, [s[3] for s in test]).correlation
        out.append({"group": group, "folder": str(path), "samples": len(test),
                    "train_samples": len(train), "rank_correlation": float(rho),
                    **choices(test, predicted)})
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+", help="GROUP=DIR, DIR kept by push_rate.py")
    parser.add_argument("--ridge", type=float, default=10.0)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    folders = []
    for spec in args.folders:
        group, _, path = spec.partition("=")
        if not group or not path or not Path(path).is_dir():
            raise SystemExit(f"push_choice_learned: expected GROUP=DIR with DIR a folder, "
                             f"got {spec!r}")
        folders.append((group, Path(path)))
    if len({g for g, _ in folders}) < 2:
        raise SystemExit("push_choice_learned: need folders of at least two groups")
    rows = leave_one_group_out(folders, args.ridge)
    write_json_atomic(args.out, {"features": list(FEATURES), "ridge": args.ridge, "rows": rows})
    for r in rows:
        print(f"{r['group']:8s} {Path(r['folder']).name:12s} pushes {r['samples']:4d}, "
              f"scenes {r['scenes']:3d}: rank correlation {r['rank_correlation']:+.3f}; "
              f"- msm: learned {r['learned']:+.4f}, lowest rank {r['lowest_rank']:+.4f}, "
              f"hindsight {r['hindsight']:+.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
