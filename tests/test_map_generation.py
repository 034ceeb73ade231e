"""``msdm generate maps``: scene kinds, the handcrafted and pushed training scenes, one shard."""

import json

import numpy as np
import pytest

from msdm_drake.data.dataset_dir import observed_views, world_record
from msdm_drake.data.generate_maps import MapGenerationJob, generate_maps, generation_record
from msdm_drake.data.pushed_scenes import PushedScenes
from msdm_drake.data.scene_kinds import scene_kind
from msdm_drake.errors import MsdmError
from msdm_drake.learning.map_dataset import load_npz, read_manifest
from msdm_drake.scene.handcrafted import TRAINING_SEEDS, sample_handcrafted
from msdm_drake.scene.sampler import SCENE_KINDS
from msdm_drake.scene.scene_geometry import find_geometry_problems
from msdm_drake.scene.settle import sample_settled_scene
from msdm_drake.scene.station import StationConfig
from msdm_drake.systems.episode_diagram import load_episode_config


def test_kinds_cycle_over_the_scene_index():
    assert [scene_kind(i) for i in range(4)] == ["random", "structured"] * 2
    kinds = ("random", "structured", "handcrafted")
    assert [scene_kind(i, kinds) for i in range(4)] == [*kinds, "random"]


def test_handcrafted_training_scenes_are_valid_deterministic_and_apart_from_the_committed_set():
    scenes = [sample_handcrafted(seed) for seed in range(6)]
    assert sample_handcrafted(3) == scenes[3]
    for scene in scenes:
        assert not find_geometry_problems(scene)
        template, candidate_seed = scene.name.split("_")[1:]
        assert TRAINING_SEEDS[0] <= int(candidate_seed) < TRAINING_SEEDS[1]
        assert len(scene.objects) >= 3  # the hidden object, its occluders, distractors
    assert len({s.name.split("_")[1] for s in scenes}) > 1  # more than one template


def test_a_pushed_scene_is_the_settled_scene_moved_by_one_push_and_is_deterministic():
    seed = 9000001
    before = sample_settled_scene(SCENE_KINDS[seed % 2], seed).scene
    maker = PushedScenes()
    after = maker.scene(seed)
    assert maker.scene(seed) == after
    assert {o.class_name for o in after.objects} <= {o.class_name for o in before.objects}
    assert after.objects and after.name == before.name
    moved = [np.linalg.norm(np.subtract(a.xyz, b.xyz)) for a, b in zip(after.objects,
                                                                     before.objects)]
    assert len(after.objects) < len(before.objects) or max(moved) > 0.005


def test_a_manifest_with_pushed_scenes_records_their_push_settings():
    pushed = generation_record(MapGenerationJob(out="x", scenes=1, kinds=("random", "pushed")))
    assert pushed["pushed"]["sampler"]["max_length"] == 0.15
    assert pushed["pushed"]["time_step"] > 0
    assert "realtime_rate" not in pushed["pushed"]["execution"]
    assert generation_record(MapGenerationJob(out="x", scenes=1)) == {
        "seed": 0, "kinds": ["random", "structured"],
        "world": world_record(StationConfig(), None)}
    assert json.loads(json.dumps(pushed)) == pushed   # compares equal once read back


def test_unknown_kind_is_a_clear_error(tmp_path):
    with pytest.raises(MsdmError, match="scene kinds must be some of random, structured, "
                                        "dense, hard, handcrafted, pushed, got bogus"):
        generate_maps(MapGenerationJob(out=str(tmp_path), scenes=1, kinds=("bogus",)),
                      progress=False)
    with pytest.raises(MsdmError, match="got none"):
        generate_maps(MapGenerationJob(out=str(tmp_path), scenes=1, kinds=()), progress=False)


