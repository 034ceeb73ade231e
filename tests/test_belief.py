"""Belief: prior, derived quantities and validation."""

import numpy as np
import pytest

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import CONFIDENT_BELIEF, NUM_CLASSES, Belief
from msdm_drake.mapping.grid import VoxelGrid


@pytest.mark.parametrize("voxel_size, shape", [(0.01, (80, 40, 40)), (0.005, (160, 80, 80))])
def test_prior_is_valid_and_uniform(voxel_size, shape):
    b = Belief.prior(VoxelGrid(voxel_size))
    b.validate()
    assert b.alpha.shape == b.beta.shape == shape
    assert b.sem.shape == shape[:2] + (NUM_CLASSES,)
    assert {a.dtype for a in (b.alpha, b.beta, b.sem)} == {np.dtype(np.float32)}
    np.testing.assert_allclose(b.p_occupied(), 0.5)
    np.testing.assert_allclose(b.entropy(), np.log(2.0), rtol=1e-6)
    np.testing.assert_allclose(b.sem_probs(), 1.0 / NUM_CLASSES, rtol=1e-6)
    assert b.completion() == 0.0
    assert b.grid == VoxelGrid(voxel_size)


def test_derived_quantities():
    b = Belief.prior(VoxelGrid(0.01))
    b.alpha[0, 0, 0] = 19.0  # Beta(19, 1): b_occ = 18 / 20 = 0.9, confident
    b.beta[1, 0, 0] = 19.0  # b_free = 0.9: confident
    b.alpha[2, 0, 0] = 9.0  # p = 0.9 but b_occ = 8 / 10: not confident
    b.sem[3, 4, 7] = 20.0
    b_occ, b_free = b.occupancy_opinion()
    assert b_occ[0, 0, 0] == pytest.approx(CONFIDENT_BELIEF)
    assert b_free[1, 0, 0] == pytest.approx(CONFIDENT_BELIEF)
    assert b_occ[5, 5, 5] == b_free[5, 5, 5] == 0.0  # the prior is all uncertainty
    assert b.confident()[:3, 0, 0].tolist() == [True, True, False]
    assert b.completion() == pytest.approx(2 / b.alpha.size)
    assert b.entropy()[1, 0, 0] == pytest.approx(-(0.05 * np.log(0.05) + 0.95 * np.log(0.95)),
                                             rel=1e-5)
    np.testing.assert_allclose(b.sem_probs().sum(-1), 1.0, rtol=1e-6)
    argmax = b.sem_argmax()
    assert argmax.dtype == np.uint8 and argmax[3, 4] == 7 and argmax[0, 0] == 0


def test_dogmatic_belief_is_confident_on_its_mean_alone():
    """The plain twin's pseudo-counts (total 2) hold no evidence: only p counts."""
    grid = VoxelGrid(0.01)
    p = np.full(grid.shape, 0.5, np.float32)
    p[0, 0, 0], p[1, 0, 0], p[2, 0, 0] = 0.95, 0.05, 0.85
    plain = Belief(2 * p, 2 * (1 - p), np.ones(grid.shape[:2] + (NUM_CLASSES,), np.float32),
                   0.01, dogmatic=True)
    assert plain.confident()[:3, 0, 0].tolist() == [True, True, False]
    assert plain.copy().dogmatic
    evidential = Belief(plain.alpha, plain.beta, plain.sem, 0.01)  # the same numbers as evidence
    assert not evidential.confident().any()


def test_copy_is_independent():
    b = Belief.prior(VoxelGrid(0.01))
    c = b.copy()
    c.alpha[0, 0, 0] = 10.0
    c.sem[0, 0, 1] = 10.0
    assert b.alpha[0, 0, 0] == 1.0 and b.sem[0, 0, 1] == 1.0


@pytest.mark.parametrize(
    "field, value", [("alpha", np.nan), ("beta", np.inf), ("sem", 0.0), ("alpha", -1.0)]
)
def test_validate_rejects_bad_values(field, value):
    b = Belief.prior(VoxelGrid(0.01))
    getattr(b, field)[5, 5, 5] = value
    with pytest.raises(MsdmError, match=field):
        b.validate()


def test_validate_rejects_wrong_shape_and_dtype():
    b = Belief.prior(VoxelGrid(0.01))
    with pytest.raises(MsdmError, match="alpha"):
        Belief(b.alpha[:-1], b.beta, b.sem, 0.01).validate()
    with pytest.raises(MsdmError, match="sem"):
        Belief(b.alpha, b.beta, b.sem.astype(np.float64), 0.01).validate()
    with pytest.raises(MsdmError, match="beta"):
        Belief(b.alpha, b.beta[..., :-1], b.sem, 0.01).validate()
    # Arrays of another voxel size: x and y give it away (z is the compartment's height).
    with pytest.raises(MsdmError, match=r"alpha: expected float32 \(160, 80, 40\)"):
        Belief(b.alpha, b.beta, b.sem, 0.005).validate()
    low = Belief.prior(VoxelGrid(0.01, 0.31))
    low.validate()
    assert low.grid == VoxelGrid(0.01, 0.31)
