"""The completion network v_o and its numpy wrapper: shapes, valid beliefs, grids."""

import numpy as np
import pytest
import torch

from msdm_drake.errors import MsdmError
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.networks import (
    PLAIN_OCC_PSEUDO_COUNT,
    CompletionNet,
    CompletionNetConfig,
    EvidenceTensors,
    prior_belief,
)
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.naive_update import Evidence


def _evidence(batch, shape, seed=0):
    g = torch.Generator().manual_seed(seed)
    x, y, z = shape
    return EvidenceTensors(
        hits=(torch.rand(batch, x, y, z, generator=g) > 0.9).float(),
        free=(torch.rand(batch, x, y, z, generator=g) > 0.5).float(),
        sem=(torch.rand(batch, x, y, NUM_CLASSES, generator=g) > 0.9).float(),
    )


@pytest.mark.parametrize("voxel_size", [0.01, 0.005, 0.02])
def test_evidential_shapes_and_alphas_at_least_one(voxel_size):
    shape = VoxelGrid(voxel_size).shape
    torch.manual_seed(0)
    cfg = CompletionNetConfig(shape=shape, base_channels=8, levels=3)
    assert cfg.in_channels == 4 * shape[2] + 2 * NUM_CLASSES + 1
    assert cfg.out_channels == 2 * shape[2] + NUM_CLASSES
    net = CompletionNet(cfg)
    with torch.no_grad():
        out = net(prior_belief(2, shape), _evidence(2, shape))
    assert out.occ_logits is None and out.sem_logits is None
    assert out.belief.alpha.shape == out.belief.beta.shape == (2,) + shape
    assert out.belief.sem.shape == (2,) + shape[:2] + (NUM_CLASSES,)
    for t in out.belief:
        assert torch.isfinite(t).all() and (t >= 1.0).all()


def test_plain_twin_belief_is_probability_times_pseudo_count():
    shape = VoxelGrid(0.02).shape
    torch.manual_seed(0)
    net = CompletionNet(CompletionNetConfig(shape=shape, base_channels=8, levels=2,
                                            evidential=False))
    with torch.no_grad():
        out = net(prior_belief(1, shape), _evidence(1, shape))
    b = out.belief
    torch.testing.assert_close(b.alpha / (b.alpha + b.beta), torch.sigmoid(out.occ_logits))
    torch.testing.assert_close(b.alpha + b.beta,
                               torch.full_like(b.alpha, PLAIN_OCC_PSEUDO_COUNT))
    torch.testing.assert_close(b.sem / b.sem.sum(-1, keepdim=True),
                               torch.softmax(out.sem_logits, -1), atol=1e-5, rtol=1e-4)


def test_wrong_grid_is_rejected():
    net = CompletionNet(CompletionNetConfig(shape=(40, 20, 20), base_channels=4, levels=1))
    with pytest.raises(ValueError):
        net(prior_belief(1, (40, 20, 10)), _evidence(1, (40, 20, 10)))


def _numpy_evidence(grid, seed):
    e = _evidence(1, grid.shape, seed)
    return Evidence(hits=e.hits[0].numpy(), free=e.free[0].numpy(), sem=e.sem[0].numpy())


