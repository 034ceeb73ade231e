"""Held-out completion figures (``eval.completion_eval``) on a constructed dataset whose
answers are known: every view sees exactly the box's voxels as hits."""

import json
import shutil

import numpy as np
import pytest

from msdm_drake.eval.completion_eval import (
    completion_curve,
    evaluate_completion,
    validation_evidence,
    validation_scenes,
)
from msdm_drake.learning.map_dataset import split_scenes, write_manifest, write_map_shard
from msdm_drake.mapping.belief import NUM_CLASSES
from msdm_drake.mapping.grid import VoxelGrid

GRID = VoxelGrid(0.02)
VIEWS = 3


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    root = tmp_path_factory.mktemp("maps_test")
    occ = np.zeros(GRID.shape, np.uint8)
    occ[10:14, 5:8, :6] = 1
    sem = np.zeros(GRID.shape[:2], np.uint8)
    sem[10:14, 5:8] = 4
    hits = np.repeat(occ[None].astype(np.float32), VIEWS, axis=0)
    free = np.zeros_like(hits)
    free[:, :, :5, :] = 1.0  # the rows in front of the box
    votes = np.zeros((VIEWS,) + GRID.shape[:2] + (NUM_CLASSES,), np.float32)
    votes[:, 10:14, 5:8, 4] = 1.0
    write_map_shard(root / "scene_00000.npz", gt_occ=occ, gt_sem=sem, hits=hits, free=free,
                    sem=votes, views=np.arange(VIEWS))
    write_manifest(root, voxel_size=GRID.voxel_size, shape=GRID.shape, num_classes=NUM_CLASSES,
                   num_views=VIEWS, shards=["scene_00000.npz"])
    return root


def test_curve_follows_iou_and_false_occupied_view_by_view(dataset):
    curve = completion_curve(dataset, {"naive": None}, views=VIEWS, progress=False)["naive"]
    assert curve["occ_iou"] == [1.0] * VIEWS  # each view hits exactly the box
    assert curve["false_occupied"] == [0.0] * VIEWS
    # Five agreeing naive views make a voxel confident: none is after three.
    assert curve["objects_confident_free"] == [0.0] * VIEWS
    assert curve["0.9"] == [0.0] * VIEWS
    assert curve["0.8"][0] < curve["0.8"][-1]  # two views of free rows reach b >= 0.8


def test_evaluate_completion_scores_the_naive_map(dataset):
    result = evaluate_completion(dataset, {"naive": None}, views=2, repeats=1, progress=False)
    assert result["naive"]["occ_iou"] == pytest.approx(1.0)


def test_every_two_updaters_are_compared_scene_by_scene(dataset, monkeypatch):
    from msdm_drake.eval import completion_eval
    from msdm_drake.mapping.naive_update import NaiveUpdater, NaiveWeights

    class Blind:  # Keeps the prior: p = 0.5 everywhere, nothing above the 0.5 threshold.
        def update(self, belief, evidence):
            return belief

    monkeypatch.setattr(completion_eval, "_updaters",
                        lambda models, grid: {"naive": NaiveUpdater(NaiveWeights()),
                                              "blind": Blind()})
    result = evaluate_completion(dataset, {"naive": None, "blind": None}, views=2, repeats=2,
                                 progress=False)
    d = result["_paired"]["naive - blind"]
    assert d["occ_iou"]["n"] == 1 and d["occ_iou"]["mean"] == pytest.approx(1.0)
    assert d["occ_iou"]["better"] == 1
    assert d["occ_ece"]["mean"] == pytest.approx(result["naive"]["occ_ece"]
                                                 - result["blind"]["occ_ece"])
    assert (d["occ_ece"]["better"] == 1) == (d["occ_ece"]["mean"] < 0)


def test_validation_evidence_reads_the_weights_own_validation_split(dataset, tmp_path):
    root = tmp_path / "maps"
    root.mkdir()
    shards = [f"scene_{i:05d}.npz" for i in range(4)]
    for name in shards:
        shutil.copy(dataset / "scene_00000.npz", root / name)
    write_manifest(root, voxel_size=GRID.voxel_size, shape=GRID.shape, num_classes=NUM_CLASSES,
                   num_views=VIEWS, shards=shards)
    weights = tmp_path / "completion.pt"
    weights.with_suffix(".json").write_text(json.dumps(
        {"training": {"data_dir": str(root), "val_fraction": 0.5, "split_seed": 3}}))
    manifest, val_ids = validation_scenes(weights)
    assert list(manifest.shards) == shards and val_ids == split_scenes(4, 0.5, 3)[1]
    assert len(val_ids) == 2
    items = list(validation_evidence(weights, views=2))
    assert len(items) == 2 and all(len(evidence) == 2 for _, evidence in items)
    assert len(list(validation_evidence(weights, views=2, scenes=1))) == 1
