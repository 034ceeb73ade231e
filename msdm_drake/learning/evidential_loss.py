"""Evidential (Dirichlet / Beta) losses of Sensoy et al. 2018 and their plain twins.

For a Dirichlet with concentrations ``alpha`` (all > 0) over a class dimension, total
``S = sum_c alpha_c`` and a one-hot target ``y``, the loss of one element is

    L = sum_c y_c (psi(S) - psi(alpha_c))                      (expected cross-entropy)
        + lambda * KL( Dir(alpha_tilde) || Dir(1) ),   alpha_tilde = y + (1 - y) * alpha

``alpha_tilde`` removes the evidence of the true class, so the KL term only penalises
evidence for wrong classes; ``lambda = annealing_coefficient(epoch, anneal_epochs)``.
A Beta(alpha, beta) occupancy is the two-class case with classes (occupied, free).

Reduction: every loss takes an optional per-element ``weight`` (a mask, or class balancing
of the rare occupied voxels) broadcastable to the element shape (the input shape without the
class dimension). ``reduction="mean"`` returns ``sum(w * L) / sum(w)`` (the plain mean
without ``weight``); ``reduction="none"`` returns the per-element ``w * L``.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import Tensor

_REDUCTIONS = ("mean", "none")


def annealing_coefficient(epoch: int, anneal_epochs: int, max_weight: float = 1.0) -> float:
    """KL weight ``min(max_weight, epoch / anneal_epochs)``; ``max_weight`` when
    ``anneal_epochs <= 0``.

    ``epoch`` is the 0-based index of the current epoch, so the first epoch has no KL term.
    """
    if anneal_epochs <= 0:
        return max_weight
    return min(max_weight, epoch / anneal_epochs)


def kl_dirichlet_to_uniform(alpha: Tensor, dim: int = -1) -> Tensor:
    """KL( Dir(alpha) || Dir(1, ..., 1) ) over class dimension ``dim`` (reduced away)."""
    k = alpha.shape[dim]
    s = alpha.sum(dim=dim, keepdim=True)
    return (
        torch.lgamma(s).squeeze(dim)
        - math.lgamma(k)
        - torch.lgamma(alpha).sum(dim=dim)
        + ((alpha - 1.0) * (torch.digamma(alpha) - torch.digamma(s))).sum(dim=dim)
    )


def evidential_dirichlet_loss(
    alpha: Tensor,
    target: Tensor,
    *,
    dim: int = -1,
    kl_weight: float = 1.0,
    weight: Tensor | None = None,
    reduction: str = "mean",
) -> Tensor:
    """Evidential cross-entropy of Dirichlet concentrations against one-hot targets.

    Args:
        alpha: concentrations (> 0), any shape, classes along ``dim``.
        target: one-hot (float) targets, same shape as ``alpha``.
        dim: the class dimension.
        kl_weight: lambda, the weight of the KL regulariser (see ``annealing_coefficient``).
        weight: optional per-element weight, broadcastable to ``alpha`` without ``dim``.
        reduction: ``"mean"`` (weighted mean, a scalar) or ``"none"`` (``w * L`` per element).
    """
    _check_reduction(reduction)
    target = target.to(alpha.dtype)
    s = alpha.sum(dim=dim, keepdim=True)
    loss = (target * (torch.digamma(s) - torch.digamma(alpha))).sum(dim=dim)
    if kl_weight != 0.0:
        alpha_tilde = target + (1.0 - target) * alpha
        loss = loss + kl_weight * kl_dirichlet_to_uniform(alpha_tilde, dim=dim)
    return _reduce(loss, weight, reduction)


def evidential_beta_loss(
    alpha: Tensor,
    beta: Tensor,
    target: Tensor,
    *,
    kl_weight: float = 1.0,
    weight: Tensor | None = None,
    reduction: str = "mean",
) -> Tensor:
    """Evidential cross-entropy of Beta(alpha, beta) occupancy against a 0/1 target.

    The two-class case of ``evidential_dirichlet_loss`` in closed form: with ``r`` the true
    class's concentration and ``m`` the other's, ``L = psi(alpha + beta) - psi(r) +
    lambda * (log m - 1 + 1 / m)``, since ``alpha_tilde = (1, m)`` and
    ``KL(Beta(1, m) || U) = log m - (m - 1) / m``. Equal to the stacked two-class Dirichlet
    loss, without its stacked copies and log-gammas: 22 against 76 ms forward, on one v_o
    training batch (``experiments/bench/training_step.json``).

    Args:
        alpha: evidence + 1 for "occupied" (> 0), any shape.
        beta: evidence + 1 for "free" (> 0), same shape.
        target: 1 where occupied, 0 where free, same shape.
        kl_weight, weight, reduction: as in ``evidential_dirichlet_loss``.

    Raises:
        ValueError: a target value other than 0 or 1.
    """
    _check_reduction(reduction)
    occupied = target > 0.5
    if not torch.equal(occupied.to(target.dtype), target):
        raise ValueError("evidential_beta_loss: target must hold only 0 and 1")
    right = torch.where(occupied, alpha, beta)
    loss = torch.digamma(alpha + beta) - torch.digamma(right)
    if kl_weight != 0.0:
        wrong = torch.where(occupied, beta, alpha)
        loss = loss + kl_weight * (torch.log(wrong) - 1.0 + 1.0 / wrong)
    return _reduce(loss, weight, reduction)


def binary_cross_entropy_loss(
    logits: Tensor,
    target: Tensor,
    *,
    weight: Tensor | None = None,
    reduction: str = "mean",
) -> Tensor:
    """Plain twin of ``evidential_beta_loss``: BCE of occupancy logits vs a 0/1 target."""
    _check_reduction(reduction)
    loss = F.binary_cross_entropy_with_logits(logits, target.to(logits.dtype), reduction="none")
    return _reduce(loss, weight, reduction)


def cross_entropy_loss(
    logits: Tensor,
    target: Tensor,
    *,
    dim: int = -1,
    weight: Tensor | None = None,
    reduction: str = "mean",
) -> Tensor:
    """Plain twin of ``evidential_dirichlet_loss``: CE of class logits vs one-hot targets."""
    _check_reduction(reduction)
    loss = -(target.to(logits.dtype) * F.log_softmax(logits, dim=dim)).sum(dim=dim)
    return _reduce(loss, weight, reduction)


def _check_reduction(reduction: str) -> None:
    if reduction not in _REDUCTIONS:
        raise ValueError(f"reduction must be one of {_REDUCTIONS}, not {reduction!r}")


def _reduce(loss: Tensor, weight: Tensor | None, reduction: str) -> Tensor:
    if weight is None:
        return loss if reduction == "none" else loss.mean()
    w = torch.broadcast_to(weight.to(loss.dtype), loss.shape)
    if reduction == "none":
        return w * loss
    return (w * loss).sum() / w.sum().clamp_min(torch.finfo(loss.dtype).tiny)
