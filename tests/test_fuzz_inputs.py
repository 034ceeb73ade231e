"""Bad input through the real command line: generated malformed scene files, evaluation
batch configs, episode scenarios and training configs, and bad weights files.

Every generated input is invalid by construction (a valid document with one certain fault,
a truncated document, junk bytes, an empty file), so each must end the command with exit
status 2 and one line on stderr that names the file, within a time limit and without a
traceback. Junk depth and label images must leave the v_o belief finite and valid. The
``tally`` fixture counts the inputs tried and passed (refused cleanly; for images: the belief
stayed valid) and prints the totals at the end (with ``MSDM_FUZZ_REPORT=FILE`` also as JSON).
"""

import ast
import contextlib
import copy
import io
import json
import math
import os
import signal
import subprocess
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml
from console import console_script
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pydrake.math import RigidTransform
from synthetic_depth import intrinsics, junk_depth_images, junk_label_images, look_at

from msdm_drake.cli import main
from msdm_drake.errors import MsdmError
from msdm_drake.learning.checkpoints import resume_checkpoint
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.weights import card_path, save_weights, sha256_of
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.naive_update import observation_evidence
from msdm_drake.scene.catalog import CLASS_NAMES
from msdm_drake.scene.observation import Observation

REPO = Path(__file__).resolve().parents[1]
GRID = VoxelGrid(0.02)
#: Seconds one refused input may take in-process (loading a valid scene file included).
LIMIT_S = 20
FUZZ = settings(max_examples=100, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow])

VALID_SCENE = {"format": "msdm-scene/1", "name": "two", "objects": [
    {"class": "cracker_box", "xyz": [-0.2, 0.2, 0.0], "rpy_deg": [0, 0, 15], "scale": 1.0},
    {"class": "mug", "xyz": [0.1, 0.1, 0.0]}]}


# --- the harness -----------------------------------------------------------------------------

_TALLY: Counter = Counter()


@pytest.fixture(scope="module")
def tally(request):
    """Counts of generated bad inputs per kind: ``tally[kind, "tried" | "passed"]`` (passed:
    refused cleanly, or for images: the belief stayed valid)."""
    yield _TALLY
    kinds = sorted({k for k, _ in _TALLY})
    lines = [f"{k} {_TALLY[k, 'passed']}/{_TALLY[k, 'tried']}" for k in kinds]
    total = (sum(_TALLY[k, "passed"] for k in kinds), sum(_TALLY[k, "tried"] for k in kinds))
    capture = request.config.pluginmanager.get_plugin("capturemanager")
    with capture.global_and_fixture_disabled():
        print(f"\nbad inputs passed: {total[0]} of {total[1]} (" + ", ".join(lines) + ")")
    if os.environ.get("MSDM_FUZZ_REPORT"):
        Path(os.environ["MSDM_FUZZ_REPORT"]).write_text(json.dumps(
            {"passed": total[0], "tried": total[1],
             "kinds": {k: {"tried": _TALLY[k, "tried"], "passed": _TALLY[k, "passed"]}
                       for k in kinds}}, indent=2) + "\n")


@contextlib.contextmanager
def _time_limit(seconds: float):
    """Raise TimeoutError in this (main) thread after ``seconds``: a hang fails the test."""
    def expire(signum, frame):
        raise TimeoutError(f"still running after {seconds} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _refused(tally, kind: str, argv: list[str], path: Path) -> str:
    """Runs ``msdm argv`` in-process; asserts exit 2 with one stderr line naming ``path``."""
    tally[kind, "tried"] += 1
    err = io.StringIO()
    with _time_limit(LIMIT_S), contextlib.redirect_stderr(err), \
            contextlib.redirect_stdout(io.StringIO()):
        try:
            status = main(argv)
        except SystemExit as e:  # argparse usage errors
            status = e.code
    message = err.getvalue()
    assert status == 2, f"exit {status} for {path.read_bytes()[:300]!r}: {message[-500:]}"
    assert message.count("\n") == 1 and message.startswith("msdm: error: "), message
    assert str(path) in message and "Traceback" not in message, message
    tally[kind, "passed"] += 1
    return message


def _write(path: Path, content) -> Path:
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content if isinstance(content, str) else yaml.safe_dump(content),
                        encoding="utf-8")
    return path


