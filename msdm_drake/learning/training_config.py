"""What the trainers of v_o and v_a share: their config fields, checks and checkpoint path.

``TrainingConfig`` is a base dataclass; ``train_completion.CompletionTrainConfig`` and
``train_push.PushTrainConfig`` add their own fields and defaults (and check their named
choices with ``check_choice``). Load either with
``pydrake.common.yaml.yaml_load_typed`` (through ``config_files.load_config``).
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

from dataclasses import dataclass
from pathlib import Path

from msdm_drake.config_files import MAX_SEED
from msdm_drake.errors import MsdmError

#: Ranges of the training-config fields: (smallest, largest), inclusive.
_FIELD_RANGES = {
    "epochs": (1, 100_000), "batch_size": (1, 4096), "seed": (0, MAX_SEED),
    "split_seed": (0, MAX_SEED), "anneal_epochs": (0, 100_000), "max_kl_weight": (1e-6, 1.0),
    "max_minutes": (0.0, 1e6),
    "base_channels": (1, 512), "levels": (1, 5), "max_views": (1, 1000), "min_views": (1, 1000),
    "val_fraction": (0.0, 1.0), "occupied_weight": (0.0, 1e6), "changed_weight": (0.0, 1e6),
    "validate_every": (1, 100_000), "semantic_kl_weight": (0.0, 1e6),
}


@dataclass
class TrainingConfig:
    """The fields every trainer has.

    Attributes:
        data_dir: the dataset directory.
        out_file: the weights file to write (its model card gets the same stem, ``.json``).
        epochs: total epochs (a resumed run continues up to this number).
        lr: Adam learning rate.
        batch_size: samples (scenes or pushes) per optimiser step.
        seed: seeds initialisation, batch order, view sequences and mirroring.
        anneal_epochs: KL weight ``min(max_kl_weight, epoch / anneal_epochs)``, epoch 0-based.
        max_kl_weight: the KL weight the annealing stops at, in (0, 1]. At full weight the KL
            term holds occupancy evidence below what the 0.5 threshold of IoU rewards; the
            shipped v_a's fine-tune ends at 1/3 (`docs/research/pushes.md`, "Retraining v_a").
        max_minutes: stop after the epoch that passes this wall time (0: no limit).
        checkpoint_path: the checkpoint; empty means ``out_file`` with suffix ``.ckpt``.
        base_channels, levels: the U-Net's width and depth.
        max_views: the longest view sequence.
        min_views: the shortest view sequence (lengths are uniform in [min_views, max_views]).
        init_weights: a weights file of the same network to start from (fine-tuning); empty:
            seeded random initialisation. Its sha256 and training time go into the card.
        val_fraction, split_seed: the seeded train / validation split by sample.
        occupied_weight: loss weight of occupied voxels relative to free ones.
        progress: show progress bars.
    """

    data_dir: str = ""
    out_file: str = ""
    epochs: int = 30
    lr: float = 3e-3
    batch_size: int = 8
    seed: int = 0
    anneal_epochs: int = 10
    max_kl_weight: float = 1.0
    max_minutes: float = 0.0
    checkpoint_path: str = ""
    base_channels: int = 16
    levels: int = 3
    max_views: int = 10
    min_views: int = 1
    init_weights: str = ""
    val_fraction: float = 0.1
    split_seed: int = 0
    occupied_weight: float = 1.0
    progress: bool = True

    def checkpoint(self) -> Path:
        """The checkpoint file actually used."""
        return Path(self.checkpoint_path) if self.checkpoint_path else Path(
            self.out_file).with_suffix(".ckpt")

    def validate(self) -> None:
        """Raise :class:`MsdmError` naming the first field that is out of its range or not
        finite; ``lr`` must be in (0, 10]."""
        if not 0.0 < self.lr <= 10.0:  # also refuses NaN
            raise MsdmError(f"training config: lr must be in (0, 10], got {self.lr}")
        for name, (low, high) in _FIELD_RANGES.items():
            value = getattr(self, name, None)
            if value is not None and not low <= value <= high:
                raise MsdmError(f"training config: {name} must be in [{low}, {high}], "
                                f"got {value}")
        if self.min_views > self.max_views:
            raise MsdmError(f"training config: min_views {self.min_views} exceeds max_views "
                            f"{self.max_views}")
        if self.init_weights and not Path(self.init_weights).is_file():
            raise MsdmError(f"training config: init_weights {self.init_weights}: no such "
                            f"weights file")


def check_choice(name: str, value: str, choices, shown: str) -> None:
    """Raise :class:`MsdmError` when the config field ``name``'s ``value`` is not one of
    ``choices`` (written ``shown`` in the message)."""
    if value not in choices:
        raise MsdmError(f"training config: {name} must be one of {shown}, got {value!r}")