@pytest.mark.parametrize("evidential", [True, False])
def test_completion_model_update_returns_valid_belief(evidential):
    grid = VoxelGrid(0.01)
    torch.manual_seed(0)
    model = CompletionModel.create(grid, evidential=evidential, base_channels=8, levels=3)
    assert model.evidential is evidential
    prior = Belief.prior(grid)
    posterior = model.update(prior, _numpy_evidence(grid, 1))
    assert isinstance(posterior, Belief) and posterior.voxel_size == grid.voxel_size
    posterior.validate()  # float32, right shapes, finite, above the concentration floor
    if evidential:
        assert posterior.alpha.min() >= 1 and posterior.sem.min() >= 1
    second = model.update(posterior, _numpy_evidence(grid, 2))
    batch = model.update_batch([prior, posterior],
                               [_numpy_evidence(grid, 1), _numpy_evidence(grid, 2)])
    np.testing.assert_allclose(batch[0].alpha, posterior.alpha, rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(batch[1].sem, second.sem, rtol=1e-5, atol=1e-5)


def test_completion_model_refuses_mismatched_inputs():
    grid = VoxelGrid(0.02)
    model = CompletionModel.create(grid, base_channels=4, levels=1)
    wrong = Belief.prior(VoxelGrid(0.01))
    with pytest.raises(MsdmError, match="voxel size"):
        model.update(wrong, _numpy_evidence(VoxelGrid(0.01), 0))
    ev = _numpy_evidence(grid, 0)
    ev.hits = ev.hits[:, :, :5]
    with pytest.raises(MsdmError, match="evidence hits"):
        model.update(Belief.prior(grid), ev)
    with pytest.raises(MsdmError, match="as many beliefs"):
        model.update_batch([Belief.prior(grid)], [])


@pytest.mark.parametrize("residual", ["log", "softplus"])
def test_untrained_completion_net_is_the_naive_update(residual):
    """The residual head starts at zero: v_o before training = naive occupancy-grid mapping
    (wherever the naive evidence is above the 0.5 floor of the residual's base)."""
    from msdm_drake.learning.networks import (
        BeliefTensors,
        CompletionNet,
        CompletionNetConfig,
        EvidenceTensors,
        naive_posterior,
    )

    shape = (8, 4, 4)
    g = torch.Generator().manual_seed(0)
    belief = BeliefTensors(1.5 + torch.rand(1, *shape, generator=g),
                           1.5 + torch.rand(1, *shape, generator=g),
                           1.5 + torch.rand(1, 8, 4, 15, generator=g))
    evidence = EvidenceTensors(torch.rand(1, *shape, generator=g).round(),
                               torch.rand(1, *shape, generator=g).round(),
                               torch.rand(1, 8, 4, 15, generator=g).round())
    net = CompletionNet(CompletionNetConfig(shape=shape, base_channels=8, levels=2,
                                            evidence_residual=residual))
    out = net(belief, evidence).belief
    naive = naive_posterior(belief, evidence)
    for a, b in zip(out, naive):
        torch.testing.assert_close(a, b, rtol=1e-4, atol=1e-4)


def test_log_residual_scales_evidence_and_stays_bounded():
    """The "log" form multiplies the evidence by exp(8 tanh(r / 8)): a factor 20 takes one
    semantic vote (evidence 14 against 14 classes at 1) to p = 0.95; huge outputs stay
    finite."""
    from msdm_drake.learning.networks import log_residual_concentration

    r = 8.0 * np.arctanh(np.log(20.0) / 8.0)                  # 3.1
    base = torch.tensor([15.0, 1.0, 1.0e9])
    out = log_residual_concentration(base, torch.tensor([r, 0.0, 1.0e6]))
    assert out[0] == pytest.approx(1 + 14 * 20, rel=1e-4)
    assert out[0] / (out[0] + 14.0) > 0.95
    assert out[1] == pytest.approx(1.5)          # unseen: the 0.5 evidence floor
    assert torch.isfinite(out).all() and out[2] == pytest.approx(1.0 + 1e4)


def test_weights_config_without_the_residual_field_loads_as_softplus():
    """Weights written before ``evidence_residual`` existed used the additive form."""
    d = CompletionNetConfig(shape=(8, 4, 4)).to_dict()
    assert d["evidence_residual"] == "log"
    del d["evidence_residual"]
    assert CompletionNetConfig.from_dict(d).evidence_residual == "softplus"
    with pytest.raises(ValueError, match="evidence_residual"):
        CompletionNetConfig(shape=(8, 4, 4), evidence_residual="relu")


def test_evidence_scales_multiply_each_update_s_evidence(tmp_path):
    grid = VoxelGrid(0.02)
    torch.manual_seed(0)
    model = CompletionModel.create(grid, base_channels=4, levels=2)
    evidence = _numpy_evidence(grid, 1)
    plain = model.update(Belief.prior(grid), evidence)
    model.semantic_evidence_scale = 2.5
    scaled = model.update(Belief.prior(grid), evidence)
    np.testing.assert_allclose(scaled.sem - 1.0, 2.5 * (plain.sem - 1.0), rtol=1e-5, atol=1e-5)
    np.testing.assert_array_equal(scaled.alpha, plain.alpha)
    model.semantic_evidence_scale, model.occupancy_evidence_scale = 1.0, 1.25
    scaled = model.update(Belief.prior(grid), evidence)
    for name in ("alpha", "beta"):
        np.testing.assert_allclose(getattr(scaled, name) - 1.0,
                                   1.25 * (getattr(plain, name) - 1.0), rtol=1e-5, atol=1e-5)
    np.testing.assert_array_equal(scaled.sem, plain.sem)
    # Saved in the weights config and read back; older files (no calibration) read as 1.
    model.semantic_evidence_scale = 2.5
    model.save(tmp_path / "v_o.pt", {})
    loaded = CompletionModel.load(tmp_path / "v_o.pt")
    assert (loaded.semantic_evidence_scale, loaded.occupancy_evidence_scale) == (2.5, 1.25)
    fresh = CompletionModel(model.net, grid.voxel_size)
    assert (fresh.semantic_evidence_scale, fresh.occupancy_evidence_scale) == (1.0, 1.0)


def test_bad_evidence_scales_are_refused(tmp_path):
    grid = VoxelGrid(0.02)
    model = CompletionModel.create(grid, base_channels=4, levels=2)
    for bad in (0.0, -1.0, float("nan")):
        with pytest.raises(MsdmError, match="semantic_evidence_scale"):
            CompletionModel(model.net, grid.voxel_size, bad)
        with pytest.raises(MsdmError, match="occupancy_evidence_scale"):
            CompletionModel(model.net, grid.voxel_size, occupancy_evidence_scale=bad)
    plain = CompletionModel.create(grid, evidential=False, base_channels=4, levels=2)
    with pytest.raises(MsdmError, match="plain"):
        CompletionModel(plain.net, grid.voxel_size, 2.0)
    with pytest.raises(MsdmError, match="no occupancy evidence"):
        CompletionModel(plain.net, grid.voxel_size, occupancy_evidence_scale=2.0)
    model.semantic_evidence_scale = -3.0  # Written as is; refused on load, naming the file.
    model.save(tmp_path / "bad.pt", {})
    with pytest.raises(MsdmError, match="bad.pt"):
        CompletionModel.load(tmp_path / "bad.pt")