def _truncated(document: dict):
    """A strict prefix of the document in flow style: an unclosed ``{`` is never valid."""
    text = json.dumps(document)
    return st.integers(0, len(text) - 1).map(lambda n: text[:n])


# --- values that are certainly wrong for a field ---------------------------------------------

_NON_FINITE = st.sampled_from([math.nan, math.inf, -math.inf])
_HUGE_INT = st.integers(2**63, 10**400) | st.integers(-(10**400), -(2**63) - 1)
_TEXT = st.text(max_size=12)
_CONTAINERS = st.lists(st.integers(), max_size=3) | st.dictionaries(
    st.text(max_size=4), st.integers(), max_size=2)
_NOT_A_NUMBER = (st.booleans() | _CONTAINERS | st.none()
                 | _TEXT.filter(lambda t: not _parses_as_float(t)))
WRONG = {
    int: _NOT_A_NUMBER | st.floats(allow_nan=True, allow_infinity=True) | _HUGE_INT,
    float: _NOT_A_NUMBER | _NON_FINITE | _HUGE_INT,
    bool: st.integers() | _TEXT | st.floats() | _CONTAINERS | st.none(),
    str: st.integers() | st.floats() | st.booleans() | _CONTAINERS | st.none(),
    list: st.integers() | _TEXT | st.floats() | st.booleans() | st.dictionaries(
        st.text(max_size=4), st.integers(), max_size=2),
}


def _parses_as_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _unknown_key(known: set[str]):
    return (st.text(min_size=1, max_size=10) | st.sampled_from(["a\nb", "x\r", " "])).filter(
        lambda k: k not in known)


# --- scene files (`msdm scene check FILE`) ---------------------------------------------------

def _scene_with(index: int, key: str, value) -> dict:
    data = copy.deepcopy(VALID_SCENE)
    data["objects"][index][key] = value
    return data


_BAD_VECTOR = (WRONG[list] | st.lists(st.floats(-0.1, 0.1), max_size=6).filter(
    lambda v: len(v) != 3) | st.tuples(
    st.floats(-0.1, 0.1), st.floats(0.1, 0.2), _NON_FINITE | WRONG[float]).map(list))
_OUTSIDE_SHELF = st.one_of(
    st.tuples(st.floats(0.45, 1e6) | st.floats(-1e6, -0.45), st.just(0.2), st.just(0.0)),
    st.tuples(st.just(0.1), st.floats(0.45, 1e6) | st.floats(-1e6, -0.05), st.just(0.0)),
    st.tuples(st.just(0.1), st.just(0.2), st.floats(0.45, 1e6) | st.floats(-1e6, -0.05)),
).map(list)
_BAD_SCALE = WRONG[float] | st.floats(-1e6, 0.49) | st.floats(1.51, 1e6)
BAD_SCENES = st.one_of(
    st.builds(_scene_with, st.integers(0, 1), st.just("class"),
              _TEXT.filter(lambda t: t not in CLASS_NAMES) | WRONG[str]),
    st.builds(_scene_with, st.integers(0, 1), st.sampled_from(["xyz", "rpy_deg"]), _BAD_VECTOR),
    st.builds(_scene_with, st.integers(0, 1), st.just("xyz"), _OUTSIDE_SHELF),
    st.builds(_scene_with, st.integers(0, 1), st.just("scale"), _BAD_SCALE),
    st.builds(_scene_with, st.integers(0, 1), _unknown_key({"class", "xyz", "rpy_deg", "scale"}),
              st.integers()),
    st.builds(lambda v: {**VALID_SCENE, "format": v}, WRONG[str] | _TEXT.filter(
        lambda t: t != "msdm-scene/1")),
    st.builds(lambda k: {**VALID_SCENE, k: 1}, _unknown_key({"format", "name", "objects"})),
    st.builds(lambda v: {**VALID_SCENE, "name": v}, WRONG[str].filter(lambda v: v is not None)),
    st.builds(lambda v: {**VALID_SCENE, "objects": v}, WRONG[list]),
    st.builds(lambda v: {**VALID_SCENE, "objects": [v]},
              st.integers() | _TEXT | st.lists(st.integers(), max_size=2)),
    st.just({**VALID_SCENE, "objects": VALID_SCENE["objects"] * 2}),  # interpenetrating
)


