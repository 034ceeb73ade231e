"""Occlusion-aware volumetric information gain (OIG) of the candidate views over a belief.

The information gain of Delmerico et al. (2018) that the paper's 2-step greedy policy uses
(section II-G). A view casts one ray through the centre of every ``stride`` x ``stride``
pixel block of the camera image; a ray reaches voxel k with probability

    vis_r(k) = prod_{j before k on r} (1 - p_occ(j)),

the voxels j being those the ray crosses between the camera and k, in order.

**Non-redundant rays.** Every voxel counts once per set of views, with its best ray: the
visibility of voxel n for a set of views A is ``vis_A(n) = max`` over all rays of all views in
A that cross n, and

    IG(A) = sum_n H(n) * vis_A(n),   H = binary entropy of p_occ, in nats.

A single view uses the same per-voxel maximum, so ``IG({a}) <= IG({a, b}) <= IG({a}) + IG({b})``
(monotone and subadditive) and the pair gain of equation (2) is
``sum_n H(n) * max(vis_a(n), vis_b(n))``.

**Rays.** Pixel (u, v) of block (i, j) is ``u = c_x + (i - (n_u - 1) / 2) * stride`` (likewise
v), so the rays are symmetric about the principal point. In the camera frame C (Drake: x
right, y down, z forward) the ray direction is ``K^-1 [u, v, 1]``, whose z is 1, so the ray
parameter t is the depth in metres. A ray is clipped to the camera's depth range and to the
grid box. The shelf's boards close the box on every side but the opening (the ``y_S = 0``
face): a ray from a camera outside the box counts only if it enters the box through that
face; one entering through any other face has passed through a board and is dropped.

**Traversal.** The voxels of a ray are found exactly (Amanatides-Woo style: the ray is cut at
every grid plane it crosses, each piece longer than :data:`MIN_SEGMENT` belongs to the voxel
holding its midpoint). The candidate views are fixed, so :meth:`ViewRays.build` does this once
(a few seconds at 1 cm for 36 views) and lays the steps out for evaluation, view by view:

* the rays of a view, grouped by padded length, are a gather of ``1 - p_occ`` from the voxel
  before each step and a cumulative product along each ray (the visibility of every step);
* the steps of a view are also grouped by the voxel they reach: the voxels crossed by ``c``
  rays form a ``(c, n)`` table of step positions (padded with a zero slot), so the per-voxel
  maximum is a gather and a max over the table's first axis, and the view's gain a dot
  product with the entropy of its crossed voxels.

Every intermediate of one view stays in the CPU cache (about 1 MB at 1 cm), there is no
scatter-max, and the index arrays are int32. Evaluations are batched over beliefs, in torch on
the CPU or a GPU. The visibilities are bitwise those of the per-ray products; only the
summation order of a gain differs from a dense ``visibility @ entropy`` (float64 sums here).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import torch
from pydrake.math import RigidTransform
from pydrake.systems.sensors import CameraConfig

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.scene.camera import camera_K, wrist_camera_config

#: Default ray stride, pixels: one ray per 8 x 8 pixel block, 80 x 60 = 4800 rays for 640 x 480.
DEFAULT_RAY_STRIDE = 8
#: Shortest piece of a ray that counts as crossing a voxel, metres (shorter ones only graze
#: an edge or a corner).
MIN_SEGMENT = 1e-9
#: Rays traversed together (their working arrays stay in the CPU cache).
_TRAVERSE_CHUNK = 16384
#: Ray lengths are padded up to a multiple of this many voxels (rays are grouped by length).
_BUCKET = 8
#: Visibilities at or below this are set to 0: they are worth less than 1e-30 nats a voxel and
#: as denormal floats would slow every later operation down several times.
_TINY = 1e-30
#: Voxels per tile of the pair evaluation on a CPU (a GPU takes all voxels at once).
_PAIR_TILE = 8192
#: Beliefs evaluated together on a CPU: one at a time is fastest there (a view's working
#: arrays stay in the cache). A GPU takes as many as fit in :data:`_MAX_TARGET` floats of
#: dense visibility (beliefs x views x voxels).
_CPU_CHUNK = 1
_MAX_TARGET = 1 << 26


def _table_sizes(largest: int) -> np.ndarray:
    """Row counts of the per-voxel tables: 1..6, then 8, 12, 16, 24, 32, 48, ... (a voxel
    crossed by ``c`` rays goes to the smallest table of at least ``c`` rows)."""
    sizes, k = [1, 2, 3, 4, 5, 6], 8
    while sizes[-1] < largest:
        sizes += [k, 3 * k // 2]
        k *= 2
    return np.array(sizes)


def pixel_directions(K: np.ndarray, width: int, height: int, stride: int) -> np.ndarray:
    """Directions of the sampled pixel rays in the camera frame C, ``(n_v * n_u, 3)``.

    One ray per ``stride`` x ``stride`` block (``n_u = width // stride``,
    ``n_v = height // stride``), row-major in v then u, each ``K^-1 [u, v, 1]`` (z = 1, so the
    ray parameter is depth, metres). See the module docstring for the pixel positions.
    """
    if stride < 1 or width // stride < 1 or height // stride < 1:
        raise MsdmError(f"ray stride {stride} px does not fit a {width} x {height} image")
    n_u, n_v = width // stride, height // stride
    u = K[0, 2] + (np.arange(n_u) - (n_u - 1) / 2) * stride
    v = K[1, 2] + (np.arange(n_v) - (n_v - 1) / 2) * stride
    uu, vv = np.meshgrid(u, v, indexing="xy")
    pix = np.stack([uu.ravel(), vv.ravel(), np.ones(uu.size)], axis=1)
    return pix @ np.linalg.inv(K).T


def clip_rays(grid: VoxelGrid, origin: np.ndarray, direction: np.ndarray,
              depth_min: float, depth_max: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The part of each ray inside the depth range and the grid box, through the opening.

    Args:
        grid: the voxel grid (its box is the shelf's clear interior).
        origin: (R, 3) ray origins in S, metres.
        direction: (R, 3) directions in S (ray parameter = depth along z_C, metres).
        depth_min, depth_max: the camera's depth range, metres.
    Returns:
        ``t_start``, ``t_end`` (R,) and ``valid`` (R,) bool: the ray crosses the box over
        more than :data:`MIN_SEGMENT` and, starting outside it, enters through the opening.
    """
    lo = grid.lower
    hi = grid.lower + np.array(grid.shape) * grid.voxel_size
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (lo - origin) / direction
        t2 = (hi - origin) / direction
    inside_slab = (origin >= lo) & (origin <= hi)
    zero = direction == 0.0
    t_in = np.where(zero, np.where(inside_slab, -np.inf, np.inf), np.minimum(t1, t2))
    t_out = np.where(zero, np.where(inside_slab, np.inf, -np.inf), np.maximum(t1, t2))
    t_enter = t_in.max(axis=1)
    t_start = np.maximum(t_enter, depth_min)
    t_end = np.minimum(t_out.min(axis=1), depth_max)
    starts_inside = np.all(inside_slab, axis=1)
    through_opening = (direction[:, 1] > 0) & (t_in[:, 1] >= t_enter)
    valid = (t_end - t_start > MIN_SEGMENT) & (starts_inside | through_opening)
    return t_start, t_end, valid


