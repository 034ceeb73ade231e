"""How well the push score's screen (``policy.push_ig``) keeps Eq. (3)'s best view, and what
it costs, against the full enumeration of every view on every predicted belief.

For each scene: the belief after ``--frames`` rendered views (v_o, the scenario's weights),
K push candidates sampled, given straight-line sweeps and predicted by v_a as a decision
does (the scenario's ``push_reset.rule``), then each push's score ``max_v IG(v | Φ̃)`` by
the full enumeration at ``ray_stride`` and by every screen of ``--screen-strides`` x
``--views``. Writes, per screen, the share of pushes whose score is the full one, the mean
and worst relative score lost, the share of decisions whose best push is the full one's,
and the median push-IG seconds (one torch thread)::

    python experiments/push_score_screen.py --count 6 --max-moved-objects 0 \
        --out experiments/model_evals/push_score_screen.json

(about 5 min on one core: 6 hard tuning scenes, K = 10 each, 234 views at 1 cm.)
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import torch

from msdm_drake.errors import MsdmError
from msdm_drake.eval.bench import belief_of, load_models, record_frames
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.actions import DecisionInfo
from msdm_drake.planning.msdm_policy import PushBranch
from msdm_drake.planning.policies import PolicyResources
from msdm_drake.planning.policy_config import PushGainConfig
from msdm_drake.systems.episode_diagram import load_episode_config


def _ints(text: str) -> list[int]:
    try:
        return [int(x) for x in text.split(",") if x]
    except ValueError:
        raise MsdmError(f"expected comma-separated integers, got {text!r}") from None


def measure(args: argparse.Namespace) -> dict:
    scenario = load_episode_config(None, args.scenario_name)
    grid = VoxelGrid(args.voxel_size, scenario.station.clear_height)
    models = load_models(grid, scenario.completion_weights, scenario.push_weights, 0)
    if models.weights != "shipped":
        raise MsdmError(f"the scenario's weights do not load: {models.weights}")
    scenes = sorted(Path(args.scenes).glob("*.yaml"))[: args.count]
    if not scenes:
        raise MsdmError(f"no scene files in {args.scenes}")
    screens = [(s, v) for s in args.screen_strides for v in args.views]
    rows = {screen: {"kept": [], "lost": [], "same_best": [], "seconds": []}
            for screen in screens}
    full_seconds = []
    for n, scene in enumerate(scenes):
        recording = record_frames(str(scene), args.frames, scenario.station)
        belief = belief_of(grid, recording.frames, models)
        rules = scenario.policy.push_rules
        if args.max_moved_objects is not None:
            rules = dataclasses.replace(rules, max_moved_objects=args.max_moved_objects)
        policy = dataclasses.replace(scenario.policy, k_pushes=args.k, push_rules=rules)
        resources = PolicyResources.build(recording.views, grid, policy,
                                          camera=scenario.station.camera,
                                          completion_model=models.completion,
                                          push_model=models.push)
        branch = PushBranch(resources)
        info = DecisionInfo(timings=dict.fromkeys(("push_sampling", "push_planning",
                                                   "push_prediction", "push_ig"), 0.0))
        candidates = branch.sample(belief, n, info)
        if not candidates:
            print(f"{scene.stem}: no candidate", file=sys.stderr)
            continue
        branch.estimate_sweeps(candidates, info)
        predicted = branch.predict(belief, candidates, info)
        started = time.perf_counter()
        full = branch.gains(predicted, info) if not policy.push_ig.screen_stride else \
            PushBranch(dataclasses.replace(resources, config=dataclasses.replace(
                policy, push_ig=PushGainConfig()))).gains(predicted, info)
        full_seconds.append(time.perf_counter() - started)
        best = full.max(axis=1)
        for stride, views in screens:
            config = dataclasses.replace(policy, push_ig=PushGainConfig(stride, views))
            screened = PushBranch(dataclasses.replace(resources, config=config))
            screened.gains(predicted, info)  # builds (and caches) the screen rays
            started = time.perf_counter()
            score = screened.gains(predicted, info).max(axis=1)
            row = rows[(stride, views)]
            row["seconds"].append(time.perf_counter() - started)
            row["kept"] += list(np.isclose(score, best, rtol=1e-6))
            row["lost"] += list(1.0 - score / best)
            row["same_best"].append(bool(np.argmax(score) == np.argmax(best)))
        print(f"{scene.stem}: {len(candidates)} pushes", file=sys.stderr)
    return {
        "scenario": args.scenario_name, "voxel_size": args.voxel_size, "k": args.k,
        "max_moved_objects": policy.push_rules.max_moved_objects,
        "frames": args.frames, "scenes": [s.stem for s in scenes],
        "views": len(recording.views), "threads": torch.get_num_threads(),
        "full_push_ig_s": statistics.median(full_seconds),
        "screens": [{"screen_stride": s, "views": v,
                     "push_ig_s": statistics.median(r["seconds"]),
                     "pushes": len(r["kept"]),
                     "score_kept_share": float(np.mean(r["kept"])),
                     "mean_score_lost": float(np.mean(r["lost"])),
                     "max_score_lost": float(np.max(r["lost"])),
                     "same_best_push_share": float(np.mean(r["same_best"]))}
                    for (s, v), r in rows.items()]}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario-name", default="default")
    parser.add_argument("--scenes", default="experiments/scenes/hard_tune")
    parser.add_argument("--count", type=int, default=8)
    parser.add_argument("--frames", type=int, default=3)
    parser.add_argument("--k", type=int, default=10)
    parser.add_argument("--max-moved-objects", type=int, default=None,
                        help="the candidates' moved-object filter (default: the scenario's; "
                             "0 keeps all K, more pushes to compare)")
    parser.add_argument("--voxel-size", type=float, default=0.01)
    parser.add_argument("--screen-strides", type=_ints, default=[16, 24])
    parser.add_argument("--views", type=_ints, default=[4, 8, 16])
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    torch.set_num_threads(1)
    try:
        result = measure(args)
    except MsdmError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    for row in result["screens"]:
        print(json.dumps(row))
    print(f"full: {result['full_push_ig_s']:.3f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
