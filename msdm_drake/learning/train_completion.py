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

Checkpoints and ``init_weights`` go through ``checkpoints``, shared with the push trainer.
"""

import logging
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import torch
import torch.nn.functional as F
from torch.utils.data import DataLoader
from tqdm import tqdm

from msdm_drake.errors import MsdmError
from msdm_drake.learning.checkpoints import (
    resume_checkpoint,
    save_checkpoint,
    start_from_weights,
    training_time_fields,
)
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.evidential_loss import (
    annealing_coefficient,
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
    split_scenes,
)
from msdm_drake.learning.networks import (
    EVIDENCE_RESIDUALS,
    BeliefTensors,
    CompletionNet,
    EvidenceTensors,
    NetOutput,
    prior_belief,
)
from msdm_drake.learning.training_config import TrainingConfig
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.grid import VoxelGrid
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
        if self.evidence_residual not in EVIDENCE_RESIDUALS:
            raise MsdmError(f"training config: evidence_residual must be one of "
                            f"{list(EVIDENCE_RESIDUALS)}, got {self.evidence_residual!r}")


def train_completion(config: CompletionTrainConfig) -> dict:
    """Train (or resume training) v_o; write weights + card; return the metrics.

    Returns:
        ``{"epochs_completed", "stopped_early", "train_time_s", "train_loss", "val_loss",
        "val_occ_iou", "val_occ_ece", "val_sem_miou", "val_sem_mece", "history"}``;
        ``history`` holds one dict per epoch with the same six metrics and ``epoch``
        (1-based).
    """
    config.validate()
    manifest = read_manifest(config.data_dir)
    grid = VoxelGrid(manifest.voxel_size)
    if grid.shape != manifest.shape or manifest.num_classes != NUM_CLASSES:
        raise MsdmError(f"map dataset {config.data_dir}: grid {manifest.shape} with "
                        f"{manifest.num_classes} classes does not match voxel size "
                        f"{manifest.voxel_size} m ({grid.shape}) and {NUM_CLASSES} classes")
    train_ids, val_ids = split_scenes(len(manifest.shards), config.val_fraction, config.split_seed)
    if not train_ids or not val_ids:
        raise MsdmError(f"map dataset {config.data_dir}: {len(manifest.shards)} scenes cannot be "
                        f"split into training and validation (val_fraction {config.val_fraction})")
    train_set = MapDataset(config.data_dir, train_ids, max_views=config.max_views,
                           seed=config.seed, augment=True, min_views=config.min_views)
    val_set = MapDataset(config.data_dir, val_ids, max_views=config.max_views, seed=config.seed)

    torch.manual_seed(config.seed)
    model = CompletionModel.create(grid, evidential=not config.plain,
                                   base_channels=config.base_channels, levels=config.levels,
                                   evidence_residual=config.evidence_residual)
    initial = start_from_weights(model.net, config,
                                 lambda path: CompletionModel.load(path, grid))
    optimizer = torch.optim.Adam(model.net.parameters(), lr=config.lr)
    start_epoch, history, train_time = resume_checkpoint(
        config.checkpoint(), resume_fields=_resume_fields(config), net=model.net,
        optimizer=optimizer, what="completion")

    session_start = time.monotonic()
    stopped_early = False
    epochs_bar = tqdm(range(start_epoch, config.epochs), desc="epochs", initial=start_epoch,
                      total=config.epochs, disable=not config.progress)
    for epoch in epochs_bar:
        epoch_start = time.monotonic()
        kl_weight = annealing_coefficient(epoch, config.anneal_epochs, config.max_kl_weight)
        train_set.set_epoch(epoch)
        loader = DataLoader(train_set, batch_size=config.batch_size, shuffle=True,
                            collate_fn=collate_sequences,
                            generator=torch.Generator().manual_seed(config.seed * 100_003 + epoch))
        model.net.train()
        loss_sum = 0.0
        for batch in tqdm(loader, desc=f"epoch {epoch + 1}", leave=False,
                          disable=not config.progress):
            optimizer.zero_grad(set_to_none=True)
            batch_loss, _ = _run_sequences(model.net, batch, config, kl_weight, backward=True)
            optimizer.step()
            loss_sum += batch_loss
        metrics = {"epoch": epoch + 1, "train_loss": loss_sum / len(train_set),
                   **_validate(model.net, val_set, config, kl_weight)}
        history.append(metrics)
        train_time += time.monotonic() - epoch_start
        save_checkpoint(config.checkpoint(), epoch=epoch + 1, net=model.net,
                        optimizer=optimizer, history=history, train_time_s=train_time,
                        resume_fields=_resume_fields(config), what="completion")
        _LOG.info("epoch %d/%d: %s", epoch + 1, config.epochs,
                  ", ".join(f"{k} {v:.4f}" for k, v in metrics.items() if k != "epoch"))
        epochs_bar.set_postfix({k: round(v, 4) for k, v in metrics.items() if k != "epoch"})
        if config.max_minutes > 0 and time.monotonic() - session_start > 60 * config.max_minutes:
            stopped_early = epoch + 1 < config.epochs
            break
    epochs_bar.close()

    final = history[-1]
    result = {"epochs_completed": final["epoch"], "stopped_early": stopped_early,
              "train_time_s": train_time, **{k: v for k, v in final.items() if k != "epoch"},
              "history": history}
    model.save(config.out_file, _model_card(config, manifest, train_ids, val_ids, result,
                                            initial))
    return result


def _resume_fields(config: CompletionTrainConfig) -> dict:
    fields = {name: getattr(config, name) for name in _RESUME_FIELDS}
    fields["data_dir"] = str(Path(config.data_dir).resolve())
    return fields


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


def _model_card(config: CompletionTrainConfig, manifest, train_ids: list[int],
                val_ids: list[int], result: dict, initial: dict) -> dict:
    """The trainer's fields of the model card (``weights.save_weights`` adds the rest)."""
    return {
        "model": "map completion v_o (" + ("plain" if config.plain else "evidential") + ")",
        "grid": {"voxel_size": manifest.voxel_size, "shape": list(manifest.shape)},
        "data": {"dir": str(config.data_dir), "num_scenes": len(manifest.shards),
                 "train_scenes": len(train_ids), "val_scenes": len(val_ids),
                 "views_per_scene": manifest.num_views, "max_views": config.max_views},
        "training": {**asdict(config), "epochs_completed": result["epochs_completed"],
                     "stopped_early": result["stopped_early"],
                     **training_time_fields(result["train_time_s"], initial),
                     "recursion": "belief detached between steps"},
        "metrics": {k: v for k, v in result.items()
                    if k == "train_loss" or k.startswith("val_")},
    }
