"""The map-completion network v_o: a 2D U-Net over the top-down plane, height bins as channels.

Why 2D: the map is a shallow box (80 x 40 x 40 voxels at 1 cm) and objects stand on the board,
so treating the z bins as channels of a 2D U-Net over (x, y) (the authors' choice, after
Georgakis et al.) keeps every convolution 2D. On this 2-core CPU a 3D U-Net at 80 x 40 x 40 took
0.43 s per inference and 4.7 s per training step (NOTES.md); the 2D network runs in tens of ms.

Tensors (batch first, then the numpy ``[x, y, z]`` / ``[x, y]`` order of the grid):
  belief    alpha, beta  (B, X, Y, Z) Beta occupancy (> 0);  sem (B, X, Y, K) Dirichlet (> 0)
  evidence  hits, free   (B, X, Y, Z) counts (>= 0);         sem (B, X, Y, K) counts (>= 0)

The trunk ``UNet2d`` and the belief encoding ``encode_belief`` are shared with the push-dynamics
network v_a (``push_net``), which feeds them other input channels.

Input encoding, ``in_channels = 4 Z + 2 K + 1`` channels over (X, Y):
  p_occ = alpha / (alpha + beta) and log(alpha + beta) per z bin; semantic probabilities and
  log total semantic concentration; log1p(hits), log1p(free) per z bin; log1p(semantic counts).

Outputs (the posterior belief), residual over the naive update: the head's output ``r`` corrects
the naive posterior ``n`` (the previous belief plus the observation's evidence times
``mapping.naive_update.NaiveWeights()``), and the head starts at zero, so an untrained v_o is
exactly the naive occupancy-grid update and training learns only what completion adds
(occluded space, object shapes). This trains in minutes where the direct output needed hours
on this CPU. (The evidence seen by the inverse softplus is floored at 0.5, so an untouched
voxel's alpha or beta starts at 1.5 instead of 1: same mean, a trainable slope.)
  evidential  ``evidence_residual = "log"`` (the default): alpha = 1 + (n_alpha - 1) exp(r')
              per z bin, r' = 8 tanh(r / 8), evidence capped at 1e4, likewise beta and the
              semantic alphas: "evidence + 1" with an exponential evidence function (one of
              Sensoy et al.'s), the residual scaling the naive evidence. This is the
              evidential analogue of the plain twin's logit residual: r = 3.1 multiplies the
              evidence by 20, which takes a once-voted class from p = 0.52 to 0.95, where the
              softplus form needs r = 250.
              ``"softplus"`` (weights trained before): alpha = 1 + softplus(softplus^-1(
              n_alpha - 1) + r), additive on the evidence, shared with v_a (``push_net``).
  plain twin  occupancy logits logit(n_p) + r and class logits log(n_sem_p) + r; as a belief,
              the probabilities times a fixed
              pseudo-count: alpha = 2 p, beta = 2 (1 - p) (the total of the uniform prior
              Beta(1, 1)) and sem = K p (the total of the uniform prior Dir(1)). The belief's
              mean is the network's probability and its concentration carries no information.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import NamedTuple

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from msdm_drake.mapping.belief import NUM_CLASSES
from msdm_drake.mapping.naive_update import NaiveWeights

#: Total Beta concentration alpha + beta of a plain-twin occupancy belief.
PLAIN_OCC_PSEUDO_COUNT = 2.0
#: Smallest probability a plain-twin belief holds, so every concentration stays above
#: ``belief.MIN_CONCENTRATION`` (1e-3): alpha, beta >= 2e-3 and sem >= 0.015.
_PLAIN_MIN_PROB = 1e-3
#: Smallest evidence the residual head's inverse softplus sees. Not tiny: softplus' slope at
#: softplus^-1(e) is about e for small e, so evidence the naive update never gave (an occluded
#: voxel's alpha - 1 = 0) could not be raised by training; at 0.5 the slope is 0.39.
_MIN_EVIDENCE = 0.5
#: Bound of the ``"log"`` residual's log-evidence correction, ``R tanh(r / R)`` (exp(8) = 3000
#: times the base evidence at most).
_MAX_LOG_RESIDUAL = 8.0
#: Cap of the ``"log"`` residual's evidence per concentration. The correction multiplies what
#: the previous step left, so over a sequence it compounds; uncapped, a first training run
#: overflowed float32 within one epoch.
_MAX_EVIDENCE = 1e4
#: The evidential residual forms of ``CompletionNetConfig.evidence_residual``.
EVIDENCE_RESIDUALS = ("log", "softplus")


class BeliefTensors(NamedTuple):
    """A batch of beliefs: ``alpha``, ``beta`` (B, X, Y, Z); ``sem`` (B, X, Y, K); all > 0."""

    alpha: Tensor
    beta: Tensor
    sem: Tensor


class EvidenceTensors(NamedTuple):
    """A batch of observation evidence: ``hits``, ``free`` (B, X, Y, Z); ``sem`` (B, X, Y, K)."""

    hits: Tensor
    free: Tensor
    sem: Tensor


class NetOutput(NamedTuple):
    """The posterior belief and, for the plain twin only, the logits it came from.

    ``occ_logits`` (B, X, Y, Z) and ``sem_logits`` (B, X, Y, K) are ``None`` when evidential.
    """

    belief: BeliefTensors
    occ_logits: Tensor | None
    sem_logits: Tensor | None


class NetConfigDict:
    """``to_dict`` of a network config dataclass with a ``shape`` tuple: plain JSON values, as
    a weights file's config stores them."""

    def to_dict(self) -> dict:
        d = asdict(self)
        d["shape"] = list(self.shape)
        return d


