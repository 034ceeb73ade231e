"""Push sampling (paper Sec. II-F) on synthetic beliefs, and the push parametrization ζ."""

import logging

import numpy as np
import pytest
from pydrake.common.yaml import yaml_load_typed
from pydrake.math import RigidTransform

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.push_sampler import (
    DEFAULT_PUSH_CANDIDATES,
    R_SF_PUSH,
    PushCandidate,
    PushSamplerConfig,
    band_layers,
    box_scene_belief,
    encode_push,
    front_face_mask,
    frontier_mask,
    frontier_points,
    gripper_footprint,
    gripper_primitives_F,
    sample_pushes,
)
from msdm_drake.planning.swept_volume import voxelize

BOX_MIN, BOX_MAX = np.array([-0.05, 0.1, 0.0]), np.array([0.05, 0.2, 0.12])


@pytest.fixture(scope="module")
def grid():
    return VoxelGrid(0.01)


@pytest.fixture(scope="module")
def belief(grid):
    return box_scene_belief(grid, BOX_MIN, BOX_MAX)


def test_config_loads_typed_from_yaml():
    config = yaml_load_typed(schema=PushSamplerConfig, data="""
max_length: 0.12
push_height: 0.06
frontier_radius: 0.05
""")
    assert (config.max_length, config.push_height) == (0.12, 0.06)
    assert config.min_length == 0.05
    config.validate()


@pytest.mark.parametrize("change, message", [
    ({"push_height": 0.03}, "above the board"),
    ({"min_length": 0.2}, "min_length"),
    ({"confidence": 0.4}, "confidence"),
    ({"min_push_angle_deg": 100.0}, "min_push_angle_deg"),
    ({"start_points": "corners"}, "start_points"),
    ({"front_gap": -0.01}, "front_gap"),
])
def test_invalid_config_is_an_error(belief, change, message):
    with pytest.raises(MsdmError, match=message):
        sample_pushes(belief, PushSamplerConfig(**change), 0)


def test_push_height_is_checked_against_the_compartment_only_when_given():
    config = PushSamplerConfig(push_height=0.28)
    config.validate()  # A policy's settings alone do not know the compartment.
    config.validate(0.40)
    with pytest.raises(MsdmError, match="shelf's top .clear height 0.31 m"):
        config.validate(0.31)
    with pytest.raises(MsdmError, match="shelf's top .clear height 0.31 m"):
        sample_pushes(box_scene_belief(VoxelGrid(0.01, 0.31), BOX_MIN, BOX_MAX), config, 0)


def test_candidates_on_a_box_belief(grid, belief):
    config = PushSamplerConfig()
    candidates = sample_pushes(belief, config, seed=3)
    assert len(candidates) == DEFAULT_PUSH_CANDIDATES
    p = belief.p_occupied()
    layers = band_layers(grid, config)
    xs, ys, _ = grid.axis_centres()
    frontier = frontier_mask(belief, config)
    lower, upper = config.push_area()
    for c in candidates:
        assert config.min_length - 1e-9 <= c.length <= config.max_length + 1e-9
        np.testing.assert_allclose(np.linalg.norm(c.end_S - c.start_S), c.length)
        np.testing.assert_allclose(c.end_S - c.start_S, c.length * c.direction, atol=1e-12)
        assert c.start_S[2] == c.end_S[2] == c.height == config.push_height
        np.testing.assert_allclose(c.pre_push_S, [c.start_S[0], -config.standoff, c.height])
        # The start is a frontier point: confident-free in the band, unknown nearby.
        (i, j, _), inside = grid.index_of(c.start_S)
        assert inside and frontier[i, j]
        assert np.all(p[i, j, layers] <= 1 - config.confidence)
        r = round(config.frontier_radius / grid.voxel_size)
        window = p[max(i - r, 0):i + r + 1, max(j - r, 0):j + r + 1][:, :, layers]
        assert np.any((window > 0.2) & (window < 0.8))
        # The gripper there, and its way in from the opening, miss the occupied box.
        footprint = gripper_footprint(grid, (i, j), c.height)
        for fx, fy, fz in footprint:
            assert not np.any(p[fx, :fy + 1, fz] >= config.confidence)
        # The push aims at the box and ends inside the push area.
        assert np.all((c.target_S[:2] >= BOX_MIN[:2]) & (c.target_S[:2] <= BOX_MAX[:2]))
        to_target = c.target_S[:2] - c.start_S[:2]
        np.testing.assert_allclose(c.direction[:2], to_target / np.linalg.norm(to_target))
        assert c.direction[1] >= -1e-9  # Within 90 degrees of +y_S.
        assert np.all(c.end_S[:2] >= lower - 1e-9) and np.all(c.end_S[:2] <= upper + 1e-9)
        assert c.plan_ok is None and c.swept is None