@settings(FUZZ, max_examples=200)
@given(scene=BAD_SCENES)
def test_generated_bad_scene_files(tmp_path, tally, scene):
    path = _write(tmp_path / "scene.yaml", scene)
    _refused(tally, "scene file", ["scene", "check", str(path)], path)


@FUZZ
@given(text=_truncated(VALID_SCENE) | st.sampled_from(["", "\n", "   \n", "# only a comment\n",
                                                       "---\n", "...\n"]))
def test_truncated_and_empty_scene_files(tmp_path, tally, text):
    path = _write(tmp_path / "scene.yaml", text)
    _refused(tally, "scene file", ["scene", "check", str(path)], path)


@FUZZ
@given(junk=st.binary(max_size=400).filter(lambda b: b"msdm-scene/1" not in b))
def test_binary_junk_scene_files(tmp_path, tally, junk):
    path = _write(tmp_path / "scene.yaml", junk)
    _refused(tally, "scene file", ["scene", "check", str(path)], path)


# --- evaluation configs (`msdm evaluate --config FILE --dry-run`) ----------------------------

@pytest.fixture(scope="module")
def valid_batch(tmp_path_factory):
    """A valid batch config (dict) over one scene file, random agent, budget 1."""
    root = tmp_path_factory.mktemp("batch")
    scene = _write(root / "can.yaml", {"format": "msdm-scene/1", "objects": [
        {"class": "master_chef_can", "xyz": [0.0, 0.14, 0.0]}]})
    return {"results": str(root / "results.jsonl"), "scenario_name": "tall_compartment",
            "voxel_size": 0.02, "budgets": [1], "repeats": 1, "seed": 0, "kinematic_views": True,
            "scene_sets": [{"name": "tiny", "files": [str(scene)]}],
            "agents": [{"name": "random"}]}


BATCH_FIELDS = {"results": str, "scenario_file": str, "scenario_name": str,
                "kinematic_views": bool,
                "voxel_size": float, "derive_budgets": bool, "repeats": int, "seed": int,
                "save_beliefs": bool}


def _edit(document: dict, where: tuple, value) -> dict:
    """A deep copy of ``document`` with ``value`` at the key path ``where``."""
    data = copy.deepcopy(document)
    target = data
    for key in where[:-1]:
        target = target[key]
    target[where[-1]] = value
    return data


def _bad_batches(valid: dict):
    field_values = st.sampled_from(sorted(BATCH_FIELDS)).flatmap(
        lambda f: WRONG[BATCH_FIELDS[f]].filter(lambda v: f != "voxel_size" or v is not None)
        .map(lambda v: _edit(valid, (f,), v)))
    where = st.sampled_from([(), ("scene_sets", 0), ("agents", 0)])
    unknown = st.tuples(where, _unknown_key({"name", "files", "folder", "random", "limit",
                                             "agent", "completion_weights", "push_weights",
                                             "repeats", *BATCH_FIELDS, "budgets",
                                             "scene_sets", "agents"})).map(
        lambda a: _edit(valid, (*a[0], a[1]), 1))
    out_of_range = st.one_of(
        st.lists(st.integers(-5, 0) | st.integers(1001, 10**12), min_size=1, max_size=3).map(
            lambda b: _edit(valid, ("budgets",), b)),
        st.just(_edit(valid, ("budgets",), [])),
        (st.integers(-10**6, 0) | st.integers(1001, 10**12)).map(
            lambda r: _edit(valid, ("repeats",), r)),
        st.integers(-10**6, -1).map(lambda s: _edit(valid, ("seed",), s)),
        (st.floats(-1, 0.0024) | st.floats(0.1001, 1e6) | st.sampled_from([0.011, 0.03, 0.07]))
        .map(lambda v: _edit(valid, ("voxel_size",), v)),
        st.sampled_from(["scene_sets", "agents"]).map(lambda k: _edit(valid, (k,), [])),
        _TEXT.filter(lambda t: t and t not in {"random", "rmc", "msm", "msdm", "vpp"}).map(
            lambda a: _edit(valid, ("agents", 0, "agent"), a)),
        st.sampled_from(["", "a b", "../x", "-x", "é"]).map(
            lambda n: _edit(valid, ("agents", 0, "name"), n)),
        st.just(_edit(valid, ("agents",), [{"name": "random"}] * 2)),
        st.just(_edit(valid, ("scene_sets", 0, "random"), {"count": 1})),
        st.builds(lambda c, s: _edit(valid, ("scene_sets", 0), {"name": "r", "random": {
            "count": c, "first_seed": s}}),
            st.integers(-10, 0) | st.integers(100_001, 10**15), st.integers(0, 10)),
        st.builds(lambda k: _edit(valid, ("scene_sets", 0), {"name": "r", "random": {
            "kind": k}}), _TEXT.filter(lambda t: t not in {"random", "structured"})),
        st.builds(lambda n: _edit(valid, ("scene_sets", 0), {"name": "r", "random": {
            "objects": n}}), st.integers(-5, 0) | st.integers(101, 10**15)),
        st.integers(-5, 0).map(lambda n: _edit(valid, ("scene_sets", 0, "limit"), n)),
        st.sampled_from(["folder", "files", "scenario_file", "completion_weights"]).map(
            lambda k: _missing_path(valid, k)),
    )
    return field_values | unknown | out_of_range | _truncated(valid)


