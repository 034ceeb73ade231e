"""``PushModel``: the push-dynamics network v_a behind a numpy Belief interface.

``predict(belief, zeta) -> (Belief, change_p)`` runs ``PushNet`` (see ``push_net``) without
gradients in float32 on the CPU: the belief expected after the push ``zeta`` and, per voxel,
the probability that its occupancy changes. ``predict_batch`` scores K candidate pushes of one
belief in a single network pass (what the planner does with its sampled pushes). The object
is a plain Python member of a Drake system, never part of its state.

``change_blend`` forms the belief after a push from the one before and v_a's prediction
through the change probability, as the authors' pipeline does (``run_cnabu_pipeline.py``).

``PushParams`` is zeta as the rest of the package hands it over: planning builds it from its
push candidate (swept volume of the planned motion, fingertip start and end).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import torch

from msdm_drake.errors import MsdmError
from msdm_drake.learning.networks import BeliefTensors
from msdm_drake.learning.object_motion import MotionField
from msdm_drake.learning.push_net import PushNet, PushNetConfig, PushTensors
from msdm_drake.learning.weights import NetworkModel, load_network, network_config
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.grid import VoxelGrid

#: ``kind`` of a push model's weights file.
MODEL_KIND = "push"
#: Architecture name recorded in the weights config.
ARCHITECTURE = "unet2d-height-channels-push-prior-ordered-semantics"


def change_blend(pre: Belief, post: Belief, change_p: np.ndarray) -> Belief:
    """The belief after a push as the authors' pipeline forms it: every concentration of the
    pre-push belief ``pre`` and v_a's prediction ``post`` mixed by the probability that the
    voxel's occupancy changes, ``(1 - p) pre + p post``; a semantic column by the largest
    change probability of its voxels.

    Args:
        pre: the belief before the push.
        post: v_a's predicted belief after it, on the same grid.
        change_p: (X, Y, Z) probabilities in [0, 1] (v_a's change head).
    """
    p = np.asarray(change_p, np.float32)
    if p.shape != pre.alpha.shape or post.alpha.shape != pre.alpha.shape:
        raise MsdmError(f"change blend: belief {pre.alpha.shape}, prediction "
                        f"{post.alpha.shape} and change {p.shape} must have one shape")
    if p.size and not (np.all(np.isfinite(p)) and p.min() >= 0.0 and p.max() <= 1.0):
        raise MsdmError("change blend: change probabilities must lie within [0, 1]")
    column = p.max(axis=2, initial=0.0)[..., None]

    def mix(a: np.ndarray, b: np.ndarray, w: np.ndarray) -> np.ndarray:
        return ((1.0 - w) * a + w * b).astype(np.float32)

    return Belief(alpha=mix(pre.alpha, post.alpha, p), beta=mix(pre.beta, post.beta, p),
                  sem=mix(pre.sem, post.sem, column), voxel_size=pre.voxel_size)


@dataclass(frozen=True, eq=False)
class PushParams:
    """The parametrization zeta of one push, in the shelf frame S.

    Attributes:
        swept: (X, Y, Z) bool, True where the gripper / arm sweeps the voxel during the push.
        start_S: (3,) fingertip position at the start of the push, metres.
        end_S: (3,) fingertip position at the end of the push, metres.
        prior_motion: the planar prior's motion field of the push over the belief it is
            predicted on, when it was rolled out already (``planar_rollout.rollout_push``);
            ``None``: v_a rolls it out (only a planar-prior v_a uses it).
    """

    swept: np.ndarray
    start_S: np.ndarray
    end_S: np.ndarray
    prior_motion: MotionField | None = None


class PushModel(NetworkModel):
    """v_a(belief, zeta) -> (post-push belief, change probability) on one grid.

    Attributes:
        net: the torch module (train it directly; ``predict`` uses it as it is).
    """

    def __init__(self, net: PushNet):
        self.net = net

    @classmethod
    def create(cls, grid: VoxelGrid, *, base_channels: int = 16, levels: int = 3,
               prior: str = "corridor") -> PushModel:
        """A freshly initialised model (seed torch first for reproducible weights)."""
        return cls(PushNet(PushNetConfig(voxel_size=grid.voxel_size, shape=grid.shape,
                                         num_classes=NUM_CLASSES, base_channels=base_channels,
                                         levels=levels, prior=prior)))

    @property
    def voxel_size(self) -> float:
        """The grid's voxel edge, metres."""
        return self.net.config.voxel_size

    def weights_config(self) -> dict:
        return network_config(MODEL_KIND, self.voxel_size, self.net.config, True, ARCHITECTURE,
                              prior=self.net.config.prior)

    @classmethod
    def load(cls, path: str | os.PathLike, grid: VoxelGrid | None = None) -> PushModel:
        """Load verified weights; refuse (``MsdmError``) another grid or model kind.

        Args:
            path: the weights file (its model card lies beside it).
            grid: the grid the caller maps on; checked when given.
        """
        net, _ = load_network(
            path, kind=MODEL_KIND, architecture=ARCHITECTURE,
            build=lambda d: PushNet(PushNetConfig.from_dict(d)),
            voxel_size=None if grid is None else grid.voxel_size,
            shape=None if grid is None else grid.shape, num_classes=NUM_CLASSES)
        return cls(net)

    def predict(self, belief: Belief, zeta: PushParams) -> tuple[Belief, np.ndarray]:
        """The belief after the push ``zeta`` and the (X, Y, Z) float32 probability that each
        voxel's occupancy changes."""
        return self.predict_batch(belief, [zeta])[0]

    def predict_batch(self, belief: Belief,
                      zetas: Sequence[PushParams]) -> list[tuple[Belief, np.ndarray]]:
        """``predict`` for K candidate pushes of one belief in one network pass ([] if K = 0)."""
        beliefs, changes = self._run(belief, zetas, change=True)
        return list(zip(beliefs, changes))

    def predict_beliefs(self, belief: Belief, zetas: Sequence[PushParams]) -> list[Belief]:
        """The beliefs of ``predict_batch`` alone: the change head is not evaluated (what the
        planner needs, in less time)."""
        return self._run(belief, zetas, change=False)[0]

    def _run(self, belief: Belief, zetas: Sequence[PushParams],
             change: bool) -> tuple[list[Belief], list[np.ndarray]]:
        """The post-push beliefs of K pushes and, with ``change``, their change probabilities."""
        if not zetas:
            return [], []
        shape = self.net.config.shape
        if abs(belief.voxel_size - self.voxel_size) > 1e-9:
            raise MsdmError(f"belief voxel size {belief.voxel_size} m differs from the push "
                            f"model's {self.voxel_size} m")
        sem_shape = shape[:2] + (self.net.config.num_classes,)
        for name, a, want in (("belief alpha", belief.alpha, shape),
                              ("belief beta", belief.beta, shape),
                              ("belief sem", belief.sem, sem_shape)):
            if a.shape != want:
                raise MsdmError(f"{name}: shape {a.shape} does not fit the push model's grid "
                                f"{want}")
        for k, z in enumerate(zetas):
            if np.shape(z.swept) != shape:
                raise MsdmError(f"push {k}: swept shape {np.shape(z.swept)} does not fit the "
                                f"push model's grid {shape}")
            if z.prior_motion is not None and z.prior_motion.known.shape != shape[:2]:
                raise MsdmError(f"push {k}: prior motion field of shape "
                                f"{z.prior_motion.known.shape} does not fit the push model's "
                                f"grid {shape}")
            for name, p in (("start_S", z.start_S), ("end_S", z.end_S)):
                if np.shape(p) != (3,) or not np.all(np.isfinite(p)):
                    raise MsdmError(f"push {k}: {name} must be 3 finite metres, got {p}")

        k = len(zetas)

        def one(a: np.ndarray) -> torch.Tensor:
            t = torch.from_numpy(np.asarray(a, np.float32))
            return t.unsqueeze(0).expand(k, *t.shape)

        belief_t = BeliefTensors(one(belief.alpha), one(belief.beta), one(belief.sem))
        zeta_t = PushTensors(
            swept=torch.from_numpy(np.stack([np.asarray(z.swept, bool) for z in zetas])).float(),
            start=torch.from_numpy(np.stack([np.asarray(z.start_S, np.float32) for z in zetas])),
            end=torch.from_numpy(np.stack([np.asarray(z.end_S, np.float32) for z in zetas])),
            prior_motion=tuple(z.prior_motion for z in zetas),
        )
        with torch.no_grad():
            out = self.net(belief_t, zeta_t, change=change)
            change_p = (out.change_alpha / (out.change_alpha + out.change_beta) if change
                        else None)

        def array(t: torch.Tensor) -> np.ndarray:
            return np.ascontiguousarray(t.numpy(), dtype=np.float32)

        post = out.belief
        beliefs = [Belief(alpha=array(post.alpha[i]), beta=array(post.beta[i]),
                          sem=array(post.sem[i]), voxel_size=self.voxel_size) for i in range(k)]
        return beliefs, [array(change_p[i]) for i in range(k)] if change else []
