"""``msdm report`` on a small fixture results file written here (no episodes are run)."""

import json

import numpy as np
import pytest

from msdm_drake.cli import main
from msdm_drake.eval.batch import derive_record, reliability_summary
from msdm_drake.eval.report import PAPER_TABLE1, make_report
from msdm_drake.eval.results import ResultsWriter

#: Final occupancy IoU at budget 10 per agent (budget 5 reaches 96 % of it).
IOU = {"random": 0.50, "rmc": 0.70, "msm": 0.86, "msm_plain": 0.84, "msdm": 0.95, "vpp": 0.80}
POLICY = {"msm_plain": "msm"}
EVIDENTIAL = {"msm": True, "msm_plain": False, "rmc": True, "msdm": True, "vpp": True}


def _episode(scene_set, scene, agent, seed, iou, rng, ece=0.02):
    steps = []
    for t in range(1, 11):
        # Rises fast: 0.96 of the final value after 5 steps.
        frac = 1.0 - 0.04 * (t >= 5) * (10 - t) / 5 - (t < 5) * (0.6 - 0.1 * t)
        steps.append({"t": t, "action": "view", "view": t, "occ_iou": iou * frac,
                      "sem_miou": 0.8 * iou * frac, "occ_ece": ece * (2 - t / 10),
                      "sem_mece": 5 * ece * (2 - t / 10), "completion": t / 10,
                      "decision_s": 0.1, "sim_time": 2.0 * t})
    shape = (4, 3, 2)
    alpha = rng.uniform(0.5, 3, shape).astype(np.float32)
    beta = rng.uniform(0.5, 3, shape).astype(np.float32)
    final = {k: steps[-1][k] for k in ("occ_iou", "sem_miou", "occ_ece", "sem_mece",
                                        "completion")}
    final.update(pushes=0, steps=10, failed_pushes=0, stop="budget", sim_time=20.0,
                 wall_s=30.0 + seed, reliability=reliability_summary(
                     alpha, beta, rng.uniform(0.5, 2, (4, 3, 15)).astype(np.float32),
                     rng.random(shape) > 0.5, rng.integers(0, 3, (4, 3))))
    models = {}
    if agent != "random":
        models["completion"] = {"weights": f"models/{agent}.pt", "sha256": "ab",
                                "evidential": EVIDENTIAL[agent]}
    record = {"scene": scene, "agent": agent, "budget": 10, "seed": seed, "steps": steps,
              "final": final, "status": "ok", "scene_set": scene_set,
              "policy": POLICY.get(agent, agent), "models": models}
    return [derive_record(record, 5), record]


@pytest.fixture
def results(tmp_path):
    rng = np.random.default_rng(0)
    path = tmp_path / "small.jsonl"
    with ResultsWriter(path) as w:
        for scene_set, scenes in (("random", ["random_1", "random_2"]),
                                  ("handcrafted", ["hc_00_wall", "hc_01_corner"])):
            for scene in scenes:
                for agent, iou in IOU.items():
                    seeds = [0, 1] if agent in ("random", "rmc") else [0]
                    for seed in seeds:
                        ece = 0.05 if agent == "msm_plain" else 0.02
                        w.append(_episode(scene_set, scene, agent, seed,
                                          iou + 0.01 * seed, rng, ece))
        w.append([{"scene": "hc_01_corner", "agent": "vpp", "budget": 10, "seed": 7,
                   "steps": [], "final": {"error": "RuntimeError: boom"}, "status": "failed",
                   "error": "RuntimeError: boom", "scene_set": "handcrafted"}])
    meta = {"format": "msdm-batch-meta/1", "sessions": [
        {"command": "msdm evaluate --config experiments/small.yaml --workers 2",
         "backend": "local", "workers": 2, "cores": 2, "runs": 40, "wall_s": 3600.0,
         "interrupted": False}]}
    (tmp_path / "small.meta.json").write_text(json.dumps(meta))
    return path


