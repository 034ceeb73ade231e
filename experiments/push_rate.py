"""How often msdm pushes, and what it costs the map, over γ (Eq. 4) and the pushes' direction
and length, on a folder of scenes (issue #5's push-rate target against its IoU target).

For every γ of ``--gammas``, every ``min_push_angle_deg`` of ``--angles`` and every
``max_length`` of ``--max-lengths`` it runs one ``msdm evaluate`` batch of the msdm agent
(one episode per scene, budget 10, the stop on, kinematic view moves), with
``diagrams/episode.yaml`` and only those settings changed,
and one batch of msm as the reference; then writes per setting the mean final occupancy IoU,
the episodes with a push step, and how many of those ended more than 0.005 above / below
msm. The README's table ("Pushes and the map"), on the tuning scenes the evaluation never
sees, about 15 min on 2 cores:

    python experiments/scenes/make_handcrafted.py --first-seed 100000 --count 20 \\
        --out data/handcrafted_tuning
    python experiments/push_rate.py --scenes data/handcrafted_tuning --max-moved-objects 0 \\
        --out experiments/push_rate.json

only the candidates whose planar rollout moves at most one object (``policy.max_moved_objects``,
now the scenario's default; the other runs here kept every candidate, ``--max-moved-objects 0``;
about 6 min):

    python experiments/push_rate.py --scenes data/handcrafted_tuning --gammas 1.1,0.9,0.8 \\
        --angles 0 --max-moved-objects 1 --out experiments/push_rate_moved1.json

and the shorter pushes (``experiments/push_rate_length.json`` holds the settings of these two
runs, whose msm references agree to 1e-16; about 12 and 8 min):

    python experiments/push_rate.py --scenes data/handcrafted_tuning --gammas 0.9,0.8 \\
        --angles 0 --max-lengths 0.08,0.05 --max-moved-objects 0 \\
        --out experiments/push_rate_length.json
    python experiments/push_rate.py --scenes data/handcrafted_tuning --gammas 0.85,0.7 \\
        --angles 0 --max-lengths 0.05 --max-moved-objects 0 --out /tmp/push_rate_length2.json

``--last-push-ranks`` sweeps ``policy.last_push_rank`` too (with ``--push-before-stop``: the
last push takes the k-th best candidate instead of the best), and the output's ``oracle``
takes, per scene, the best of the settings' episodes: the push-choice bound of
``experiments/pushes.md`` on the 26 handcrafted scenes with the cautious settings (about
7 min):

    python experiments/push_rate.py --scenes experiments/scenes/handcrafted --gammas 0.9 \\
        --angles 0 --max-moved-objects 1 --moved-object-margin 0.01 --views-before-push 2 \\
        --max-pushes 1 --push-before-stop --last-push-ranks 0,1,2,3,4 \\
        --out experiments/push_rate_last_push_rank_hc.json

The same on 40 handcrafted scenes no setting was chosen on, ranks 0-2 (about 3 min; with
``--k-pushes 20`` → ``push_rate_cautious_k20_check.json``):

    python experiments/scenes/make_handcrafted.py --first-seed 300000 --count 40 \\
        --out data/handcrafted_check
    python experiments/push_rate.py --scenes data/handcrafted_check --gammas 0.9 --angles 0 \\
        --max-moved-objects 1 --moved-object-margin 0.01 --views-before-push 2 --max-pushes 1 \\
        --push-before-stop --last-push-ranks 0,1,2 --out experiments/push_rate_cautious_check.json
"""

import argparse
import copy
import itertools
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import yaml

from msdm_drake.eval.paired import paired_difference
from msdm_drake.eval.results import (
    executed_pushes,
    latest_records,
    read_results,
    write_json_atomic,
)

