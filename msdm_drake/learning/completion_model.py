"""``CompletionModel``: the map-completion network v_o behind a numpy Belief interface.

``update(belief, evidence) -> Belief`` runs ``CompletionNet`` (see ``networks``) without
gradients in float32 on the CPU. The object is a plain Python member of a Drake system,
never part of its state; only the returned ``Belief`` (numpy) goes into state.

An evidential model may carry a post-hoc calibration (the weights config's ``calibration``;
each 1 when absent): ``semantic_evidence_scale`` s multiplies every update's semantic
evidence, ``sem <- 1 + s (sem - 1)``, and ``occupancy_evidence_scale`` s_o its occupancy
evidence, ``alpha <- 1 + s_o (alpha - 1)`` and ``beta`` alike, before the belief goes out (and
hence into the next update). The trained heads are under-confident (their evidence is held
down by the KL term on misleading evidence); ``experiments/fit_evidence_scales.py`` fits both
on the model's validation scenes.

The plain twin returns the same ``Belief`` type, its probabilities times fixed pseudo-counts
(``alpha + beta = networks.PLAIN_OCC_PSEUDO_COUNT = 2``, semantic total ``NUM_CLASSES``), so
its mean is the network's probability and its concentration says nothing: it is marked
``dogmatic`` (see ``belief.CONFIDENT_BELIEF``).
"""

from __future__ import annotations

import os
from collections.abc import Sequence

import numpy as np
import torch

from msdm_drake.errors import MsdmError
from msdm_drake.learning.networks import (
    BeliefTensors,
    CompletionNet,
    CompletionNetConfig,
    EvidenceTensors,
)
from msdm_drake.learning.weights import NetworkModel, load_network, network_config
from msdm_drake.mapping.belief import NUM_CLASSES, Belief, scaled_evidence
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.naive_update import Evidence

#: ``kind`` of a completion model's weights file.
MODEL_KIND = "completion"
#: Architecture name recorded in the weights config.
ARCHITECTURE = "unet2d-height-channels"


