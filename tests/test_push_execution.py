"""Push execution in the station's physics, push-dataset generation, and the push commands."""

import json
from pathlib import Path

import numpy as np
import pytest
from pydrake.multibody.plant import MultibodyPlantConfig

from msdm_drake.cli import main
from msdm_drake.data import generate_pushes as gp
from msdm_drake.data.push_execution import (
    CONTACT_SLACK,
    ExecutionConfig,
    execute_push,
    place_after_push,
    valid_scene,
)
from msdm_drake.errors import MsdmError
from msdm_drake.learning.push_dataset import (
    PushDataset,
    read_push_manifest,
    read_push_shard,
    write_push_manifest,
)
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.naive_update import observation_evidence
from msdm_drake.planning.push_motion import PushPlanner
from msdm_drake.planning.push_sampler import PushCandidate, PushSamplerConfig
from msdm_drake.scene.catalog import DEFAULT_CATALOG
from msdm_drake.scene.scene_file import Scene, SceneObject, load_scene, save_scene
from msdm_drake.scene.scene_geometry import object_bounds_S
from msdm_drake.scene.shelf import WORKSPACE_MAX
from msdm_drake.scene.sleeping_objects import SleepConfig
from msdm_drake.scene.station import ShelfStation, StationConfig
from msdm_drake.scene.views import make_kinematic_model

BOX = Scene((SceneObject("wood_block", (0.0, 0.12, 0.0)),), name="one_box")


@pytest.fixture(scope="module")
def pushed():
    """The wood block (8.5 cm cube footprint, front face at y = 7.75 cm) pushed along +y
    through its centre at 4.5 cm height, fingertip from y = 3 cm to 15 cm."""
    station = ShelfStation(BOX)
    planner = PushPlanner(make_kinematic_model(), grid=VoxelGrid(0.01))
    candidate = PushCandidate.between([0.0, 0.03, 0.045], [0.0, 0.15, 0.045])
    (planned,) = planner.plan_candidates([candidate], station.arm_positions())
    return station, planned, execute_push(station, planned.plan)


def test_push_moves_the_box_along_y_and_it_stays(pushed):
    station, _, outcome = pushed
    assert outcome.completed and not outcome.lost and outcome.kept == (0,)
    dx, dy, dz = outcome.displacement[0]
    assert dy > 0.02 and abs(dx) < 0.25 * dy and abs(dz) < 0.005
    (box,) = outcome.scene.objects
    assert abs(box.rpy_deg[0]) < 5 and abs(box.rpy_deg[1]) < 5  # Not tipped over.
    assert 0.0 < outcome.max_tracking_error < 0.01
    assert outcome.still_moving == () and outcome.simulated == (0,)
    # The station now holds the new configuration.
    np.testing.assert_allclose(station.object_poses()[0].translation(), box.xyz, atol=1e-9)


def test_outcome_scene_round_trips(pushed, tmp_path):
    _, _, outcome = pushed
    scene, removed = valid_scene(outcome)
    assert removed == ()
    path = tmp_path / "after.yaml"
    save_scene(scene, path)
    loaded = load_scene(path)
    assert [o.class_name for o in loaded.objects] == ["wood_block"]
    np.testing.assert_allclose(loaded.objects[0].xyz, scene.objects[0].xyz, atol=1e-4)


def test_an_object_just_outside_the_shelf_stays_and_one_far_out_is_lost():
    # 6 mm into the board:
    box = SceneObject("cracker_box", (0.0, 0.2, -0.006), (0.0, 0.0, 0.0), 1.0)
    kept, reason = place_after_push(box, DEFAULT_CATALOG)
    assert reason is None and kept.xyz[2] == pytest.approx(0.0, abs=1e-6)
    assert kept.xyz[:2] == box.xyz[:2] and kept.rpy_deg == box.rpy_deg
    _, hi = object_bounds_S(box, DEFAULT_CATALOG)
    depth = WORKSPACE_MAX[1] - hi[1]                       # how far the box may still go back
    for overshoot, lost in ((0.5 * CONTACT_SLACK, False), (3 * CONTACT_SLACK, True)):
        back = SceneObject("cracker_box", (0.0, 0.2 + depth + overshoot, 0.0), (0.0, 0.0, 0.0), 1.0)
        placed, reason = place_after_push(back, DEFAULT_CATALOG)
        if lost:
            assert reason.startswith("pushed out of the workspace along y") and placed == back
        else:
            assert reason is None
            assert object_bounds_S(placed, DEFAULT_CATALOG)[1][1] <= WORKSPACE_MAX[1] + 1e-9
    fallen = SceneObject("cracker_box", (0.0, -0.1, -0.5), (0.0, 0.0, 0.0), 1.0)
    assert place_after_push(fallen, DEFAULT_CATALOG)[1] == "pushed off the shelf"


