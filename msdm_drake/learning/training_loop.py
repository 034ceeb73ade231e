"""The epoch loop shared by the trainers of v_o (``train_completion``) and v_a (``train_push``).

``run_training(config, task)`` runs epochs ``start .. config.epochs - 1`` (0-based; ``start``
is 0, or the epochs a checkpoint at ``config.checkpoint()`` holds, which it resumes: network,
optimiser, torch RNG, history and training seconds, through ``checkpoints``). Each epoch:

1. the KL weight ``min(max_kl_weight, epoch / anneal_epochs)``
   (``evidential_loss.annealing_coefficient``);
2. the training set's sequences of that epoch (``set_epoch``), in an order shuffled by a
   generator seeded with ``seed * 100_003 + epoch``, ``batch_size`` samples per batch; per
   batch: zero the gradients, ``task.train_step`` (accumulates them), one Adam step
   (learning rate ``lr``);
3. ``train_loss``: the summed step losses over the number of training samples;
4. validation, ``task.validate``, after every ``task.validate_every`` epochs, after the last
   one and after one that ends the run on time;
5. the epoch's metrics (``epoch``, 1-based, ``train_loss``, the validation's) appended to the
   history, a checkpoint written atomically, one log line (``task.log``) and the progress bar's
   postfix (``config.progress``);
6. ``max_minutes`` (0: no limit): the run stops after the epoch whose check finds this
   session's wall time past ``max_minutes`` minutes. ``task.time_checked_after_validation``
   says when the clock is read: after the checkpoint (the epoch's validation counts; the
   completion trainer), or after the training batches, before validation, so that the epoch
   that ends the run is always validated (the push trainer, which may skip validations).

The same config, task and seed give the same weights and history, whether run at once or
resumed from any checkpoint. ``run_training`` returns the run's result; the trainer writes
the weights and model card (``card_fields`` gives their shared fields). ``training_data``
reads, checks and splits a dataset as both trainers do.
"""

import logging
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

import torch
from torch.utils.data import DataLoader
from tqdm import tqdm

from msdm_drake.errors import MsdmError
from msdm_drake.learning.checkpoints import (
    resume_checkpoint,
    save_checkpoint,
    training_time_fields,
)
from msdm_drake.learning.evidential_loss import annealing_coefficient
from msdm_drake.learning.map_dataset import MapManifest, SequenceDataset, split_scenes
from msdm_drake.learning.training_config import TrainingConfig
from msdm_drake.mapping.belief import NUM_CLASSES
from msdm_drake.mapping.grid import VoxelGrid


@dataclass(frozen=True)
class TrainingTask:
    """What one trainer puts into ``run_training``.

    Attributes:
        what: the trainer, ``"completion"`` or ``"push"`` (recorded in and checked against
            the checkpoint).
        net: the network trained (its parameters go to Adam, its state to the checkpoint).
        train_set: the training samples (``set_epoch`` is called before each epoch).
        collate: the DataLoader's ``collate_fn`` (items of ``train_set`` -> one batch).
        train_step: ``(batch, kl_weight) -> loss``: accumulates the gradient of the batch's
            mean loss (``backward``) and returns the loss summed over the batch's samples.
        validate: ``kl_weight -> metrics``: the validation metrics (``val_...`` keys), with
            the network in eval mode; the loop sets train mode again for the next epoch.
        resume_fields: the config values a checkpoint must have been made with.
        log: the logger of the epoch lines (``"epoch e/E: key value, ..."``).
        validate_every: validate after every this many epochs (and always after the last
            one and the one that ends the run on time).
        time_checked_after_validation: read the clock for ``max_minutes`` after the epoch's
            validation and checkpoint (True) or after its training batches (False).
    """

    what: str
    net: torch.nn.Module
    train_set: SequenceDataset
    collate: Callable[[list], Any]
    train_step: Callable[[Any, float], float]
    validate: Callable[[float], dict[str, float]]
    resume_fields: dict
    log: logging.Logger
    validate_every: int = 1
    time_checked_after_validation: bool = True


@dataclass(frozen=True)
class TrainingData:
    """A dataset split for training (``training_data``).

    Attributes:
        manifest: the dataset's manifest; grid: the grid it is on.
        train_ids, val_ids: manifest indices of the training and validation samples.
        train_set: the training samples, sequences drawn anew each epoch and mirrored.
        val_set: the validation samples, the sequences of epoch 0, unmirrored.
    """

    manifest: MapManifest
    grid: VoxelGrid
    train_ids: list[int]
    val_ids: list[int]
    train_set: SequenceDataset
    val_set: SequenceDataset


