"""Training of the map-completion model v_o (paper Sec. II-D.2) on an ``msdm-maps/1`` dataset.

Every epoch, every training scene gives a sequence of ``l`` in [min_views = 1, max_views = 10]
of its views (drawn without replacement, seeded by seed, epoch and scene; see ``map_dataset``),
mirrored in x with probability 1/2. Starting from the uniform prior (alpha = beta = 1, sem = 1),
the network is applied recursively, ``belief_t = v_o(belief_{t-1}, evidence_t)``, and the losses
of all steps are summed: occupancy (Beta vs ``gt_occ``) plus semantics (Dirichlet vs one-hot
``gt_sem``), each the voxel / column mean of one scene, averaged over the batch. The evidential
model uses ``evidential_loss`` with KL weight ``min(max_kl_weight, epoch / anneal_epochs)``
(times ``semantic_kl_weight`` in the semantic term); the plain twin BCE + CE.
``occupied_weight`` multiplies the occupancy loss of occupied voxels (class balancing).

Recursion: the belief is **detached between steps** (truncated back-propagation of one step).
Each step's loss already targets the ground truth, each step's input is the belief the
network produces at inference time, and gradients are accumulated step by step, so memory
stays that of one step instead of growing with ``l`` (full back-propagation through ten steps
at batch 8 would hold ten graphs in the 2-core CPU's memory).

Each epoch logs (``logging``, and on the progress bar) the train and validation losses (the
same objective, with the epoch's KL weight; per scene, summed over its steps) and the
validation occupancy IoU and ECE and semantic mIoU and mECE of ``mapping.metrics`` (means
over scenes), on the final belief of each validation sequence (fixed sequences, no
mirroring). A checkpoint (model, optimiser, epoch, torch RNG state, history, training time)
is written atomically after every epoch; a run finds it and resumes after its last epoch. When
all epochs are done, or ``max_minutes`` ran out (checked after each epoch), the weights and
model card are written with ``weights.save_weights``. The same config and seed give the same
weights.

The epoch loop (time limit, checkpoints, resume, history, progress bar) is
``training_loop.run_training``, and checkpoints and ``init_weights`` go through
``checkpoints``, both shared with the push trainer.
"""

import logging
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch.utils.data import DataLoader

from msdm_drake.learning import training_loop
from msdm_drake.learning.checkpoints import resume_fields, start_from_weights
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.evidential_loss import (
    binary_cross_entropy_loss,
    cross_entropy_loss,
    evidential_beta_loss,
    evidential_dirichlet_loss,
)
from msdm_drake.learning.map_dataset import (
    MapBatch,
    MapDataset,
    collate_sequences,
    read_manifest,
)
from msdm_drake.learning.networks import (
    EVIDENCE_RESIDUALS,
    BeliefTensors,
    CompletionNet,
    EvidenceTensors,
    NetOutput,
    prior_belief,
)
from msdm_drake.learning.training_config import TrainingConfig, check_choice
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.metrics import evaluate_belief

_LOG = logging.getLogger(__name__)
#: ``mapping.metrics.evaluate_belief`` keys reported (with prefix ``val_``) each epoch.
_VAL_METRICS = ("occ_iou", "occ_ece", "sem_miou", "sem_mece")
#: Config fields that must be equal for a checkpoint to be resumed.
_RESUME_FIELDS = ("plain", "lr", "batch_size", "seed", "anneal_epochs", "max_kl_weight",
                  "base_channels", "levels", "evidence_residual", "max_views", "min_views",
                  "init_weights", "val_fraction", "split_seed", "occupied_weight",
                  "semantic_kl_weight")


@dataclass
class CompletionTrainConfig(TrainingConfig):
    """Training of v_o: the fields of ``TrainingConfig`` (``data_dir`` an ``msdm-maps/1``
    dataset, batches and splits of scenes) and

    Attributes:
        plain: train the plain twin (BCE + CE, probabilities) instead of the evidential model.
        evidence_residual: the evidential head's residual form, ``"log"`` or ``"softplus"``
            (``networks.CompletionNetConfig``).
        semantic_kl_weight: the semantic loss's KL weight relative to the occupancy loss's
            (``lambda_sem = semantic_kl_weight * lambda``); unused by the plain twin.
    """

    out_file: str = "models/completion.pt"
    base_channels: int = 32
    plain: bool = False
    evidence_residual: str = "log"
    semantic_kl_weight: float = 1.0

    def validate(self) -> None:
        """``TrainingConfig.validate`` and a known ``evidence_residual``."""
        super().validate()
        check_choice("evidence_residual", self.evidence_residual, EVIDENCE_RESIDUALS,
                     str(list(EVIDENCE_RESIDUALS)))