def test_sleeping_does_not_change_a_lone_push(pushed):
    station, planned, outcome = pushed
    station.set_scene(BOX)
    awake = execute_push(station, planned.plan, ExecutionConfig(sleep=SleepConfig(enabled=False)))
    np.testing.assert_allclose(awake.displacement, outcome.displacement, atol=2e-3)


def test_arm_elsewhere_is_an_error_without_move(pushed):
    from msdm_drake.errors import MsdmError

    station, planned, _ = pushed
    station.set_scene(BOX)
    station.set_arm_positions(planned.plan.q_start)
    with pytest.raises(MsdmError, match="push plan starts at"):
        execute_push(station, planned.plan, ExecutionConfig(move_arm_to_start=False))


def test_tiny_generation_writes_readable_shards_and_resumes(tmp_path, monkeypatch):
    out = tmp_path / "pushes"
    job = gp.PushGenerationJob(out=str(out), scenes=1, seed=3, objects=3)
    result = gp.generate_pushes(job, progress=False)
    assert result == {"out": str(out), "shards": 1, "skipped": []}
    manifest = read_push_manifest(out)
    assert list(manifest.shards) == [gp.shard_name(0)]
    assert manifest.generation == json.loads(json.dumps(gp.generation_record(job)))
    assert manifest.generation["retry_seed_stride"] == gp.RETRY_SEED_STRIDE
    arrays = read_push_shard(manifest, 0)
    assert arrays["views"].shape[0] == manifest.num_views >= 30  # Every candidate view.
    assert arrays["swept"].any() and arrays["gt_occ_pre"].any() and arrays["hits"].any()
    assert float(arrays["push_height"]) == pytest.approx(job.sampler.push_height)
    item = PushDataset(out, max_views=2)[0]
    assert item.hits.shape[0] in (1, 2) and item.start.shape == (3,)
    meta = json.loads((out / "push_00000.json").read_text())
    assert meta["push"]["plan_ok"] and meta["outcome"]["completed"]
    assert len(meta["scene_before"]["objects"]) == len(meta["outcome"]["kept"]) + len(
        meta["outcome"]["lost"])
    stamp = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}

    def no_redo(*args, **kwargs):
        raise AssertionError("a finished sample was generated again")

    monkeypatch.setattr(gp, "_generate_one", no_redo)
    gp.generate_pushes(job, progress=False)
    for name in stamp:
        if name.endswith(".npz"):
            assert (out / name).stat().st_mtime_ns == stamp[name]


def test_the_belief_views_are_drawn_from_the_views_a_sample_observed():
    """A dataset observing a subset of the candidate views (``--views-per-scene``) builds
    the pre-push belief from that subset."""
    station, grid = ShelfStation(BOX), VoxelGrid(0.01)
    observed = (3, 11, 20)
    evidence = {k: observation_evidence(grid, station.renderer.observe(k)) for k in observed}
    for seed in range(4):
        _, chosen, _ = gp.prepare_pushes(station, grid, np.random.default_rng(seed), 2,
                                         PushSamplerConfig(), evidence)
        assert len(chosen) == 2 and set(chosen) <= set(observed)
    np.testing.assert_allclose(station.arm_positions(), station.views.q[chosen[-1]])


def test_a_rerun_with_another_seed_or_plant_step_is_refused(tmp_path, monkeypatch):
    job = gp.PushGenerationJob(out=str(tmp_path), scenes=2, seed=3)
    write_push_manifest(tmp_path, voxel_size=job.voxel_size, shape=(80, 40, 40),
                        num_classes=15, num_views=36, shards=[],
                        generation=gp.generation_record(job))

    def no_run(*args, **kwargs):
        raise AssertionError("generation ran")

    monkeypatch.setattr(gp, "_generate_one", no_run)
    with pytest.raises(MsdmError, match="seed 3 there, 4 asked"):
        gp.generate_pushes(gp.PushGenerationJob(out=str(tmp_path), scenes=2, seed=4),
                           progress=False)
    finer = gp.PushGenerationJob(out=str(tmp_path), scenes=2, seed=3, station=StationConfig(
        plant=MultibodyPlantConfig(time_step=0.002)))
    with pytest.raises(MsdmError, match="time_step 0.004 there, 0.002 asked"):
        gp.generate_pushes(finer, progress=False)
    low = gp.PushGenerationJob(out=str(tmp_path), scenes=2, seed=3,
                               station=StationConfig(clear_height=0.31))
    with pytest.raises(MsdmError, match="world"):
        gp.generate_pushes(low, progress=False)
    dense = gp.PushGenerationJob(out=str(tmp_path), scenes=2, seed=3, kinds=("dense", "hard"))
    with pytest.raises(MsdmError, match=r"kinds \['random', 'structured'\] there"):
        gp.generate_pushes(dense, progress=False)
    with pytest.raises(MsdmError, match="scene kinds must be some of"):
        gp.generate_pushes(gp.PushGenerationJob(out=str(tmp_path), scenes=2, kinds=("odd",)),
                           progress=False)


