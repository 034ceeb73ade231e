"""Safe weight files and their model cards.

A weights file ``NAME.pt`` is ``torch.save`` of a dict (tensors and plain Python values only)::

    {"format": "msdm-weights", "format_version": 1,
     "config": {"kind": "completion", "voxel_size": 0.01, "shape": [80, 40, 40],
                "num_classes": 15, "evidential": true, "architecture": {...}},
     "state_dict": {...}}

It is always read with ``torch.load(weights_only=True)``, which unpickles no code. Next to it,
``NAME.json`` is the model card: ``format: msdm-model-card/1``, ``weights_file`` (the file
name), ``sha256`` of the weights file, ``config`` (a copy of the above), and whatever the
trainer adds (data size, training time, validation metrics).

``load_weights`` refuses with an ``MsdmError`` naming the file and the problem: a missing
weights file or card, a checksum mismatch (truncated or modified file), an unreadable or
corrupt file, another format version, another model kind, another grid (voxel size or
shape) or another number of classes than the caller expects.

``network_config`` builds the ``config`` above; ``NetworkModel`` is the base of the model
wrappers (``completion_model``, ``push_model``): their grid and ``save``.
"""

from __future__ import annotations

import hashlib
import json
import os
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import torch

from msdm_drake.errors import MsdmError
from msdm_drake.files import atomic_write, write_text_atomic
from msdm_drake.learning.format_json import read_format_json
from msdm_drake.mapping.grid import VoxelGrid

WEIGHTS_FORMAT = "msdm-weights"
WEIGHTS_FORMAT_VERSION = 1
CARD_FORMAT = "msdm-model-card/1"


@dataclass(frozen=True)
class WeightFile:
    """A verified weights file: its ``config``, ``state_dict`` and model ``card``."""

    path: Path
    config: dict
    state_dict: dict
    card: dict


def card_path(weights_path: str | os.PathLike) -> Path:
    """The model card of a weights file: same stem, ``.json``."""
    return Path(weights_path).with_suffix(".json")


