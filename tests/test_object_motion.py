"""The true motion field of a push (``object_motion``), the warp it drives (``push_prior``)
and the push dataset serving it."""

import json

import numpy as np
import pytest
import torch
from column_views import column_views
from tiny_datasets import dataset_fixture

from msdm_drake.errors import MsdmError
from msdm_drake.learning.object_motion import motion_field, push_motion_field
from msdm_drake.learning.push_dataset import (
    PushDataset,
    collate_pushes,
    write_push_manifest,
    write_push_shard,
)
from msdm_drake.learning.push_prior import warp_belief
from msdm_drake.mapping.belief import NUM_CLASSES
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.mapping.metrics import occupancy_iou
from msdm_drake.scene.scene_file import Scene, SceneObject, scene_to_dict

GRID = VoxelGrid(0.02)  # 40 x 20 x 20, x in [-0.4, 0.4], y in [0, 0.4]
NUM_VIEWS = 4


def _box(x, y, yaw=0.0):
    return Scene((SceneObject("sugar_box", (x, y, 0.0), (0.0, 0.0, yaw)),), "one box")


def _columns(gt):
    return gt.occupancy.any(axis=2)


def test_a_translated_box_moves_by_its_translation_and_leaves_unknown_columns():
    before, after = _box(0.0, 0.15), _box(0.04, 0.21)
    field = motion_field(before, after, [0], GRID)
    now, was = _columns(ground_truth(after, GRID)), _columns(ground_truth(before, GRID))
    np.testing.assert_allclose(field.displacement[now], [[0.04, 0.06]] * int(now.sum()),
                               atol=1e-6)
    assert np.array_equal(~field.known, was & ~now)
    assert np.all(field.displacement[~now] == 0.0)


def test_a_turned_box_moves_its_columns_around_its_axis():
    before, after = _box(0.0, 0.2), _box(0.0, 0.2, 90.0)
    field = motion_field(before, after, [0], GRID)
    xs, ys, _ = GRID.axis_centres()
    now = _columns(ground_truth(after, GRID))
    i, j = np.nonzero(now)
    c = np.stack((xs[i], ys[j]), axis=1) - [0.0, 0.2]
    # Turned by +90 degrees: the content now at c stood at R(-90) c, so d = c - R(-90) c.
    source = np.stack((c[:, 1], -c[:, 0]), axis=1)
    np.testing.assert_allclose(field.displacement[now], c - source, atol=1e-5)


def test_a_lost_object_leaves_unknown_columns_and_bad_records_are_refused(tmp_path):
    before = Scene((SceneObject("sugar_box", (-0.2, 0.15, 0.0)),
                    SceneObject("mug", (0.2, 0.15, 0.0))), "two")
    after = Scene((SceneObject("mug", (0.2, 0.17, 0.0)),), "two")
    field = motion_field(before, after, [1], GRID)
    assert not field.known[_columns(ground_truth(_box(-0.2, 0.15), GRID))].any()
    with pytest.raises(MsdmError, match="1 objects after the push but 2 indices"):
        motion_field(before, after, [0, 1], GRID)
    with pytest.raises(MsdmError, match="missing"):
        push_motion_field(tmp_path / "push_00000.json", GRID)
    (tmp_path / "push_00001.json").write_text(json.dumps({"scene_before": {}}))
    with pytest.raises(MsdmError, match="push_00001.json scene_before: format"):
        push_motion_field(tmp_path / "push_00001.json", GRID)
    (tmp_path / "push_00002.json").write_text(json.dumps(
        {"scene_before": scene_to_dict(before), "scene_after": scene_to_dict(after)}))
    with pytest.raises(MsdmError, match="push_00002.json cannot be read: 'outcome'"):
        push_motion_field(tmp_path / "push_00002.json", GRID)