def test_a_dataset_from_before_a_sampler_parameter_resumes_at_its_default(tmp_path):
    job = gp.PushGenerationJob(out=str(tmp_path), scenes=1, seed=3)
    old = gp.generation_record(job)
    del old["sampler"]["min_push_angle_deg"]  # The record of a version without the field.
    write_push_manifest(tmp_path, voxel_size=job.voxel_size, shape=(80, 40, 40),
                        num_classes=15, num_views=36, shards=[gp.shard_name(0)], generation=old)
    (tmp_path / gp.shard_name(0)).touch()  # Done: a resume has nothing left to run.
    gp.generate_pushes(job, progress=False)
    oblique = gp.PushGenerationJob(out=str(tmp_path), scenes=1, seed=3,
                                   sampler=PushSamplerConfig(min_push_angle_deg=45.0))
    with pytest.raises(MsdmError, match="sampler"):
        gp.generate_pushes(oblique, progress=False)


def test_a_sample_without_push_is_skipped_and_recorded(tmp_path, monkeypatch):
    class NoPush:
        def __init__(self, voxel_size, station):
            self.grid = VoxelGrid(voxel_size)
            self.key = gp.station_key(station)

        def attempt(self, job, i, attempt):
            return None, f"no push candidates in the belief (attempt {attempt})"

    monkeypatch.setattr(gp, "PushWorker", NoPush)
    monkeypatch.setattr(gp, "_generator", None)
    out = tmp_path / "pushes"
    job = gp.PushGenerationJob(out=str(out), scenes=2, seed=5, max_attempts=2)
    assert gp.generate_pushes(job, progress=False)["skipped"] == [0, 1]
    lines = [json.loads(line) for line in (out / gp.SKIPPED_FILE).read_text().splitlines()]
    assert [r["sample"] for r in lines] == [0, 1]
    assert [a["scene_seed"] for a in lines[1]["attempts"]] == [6, 6 + gp.RETRY_SEED_STRIDE]
    assert not (out / "manifest.json").exists()  # No shard yet.
    monkeypatch.setattr(gp, "_generate_one", lambda args: pytest.fail("skipped sample redone"))
    assert gp.generate_pushes(job, progress=False)["skipped"] == [0, 1]


def test_cli_push_sample_json(tmp_path, capsys):
    path = tmp_path / "box.yaml"
    save_scene(BOX, path)
    assert main(["push", "sample", "--scene", str(path), "--seed", "1", "--k", "3",
                 "--json"]) == 0
    records = json.loads(capsys.readouterr().out)
    assert 1 <= len(records) <= 3
    for r in records:
        assert {"start", "end", "length", "plan_ok", "reason", "planning_time",
                "swept_voxels", "rank"} <= set(r)
        assert len(r["start"]) == 3 and len(r["end"]) == 3 and r["length"] > 0
        assert (r["swept_voxels"] > 0) == bool(r["plan_ok"]) and (r["reason"] == "") == bool(
            r["plan_ok"])


def test_cli_push_execute_writes_a_valid_scene(tmp_path, capsys):
    path, out = tmp_path / "box.yaml", tmp_path / "after.yaml"
    save_scene(BOX, path)
    assert main(["push", "execute", "--scene", str(path), "--seed", "1", "--k", "3",
                 "--out", str(out), "--json"]) == 0
    record = json.loads(capsys.readouterr().out)
    assert record["push"]["plan_ok"] and record["push"]["rank"] == 0
    assert record["outcome"]["completed"]
    after = load_scene(out)
    assert after.name == "one_box_pushed" and len(after.objects) + len(
        record["outcome"]["lost"]) + len(record["removed"]) == 1


def test_cli_train_push_names_missing_completion_weights(tmp_path, capsys):
    missing = tmp_path / "nope.pt"
    assert main(["train", "push", "--data", str(tmp_path), "--out", str(tmp_path / "p.pt"),
                 "--completion", str(missing)]) == 2
    err = capsys.readouterr().err
    assert str(missing) in err and "--completion none" in err and err.count("\n") == 1


def test_retried_samples_never_draw_the_evaluation_scenes():
    """A retry's scene seed stays out of every random-scene range the committed batches
    evaluate on (for datasets seeded from 0 up to a million samples)."""
    from msdm_drake.config_files import load_config
    from msdm_drake.eval.batch_config import BatchConfig

    ranges = []
    for name in ("fig3", "small", "table1"):
        path = Path(__file__).parents[1] / "experiments" / f"{name}.yaml"
        for scene_set in load_config(path, BatchConfig, defaults=BatchConfig()).scene_sets:
            if scene_set.random is not None:
                ranges.append((scene_set.random.first_seed,
                               scene_set.random.first_seed + scene_set.random.count))
    assert ranges  # fig3, small, table1
    job = gp.PushGenerationJob(out="unused", scenes=1)
    for lo, hi in ranges:
        for attempt in range(1, job.max_attempts):
            first = attempt * gp.RETRY_SEED_STRIDE  # seed 0, sample 0
            assert first >= hi or first + 10**6 <= lo, (lo, hi, attempt)