def test_a_handcrafted_shard_holds_its_objects_and_every_view(tmp_path):
    generate_maps(MapGenerationJob(out=str(tmp_path), scenes=1, seed=7, kinds=("handcrafted",)),
                  progress=False)
    manifest = read_manifest(tmp_path)
    arrays = load_npz(tmp_path / manifest.shards[0], ("gt_occ", "gt_sem", "hits"), "map shard")
    assert arrays["gt_occ"].sum() > 0 and (arrays["gt_sem"] > 0).any()
    assert arrays["hits"].shape[0] == manifest.num_views
    assert np.any(arrays["hits"].reshape(manifest.num_views, -1).sum(1) > 0)


def test_a_rerun_with_other_parameters_is_refused_before_anything_is_written(tmp_path):
    job = MapGenerationJob(out=str(tmp_path), scenes=1, seed=7, kinds=("handcrafted",))
    generate_maps(job, progress=False)
    assert read_manifest(tmp_path).generation == {
        "seed": 7, "kinds": ["handcrafted"],
        "world": json.loads(json.dumps(world_record(StationConfig(), None)))}
    before = {p.name: p.stat().st_mtime_ns for p in tmp_path.iterdir()}
    for other, named in (({"seed": 8}, "seed 7 there, 8 asked"),
                         ({"kinds": ("random",)}, "kinds ['handcrafted'] there"),
                         ({"voxel_size": 0.02}, "voxel_size 0.01 there, 0.02 asked")):
        with pytest.raises(MsdmError, match=named.replace("[", r"\[").replace("]", r"\]")):
            generate_maps(MapGenerationJob(**{**job.__dict__, "scenes": 2, **other}),
                          progress=False)
    assert {p.name: p.stat().st_mtime_ns for p in tmp_path.iterdir()} == before
    generate_maps(job, progress=False)  # The same arguments resume (here: nothing left).
    # A manifest from before the record existed: only its voxel size can be checked.
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    del manifest["generation"]
    (tmp_path / "manifest.json").write_text(json.dumps(manifest))
    generate_maps(MapGenerationJob(**{**job.__dict__, "seed": 9}), progress=False)
    with pytest.raises(MsdmError, match="voxel_size"):
        generate_maps(MapGenerationJob(**{**job.__dict__, "voxel_size": 0.02}), progress=False)
    (tmp_path / "manifest.json").write_text('{"format": "msdm-pushes/1"}')
    with pytest.raises(MsdmError, match="holds no msdm-maps/1 dataset"):
        generate_maps(job, progress=False)


def test_a_dataset_of_the_authors_world_observes_a_subset_of_its_array_views(tmp_path):
    """The low compartment's grid, a few of the 234 array views per scene (drawn per seed),
    and a rerun in another world refused."""
    station = load_episode_config(None, "authors").station
    job = MapGenerationJob(out=str(tmp_path), scenes=1, seed=3, kinds=("hard",),
                           station=station, views_per_scene=4)
    generate_maps(job, progress=False)
    manifest = read_manifest(tmp_path)
    assert manifest.shape == (80, 40, 31) and manifest.num_views == 4
    arrays = load_npz(tmp_path / manifest.shards[0], ("hits", "views"), "map shard")
    assert arrays["hits"].shape == (4, 80, 40, 31)
    np.testing.assert_array_equal(arrays["views"], observed_views(234, 4, 3))
    assert len(set(observed_views(234, 4, 3)) ^ set(observed_views(234, 4, 4))) > 0
    np.testing.assert_array_equal(observed_views(10, None, 3), np.arange(10))
    with pytest.raises(MsdmError, match="world"):
        generate_maps(MapGenerationJob(out=str(tmp_path), scenes=2, seed=3, kinds=("hard",)),
                      progress=False)
    narrow = load_episode_config(None, "authors").station  # The same world but the camera.
    narrow.camera = StationConfig().camera
    with pytest.raises(MsdmError, match="'focal_x': 577.29"):
        generate_maps(MapGenerationJob(out=str(tmp_path), scenes=2, seed=3, kinds=("hard",),
                                       station=narrow, views_per_scene=4), progress=False)