def test_report_writes_markdown_figures_and_the_papers_numbers(tmp_path, results, capsys):
    out = tmp_path / "report"
    assert main(["report", str(results), "--out", str(out)]) == 0
    assert "report.md" in capsys.readouterr().out
    for name in ("fig3.png", "table1.png", "reliability.png", "steps.png"):
        data = (out / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000, name
    md = (out / "report.md").read_text()
    for heading in ("## Fig. 3 analogue", "## Table I analogue", "## Paper comparison",
                    "## Reliability diagrams", "## IoU versus step", "## Runs", "## Cost",
                    "## Failed episodes"):
        assert heading in md, heading
    for values in PAPER_TABLE1.values():  # The published numbers sit beside ours.
        for v in values:
            assert f"({v:.4f})" in md
    assert "msdm evaluate --config experiments/small.yaml --workers 2" in md
    assert "RuntimeError: boom" in md and "MISSED" not in md
    assert "core-hours" in md
    assert "![Fig. 3 analogue](fig3.png)" in md


def test_summary_numbers_are_mean_and_std_over_episodes(tmp_path, results):
    summary = make_report([results], tmp_path / "r")
    random10 = summary["fig3"]["random"]["random"][10]["occ_iou"]
    assert random10["n"] == 4  # 2 scenes x 2 seeds.
    assert random10["mean"] == pytest.approx(0.505)
    assert random10["std"] == pytest.approx(np.std([0.5, 0.51, 0.5, 0.51], ddof=1))
    msdm5 = summary["fig3"]["random"]["msdm"][5]["occ_iou"]
    assert msdm5["mean"] == pytest.approx(0.95 * 0.96)  # Read from step 5.
    assert summary["table1"]["agents"] == {"evidential": "msm", "plain": "msm_plain"}
    rows = summary["table1"]["rows"]
    assert rows["evidential_10"]["occ_ece"]["mean"] < rows["plain_10"]["occ_ece"]["mean"]
    assert rows["evidential_5"]["episodes"] == 4  # Pooled over both scene sets.
    assert {g["status"] for g in summary["paper_comparison"]} == {"met"}
    assert summary["failed"] == 1 and summary["records"] == 2 * 2 * 2 * 8
    curve = summary["steps"]["occ_iou"]["handcrafted"]["msdm"]
    assert curve["budget"] == 10 and len(curve["mean"]) == 10 and curve["n"] == 2
    rel = summary["reliability"]["random"]["msm"]
    assert rel["budget"] == 10 and sum(rel["occ"]["count"]) == 2 * 24
    assert summary["cost"]["random"]["runs"] == 8


def test_a_missed_target_is_said_plainly(tmp_path, results):
    lines = results.read_text().splitlines()
    swapped = []
    for line in lines:
        r = json.loads(line)
        if r.get("agent") == "msdm" and r.get("scene_set") == "random":
            for entry in [*r["steps"], r["final"]]:
                if "occ_iou" in entry:
                    entry["occ_iou"] *= 0.5
        swapped.append(json.dumps(r))
    results.write_text("\n".join(swapped) + "\n")
    summary = make_report([results], tmp_path / "r")
    missed = [g["target"] for g in summary["paper_comparison"] if g["status"] == "MISSED"]
    assert any("random, budget 10" in t for t in missed)
    assert any("budget 5: msdm occ IoU" in t for t in missed)
    md = (tmp_path / "r" / "report.md").read_text()
    assert "**MISSED**" in md and "figures of the paper missed" in md


def test_missing_results_file_is_one_line_exit_2(tmp_path, capsys):
    assert main(["report", str(tmp_path / "none.jsonl"), "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "no such results file" in err


def test_paired_differences_pair_scenes_and_average_repeats(tmp_path, results):
    summary = make_report([results], tmp_path / "r")
    rows = {(r["scene_set"], r["budget"], r["first"], r["second"]): r
            for r in summary["paired"]}
    # msdm 0.95 against msm 0.86 on both random scenes: +0.09 in each, won in both.
    d = rows[("random", 10, "msdm", "msm")]["occ_iou"]
    assert d["n"] == 2 and d["mean"] == pytest.approx(0.09) and d["low"] == d["high"]
    assert (d["better"], d["worse"]) == (2, 0)
    # rmc ran seeds 0 and 1 (0.70, 0.71): msm - rmc pairs each scene's mean, 0.86 - 0.705.
    assert rows[("handcrafted", 10, "msm", "rmc")]["occ_iou"]["mean"] == pytest.approx(0.155)
    # vpp's failed episode is not paired: its scene keeps the one it completed.
    assert rows[("handcrafted", 10, "msdm", "vpp")]["occ_iou"]["n"] == 2
    # Table I's pair, pooled over the sets: lower ECE is better, so evidential wins.
    ece = rows[("pooled", 10, "msm", "msm_plain")]["occ_ece"]
    assert ece["n"] == 4 and ece["mean"] < 0 and ece["better"] == 4
    md = (tmp_path / "r" / "report.md").read_text()
    assert "## Paired differences" in md and "| random | 10 | msdm − msm | 2 |" in md


def test_the_report_pools_the_authors_figures(tmp_path):
    """Records with ``occ_confusion`` and the hidden-object recall get the authors' table;
    the figure pools the voxel counts over the scene set."""
    records = []
    for scene, (confusion, recall) in {"hard_1": ([10, 2, 3, 85], 0.5),
                                       "hard_2": ([30, 0, 10, 60], None)}.items():
        final = {"occ_iou": 0.5, "sem_miou": 0.5, "occ_ece": 0.01, "sem_mece": 0.01,
                 "completion": 0.9, "occ_confusion": confusion, "hidden_occ_recall": recall,
                 "hidden_sem_recall": recall, "hidden_objects": [0, 3] if recall else [],
                 "pushes": 0, "steps": 1, "failed_pushes": 0, "stop": "budget",
                 "wall_s": 1.0}
        records.append({"scene": scene, "agent": "msm", "budget": 1, "seed": 0, "steps": [],
                        "final": final, "status": "ok", "scene_set": "hard",
                        "policy": "msm", "models": {}})
    path = tmp_path / "hard.jsonl"
    with ResultsWriter(path) as w:
        w.append(records)
    summary = make_report([path], tmp_path / "report")
    row = summary["authors_metrics"]["hard"]["msm"]["1"] if "1" in summary[
        "authors_metrics"]["hard"]["msm"] else summary["authors_metrics"]["hard"]["msm"][1]
    assert row["occ_iou_pooled"] == pytest.approx((40 / 55 + 145 / 160) / 2)
    assert row["hidden_occ_recall"]["mean"] == 0.5 and row["hidden_occ_recall"]["n"] == 1
    assert row["hidden_objects"] == 1.0
    text = (tmp_path / "report" / "report.md").read_text()
    assert "## The authors' figures" in text and "| hard | msm | 1 | 2 | 0.817 |" in text


def test_the_pushes_table_gives_the_push_rate_and_the_iou_around_each_push(tmp_path, results):
    """One of msdm's two random-set episodes pushes at step 4: push rate 0.5, and the IoU
    change across the push and across the push and the view after it."""
    lines = []
    for line in results.read_text().splitlines():
        r = json.loads(line)
        if (r.get("agent"), r.get("scene"), r.get("budget")) == ("msdm", "random_1", 10):
            r["steps"][3]["action"] = "push"
            r["steps"][3]["occ_iou"] = r["steps"][2]["occ_iou"] - 0.10
            r["steps"][4]["occ_iou"] = r["steps"][2]["occ_iou"] + 0.05
            expected = (-0.10, 0.05)
        lines.append(json.dumps(r))
    results.write_text("\n".join(lines) + "\n")
    summary = make_report([results], tmp_path / "r")
    row = summary["pushes"]["random"]["msdm"][10]
    assert (row["episodes"], row["pushes"], row["push_rate"]) == (2, 1, 0.5)
    assert row["iou_change_push"]["mean"] == pytest.approx(expected[0])
    assert row["iou_change_push_and_next"]["mean"] == pytest.approx(expected[1])
    none = summary["pushes"]["handcrafted"]["vpp"][10]
    assert none["push_rate"] == 0.0 and none["iou_change_push"]["n"] == 0
    assert "msm" not in summary["pushes"]["random"]  # Not a pushing agent, never pushed.
    assert "## Pushes" in (tmp_path / "r" / "report.md").read_text()