def sha256_of(path: str | os.PathLike) -> str:
    """Hex SHA-256 of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


def atomic_torch_save(obj: object, path: str | os.PathLike) -> None:
    """``torch.save`` to a temporary file beside ``path``, then rename it into place."""
    with atomic_write(path, "wb") as f:
        torch.save(obj, f)


#: What to do about a weights file that is not one of ours.
SHIPPED_WEIGHTS_ADVICE = ("use the weights shipped in the package's models/ folder (restore "
                          "them with `git checkout -- models/` in a checkout, or reinstall "
                          "msdm_drake), or train your own with `msdm train`")


def safe_torch_load(path: str | os.PathLike, what: str, advice: str = SHIPPED_WEIGHTS_ADVICE
                    ) -> object:
    """``torch.load(weights_only=True)`` of a file this package wrote.

    torch's own warnings (e.g. about the pickle protocol) are silenced and its error text,
    which suggests loading untrusted files with ``weights_only=False``, is not passed on.

    Raises:
        MsdmError: one line naming ``what`` and ``path``, saying it is not a file this package
            wrote, and ``advice`` on what to do.
    """
    path = Path(path)
    if not path.is_file():
        raise MsdmError(f"{what} {path} does not exist")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return torch.load(path, map_location="cpu", weights_only=True)
    except Exception:  # torch raises many kinds for truncated, corrupt or unsafe files
        raise MsdmError(f"{what} {path} is not a {what} msdm_drake wrote (it is corrupt, "
                        f"truncated, or holds objects other than tensors); {advice}") from None


class NetworkModel:
    """The base of ``completion_model.CompletionModel`` and ``push_model.PushModel``: a torch
    network ``net`` on the grid of edge ``voxel_size`` (metres), saved with its card."""

    net: torch.nn.Module
    voxel_size: float

    @property
    def grid(self) -> VoxelGrid:
        """The grid of the network's input (its height from the network's shape)."""
        return VoxelGrid(self.voxel_size, self.net.config.shape[2] * self.voxel_size)

    def weights_config(self) -> dict:
        """The config stored in the weights file (module docstring; ``network_config``)."""
        raise NotImplementedError

    def save(self, path: str | os.PathLike, card: dict) -> dict:
        """Write the weights file and its model card (``card`` adds the trainer's fields)."""
        return save_network(path, self.net, self.weights_config(), card)


def network_config(kind: str, voxel_size: float, net_config, evidential: bool,
                   architecture: str, **architecture_fields) -> dict:
    """The ``config`` of a weights file (module docstring): ``kind``, the grid (voxel size in
    metres, ``net_config.shape``), ``net_config.num_classes``, ``evidential`` and the
    ``architecture`` by name, ``base_channels``, ``levels`` and ``architecture_fields``."""
    return {"kind": kind, "voxel_size": voxel_size, "shape": list(net_config.shape),
            "num_classes": net_config.num_classes, "evidential": evidential,
            "architecture": {"name": architecture, "base_channels": net_config.base_channels,
                             "levels": net_config.levels, **architecture_fields}}


def save_weights(path: str | os.PathLike, state_dict: dict, config: dict, card: dict) -> dict:
    """Write ``path`` (weights) and its model card atomically; return the card as written.

    Args:
        path: the weights file, conventionally ``*.pt``.
        state_dict: the model's tensors.
        config: must hold ``kind``, ``voxel_size`` (m), ``shape`` (X, Y, Z) and ``num_classes``;
            everything a loader needs to rebuild the model (architecture, evidential flag).
        card: the trainer's fields (data, training, metrics); JSON-serialisable.
    """
    for key in ("kind", "voxel_size", "shape", "num_classes"):
        if key not in config:
            raise ValueError(f"weights config needs {key!r}")
    path = Path(path)
    atomic_torch_save(
        {"format": WEIGHTS_FORMAT, "format_version": WEIGHTS_FORMAT_VERSION,
         "config": config, "state_dict": state_dict},
        path,
    )
    full_card = {**card, "format": CARD_FORMAT, "weights_file": path.name,
                 "sha256": sha256_of(path), "config": config}
    write_text_atomic(card_path(path), json.dumps(full_card, indent=2, sort_keys=True) + "\n")
    return full_card


def load_weights(
    path: str | os.PathLike,
    *,
    kind: str,
    voxel_size: float | None = None,
    shape: tuple[int, int, int] | None = None,
    num_classes: int | None = None,
) -> WeightFile:
    """Read and verify a weights file and its card; see the module docstring for refusals.

    ``voxel_size`` (m), ``shape`` and ``num_classes`` are checked only when given.
    """
    path = Path(path)
    if not path.is_file():
        raise MsdmError(f"weights file {path} does not exist")
    card = _read_card(path)
    if card.get("sha256") != sha256_of(path):
        raise MsdmError(
            f"weights file {path} does not match the sha256 in {card_path(path).name} "
            "(file truncated or modified)"
        )
    payload = safe_torch_load(path, "weights file")
    if not isinstance(payload, dict) or payload.get("format") != WEIGHTS_FORMAT:
        raise MsdmError(f"weights file {path} is not an msdm weights file")
    if payload.get("format_version") != WEIGHTS_FORMAT_VERSION:
        raise MsdmError(
            f"weights file {path} has format version {payload.get('format_version')}, "
            f"this version reads {WEIGHTS_FORMAT_VERSION}"
        )
    config, state_dict = payload.get("config"), payload.get("state_dict")
    if not isinstance(config, dict) or not isinstance(state_dict, dict):
        raise MsdmError(f"weights file {path} lacks its config or state_dict")
    if config.get("kind") != kind:
        raise MsdmError(f"weights file {path} holds a {config.get('kind')!r} model, not {kind!r}")
    if voxel_size is not None and abs(float(config.get("voxel_size", -1.0)) - voxel_size) > 1e-9:
        raise MsdmError(
            f"weights file {path} was trained at voxel size {config.get('voxel_size')} m, "
            f"not {voxel_size} m"
        )
    if shape is not None and tuple(config.get("shape", ())) != tuple(shape):
        raise MsdmError(
            f"weights file {path} was trained on grid {tuple(config.get('shape', ()))}, "
            f"not {tuple(shape)}"
        )
    if num_classes is not None and config.get("num_classes") != num_classes:
        raise MsdmError(
            f"weights file {path} predicts {config.get('num_classes')} classes, not {num_classes}"
        )
    return WeightFile(path=path, config=config, state_dict=state_dict, card=card)


def save_network(path: str | os.PathLike, net: torch.nn.Module, config: dict,
                 card: dict) -> dict:
    """``save_weights`` of a network's current tensors (detached copies)."""
    state = {k: v.detach().clone() for k, v in net.state_dict().items()}
    return save_weights(path, state, config, card)


def load_network(path: str | os.PathLike, *, kind: str, architecture: str,
                 build: Callable[[dict], torch.nn.Module], voxel_size: float | None = None,
                 shape: tuple[int, int, int] | None = None,
                 num_classes: int | None = None) -> tuple[torch.nn.Module, dict]:
    """Verified weights (``load_weights``) in a network: ``(net, config)``.

    Refuses another ``architecture`` name, and a state that does not fit the network
    ``build({**architecture fields, **config})`` makes, with an ``MsdmError`` naming the file.
    """
    wf = load_weights(path, kind=kind, voxel_size=voxel_size, shape=shape,
                      num_classes=num_classes)
    arch = wf.config.get("architecture", {})
    if not isinstance(arch, dict) or arch.get("name") != architecture:
        name = arch.get("name") if isinstance(arch, dict) else arch
        raise MsdmError(f"weights file {path} has architecture {name!r}, not {architecture!r}")
    try:
        net = build({**arch, **wf.config})
        net.load_state_dict(wf.state_dict)
    except (KeyError, TypeError, ValueError, RuntimeError) as e:
        reason = str(e).strip().splitlines()[0]
        raise MsdmError(f"weights file {path} does not fit its architecture ({reason})") from e
    return net, wf.config


def _read_card(weights_path: Path) -> dict:
    cpath = card_path(weights_path)
    return read_format_json(cpath, CARD_FORMAT, "card",
                            f"model card {cpath} of weights file {weights_path} does not exist",
                            label=f"model card {cpath}")