def test_front_face_starts_lie_just_before_the_box_and_push_it(grid, belief):
    """``start_points: front_faces``: one start per x in front of the box's face (the first
    occupied column from the opening), ``front_gap`` before it; each push aims at the box
    within ``target_radius``."""
    config = PushSamplerConfig(start_points="front_faces", target_radius=0.06)
    mask = front_face_mask(belief, config)
    xs, ys, _ = grid.axis_centres()
    i, j = np.nonzero(mask)
    assert set(i) == set(np.flatnonzero((xs >= BOX_MIN[0]) & (xs <= BOX_MAX[0])))
    assert np.allclose(ys[j], ys[j][0]) and BOX_MIN[1] - 0.04 < ys[j][0] < BOX_MIN[1] - 0.02
    candidates = sample_pushes(belief, config, seed=3, k=30)
    assert candidates
    for c in candidates:
        (ci, cj, _), _ = grid.index_of(c.start_S)
        assert mask[ci, cj]
        assert np.linalg.norm(c.target_S[:2] - c.start_S[:2]) <= 0.06 + 1e-9
        assert np.all((c.target_S[:2] >= BOX_MIN[:2]) & (c.target_S[:2] <= BOX_MAX[:2]))


def test_min_push_angle_keeps_only_oblique_pushes(grid):
    thin = box_scene_belief(grid, BOX_MIN, [0.05, 0.14, 0.12])  # deep targets in reach
    every = sample_pushes(thin, PushSamplerConfig(), seed=3, k=30)
    oblique = sample_pushes(thin, PushSamplerConfig(min_push_angle_deg=45.0), seed=3, k=30)
    def angle(c):  # between the push direction and +y_S, degrees
        return np.degrees(np.arccos(np.clip(c.direction[1], -1.0, 1.0)))

    assert min(angle(c) for c in every) < 45.0  # the bound has something to remove
    assert oblique and all(45.0 - 1e-6 <= angle(c) <= 90.0 + 1e-6 for c in oblique)


def test_same_seed_same_candidates(belief):
    config = PushSamplerConfig()
    a, b = sample_pushes(belief, config, 7, k=5), sample_pushes(belief, config, 7, k=5)
    c = sample_pushes(belief, config, np.random.default_rng(8), k=5)
    assert [x.start_S.tolist() + x.end_S.tolist() for x in a] == \
        [x.start_S.tolist() + x.end_S.tolist() for x in b]
    assert [x.end_S.tolist() for x in a] != [x.end_S.tolist() for x in c]


def test_frontier_points_lie_beside_the_shadow(grid, belief):
    config = PushSamplerConfig()
    points = frontier_points(belief, config)
    assert len(points) > 0 and np.all(points[:, 2] == config.push_height)
    # Beside the box's shadow (x outside the box, within the frontier radius of it).
    dx = np.maximum(BOX_MIN[0] - points[:, 0], points[:, 0] - BOX_MAX[0])
    assert np.all((dx > 0) & (dx <= config.frontier_radius + grid.voxel_size))
    assert np.all(points[:, 1] >= BOX_MAX[1] - config.frontier_radius - grid.voxel_size)