def test_warping_the_truth_by_the_true_motion_gives_the_truth_after_the_push():
    before, after = _box(0.02, 0.12, 10.0), _box(0.05, 0.2, 25.0)
    field = motion_field(before, after, [0], GRID)
    pre, post = ground_truth(before, GRID).occupancy, ground_truth(after, GRID).occupancy
    alpha = torch.from_numpy(1.0 + 50.0 * pre)[None].float()
    beta = torch.from_numpy(51.0 - 50.0 * pre)[None].float()
    sem = torch.ones((1,) + GRID.shape[:2] + (NUM_CLASSES,))
    xs, ys, _ = (torch.tensor(a, dtype=torch.float32) for a in GRID.axis_centres())
    a, b, _ = warp_belief(alpha, beta, sem, torch.zeros_like(alpha),
                          torch.from_numpy(field.displacement)[None], xs, ys)
    p = (a / (a + b))[0].numpy()
    p[~field.known] = 0.0       # vacated columns: what v_a's residual must clear
    assert occupancy_iou(p, post) > 0.85 > occupancy_iou(pre.astype(float), post)


# --- a push dataset with records ---------------------------------------------------------

def _sample(rng):
    """One box pushed along +y (with a little turn) by a fingertip at z bin 1."""
    x, y = rng.uniform(-0.25, 0.25), rng.uniform(0.1, 0.2)
    shift, yaw = rng.uniform(0.04, 0.08), rng.uniform(0.0, 20.0)
    before, after = _box(x, y), _box(x, y + shift, yaw)
    gt = {s: ground_truth(scene, GRID) for s, scene in (("pre", before), ("post", after))}
    hits, free, votes = column_views(rng, gt["pre"].occupancy, gt["pre"].semantic, NUM_VIEWS,
                                     0.6)
    xs, ys, zs = GRID.axis_centres()
    i = int(np.argmin(np.abs(xs - x)))
    j0 = int(np.argmin(np.abs(ys - (y - 0.05))))
    j1 = int(np.argmin(np.abs(ys - (y - 0.05 + shift))))
    swept = np.zeros(GRID.shape, bool)
    swept[i, j0:j1 + 1, 0:3] = True
    arrays = dict(gt_occ_pre=gt["pre"].occupancy, gt_occ_post=gt["post"].occupancy,
                  gt_sem_pre=gt["pre"].semantic, gt_sem_post=gt["post"].semantic, hits=hits,
                  free=free, sem=votes, views=np.arange(NUM_VIEWS), swept=swept,
                  start=np.array([xs[i], ys[j0], zs[1]]), end=np.array([xs[i], ys[j1], zs[1]]),
                  push_height=zs[1])
    record = {"scene_before": scene_to_dict(before), "scene_after": scene_to_dict(after),
              "outcome": {"kept": [0]}}
    return arrays, record


dataset = dataset_fixture("push", _sample, write_push_shard, write_push_manifest, GRID,
                          NUM_VIEWS, seed=1)


def test_the_dataset_serves_the_motion_field_mirrored_with_the_push(dataset):
    data, plain_data = PushDataset(dataset, augment=True, motion=True, seed=3), \
        PushDataset(dataset, motion=True)
    xs, ys, _ = (torch.tensor(a, dtype=torch.float32) for a in GRID.axis_centres())
    mirrored = 0
    for i in range(len(data)):
        item, plain = data[i], plain_data[i]
        if item.start[0] != plain.start[0]:
            mirrored += 1
            assert torch.equal(item.motion, plain.motion.flip(0) * torch.tensor([-1.0, 1.0]))
            assert torch.equal(item.motion_known, plain.motion_known.flip(0))
        pre, post = item.gt_occ_pre[None], item.gt_occ_post.numpy() > 0.5
        a, b, _ = warp_belief(1 + 50 * pre, 51 - 50 * pre,
                              torch.ones((1,) + GRID.shape[:2] + (NUM_CLASSES,)),
                              torch.zeros_like(pre), item.motion[None], xs, ys)
        p = (a / (a + b))[0] * item.motion_known[..., None]
        # Nearest-column warping of a small box on 2 cm columns: IoU 0.67-1.
        assert occupancy_iou(p.numpy(), post) > 0.6 > occupancy_iou(pre[0].numpy(), post)
    assert 0 < mirrored < len(data)
    batch = collate_pushes([data[0], data[1]])
    assert batch.motion.shape == (2,) + GRID.shape[:2] + (2,)
    assert collate_pushes([PushDataset(dataset)[0]]).motion is None
