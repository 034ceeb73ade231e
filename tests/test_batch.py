"""Evaluation batches: configs, the budget-5-from-budget-10 shortcut, durable results, resume
after kill -9, failing episodes, local worker processes and Ray. Tiny: 2 cm grid, one- or
two-object scenes, budgets 1-3, fast view moves."""

import dataclasses
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from records import untimed_steps

from msdm_drake.cli import main
from msdm_drake.errors import MsdmError
from msdm_drake.eval.batch import (
    derivable,
    derive_record,
    expected_keys,
    plan_tasks,
    reliability_summary,
    run_batch,
    scenario_differences,
)
from msdm_drake.eval.batch_config import load_batch
from msdm_drake.eval.episode import run_episode
from msdm_drake.eval.results import ResultsWriter, TailRepair, read_results, record_key
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.push_model import PushModel
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.policy_config import PushRules
from msdm_drake.scene.scene_file import Scene, SceneObject, save_scene
from msdm_drake.systems.episode_diagram import (
    EpisodeConfig,
    load_episode_config,
    scenario_to_dict,
)

GRID = VoxelGrid(0.02)
SCENES = {
    "can": Scene((SceneObject("master_chef_can", (0.0, 0.14, 0.0)),), "can"),
    "box": Scene((SceneObject("cracker_box", (-0.2, 0.2, 0.0), (0, 0, 10)),), "box"),
}
REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def assets(tmp_path_factory):
    """Two scene files, tiny untrained completion and push models at 2 cm."""
    import torch

    root = tmp_path_factory.mktemp("assets")
    for name, scene in SCENES.items():
        save_scene(scene, root / "scenes" / f"{name}.yaml")
    torch.manual_seed(0)
    CompletionModel.create(GRID, base_channels=4, levels=2).save(root / "completion.pt",
                                                                 {"note": "untrained"})
    PushModel.create(GRID, base_channels=4, levels=2).save(root / "push.pt",
                                                           {"note": "untrained"})
    return root


def _config(tmp_path, assets, agents="  - name: random\n", budgets="[1, 2]", repeats=2,
            scenes=None, extra="") -> Path:
    """A batch on the 2 cm grid of the tall compartment (unless ``extra`` names a scenario)."""
    scenes = scenes or f"  - name: tiny\n    folder: {assets / 'scenes'}\n"
    if "scenario_name" not in extra:
        extra = f"scenario_name: tall_compartment\n{extra}"
    text = (f"results: {tmp_path / 'results.jsonl'}\nvoxel_size: 0.02\nkinematic_views: true\n"
            f"budgets: {budgets}\nrepeats: {repeats}\n{extra}scene_sets:\n{scenes}"
            f"agents:\n{agents}")
    tmp_path.mkdir(parents=True, exist_ok=True)
    path = tmp_path / "batch.yaml"
    path.write_text(text)
    return path


def _episode_config() -> EpisodeConfig:
    return EpisodeConfig(voxel_size=GRID.voxel_size)


# Configs.


def test_config_names_scene_sets_agents_budgets_and_repeats(tmp_path, assets):
    weights = assets / "completion.pt"
    agents = ("  - name: random\n  - name: msm\n"
              f"  - {{name: msm_plain, agent: msm, completion_weights: {weights}}}\n"
              "  - {name: rmc, repeats: 1}\n")
    # msm's default weights (models/completion.pt) may not exist: point the scenario at ours.
    scenario = tmp_path / "episode.yaml"
    scenario.write_text(f"mine:\n  completion_weights: {assets / 'completion.pt'}\n")
    path = _config(tmp_path, assets, agents, budgets="[5, 10]", repeats=3,
                   extra=f"scenario_file: {scenario}\nscenario_name: mine\n",
                   scenes=f"  - name: tiny\n    folder: {assets / 'scenes'}\n    limit: 1\n"
                          f"  - name: sampled\n    random: {{first_seed: 7, count: 2}}\n")
    batch = load_batch(path)
    assert [s.name for s in batch.scenes] == ["box", "random_7", "random_8"]
    assert {a.name: batch.seeds(a) for a in batch.agents} == {
        "random": [0, 1, 2], "msm": [0], "msm_plain": [0], "rmc": [0]}
    plain = next(a for a in batch.agents if a.name == "msm_plain")
    assert plain.policy == "msm" and plain.models["completion"]["evidential"] is True
    tasks = plan_tasks(batch)
    assert len(tasks) == 3 * (3 + 1 + 1 + 1)  # One run per seed: budget 5 read from 10.
    assert all(t.run_budget == 10 and t.budgets == (5, 10) for t in tasks)
    assert batch.episode_count() == 2 * len(tasks) == len(expected_keys(batch))
    done = {("box", "random", 10, 0)}
    again = [t for t in plan_tasks(batch, done) if (t.scene.name, t.agent, t.seed) ==
             ("box", "random", 0)]
    assert [(t.run_budget, t.budgets) for t in again] == [(5, (5,))]


