"""Training of the push-dynamics model v_a (paper Sec. II-E.2) on an ``msdm-pushes/1`` dataset.

Every epoch, every training push gives a sequence of ``l`` in [1, max_views = 10] of its
pre-push views (drawn without replacement, seeded by seed, epoch and push; mirrored in x with
probability 1/2; see ``push_dataset``). Without gradients, the belief before the push is built
recursively from the uniform prior, ``belief_t = v_o(belief_{t-1}, evidence_t)``, with the
trained completion model ``completion_weights`` (or, when that is empty, with the naive
update and its default weights, a fallback for tests); then ``v_a(belief_l, zeta)`` is trained
with the sum of three evidential losses (``evidential_loss``, KL weight
``min(max_kl_weight, epoch / anneal_epochs)``), each the voxel / column mean of one push,
averaged over the batch:

* occupancy: the post-push Beta against ``gt_occ_post`` (occupied voxels weighted
  ``occupied_weight``);
* semantics: the post-push Dirichlet against one-hot ``gt_sem_post``;
* change: the change Beta against ``|gt_occ_post - gt_occ_pre|`` (changed voxels weighted
  ``changed_weight``).

Each epoch logs (``logging``, and on the progress bar) the train and validation losses (per
push) and, on the validation pushes (fixed sequences, no mirroring), the means over pushes of:
``val_occ_iou``, ``val_occ_ece``, ``val_sem_miou`` of the predicted post-push belief against
the post-push ground truth; ``val_change_iou`` of ``change_p > 0.5`` against the true change;
and the "nothing moved" baseline ``val_baseline_occ_iou``, ``val_baseline_occ_ece``,
``val_baseline_sem_miou``: the pre-push belief itself against the post-push ground truth;
and ``val_prior_occ_iou``, ``val_prior_occ_ece``, ``val_prior_sem_miou``: the network's push
prior alone (``prior``: the corridor or the planar rollout; what an untrained v_a predicts).
The epoch loop is ``training_loop.run_training``, shared with the completion trainer: a
checkpoint is written atomically after every epoch (``checkpoints``) and a run resumes after
its last epoch; the weights and model card are written when all epochs are done or
``max_minutes`` ran out (checked after each epoch's training batches, so that the last epoch
is always validated). The same config and seed give the same weights.

Class balance: occupied and changed voxels are rare. On a synthetic set (one box per push,
2 cm grid, naive beliefs) the unweighted losses settled on "everything free, nothing changes"
(val IoU 0 after 25 epochs), while ``occupied_weight = changed_weight = 10`` reached val IoU
0.52 against the baseline's 0.04 and change IoU 0.55 after 40 epochs.
"""

import logging
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
from torch.utils.data import DataLoader

from msdm_drake.learning import training_loop
from msdm_drake.learning.checkpoints import resume_fields, start_from_weights
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.evidential_loss import evidential_beta_loss, evidential_dirichlet_loss
from msdm_drake.learning.networks import (
    BeliefTensors,
    EvidenceTensors,
    prior_belief,
)
from msdm_drake.learning.push_dataset import (
    PushBatch,
    PushDataset,
    collate_pushes,
    read_push_manifest,
)
from msdm_drake.learning.push_model import PushModel
from msdm_drake.learning.push_net import PRIORS, PushNet, PushNetOutput, PushTensors
from msdm_drake.learning.training_config import TrainingConfig, check_choice
from msdm_drake.learning.weights import sha256_of
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.metrics import evaluate_belief, occupancy_iou
from msdm_drake.mapping.naive_update import NaiveWeights

_LOG = logging.getLogger(__name__)
#: Config fields that must be equal for a checkpoint to be resumed.
_RESUME_FIELDS = ("completion_weights", "lr", "batch_size", "seed", "anneal_epochs",
                  "max_kl_weight", "base_channels", "levels", "max_views", "min_views",
                  "init_weights", "val_fraction", "split_seed", "occupied_weight",
                  "changed_weight", "prior")