def training_data(config: TrainingConfig, read: Callable[[str], MapManifest],
                  dataset_type: type[SequenceDataset], dataset: str,
                  samples: str) -> TrainingData:
    """Read the manifest of ``config.data_dir`` (``read``), check its grid, split its samples
    (``split_scenes`` with ``val_fraction``, ``split_seed``) and serve both sides as
    ``dataset_type`` (``max_views``, ``min_views`` for training, ``seed``).

    Raises:
        MsdmError: naming the ``dataset`` (``"map"``, ``"push"``) and its ``samples``
            (``"scenes"``, ``"pushes"``) when the manifest's grid does not follow from its
            voxel size, its classes are not ``NUM_CLASSES``, or the split leaves either side
            empty.
    """
    manifest = read(config.data_dir)
    grid = VoxelGrid(manifest.voxel_size, manifest.shape[2] * manifest.voxel_size)
    if grid.shape != manifest.shape or manifest.num_classes != NUM_CLASSES:
        raise MsdmError(f"{dataset} dataset {config.data_dir}: grid {manifest.shape} with "
                        f"{manifest.num_classes} classes does not match voxel size "
                        f"{manifest.voxel_size} m ({grid.shape}) and {NUM_CLASSES} classes")
    train_ids, val_ids = split_scenes(len(manifest.shards), config.val_fraction, config.split_seed)
    if not train_ids or not val_ids:
        raise MsdmError(f"{dataset} dataset {config.data_dir}: {len(manifest.shards)} {samples} "
                        f"cannot be split into training and validation (val_fraction "
                        f"{config.val_fraction})")
    train_set = dataset_type(config.data_dir, train_ids, max_views=config.max_views,
                             seed=config.seed, augment=True, min_views=config.min_views)
    val_set = dataset_type(config.data_dir, val_ids, max_views=config.max_views,
                           seed=config.seed)
    return TrainingData(manifest, grid, train_ids, val_ids, train_set, val_set)


def run_training(config: TrainingConfig, task: TrainingTask) -> dict:
    """Train ``task.net`` (or resume its checkpoint) as the module docstring says.

    Call it with torch seeded and the network initialised: the resumed RNG state replaces
    the seeded one.

    Returns:
        ``{"epochs_completed", "stopped_early", "train_time_s", **the last epoch's metrics
        but "epoch", "history"}``: ``train_time_s`` in seconds over all sessions (training
        and validation, not loading); ``history`` one dict per epoch, ``epoch`` 1-based.
    """
    optimizer = torch.optim.Adam(task.net.parameters(), lr=config.lr)
    start_epoch, history, train_time = resume_checkpoint(
        config.checkpoint(), resume_fields=task.resume_fields, net=task.net,
        optimizer=optimizer, what=task.what)

    session_start = time.monotonic()

    def out_of_time() -> bool:
        return (config.max_minutes > 0
                and time.monotonic() - session_start > 60 * config.max_minutes)

    stopped_early = False
    epochs_bar = tqdm(range(start_epoch, config.epochs), desc="epochs", initial=start_epoch,
                      total=config.epochs, disable=not config.progress)
    for epoch in epochs_bar:
        epoch_start = time.monotonic()
        kl_weight = annealing_coefficient(epoch, config.anneal_epochs, config.max_kl_weight)
        task.train_set.set_epoch(epoch)
        loader = DataLoader(task.train_set, batch_size=config.batch_size, shuffle=True,
                            collate_fn=task.collate,
                            generator=torch.Generator().manual_seed(config.seed * 100_003 + epoch))
        task.net.train()
        loss_sum = 0.0
        for batch in tqdm(loader, desc=f"epoch {epoch + 1}", leave=False,
                          disable=not config.progress):
            optimizer.zero_grad(set_to_none=True)
            loss_sum += task.train_step(batch, kl_weight)
            optimizer.step()
        stop = not task.time_checked_after_validation and out_of_time()
        metrics = {"epoch": epoch + 1, "train_loss": loss_sum / len(task.train_set)}
        if stop or epoch + 1 == config.epochs or (epoch + 1) % task.validate_every == 0:
            metrics.update(task.validate(kl_weight))
        history.append(metrics)
        train_time += time.monotonic() - epoch_start
        save_checkpoint(config.checkpoint(), epoch=epoch + 1, net=task.net,
                        optimizer=optimizer, history=history, train_time_s=train_time,
                        resume_fields=task.resume_fields, what=task.what)
        task.log.info("epoch %d/%d: %s", epoch + 1, config.epochs,
                      ", ".join(f"{k} {v:.4f}" for k, v in metrics.items() if k != "epoch"))
        epochs_bar.set_postfix({k: round(v, 4) for k, v in metrics.items() if k != "epoch"})
        if stop or (task.time_checked_after_validation and out_of_time()):
            stopped_early = epoch + 1 < config.epochs
            break
    epochs_bar.close()

    final = history[-1]
    return {"epochs_completed": final["epoch"], "stopped_early": stopped_early,
            "train_time_s": train_time, **{k: v for k, v in final.items() if k != "epoch"},
            "history": history}


def card_fields(config: TrainingConfig, data: TrainingData, result: dict, initial: dict,
                sample: str, samples: str, training: dict | None = None) -> dict:
    """The model card fields both trainers write: ``grid`` (voxel size in metres, shape);
    ``data``: the directory, the numbers of ``samples`` (``"scenes"``, ``"pushes"``) in all,
    for training and for validation, the views per ``sample`` (``"scene"``, ``"push"``) and
    ``max_views``; ``training``: the config, epochs done, early stop, the training times of
    ``checkpoints.training_time_fields`` (seconds), then ``training``; ``metrics``:
    ``train_loss`` and the ``val_`` ones of the last epoch."""
    manifest = data.manifest
    return {
        "grid": {"voxel_size": manifest.voxel_size, "shape": list(manifest.shape)},
        "data": {"dir": str(config.data_dir), f"num_{samples}": len(manifest.shards),
                 f"train_{samples}": len(data.train_ids), f"val_{samples}": len(data.val_ids),
                 f"views_per_{sample}": manifest.num_views, "max_views": config.max_views},
        "training": {**asdict(config), "epochs_completed": result["epochs_completed"],
                     "stopped_early": result["stopped_early"],
                     **training_time_fields(result["train_time_s"], initial),
                     **(training or {})},
        "metrics": {k: v for k, v in result.items()
                    if k == "train_loss" or k.startswith("val_")},
    }