def traverse(grid: VoxelGrid, origin: np.ndarray, direction: np.ndarray,
             t_start: np.ndarray, t_end: np.ndarray,
             pad: int = -1) -> tuple[np.ndarray, np.ndarray]:
    """Exact voxel traversal of rays (Amanatides-Woo), vectorised over rays.

    Each step goes to the nearest next grid plane of the ray on any axis; the piece of ray
    since the previous plane is recorded when longer than :data:`MIN_SEGMENT` (so a ray that
    passes exactly through an edge or a corner skips the voxels it only touches). The loop
    runs over steps, never over rays (rays go in cache-sized chunks).

    Args:
        origin, direction: (R, 3) rays in S (metres; any direction scale).
        t_start, t_end: (R,) the clipped parameter interval of each ray, inside the box.
        pad: the index that fills each row after its last voxel.
    Returns:
        ``voxels`` (R, W) int64 flat ``[x, y, z]`` indices (C order) of the crossed voxels in
        order along each ray, padded with ``pad``, and ``counts`` (R,) their number.
    """
    n = np.array(grid.shape)
    lo, vs = grid.lower, grid.voxel_size
    first = np.clip(np.floor((origin + direction * t_start[:, None] - lo) / vs), 0, n - 1)
    last = np.clip(np.floor((origin + direction * t_end[:, None] - lo) / vs), 0, n - 1)
    width = int(np.abs(last - first).sum(axis=1).max(initial=0)) + 3
    voxels = np.empty(len(origin) * width, np.int64)
    counts = np.zeros(len(origin), np.int64)

    # Per axis (rows of these (3, R) arrays): t of the next grid plane, t per cell (0 on an
    # axis the ray is parallel to, whose plane is never reached), and the change of the flat
    # voxel index when that plane is crossed.
    d = direction.T
    with np.errstate(divide="ignore", invalid="ignore"):
        plane = lo[:, None] + np.where(d > 0, first.T + 1, first.T) * vs
        t_plane = np.where(d == 0, np.inf, (plane - origin.T) / d)
        t_cell = np.where(d == 0, 0.0, vs / np.abs(d))
    strides = np.array([n[1] * n[2], n[2], 1])
    jump = np.sign(d).astype(np.int64) * strides[:, None]
    flat = first.astype(np.int64) @ strides
    for c in range(0, len(origin), _TRAVERSE_CHUNK):
        rays = slice(c, c + _TRAVERSE_CHUNK)
        ids = np.arange(c, min(c + _TRAVERSE_CHUNK, len(origin)))
        _march(voxels, counts, width, ids, t_plane[:, rays].copy(),
               t_cell[:, rays], jump[:, rays], flat[rays].copy(), t_start[rays].copy(),
               t_end[rays])
    voxels = voxels.reshape(len(origin), width)
    voxels[np.arange(width) >= counts[:, None]] = pad
    return voxels, counts


