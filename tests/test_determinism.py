"""The same seed gives the same episode record, timings aside, for every agent: two runs of
``msdm evaluate``, one with ``--workers 1`` (episodes in the command's process, torch on all
cores) and one with ``--workers 2`` (two spawned worker processes, one torch thread each).

One one-object scene at 2 cm, budget 4 (msdm and vpp sample, plan and score K = 2 push
candidates at step 3; ``views_after_push: 1``), tiny untrained v_o and v_a, fast view moves.
"""

import os
import subprocess
import sys

import pytest
import torch
from records import untimed

from msdm_drake.eval.results import read_results, record_key
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.push_model import PushModel
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.scene.scene_file import Scene, SceneObject, save_scene

AGENTS = ("random", "rmc", "msm", "msdm", "vpp")
GRID = VoxelGrid(0.02)
#: As a user runs it: torch picks its threads (all cores with one worker, cores / workers
#: with several), so the records must not depend on the thread count either.
ENV = {k: v for k, v in os.environ.items() if k != "OMP_NUM_THREADS"}


@pytest.fixture(scope="module")
def batch(tmp_path_factory):
    """A batch config (every agent, one seed each, budget 4) and where its results go."""
    root = tmp_path_factory.mktemp("determinism")
    save_scene(Scene((SceneObject("cracker_box", (-0.2, 0.2, 0.0), (0, 0, 10)),), "box"),
               root / "box.yaml")
    torch.manual_seed(0)
    CompletionModel.create(GRID, base_channels=4, levels=2).save(root / "completion.pt", {})
    PushModel.create(GRID, base_channels=4, levels=2).save(root / "push.pt", {})
    (root / "episode.yaml").write_text(
        f"tiny:\n  voxel_size: 0.02\n  completion_weights: {root / 'completion.pt'}\n"
        f"  push_weights: {root / 'push.pt'}\n  policy:\n    k_pushes: 2\n"
        f"    push_rules: {{views_after_push: 1}}\n")
    config = root / "batch.yaml"
    config.write_text(
        f"scenario_file: {root / 'episode.yaml'}\nscenario_name: tiny\nkinematic_views: true\n"
        f"budgets: [4]\n"
        f"repeats: 1\nseed: 7\nscene_sets:\n  - name: one\n    files: [{root / 'box.yaml'}]\n"
        "agents:\n" + "".join(f"  - name: {a}\n" for a in AGENTS))
    return root, config


def _evaluate(config, out, workers: int) -> dict:
    result = subprocess.run([sys.executable, "-m", "msdm_drake.cli", "evaluate", "--config",
                             str(config), "--out", str(out), "--workers", str(workers),
                             "--no-progress"], capture_output=True, text=True, timeout=600,
                            check=False, env=ENV)
    assert result.returncode == 0, result.stderr[-3000:]
    records = read_results(out).records
    assert all(r["status"] == "ok" for r in records), [r.get("error") for r in records]
    return {record_key(r): untimed(r) for r in records}


def test_every_agent_gives_the_same_record_with_one_or_two_workers(batch):
    root, config = batch
    one = _evaluate(config, root / "one.jsonl", workers=1)
    two = _evaluate(config, root / "two.jsonl", workers=2)
    assert sorted(k[1] for k in one) == sorted(AGENTS) and one.keys() == two.keys()
    for key in one:
        assert two[key] == one[key], f"{key}: --workers 2 differs from --workers 1"
    msdm = one[("box", "msdm", 4, 7)]
    # Pushes were scored at step 3 (not on the last step, step 4: views_after_push is 1).
    assert msdm["steps"][2]["decision"]["values"]["push_candidates"] > 0