def _missing_path(valid: dict, key: str) -> dict:
    missing = "/nonexistent/x.yaml"
    if key == "folder":
        return _edit(valid, ("scene_sets", 0), {"name": "f", "folder": "/nonexistent"})
    if key == "files":
        return _edit(valid, ("scene_sets", 0, "files"), [missing])
    if key == "scenario_file":
        return _edit(valid, ("scenario_file",), missing)
    return _edit(valid, ("agents", 0), {"name": "msm", "completion_weights": "/nonexistent.pt"})


@settings(FUZZ, max_examples=200)
@given(data=st.data())
def test_generated_bad_evaluate_configs(tmp_path, tally, valid_batch, data):
    config = data.draw(_bad_batches(valid_batch))
    path = _write(tmp_path / "batch.yaml", config)
    _refused(tally, "evaluate config", ["evaluate", "--config", str(path), "--dry-run"], path)


def test_the_valid_batch_is_accepted(tmp_path, valid_batch, capsys):
    """The generators' starting point is valid: each fault above is what is refused."""
    path = _write(tmp_path / "batch.yaml", valid_batch)
    assert main(["evaluate", "--config", str(path), "--dry-run"]) == 0
    assert json.loads(capsys.readouterr().out)["runs_to_do"] == 1


@FUZZ
@given(junk=st.binary(max_size=300))
def test_binary_junk_evaluate_configs(tmp_path, tally, junk):
    path = _write(tmp_path / "batch.yaml", junk)
    _refused(tally, "evaluate config", ["evaluate", "--config", str(path), "--dry-run"], path)


# --- episode scenarios (`msdm run --scenario-file FILE`, the scenario `default`) -------------

EPISODE_FIELDS = {
    ("voxel_size",): float, ("completion_weights",): str,
    ("max_sim_time",): float, ("max_wall_time",): float,
    ("planner", "period"): float, ("planner", "kinematic_view_duration"): float,
    ("planner", "motion", "speed_factor"): float,
    ("planner", "motion", "acceleration_limit"): float, ("policy", "gamma"): float,
    ("policy", "k_pushes"): int, ("policy", "stop", "threshold"): float,
    ("policy", "push_sampler", "min_length"): float, ("station", "camera", "width"): int,
    ("station", "shelf_xyz"): list,
}
EPISODE_RANGES = st.sampled_from([
    (("voxel_size",), 0.0), (("voxel_size",), 0.013), (("voxel_size",), 5.0),
    (("simulator", "target_realtime_rate"), -1.0), (("max_sim_time",), 0.0),
    (("planner", "period"), 0.0), (("planner", "settle_timeout"), -2.0),
    (("planner", "motion", "speed_factor"), 1.5),
    (("planner", "motion", "acceleration_limit"), 0.0), (("sleep", "wake_distance"), 0.0),
    (("policy", "gamma"), 0.0), (("policy", "k_pushes"), -1), (("policy", "k_pushes"), 10**6),
    (("policy", "stop", "threshold"), 1.5), (("policy", "stop", "median_filter"), 4),
    (("policy", "stop", "measure"), "pixels"), (("policy", "ray_stride"), 0),
    (("policy", "vpp_threshold"), 2.0), (("station", "plant", "time_step"), 0.0),
])


