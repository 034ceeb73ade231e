"""Train a masked PPO agent in ``msdm/ShelfMapping-v0`` on the CPU, then evaluate it against
random and msm on a handful of hard scenes with ``msdm evaluate``.

Needs the ``rl`` extra (Stable-Baselines3 and sb3-contrib's ``MaskablePPO``)::

    pip install -e ".[rl]"
    python examples/train_ppo.py --timesteps 2000 --out runs/ppo   # from the repository root

Writes ``OUT/policy.zip`` (the model), ``OUT/learning_curve.png`` (episode return per
episode, and its running mean), ``OUT/training.json`` and ``OUT/evaluation.jsonl`` with
the report in ``OUT/report/``. Training runs on the hard *tuning* scenes, evaluation on the
first ``--eval-scenes`` hard *evaluation* scenes (never trained on). The policy's features:
a small CNN over the belief's 2.5D channels (occupancy, uncertainty, semantics stacked) and
an MLP over the rest (:class:`BeliefExtractor`).

``load_policy(path)`` is what a batch's ``learned_policy: examples/train_ppo.py:load_policy``
calls: it returns ``act(observation, action_mask) -> action`` over the saved model.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch
from torch import nn

try:
    import gymnasium
    from sb3_contrib import MaskablePPO
    from sb3_contrib.common.wrappers import ActionMasker
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
except ImportError as error:  # pragma: no cover - the optional extra
    if __name__ == "__main__":
        sys.exit(f"error: this example needs the rl extra (pip install -e \".[rl]\"): {error}")
    raise

import msdm_drake.gym  # noqa: F401,E402  (registers msdm/ShelfMapping-v0)

GRIDDED = ("occupancy", "uncertainty", "semantics")


class BeliefExtractor(BaseFeaturesExtractor):
    """Features of the environment's observation: a CNN over the stacked 2.5D channels
    (B + B + 15, X, Y) and a linear layer over the views, pushes, joints and step."""

    def __init__(self, observation_space: gymnasium.spaces.Dict, features: int = 128):
        super().__init__(observation_space, features)
        channels = sum(observation_space[k].shape[0] for k in GRIDDED)
        self.cnn = nn.Sequential(
            nn.Conv2d(channels, 32, 5, stride=2, padding=2), nn.ReLU(),
            nn.Conv2d(32, 32, 3, stride=2, padding=1), nn.ReLU(),
            nn.AdaptiveAvgPool2d((4, 4)), nn.Flatten())
        rest = sum(int(np.prod(s.shape)) for k, s in observation_space.spaces.items()
                   if k not in GRIDDED)
        self.rest = nn.Sequential(nn.Linear(rest, 64), nn.ReLU())
        self.head = nn.Sequential(nn.Linear(32 * 16 + 64, features), nn.ReLU())

    def forward(self, observations: dict) -> torch.Tensor:
        grid = torch.cat([observations[k] for k in GRIDDED], dim=1)
        rest = torch.cat([observations[k].flatten(1) for k in sorted(observations)
                          if k not in GRIDDED], dim=1)
        return self.head(torch.cat([self.cnn(grid), self.rest(rest)], dim=1))


class Progress(BaseCallback):
    """A tqdm progress bar over the timesteps, and each finished episode's return."""

    def __init__(self, total: int):
        super().__init__()
        self.total, self.returns, self.bar = total, [], None

    def _on_training_start(self) -> None:
        from tqdm import tqdm

        self.bar = tqdm(total=self.total, unit="step", desc="train")

    def _on_step(self) -> bool:
        self.bar.update(1)
        for info in self.locals.get("infos", []):
            if "episode" in info:
                self.returns.append(float(info["episode"]["r"]))
                self.bar.set_postfix(episodes=len(self.returns),
                                     last_return=f"{self.returns[-1]:.3f}")
        return True

    def _on_training_end(self) -> None:
        self.bar.close()


