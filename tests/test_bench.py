"""``msdm bench``: its pieces at 2 cm with few views and repeats, the JSON it writes, and the
reference information gain against the vectorised one. The OctoMap parts are skipped when
``octomap-python`` (the ``bench`` extra) is not installed."""

import dataclasses
import json

import numpy as np
import pytest
import torch

from msdm_drake import cli
from msdm_drake.eval import bench
from msdm_drake.eval.bench_report import write_bench
from msdm_drake.eval.episode import locate
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.push_model import PushModel
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.scene.station import StationConfig
from msdm_drake.systems.episode_diagram import load_episode_config

GRID = VoxelGrid(0.02)


@pytest.fixture(scope="module")
def recording():
    return bench.record_frames(bench.WALL_SCENE, 2, StationConfig())


def test_record_frames_and_views(recording):
    assert len(recording.frames) == 2 and recording.scene == "hc_00_wall"  # WALL_SCENE
    assert recording.frames[0].depth.shape == (480, 640)
    assert len(bench.view_poses(recording.views, 4, 0)) == 4
    extra = bench.view_poses(recording.views, len(recording.views) + 3, 0)
    assert len(extra) == len(recording.views) + 3
    assert all(np.allclose(T[:3, :3].T @ T[:3, :3], np.eye(3)) for T in extra)
    assert not np.allclose(extra[-1], extra[2])  # a jittered copy, not the view itself


def test_naive_integration_figures(recording):
    result = bench.bench_integration(GRID, recording.frames[0], repeats=1, octomap=False)
    assert result["pixels"] == 640 * 480 and result["naive_s"] > 0
    assert result["naive_end_point_s"] > 0 and "octomap_s" not in result


def test_octomap_side_by_side(recording):
    pytest.importorskip("octomap")
    result = bench.bench_integration(GRID, recording.frames[0], repeats=1)
    assert result["octomap_s"] > 0 and result["ratio"] == pytest.approx(
        result["octomap_s"] / result["naive_end_point_s"])
    assert result["ratio_surface_band"] == pytest.approx(result["octomap_s"] / result["naive_s"])
    same_rule = result["occupied"]  # OctoMap's own sensor model: the same voxels
    assert same_rule["iou"] >= 0.99 and same_rule["ours"] > 0
    band = result["occupied_surface_band"]
    assert 0 < band["iou"] <= band["within_one_voxel"] <= 1
    assert band["ours"] > 0 and band["theirs"] == same_rule["theirs"]


def test_reference_and_vectorised_information_gain_agree(recording):
    p = np.random.default_rng(0).beta(0.5, 0.5, GRID.shape)
    poses = bench.view_poses(recording.views, 3, 0)
    result = bench.bench_information_gain(GRID, poses, p, k=2, repeats=1,
                                          device=torch.device("cpu"), reference=True,
                                          reference_pair_views=3)
    assert result["views"] == 3 and result["steps"] > 0 and result["batch_k"] == 2
    for key in ("build_s", "views_s", "pairs_s", "batch_s"):
        assert result[key] > 0
    reference = result["reference"]
    assert reference["pairs_measured"] == 3
    assert reference["max_rel_diff"] < 1e-5
    assert reference["views_ratio"] > 1  # the loop is slower


def test_push_execution_figures(recording):
    belief = bench.belief_of(GRID, recording.frames, bench.load_models(GRID, "", "", 0))
    q = recording.views.q[recording.frames[-1].view]
    result = bench.bench_push_execution(bench.WALL_SCENE, StationConfig(), GRID, belief, q, k=6,
                                         count=2, seed=0)
    assert result["pushes"] == len(result["runs"]) >= 1
    for run in result["runs"]:
        assert run["completed"] and run["sim_s"] > 1.0 and run["wall_s"] > 0
        assert 0 <= run["simulated_objects"] <= run["objects"] == 5  # hc_00_wall
    assert result["max_wall_s"] == max(r["wall_s"] for r in result["runs"])


def test_the_decision_is_timed_at_the_scenario_s_first_push_step_with_its_k(recording):
    """A scenario that pushes from step 3 after a view: the decision is timed there, with the
    frames' views taken, so its push stages run (K = the scenario's, not the stage tables')."""
    scenario = load_episode_config(None, "tall_compartment")
    scenario.voxel_size = GRID.voxel_size
    rules = dataclasses.replace(scenario.policy.push_rules, first_push_step=3,
                                views_before_push=1, max_moved_objects=0)
    scenario.policy = dataclasses.replace(scenario.policy, k_pushes=3, push_rules=rules,
                                          ray_stride=32)
    models = bench.load_models(GRID, "", "", 0)
    belief = bench.belief_of(GRID, recording.frames, models)
    q = recording.views.q[recording.frames[-1].view]
    taken = [f.view for f in recording.frames]
    result = bench.bench_decision(GRID, recording.views, models, belief, q, 1, 0, scenario,
                                  "cpu", taken)
    assert (result["k"], result["step"]) == (3, 3)
    assert result["stages_s"]["push_sampling"] > 0 and result["stages_s"]["push_ig"] >= 0


