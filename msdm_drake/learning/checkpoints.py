"""Training checkpoints and warm starts, shared by the v_o and v_a trainers.

A checkpoint (``save_checkpoint``, written atomically after every epoch) holds the network and
optimiser states, the epochs done, the torch RNG state, the per-epoch history, the training
seconds so far, the trainer (``"completion"``, ``"push"``) and the config fields a resume must
match; ``resume_checkpoint`` refuses, with an ``MsdmError`` naming the file, any other.
``resume_fields`` gives the config values a checkpoint records; ``start_from_weights`` copies
a shipped weights file into a new network (``init_weights``); ``training_time_fields`` gives
the card the run's and the whole chain's training time. The epoch loop that writes and
resumes checkpoints is ``training_loop``.
"""

import hashlib
import json
import operator
from pathlib import Path

import torch

from msdm_drake.errors import MsdmError
from msdm_drake.learning.training_config import TrainingConfig
from msdm_drake.learning.weights import atomic_torch_save, card_path, safe_torch_load

_CHECKPOINT_VERSION = 1

#: Resume fields added later, with the value older checkpoints (which lack them) were made with.
_LATER_RESUME_FIELDS = {"min_views": 1, "init_weights": "", "semantic_kl_weight": 1.0,
                        "max_kl_weight": 1.0}


def save_checkpoint(path: Path, *, epoch: int, net: torch.nn.Module,
                    optimizer: torch.optim.Optimizer, history: list[dict], train_time_s: float,
                    resume_fields: dict, what: str) -> None:
    """Write a checkpoint atomically: model, optimiser, ``epoch`` (epochs done), the torch RNG
    state, ``history``, training seconds, the config fields a resume must match and the
    trainer ``what`` (``"completion"``, ``"push"``)."""
    atomic_torch_save(
        {"version": _CHECKPOINT_VERSION, "trainer": what, "epoch": epoch,
         "model": net.state_dict(),
         "optimizer": optimizer.state_dict(), "torch_rng": torch.get_rng_state(),
         "history": history, "train_time_s": train_time_s, "resume_fields": resume_fields},
        path,
    )


def resume_fields(config: TrainingConfig, names: tuple[str, ...]) -> dict:
    """The values of the config fields ``names`` that a resume must match, with
    ``data_dir`` as an absolute path and ``data_manifest``, the sha256 of the dataset's
    manifest (a dataset regenerated or grown in the same directory is other data)."""
    fields = {name: getattr(config, name) for name in names}
    fields["data_dir"] = str(Path(config.data_dir).resolve())
    manifest = Path(config.data_dir) / "manifest.json"
    fields["data_manifest"] = (hashlib.sha256(manifest.read_bytes()).hexdigest()
                               if manifest.is_file() else None)
    return fields


def start_from_weights(net: torch.nn.Module, config: TrainingConfig, load,
                       same_weights=operator.eq) -> dict:
    """Copy the weights of ``config.init_weights`` (``load(path)`` returns a model with a
    ``net``) into ``net`` and return what the model card records of them ({} without one).
    ``same_weights(source_config, net_config)`` says whether the file's weights fit ``net``
    (default: equal network configs).

    Raises:
        MsdmError: when the file's network differs from ``net`` (architecture, grid, head).
    """
    if not config.init_weights:
        return {}
    source = load(config.init_weights).net
    if not same_weights(source.config, net.config):
        raise MsdmError(f"init_weights {config.init_weights}: its network {source.config} "
                        f"differs from the configured one {net.config}")
    net.load_state_dict(source.state_dict())
    card = json.loads(card_path(config.init_weights).read_text())  # verified by ``load``
    training = card.get("training", {})
    return {"file": str(config.init_weights), "sha256": card.get("sha256"),
            "time_s": training.get("time_s"),
            "total_time_s": training.get("total_time_s", training.get("time_s")),
            "epochs_completed": training.get("epochs_completed")}


def training_time_fields(train_time_s: float, initial: dict) -> dict:
    """The model card's training-time fields: ``time_s`` (this run), ``total_time_s`` (this run
    plus the whole chain of ``init_weights`` it started from; a parent card without
    ``total_time_s`` counts with its own ``time_s``) and ``initialised_from`` (with one)."""
    total = train_time_s + (initial.get("total_time_s") or 0.0)
    return {"time_s": round(train_time_s, 1), "total_time_s": round(total, 1),
            **({"initialised_from": initial} if initial else {})}


def resume_checkpoint(path: Path, *, resume_fields: dict, net: torch.nn.Module,
                      optimizer: torch.optim.Optimizer,
                      what: str) -> tuple[int, list[dict], float]:
    """Load the checkpoint at ``path`` if there is one into ``net``, ``optimizer`` and the
    torch RNG: (next epoch, history, training seconds so far); (0, [], 0) without one.

    Refuses (``MsdmError``) another version, another trainer ``what`` (``"completion"``,
    ``"push"``; checkpoints without the field are completion ones), a ``resume_fields`` value
    that differs, or a state that does not fit.
    """
    if not path.exists():
        return 0, [], 0.0
    ck = safe_torch_load(path, "checkpoint", "delete it to train from the start")
    if not isinstance(ck, dict) or ck.get("version") != _CHECKPOINT_VERSION:
        raise MsdmError(f"checkpoint {path} is not a version {_CHECKPOINT_VERSION} "
                        f"{what} checkpoint")
    if ck.get("trainer", "completion") != what:
        raise MsdmError(f"checkpoint {path} is a {ck.get('trainer')} checkpoint, not {what}")
    made_with = {**_LATER_RESUME_FIELDS, **ck["resume_fields"]}
    differ = [k for k in resume_fields if made_with.get(k) != resume_fields[k]]
    if differ:
        k = differ[0]
        raise MsdmError(f"checkpoint {path} was made with {k} = {made_with.get(k)!r}, "
                        f"this config has {resume_fields[k]!r}; delete the checkpoint or "
                        f"restore {k}")
    try:
        net.load_state_dict(ck["model"])
        optimizer.load_state_dict(ck["optimizer"])
    except (KeyError, RuntimeError, ValueError) as e:
        raise MsdmError(f"checkpoint {path} does not fit the model ({e})") from e
    torch.set_rng_state(ck["torch_rng"])
    return int(ck["epoch"]), list(ck["history"]), float(ck["train_time_s"])