def _march(voxels: np.ndarray, counts: np.ndarray, width: int, ids: np.ndarray,
           t_plane: np.ndarray, t_cell: np.ndarray, jump: np.ndarray, flat: np.ndarray,
           t_now: np.ndarray, t_end: np.ndarray) -> None:
    """Steps the rays ``ids`` to their ends, writing ``voxels[id * width + k]`` and counts.

    The per-ray arrays are those of :func:`traverse` for these rays; ``t_plane``, ``flat``
    and ``t_now`` are updated in place.

    Every step writes the current voxel at the ray's next free slot; the slot is taken
    only when the piece is longer than :data:`MIN_SEGMENT`, else the next step overwrites it.
    """
    slot = ids * width
    t_next = np.empty_like(t_now)
    while len(ids):
        np.minimum(np.minimum(t_plane[0], t_plane[1]), np.minimum(t_plane[2], t_end), out=t_next)
        voxels[slot] = flat
        slot += t_next - t_now > MIN_SEGMENT
        cross = t_plane <= t_next
        np.add(t_plane, t_cell, out=t_plane, where=cross)
        for axis in range(3):
            np.add(flat, jump[axis], out=flat, where=cross[axis])
        np.maximum(t_now, t_next, out=t_now)
        alive = t_next < t_end
        if alive.sum() < 0.8 * len(ids):
            counts[ids] = slot - ids * width
            ids, slot, flat = ids[alive], slot[alive], flat[alive]
            t_now, t_end, t_next = t_now[alive], t_end[alive], t_next[alive]
            t_plane, t_cell, jump = t_plane[:, alive], t_cell[:, alive], jump[:, alive]


def binary_entropy(p: torch.Tensor) -> torch.Tensor:
    """Binary entropy of occupancy probabilities, nats; exactly 0 at p = 0 and p = 1."""
    return -(torch.special.xlogy(p, p) + torch.special.xlogy(1.0 - p, 1.0 - p))


@dataclass(frozen=True)
class _ViewLayout:
    """Where one view's steps lie in the flat index arrays of :class:`ViewRays`.

    Attributes:
        before: start of the view's rows in ``ViewRays.before``; its rays follow as
            ``buckets``, each a block of (rays, padded length) rows, row-major. A step's
            position is 1 + its offset from there; position 0 is the zero slot that padded
            table entries point to.
        steps: the view's number of steps, padding included.
        buckets: (rays, padded length) of each block, in order.
        members: start of the view's tables in ``ViewRays.members``.
        tables: (rows c, voxels n) of each table, in order, stored row-major: row j holds the
            position of the j-th step that reaches each of the n voxels.
        voxels: start of the view's crossed voxels in ``ViewRays.voxels`` (the tables'
            columns, in order); their number is the sum of the tables' n.
    """

    before: int
    steps: int
    buckets: tuple[tuple[int, int], ...]
    members: int
    tables: tuple[tuple[int, int], ...]
    voxels: int

    @property
    def num_voxels(self) -> int:
        """Voxels the view's rays cross."""
        return sum(n for _, n in self.tables)