def _nested(where: tuple, value) -> dict:
    data = value
    for key in reversed(where):
        data = {key: data}
    return data


BAD_EPISODES = st.one_of(
    st.sampled_from(sorted(EPISODE_FIELDS)).flatmap(
        lambda f: WRONG[EPISODE_FIELDS[f]].map(lambda v: _nested(f, v))),
    EPISODE_RANGES.map(lambda fv: _nested(*fv)),
    st.tuples(st.sampled_from([(), ("planner",), ("policy",), ("station", "camera")]),
              _unknown_key(set())).filter(lambda a: a[1] not in _EPISODE_KEYS[a[0]]).map(
        lambda a: _nested((*a[0], a[1]), 1)),
    _truncated({"default": {"voxel_size": 0.02, "planner": {"period": 0.05}}}),
)
_EPISODE_KEYS = {
    (): {"voxel_size", "completion_weights", "push_weights", "simulator", "max_sim_time",
         "max_wall_time", "planner", "policy", "station", "sleep"},
    ("planner",): {"period", "kinematic_view_duration", "motion",
                   "settle_position_tolerance", "settle_velocity_tolerance", "settle_timeout",
                   "push_start_tolerance", "max_tracking_error"},
    ("policy",): {"gamma", "k_pushes", "stop", "ray_stride", "device",
                  "lazy_planning", "plan_pushes", "vpp_threshold",
                  "vpp_max_consecutive_pushes", "push_sampler"},
    ("station", "camera"): {"width", "height", "z_near", "z_far", "clipping_near",
                            "clipping_far"},
}


@FUZZ
@given(scenario=BAD_EPISODES)
def test_generated_bad_episode_scenarios(tmp_path, tally, valid_batch, scenario):
    path = _write(tmp_path / "episode.yaml",
                  scenario if isinstance(scenario, str) else {"default": scenario})
    scene = valid_batch["scene_sets"][0]["files"][0]
    _refused(tally, "episode scenario", ["run", "--scene", scene, "--agent", "random",
                                         "--budget", "1", "--seed", "0", "--kinematic-views",
                                         "--scenario-file", str(path)], path)


# --- training configs (`msdm train completion|push --config FILE`) ---------------------------

TRAIN_FIELDS = {"epochs": int, "lr": float, "batch_size": int, "seed": int,
                "anneal_epochs": int, "max_minutes": float, "base_channels": int,
                "levels": int, "max_views": int, "val_fraction": float,
                "occupied_weight": float, "progress": bool, "checkpoint_path": str}
TRAIN_RANGES = st.sampled_from([
    ("epochs", 0), ("epochs", 10**9), ("lr", 0.0), ("lr", -1e-3), ("lr", 1e3),
    ("batch_size", 0), ("seed", -1), ("seed", 2**40), ("anneal_epochs", -1),
    ("max_minutes", -1.0), ("base_channels", 0), ("levels", 0), ("levels", 40),
    ("max_views", 0), ("val_fraction", -0.1), ("val_fraction", 1.5),
    ("occupied_weight", -2.0),
])


@FUZZ
@given(trainer=st.sampled_from(["completion", "push"]), config=st.one_of(
    st.sampled_from(sorted(TRAIN_FIELDS)).flatmap(
        lambda f: WRONG[TRAIN_FIELDS[f]].map(lambda v: {f: v})),
    TRAIN_RANGES.map(lambda fv: {fv[0]: fv[1]}),
    _unknown_key({*TRAIN_FIELDS, "data_dir", "out_file", "plain", "split_seed",
                  "completion_weights", "changed_weight"}).map(lambda k: {k: 1}),
    _truncated({"epochs": 2, "lr": 0.001}),
    st.binary(max_size=200),
))
def test_generated_bad_training_configs(tmp_path, tally, trainer, config):
    path = _write(tmp_path / "train.yaml", config)
    _refused(tally, "training config", ["train", trainer, "--data", str(tmp_path / "none"),
                                        "--out", str(tmp_path / "w.pt"), "--config", str(path)],
             path)


# --- through the installed `msdm` executable --------------------------------------------------

