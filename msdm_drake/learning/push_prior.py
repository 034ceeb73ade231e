"""The geometric push prior: the belief v_a's residual starts from (paper Sec. II-E).

"Nothing moved" (the pre-push belief) is the baseline v_a has to beat, but as the residual's
base it says a push is worth nothing: every view scores on the predicted belief what it scores
now. This prior encodes what a push does to a packed shelf, and v_a learns the rest:

* **The corridor is shoved along.** Whatever stands in front of the fingers is carried along the
  push from the moment they touch it: the contact is the first column on the push line whose
  p(occupied) reaches 0.5 somewhere between the fingertip and ``CONTACT_BAND`` above it, and the
  corridor's content moves by the push length left after it, ``shift = L - gap`` (nothing moves
  when the line meets nothing). In the corridor, the columns whose centre lies within
  ``CORRIDOR_HALF_WIDTH`` of the push line and between the start point and ``REACH`` beyond the
  end point (all heights: a pushed object moves as a whole), each column takes the occupancy and
  semantic belief of the column ``shift`` behind it (nearest column centre; sources outside the
  grid are clamped to its edge): what stood ahead of the contact lands ``shift`` further on, and
  the corridor's start takes the free space the gripper came through.
* **Swept voxels are free.** The gripper occupied every voxel of the swept volume during the
  push: each swept voxel gets the free evidence of one clean observation (``SWEPT_FREE``,
  the naive update's free weight) and keeps ``KEEP`` of its occupied evidence.

Outside the corridor and the swept volume the prior is the pre-push belief.

The **planar prior** (``planar_push_prior``) moves the belief's objects as a planar rigid-body
rollout of the push moves them (``planar_rollout``), frees the swept voxels as above and the
columns the objects left with all their evidence (``free_vacated``). On the 400 validation
pushes of ``data/pushes_v2`` with the shipped v_o's beliefs its post-push occupancy IoU is
0.674 against the corridor's 0.654 and nothing moved's 0.634 (the archived
``experiments/push_ceiling.py``, git tag ``archive/research-log``).
Points and lengths
are metres in the shelf frame S; tensors are batch first in the grid's ``[x, y, z]`` order.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch
from torch import Tensor

from msdm_drake.learning.object_motion import MotionField
from msdm_drake.learning.planar_rollout import belief_objects, rollout_push
from msdm_drake.mapping.grid import VoxelGrid

#: Free evidence added to a swept voxel (one clean free observation, ``NaiveWeights.free``).
SWEPT_FREE = 4.0
#: Share of the occupied evidence (alpha above 1) a swept voxel keeps.
KEEP = 0.2
#: Half width of the push corridor, m: about half the footprint of a catalogue object.
CORRIDOR_HALF_WIDTH = 0.05
#: Height of the fingers above the fingertip, m: the columns' band that the push touches
#: (``robot.FINGER_LENGTH``).
CONTACT_BAND = 0.045
#: Depth of what the fingertip carries ahead of it, m: the corridor's content from the start
#: point to this far beyond it is shoved by the push length.
REACH = 0.10


def contact_gap(p_column: Tensor, start: Tensor, end: Tensor, xs: Tensor, ys: Tensor) -> Tensor:
    """(B,) distance, m, from the push start to the first column on the push line whose
    ``p_column`` reaches 0.5 (the push length where none does).

    Args:
        p_column: (B, X, Y) the highest p(occupied) of each column over the push band.
        start, end: (B, 3) fingertip points, m, in S; xs, ys: voxel centres, m, in S.
    """
    nx, ny = xs.numel(), ys.numel()
    step = float(xs[1] - xs[0])
    delta = end[:, :2] - start[:, :2]
    length = torch.linalg.norm(delta, dim=1)
    t = torch.arange(0.0, float(length.max()) + step, step / 2, device=xs.device)   # (T,)
    points = (start[:, None, :2]                                                      # (B, T, 2)
              + t[None, :, None] * delta[:, None] / length.clamp_min(1e-9)[:, None, None])
    i = torch.round((points[..., 0] - xs[0]) / step).clamp(0, nx - 1).long()
    j = torch.round((points[..., 1] - ys[0]) / step).clamp(0, ny - 1).long()
    hit = (p_column.flatten(1).gather(1, i * ny + j) >= 0.5) & (t[None] <= length[:, None])
    first = torch.where(hit.any(1), t[hit.int().argmax(1)], length)
    return torch.minimum(first, length)


def corridor_motion(start: Tensor, end: Tensor, shift: Tensor, xs: Tensor,
                    ys: Tensor) -> Tensor:
    """The corridor's backward motion field: where every column's post-push content comes from.

    Args:
        start, end: (B, 3) fingertip points at the push start / end, m, in S.
        shift: (B,) how far the corridor's content moves along the push, m.
        xs, ys: (X,), (Y,) voxel-centre coordinates, m, in S (uniform spacing).

    Returns:
        (B, X, Y, 2) displacement d, m, in S: the column at c takes the pre-push content at
        c - d (``warp_belief``); ``shift`` along the push in the corridor, 0 outside it.
    """
    px, py = xs[None, :, None], ys[None, None, :]
    sx, sy = start[:, 0, None, None], start[:, 1, None, None]
    dx, dy = end[:, 0, None, None] - sx, end[:, 1, None, None] - sy
    length = torch.sqrt(dx**2 + dy**2).clamp_min(1e-9)
    ux, uy = dx / length, dy / length
    along = (px - sx) * ux + (py - sy) * uy
    lateral = torch.abs((px - sx) * uy - (py - sy) * ux)
    inside = (along >= 0.0) & (along <= length + REACH) & (lateral <= CORRIDOR_HALF_WIDTH)
    d = torch.where(inside, shift[:, None, None], 0.0)
    return torch.stack((d * ux, d * uy), dim=-1)


def _source_columns(motion: Tensor, xs: Tensor, ys: Tensor) -> Tensor:
    """(B, X, Y) flat index ``i * Y + j`` of the column nearest to c - d (clamped to the grid)."""
    nx, ny = xs.numel(), ys.numel()
    px, py = xs[None, :, None], ys[None, None, :]
    i = torch.round((px - motion[..., 0] - xs[0]) / (xs[1] - xs[0])).clamp(0, nx - 1).long()
    j = torch.round((py - motion[..., 1] - ys[0]) / (ys[1] - ys[0])).clamp(0, ny - 1).long()
    return i * ny + j


def _gather_columns(values: Tensor, source: Tensor) -> Tensor:
    """``values[b, source[b, x, y] // Y, source[b, x, y] % Y, :]`` for (B, X, Y, C) values."""
    b, nx, ny, c = values.shape
    index = source.reshape(b, nx * ny, 1).expand(b, nx * ny, c)
    return values.reshape(b, nx * ny, c).gather(1, index).view(b, nx, ny, c)


def prior_motion(alpha: Tensor, beta: Tensor, start: Tensor, end: Tensor, xs: Tensor,
                 ys: Tensor, zs: Tensor) -> Tensor:
    """(B, X, Y, 2) the prior's motion field: the corridor shoved by ``L - gap`` (module
    docstring); arguments as ``push_prior``'s."""
    tip = start[:, 2, None]                                   # (B, 1)
    half = 0.5 * float(zs[1] - zs[0])
    band = (zs[None] >= tip - half) & (zs[None] <= tip + CONTACT_BAND)   # (B, Z) finger heights
    p_column = torch.where(band[:, None, None], alpha / (alpha + beta), 0.0).amax(-1)
    shift = (torch.linalg.norm(end[:, :2] - start[:, :2], dim=1)
             - contact_gap(p_column, start, end, xs, ys))
    return corridor_motion(start, end, shift, xs, ys)


def warp_belief(alpha: Tensor, beta: Tensor, sem: Tensor, swept: Tensor, motion: Tensor,
                xs: Tensor, ys: Tensor) -> tuple[Tensor, Tensor, Tensor]:
    """The belief with every column's content taken from c - d (nearest column centre), then
    the swept voxels made free (module docstring).

    Args:
        alpha, beta: (B, X, Y, Z) pre-push Beta concentrations; sem: (B, X, Y, K).
        swept: (B, X, Y, Z) 0/1 swept voxels.
        motion: (B, X, Y, 2) the backward displacement d, m, in S.
        xs, ys: (X,), (Y,) voxel-centre coordinates, m, in S.
    """
    source = _source_columns(motion, xs, ys)
    alpha, beta, sem = (_gather_columns(t, source) for t in (alpha, beta, sem))
    swept_mask = swept > 0.5
    alpha = torch.where(swept_mask, 1.0 + KEEP * (alpha - 1.0), alpha)
    beta = beta + SWEPT_FREE * swept_mask.to(beta.dtype)
    return alpha, beta, sem


def push_prior(alpha: Tensor, beta: Tensor, sem: Tensor, swept: Tensor, start: Tensor,
               end: Tensor, xs: Tensor, ys: Tensor,
               zs: Tensor) -> tuple[Tensor, Tensor, Tensor]:
    """The prior post-push belief ``(alpha, beta, sem)`` of the module docstring.

    Args:
        alpha, beta: (B, X, Y, Z) pre-push Beta concentrations.
        sem: (B, X, Y, K) pre-push Dirichlet concentrations.
        swept: (B, X, Y, Z) 0/1 swept voxels.
        start, end: (B, 3) fingertip at the push start / end, m, in S.
        xs, ys, zs: (X,), (Y,), (Z,) voxel-centre coordinates, m, in S.
    """
    motion = prior_motion(alpha, beta, start, end, xs, ys, zs)
    return warp_belief(alpha, beta, sem, swept, motion, xs, ys)


def free_vacated(alpha: Tensor, beta: Tensor, sem: Tensor,
                 known: Tensor) -> tuple[Tensor, Tensor, Tensor]:
    """The columns an object left (``known`` False, (B, X, Y) bool) made free with all their
    evidence (alpha 1, beta alpha + beta - 1) and background with all their semantic
    concentration; the rest unchanged."""
    vacated = ~known
    cells = vacated[..., None].expand_as(alpha)
    total = alpha + beta
    background = torch.ones_like(sem)
    background[..., 0] = sem.sum(-1) - (sem.shape[-1] - 1)
    return (torch.where(cells, torch.ones_like(alpha), alpha),
            torch.where(cells, total - 1.0, beta),
            torch.where(vacated[..., None], background, sem))


def planar_push_prior(alpha: Tensor, beta: Tensor, sem: Tensor, swept: Tensor, start: Tensor,
                      end: Tensor, grid: VoxelGrid,
                      fields: Sequence[MotionField | None] | None = None
                      ) -> tuple[Tensor, Tensor, Tensor]:
    """The prior post-push belief from a planar rollout of each push over the belief's
    objects (``planar_rollout``): the belief warped by the rollout's motion field, the swept
    voxels made free (``warp_belief``) and the vacated columns freed (``free_vacated``).
    Arguments as ``push_prior``'s, the grid instead of its axes; ``fields`` (B,) holds the
    rollouts' motion fields already made over this belief (``None`` where not: those are
    rolled out here)."""
    fields = list(fields) if fields is not None else [None] * alpha.shape[0]
    missing = [b for b, f in enumerate(fields) if f is None]
    if missing:
        # K candidate pushes of one belief arrive as expanded views of it: read it once.
        shared = all(t.shape[0] > 1 and t.stride(0) == 0 for t in (alpha, beta, sem))
        one = slice(0, 1) if shared else slice(None)
        p_occ = (alpha[one] / (alpha[one] + beta[one])).detach().cpu().numpy()
        sem_probs = (sem[one] / sem[one].sum(-1, keepdim=True)).detach().cpu().numpy()
        objects = [belief_objects(p, q, grid) for p, q in zip(p_occ, sem_probs)]
        for b in missing:
            fields[b] = rollout_push(objects[0 if shared else b],
                                     start[b].detach().cpu().numpy(),
                                     end[b].detach().cpu().numpy(), grid).field
    motion = torch.as_tensor(np.stack([f.displacement for f in fields]), device=alpha.device)
    known = torch.as_tensor(np.stack([f.known for f in fields]), device=alpha.device)
    xs, ys, _ = (torch.as_tensor(c, dtype=alpha.dtype, device=alpha.device)
                 for c in grid.axis_centres())
    return free_vacated(*warp_belief(alpha, beta, sem, swept, motion, xs, ys), known)