@dataclass
class PushTrainConfig(TrainingConfig):
    """Training of v_a: the fields of ``TrainingConfig`` (``data_dir`` an ``msdm-pushes/1``
    dataset, batches and splits of pushes) and

    Attributes:
        completion_weights: the trained v_o that builds the pre-push beliefs; empty: the
            naive update (default ``NaiveWeights``) instead.
        changed_weight: change-loss weight of changed voxels relative to unchanged ones.
        prior: the network's residual base, ``"corridor"`` or ``"planar"``
            (``push_net.PushNetConfig.prior``); a fine-tune (``init_weights``) may change it.
        validate_every: validate after every this many epochs and after the last one (the
            epochs between log the train loss only): each validation rebuilds every held-out
            push's belief with v_o and scores three beliefs per push.
    """

    out_file: str = "models/push.pt"
    completion_weights: str = "models/completion.pt"
    changed_weight: float = 1.0
    prior: str = "corridor"
    validate_every: int = 1

    def validate(self) -> None:
        """``TrainingConfig.validate`` and ``prior`` one of ``push_net.PRIORS``."""
        super().validate()
        check_choice("prior", self.prior, PRIORS, ", ".join(PRIORS))


def train_push(config: PushTrainConfig) -> dict:
    """Train (or resume training) v_a; write weights + card; return the metrics.

    Returns:
        ``{"epochs_completed", "stopped_early", "train_time_s", "train_loss", "val_loss",
        "val_occ_iou", "val_occ_ece", "val_sem_miou", "val_change_iou",
        "val_baseline_occ_iou", "val_baseline_occ_ece", "val_baseline_sem_miou",
        "val_prior_occ_iou", "val_prior_occ_ece", "val_prior_sem_miou", "history"}``;
        ``history`` holds one dict per epoch: ``epoch`` (1-based), ``train_loss`` and, on the
        epochs validated (``validate_every``, and always the last), the validation metrics.
    """
    config.validate()
    data = training_loop.training_data(config, read_push_manifest, PushDataset, "push", "pushes")
    v_o = None
    if config.completion_weights:
        v_o = CompletionModel.load(config.completion_weights, data.grid)
        v_o.net.eval()

    torch.manual_seed(config.seed)
    model = PushModel.create(data.grid, base_channels=config.base_channels, levels=config.levels,
                             prior=config.prior)
    initial = start_from_weights(
        model.net, config, lambda path: PushModel.load(path, data.grid),
        same_weights=lambda source, net: replace(source, prior=net.prior) == net)

    def train_step(batch: PushBatch, kl_weight: float) -> float:
        belief = pre_push_beliefs(v_o, batch)
        loss = _push_losses(model.net(belief, _zeta(batch)), batch, config, kl_weight)
        loss.mean().backward()
        return float(loss.detach().sum())

    result = training_loop.run_training(config, training_loop.TrainingTask(
        what="push", net=model.net, train_set=data.train_set, collate=collate_pushes,
        train_step=train_step,
        validate=lambda kl_weight: _validate(model.net, v_o, data.val_set, config, kl_weight),
        resume_fields=_resume_fields(config), log=_LOG, validate_every=config.validate_every,
        time_checked_after_validation=False))
    model.save(config.out_file, _model_card(config, data, result, initial))
    return result


def pre_push_beliefs(v_o: CompletionModel | None, batch: PushBatch) -> BeliefTensors:
    """The belief after each sequence's views, from the uniform prior, without gradients.

    Args:
        v_o: the completion model, applied once per view as ``CompletionModel.update``
            applies it (its calibration included); None for the naive update
            (``NaiveWeights`` defaults: the prior plus the weighted sums of the evidence).
        batch: the pushes; padded views (``valid`` False) leave the belief unchanged.

    Returns:
        alpha, beta (B, X, Y, Z) and sem (B, X, Y, K).
    """
    n, steps = batch.valid.shape
    belief = prior_belief(n, tuple(batch.gt_occ_pre.shape[1:]), NUM_CLASSES)
    if v_o is None:
        w = NaiveWeights()
        return BeliefTensors(belief.alpha + w.hit * batch.hits.sum(1),
                             belief.beta + w.free * batch.free.sum(1),
                             belief.sem + w.semantic * batch.sem.sum(1))
    with torch.no_grad():
        for t in range(steps):
            idx = batch.valid[:, t].nonzero().squeeze(1)
            out = v_o.calibrated(v_o.net(BeliefTensors(*(f[idx] for f in belief)),
                                         EvidenceTensors(batch.hits[idx, t], batch.free[idx, t],
                                                         batch.sem[idx, t])).belief)
            belief = BeliefTensors(*(f.index_copy(0, idx, new) for f, new in zip(belief, out)))
    return belief


def _zeta(batch: PushBatch) -> PushTensors:
    return PushTensors(swept=batch.swept, start=batch.start, end=batch.end)