@pytest.mark.parametrize("args, content", [
    (["scene", "check"], bytes(range(256)) * 8),
    (["scene", "check"], '{"format": "msdm-scene/1", "objects": [{"class": "mug", "xyz": [0'),
    (["evaluate", "--dry-run", "--config"], "scene_sets: [{name: a, random: {count: 1e9}}]\n"),
    (["train", "completion", "--data", "x", "--out", "y.pt", "--config"], "lr: .nan\n"),
], ids=["binary scene", "truncated scene", "huge count", "NaN learning rate"])
def test_the_console_script_exits_2_with_one_line(tmp_path, tally, args, content):
    path = _write(tmp_path / "bad.yaml", content)
    tally["console script", "tried"] += 1
    result = subprocess.run([console_script(), *args, str(path)], capture_output=True, text=True,
                            timeout=120, cwd=tmp_path, check=False,
                            env={**os.environ, "OMP_NUM_THREADS": "1"})
    assert result.returncode == 2, result.stderr
    assert result.stderr.count("\n") == 1 and str(path) in result.stderr, result.stderr
    tally["console script", "passed"] += 1


# --- junk images and v_o ---------------------------------------------------------------------

@pytest.fixture(scope="module")
def v_o():
    torch.manual_seed(0)
    return CompletionModel.create(GRID, base_channels=4, levels=1)


H, W = 24, 32
_JUNK_DEPTH = junk_depth_images(H, W)
_JUNK_LABEL = junk_label_images(H, W)


@settings(FUZZ, max_examples=25)
@given(depth=_JUNK_DEPTH, label=_JUNK_LABEL, yaw=st.floats(-3.2, 3.2),
       steps=st.integers(1, 3), counts=st.floats(1.0, 1e6))
def test_junk_images_keep_the_v_o_belief_finite_and_valid(tally, v_o, depth, label, yaw,
                                                           steps, counts):
    """NaN / inf / zero / negative depths and unknown label ids, repeated, through v_o, from
    a prior with up to 1e6 pseudo-counts: the belief stays finite and valid."""
    tally["junk image (v_o)", "tried"] += 1
    X_WS = RigidTransform([0.2, 0.1, 0.5])
    X_SC = look_at([0.6 * np.sin(yaw), 0.2 - 0.6 * np.cos(yaw), 0.3], [0.0, 0.2, 0.2])
    obs = Observation(depth, label, intrinsics(W, H, f=20.0), X_WS.multiply(X_SC), X_WS)
    belief = Belief.prior(GRID)
    belief = Belief(alpha=belief.alpha * np.float32(counts), beta=belief.beta,
                    sem=belief.sem * np.float32(counts), voxel_size=GRID.voxel_size)
    for _ in range(steps):
        belief = v_o.update(belief, observation_evidence(GRID, obs))
        belief.validate()
    for a in (belief.alpha, belief.beta, belief.sem, belief.p_occupied(), belief.entropy()):
        assert np.all(np.isfinite(a))
    tally["junk image (v_o)", "passed"] += 1


# --- weights are data ------------------------------------------------------------------------

def _calls(tree: ast.AST, module: str, function: str):
    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                and node.func.attr == function and isinstance(node.func.value, ast.Name)
                and node.func.value.id == module):
            yield node


def _keyword(call: ast.Call, name: str):
    return next((k.value.value for k in call.keywords
                 if k.arg == name and isinstance(k.value, ast.Constant)), None)


def test_every_torch_load_is_weights_only_and_nothing_unpickles():
    """The package and the experiment scripts never unpickle code: torch.load only with
    weights_only=True, np.load never with allow_pickle=True, no pickle / torch.jit loads."""
    sources = sorted((REPO / "msdm_drake").rglob("*.py")) + sorted(
        (REPO / "experiments").rglob("*.py")) + sorted((REPO / "diagrams").rglob("*.py"))
    loads = 0
    for source in sources:
        text = source.read_text()
        tree = ast.parse(text)
        for call in _calls(tree, "torch", "load"):
            loads += 1
            assert _keyword(call, "weights_only") is True, f"{source}:{call.lineno}"
        for call in _calls(tree, "np", "load"):
            assert _keyword(call, "allow_pickle") is not True, f"{source}:{call.lineno}"
        for module, function in (("pickle", "load"), ("pickle", "loads"), ("jit", "load")):
            assert not list(_calls(tree, module, function)), f"{source}: {module}.{function}"
    assert loads >= 1  # The one reader, learning/weights.py's safe_torch_load.