class CompletionModel(NetworkModel):
    """v_o(belief_{t-1}, evidence_t) -> belief_t on one grid.

    Attributes:
        net: the torch module (train it directly; ``update`` uses it as it is).
        voxel_size: the grid's voxel edge, metres.
        semantic_evidence_scale: s of the module docstring (1: none).
        occupancy_evidence_scale: s_o of the module docstring (1: none).
    """

    def __init__(self, net: CompletionNet, voxel_size: float,
                 semantic_evidence_scale: float = 1.0, occupancy_evidence_scale: float = 1.0):
        grid = VoxelGrid(voxel_size, net.config.shape[2] * voxel_size)
        if grid.shape != net.config.shape:
            raise MsdmError(f"network grid {net.config.shape} does not match voxel size "
                            f"{voxel_size} m (grid {grid.shape})")
        scales = {"semantic": float(semantic_evidence_scale),
                  "occupancy": float(occupancy_evidence_scale)}
        for name, scale in scales.items():
            if not (np.isfinite(scale) and scale > 0.0):
                raise MsdmError(f"{name}_evidence_scale must be a positive number, got {scale}")
            if scale != 1.0 and not net.config.evidential:
                raise MsdmError(f"a plain (non-evidential) completion model has no {name} "
                                f"evidence to scale")
        self.net = net
        self.voxel_size = float(voxel_size)
        self.semantic_evidence_scale = scales["semantic"]
        self.occupancy_evidence_scale = scales["occupancy"]

    @classmethod
    def create(cls, grid: VoxelGrid, *, evidential: bool = True, base_channels: int = 32,
               levels: int = 3, evidence_residual: str = "log") -> CompletionModel:
        """A freshly initialised model (seed torch first for reproducible weights)."""
        config = CompletionNetConfig(shape=grid.shape, num_classes=NUM_CLASSES,
                                     base_channels=base_channels, levels=levels,
                                     evidential=evidential, evidence_residual=evidence_residual)
        return cls(CompletionNet(config), grid.voxel_size)

    @property
    def evidential(self) -> bool:
        """True for Beta/Dirichlet outputs, False for the plain (probability) twin."""
        return self.net.config.evidential

    def weights_config(self) -> dict:
        cfg = self.net.config
        return {**network_config(MODEL_KIND, self.voxel_size, cfg, cfg.evidential, ARCHITECTURE,
                                 evidence_residual=cfg.evidence_residual),
                "calibration": {"semantic_evidence_scale": self.semantic_evidence_scale,
                                "occupancy_evidence_scale": self.occupancy_evidence_scale}}

    @classmethod
    def load(cls, path: str | os.PathLike, grid: VoxelGrid | None = None,
             evidential: bool | None = None) -> CompletionModel:
        """Load verified weights; refuse (``MsdmError``) another grid or model kind.

        Args:
            path: the weights file (its model card lies beside it).
            grid: the grid the caller maps on; checked when given.
            evidential: the model kind the caller wants (True evidential, False plain);
                checked when given.
        """
        net, cfg = load_network(
            path, kind=MODEL_KIND, architecture=ARCHITECTURE,
            build=lambda d: CompletionNet(CompletionNetConfig.from_dict(d)),
            voxel_size=None if grid is None else grid.voxel_size,
            shape=None if grid is None else grid.shape, num_classes=NUM_CLASSES)
        if evidential is not None and bool(cfg.get("evidential")) != evidential:
            want, got = ("evidential", "plain") if evidential else ("plain", "evidential")
            raise MsdmError(f"weights file {path} holds a {got} completion model, not {want}")
        calibration = cfg.get("calibration", {})
        scales = []
        for name in ("semantic_evidence_scale", "occupancy_evidence_scale"):
            scale = calibration.get(name, 1.0) if isinstance(calibration, dict) else None
            if not isinstance(scale, (int, float)) or isinstance(scale, bool):
                raise MsdmError(f"weights file {path}: calibration.{name} must be a number, "
                                f"got {scale!r}")
            scales.append(scale)
        try:
            return cls(net, float(cfg["voxel_size"]), *scales)
        except MsdmError as e:
            raise MsdmError(f"weights file {path}: {e}") from None

    def calibrated(self, out: BeliefTensors) -> BeliefTensors:
        """The network's concentrations with their evidence times the calibration's scales
        (module docstring); ``out`` itself when both are 1."""
        s, s_o = self.semantic_evidence_scale, self.occupancy_evidence_scale
        return BeliefTensors(
            out.alpha if s_o == 1.0 else scaled_evidence(out.alpha, s_o),
            out.beta if s_o == 1.0 else scaled_evidence(out.beta, s_o),
            out.sem if s == 1.0 else scaled_evidence(out.sem, s))

    def update(self, belief: Belief, evidence: Evidence) -> Belief:
        """The posterior belief after one observation's evidence (numpy float32 in and out)."""
        return self.update_batch([belief], [evidence])[0]

    def update_batch(self, beliefs: Sequence[Belief],
                     evidences: Sequence[Evidence]) -> list[Belief]:
        """``update`` for several (belief, evidence) pairs in one network pass."""
        if len(beliefs) != len(evidences) or not beliefs:
            raise MsdmError(f"update_batch needs as many beliefs as evidences (>= 1), got "
                            f"{len(beliefs)} and {len(evidences)}")
        shape = self.net.config.shape
        sem_shape = shape[:2] + (self.net.config.num_classes,)
        for b, e in zip(beliefs, evidences):
            if abs(b.voxel_size - self.voxel_size) > 1e-9:
                raise MsdmError(f"belief voxel size {b.voxel_size} m differs from the "
                                f"completion model's {self.voxel_size} m")
            for name, a, want in (
                ("belief alpha", b.alpha, shape), ("belief beta", b.beta, shape),
                ("belief sem", b.sem, sem_shape), ("evidence hits", e.hits, shape),
                ("evidence free", e.free, shape), ("evidence sem", e.sem, sem_shape),
            ):
                if a.shape != want:
                    raise MsdmError(f"{name}: shape {a.shape} does not fit the completion "
                                    f"model's grid {want}")

        def stack(arrays):
            return torch.from_numpy(np.stack([np.asarray(a, np.float32) for a in arrays]))

        belief_t = BeliefTensors(stack(b.alpha for b in beliefs), stack(b.beta for b in beliefs),
                                 stack(b.sem for b in beliefs))
        evidence_t = EvidenceTensors(stack(e.hits for e in evidences),
                                     stack(e.free for e in evidences),
                                     stack(e.sem for e in evidences))
        with torch.no_grad():
            out = self.calibrated(self.net(belief_t, evidence_t).belief)

        def array(t):
            return np.ascontiguousarray(t.numpy(), dtype=np.float32)

        return [Belief(alpha=array(out.alpha[i]), beta=array(out.beta[i]), sem=array(out.sem[i]),
                       voxel_size=self.voxel_size, dogmatic=not self.evidential)
                for i in range(len(beliefs))]
