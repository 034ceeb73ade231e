"""The examples: own_policy.py (a policy of one's own runs through run_episode; README,
"Writing your own policy") and train_ppo.py (PPO in the Gymnasium environment, then
evaluated as a learned agent). 2 cm grid, fast view moves, small budgets."""

import importlib.util
import json
import math
from pathlib import Path

import numpy as np
import pytest

from msdm_drake.planning.actions import DecisionInfo, ViewAction
from msdm_drake.scene.robot import Q_HOME

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "own_policy.py"
METRICS = ("occ_iou", "sem_miou", "occ_ece", "sem_mece", "completion")


@pytest.fixture(scope="module")
def example():
    spec = importlib.util.spec_from_file_location("own_policy_example", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def views(example):
    from msdm_drake.scene.views import load_views
    config = example.quick_config()
    return load_views(config.station.placement, config.station.views)


def test_policy_takes_the_nearest_unvisited_view(example, views):
    policy = example.NearestViewPolicy(views)
    policy.reset(0)
    distance = np.max(np.abs(views.q - Q_HOME), axis=1)
    first = policy.decide(None, Q_HOME, 0, DecisionInfo())
    assert isinstance(first, ViewAction) and first.view == int(np.argmin(distance))
    policy.observe(first)
    second = policy.decide(None, views.q[first.view], 1, DecisionInfo())
    distance = np.max(np.abs(views.q - views.q[first.view]), axis=1)
    distance[first.view] = np.inf
    assert second.view == int(np.argmin(distance))
    assert policy.last_push(None, Q_HOME, 2, DecisionInfo()) is None
    # What it remembers survives a round trip through its memory (the planner's Context).
    policy.observe(second)
    other = example.NearestViewPolicy(views)
    other.restore(policy.memory())
    q = views.q[second.view]
    assert other.decide(None, q, 2, DecisionInfo()).view == policy.decide(
        None, q, 2, DecisionInfo()).view
    assert other.memory().spent == {first.view, second.view}


def test_example_episode_record(example, views, capsys):
    record = example.main(["--budget", "2"])
    out = capsys.readouterr().out
    assert "final:" in out
    assert record["agent"] == "nearest_view" and record["budget"] == 2
    steps = record["steps"]
    assert [s["t"] for s in steps] == [1, 2] and all(s["action"] == "view" for s in steps)
    seen = [s["view"] for s in steps]
    assert len(set(seen)) == 2 and all(0 <= v < len(views) for v in seen)
    # The first view is the one nearest the arm's home configuration.
    assert seen[0] == int(np.argmin(np.max(np.abs(views.q - Q_HOME), axis=1)))
    final = record["final"]
    assert (final["steps"], final["pushes"], final["stop"]) == (2, 0, "budget")
    for key in METRICS:
        assert all(math.isfinite(s[key]) for s in steps), key
        assert math.isfinite(final[key]), key
    assert 0.0 <= final["occ_iou"] <= 1.0 and 0.0 <= final["occ_ece"] <= 1.0
    assert final["occ_iou"] > 0.0  # Two views of the demo scene see some of its objects.


def test_the_ppo_example_trains_plots_and_evaluates(tmp_path, monkeypatch, request):
    """examples/train_ppo.py end to end on the 2 cm grid with small untrained models: a few
    PPO steps, the learning curve, the saved policy evaluated beside random and msm."""
    pytest.importorskip("sb3_contrib", reason="the rl extra is not installed")
    from msdm_drake.learning.completion_model import CompletionModel
    from msdm_drake.learning.push_model import PushModel
    from msdm_drake.mapping.grid import VoxelGrid

    grid = VoxelGrid(0.02)
    CompletionModel.create(grid, base_channels=4, levels=2).save(tmp_path / "c.pt", {})
    PushModel.create(grid).save(tmp_path / "p.pt", {})
    scenarios = tmp_path / "scenarios.yaml"
    scenarios.write_text(f"default:\n  voxel_size: 0.02\n  completion_weights: {tmp_path}/c.pt"
                         f"\n  push_weights: {tmp_path}/p.pt\n")
    monkeypatch.chdir(request.config.rootpath)
    spec = importlib.util.spec_from_file_location("train_ppo_example",
                                                  EXAMPLE.with_name("train_ppo.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    out = tmp_path / "ppo"
    assert module.main(["--scenario-file", str(scenarios), "--timesteps", "16", "--budget",
                        "2", "--eval-scenes", "1", "--train-scenes",
                        "experiments/scenes/handcrafted", "--out", str(out)]) == 0
    assert (out / "policy.zip").is_file()
    assert (out / "learning_curve.png").read_bytes()[:4] == b"\x89PNG"
    result = json.loads((out / "training.json").read_text())
    assert result["episodes"] == 8 and set(result["occ_iou_at_budget"]) == {"random", "msm",
                                                                             "ppo"}
