"""The push-dynamics network v_a (paper Sec. II-E): belief before a push + zeta -> belief after.

Like v_o (``networks``), a 2D U-Net over the top-down plane (x, y) with height bins as channels,
the same trunk (``networks.UNet2d``). Tensors are batch first, then the grid's ``[x, y, z]``
order; points and lengths are metres in the shelf frame S.

Input, ``in_channels = 3 Z + K + 7`` channels over (X, Y):
  belief  ``networks.encode_belief``: p_occ and log(alpha + beta) per z bin, semantic
          probabilities, log total semantic concentration (2 Z + K + 1).
  zeta    (Z + 6), see ``encode_push``:
          swept       per z bin, 1 where the gripper / arm sweeps the voxel (Z);
          start, end  Gaussian blobs exp(-d^2 / (2 sigma^2)) of the in-plane distance d from
                      each cell centre to the fingertip's start / end point (2);
          direction   the unit push direction (u_x, u_y) in the plane times the Gaussian of the
                      cell's distance to the segment start -> end, a direction field along the
                      push path (2);
          heights     the fingertip's start and end heights z / 0.4 m, constant planes (2).
          sigma = ``ZETA_SIGMA`` = 2 cm at every voxel size.

Output, ``out_channels = 4 Z + 2``, evidential (concentrations >= 1):
  the post-push belief  alpha, beta per z bin, residual (``networks.residual_concentration``)
                        over a push prior (``PushNetConfig.prior``): ``corridor``, the pre-push
                        belief with the push corridor's content shoved along by the push
                        length and the swept voxels made free (``push_prior.push_prior``), or
                        ``planar``, the belief's objects moved as a planar rigid-body rollout
                        of the push moves them, the swept voxels and the columns they left
                        made free (``push_prior.planar_push_prior``). The head starts at zero,
                        so an untrained v_a predicts its prior and training learns what it
                        misses. (A
                        residual over the pre-push belief itself, "nothing moved", learnt next
                        to nothing from 179 pushes: val IoU 0.519 against its base's 0.516, and
                        left every push worth no more than the best view now.)
  the semantic Dirichlet per column, from two channels over the prior's (``ordered_semantics``):
                        one residual shared by all K classes and one more for background. A
                        push moves objects, it does not change what they are: the object
                        classes keep the prior's order in every column, and v_a decides only
                        how sure the column is and whether it became (or stays) background. A
                        free residual per class (K channels) learnt from 640 pushes changed
                        the argmax of 350 of the 3200 columns, predicted 8.6 classes per push
                        where the truth holds 5.8, and scored post-push semantic mIoU 0.33
                        against the prior's 0.50. And
  the change Beta       change_alpha, change_beta = softplus(.) + 1 per z bin over "the
                        voxel's occupancy flips".

Size: the planner scores K = 10 candidate pushes per decision in one batch. With the default
``base_channels = 16``, ``levels = 3`` (0.53 M parameters at 1 cm) that batch took 0.15 s at
1 cm on one thread of this 2-core CPU (``base_channels = 32``: 2.0 M parameters, 0.20 s).
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import NamedTuple

import torch
import torch.nn.functional as F
from torch import Tensor

from msdm_drake.learning.networks import (
    BeliefTensors,
    NetConfigDict,
    UNet2d,
    encode_belief,
    residual_concentration,
)
from msdm_drake.learning.push_prior import planar_push_prior, push_prior
from msdm_drake.mapping.belief import NUM_CLASSES
from msdm_drake.mapping.grid import VoxelGrid

#: Width (standard deviation) of the start / end blobs and of the push-path field, metres.
ZETA_SIGMA = 0.02
#: Number of zeta channels besides the per-z-bin swept mask.
_ZETA_PLANES = 6
#: The priors a push net can start from (``PushNetConfig.prior``), each with what a model
#: card says of it.
PRIORS = {
    "corridor": "geometric push prior: corridor shoved by the push length past contact, swept "
                "voxels free (push_prior.push_prior)",
    "planar": "planar prior: the belief's objects moved by a planar rigid-body rollout of the "
              "push, swept voxels and vacated columns free (push_prior.planar_push_prior)",
}
#: Output channels of the semantic head: the residual shared by all classes, background's own.
_SEMANTIC_CHANNELS = 2


class PushTensors(NamedTuple):
    """A batch of push parametrizations zeta.

    ``swept`` (B, X, Y, Z) 0/1 float; ``start``, ``end`` (B, 3) fingertip points, m, in S;
    ``prior_motion`` (B,) the planar prior's motion field of each push where it was rolled out
    already (``push_prior.planar_push_prior``'s ``fields``; ``None``: the prior rolls it out).
    """

    swept: Tensor
    start: Tensor
    end: Tensor
    prior_motion: tuple | None = None


class PushNetOutput(NamedTuple):
    """The post-push belief, the change Beta ``change_alpha``, ``change_beta`` (B, X, Y, Z;
    None when the change head was not asked for) and the prior post-push belief the residual
    was made over (``PushNet.prior``'s)."""

    belief: BeliefTensors
    change_alpha: Tensor | None
    change_beta: Tensor | None
    prior: BeliefTensors


@dataclass(frozen=True)
class PushNetConfig(NetConfigDict):
    """Architecture of v_a; channel counts follow from the grid.

    Attributes:
        voxel_size: the grid's voxel edge, metres (places zeta's points on the grid).
        shape: grid voxels (X, Y, Z); must be the shape of ``voxel_size``'s grid.
        num_classes: semantic labels K, background included.
        base_channels: feature channels at full resolution; doubled at each level.
        levels: number of 2x downsamplings.
        prior: the residual's base: ``"corridor"`` (``push_prior.push_prior``) or
            ``"planar"`` (``push_prior.planar_push_prior``, a planar rollout of the push).
    """

    voxel_size: float
    shape: tuple[int, int, int]
    num_classes: int = NUM_CLASSES
    base_channels: int = 16
    levels: int = 3
    prior: str = "corridor"

    def __post_init__(self):
        if self.prior not in PRIORS:
            raise ValueError(f"push net: prior must be one of {', '.join(PRIORS)}, got "
                             f"{self.prior!r}")

    @property
    def in_channels(self) -> int:
        return 3 * self.shape[2] + self.num_classes + 1 + _ZETA_PLANES

    @property
    def out_channels(self) -> int:
        return 4 * self.shape[2] + _SEMANTIC_CHANNELS

    @staticmethod
    def from_dict(d: dict) -> PushNetConfig:
        return PushNetConfig(
            voxel_size=float(d["voxel_size"]),
            shape=tuple(int(n) for n in d["shape"]),
            num_classes=int(d["num_classes"]),
            base_channels=int(d["base_channels"]),
            levels=int(d["levels"]),
            prior=str(d.get("prior", "corridor")),  # weights from before the planar prior
        )


def encode_push(zeta: PushTensors, xs: Tensor, ys: Tensor, height: float) -> Tensor:
    """The zeta channels (B, Z + 6, X, Y) described in the module docstring.

    Args:
        zeta: the pushes.
        xs, ys: (X,), (Y,) voxel-centre coordinates in S, metres.
        height: the workspace height, metres (normalises the fingertip heights).
    """
    px, py = xs[None, :, None], ys[None, None, :]          # (1, X, 1), (1, 1, Y)
    sx, sy = zeta.start[:, 0, None, None], zeta.start[:, 1, None, None]
    ex, ey = zeta.end[:, 0, None, None], zeta.end[:, 1, None, None]
    two_var = 2.0 * ZETA_SIGMA**2
    start_blob = torch.exp(-((px - sx) ** 2 + (py - sy) ** 2) / two_var)
    end_blob = torch.exp(-((px - ex) ** 2 + (py - ey) ** 2) / two_var)
    dx, dy = ex - sx, ey - sy
    length_sq = dx**2 + dy**2
    # Closest point of the segment to each cell: parameter t in [0, 1] along start -> end.
    t = (((px - sx) * dx + (py - sy) * dy) / length_sq.clamp_min(1e-12)).clamp(0.0, 1.0)
    path = torch.exp(-((px - sx - t * dx) ** 2 + (py - sy - t * dy) ** 2) / two_var)
    length = length_sq.sqrt().clamp_min(1e-9)
    shape = start_blob.shape
    planes = torch.stack(
        (start_blob, end_blob, path * dx / length, path * dy / length,
         (zeta.start[:, 2, None, None] / height).expand(shape),
         (zeta.end[:, 2, None, None] / height).expand(shape)),
        dim=1,
    )
    return torch.cat((zeta.swept.permute(0, 3, 1, 2), planes), dim=1)


def ordered_semantics(prior_sem: Tensor, shared: Tensor, background: Tensor) -> Tensor:
    """The post-push Dirichlet (B, X, Y, K) over the prior's ``prior_sem`` (class 0 background).

    Every class gets the residual ``shared`` (B, X, Y) and background ``background`` (B, X, Y)
    on top (``networks.residual_concentration``): the object classes keep their order in each
    column, background may overtake them or fall behind. Both zero give ``prior_sem`` back
    (where its evidence is above the residual's floor).
    """
    residual = shared[..., None].expand_as(prior_sem).clone()
    residual[..., 0] += background
    return residual_concentration(prior_sem, residual)


class PushNet(UNet2d):
    """v_a(belief, zeta) -> (post-push belief, change Beta); see the module docstring."""

    def __init__(self, config: PushNetConfig):
        super().__init__(config.in_channels, config.out_channels, config.base_channels,
                         config.levels)
        grid = VoxelGrid(config.voxel_size, config.shape[2] * config.voxel_size)
        if grid.shape != tuple(config.shape):
            raise ValueError(f"push net shape {config.shape} is not the grid of voxel size "
                             f"{config.voxel_size} m ({grid.shape})")
        self.config = config
        self.grid = grid
        xs, ys, zs = grid.axis_centres()
        self.register_buffer("xs", torch.as_tensor(xs, dtype=torch.float32), persistent=False)
        self.register_buffer("ys", torch.as_tensor(ys, dtype=torch.float32), persistent=False)
        self.register_buffer("zs", torch.as_tensor(zs, dtype=torch.float32), persistent=False)
        self.height = float(config.shape[2] * config.voxel_size)
        torch.nn.init.zeros_(self.head.weight)
        torch.nn.init.zeros_(self.head.bias)

    def prior(self, belief: BeliefTensors, zeta: PushTensors) -> BeliefTensors:
        """The prior post-push belief of ``config.prior``, the residual's base."""
        if self.config.prior == "planar":
            return BeliefTensors(*planar_push_prior(belief.alpha, belief.beta, belief.sem,
                                                    zeta.swept, zeta.start, zeta.end, self.grid,
                                                    zeta.prior_motion))
        return BeliefTensors(*push_prior(belief.alpha, belief.beta, belief.sem, zeta.swept,
                                         zeta.start, zeta.end, self.xs, self.ys, self.zs))

    def forward(self, belief: BeliefTensors, zeta: PushTensors,
                change: bool = True) -> PushNetOutput:
        """Belief tensors (B, X, Y, Z) / (B, X, Y, K) and B pushes -> the outputs, batch B.

        ``change=False`` leaves the change head out (its Betas are None): the planner needs
        only the post-push belief, and the change head is nearly half of the output layer.
        """
        grid = tuple(belief.alpha.shape[1:])
        if grid != self.config.shape or tuple(zeta.swept.shape[1:]) != self.config.shape:
            raise ValueError(f"grid {grid} / swept {tuple(zeta.swept.shape[1:])} != network "
                             f"{self.config.shape}")
        x_in = torch.cat((encode_belief(belief),
                          encode_push(zeta, self.xs, self.ys, self.height)), dim=1)
        nz = self.config.shape[2]
        channels = None if change else 2 * nz + _SEMANTIC_CHANNELS
        if self.config.prior == "planar":
            # The planar prior is mostly Python (pymunk): it runs in a second thread while
            # the trunk's kernels, which release the GIL, run in this one. The corridor prior
            # is torch kernels like the trunk: with two torch threads on this 2-core CPU it
            # runs faster after the trunk (K = 10: 0.12 s against 0.15 s in a thread).
            with ThreadPoolExecutor(max_workers=1) as pool:
                base_job = pool.submit(self.prior, belief, zeta)
                out = self.trunk(x_in, channels)
                base = base_job.result()
        else:
            out, base = self.trunk(x_in, channels), self.prior(belief, zeta)
        occ = residual_concentration(torch.cat((base.alpha, base.beta), dim=-1), out[..., :2 * nz])
        sem = ordered_semantics(base.sem, out[..., 2 * nz], out[..., 2 * nz + 1])
        post = BeliefTensors(alpha=occ[..., :nz], beta=occ[..., nz:], sem=sem)
        if not change:
            return PushNetOutput(post, None, None, base)
        flips = F.softplus(out[..., 2 * nz + _SEMANTIC_CHANNELS:]) + 1.0
        return PushNetOutput(post, flips[..., :nz], flips[..., nz:], base)
