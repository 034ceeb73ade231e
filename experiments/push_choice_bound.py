"""What a perfect choice between pushing and not pushing could gain: per scene, the better of
two agents' episodes (an oracle that knows, for each scene, which of the two to run).

    python experiments/push_choice_bound.py \\
        --first experiments/results/fig3.jsonl:msm \\
        --second experiments/results/cautious_pushes.jsonl:msdm --budget 10

For each scene set it prints the first agent's mean final value, the second's, the oracle's
(the per-scene maximum; repeats averaged first) and the scenes the second wins and loses by
more than ``--margin``. The msm-against-cautious-msdm run of ``experiments/pushes.md``
("Cautious pushes") is the example above.
"""

import argparse
import json
import sys

import numpy as np

from msdm_drake.eval.paired import scene_means
from msdm_drake.eval.results import failed, latest_records, read_results


def agent_values(spec: str, budget: int, metric: str) -> dict[tuple[str, str], float]:
    """``{(scene_set, scene): mean final metric}`` of ``RESULTS.jsonl:AGENT`` at ``budget``."""
    path, _, agent = spec.rpartition(":")
    if not path or not agent:
        raise SystemExit(f"push_choice_bound: expected RESULTS.jsonl:AGENT, got {spec!r}")
    records = [r for r in latest_records(read_results(path).records)
               if r["agent"] == agent and r["budget"] == budget and not failed(r)]
    if not records:
        raise SystemExit(f"push_choice_bound: no records of agent {agent!r} at budget "
                         f"{budget} in {path}")
    return scene_means(records, lambda r: r["final"].get(metric),
                       key=lambda r: (r.get("scene_set", ""), r["scene"]))


def bound(first: dict, second: dict, margin: float) -> dict[str, dict]:
    """Per scene set, over the scenes both agents ran: the means of ``first``, ``second`` and
    their per-scene maximum, and the scenes ``second`` wins / loses by more than ``margin``."""
    out = {}
    for scene_set in sorted({s for s, _ in first.keys() & second.keys()}):
        keys = sorted(k for k in first.keys() & second.keys() if k[0] == scene_set)
        a = np.array([first[k] for k in keys])
        b = np.array([second[k] for k in keys])
        out[scene_set] = {"scenes": len(keys), "first": float(a.mean()),
                          "second": float(b.mean()), "oracle": float(np.maximum(a, b).mean()),
                          "second_wins": int(np.sum(b > a + margin)),
                          "second_losses": int(np.sum(b < a - margin))}
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--first", required=True, help="RESULTS.jsonl:AGENT")
    parser.add_argument("--second", required=True, help="RESULTS.jsonl:AGENT")
    parser.add_argument("--budget", type=int, default=10)
    parser.add_argument("--metric", default="occ_iou")
    parser.add_argument("--margin", type=float, default=0.005)
    args = parser.parse_args()
    result = bound(agent_values(args.first, args.budget, args.metric),
                   agent_values(args.second, args.budget, args.metric), args.margin)
    json.dump(result, sys.stdout, indent=1)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