class _Payload:
    """A pickle that would create a marker file when unpickled (``os.system``)."""

    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return os.system, (f"touch {self.marker}",)


@pytest.fixture(scope="module")
def weights(tmp_path_factory):
    """An episode scenario at 2 cm, a scene, good tiny weights and bad ones (+ their cards)."""
    root = tmp_path_factory.mktemp("weights")
    torch.manual_seed(0)
    good = root / "good.pt"
    CompletionModel.create(GRID, base_channels=4, levels=1).save(good, {})
    bad = {}
    bad["truncated"] = _copy_weights(good, root / "truncated.pt")
    bad["truncated"].write_bytes(good.read_bytes()[:1000])
    bad["corrupt"] = _copy_weights(good, root / "corrupt.pt")
    bad["corrupt"].write_bytes(bytes(range(256)) * 8)
    _fix_card(bad["corrupt"])
    marker = root / "code_ran"
    bad["code"] = _copy_weights(good, root / "code.pt")
    torch.save({"format": "msdm-weights", "state_dict": _Payload(marker)}, bad["code"])
    _fix_card(bad["code"])
    bad["wrong grid"] = root / "grid.pt"
    CompletionModel.create(VoxelGrid(0.04), base_channels=4, levels=1).save(bad["wrong grid"], {})
    config = {"kind": "completion", "voxel_size": 0.02, "shape": list(GRID.shape),
              "num_classes": NUM_CLASSES}
    bad["wrong kind"] = root / "push.pt"
    save_weights(bad["wrong kind"], {"w": torch.zeros(1)}, {**config, "kind": "push"}, {})
    bad["wrong classes"] = root / "classes.pt"
    save_weights(bad["wrong classes"], {"w": torch.zeros(1)},
                 {**config, "num_classes": NUM_CLASSES - 1}, {})
    bad["no card"] = _copy_weights(good, root / "nocard.pt")
    card_path(bad["no card"]).unlink()
    scene = _write(root / "can.yaml", {"format": "msdm-scene/1", "objects": [
        {"class": "master_chef_can", "xyz": [0.0, 0.14, 0.0]}]})
    return root, scene, bad, marker


def _copy_weights(src: Path, dst: Path) -> Path:
    dst.write_bytes(src.read_bytes())
    card_path(dst).write_text(card_path(src).read_text().replace(src.name, dst.name))
    return dst


def _fix_card(path: Path) -> None:
    """Give the card the file's own checksum: only the loader's own checks remain."""
    card = json.loads(card_path(path).read_text())
    card["sha256"] = sha256_of(path)
    card_path(path).write_text(json.dumps(card))


@pytest.mark.parametrize("case, expected", [
    ("truncated", "does not match the sha256"), ("corrupt", "is corrupt"),
    ("code", "is not a weights file msdm_drake wrote"), ("wrong grid", "voxel size 0.04 m"),
    ("wrong kind", "holds a 'push' model"), ("wrong classes", "predicts 14 classes"),
    ("no card", "model card"),
])
def test_bad_weights_files_are_refused_by_msdm_run(tally, weights, case, expected):
    root, scene, bad, marker = weights
    scenario = _write(root / f"episode_{case.replace(' ', '_')}.yaml",
                      {"default": {"voxel_size": 0.02, "completion_weights": str(bad[case])}})
    message = _refused(tally, "weights file", ["run", "--scene", str(scene), "--agent", "msm",
                                               "--budget", "1", "--seed", "0",
                                               "--kinematic-views", "--scenario-file",
                                               str(scenario)], bad[case])
    assert expected in message
    assert not marker.exists()  # The pickled code never ran.


def test_a_checkpoint_with_code_is_refused_and_not_run(tmp_path, weights):
    """Resuming training reads the checkpoint with weights_only=True too."""
    marker = weights[3]
    ckpt = tmp_path / "w.ckpt"
    torch.save({"version": 1, "model": _Payload(marker)}, ckpt)
    net = CompletionModel.create(GRID, base_channels=4, levels=1).net
    with pytest.raises(MsdmError, match=r"w.ckpt is not a checkpoint msdm_drake wrote"):
        resume_checkpoint(ckpt, resume_fields={}, net=net,
                          optimizer=torch.optim.Adam(net.parameters()), what="completion")
    assert not marker.exists()