def train_completion(config: CompletionTrainConfig) -> dict:
    """Train (or resume training) v_o; write weights + card; return the metrics.

    Returns:
        ``{"epochs_completed", "stopped_early", "train_time_s", "train_loss", "val_loss",
        "val_occ_iou", "val_occ_ece", "val_sem_miou", "val_sem_mece", "history"}``;
        ``history`` holds one dict per epoch with the same six metrics and ``epoch``
        (1-based).
    """
    config.validate()
    data = training_loop.training_data(config, read_manifest, MapDataset, "map", "scenes")

    torch.manual_seed(config.seed)
    model = CompletionModel.create(data.grid, evidential=not config.plain,
                                   base_channels=config.base_channels, levels=config.levels,
                                   evidence_residual=config.evidence_residual)
    initial = start_from_weights(model.net, config,
                                 lambda path: CompletionModel.load(path, data.grid))

    def train_step(batch: MapBatch, kl_weight: float) -> float:
        return _run_sequences(model.net, batch, config, kl_weight, backward=True)[0]

    result = training_loop.run_training(config, training_loop.TrainingTask(
        what="completion", net=model.net, train_set=data.train_set, collate=collate_sequences,
        train_step=train_step,
        validate=lambda kl_weight: _validate(model.net, data.val_set, config, kl_weight),
        resume_fields=resume_fields(config, _RESUME_FIELDS), log=_LOG))
    model.save(config.out_file, _model_card(config, data, result, initial))
    return result


def _step_losses(out: NetOutput, gt_occ: torch.Tensor, gt_sem_onehot: torch.Tensor,
                 config: CompletionTrainConfig, kl_weight: float) -> torch.Tensor:
    """Per-scene loss of one step, (b,): occupancy voxel mean + semantic column mean."""
    weight = 1.0 + (config.occupied_weight - 1.0) * gt_occ
    if out.occ_logits is None:
        occ = evidential_beta_loss(out.belief.alpha, out.belief.beta, gt_occ,
                                   kl_weight=kl_weight, weight=weight, reduction="none")
        sem = evidential_dirichlet_loss(out.belief.sem, gt_sem_onehot, dim=-1,
                                        kl_weight=config.semantic_kl_weight * kl_weight,
                                        reduction="none")
    else:
        occ = binary_cross_entropy_loss(out.occ_logits, gt_occ, weight=weight, reduction="none")
        sem = cross_entropy_loss(out.sem_logits, gt_sem_onehot, dim=-1, reduction="none")
    return occ.sum(dim=(1, 2, 3)) / weight.sum(dim=(1, 2, 3)) + sem.mean(dim=(1, 2))


def _run_sequences(net: CompletionNet, batch: MapBatch, config: CompletionTrainConfig,
                   kl_weight: float, backward: bool) -> tuple[float, BeliefTensors]:
    """Run v_o over each sequence from the prior; return (summed loss over scenes and steps,
    final beliefs). With ``backward`` it accumulates the gradient of the batch mean."""
    n, steps = batch.valid.shape
    belief = prior_belief(n, tuple(batch.gt_occ.shape[1:]), NUM_CLASSES)
    onehot = F.one_hot(batch.gt_sem, NUM_CLASSES).float()
    total = 0.0
    for t in range(steps):
        idx = batch.valid[:, t].nonzero().squeeze(1)
        out = net(BeliefTensors(*(f[idx] for f in belief)),
                  EvidenceTensors(batch.hits[idx, t], batch.free[idx, t], batch.sem[idx, t]))
        loss = _step_losses(out, batch.gt_occ[idx], onehot[idx], config, kl_weight).sum()
        if backward:
            (loss / n).backward()
        total += float(loss.detach())
        belief = BeliefTensors(*(f.index_copy(0, idx, new.detach())
                                 for f, new in zip(belief, out.belief)))
    return total, belief


def _validate(net: CompletionNet, val_set: MapDataset, config: CompletionTrainConfig,
              kl_weight: float) -> dict:
    """Validation loss and ``mapping.metrics`` of the final beliefs, means over scenes."""
    net.eval()
    loader = DataLoader(val_set, batch_size=config.batch_size, shuffle=False,
                        collate_fn=collate_sequences)
    voxel_size = val_set.manifest.voxel_size
    loss_sum, per_scene = 0.0, []
    with torch.no_grad():
        for batch in loader:
            batch_loss, belief = _run_sequences(net, batch, config, kl_weight, backward=False)
            loss_sum += batch_loss
            for i in range(batch.valid.shape[0]):
                b = Belief(alpha=belief.alpha[i].numpy(), beta=belief.beta[i].numpy(),
                           sem=belief.sem[i].numpy(), voxel_size=voxel_size,
                           dogmatic=not net.config.evidential)
                per_scene.append(evaluate_belief(b, batch.gt_occ[i].numpy() > 0.5,
                                                 batch.gt_sem[i].numpy()))
    out = {"val_loss": loss_sum / len(val_set)}
    for key in _VAL_METRICS:
        out[f"val_{key}"] = sum(m[key] for m in per_scene) / len(per_scene)
    return out


def _model_card(config: CompletionTrainConfig, data: training_loop.TrainingData,
                result: dict, initial: dict) -> dict:
    """The trainer's fields of the model card (``weights.save_weights`` adds the rest)."""
    return {
        "model": "map completion v_o (" + ("plain" if config.plain else "evidential") + ")",
        **training_loop.card_fields(config, data, result, initial, "scene", "scenes",
                      training={"recursion": "belief detached between steps"}),
    }
