"""Write your own policy: "nearest unvisited view", run in the episode Diagram.

A policy is any object with the members of :class:`msdm_drake.planning.actions.Policy`:
``name``, ``uses_completion``, ``reset(seed)``, ``decide(belief, q, step, info, steps_left)``,
``observe(executed)``, ``last_push(...)``, and ``memory()`` / ``restore(memory)``.
``PlannerSystem`` calls ``decide`` at each step, moves the arm to the chosen view, lets
``BeliefSystem`` integrate the wrist camera's images there, and then tells the policy what was
executed with ``observe``. What the policy remembers between calls (here: the views visited)
is a :class:`~msdm_drake.planning.actions.PolicyMemory` value that the planner keeps in its
Drake Context: it restores it into the policy before each call and takes it back after.

This one never pushes: it takes the not yet visited candidate view whose joint configuration
is nearest the arm's current one (largest joint difference, rad: the slowest joint sets the
duration of a synchronized move). A ready policy handed to ``run_episode`` gets no completion
model, so its views are integrated with the naive Beta/Dirichlet update
(``uses_completion = False``).

    python examples/own_policy.py                  # the demo scene, 2 cm grid, budget 3
    python examples/own_policy.py --budget 5 --voxel 0.01
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from msdm_drake.eval.episode import run_episode
from msdm_drake.mapping.belief import Belief
from msdm_drake.planning.actions import DecisionInfo, PolicyMemory, PushAction, ViewAction
from msdm_drake.scene.views import CandidateViews, load_views
from msdm_drake.systems.episode_diagram import EpisodeConfig

#: The demo scene (``msdm demo``): a corner scene of the handcrafted set.
DEMO_SCENE = (Path(__file__).resolve().parents[1]
              / "experiments" / "scenes" / "handcrafted" / "hc_16_corner.yaml")


class NearestViewPolicy:
    """Takes the unvisited candidate view nearest the arm in joint space; never pushes."""

    name = "nearest_view"
    uses_completion = False  # Naive update: run_episode gives a ready policy no v_o.

    def __init__(self, views: CandidateViews):
        self.views = views
        self.reset(0)

    def reset(self, seed: int) -> None:
        """Starts an episode (this policy draws nothing at random; the seed is only kept)."""
        self.seed = int(seed)
        self.visited: set[int] = set()
        self.current: int | None = None

    def decide(self, belief: Belief, q: np.ndarray, step: int, info: DecisionInfo,
               steps_left: int | None = None) -> ViewAction:
        started = time.perf_counter()
        candidates = [k for k in range(len(self.views)) if k not in self.visited]
        if not candidates:  # Every view visited: any view but the one the camera is at.
            candidates = [k for k in range(len(self.views)) if k != self.current] or [0]
        distance = [float(np.max(np.abs(self.views.q[k] - np.asarray(q, float))))
                    for k in candidates]
        best = int(np.argmin(distance))  # Ties: the lowest view index.
        view = candidates[best]
        info.timings["total"] = time.perf_counter() - started
        info.values.update(view=float(view), joint_distance=distance[best])
        return ViewAction(view)

    def observe(self, executed: ViewAction | PushAction) -> None:
        if isinstance(executed, PushAction):  # The scene changed: every view is new again.
            self.visited.clear()
            self.current = None
        else:
            self.visited.add(executed.view)
            self.current = executed.view

    def last_push(self, belief: Belief, q: np.ndarray, step: int, info: DecisionInfo,
                  steps_left: int | None = None) -> PushAction | None:
        return None  # Never pushes instead of stopping.

    def memory(self) -> PolicyMemory:
        return PolicyMemory(seed=self.seed, rng_state={}, spent=frozenset(self.visited),
                            current=self.current, pushes_in_a_row=0, pushes_executed=0)

    def restore(self, memory: PolicyMemory) -> None:
        self.seed = int(memory.seed)
        self.visited = set(memory.spent)
        self.current = memory.current


def quick_config(voxel_size: float = 0.02) -> EpisodeConfig:
    """The default scenario on a coarser grid (2 cm: 40 x 20 x 20 voxels)."""
    return EpisodeConfig(voxel_size=voxel_size)


def run(budget: int = 3, voxel_size: float = 0.02, seed: int = 0,
        scene: str | Path = DEMO_SCENE) -> dict:
    """One episode of :class:`NearestViewPolicy` on ``scene``, view moves at the joints' full
    velocity limits (``kinematic_views``); the episode record."""
    config = quick_config(voxel_size)
    views = load_views(config.station.placement, config.station.views)
    policy = NearestViewPolicy(views)
    return run_episode(scene, policy, budget=budget, seed=seed, config=config,
                       kinematic_views=True)


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--budget", type=int, default=3, help="actions (views)")
    parser.add_argument("--voxel", type=float, default=0.02, help="voxel size, m")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--scene", default=DEMO_SCENE, help="scene file (msdm-scene/1)")
    args = parser.parse_args(argv)
    record = run(args.budget, args.voxel, args.seed, args.scene)
    for step in record["steps"]:
        print(f"step {step['t']}: view {step['view']:2d}  occ IoU {step['occ_iou']:.3f}  "
              f"sem mIoU {step['sem_miou']:.3f}  occ ECE {step['occ_ece']:.4f}  "
              f"sem mECE {step['sem_mece']:.4f}")
    final = {k: record["final"][k] for k in
             ("occ_iou", "sem_miou", "occ_ece", "sem_mece", "completion", "steps", "stop")}
    print("final:", json.dumps(final))
    return record


if __name__ == "__main__":
    main()