@dataclass(frozen=True)
class CompletionNetConfig(NetConfigDict):
    """Architecture of v_o; channel counts follow from the grid.

    Attributes:
        shape: grid voxels (X, Y, Z), e.g. (80, 40, 40) at 1 cm, (160, 80, 80) at 5 mm.
        num_classes: semantic labels K, background included.
        base_channels: feature channels at full resolution; doubled at each level.
        levels: number of 2x downsamplings (X and Y are padded to a multiple of 2**levels).
        evidential: True for Beta/Dirichlet outputs, False for the plain twin (logits).
        evidence_residual: how the evidential head corrects the naive evidence, ``"log"``
            (multiplicative) or ``"softplus"`` (additive); see the module docstring. Unused
            by the plain twin.
    """

    shape: tuple[int, int, int]
    num_classes: int = NUM_CLASSES
    base_channels: int = 32
    levels: int = 3
    evidential: bool = True
    evidence_residual: str = "log"

    def __post_init__(self):
        if self.evidence_residual not in EVIDENCE_RESIDUALS:
            raise ValueError(f"evidence_residual {self.evidence_residual!r} is not one of "
                             f"{EVIDENCE_RESIDUALS}")

    @property
    def in_channels(self) -> int:
        return 4 * self.shape[2] + 2 * self.num_classes + 1

    @property
    def out_channels(self) -> int:
        return (2 if self.evidential else 1) * self.shape[2] + self.num_classes

    @staticmethod
    def from_dict(d: dict) -> CompletionNetConfig:
        return CompletionNetConfig(
            shape=tuple(int(n) for n in d["shape"]),
            num_classes=int(d["num_classes"]),
            base_channels=int(d["base_channels"]),
            levels=int(d["levels"]),
            evidential=bool(d["evidential"]),
            # Weights written before the option existed used the additive form.
            evidence_residual=str(d.get("evidence_residual", "softplus")),
        )


def prior_belief(batch: int, shape: tuple[int, int, int], num_classes: int = NUM_CLASSES,
                 device: torch.device | str = "cpu") -> BeliefTensors:
    """The uninformed prior: alpha = beta = 1 per voxel, sem = 1 per class and column."""
    x, y, z = shape
    return BeliefTensors(
        alpha=torch.ones(batch, x, y, z, device=device),
        beta=torch.ones(batch, x, y, z, device=device),
        sem=torch.ones(batch, x, y, num_classes, device=device),
    )