def test_cuda_without_a_gpu_is_a_clear_error(capsys):
    if torch.cuda.is_available():
        pytest.skip("a CUDA GPU is visible")
    assert cli.main(["bench", "--device", "cuda", "--episode-budget", "0"]) == 2
    err = capsys.readouterr().err
    assert "no CUDA GPU" in err and "Traceback" not in err


def test_a_voxel_size_that_does_not_divide_the_scenario_s_compartment_is_a_clear_error(capsys):
    assert cli.main(["bench", "--scenario-name", "authors", "--voxel", "0.02",
                     "--episode-budget", "0"]) == 2
    err = capsys.readouterr().err
    assert "authors" in err and "0.02" in err and "Traceback" not in err


def test_run_bench_writes_the_schema(tmp_path):
    pytest.importorskip("octomap")
    config = bench.BenchConfig(voxel_sizes=[0.02], view_counts=[2], headline_voxel=0.02,
                               headline_views=2, k_pushes=2, repeats=1, slow_repeats=1,
                               frames=1, reference_pair_views=2, episode_budget=0,
                               scenario_name="tall_compartment")
    result = bench.run_bench(config)
    files = write_bench(result, tmp_path)
    loaded = json.loads(files["json"].read_text())
    assert loaded["format"] == bench.FORMAT
    assert {"machine", "config", "scene", "frames", "headline", "scaling", "peak_memory_mb",
            "wall_s"} <= set(loaded)
    head = loaded["headline"]
    assert {"integration", "information_gain", "networks", "pushes", "decision",
            "targets"} <= set(head)
    assert "total" in head["decision"]["stages_s"]
    assert head["push_execution"]["pushes"] == len(head["push_execution"]["runs"]) <= 1
    assert [t["target"] for t in head["targets"]][:2] == [
        "naive integration speed-up over OctoMap", "occupied-set IoU with OctoMap"]
    assert all(isinstance(t["met"], bool) for t in head["targets"])
    row = loaded["scaling"][0]
    assert row["voxel_size"] == 0.02 and row["networks"]["weights"].startswith("random")
    assert files["plot"].stat().st_size > 0
    assert "| Target |" in files["markdown"].read_text()


def test_the_timed_episode_runs_on_its_own_scene(tmp_path):
    episode = tmp_path / "episode.yaml"
    episode.write_text("default:\n  voxel_size: 0.02\n")
    models = bench.load_models(GRID, "models/completion.pt", "models/push.pt", 0)
    assert bench.BenchConfig().episode_scene == bench.DEMO_SCENE != bench.BenchConfig().scene
    result = bench.bench_episode(bench.DEMO_SCENE, 1, 0, models,
                                 load_episode_config(str(episode)), "cpu", kinematic_views=True)
    assert result["scene"] == "hc_16_corner" and result["steps"] == 1
    assert result["weights"].startswith("random") and result["wall_s"] > 0


def test_random_weights_keep_the_shipped_architecture_prior_included():
    models = bench.load_models(GRID, "models/completion.pt", "models/push.pt", 0)
    shipped_push = PushModel.load(locate("models/push.pt", "weights")).net.config
    shipped_completion = CompletionModel.load(locate("models/completion.pt", "weights")).net.config
    assert models.push.net.config.prior == shipped_push.prior == "planar"
    assert models.completion.net.config.evidence_residual == shipped_completion.evidence_residual


@pytest.mark.parametrize("plan_pushes", [False, True])
def test_decision_benchmark_with_and_without_push_planning(plan_pushes):
    """``plan_pushes`` is the benchmark's argument (not a policy setting): without it the
    policy has no push planner and plans nothing."""
    result = bench.benchmark_decision(voxel_size=0.04, k=2, repeats=1, stride=32,
                                      lazy_planning=True, plan_pushes=plan_pushes)
    assert result["plan_pushes"] is plan_pushes and result["total_s"] > 0
    assert result["actions"][0] in ("view", "push")
    if not plan_pushes:
        assert result["push_planning_s"] < 0.5  # straight-line sweeps only, no plans