EPISODE_CONFIG = Path(__file__).resolve().parents[1] / "diagrams" / "episode.yaml"
#: Final IoU difference to msm above which an episode counts as above (or below) it.
MARGIN = 0.005
#: The policy settings an option may change for every msdm batch: key, type, help note.
POLICY_SETTINGS = (("max_moved_objects", int, "0: no limit; "),
                   ("moved_object_margin", float, "m; "),
                   ("views_before_push", int, ""),
                   ("max_pushes", int, "0: no limit; "),
                   ("k_pushes", int, ""))


def _batch(folder: Path, name: str, agent: str, scenes: Path, episode: dict, workers: int) -> list:
    """Runs one batch of ``agent`` with the episode settings ``episode``; its records."""
    episode_file = folder / f"{name}_episode.yaml"
    episode_file.write_text(yaml.safe_dump(episode, sort_keys=False))
    batch_file = folder / f"{name}.yaml"
    results = folder / f"{name}.jsonl"
    batch_file.write_text(yaml.safe_dump({
        "results": str(results), "episode_config": str(episode_file), "kinematic_views": True,
        "budgets": [10], "repeats": 1, "seed": 0,
        "scene_sets": [{"name": "scenes", "folder": str(scenes)}],
        "agents": [{"name": agent}]}, sort_keys=False))
    subprocess.run([sys.executable, "-m", "msdm_drake.cli", "evaluate", "--config",
                    str(batch_file), "--workers", str(workers)], check=True)
    return latest_records(read_results(results).records)


def summary(records: list, reference: dict[str, float]) -> dict:
    """Mean final occupancy IoU and semantic mIoU, episodes with a push step (``pushed``) and
    with an executed push (``executed``, aborted pushes left out), those with a push step
    above / below ``reference`` (occupancy IoU), and the paired difference to ``reference``
    over all the scenes (``minus_reference``: mean, 95 % bootstrap interval, scenes better /
    worse / tied)."""
    final = {r["scene"]: r["final"]["occ_iou"] for r in records}
    pushed = [r["scene"] for r in records if any(s["action"] == "push" for s in r["steps"])]
    return {"mean_occ_iou": float(np.mean(list(final.values()))),
            "mean_sem_miou": float(np.mean([r["final"]["sem_miou"] for r in records])),
            "episodes": len(final),
            "pushed": len(pushed),
            "executed": sum(r["final"].get("pushes", 0) > 0 for r in records),
            "pushed_above": sum(final[s] > reference[s] + MARGIN for s in pushed),
            "pushed_below": sum(final[s] < reference[s] - MARGIN for s in pushed),
            "minus_reference": paired_difference(final, reference).to_dict()}


def _push_length(record: dict) -> float:
    """The length of the episode's first executed push, m."""
    return record["steps"][executed_pushes(record["steps"])[0]]["push"]["length"]