def _push_losses(out: PushNetOutput, batch: PushBatch, config: PushTrainConfig,
                 kl_weight: float) -> torch.Tensor:
    """Per-push loss (B,): occupancy and change voxel means + semantic column mean."""
    dims = (1, 2, 3)
    occ_weight = 1.0 + (config.occupied_weight - 1.0) * batch.gt_occ_post
    occ = evidential_beta_loss(out.belief.alpha, out.belief.beta, batch.gt_occ_post,
                               kl_weight=kl_weight, weight=occ_weight, reduction="none")
    sem = evidential_dirichlet_loss(out.belief.sem, F.one_hot(batch.gt_sem_post, NUM_CLASSES),
                                    dim=-1, kl_weight=kl_weight, reduction="none")
    change = (batch.gt_occ_post - batch.gt_occ_pre).abs()
    change_weight = 1.0 + (config.changed_weight - 1.0) * change
    chg = evidential_beta_loss(out.change_alpha, out.change_beta, change, kl_weight=kl_weight,
                               weight=change_weight, reduction="none")
    return (occ.sum(dims) / occ_weight.sum(dims) + sem.mean(dim=(1, 2))
            + chg.sum(dims) / change_weight.sum(dims))


def _validate(net: PushNet, v_o: CompletionModel | None, val_set: PushDataset,
              config: PushTrainConfig, kl_weight: float) -> dict:
    """Validation loss, post-push metrics and the "nothing moved" baseline, means over pushes."""
    net.eval()
    loader = DataLoader(val_set, batch_size=config.batch_size, shuffle=False,
                        collate_fn=collate_pushes)
    voxel_size = val_set.manifest.voxel_size
    loss_sum, per_push = 0.0, []

    def to_belief(b: BeliefTensors, i: int) -> Belief:
        return Belief(alpha=b.alpha[i].numpy(), beta=b.beta[i].numpy(), sem=b.sem[i].numpy(),
                      voxel_size=voxel_size)

    with torch.no_grad():
        for batch in loader:
            pre = pre_push_beliefs(v_o, batch)
            out = net(pre, _zeta(batch))
            prior = net.prior(pre, _zeta(batch))
            loss_sum += float(_push_losses(out, batch, config, kl_weight).sum())
            change_p = out.change_alpha / (out.change_alpha + out.change_beta)
            for i in range(batch.valid.shape[0]):
                gt_occ = batch.gt_occ_post[i].numpy() > 0.5
                gt_sem = batch.gt_sem_post[i].numpy()
                post = evaluate_belief(to_belief(out.belief, i), gt_occ, gt_sem)
                base = evaluate_belief(to_belief(pre, i), gt_occ, gt_sem)
                geometric = evaluate_belief(to_belief(prior, i), gt_occ, gt_sem)
                changed = gt_occ != (batch.gt_occ_pre[i].numpy() > 0.5)
                per_push.append({
                    "val_occ_iou": post["occ_iou"], "val_occ_ece": post["occ_ece"],
                    "val_sem_miou": post["sem_miou"],
                    "val_change_iou": float(occupancy_iou(change_p[i].numpy(), changed)),
                    "val_baseline_occ_iou": base["occ_iou"],
                    "val_baseline_occ_ece": base["occ_ece"],
                    "val_baseline_sem_miou": base["sem_miou"],
                    "val_prior_occ_iou": geometric["occ_iou"],
                    "val_prior_occ_ece": geometric["occ_ece"],
                    "val_prior_sem_miou": geometric["sem_miou"],
                })
    return {"val_loss": loss_sum / len(val_set),
            **{k: float(np.mean([m[k] for m in per_push])) for k in per_push[0]}}


def _resume_fields(config: PushTrainConfig) -> dict:
    fields = resume_fields(config, _RESUME_FIELDS)
    if config.completion_weights:
        fields["completion_weights"] = str(Path(config.completion_weights).resolve())
        fields["completion_sha256"] = sha256_of(config.completion_weights)
    return fields


def _model_card(config: PushTrainConfig, data: training_loop.TrainingData,
                result: dict, initial: dict) -> dict:
    """The trainer's fields of the model card (``weights.save_weights`` adds the rest)."""
    if config.completion_weights:
        beliefs = {"source": "completion model v_o", "weights": str(config.completion_weights),
                   "sha256": sha256_of(config.completion_weights)}
    else:
        beliefs = {"source": "naive update", "weights": asdict(NaiveWeights())}
    return {
        "model": "push dynamics v_a (evidential)",
        "pre_push_beliefs": beliefs,
        "zeta_encoding": "swept mask per z bin; start / end blobs, path direction field, "
                         "start / end heights (push_net)",
        "residual_base": PRIORS[config.prior],
        **training_loop.card_fields(config, data, result, initial, "push", "pushes"),
    }