def make_env(scenes: str, budget: int, scenario_name: str, scenario_file: str = ""):
    env = gymnasium.make("msdm/ShelfMapping-v0", scenes=scenes, budget=budget,
                         scenario_name=scenario_name, scenario_file=scenario_file)
    return ActionMasker(Monitor(env), lambda e: e.unwrapped.action_masks())


def load_policy(path: str = "runs/ppo/policy.zip"):
    """``act(observation, action_mask) -> action`` of the saved model at ``path``."""
    model = MaskablePPO.load(path, device="cpu")

    def act(observation: dict, action_mask: np.ndarray) -> int:
        action, _ = model.predict(observation, action_masks=action_mask, deterministic=True)
        return int(action)

    return act


def learning_curve(returns: list[float], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 3.5))
    episodes = np.arange(1, len(returns) + 1)
    ax.plot(episodes, returns, "o", ms=3, alpha=0.5, label="episode return")
    window = max(1, min(10, len(returns)))
    if returns:
        mean = np.convolve(returns, np.ones(window) / window, mode="valid")
        ax.plot(episodes[window - 1:], mean, "-", label=f"running mean ({window})")
    ax.set_xlabel("episode")
    ax.set_ylabel("return (occupancy IoU gained)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def evaluate(out: Path, policy: Path, scenes: int, budget: int, scenario_name: str,
             scenario_file: str = "") -> dict:
    from msdm_drake.eval.batch import run_batch
    from msdm_drake.eval.batch_config import load_batch
    from msdm_drake.eval.report import make_report

    folder = Path("experiments/scenes/hard_eval")
    files = sorted(folder.glob("*.yaml"))[:scenes]
    config = out / "evaluation.yaml"
    config.write_text(
        f"results: {out / 'evaluation.jsonl'}\nscenario_name: {scenario_name}\n"
        f"scenario_file: '{scenario_file}'\n"
        f"budgets: [{budget}]\nrepeats: 1\nscene_sets:\n  - name: hard\n    files:\n"
        + "".join(f"      - {f}\n" for f in files)
        + "agents:\n  - name: random\n  - name: msm\n  - name: ppo\n"
          f"    learned_policy: {Path(__file__).resolve()}:load_policy\n"
          f"    learned_policy_argument: {policy}\n")
    run_batch(load_batch(config), resume=True, progress=True)
    summary = make_report([out / "evaluation.jsonl"], out / "report")
    return {agent: summary["fig3"]["hard"][agent][budget]["occ_iou"]
            for agent in ("random", "msm", "ppo")}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timesteps", type=int, default=2000)
    parser.add_argument("--budget", type=int, default=10)
    parser.add_argument("--scenario-name", default="default")
    parser.add_argument("--scenario-file", default="")
    parser.add_argument("--train-scenes", default="experiments/scenes/hard_tune")
    parser.add_argument("--eval-scenes", type=int, default=4)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=Path("runs/ppo"))
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(1)
    started = time.perf_counter()
    env = make_env(args.train_scenes, args.budget, args.scenario_name, args.scenario_file)
    model = MaskablePPO("MultiInputPolicy", env, n_steps=min(256, args.timesteps),
                        batch_size=64, n_epochs=4, learning_rate=3e-4, gamma=0.99,
                        seed=args.seed, device="cpu", verbose=0,
                        policy_kwargs={"features_extractor_class": BeliefExtractor})
    progress = Progress(args.timesteps)
    model.learn(args.timesteps, callback=progress)
    env.close()
    policy = args.out / "policy.zip"
    model.save(policy)
    train_s = time.perf_counter() - started
    learning_curve(progress.returns, args.out / "learning_curve.png")
    iou = evaluate(args.out, policy.resolve(), args.eval_scenes, args.budget,
                   args.scenario_name, args.scenario_file)
    result = {"timesteps": args.timesteps, "episodes": len(progress.returns),
              "returns": progress.returns, "train_s": train_s,
              "total_s": time.perf_counter() - started,
              "occ_iou_at_budget": {a: s["mean"] for a, s in iou.items()}}
    (args.out / "training.json").write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps({k: v for k, v in result.items() if k != "returns"}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