def oracle(settings: list[list], reference: dict[str, float]) -> dict:
    """Per scene, the best final occupancy IoU of the settings' episodes that pushed (the
    scenes where none pushed: ``reference``'s), and of those and ``reference``: the means,
    the scenes with an executed push in some setting and those where the best push is above /
    below ``reference`` by more than ``MARGIN``. Beside it a rule a policy could follow, not
    knowing the outcomes: per scene the episode of the shortest of those pushes
    (``shortest_push_mean_occ_iou``; the first setting's on a tie)."""
    pushed: dict[str, list[tuple[float, float]]] = {}
    for records in settings:
        for r in records:
            if r["final"].get("pushes", 0):
                pushed.setdefault(r["scene"], []).append((r["final"]["occ_iou"],
                                                          _push_length(r)))
    best_push = {s: max(iou for iou, _ in pushed[s]) if s in pushed else v
                 for s, v in reference.items()}
    shortest = {s: min(pushed[s], key=lambda e: e[1])[0] if s in pushed else v
                for s, v in reference.items()}
    return {"best_push_mean_occ_iou": float(np.mean(list(best_push.values()))),
            "best_mean_occ_iou": float(np.mean([max(best_push[s], v)
                                                for s, v in reference.items()])),
            "shortest_push_mean_occ_iou": float(np.mean(list(shortest.values()))),
            "scenes_with_a_push": len(pushed),
            "best_push_above": sum(best_push[s] > reference[s] + MARGIN for s in pushed),
            "best_push_below": sum(best_push[s] < reference[s] - MARGIN for s in pushed)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=Path, required=True, help="folder of scene files")
    parser.add_argument("--gammas", default="1.1,0.9,0.8,0.7")
    parser.add_argument("--angles", default="0,70", help="min_push_angle_deg values, degrees")
    parser.add_argument("--max-lengths", default="0.15",
                        help="push_sampler.max_length values, metres (min_length stays 0.05)")
    for key, kind, note in POLICY_SETTINGS:
        parser.add_argument("--" + key.replace("_", "-"), type=kind, default=None,
                            help=f"policy.{key} of every msdm batch ({note}default: "
                                 f"diagrams/episode.yaml's)")
    parser.add_argument("--push-before-stop", action="store_true",
                        help="policy.push_before_stop of every msdm batch")
    parser.add_argument("--last-push-ranks", default="0",
                        help="policy.last_push_rank values (with --push-before-stop)")
    parser.add_argument("--push-reset-region", default=None,
                        help="policy.push_reset.region of every msdm batch (map, corridor; "
                             "default: diagrams/episode.yaml's)")
    parser.add_argument("--push-reset-keep", type=float, default=None,
                        help="policy.push_reset.keep of every msdm batch (default: "
                             "diagrams/episode.yaml's)")
    parser.add_argument("--keep", type=Path, default=None,
                        help="folder to write the batches' settings and results to (default: "
                             "a temporary folder, deleted at the end)")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    base = yaml.safe_load(EPISODE_CONFIG.read_text())
    out = {"scenes": str(args.scenes), "margin": MARGIN, "settings": []}
    with tempfile.TemporaryDirectory() as tmp:
        folder = args.keep or Path(tmp)
        folder.mkdir(parents=True, exist_ok=True)
        msm = _batch(folder, "msm", "msm", args.scenes, base, args.workers)
        reference = {r["scene"]: r["final"]["occ_iou"] for r in msm}
        out["msm_mean_occ_iou"] = float(np.mean(list(reference.values())))
        ranks = [int(k) for k in args.last_push_ranks.split(",")]
        settings = []
        for gamma, angle, length, rank in itertools.product(
                *(map(float, values.split(",")) for values in
                  (args.gammas, args.angles, args.max_lengths)), ranks):
            episode = copy.deepcopy(base)
            policy = episode["policy"]
            policy["gamma"], policy["last_push_rank"] = gamma, rank
            for key, _, _ in POLICY_SETTINGS:
                if getattr(args, key) is not None:
                    policy[key] = getattr(args, key)
            if args.push_before_stop:
                policy["push_before_stop"] = True
            if args.push_reset_region is not None:
                policy.setdefault("push_reset", {})["region"] = args.push_reset_region
            if args.push_reset_keep is not None:
                policy.setdefault("push_reset", {})["keep"] = args.push_reset_keep
            sampler = policy.setdefault("push_sampler", {})
            sampler["min_push_angle_deg"], sampler["max_length"] = angle, length
            name = f"msdm_g{gamma}_a{angle}_l{length}" + (f"_r{rank}" if rank else "")
            records = _batch(folder, name, "msdm", args.scenes, episode, args.workers)
            settings.append(records)
            row = {"gamma": gamma, "min_push_angle_deg": angle, "max_length": length,
                   "last_push_rank": rank,
                   **{key: policy[key] for key, _, _ in POLICY_SETTINGS},
                   "push_before_stop": policy["push_before_stop"],
                   "push_reset": policy["push_reset"],
                   **summary(records, reference)}
            print(row, flush=True)
            out["settings"].append(row)
        if len(settings) > 1:
            out["oracle"] = oracle(settings, reference)
            print(out["oracle"], flush=True)
    write_json_atomic(args.out, out)


if __name__ == "__main__":
    main()