def _layout(voxels: np.ndarray, counts: np.ndarray, view: np.ndarray, num_views: int,
            dummy: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[_ViewLayout]]:
    """Lays out the steps of the rays view by view (see the module docstring).

    Args:
        voxels, counts: the output of :func:`traverse`, padded with ``dummy``.
        view: (R,) view index of every ray.
        num_views: V.
        dummy: N, the index of the dummy voxel (p_occ 0).
    Returns:
        ``before`` (int32, per step the voxel before it, the dummy for a first step and for
        padding), ``members`` (int32 step positions of the tables), ``crossed`` (int32 voxel
        of every table column) and one :class:`_ViewLayout` per view.
    """
    width = -(-counts // _BUCKET) * _BUCKET
    order = np.lexsort((width, view))
    order = order[width[order] > 0]
    before_parts, ray_start = [], np.zeros(len(counts), np.int64)
    starts = np.searchsorted(view[order], np.arange(num_views + 1))
    buckets, steps = [], []
    for v in range(num_views):
        rows_v = order[starts[v]:starts[v + 1]]
        blocks, local = [], 0
        for w in np.unique(width[rows_v]):
            rows = rows_v[width[rows_v] == w]
            block = np.full((len(rows), w), dummy, np.int64)
            used = min(w, voxels.shape[1])
            block[:, 1:used] = voxels[rows, :used - 1]
            before_parts.append(block.ravel())
            ray_start[rows] = 1 + local + np.arange(len(rows)) * w  # Position 0: zero slot.
            blocks.append((len(rows), int(w)))
            local += len(rows) * int(w)
        buckets.append(tuple(blocks))
        steps.append(local)
    crossed = np.arange(voxels.shape[1]) < counts[:, None]
    key = np.repeat(view.astype(np.int64) * (dummy + 1), counts) + voxels[crossed]
    first_step = np.repeat(np.cumsum(counts) - counts, counts)
    step_position = np.repeat(ray_start, counts) + np.arange(len(key)) - first_step
    by_key = np.argsort(key)  # (The order of the steps that reach one voxel is immaterial.)
    key, step_position = key[by_key], step_position[by_key]
    first = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    hits = np.diff(np.r_[first, len(key)])
    sizes = _table_sizes(int(hits.max(initial=1)))
    size_of = np.searchsorted(sizes, hits)
    run_view = key[first] // (dummy + 1)
    by_table = np.lexsort((size_of, run_view))  # Runs of a view and table size together.
    block = run_view[by_table] * len(sizes) + size_of[by_table]
    edges = np.r_[0, np.flatnonzero(block[1:] != block[:-1]) + 1, len(block)]
    members_parts, crossed_parts = [], []
    tables: list[list[tuple[int, int]]] = [[] for _ in range(num_views)]
    for lo, hi in itertools.pairwise(edges):
        runs = by_table[lo:hi]
        c = int(sizes[size_of[runs[0]]])
        j = np.arange(c)[:, None]
        slot = np.minimum(first[runs][None, :] + j, len(key) - 1)
        members_parts.append(np.where(j < hits[runs][None, :], step_position[slot], 0).ravel())
        crossed_parts.append(key[first[runs]] % (dummy + 1))
        tables[int(run_view[runs[0]])].append((c, len(runs)))
    layouts = []
    before_at = members_at = voxels_at = 0
    for v in range(num_views):
        layout = _ViewLayout(before_at, steps[v], buckets[v], members_at, tuple(tables[v]),
                             voxels_at)
        layouts.append(layout)
        before_at += steps[v]
        members_at += sum(c * n for c, n in tables[v])
        voxels_at += layout.num_voxels

    def flat(parts):
        return np.concatenate(parts).astype(np.int32) if parts else np.zeros(0, np.int32)

    return flat(before_parts), flat(members_parts), flat(crossed_parts), layouts


def _poses(X_SC: Sequence[RigidTransform | np.ndarray]) -> list[np.ndarray]:
    """The camera poses as 4x4 matrices; raises :class:`MsdmError` on a bad one or none."""
    poses = []
    for k, X in enumerate(X_SC):
        T = X.GetAsMatrix4() if isinstance(X, RigidTransform) else np.asarray(X, float)
        if T.shape != (4, 4):
            raise MsdmError(f"camera pose {k}: expected a RigidTransform or a 4x4 matrix")
        poses.append(T)
    if not poses:
        raise MsdmError("information gain needs at least one camera pose")
    return poses


@dataclass(frozen=True, eq=False)
class ViewRays:
    """The precomputed rays of a fixed set of views over one grid, and the OIG evaluators.

    Build it once with :meth:`build` (per grid, camera poses, camera and stride) and reuse it
    for every belief. Voxels are addressed by their flat C-order index n of ``[x, y, z]``
    (N = X * Y * Z); index N is a dummy voxel with p_occ = 0.

    Attributes:
        grid: the voxel grid (frame S).
        stride: ray stride, pixels.
        num_views: V, the number of views (in the order of the poses given to :meth:`build`).
        rays_per_view: (V,) number of rays of each view that cross the box.
        before: int32 index in ``[0, N]`` of the voxel before every step of every ray (the
            dummy N for a first step and for padding), views one after another (see
            :class:`_ViewLayout`), so that a cumulative product gives each step's visibility.
        members: int32 positions, within its view, of the steps that reach each crossed
            voxel, as the views' tables.
        voxels: int32 flat index of the voxel of every table column.
        layout: where each view's part of those arrays lies.
        device: torch device of the indices and of every evaluation and result.
    """

    grid: VoxelGrid
    stride: int
    num_views: int
    rays_per_view: np.ndarray
    before: torch.Tensor
    members: torch.Tensor
    voxels: torch.Tensor
    layout: tuple[_ViewLayout, ...]
    device: torch.device

    @classmethod
    def build(cls, grid: VoxelGrid, X_SC: Sequence[RigidTransform | np.ndarray],
              camera: CameraConfig | None = None,
              stride: int = DEFAULT_RAY_STRIDE, device: str | torch.device = "cpu") -> ViewRays:
        """Casts and traverses the rays of every view.

        Args:
            grid: the voxel grid.
            X_SC: camera poses in S (RigidTransform or 4x4), Drake camera axes; index = view.
            camera: Drake's ``CameraConfig`` (intrinsics, image size, depth range
                ``[z_near, z_far]``); default the wrist camera.
            stride: one ray per ``stride`` x ``stride`` pixel block.
            device: torch device of the index tensors and of every evaluation.
        """
        poses = _poses(X_SC)
        camera = wrist_camera_config() if camera is None else camera
        dirs_C = pixel_directions(camera_K(camera), camera.width, camera.height, stride)
        origin = np.concatenate([np.broadcast_to(T[:3, 3], dirs_C.shape) for T in poses])
        direction = np.concatenate([dirs_C @ T[:3, :3].T for T in poses])
        view = np.repeat(np.arange(len(poses)), len(dirs_C))
        t_start, t_end, valid = clip_rays(grid, origin, direction,
                                          camera.z_near, camera.z_far)
        n = int(np.prod(grid.shape))
        voxels, counts = traverse(grid, origin[valid], direction[valid],
                                  t_start[valid], t_end[valid], pad=n)
        view = view[valid]
        before, members, crossed, layout = _layout(voxels, counts, view, len(poses), n)
        return cls(grid, stride, len(poses),
                   np.bincount(view[counts > 0], minlength=len(poses)),
                   torch.from_numpy(before).to(device), torch.from_numpy(members).to(device),
                   torch.from_numpy(crossed).to(device), tuple(layout), torch.device(device))

    @property
    def num_voxels(self) -> int:
        """N, the number of voxels of the grid."""
        return int(np.prod(self.grid.shape))

    @property
    def num_steps(self) -> int:
        """Total number of (ray, voxel) steps over all views (padding included)."""
        return self.before.numel()

    def to(self, device: str | torch.device) -> ViewRays:
        """The same rays with their indices on ``device``."""
        return ViewRays(self.grid, self.stride, self.num_views, self.rays_per_view,
                        self.before.to(device), self.members.to(device), self.voxels.to(device),
                        self.layout, torch.device(device))

    def _p_occ(self, belief_or_p, batched: bool) -> torch.Tensor:
        """(B, N) float32 p_occ on the device from a Belief, array or tensor ``[(B,) x, y, z]``."""
        if isinstance(belief_or_p, Belief):
            if belief_or_p.voxel_size != self.grid.voxel_size:
                raise MsdmError(f"belief voxel size {belief_or_p.voxel_size} m differs from the "
                                f"views' grid ({self.grid.voxel_size} m)")
            belief_or_p = belief_or_p.p_occupied()
        p = torch.as_tensor(belief_or_p, dtype=torch.float32, device=self.device)
        want = ((p.shape[0] if p.ndim else 0,) if batched else ()) + self.grid.shape
        if tuple(p.shape) != want:
            raise MsdmError(f"p_occ of shape {tuple(p.shape)} does not match the grid "
                            f"{self.grid.shape}{' (batched)' if batched else ''}")
        if p.numel():
            low, high = torch.aminmax(p)
            if not (float(low) >= 0.0 and float(high) <= 1.0):  # NaN fails too
                raise MsdmError("p_occ must lie in [0, 1]")
        return p.reshape(-1 if batched else 1, self.num_voxels)

    def _evaluate(self, p: torch.Tensor, dense: bool, views: np.ndarray | None = None
                  ) -> tuple[torch.Tensor, torch.Tensor | None]:
        """Gains (B, V) float64 and, with ``dense``, visibility (B, V, N) for (B, N) p_occ;
        with ``views`` ((B, n) view indices) only those views of each belief: gains (B, n).

        Per belief and view: the visibility of every step (one gather, a cumulative product
        per ray), the per-voxel maximum (one gather of the tables, a max over each table's
        rows), the gain (dot product with the entropy of the crossed voxels); visibilities
        at or below :data:`_TINY` count 0. One belief at a time in buffers allocated once per
        call: a view's working set stays in the CPU cache.
        """
        if views is None:
            views = np.broadcast_to(np.arange(self.num_views), (p.shape[0], self.num_views))
        gains = p.new_zeros(views.shape, dtype=torch.float64)
        vis_all = p.new_zeros(p.shape[0], self.num_views, self.num_voxels) if dense else None
        layout = self.layout
        reach = p.new_zeros(1 + max((v.steps for v in layout), default=0))  # [0]: zero slot
        table = p.new_empty(max((sum(c * n for c, n in v.tables) for v in layout), default=0))
        vis = p.new_empty(max((v.num_voxels for v in layout), default=0))
        for i, p_i in enumerate(p):
            free = torch.cat([1.0 - p_i, p_i.new_ones(1)])
            entropy = binary_entropy(p_i)
            for j, v in enumerate(views[i].tolist()):
                view = layout[v]
                torch.index_select(free, 0, self.before[view.before:view.before + view.steps],
                                   out=reach[1:1 + view.steps])
                at = 1
                for rays, width in view.buckets:
                    reach[at:at + rays * width].view(rays, width).cumprod_(1)
                    at += rays * width
                size = sum(c * n for c, n in view.tables)
                torch.index_select(reach, 0, self.members[view.members:view.members + size],
                                   out=table[:size])
                at = row = 0
                for rows, n in view.tables:
                    torch.amax(table[row:row + rows * n].view(rows, n), dim=0,
                               out=vis[at:at + n])
                    at, row = at + n, row + rows * n
                seen = torch.nn.functional.threshold_(vis[:at], _TINY, 0.0)
                voxels = self.voxels[view.voxels:view.voxels + at]
                gains[i, j] = (seen * entropy.index_select(0, voxels)).sum(dtype=torch.float64)
                if dense:
                    vis_all[i, v].index_copy_(0, voxels.long(), seen)
        return gains, vis_all

    def _chunks(self, p: torch.Tensor) -> tuple[torch.Tensor, ...]:
        """``p`` split into the belief chunks evaluated together (bounded memory)."""
        chunk = (_CPU_CHUNK if self.device.type == "cpu"
                 else max(1, _MAX_TARGET // (self.num_views * (self.num_voxels + 1))))
        return p.split(chunk)

    def view_visibility(self, belief_or_p) -> torch.Tensor:
        """(V, N) float32 visibility of every voxel from every view (max over its rays).

        ``belief_or_p``: a :class:`Belief` or a p_occ array / tensor ``[x, y, z]``.
        Voxels no ray of a view crosses have visibility 0.
        """
        _, vis = self._evaluate(self._p_occ(belief_or_p, batched=False), dense=True)
        return vis[0]

    def information_gain(self, belief_or_p) -> torch.Tensor:
        """(V,) float32 OIG of every view alone, nats."""
        return self._gains(self._p_occ(belief_or_p, batched=False))[0]

    def information_gain_batch(self, p_occ) -> torch.Tensor:
        """(B, V) float32 OIG of every view for each of B beliefs, nats.

        ``p_occ``: (B, X, Y, Z) occupancy probabilities (array or tensor), e.g. the K
        predicted post-push beliefs of equation (3).
        """
        return self._gains(self._p_occ(p_occ, batched=True))

    def information_gain_of(self, p_occ, views) -> torch.Tensor:
        """(B, n) float32 OIG, nats, of the views ``views[b]`` ((B, n) indices) on belief b of
        ``p_occ`` ((B, X, Y, Z)): the entries of :meth:`information_gain_batch` there, each
        view evaluated alone (the push score's refinement, :class:`~msdm_drake.planning.
        msdm_policy.PushBranch`)."""
        p = self._p_occ(p_occ, batched=True)
        views = np.asarray(views, dtype=np.int64)
        if views.ndim != 2 or views.shape[0] != p.shape[0]:
            raise MsdmError(f"views of shape {views.shape} do not match {p.shape[0]} beliefs")
        if views.size and not (views.min() >= 0 and views.max() < self.num_views):
            raise MsdmError(f"view indices must be in 0..{self.num_views - 1}")
        return self._evaluate(p, dense=False, views=views)[0].float()

    def _gains(self, p: torch.Tensor) -> torch.Tensor:
        """(B, V) float32 OIG of every view for (B, N) p_occ, in chunks of beliefs."""
        out = [self._evaluate(chunk, dense=False)[0] for chunk in self._chunks(p)]
        return torch.cat(out).float() if out else p.new_zeros(0, self.num_views)

    def pair_information_gain(self, belief_or_p) -> torch.Tensor:
        """(V, V) float32 OIG of every unordered pair of views, nats; the diagonal is single.

        ``IG[a, b] = sum_n H(n) * max(vis_a(n), vis_b(n))`` (symmetric).
        """
        p = self._p_occ(belief_or_p, batched=False)
        _, vis = self._evaluate(p, dense=True)
        gain = vis[0] * binary_entropy(p)  # H >= 0, so H * max(a, b) = max(H * a, H * b)
        v = self.num_views
        pairs = gain.new_zeros(v, v)
        width = _PAIR_TILE if self.device.type == "cpu" else gain.shape[1]
        buffer = gain.new_empty(v, width)
        for tile in gain.split(width, dim=1):  # on a CPU, a tile of all views stays in cache
            tile = tile.contiguous()
            for a in range(v):
                both = torch.maximum(tile[a], tile[a:], out=buffer[: v - a, : tile.shape[1]])
                pairs[a, a:] += both.sum(dim=1)
        return torch.maximum(pairs, pairs.T)

    def best_view(self, belief_or_p) -> tuple[int, float]:
        """The view of largest OIG and its OIG (nats); ties go to the lowest index."""
        gains = self.information_gain(belief_or_p)
        k = int(torch.argmax(gains))
        return k, float(gains[k])

    def best_pair(self, belief_or_p) -> tuple[int, int, float]:
        """The pair of distinct views ``(a, b)`` of largest joint OIG, and that OIG (nats).

        ``a`` is the one of the two with the larger single OIG (the one to take first). With a
        single view, returns ``(0, 0, IG(0))``.
        """
        pairs = self.pair_information_gain(belief_or_p)
        v = self.num_views
        if v == 1:
            return 0, 0, float(pairs[0, 0])
        masked = pairs.clone()
        masked.fill_diagonal_(-1.0)
        k = int(torch.argmax(masked))
        a, b = divmod(k, v)
        if pairs[b, b] > pairs[a, a]:
            a, b = b, a
        return a, b, float(pairs[a, b])
