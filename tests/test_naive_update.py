"""Naive projective update against analytic depth images (no renderer)."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pydrake.common.yaml import yaml_load_typed
from pydrake.math import RigidTransform, RollPitchYaw
from synthetic_depth import intrinsics, junk_depth_images, junk_label_images, look_at, observation

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.naive_update import (
    Evidence,
    NaiveUpdater,
    NaiveWeights,
    SensorModel,
    apply_evidence,
    integrate,
    observation_evidence,
)
from msdm_drake.scene.observation import Observation

WALL = ([-0.3, 0.2, 0.0], [0.3, 0.35, 0.4], 3)  # a box whose front face is the plane y = 0.2
EYE, TARGET = [0.0, -0.3, 0.2], [0.0, 0.5, 0.2]  # frontal view of the wall along +y


def pixel_of(grid, obs, margin=1.0):
    """Oracle: voxel centres projected independently; True where well inside the image."""
    p_C = obs.X_SC.inverse().multiply(grid.centres().reshape(-1, 3).T)
    uvw = obs.K @ p_C
    u, v = uvw[0] / uvw[2], uvw[1] / uvw[2]
    H, W = obs.depth.shape
    ok = (uvw[2] > 0) & (u > margin) & (u < W - 1 - margin) & (v > margin) & (v < H - 1 - margin)
    return ok.reshape(grid.shape)


def ground_truth(grid, boxes):
    c = grid.centres()
    occ = np.zeros(grid.shape, bool)
    sem = np.zeros(grid.shape[:2], np.uint8)
    for lower, upper, lab in boxes:
        inside = np.all((c > lower) & (c < upper), axis=-1)
        occ |= inside
        sem[inside.any(-1)] = lab
    return occ, sem


@pytest.mark.parametrize("voxel_size", [0.01, 0.005])
def test_frontal_wall_marks_surface_hit_and_front_free(voxel_size):
    grid = VoxelGrid(voxel_size)
    obs = observation(EYE, TARGET, [WALL])
    e = observation_evidence(grid, obs)
    xs, ys, zs = grid.axis_centres()
    region = (np.abs(xs) < 0.15)[:, None, None] & (np.abs(zs - 0.2) < 0.15)[None, None, :]
    region = region & pixel_of(grid, obs)
    surface = int(round(0.2 / voxel_size))  # first voxel layer behind y = 0.2
    in_front = (ys < 0.2)[None, :, None] & region
    np.testing.assert_array_equal(e.free[in_front], 1.0)
    np.testing.assert_array_equal(e.hits[in_front], 0.0)
    np.testing.assert_array_equal(e.hits[:, surface][region[:, surface]], 1.0)
    behind_wall = np.abs(xs) < 0.29  # rays beside the wall's ends reach farther
    np.testing.assert_array_equal(e.free[behind_wall, surface:], 0.0)
    np.testing.assert_array_equal(e.hits[:, surface + 1 :], 0.0)
    assert set(np.unique(e.hits)) <= {0.0, 1.0} and set(np.unique(e.free)) <= {0.0, 1.0}
    # semantics: the wall's columns vote for class 3, none for another object class
    assert e.sem[:, surface, 3][region[:, surface].any(-1)].min() == 1.0
    assert e.sem[..., 1:].sum() == e.sem[..., 3].sum()


def test_end_point_rule_hits_the_voxels_holding_the_end_points():
    grid = VoxelGrid(0.01)
    wall = ([-0.3, 0.205, 0.0], [0.3, 0.35, 0.4], 3)  # front face in the middle of layer 20
    obs = observation(EYE, TARGET, [wall])
    e = observation_evidence(grid, obs, SensorModel(hit_rule="end_point"))
    band = observation_evidence(grid, obs)
    xs, _, zs = grid.axis_centres()
    region = (np.abs(xs) < 0.15)[:, None] & (np.abs(zs - 0.2) < 0.15)[None, :]
    region &= pixel_of(grid, obs)[:, 20]
    np.testing.assert_array_equal(e.hits[:, 20][region], 1.0)  # every voxel on the face
    assert e.hits.sum() == e.hits[:, 20].sum() > 0  # and no other layer
    assert not np.any((e.hits > 0) & (e.free > 0))
    np.testing.assert_array_equal(e.free[:, :20], band.free[:, :20])
    assert e.sem[:, 20, 3][region.any(-1)].min() == 1.0
    assert e.sem[..., 1:].sum() == e.sem[..., 3].sum()


def test_sensor_model_is_checked():
    grid = VoxelGrid(0.02)
    obs = observation(EYE, TARGET, [WALL], width=32, height=24)
    for sensor, match in [(SensorModel(hit_rule="centre"), "hit_rule"),
                          (SensorModel(behind_voxels=float("nan")), "behind_voxels"),
                          (SensorModel(max_range=0.0), "max_range")]:
        with pytest.raises(MsdmError, match=match):
            observation_evidence(grid, obs, sensor)


@pytest.mark.parametrize("voxel_size", [0.01, 0.005])
def test_grazing_top_face_and_board(voxel_size):
    boxes = [([-0.1, 0.1, 0.0], [0.05, 0.2, 0.2], 2), ([0.15, 0.15, 0.0], [0.25, 0.3, 0.1], 5)]
    grid = VoxelGrid(voxel_size)
    obs = observation([0.0, -0.45, 0.45], [0.0, 0.2, 0.05], boxes)
    e = observation_evidence(grid, obs)
    occ, sem = ground_truth(grid, boxes)
    assert not np.any((e.free > 0) & occ), "free evidence inside an object"
    # the top layers (seen at ~22 deg) and the front faces are hit, nothing behind an edge
    x, y, z = np.moveaxis(grid.centres(), -1, 0)
    top2 = occ & (z > 0.2 - voxel_size)
    top5 = occ & (x > 0.1) & (z > 0.1 - voxel_size)
    front2 = occ & (x < 0.1) & (y < 0.1 + voxel_size)
    for surface in (top2, top5, front2):
        assert surface.sum() > 100 and e.hits[surface].mean() > 0.9
    assert ((e.hits > 0) & occ).sum() >= 0.99 * e.hits.sum()
    # semantics: object columns are voted for their class, none for background
    assert e.sem[sem == 2, 2].mean() > 0.9 and e.sem[sem == 5, 5].mean() > 0.9
    assert e.sem[sem > 0, 0].max() == 0.0
    assert (e.sem[..., 0] > 0).sum() > 0.6 * (sem == 0).sum()
    # the board gives (next to) no hits: at most where a box's foot meets it
    assert e.hits[:, :, 0][sem == 0].sum() <= 1e-3 * (sem == 0).sum()


def test_label_zero_surface_gives_no_hits():
    grid = VoxelGrid(0.01)
    wall0 = (WALL[0], WALL[1], 0)
    e = observation_evidence(grid, observation(EYE, TARGET, [wall0]))
    assert e.hits.sum() == 0 and e.free.sum() > 0
    assert e.sem[..., 1:].sum() == 0


@pytest.mark.parametrize("bad", [99, -2, 15, 32764])
def test_unknown_label_gives_hits_without_semantics(bad):
    grid = VoxelGrid(0.01)
    e = observation_evidence(grid, observation(EYE, TARGET, [(WALL[0], WALL[1], bad)]))
    assert e.hits[:, 20].sum() > 500
    assert e.sem[..., 1:].sum() == 0


def _filled(obs, value):
    return Observation(np.full_like(obs.depth, value), obs.label, obs.K, obs.X_WC, obs.X_WS)


@pytest.mark.parametrize("value", [np.nan, 0.0, -0.3, -np.inf])
def test_invalid_depth_gives_no_evidence(value):
    grid = VoxelGrid(0.01)
    e = observation_evidence(grid, _filled(observation(EYE, TARGET, [WALL]), value))
    assert e.hits.sum() == 0 and e.free.sum() == 0 and e.sem.sum() == 0


@pytest.mark.parametrize("value", [np.inf, 7.0])
def test_no_return_is_free_up_to_max_range(value):
    grid = VoxelGrid(0.01)
    obs = _filled(observation(EYE, TARGET, [WALL]), value)
    sensor = SensorModel(max_range=0.45)
    e = observation_evidence(grid, obs, sensor)
    assert e.hits.sum() == 0 and e.sem.sum() == 0
    ys = grid.axis_centres()[1]
    seen = pixel_of(grid, obs)
    depth_C = ys + 0.3  # frontal camera: z_C = y_S + 0.3
    near = (depth_C < 0.44)[None, :, None] & seen
    far = (depth_C > 0.45)[None, :, None]
    assert e.free[near].min() == 1.0 and e.free[far & seen].max() == 0.0


def test_evidence_does_not_depend_on_the_world_frame():
    grid = VoxelGrid(0.01)
    a = observation(EYE, TARGET, [WALL], X_WS=RigidTransform())
    X_WS = RigidTransform(RollPitchYaw(0.4, -1.0, 2.0), [3.0, 2.0, 1.0])
    b = observation(EYE, TARGET, [WALL], X_WS=X_WS)
    ea, eb = observation_evidence(grid, a), observation_evidence(grid, b)
    for f in ("hits", "free", "sem"):
        # only float round-off at pixel boundaries may differ
        assert np.sum(getattr(ea, f) != getattr(eb, f)) <= 1e-4 * getattr(ea, f).size


def test_integrate_weights_and_updater():
    grid = VoxelGrid(0.01)
    obs = observation(EYE, TARGET, [WALL])
    weights = NaiveWeights(hit=2.0, free=3.0, semantic=5.0)
    e = observation_evidence(grid, obs)
    b = integrate(Belief.prior(grid), obs, grid, weights)
    b.validate()
    np.testing.assert_array_equal(b.alpha, 1.0 + 2.0 * e.hits)
    np.testing.assert_array_equal(b.beta, 1.0 + 3.0 * e.free)
    np.testing.assert_array_equal(b.sem, 1.0 + 5.0 * e.sem)
    again = NaiveUpdater(weights).update(b, e)
    np.testing.assert_array_equal(again.alpha, 1.0 + 4.0 * e.hits)
    beliefs = [Belief.prior(grid)]
    for _ in range(5):
        beliefs.append(integrate(beliefs[-1], obs, grid, NaiveWeights()))
    seen = (e.hits + e.free) > 0
    clean = seen & ((e.hits == 0) | (e.free == 0))        # not hit and seen free at once
    assert not beliefs[4].confident().any()               # four agreeing views: b = 16 / 18
    five = beliefs[5]
    assert five.confident()[clean].all() and not five.confident()[~seen].any()
    assert five.completion() >= clean.mean()


def test_configs_load_from_yaml():
    w = yaml_load_typed(schema=NaiveWeights, data="hit: 2.5\nsemantic: 3.0\n")
    assert (w.hit, w.free, w.semantic) == (2.5, NaiveWeights().free, 3.0)
    s = yaml_load_typed(schema=SensorModel, data="max_range: 1.0\nbehind_voxels: 2.0\n")
    assert s.max_range == 1.0 and s.behind_voxels == 2.0


def test_bad_weights_evidence_and_images_raise():
    grid = VoxelGrid(0.01)
    b = Belief.prior(grid)
    e = Evidence(np.zeros(grid.shape, np.float32), np.zeros(grid.shape, np.float32),
                 np.zeros(grid.shape[:2] + (NUM_CLASSES,), np.float32))
    with pytest.raises(MsdmError, match="free"):
        apply_evidence(b, e, NaiveWeights(free=-1.0))
    with pytest.raises(MsdmError, match="hits"):
        apply_evidence(b, Evidence(e.hits[:-1], e.free, e.sem), NaiveWeights())
    obs = observation(EYE, TARGET, [WALL], width=32, height=24)
    for depth, label, K, match in [
        (obs.depth, obs.label[:-1], obs.K, "label"),
        (obs.depth, obs.depth, obs.K, "label"),
        (obs.depth, obs.label, np.eye(2), "K"),
        (obs.depth, obs.label, 2 * obs.K, "K"),
        (obs.depth[0], obs.label[0], obs.K, "depth"),
    ]:
        with pytest.raises(MsdmError, match=match):
            observation_evidence(grid, Observation(depth, label, K, obs.X_WC, obs.X_WS))


H, W = 24, 32
_JUNK_DEPTH = junk_depth_images(H, W)
_JUNK_LABEL = junk_label_images(H, W)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(depth=_JUNK_DEPTH, label=_JUNK_LABEL, yaw=st.floats(-3.2, 3.2), height=st.floats(-0.5, 1.0))
def test_junk_images_keep_the_belief_finite(depth, label, yaw, height):
    grid = VoxelGrid(0.01)
    X_WS = RigidTransform([0.2, 0.1, 0.5])
    X_SC = look_at([0.6 * np.sin(yaw), 0.2 - 0.6 * np.cos(yaw), height], [0.0, 0.2, 0.2])
    K = intrinsics(W, H, f=20.0)
    obs = Observation(depth, label, K, X_WS.multiply(X_SC), X_WS)
    e = observation_evidence(grid, obs)
    for a in (e.hits, e.free, e.sem):
        assert a.dtype == np.float32 and set(np.unique(a)) <= {0.0, 1.0}
    assert not np.any((e.hits > 0) & (e.free > 0))
    b = integrate(Belief.prior(grid), obs, grid, NaiveWeights())
    b.validate()
    assert np.all(np.isfinite(b.p_occupied())) and np.all(np.isfinite(b.entropy()))