def encode_belief(belief: BeliefTensors) -> Tensor:
    """The belief part of the input, (B, 2 Z + K + 1, X, Y): p_occ and log(alpha + beta) per
    z bin, semantic probabilities and log total semantic concentration."""
    occ_total = belief.alpha + belief.beta
    sem_total = belief.sem.sum(dim=-1, keepdim=True)
    channels_last = torch.cat(
        (belief.alpha / occ_total, torch.log(occ_total), belief.sem / sem_total,
         torch.log(sem_total)),
        dim=-1,
    )
    return channels_last.permute(0, 3, 1, 2)


def encode_inputs(belief: BeliefTensors, evidence: EvidenceTensors) -> Tensor:
    """The network input (B, 4 Z + 2 K + 1, X, Y) described in the module docstring."""
    evidence_last = torch.cat(
        (torch.log1p(evidence.hits), torch.log1p(evidence.free), torch.log1p(evidence.sem)),
        dim=-1,
    )
    return torch.cat((encode_belief(belief), evidence_last.permute(0, 3, 1, 2)), dim=1)


def _block(c_in: int, c_out: int) -> nn.Sequential:
    """Two 3x3 convolutions, each followed by GroupNorm and ReLU."""
    groups = min(8, c_out)
    return nn.Sequential(
        nn.Conv2d(c_in, c_out, 3, padding=1, bias=False),
        nn.GroupNorm(groups, c_out),
        nn.ReLU(inplace=True),
        nn.Conv2d(c_out, c_out, 3, padding=1, bias=False),
        nn.GroupNorm(groups, c_out),
        nn.ReLU(inplace=True),
    )


class UNet2d(nn.Module):
    """The 2D U-Net trunk shared by v_o and v_a: (B, C_in, X, Y) -> (B, X, Y, C_out).

    ``levels`` 2x max-pool downsamplings, ``base_channels * 2**level`` features per level,
    transposed-convolution upsampling and skip connections. X and Y are zero-padded to a
    multiple of ``2**levels`` and cropped back. The 1x1 output head sees the decoder features
    and the input itself (a long skip), so per-z-bin inputs reach the output without passing
    through ``base_channels`` features. GroupNorm (not BatchNorm) keeps a single-map inference
    identical to training.
    """

    def __init__(self, in_channels: int, out_channels: int, base_channels: int, levels: int):
        super().__init__()
        self.levels = levels
        widths = [base_channels * 2**level for level in range(levels + 1)]
        self.encoders = nn.ModuleList(
            [_block(in_channels, widths[0])]
            + [_block(widths[i - 1], widths[i]) for i in range(1, len(widths))]
        )
        self.upsamplers = nn.ModuleList(
            [nn.ConvTranspose2d(widths[i], widths[i - 1], 2, stride=2)
             for i in range(len(widths) - 1, 0, -1)]
        )
        self.decoders = nn.ModuleList(
            [_block(2 * widths[i - 1], widths[i - 1]) for i in range(len(widths) - 1, 0, -1)]
        )
        self.head = nn.Conv2d(widths[0] + in_channels, out_channels, 1)

    def trunk(self, x_in: Tensor, channels: int | None = None) -> Tensor:
        """Head output, channels last (B, X, Y, C_out), of the input (B, C_in, X, Y); with
        ``channels``, only the head's first ``channels`` outputs (B, X, Y, channels)."""
        nx, ny = x_in.shape[-2:]
        multiple = 2**self.levels
        pad_x, pad_y = -nx % multiple, -ny % multiple
        x = F.pad(x_in, (0, pad_y, 0, pad_x))
        skips = []
        for level, encoder in enumerate(self.encoders):
            if level > 0:
                x = F.max_pool2d(x, 2)
            x = encoder(x)
            skips.append(x)
        for upsample, decoder, skip in zip(self.upsamplers, self.decoders, reversed(skips[:-1])):
            x = decoder(torch.cat((upsample(x), skip), dim=1))
        features = torch.cat((x[..., :nx, :ny], x_in), dim=1)
        head = F.conv2d(features, self.head.weight[:channels], self.head.bias[:channels])
        return head.permute(0, 2, 3, 1)


