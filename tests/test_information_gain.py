"""Occlusion-aware information gain: fast evaluators vs the per-ray reference, and properties."""

import numpy as np
import pytest
import torch

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning import information_gain as ig
from msdm_drake.planning.information_gain import ViewRays
from msdm_drake.planning.reference_information_gain import (
    benchmark_information_gain,
    reference_information_gain,
    reference_visibility,
)
from msdm_drake.scene.camera import wrist_camera_config
from msdm_drake.scene.views import look_at

CAMERA = wrist_camera_config()

#: Camera poses in S: three in front of the opening, one inside the box, one above the shelf (its
#: rays pass through the top board) and one beside it (through the side wall).
POSES = [
    look_at((0.05, -0.3, 0.25), (0.0, 0.2, 0.1)),
    look_at((-0.33, -0.12, 0.37), (-0.1, 0.25, 0.05)),
    look_at((0.3, -0.2, 0.1), (-0.2, 0.3, 0.2)),
    look_at((0.1, 0.1, 0.3), (0.3, 0.35, 0.0)),
    look_at((0.0, 0.2, 0.7), (0.0, 0.2, 0.0)),
    look_at((-0.7, 0.2, 0.2), (0.0, 0.2, 0.2)),
]
FRONT = [0, 1, 2]


def random_p(grid, seed):
    """Beta(0.4, 0.4) p_occ: many near-free and near-occupied voxels, some uncertain."""
    return np.random.default_rng(seed).beta(0.4, 0.4, grid.shape).astype(np.float32)


@pytest.fixture(scope="module")
def coarse():
    grid = VoxelGrid(0.04)
    return grid, ViewRays.build(grid, POSES, CAMERA, stride=24)


@pytest.fixture(scope="module")
def fine():
    """1 cm grid, default stride, three front views."""
    grid = VoxelGrid(0.01)
    return grid, ViewRays.build(grid, [POSES[k] for k in FRONT], CAMERA)


@pytest.mark.parametrize("voxel_size, stride, seed", [(0.04, 24, 0), (0.02, 40, 1), (0.01, 80, 2)])
def test_fast_matches_reference(voxel_size, stride, seed):
    grid = VoxelGrid(voxel_size)
    rays = ViewRays.build(grid, POSES, CAMERA, stride)
    p = random_p(grid, seed)
    singles = rays.information_gain(p).numpy()
    pairs = rays.pair_information_gain(p).numpy()
    vis = rays.view_visibility(p).numpy()
    for a, X_a in enumerate(POSES):
        ref = reference_information_gain(grid, [X_a], p, CAMERA, stride)
        assert singles[a] == pytest.approx(ref, rel=1e-5, abs=1e-9)
        ref_vis = np.zeros(vis.shape[1])
        for k, v in reference_visibility(grid, X_a, p, CAMERA, stride).items():
            ref_vis[k] = v
        np.testing.assert_allclose(vis[a], ref_vis, rtol=1e-5, atol=1e-7)
        for b in range(a + 1, 4):  # (a pair with a view that sees nothing is that single)
            ref = reference_information_gain(grid, [X_a, POSES[b]], p, CAMERA, stride)
            assert pairs[a, b] == pytest.approx(ref, rel=1e-5, abs=1e-9)


@pytest.mark.parametrize("stride", [128, 64])
def test_rays_along_voxel_edges_match_reference(stride):
    """Odd ray counts put the central ray on the optical axis, here along voxel edges."""
    grid = VoxelGrid(0.04)
    poses = [look_at((0.0, -0.2, 0.2), (0.0, 0.2, 0.2)),  # along the line x = 0, z = 0.2
             look_at((0.0, -0.2, 0.2), (0.2, 0.2, 0.0)),
             look_at((-0.4, -0.2, 0.4), (0.4, 0.4, 0.0))]  # from the edge of the opening
    rays = ViewRays.build(grid, poses, CAMERA, stride)
    p = random_p(grid, 11)
    gains = rays.information_gain(p).numpy()
    for k, X in enumerate(poses):
        ref = reference_information_gain(grid, [X], p, CAMERA, stride)
        assert gains[k] == pytest.approx(ref, rel=1e-5)