def test_no_frontier_without_free_or_unknown_space(grid, caplog):
    config = PushSamplerConfig()
    prior = Belief.prior(grid)  # Nothing observed: no free voxel.
    assert not frontier_mask(prior, config).any()
    free = Belief.prior(grid)
    free.beta[:] = 9.0  # Everything observed free: no unknown voxel.
    assert not frontier_mask(free, config).any()
    with caplog.at_level(logging.INFO, logger="msdm_drake.planning.push_sampler"):
        assert sample_pushes(free, config, 0) == []
    assert "no push candidates: 0 frontier points" in caplog.text


def test_confident_occupied_band_gives_no_candidates(grid, caplog):
    config = PushSamplerConfig()
    belief = box_scene_belief(grid, BOX_MIN, BOX_MAX)
    belief.alpha[:, :, band_layers(grid, config)] = 9.0
    with caplog.at_level(logging.INFO, logger="msdm_drake.planning.push_sampler"):
        assert sample_pushes(belief, config, 0) == []
    assert "no push candidates" in caplog.text


def test_a_wall_of_objects_blocks_the_gripper(grid, caplog):
    """Free space behind a confident-occupied wall across the front is not reachable."""
    config = PushSamplerConfig()
    belief = Belief.prior(grid)
    centres = grid.centres()
    belief.beta[centres[..., 1] < 0.3] = 9.0
    belief.alpha[(centres[..., 1] > 0.02) & (centres[..., 1] < 0.06)] = 9.0
    with caplog.at_level(logging.INFO, logger="msdm_drake.planning.push_sampler"):
        assert sample_pushes(belief, config, 0) == []


@pytest.mark.parametrize("voxel_size", [0.01, 0.005])
def test_gripper_footprint_is_exact_at_any_column(voxel_size):
    grid = VoxelGrid(voxel_size)
    xs, ys, _ = grid.axis_centres()
    for i, j in [(5, 3), (grid.shape[0] // 3, grid.shape[1] // 2)]:
        X_SF = RigidTransform(R_SF_PUSH, [xs[i], ys[j], 0.05]).GetAsMatrix4()
        mask = np.zeros(grid.shape, bool)
        for primitive in gripper_primitives_F():
            voxelize(grid, primitive, X_SF @ primitive.X_BG, mask)
        expected = np.argwhere(mask)
        got = gripper_footprint(grid, (i, j), 0.05)
        assert len(got) > 0
        assert sorted(map(tuple, got)) == sorted(map(tuple, expected))


def test_encode_push(grid):
    candidate = PushCandidate.between([0.0, 0.1, 0.05], [0.05, 0.2, 0.05])
    with pytest.raises(ValueError, match="plan it first"):
        encode_push(candidate, grid)
    candidate.swept = np.zeros(grid.shape, bool)
    candidate.swept[40, 10:20, 5] = True
    zeta = encode_push(candidate, grid)
    assert zeta["swept"].dtype == np.uint8 and zeta["swept"].sum() == 10
    for name, p in (("start", candidate.start_S), ("end", candidate.end_S)):
        index = grid.index_of(p)[0]
        np.testing.assert_array_equal(zeta[f"{name}_index"], index)
        assert zeta[f"{name}_map"].shape == grid.shape and zeta[f"{name}_map"].sum() == 1
        assert zeta[f"{name}_map"][tuple(index)] == 1
        assert zeta[f"{name}_S"].dtype == np.float32


def test_between_checks_its_points():
    with pytest.raises(ValueError, match="one height"):
        PushCandidate.between([0.0, 0.1, 0.05], [0.0, 0.2, 0.06])
    c = PushCandidate.between([0.0, 0.1, 0.05], [0.0, 0.2, 0.05], standoff=0.08)
    np.testing.assert_allclose(c.direction, [0, 1, 0])
    np.testing.assert_allclose(c.pre_push_S, [0, -0.08, 0.05])
    assert c.length == pytest.approx(0.1)
