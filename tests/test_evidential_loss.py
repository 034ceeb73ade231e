"""Evidential losses: hand-computed values, torch.distributions, reductions, gradients."""

import math

import pytest
import torch
import torch.nn.functional as F
from torch.distributions import Dirichlet, kl_divergence

from msdm_drake.learning.evidential_loss import (
    annealing_coefficient,
    binary_cross_entropy_loss,
    cross_entropy_loss,
    evidential_beta_loss,
    evidential_dirichlet_loss,
    kl_dirichlet_to_uniform,
)


def test_hand_computed_values():
    # alpha = (2, 1, 1), true class 0: psi(4) - psi(2) = 1/2 + 1/3; alpha_tilde = (1, 1, 1).
    alpha = torch.tensor([[2.0, 1.0, 1.0]], dtype=torch.float64)
    y = torch.tensor([[1.0, 0.0, 0.0]], dtype=torch.float64)
    assert evidential_dirichlet_loss(alpha, y).item() == pytest.approx(5 / 6, abs=1e-12)
    # Beta(2, 3), occupied: psi(5) - psi(2) = 1/2 + 1/3 + 1/4; alpha_tilde = (1, 3) with
    # KL(Beta(1, 3) || U) = log 3 - 2/3.
    a, b = torch.tensor([2.0], dtype=torch.float64), torch.tensor([3.0], dtype=torch.float64)
    t = torch.tensor([1.0], dtype=torch.float64)
    ce = 1 / 2 + 1 / 3 + 1 / 4
    kl = math.log(3) - 2 / 3
    assert evidential_beta_loss(a, b, t, kl_weight=0.0).item() == pytest.approx(ce, abs=1e-12)
    assert evidential_beta_loss(a, b, t, kl_weight=0.5).item() == pytest.approx(
        ce + 0.5 * kl, abs=1e-12)


def test_kl_matches_torch_distributions():
    torch.manual_seed(0)
    alpha = torch.rand(6, 15, dtype=torch.float64) * 20 + 0.05
    ours = kl_dirichlet_to_uniform(alpha, dim=-1)
    ref = kl_divergence(Dirichlet(alpha), Dirichlet(torch.ones_like(alpha)))
    torch.testing.assert_close(ours, ref)
    # Over a non-last class dimension.
    torch.testing.assert_close(kl_dirichlet_to_uniform(alpha.T, dim=0), ref)


def test_kl_term_uses_alpha_tilde():
    torch.manual_seed(1)
    alpha = torch.rand(4, 5, 3, dtype=torch.float64) * 5 + 1
    y = F.one_hot(torch.randint(0, 3, (4, 5)), 3).double()
    full = evidential_dirichlet_loss(alpha, y, kl_weight=0.3, reduction="none")
    ce = evidential_dirichlet_loss(alpha, y, kl_weight=0.0, reduction="none")
    alpha_tilde = y + (1 - y) * alpha
    ref = kl_divergence(Dirichlet(alpha_tilde), Dirichlet(torch.ones_like(alpha)))
    torch.testing.assert_close(full - ce, 0.3 * ref)


def test_beta_is_the_two_class_dirichlet():
    torch.manual_seed(2)
    a, b = torch.rand(3, 4) * 9 + 1, torch.rand(3, 4) * 9 + 1
    occ = (torch.rand(3, 4) > 0.5).float()
    dirichlet = evidential_dirichlet_loss(torch.stack((a, b), 1), torch.stack((occ, 1 - occ), 1),
                                          dim=1, kl_weight=0.7)
    torch.testing.assert_close(evidential_beta_loss(a, b, occ, kl_weight=0.7), dirichlet)
    # The closed form, values and gradients, from tiny to very confident concentrations.
    a, b = (torch.logspace(-2, 4, 40, dtype=torch.float64)[torch.randperm(40)].requires_grad_()
            for _ in range(2))
    occ = (torch.rand(40) > 0.5).double()
    closed = evidential_beta_loss(a, b, occ, kl_weight=0.7, reduction="none")
    stacked = evidential_dirichlet_loss(torch.stack((a, b), 1), torch.stack((occ, 1 - occ), 1),
                                        dim=1, kl_weight=0.7, reduction="none")
    torch.testing.assert_close(closed, stacked)
    torch.testing.assert_close(torch.autograd.grad(closed.sum(), (a, b)),
                               torch.autograd.grad(stacked.sum(), (a, b)))
    with pytest.raises(ValueError, match="only 0 and 1"):
        evidential_beta_loss(a, b, torch.full_like(a, 0.5))


def test_weighted_mean_and_mask():
    a = torch.tensor([2.0, 5.0, 1.5])
    b = torch.tensor([1.0, 1.0, 4.0])
    t = torch.tensor([1.0, 0.0, 0.0])
    per = evidential_beta_loss(a, b, t, reduction="none")
    mask = torch.tensor([1.0, 0.0, 1.0])
    assert evidential_beta_loss(a, b, t, weight=mask).item() == pytest.approx(
        ((per[0] + per[2]) / 2).item())
    w = torch.tensor([3.0, 1.0, 1.0])
    assert evidential_beta_loss(a, b, t, weight=w).item() == pytest.approx(
        ((per * w).sum() / w.sum()).item())
    torch.testing.assert_close(evidential_beta_loss(a, b, t, weight=w, reduction="none"), per * w)
    with pytest.raises(ValueError):
        evidential_beta_loss(a, b, t, reduction="sum")


def test_plain_twins_match_torch():
    torch.manual_seed(3)
    logits = torch.randn(2, 7, 15)
    labels = torch.randint(0, 15, (2, 7))
    ours = cross_entropy_loss(logits, F.one_hot(labels, 15), dim=-1)
    torch.testing.assert_close(ours, F.cross_entropy(logits.reshape(-1, 15), labels.reshape(-1)))
    occ_logits = torch.randn(5, 6)
    occ = (torch.rand(5, 6) > 0.7).float()
    torch.testing.assert_close(binary_cross_entropy_loss(occ_logits, occ),
                               F.binary_cross_entropy_with_logits(occ_logits, occ))


def test_gradients_are_finite():
    torch.manual_seed(4)
    # From the prior (1) to very confident (1e4) concentrations, both classes of target.
    raw = torch.cat((torch.zeros(8), torch.linspace(-5, 10, 24))).reshape(2, 16).requires_grad_()
    alpha = F.softplus(raw) + 1
    occ = torch.tensor([0.0, 1.0]).repeat(16).reshape(2, 16)
    loss = evidential_beta_loss(alpha[0], alpha[1] * 1e3, occ[0], kl_weight=1.0) + \
        evidential_dirichlet_loss(alpha.T, F.one_hot(torch.arange(16) % 2, 2), kl_weight=1.0)
    loss.backward()
    assert torch.isfinite(loss) and torch.isfinite(raw.grad).all()
    # Lowering the wrong class's evidence lowers the loss.
    a = torch.tensor([3.0, 6.0], requires_grad=True)
    evidential_dirichlet_loss(a, torch.tensor([1.0, 0.0])).backward()
    assert a.grad[0] < 0 < a.grad[1]


def test_annealing_coefficient():
    assert annealing_coefficient(0, 10) == 0.0
    assert annealing_coefficient(5, 10) == 0.5
    assert annealing_coefficient(25, 10) == 1.0
    assert annealing_coefficient(0, 0) == 1.0
    assert annealing_coefficient(1, 6, max_weight=1 / 3) == 1 / 6
    assert annealing_coefficient(25, 10, max_weight=1 / 3) == 1 / 3
    assert annealing_coefficient(0, 0, max_weight=0.5) == 0.5