def _inverse_softplus(x: Tensor) -> Tensor:
    """softplus^-1(x) for x > 0, stable for large x."""
    return x + torch.log(-torch.expm1(-x))


def residual_concentration(base: Tensor, out: Tensor) -> Tensor:
    """``1 + softplus(softplus^-1(max(base - 1, floor)) + out)``: concentrations >= 1 that equal
    ``base`` (where ``base - 1`` is above the floor) when ``out`` is zero."""
    return F.softplus(_inverse_softplus((base - 1.0).clamp_min(_MIN_EVIDENCE)) + out) + 1.0


def log_residual_concentration(base: Tensor, out: Tensor) -> Tensor:
    """``1 + min(max(base - 1, floor) exp(8 tanh(out / 8)), 1e4)``: concentrations in
    [1, 1 + 1e4] that equal ``base`` (where ``base - 1`` is above the floor and below the cap)
    when ``out`` is zero."""
    gain = torch.exp(_MAX_LOG_RESIDUAL * torch.tanh(out / _MAX_LOG_RESIDUAL))
    return ((base - 1.0).clamp_min(_MIN_EVIDENCE) * gain).clamp_max(_MAX_EVIDENCE) + 1.0


def naive_posterior(belief: BeliefTensors, evidence: EvidenceTensors,
                    weights: NaiveWeights = NaiveWeights()) -> BeliefTensors:
    """The naive update (``naive_update.apply_evidence``) on tensors: the residual's base."""
    return BeliefTensors(alpha=belief.alpha + weights.hit * evidence.hits,
                         beta=belief.beta + weights.free * evidence.free,
                         sem=belief.sem + weights.semantic * evidence.sem)


class CompletionNet(UNet2d):
    """v_o(belief_{t-1}, evidence_t) -> belief_t, a 2D U-Net with height bins as channels,
    residual over the naive update (module docstring)."""

    def __init__(self, config: CompletionNetConfig):
        super().__init__(config.in_channels, config.out_channels, config.base_channels,
                         config.levels)
        self.config = config
        nn.init.zeros_(self.head.weight)
        nn.init.zeros_(self.head.bias)

    def forward(self, belief: BeliefTensors, evidence: EvidenceTensors) -> NetOutput:
        x_in = encode_inputs(belief, evidence)
        grid = tuple(x_in.shape[-2:]) + (belief.alpha.shape[-1],)
        if grid != self.config.shape:
            raise ValueError(f"grid {grid} != network {self.config.shape}")
        return self._to_belief(self.trunk(x_in), naive_posterior(belief, evidence))

    def _to_belief(self, out: Tensor, naive: BeliefTensors) -> NetOutput:
        """Split the (B, X, Y, out_channels) head output into a belief (and logits)."""
        nz, k = self.config.shape[2], self.config.num_classes
        if self.config.evidential:
            residual = (log_residual_concentration if self.config.evidence_residual == "log"
                        else residual_concentration)
            ev = residual(torch.cat((naive.alpha, naive.beta, naive.sem), dim=-1), out)
            belief = BeliefTensors(alpha=ev[..., :nz], beta=ev[..., nz:2 * nz],
                                   sem=ev[..., 2 * nz:])
            return NetOutput(belief, None, None)
        p_naive = naive.alpha / (naive.alpha + naive.beta)
        occ_logits = torch.logit(p_naive, eps=_PLAIN_MIN_PROB) + out[..., :nz]
        sem_logits = torch.log(naive.sem / naive.sem.sum(dim=-1, keepdim=True)) + out[..., nz:]
        p_occ = torch.sigmoid(occ_logits).clamp(_PLAIN_MIN_PROB, 1.0 - _PLAIN_MIN_PROB)
        p_sem = torch.softmax(sem_logits, dim=-1).clamp_min(_PLAIN_MIN_PROB)
        belief = BeliefTensors(
            alpha=PLAIN_OCC_PSEUDO_COUNT * p_occ,
            beta=PLAIN_OCC_PSEUDO_COUNT * (1.0 - p_occ),
            sem=k * p_sem,
        )
        return NetOutput(belief, occ_logits, sem_logits)
