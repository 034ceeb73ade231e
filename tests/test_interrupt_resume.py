"""Kill -9 at random moments, then resume: ``msdm generate maps``, ``msdm train completion``
and ``msdm evaluate`` lose nothing and duplicate nothing.

Each command runs as ``python -m msdm_drake.cli`` in its own process group; a trial waits
until the command has made some progress (a seeded number of new shards, checkpoints or
results lines), sleeps a seeded random delay and kills the whole group with SIGKILL. After
every kill the files on disk must be consistent; after the last one the same command,
rerun, must finish with exactly what an uninterrupted run gives (the evaluation: exactly the
expected records). Tiny sizes: a 2 cm grid, four scenes, 30 epochs of a 2-level U-Net with 8
channels, a one-object batch of 5 runs (``MSDM_KILL_TRIALS=N``: N trials per command, sizes
scaled to match). The ``trials`` fixture prints the kills and outcomes per command
(``MSDM_KILL_REPORT=FILE``: also as JSON).
"""

import dataclasses
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch

from msdm_drake.eval.batch import expected_keys
from msdm_drake.eval.batch_config import load_batch
from msdm_drake.eval.results import read_results, record_key
from msdm_drake.learning.map_dataset import read_manifest
from msdm_drake.learning.weights import load_weights, safe_torch_load
from msdm_drake.scene.scene_file import Scene, SceneObject, save_scene

REPO = Path(__file__).resolve().parents[1]
ENV = {**os.environ, "OMP_NUM_THREADS": "1"}
#: Seconds a command may take to show progress (or to finish, when rerun) on a busy CPU.
PATIENCE = 240
#: Kill trials per command (``MSDM_KILL_TRIALS`` for a longer campaign).
KILLS = int(os.environ.get("MSDM_KILL_TRIALS", "3"))
#: Sizes that leave work for every trial: scenes, training epochs, batch repeats.
SCENES = KILLS + 1
TRAIN_EPOCHS = 10 * KILLS
REPEATS = KILLS + 2
TRAIN_CONFIG = (f"epochs: {TRAIN_EPOCHS}\nbatch_size: 1\nbase_channels: 8\nlevels: 2\n"
                "max_views: 4\nval_fraction: 0.25\nprogress: false\n")
_TRIALS: dict[str, dict] = {}


@pytest.fixture(scope="module")
def trials(request):
    """Per command: ``{"kills": n, "finished_before_kill": n, "consistent": n,
    "resumed": bool}``."""
    yield _TRIALS
    capture = request.config.pluginmanager.get_plugin("capturemanager")
    with capture.global_and_fixture_disabled():
        print("\nkill -9 trials: " + "; ".join(
            f"{c}: {t['kills']} kills, {t['consistent']} consistent, "
            f"{t['finished_before_kill']} finished first, resumed {t['resumed']}"
            for c, t in _TRIALS.items()))
    if os.environ.get("MSDM_KILL_REPORT"):
        Path(os.environ["MSDM_KILL_REPORT"]).write_text(json.dumps(_TRIALS, indent=2) + "\n")


def _msdm(args: list[str], cwd: Path) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "msdm_drake.cli", *args], cwd=cwd, env=ENV,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            start_new_session=True)


def _finish(args: list[str], cwd: Path) -> None:
    """Runs the command to its end; fails with its stderr unless it exits 0."""
    result = subprocess.run([sys.executable, "-m", "msdm_drake.cli", *args], cwd=cwd, env=ENV,
                            capture_output=True, text=True, timeout=PATIENCE, check=False)
    assert result.returncode == 0, result.stderr[-3000:]


def _kill_trials(name: str, args: list[str], cwd: Path, progress, consistent, *,
                 count: int, max_delay: float, seed: int) -> None:
    """``count`` trials of: start, wait until ``progress()`` grew by 0 or 1 (seeded), sleep
    up to ``max_delay`` s (seeded), SIGKILL the process group, assert ``consistent()``."""
    rng = np.random.default_rng(seed)
    tally = _TRIALS.setdefault(name, {"kills": 0, "finished_before_kill": 0, "consistent": 0,
                                      "resumed": False})
    for _ in range(count):
        target = progress() + int(rng.integers(0, 2))
        delay = float(rng.uniform(0.0, max_delay))
        process = _msdm(args, cwd)
        try:
            deadline = time.monotonic() + PATIENCE
            while process.poll() is None and progress() < target:
                assert time.monotonic() < deadline, f"{name}: no progress in {PATIENCE} s"
                time.sleep(0.01)
            time.sleep(delay)
            if process.poll() is None:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait(30)
                tally["kills"] += 1
            else:
                assert process.returncode == 0, process.stderr.read().decode()[-3000:]
                tally["finished_before_kill"] += 1
        finally:
            if process.poll() is None:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait(30)
            process.stderr.close()
        consistent()
        tally["consistent"] += 1
    assert tally["kills"] >= 1, f"{name}: every trial finished before its kill"


# --- msdm generate maps ----------------------------------------------------------------------

def _shards(directory: Path) -> list[Path]:
    return sorted(directory.glob("scene_*.npz"))