def test_belief_input_matches_p_occ(coarse):
    grid, rays = coarse
    rng = np.random.default_rng(3)
    belief = Belief.prior(grid)
    belief.alpha[:] = rng.uniform(0.5, 20.0, grid.shape)
    belief.beta[:] = rng.uniform(0.5, 20.0, grid.shape)
    p = belief.p_occupied()
    ref = reference_information_gain(grid, [POSES[0]], p, CAMERA, 24)
    assert float(rays.information_gain(belief)[0]) == pytest.approx(ref, rel=1e-5)
    torch.testing.assert_close(rays.information_gain(belief),
                               rays.information_gain(torch.from_numpy(p)))


def test_only_rays_through_the_opening_count(coarse):
    grid, rays = coarse
    assert rays.rays_per_view[4] == 0 and rays.rays_per_view[5] == 0  # through boards
    assert np.all(rays.rays_per_view[:4] > 0)  # front views and the camera inside the box
    gains = rays.information_gain(Belief.prior(grid))
    assert torch.all(gains[:4] > 0) and torch.all(gains[4:] == 0)


def test_prior_gain_is_positive_and_symmetric():
    grid = VoxelGrid(0.01)
    left = look_at((-0.18, -0.3, 0.25), (-0.108, 0.2, 0.1))
    right = look_at((0.18, -0.3, 0.25), (0.108, 0.2, 0.1))
    rays = ViewRays.build(grid, [left, right], CAMERA)
    assert rays.rays_per_view[0] == rays.rays_per_view[1]
    gains = rays.information_gain(Belief.prior(grid))
    assert float(gains[0]) > 0
    assert float(gains[0]) == pytest.approx(float(gains[1]), rel=1e-5)
    vis = rays.view_visibility(Belief.prior(grid)).view(2, *grid.shape)
    torch.testing.assert_close(vis[0], vis[1].flip(0))  # mirror images in x


def test_confident_wall_blocks_the_view_behind_it(fine):
    grid, rays = fine
    open_p = np.full(grid.shape, 0.05, np.float32)  # mostly free, still uncertain
    wall_p = open_p.copy()
    wall_p[:, 10:12, :] = 1 - 1e-6  # y in [0.10, 0.12] m: a confident occupied wall
    open_vis = rays.view_visibility(open_p).view(-1, *grid.shape)
    wall_vis = rays.view_visibility(wall_p).view(-1, *grid.shape)
    torch.testing.assert_close(wall_vis[:, :, :10], open_vis[:, :, :10])  # in front of it
    assert float(open_vis[:, :, 12:].max()) > 0.5
    assert float(wall_vis[:, :, 12:].max()) < 1e-6
    h = ig.binary_entropy(torch.tensor(0.05))
    in_front = h * wall_vis[:, :, :10].sum(dim=(1, 2, 3))
    gains = rays.information_gain(wall_p)
    torch.testing.assert_close(gains, in_front, rtol=1e-4, atol=0)
    assert torch.all(gains < 0.75 * rays.information_gain(open_p))


@pytest.mark.parametrize("seed", [4, 5])
def test_pair_gain_is_monotone_and_subadditive(coarse, seed):
    grid, rays = coarse
    p = random_p(grid, seed)
    singles = rays.information_gain(p)
    pairs = rays.pair_information_gain(p)
    assert torch.equal(pairs, pairs.T)
    torch.testing.assert_close(torch.diagonal(pairs), singles, rtol=1e-6, atol=1e-6)
    tol = 1e-5 * float(singles.max())
    assert torch.all(pairs + tol >= torch.maximum(singles[:, None], singles[None, :]))
    assert torch.all(pairs <= singles[:, None] + singles[None, :] + tol)


def test_pair_gain_on_the_fine_grid(fine):
    grid, rays = fine
    p = random_p(grid, 6)
    singles = rays.information_gain(p)
    pairs = rays.pair_information_gain(p)
    torch.testing.assert_close(torch.diagonal(pairs), singles, rtol=1e-5, atol=0)
    vis = rays.view_visibility(p)
    h = ig.binary_entropy(torch.from_numpy(p).reshape(-1))
    expected = (torch.maximum(vis[0], vis[2]) * h).sum()
    torch.testing.assert_close(pairs[0, 2], expected, rtol=1e-5, atol=0)


