"""Steps per second of the Gymnasium environment (``msdm/ShelfMapping-v0``) and where a step's
wall time goes: rendering the RGB-D + label images, v_o's update, offering the next pushes
(sampling and motion planning), building the observation, and the rest (the simulated arm
and physics, the step's metrics against the ground truth).

Random valid actions (a push whenever one is offered, with probability ``--push-share``),
fast kinematic view moves, one torch thread::

    OMP_NUM_THREADS=1 python experiments/bench/bench_gym.py --episodes 3 \\
        --out experiments/bench/gym.json

The environment computes no view information gain (its reward is the IoU gain, or with
``--reward entropy`` the belief's entropy decrease, timed in "the rest").
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections import defaultdict
from pathlib import Path

import numpy as np

from msdm_drake.errors import MsdmError
from msdm_drake.gym.shelf_mapping_env import ShelfMappingEnv
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.systems.belief_system import BeliefSystem

SPENT: dict[str, float] = defaultdict(float)


def timed(owner, name: str, part: str) -> None:
    """Wraps ``owner.name`` so that its wall time adds to ``SPENT[part]``."""
    original = getattr(owner, name)

    def wrapper(*args, **kwargs):
        started = time.perf_counter()
        try:
            return original(*args, **kwargs)
        finally:
            SPENT[part] += time.perf_counter() - started

    setattr(owner, name, wrapper)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario-file", default="")
    parser.add_argument("--scenario-name", default="default")
    parser.add_argument("--scenes", default="experiments/scenes/hard_tune")
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--budget", type=int, default=10)
    parser.add_argument("--reward", default="iou")
    parser.add_argument("--push-share", type=float, default=0.3)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    timed(BeliefSystem, "observation", "rendering")
    timed(CompletionModel, "update", "v_o")
    timed(ShelfMappingEnv, "_make_offer", "push_offer")
    timed(ShelfMappingEnv, "_observe", "observation")
    try:
        started = time.perf_counter()
        env = ShelfMappingEnv(scenario_name=args.scenario_name,
                              scenario_file=args.scenario_file, scenes=args.scenes,
                              budget=args.budget, reward=args.reward)
        setup_s = time.perf_counter() - started
    except MsdmError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    rng = np.random.default_rng(0)
    steps, resets, pushes = [], [], 0
    for episode in range(args.episodes):
        kept = dict(SPENT)  # The reset's own rendering and offers are not a step's.
        started = time.perf_counter()
        _, info = env.reset(seed=episode)
        resets.append(time.perf_counter() - started)
        SPENT.clear()
        SPENT.update(kept)
        done = False
        while not done:
            mask = info["action_mask"]
            offered = np.flatnonzero(mask[env.num_views:]) + env.num_views
            push = offered.size and rng.random() < args.push_share
            action = int(rng.choice(offered if push else np.flatnonzero(mask[:env.num_views])))
            pushes += bool(push)
            started = time.perf_counter()
            _, _, terminated, truncated, info = env.step(action)
            steps.append(time.perf_counter() - started)
            done = terminated or truncated
        print(f"episode {episode}: {len(steps)} steps so far", file=sys.stderr)
    env.close()
    total = sum(steps)
    parts = {k: v / total for k, v in SPENT.items()}
    parts["rest"] = 1.0 - sum(parts.values())
    result = {"scenario": args.scenario_name, "scenes": args.scenes, "budget": args.budget,
              "reward": args.reward, "episodes": args.episodes, "steps": len(steps),
              "pushes": pushes, "setup_s": setup_s, "median_reset_s": statistics.median(resets),
              "steps_per_s": len(steps) / total, "median_step_s": statistics.median(steps),
              "share_of_step_time": parts,
              "note": "setup loads the models (no view rays: the environment scores no view)"}
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