@pytest.mark.parametrize("change, message", [
    (lambda t: t + "bogus: 1\n", "bogus"),
    (lambda t: t.replace("name: random", "name: teleport"), "unknown agent 'teleport'"),
    (lambda t: t + "  - name: random\n", "duplicate agent name 'random'"),
    (lambda t: t.replace("[1, 2]", "[0, 2]"), "budgets must be"),
    (lambda t: t.replace("folder: ", "folder: /nonexistent"), "does not exist"),
    (lambda t: t.replace("name: random", "name: msm\n    completion_weights: /nope.pt"),
     "/nope.pt does not exist"),
    (lambda t: t.replace("    folder:", "    random: {count: 1}\n    folder:"),
     "exactly one of random, folder or files"),
])
def test_config_errors_are_one_line_naming_the_problem(tmp_path, assets, change, message):
    path = _config(tmp_path, assets)
    path.write_text(change(path.read_text()))
    with pytest.raises(MsdmError, match=message.replace("(", r"\(")) as error:
        load_batch(path)
    assert "\n" not in str(error.value) and str(path) in str(error.value)


def test_evaluate_with_a_bad_config_exits_2_with_one_line(tmp_path, assets, capsys):
    path = _config(tmp_path, assets, agents="  - name: nope\n")
    assert main(["evaluate", "--config", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "unknown agent 'nope'" in err


def test_dry_run_prints_the_plan(tmp_path, assets, capsys):
    path = _config(tmp_path, assets, repeats=3)
    assert main(["evaluate", "--config", str(path), "--dry-run"]) == 0
    plan = json.loads(capsys.readouterr().out)
    assert plan["runs_to_do"] == 2 * 3 and plan["records"] == 2 * 3 * 2
    assert not (tmp_path / "results.jsonl").exists()


# Budget 5 from the first 5 steps of budget 10.


@pytest.mark.parametrize("agent, short", [("random", 2), ("rmc", 2), ("msm", 2),
                                          ("msdm", 3), ("vpp", 3)])
def test_a_shorter_budget_is_the_first_steps_of_a_longer_episode(assets, agent, short):
    """Budget ``short`` = the first ``short`` steps of budget ``short + 1`` (untrained
    models, K = 2 push candidates; msdm samples, plans and scores pushes from step 3 on, its
    untrained v_a makes them worth less than the views)."""
    import dataclasses

    config = _episode_config()
    config.completion_weights = str(assets / "completion.pt")
    config.push_weights = str(assets / "push.pt")
    config.policy = dataclasses.replace(config.policy, k_pushes=2,
                                        push_rules=PushRules(views_after_push=1))
    shorter = run_episode(SCENES["box"], agent, short, 1, config, kinematic_views=True)
    longer = run_episode(SCENES["box"], agent, short + 1, 1, config, kinematic_views=True)
    assert len(longer["steps"]) == short + 1 and len(shorter["steps"]) == short
    assert derivable(longer, short, 1)
    derived = derive_record(longer, short)
    assert derived["derived_from"] == short + 1 and derived["budget"] == short
    for steps in (longer["steps"][:short], derived["steps"]):
        a, b = untimed_steps(steps), untimed_steps(shorter["steps"])
        assert a[:-1] == b[:-1]
        # The last step: the same action and metrics; its decision values differ where the
        # longer episode weighed pushes that the shorter one's last step does not consider.
        for last in (a[-1], b[-1]):
            del last["decision"]
        assert a[-1] == b[-1]
    for key in ("occ_iou", "sem_miou", "occ_ece", "sem_mece", "completion"):
        assert derived["final"][key] == pytest.approx(shorter["final"][key], abs=1e-9)
    for key in ("pushes", "steps", "failed_pushes", "stop"):
        assert derived["final"][key] == shorter["final"][key]
    if agent == "msdm":
        assert longer["steps"][2]["decision"]["values"]["push_candidates"] > 0


def _record(n_steps, budget, stop, error=None):
    steps = [{"t": t, "action": "view", "view": t, "occ_iou": t / 10, "sem_miou": 0.1,
              "occ_ece": 0.1, "sem_mece": 0.1, "completion": t / 20, "decision_s": 0.1,
              "sim_time": float(t)} for t in range(1, n_steps + 1)]
    final = {**{k: steps[-1][k] for k in ("occ_iou", "sem_miou", "occ_ece", "sem_mece",
                                           "completion")},
             "pushes": 0, "steps": n_steps, "failed_pushes": 0, "stop": stop,
             "sim_time": float(n_steps), "wall_s": 2.0 * n_steps, "reliability": {"bins": 10}}
    if error:
        final["error"] = error
    return {"scene": "s", "agent": "a", "budget": budget, "seed": 0, "steps": steps,
            "final": final}


def test_derived_records_follow_the_stopping_rule():
    early = derive_record(_record(3, 10, "completion"), 5)  # Stopped before step 5: same.
    assert early["final"]["stop"] == "completion" and len(early["steps"]) == 3
    assert early["final"]["reliability"] == {"bins": 10}
    cut = derive_record(_record(8, 10, "error: no motion to view 9", "error: x"), 5)
    assert cut["final"]["stop"] == "budget" and "error" not in cut["final"]
    assert cut["final"]["occ_iou"] == 0.5 and cut["final"]["steps"] == 5
    assert "reliability" not in cut["final"] and cut["final"]["wall_s"] == pytest.approx(10.0)
    exact = derive_record(_record(5, 10, "completion"), 5)  # Budget checked first.
    assert exact["final"]["stop"] == "budget" and exact["final"]["reliability"]
    with pytest.raises(ValueError):
        derive_record(_record(5, 5, "budget"), 10)


def test_a_push_the_shorter_budget_would_not_take_is_not_derived():
    record = _record(8, 10, "budget")
    record["steps"][4]["action"] = "push"  # Step 5: with budget 5 it would have looked.
    assert not derivable(record, 5, 1)
    assert derivable(record, 4, 1) and derivable(record, 6, 1) and derivable(record, 10, 1)
    # With 3 views needed after a push: budgets 5, 6 and 7 would not push at step 5.
    assert [b for b in range(1, 11) if not derivable(record, b, 3)] == [5, 6, 7]
    assert derivable(_record(3, 10, "completion"), 5, 3)  # Stopped before step 5.


def test_reliability_summary_bins_match_the_metrics():
    import numpy as np

    from msdm_drake.mapping.metrics import reliability_bins

    rng = np.random.default_rng(0)
    alpha = rng.uniform(0.1, 5, (4, 3, 2)).astype(np.float32)
    beta = rng.uniform(0.1, 5, (4, 3, 2)).astype(np.float32)
    gt = rng.random((4, 3, 2)) > 0.5
    sem = rng.uniform(0.5, 3, (4, 3, 15)).astype(np.float32)
    gt_sem = rng.integers(0, 3, (4, 3))
    summary = reliability_summary(alpha, beta, sem, gt, gt_sem)
    bins = reliability_bins(alpha / (alpha + beta), gt)
    assert summary["occ"]["count"] == bins.count.tolist()
    assert sum(summary["sem"]["count"]) == 4 * 3 * len(np.unique(gt_sem))


# Results files.


def test_appends_are_whole_lines_and_a_torn_tail_is_cut(tmp_path):
    path = tmp_path / "r.jsonl"
    with ResultsWriter(path) as w:
        w.append([{"scene": "a", "agent": "x", "budget": 1, "seed": 0, "v": float("nan")}])
        w.append([{"scene": "b", "agent": "x", "budget": 1, "seed": 0},
                  {"scene": "b", "agent": "x", "budget": 2, "seed": 0}])
        with pytest.raises(MsdmError, match="another process"):
            ResultsWriter(path).open()
    with open(path, "ab") as f:
        f.write(b'{"scene": "c", "agent": "x", "bud')  # A writer killed mid-line.
    assert [record_key(r) for r in read_results(path).records] == [
        ("a", "x", 1, 0), ("b", "x", 1, 0), ("b", "x", 2, 0)]
    assert read_results(path).bad_lines == [4]
    assert read_results(path).records[0]["v"] is None  # Strict JSON: no NaN.
    with ResultsWriter(path) as w:
        assert w.tail.cut_bytes == len(b'{"scene": "c", "agent": "x", "bud')
        assert not w.tail.newline_added
        w.append([{"scene": "c", "agent": "x", "budget": 1, "seed": 0}])
    assert len(read_results(path).records) == 4 and not read_results(path).bad_lines
    with ResultsWriter(path) as w:
        assert w.tail == TailRepair()


def test_a_complete_last_record_without_its_newline_is_kept(tmp_path):
    path = tmp_path / "r.jsonl"
    path.write_text('{"scene":"a","agent":"x","budget":1,"seed":0}\n'
                    '{"scene":"b","agent":"x","budget":1,"seed":0}')
    with ResultsWriter(path) as w:
        assert w.tail == TailRepair(newline_added=True)
        w.append([{"scene": "c", "agent": "x", "budget": 1, "seed": 0}])
    assert [r["scene"] for r in read_results(path).records] == ["a", "b", "c"]
    assert path.read_bytes().endswith(b"}\n")


def test_the_lock_is_on_the_file_so_every_name_of_it_is_refused(tmp_path):
    path = tmp_path / "r.jsonl"
    path.write_text('{"scene":"a","agent":"x","budget":1,"seed":0}\n')
    (tmp_path / "alias.jsonl").symlink_to(path)
    os.link(path, tmp_path / "hard.jsonl")
    (tmp_path / "sub").mkdir()
    with ResultsWriter(path):
        for other in ("alias.jsonl", "hard.jsonl", "sub/../r.jsonl"):
            with pytest.raises(MsdmError, match="another process is writing"):
                ResultsWriter(tmp_path / other).open()


def test_a_writer_refused_before_writing_leaves_no_empty_file(tmp_path):
    path = tmp_path / "new.jsonl"
    with ResultsWriter(path):
        assert path.exists()
    assert not path.exists()


def _evaluate(*args) -> int:
    return main(["evaluate", *map(str, args), "--no-progress"])


def test_cli_resume_keeps_a_newline_less_record_and_reruns_a_torn_one(tmp_path, assets,
                                                                      capsys):
    config = _config(tmp_path, assets, budgets="[1]", repeats=2)
    results = tmp_path / "results.jsonl"
    assert _evaluate("--config", config) == 0
    full = results.read_bytes()
    capsys.readouterr()
    results.write_bytes(full[:-1])  # Only the final newline removed (an editor, head -c).
    assert _evaluate("--config", config, "--resume") == 0
    out, err = capsys.readouterr()
    assert "0 runs, 0 records written; 4 records were already there" in out
    assert "kept it and added the newline" in err
    assert results.read_bytes() == full  # Every record kept, the newline back.
    last = full[:-1].rsplit(b"\n", 1)[1]
    results.write_bytes(full[:-1 - len(last) // 2])  # The last line cut in half.
    assert _evaluate("--config", config, "--resume") == 0
    out, err = capsys.readouterr()
    assert "1 runs, 1 records written; 3 records were already there" in out
    assert "cut a torn last line" in err and "its episode runs again" in err
    records = read_results(results).records
    keys = [record_key(r) for r in records]
    assert len(keys) == len(set(keys)) == 4 and not read_results(results).bad_lines
    assert untimed_steps(records[-1]["steps"]) == untimed_steps(json.loads(last)["steps"])


def test_cli_a_second_writer_through_a_symlink_exits_2_with_one_line(tmp_path, assets):
    config = _config(tmp_path, assets, budgets="[1]", repeats=3)
    results = tmp_path / "results.jsonl"
    alias = tmp_path / "alias.jsonl"
    alias.symlink_to(results)
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    first = subprocess.Popen([sys.executable, "-m", "msdm_drake.cli", "evaluate", "--config",
                              str(config), "--no-progress"], env=env, cwd=tmp_path,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 240
        while not results.exists() and first.poll() is None and time.monotonic() < deadline:
            time.sleep(0.01)
        assert first.poll() is None, first.communicate()[1][-2000:]
        second = subprocess.run([sys.executable, "-m", "msdm_drake.cli", "evaluate",
                                 "--config", str(config), "--out", str(alias), "--resume",
                                 "--no-progress"], env=env, cwd=tmp_path, capture_output=True,
                                text=True, timeout=240)
        out, err = first.communicate(timeout=240)
    finally:
        if first.poll() is None:
            first.kill()
    assert first.returncode == 0, err[-2000:]
    assert second.returncode == 2 and second.stderr.count("\n") == 1, second.stderr
    assert "another process is writing this results file" in second.stderr
    keys = [record_key(r) for r in read_results(results).records]
    assert len(keys) == len(set(keys)) == 6


# Batches.


def test_a_failing_episode_is_recorded_and_the_batch_goes_on(tmp_path, assets):
    broken = tmp_path / "broken.pt"
    broken.write_bytes(b"not a weights file")
    agents = (f"  - name: rmc_broken\n    agent: rmc\n    completion_weights: {broken}\n"
              f"    repeats: 1\n  - name: random\n    repeats: 1\n")
    path = _config(tmp_path, assets, agents, budgets="[1]")
    batch = load_batch(path)
    summary = run_batch(batch, progress=False)
    assert summary.runs == 4 and summary.failed_runs == 2
    records = read_results(batch.results).records
    assert len(records) == 4
    bad = [r for r in records if r["agent"] == "rmc_broken"]
    good = [r for r in records if r["agent"] == "random"]
    assert all(r["status"] == "failed" and "broken.pt" in r["error"] for r in bad)
    assert all(r["status"] == "ok" and r["final"]["steps"] == 1 for r in good)
    assert all(r["final"]["reliability"]["occ"]["count"] for r in good)
    with pytest.raises(MsdmError, match="--resume"):
        run_batch(load_batch(path), progress=False)
    again = run_batch(load_batch(path), resume=True, progress=False)
    assert again.runs == 0 and again.skipped_records == 4  # Failures count as finished ...
    retry = run_batch(load_batch(path), resume=True, retry_failed=True, progress=False)
    assert retry.runs == 2 and retry.failed_runs == 2      # ... unless retried.
    meta = json.loads((tmp_path / "results.meta.json").read_text())
    assert len(meta["sessions"]) == 3 and meta["sessions"][0]["runs"] == 4


def test_resume_refuses_another_scenario(tmp_path, assets):
    path = _config(tmp_path, assets, budgets="[1]", repeats=1,
                   scenes=f"  - name: tiny\n    files: [{assets / 'scenes' / 'can.yaml'}]\n")
    run_batch(load_batch(path), progress=False)
    path.write_text(path.read_text().replace("kinematic_views: true", "kinematic_views: false"))
    with pytest.raises(MsdmError, match="another episode scenario"):
        run_batch(load_batch(path), resume=True, progress=False)


def test_scenario_differences_name_every_setting_that_differs():
    stored = {"kinematic_views": True, "policy": {"gamma": 1.1, "gone": 1}}
    assert scenario_differences(stored, {"kinematic_views": True, "policy": {"gamma": 1.1}}) \
        == ["policy.gone"]
    assert scenario_differences(stored, {"kinematic_views": False,
                                         "policy": {"gamma": 0.9, "gone": 1, "new": 0}}) == [
        "kinematic_views", "policy.gamma", "policy.new"]


def test_resume_refuses_another_named_scenario(tmp_path, assets):
    path = _config(tmp_path, assets, budgets="[1]", repeats=1,
                   scenes=f"  - name: tiny\n    files: [{assets / 'scenes' / 'can.yaml'}]\n")
    run_batch(load_batch(path), progress=False)
    with pytest.raises(MsdmError, match="differs in policy.push_rules.max_moved_objects"):
        run_batch(load_batch(path, scenario_name="paper_pushes"), resume=True, progress=False)
    assert main(["evaluate", "--config", str(path), "--resume", "--no-progress",
                 "--scenario-name", "tall_compartment"]) == 0


def test_an_agent_may_run_in_a_scenario_of_its_own(tmp_path, assets):
    """``scenario_name`` on an agent: it runs in that scenario of the batch's file, the meta
    file records it, and a resume refuses the agent's scenario changed under it."""
    scenario = tmp_path / "episode.yaml"
    scenario.write_text("base: &base\n  voxel_size: 0.02\nother:\n  <<: *base\n"
                        "  policy: {gamma: 0.9}\n")
    agents = "  - name: random\n  - {name: random_other, agent: random, scenario_name: other}\n"
    path = _config(tmp_path, assets, agents, budgets="[1]", repeats=1,
                   extra=f"scenario_file: {scenario}\nscenario_name: base\n",
                   scenes=f"  - name: tiny\n    files: [{assets / 'scenes' / 'can.yaml'}]\n")
    batch = load_batch(path)
    gammas = {a.name: (a.scenario_name, a.episode_config.policy.gamma) for a in batch.agents}
    assert gammas == {"random": ("", 1.1), "random_other": ("other", 0.9)}
    assert run_batch(batch, progress=False).runs == 2
    meta = json.loads((tmp_path / "results.meta.json").read_text())
    assert meta["agents"]["random_other"]["scenario_name"] == "other"
    assert meta["agents"]["random_other"]["episode_config"]["policy"]["gamma"] == 0.9
    assert "episode_config" not in meta["agents"]["random"]
    scenario.write_text(scenario.read_text().replace("0.9", "0.8"))
    with pytest.raises(MsdmError, match="agent random_other ran in another scenario.*"
                                        "policy.gamma"):
        run_batch(load_batch(path), resume=True, progress=False)
    path.write_text(path.read_text().replace("scenario_name: other", "scenario_name: nope"))
    with pytest.raises(MsdmError, match=r"agents\[1\] \(random_other\): scenario: .*nope"):
        load_batch(path)


def test_changed_weights_are_refused_or_rerun_and_the_new_records_win(tmp_path, assets):
    import torch

    from msdm_drake.eval.results import latest_records

    agents = (f"  - name: rmc\n    completion_weights: {assets / 'completion.pt'}\n"
              f"  - name: random\n")
    scenes = f"  - name: tiny\n    files: [{assets / 'scenes' / 'can.yaml'}]\n"
    path = _config(tmp_path, assets, agents, budgets="[1]", repeats=1, scenes=scenes)
    run_batch(load_batch(path), progress=False)
    torch.manual_seed(1)
    retrained = tmp_path / "retrained.pt"
    CompletionModel.create(GRID, base_channels=4, levels=2).save(retrained, {"note": "new"})
    path.write_text(path.read_text().replace(str(assets / "completion.pt"), str(retrained)))
    with pytest.raises(MsdmError, match="rmc's completion weights changed.*--rerun-changed"):
        run_batch(load_batch(path), resume=True, progress=False)
    with pytest.raises(MsdmError, match="--rerun-changed needs --resume"):
        run_batch(load_batch(path), rerun_changed=True, progress=False)
    again = run_batch(load_batch(path), resume=True, rerun_changed=True, progress=False)
    assert again.runs == 1 and again.skipped_records == 1  # rmc again, random kept.
    records = read_results(tmp_path / "results.jsonl").records
    assert len(records) == 3  # The old rmc record stays, as history.
    latest = {r["agent"]: r for r in latest_records(records)}
    assert latest["rmc"]["models"]["completion"]["weights"] == str(retrained)
    # Done now: a plain resume (the meta names the new weights) runs nothing.
    assert run_batch(load_batch(path), resume=True, progress=False).runs == 0


def test_kill_9_mid_batch_then_resume_gives_exactly_the_expected_set(tmp_path, assets):
    path = _config(tmp_path, assets, budgets="[1, 2]", repeats=3,
                   scenes=f"  - name: tiny\n    files: [{assets / 'scenes' / 'can.yaml'}]\n")
    results = tmp_path / "results.jsonl"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    process = subprocess.Popen([sys.executable, "-m", "msdm_drake.cli", "evaluate", "--config",
                                str(path), "--no-progress"], env=env, cwd=REPO,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and process.poll() is None:
            if results.exists() and results.read_bytes().count(b"\n") >= 1:
                break
            time.sleep(0.02)
        assert process.poll() is None, process.stderr.read().decode()[-2000:]
        process.send_signal(signal.SIGKILL)
        process.wait(30)
    finally:
        if process.poll() is None:
            process.kill()
        process.stderr.close()
    batch = load_batch(path)
    expected = expected_keys(batch)
    before = read_results(results).records
    assert 2 <= len(before) < len(expected)  # One run (budgets 1 and 2) at least, not all.
    summary = run_batch(batch, resume=True, progress=False)
    records = read_results(results).records
    keys = [record_key(r) for r in records]
    assert len(keys) == len(set(keys)) == len(expected) and set(keys) == expected
    assert summary.runs == (len(expected) - len(before)) // 2
    assert all(r["status"] == "ok" for r in records)
    derived = [r for r in records if r["budget"] == 1]
    assert all(r["derived_from"] == 2 and len(r["steps"]) == 1 for r in derived)


def test_local_worker_processes_and_a_sampled_scene(tmp_path, assets):
    scenes = "  - name: sampled\n    random: {first_seed: 1000000, count: 1, objects: 2}\n"
    path = _config(tmp_path, assets, budgets="[1]", repeats=2, scenes=scenes)
    batch = load_batch(path)
    summary = run_batch(batch, workers=2, progress=False)
    assert summary.runs == 2 and summary.failed_runs == 0
    records = read_results(batch.results).records
    assert {record_key(r) for r in records} == expected_keys(batch)
    assert {r["scene"] for r in records} == {"random_1000000"}
    assert (tmp_path / "results.scenes" / "random_1000000.yaml").is_file()


def test_ray_backend_on_a_local_instance(tmp_path, assets):
    pytest.importorskip("ray", reason="Ray is not installed (pip install 'msdm_drake[ray]')")
    path = _config(tmp_path, assets, budgets="[1]", repeats=2,
                   scenes=f"  - name: tiny\n    files: [{assets / 'scenes' / 'can.yaml'}]\n")
    batch = load_batch(path)
    summary = run_batch(batch, backend="ray", workers=1, progress=False)
    assert summary.runs == 2 and summary.failed_runs == 0, summary.failures
    records = read_results(batch.results).records
    assert {record_key(r) for r in records} == expected_keys(batch)
    assert all(r["status"] == "ok" for r in records)


def test_ray_backend_missing_is_a_clear_error(tmp_path, assets, monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)
    path = _config(tmp_path, assets, budgets="[1]", repeats=1)
    with pytest.raises(MsdmError, match=r"msdm_drake\[ray\]"):
        run_batch(load_batch(path), backend="ray", progress=False)


def test_address_without_ray_is_refused(tmp_path, assets):
    path = _config(tmp_path, assets, budgets="[1]", repeats=1)
    with pytest.raises(MsdmError, match="--address is for the ray backend"):
        run_batch(load_batch(path), address="auto", progress=False)


def test_the_shipped_experiment_configs_follow_the_paper():
    from msdm_drake.config_files import load_config
    from msdm_drake.eval.batch_config import BatchConfig

    fig3 = load_config(REPO / "experiments" / "fig3.yaml", BatchConfig, defaults=BatchConfig())
    assert [a.name for a in fig3.agents] == ["random", "rmc", "msm", "msdm", "vpp"]
    assert (fig3.budgets, fig3.repeats, fig3.derive_budgets) == ([5, 10], 4, True)
    assert fig3.scene_sets[0].random.count == 100
    assert fig3.scene_sets[0].random.first_seed >= 500000  # Held out from the training seeds.
    assert len(list((REPO / fig3.scene_sets[1].folder).glob("*.yaml"))) == 26
    table1 = load_config(REPO / "experiments" / "table1.yaml", BatchConfig,
                         defaults=BatchConfig())
    assert [(a.policy, a.completion_weights) for a in table1.agents] == [
        ("msm", "models/completion.pt"), ("msm", "models/completion_plain.pt")]
    small = load_config(REPO / "experiments" / "small.yaml", BatchConfig, defaults=BatchConfig())
    assert small.scene_sets[0].random.count == 20 and small.budgets == [5, 10]
    assert {a.name for a in small.agents} == {"random", "rmc", "msm", "msdm", "vpp", "msm_plain"}


def test_the_seed_batches_run_msdm_at_five_seeds_in_their_scenarios(monkeypatch):
    monkeypatch.chdir(REPO)
    cautious = load_episode_config(None, "cautious_pushes")
    for name, k in (("cautious_hc", 10), ("cautious_k20_hc", 20), ("default_hc", 10)):
        batch = load_batch(REPO / "experiments" / "seeds" / f"{name}.yaml")
        msdm = next(a for a in batch.agents if a.name == "msdm")
        assert batch.seeds(msdm) == [0, 1, 2, 3, 4] and len(batch.scenes) == 26
        assert batch.episode_config.policy.k_pushes == k
    k20 = load_batch(REPO / "experiments" / "seeds" / "cautious_k20_hc.yaml").episode_config
    assert dataclasses.replace(k20.policy, k_pushes=10) == cautious.policy


@pytest.mark.parametrize("config", ["fig3", "table1", "small", "cautious_pushes",
                                    "hc_v_o_pushed", "seeds/default_hc", "seeds/cautious_hc",
                                    "seeds/cautious_k20_hc", "authors_tune", "authors",
                                    "pushes_tune"])
def test_the_committed_batches_resume_with_nothing_left_to_run(monkeypatch, config):
    """Their meta files name the scenario they ran (same settings, same weights): a resumed
    batch would run nothing and refuse nothing."""
    monkeypatch.chdir(REPO)
    batch = load_batch(REPO / "experiments" / f"{config}.yaml")
    summary = run_batch(batch, resume=True, dry_run=True, progress=False)
    assert summary.planned_runs == 0 and summary.skipped_records == batch.episode_count()


def test_the_authors_protocol_names_their_world_and_the_hard_set(monkeypatch, tmp_path):
    """experiments/authors.yaml: 100 dense scenes and the 26 hard ones, each of which hides at
    least 4 objects from every array view, holding at least 8 % of its occupied voxels and
    10 % on average (its index; checked again by rendering for one); the tuning set likewise,
    from other seeds; while a model of that world is missing, loading the batch names it and
    how to make it."""
    from msdm_drake.config_files import load_config
    from msdm_drake.eval.batch_config import BatchConfig
    from msdm_drake.eval.hidden_objects import hidden_objects
    from msdm_drake.scene.scene_file import load_scene

    monkeypatch.chdir(REPO)
    config = load_config(REPO / "experiments" / "authors.yaml", BatchConfig,
                         defaults=BatchConfig())
    assert config.scenario_name == "authors"
    assert (config.scene_sets[0].random.kind, config.scene_sets[0].random.count) == ("dense",
                                                                                      100)
    folder = REPO / config.scene_sets[1].folder
    index = json.loads((folder / "index.json").read_text())
    assert len(index["scenes"]) == 26 and index["settings"]["scenario"] == "authors"
    tune = json.loads((REPO / "experiments" / "scenes" / "hard_tune" / "index.json").read_text())
    assert len(tune["scenes"]) >= 20 and tune["settings"]["scenario"] == "authors"
    assert not {s["seed"] for s in index["scenes"]} & {s["seed"] for s in tune["scenes"]}
    for scene_set in (index, tune):
        shares = [s["hidden_voxel_share"] for s in scene_set["scenes"]]
        assert min(len(s["hidden"]) for s in scene_set["scenes"]) >= 4
        assert min(shares) >= 0.08 and sum(shares) / len(shares) >= 0.10
    assert sorted(p.name for p in folder.glob("*.yaml")) == sorted(s["file"]
                                                                   for s in index["scenes"])
    world = load_episode_config(None, "authors")
    first = index["scenes"][0]
    monkeypatch.setenv("MSDM_CACHE_DIR", str(tmp_path))
    assert list(hidden_objects(load_scene(folder / first["file"]), world.station)) == \
        first["hidden"]
    missing = [w for w in (world.completion_weights, world.push_weights)
               if not (REPO / "msdm_drake" / w).exists()]
    if missing:
        with pytest.raises(MsdmError, match=f"{missing[0]} does not exist.*msdm train"):
            load_batch(REPO / "experiments" / "authors.yaml")
    else:
        batch = load_batch(REPO / "experiments" / "authors.yaml")
        assert len(batch.scenes) == 126
        assert [a.name for a in batch.agents] == ["random", "rmc", "msm", "msdm", "vpp",
                                                  "msm_plain"]


def test_the_push_tuning_batch_changes_one_push_setting_per_agent(monkeypatch):
    """experiments/pushes_tune.yaml: its `authors` scenario is the package's `authors` (the
    first push method), each msdm variant differs from msdm only in the push settings its
    name says, and the chosen one is the package's `default`."""
    monkeypatch.chdir(REPO)
    batch = load_batch(REPO / "experiments" / "pushes_tune.yaml")
    assert scenario_to_dict(batch.episode_config) == scenario_to_dict(
        load_episode_config(None, "authors"))
    assert {s.scene_set for s in batch.scenes} == {"hard_tune"} and len(batch.scenes) >= 20
    agents = {a.name: a for a in batch.agents}
    base = agents["msdm"].episode_config.policy
    changed = {
        "msdm_blend": {"push_reset.rule"},
        "msdm_step3": {"push_rules.first_push_step", "push_rules.views_before_push"},
        "msdm_front_faces": {"push_sampler.start_points", "push_sampler.target_radius"},
        "msdm_screen": {"push_ig.screen_stride", "push_ig.views"},
        "msdm_authors": {"k_pushes", "push_ig.screen_stride", "push_ig.views",
                         "push_reset.rule", "push_rules.first_push_step",
                         "push_rules.views_before_push", "push_rules.max_moved_objects",
                         "push_sampler.start_points", "push_sampler.target_radius"}}
    authors = changed["msdm_authors"]
    changed.update(msdm_authors_forget=authors - {"push_reset.rule"},
                   msdm_authors_gamma2=authors | {"gamma"},
                   msdm_authors_moved1=authors - {"push_rules.max_moved_objects"})
    assert scenario_to_dict(agents["msdm_authors_moved1"].episode_config) == scenario_to_dict(
        load_episode_config())
    for name, settings in changed.items():
        policy = agents[name].episode_config.policy
        assert agents[name].policy == "msdm"
        assert set(scenario_differences(dataclasses.asdict(base),
                                        dataclasses.asdict(policy))) == settings, name