def _dataset_is_consistent(directory: Path) -> None:
    """Every shard under its final name is complete; the manifest names only such shards."""
    for shard in _shards(directory):
        with np.load(shard, allow_pickle=False) as npz:
            assert {k: npz[k].shape for k in npz.files}  # Reads (and CRC-checks) every array.
    if (directory / "manifest.json").exists():
        manifest = read_manifest(directory)  # Also checks that every shard it names exists.
        assert set(manifest.shards) <= {p.name for p in _shards(directory)}


@pytest.fixture(scope="module")
def maps(tmp_path_factory, trials):
    """A map dataset made under kill -9 and resumed, and one made straight."""
    root = tmp_path_factory.mktemp("maps")
    args = ["generate", "maps", "--scenes", str(SCENES), "--voxel", "0.02", "--seed", "3",
            "--scenario-name", "tall_compartment"]
    killed = root / "killed"
    _kill_trials("generate maps", [*args, "--out", str(killed)], root,
                 lambda: len(_shards(killed)), lambda: _dataset_is_consistent(killed),
                 count=KILLS, max_delay=1.5, seed=0)
    _finish([*args, "--out", str(killed)], root)
    trials["generate maps"]["resumed"] = True
    _finish([*args, "--out", str(root / "straight")], root)
    return killed, root / "straight"


def test_generate_maps_survives_kill_9(maps):
    killed, straight = maps
    _dataset_is_consistent(killed)
    assert not list(killed.glob("*.tmp"))  # Every half-written file was rewritten and renamed.
    assert read_manifest(killed) == dataclasses.replace(read_manifest(straight),
                                                        directory=killed)
    for a, b in zip(_shards(killed), _shards(straight), strict=True):
        with np.load(a) as x, np.load(b) as y:
            assert x.files == y.files
            for k in x.files:
                np.testing.assert_array_equal(x[k], y[k], err_msg=f"{a.name} {k}")


# --- msdm train completion -------------------------------------------------------------------

def _checkpoint_epoch(path: Path) -> int:
    return int(safe_torch_load(path, "checkpoint")["epoch"]) if path.exists() else 0


def test_train_completion_survives_kill_9(tmp_path, maps, trials):
    data, _ = maps
    config = tmp_path / "train.yaml"
    config.write_text(TRAIN_CONFIG)
    args = ["train", "completion", "--data", str(data), "--config", str(config)]
    ckpt = tmp_path / "killed.ckpt"
    last = [0]

    def consistent() -> None:
        epoch = _checkpoint_epoch(ckpt)  # Loads: the checkpoint is never torn.
        assert epoch >= last[0]          # A finished epoch is never lost.
        last[0] = epoch

    _kill_trials("train completion", [*args, "--out", str(tmp_path / "killed.pt")], tmp_path,
                 lambda: _checkpoint_epoch(ckpt), consistent, count=KILLS, max_delay=0.4,
                 seed=1)
    assert last[0] < TRAIN_EPOCHS
    _finish([*args, "--out", str(tmp_path / "killed.pt")], tmp_path)
    trials["train completion"]["resumed"] = True
    _finish([*args, "--out", str(tmp_path / "straight.pt")], tmp_path)
    killed = safe_torch_load(ckpt, "checkpoint")
    straight = safe_torch_load(tmp_path / "straight.ckpt", "checkpoint")
    assert [h["epoch"] for h in killed["history"]] == list(range(1, TRAIN_EPOCHS + 1))
    assert killed["history"] == straight["history"]  # Resumed exactly where it stopped.
    a = load_weights(tmp_path / "killed.pt", kind="completion").state_dict
    b = load_weights(tmp_path / "straight.pt", kind="completion").state_dict
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


# --- msdm evaluate ---------------------------------------------------------------------------

def _lines(path: Path) -> int:
    return path.read_bytes().count(b"\n") if path.exists() else 0


def test_evaluate_survives_kill_9(tmp_path, trials):
    save_scene(Scene((SceneObject("master_chef_can", (0.0, 0.14, 0.0)),), "can"),
               tmp_path / "can.yaml")
    results = tmp_path / "results.jsonl"
    config = tmp_path / "batch.yaml"
    config.write_text(f"results: {results}\nscenario_name: tall_compartment\nvoxel_size: 0.02\n"
                      f"kinematic_views: true\n"
                      f"budgets: [1, 2]\nrepeats: {REPEATS}\nscene_sets:\n  - name: tiny\n"
                      f"    files: [{tmp_path / 'can.yaml'}]\nagents:\n  - name: random\n")
    expected = expected_keys(load_batch(config))

    def consistent() -> None:
        keys = [record_key(r) for r in read_results(results).records]
        assert len(keys) == len(set(keys)) and set(keys) <= expected

    args = ["evaluate", "--config", str(config), "--no-progress", "--resume"]
    _kill_trials("evaluate", args, tmp_path, lambda: _lines(results), consistent, count=KILLS,
                 max_delay=1.5, seed=2)
    _finish(args, tmp_path)
    trials["evaluate"]["resumed"] = True
    done = read_results(results)
    keys = [record_key(r) for r in done.records]
    assert not done.bad_lines and len(keys) == len(set(keys)) and set(keys) == expected
    assert all(r["status"] == "ok" for r in done.records)