def test_best_view_and_pair(coarse):
    grid, rays = coarse
    p = random_p(grid, 7)
    singles = rays.information_gain(p)
    pairs = rays.pair_information_gain(p)
    k, gain = rays.best_view(p)
    assert k == int(torch.argmax(singles)) and gain == pytest.approx(float(singles.max()))
    a, b, gain = rays.best_pair(p)
    off = pairs - torch.diag(torch.full((len(singles),), np.inf))
    assert a != b and gain == pytest.approx(float(off.max()))
    assert singles[a] >= singles[b]


def test_batch_equals_loop(coarse, monkeypatch):
    grid, rays = coarse
    p = np.stack([random_p(grid, s) for s in range(5)])
    loop = torch.stack([rays.information_gain(q) for q in p])
    torch.testing.assert_close(rays.information_gain_batch(p), loop)
    monkeypatch.setattr(ig, "_CPU_CHUNK", 2)  # two beliefs at a time (and one left over)
    torch.testing.assert_close(rays.information_gain_batch(torch.from_numpy(p)), loop)


def test_gain_of_chosen_views_equals_the_batch_entries(coarse):
    """``information_gain_of``: each belief's own views, in its order, as in the batch."""
    grid, rays = coarse
    p = np.stack([random_p(grid, s) for s in range(3)])
    views = np.array([[5, 0], [2, 2], [1, 4]])
    full = rays.information_gain_batch(p)
    torch.testing.assert_close(rays.information_gain_of(p, views),
                               torch.gather(full, 1, torch.from_numpy(views)))
    with pytest.raises(MsdmError, match="do not match 3 beliefs"):
        rays.information_gain_of(p, views[:2])
    with pytest.raises(MsdmError, match=r"view indices must be in 0\.\.5"):
        rays.information_gain_of(p, views + 1)


def test_known_belief_has_no_gain(coarse):
    grid, rays = coarse
    occupied = np.random.default_rng(8).random(grid.shape) < 0.3
    exact = occupied.astype(np.float32)
    assert torch.all(rays.information_gain(exact) == 0)
    assert torch.all(rays.pair_information_gain(exact) == 0)
    confident = np.where(occupied, 1 - 1e-6, 1e-6).astype(np.float32)
    prior_gain = rays.information_gain(Belief.prior(grid))
    assert torch.all(rays.information_gain(confident) <= 1e-4 * prior_gain.max())


def test_five_millimetre_grid():
    grid = VoxelGrid(0.005)
    rays = ViewRays.build(grid, [POSES[0], POSES[1]], CAMERA)
    p = random_p(grid, 9)
    singles = rays.information_gain(p)
    pairs = rays.pair_information_gain(p)
    assert torch.all(singles > 0)
    assert singles.max() <= pairs[0, 1] <= singles.sum()
    assert rays.view_visibility(p).shape == (2, 160 * 80 * 80)


def test_bad_inputs(coarse):
    grid, rays = coarse
    with pytest.raises(MsdmError, match="does not match the grid"):
        rays.information_gain(np.zeros((10, 10, 10)))
    with pytest.raises(MsdmError, match="voxel size"):
        rays.information_gain(Belief.prior(VoxelGrid(0.02)))
    with pytest.raises(MsdmError, match=r"\[0, 1\]"):
        rays.information_gain(np.full(grid.shape, 1.5))
    with pytest.raises(MsdmError, match="does not match the grid"):
        rays.information_gain_batch(np.zeros(grid.shape))
    with pytest.raises(MsdmError, match="stride"):
        ViewRays.build(grid, POSES, CAMERA, stride=1000)
    with pytest.raises(MsdmError, match="4x4"):
        ViewRays.build(grid, [np.eye(3)], CAMERA)


@pytest.mark.skipif(not torch.cuda.is_available(), reason="no CUDA device")
def test_cuda_matches_cpu(coarse):
    grid, rays = coarse
    p = random_p(grid, 10)
    on_gpu = rays.to("cuda")
    torch.testing.assert_close(on_gpu.information_gain(p).cpu(), rays.information_gain(p))
    torch.testing.assert_close(on_gpu.pair_information_gain(p).cpu(),
                               rays.pair_information_gain(p))


def test_benchmark_reports_timings():
    result = benchmark_information_gain(voxel_size=0.04, stride=24, X_SC=POSES[:2],
                                        batch=2, repeats=1)
    assert result["views"] == 2 and result["rays"] > 0
    for key in ("precompute_s", "views_s", "pairs_s", "batch_s", "reference_view_s"):
        assert result[key] > 0
    assert result["reference_rel_diff"] < 1e-5
