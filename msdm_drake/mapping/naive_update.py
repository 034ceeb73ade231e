"""Occupancy-grid-mapping baseline: projective integration of one depth + label image.

The update is split in two so that a learned model can consume the raw evidence:
:func:`observation_evidence` turns an :class:`~msdm_drake.scene.observation.Observation`
into per-voxel / per-column evidence, and :func:`apply_evidence` adds it, times
:class:`NaiveWeights`, to a :class:`~msdm_drake.mapping.belief.Belief`.

Projective integration (as in voxblox / nvblox): every voxel centre p_S is moved into the
camera frame C (Drake: x right, y down, z forward) with ``X_CS = X_SC^-1``, projected through
K to the nearest pixel (pixel centres at integer coordinates) and its depth z_C compared with
that pixel's measured depth d (also along z_C). With ``sdf = d - z_C`` in metres and the
margins of :class:`SensorModel` (h = voxel size):

* ``sdf > tolerance_voxels * h``: the voxel lies between the camera and the surface -> **free**.
* otherwise **hit**, if the centre lies at most ``behind_voxels * h`` behind the local surface
  plane (normal estimated from the depth image; at most ``max_behind_voxels * h`` deep along
  z_C) and the surface really exists at the centre's foot point on that plane (the foot's
  pixel sees it within the tolerance; this rejects centres behind an edge or beside a
  silhouette), unless the pixel's label is 0: label 0 is a surface that is no object (shelf,
  robot, background), which the ground truth counts as free, so such voxels get no evidence.
  A label outside 0..14 is a surface of unknown class: a hit without semantic evidence.
* deeper behind the surface (occluded), behind the camera or outside the image -> untouched.

That is the default ``surface_band`` hit rule. ``SensorModel(hit_rule="end_point")`` instead
hits the voxel that contains each object pixel's end point, as OctoMap does; free evidence is
the same under both, and a voxel hit in a frame is never also free in it.

Depth values: NaN, -inf, 0 (too near) and negative depths give no evidence. +inf (too far)
and finite depths beyond ``max_range`` mean that the ray met nothing within the trusted range,
as Drake's renderer reports it: that pixel's voxels up to ``max_range`` are free, none is hit.

Semantics, one vote per observation, column and class (so votes do not scale with the voxel
size): a column gets a vote for class c in 1..14 when any of its voxels is hit through a pixel
labelled c, and a background (0) vote when the board point at its centre (x, y, z_S = 0) is
seen: its pixel is labelled 0 and that pixel's ray ends within ``board_voxels * h`` of the
board plane. Seeing the board under the column's centre line means no object stands there,
which is exactly the ground truth's definition of a background column.

Everything is vectorised numpy (no Python loop over pixels or voxels): about 4 ms for the
80 x 40 x 40 grid and 30 ms for 160 x 80 x 80 with a 640 x 480 frame on two CPU cores.
Images must have fewer than 2**24 pixels (pixel indices are computed in float32).
"""

from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.scene.observation import Observation

#: Largest trusted depth, metres (the wrist camera's range).
MAX_RANGE = 1.5
#: The hit rules of :class:`SensorModel`.
HIT_RULES = ("surface_band", "end_point")
#: Voxel centres closer than this to the camera plane (z_C, metres) are never projected.
_MIN_Z = 1e-3


@dataclass
class SensorModel:
    """Geometry of the projective update (load with ``yaml_load_typed``).

    Attributes:
        hit_rule: which voxels an object pixel hits. ``surface_band`` (the default, the
            module docstring): those whose *centre* lies on or just behind the measured
            surface, as the ground truth counts a voxel occupied when its centre is inside an
            object. ``end_point``: the voxel that *contains* the ray's end point, OctoMap's
            (and the textbook inverse sensor model's) rule; the bench runs it side by side
            with OctoMap. The other attributes but ``max_range`` and ``board_voxels`` shape
            the band only; free evidence is the same under both rules.
        max_range: largest trusted depth, metres; farther or +inf returns are "free up to
            max_range".
        behind_voxels: thickness of the hit band behind the measured surface, along the
            surface normal (estimated from the depth image), in voxels.
        max_behind_voxels: cap on the same band measured along the optical axis, in voxels;
            it bounds the band on surfaces seen at grazing incidence (here: below ~20 deg).
        tolerance_voxels: depth tolerance, in voxels: the hit band reaches this far in front
            of the surface, and a hit's foot point on the surface must match the depth image
            within it. It absorbs the depth difference between a voxel centre's ray and its
            pixel's ray.
        board_voxels: a label-0 ray ending within this many voxels of the board plane
            z_S = 0 counts as seeing the board (background vote).
    """

    hit_rule: str = "surface_band"
    max_range: float = MAX_RANGE
    behind_voxels: float = 1.0
    max_behind_voxels: float = 3.0
    tolerance_voxels: float = 0.25
    board_voxels: float = 0.5

    def validate(self) -> None:
        """Raise :class:`MsdmError` on an unknown hit rule or a non-finite or negative
        margin, or a range that is not positive."""
        if self.hit_rule not in HIT_RULES:
            raise MsdmError(f"sensor model: hit_rule {self.hit_rule!r} is not one of {HIT_RULES}")
        for name in ("behind_voxels", "max_behind_voxels", "tolerance_voxels", "board_voxels"):
            value = getattr(self, name)
            if not np.isfinite(value) or value < 0:
                raise MsdmError(f"sensor model: {name} = {value} must be finite and >= 0")
        if not np.isfinite(self.max_range) or self.max_range <= 0:
            raise MsdmError(f"sensor model: max_range = {self.max_range} must be finite and > 0")


@dataclass
class NaiveWeights:
    """Pseudo-counts added per unit of evidence (load with ``yaml_load_typed``).

    The defaults make one clean observation decisive but not final: a voxel hit once goes from
    Beta(1, 1) to Beta(5, 1), p = 0.83, seen free once to p = 0.17; a second agreeing
    observation takes it to p = 0.9 / 0.1, and one contradicting observation brings a
    once-seen voxel back to 0.5. The fifth agreeing observation makes it confident in the
    sense of :data:`msdm_drake.mapping.belief.CONFIDENT_BELIEF` (belief mass 20 / 22). One
    semantic vote of weight 14 equals the prior mass of the other 14 classes, so the voted class
    becomes the majority (p = 0.52) while a single conflicting vote can still tie it.

    Attributes:
        hit: added to alpha per hit.
        free: added to beta per free observation.
        semantic: added to a column's class concentration per vote.
    """

    hit: float = 4.0
    free: float = 4.0
    semantic: float = 14.0

    def validate(self) -> None:
        """Raise :class:`MsdmError` unless every weight is finite and non-negative."""
        for name in ("hit", "free", "semantic"):
            value = getattr(self, name)
            if not np.isfinite(value) or value < 0:
                raise MsdmError(f"naive weights: {name} = {value} must be finite and >= 0")


@dataclass
class Evidence:
    """What one observation says about the grid, before any weighting.

    Attributes:
        hits: (X, Y, Z) float32, 1 where the voxel lies on a measured surface, else 0.
        free: (X, Y, Z) float32, 1 where the voxel lies in front of a measured surface, else 0.
        sem: (X, Y, NUM_CLASSES) float32 semantic votes of the columns (0 or 1 per class).
    """

    hits: np.ndarray
    free: np.ndarray
    sem: np.ndarray


def _check_observation(obs: Observation) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    depth = np.asarray(obs.depth)
    label = np.asarray(obs.label)
    K = np.asarray(obs.K, dtype=np.float64)
    if depth.ndim == 3 and depth.shape[2] == 1:
        depth = depth[:, :, 0]
    if label.ndim == 3 and label.shape[2] == 1:
        label = label[:, :, 0]
    if depth.ndim != 2 or depth.size == 0:
        raise MsdmError(f"observation depth: expected an (H, W) image, got shape {depth.shape}")
    if depth.size >= 2**24:
        raise MsdmError(f"observation depth: {depth.size} pixels; at most 2**24 - 1 are supported")
    if label.shape != depth.shape:
        raise MsdmError(f"observation label: shape {label.shape} differs from depth {depth.shape}")
    if not np.issubdtype(label.dtype, np.integer):
        raise MsdmError(f"observation label: expected integer ids, got dtype {label.dtype}")
    if (
        K.shape != (3, 3)
        or not np.all(np.isfinite(K))
        or K[0, 0] * K[1, 1] == 0
        or not np.array_equal(K[2], [0.0, 0.0, 1.0])
    ):
        raise MsdmError(f"observation K: expected finite 3x3 intrinsics, got {K.tolist()}")
    return depth.astype(np.float32, copy=False), label.astype(np.int32), K


def _separable(row: np.ndarray, offset: float, axes: tuple[np.ndarray, ...]) -> np.ndarray:
    """``row . p + offset`` for all grid points p, as a float32 sum of per-axis terms."""
    xs, ys, zs = axes
    tx = (row[0] * xs + offset).astype(np.float32)
    ty = (row[1] * ys).astype(np.float32)
    tz = (row[2] * zs).astype(np.float32)
    return (tx[:, None] + ty[None, :])[:, :, None] + tz[None, None, :]


def observation_evidence(
    grid: VoxelGrid, obs: Observation, sensor: SensorModel | None = None
) -> Evidence:
    """Projective free / hit / semantic evidence of one observation (see the module docstring).

    Args:
        grid: the voxel grid, in the shelf frame S.
        obs: depth (metres along z_C), labels, intrinsics K and the poses X_WC, X_WS.
        sensor: band and range geometry; ``SensorModel()`` when omitted.

    Raises:
        MsdmError: when the images or K are malformed (junk values are fine).
    """
    sensor = sensor or SensorModel()
    sensor.validate()
    depth, label, K = _check_observation(obs)
    h = grid.voxel_size
    H, W = depth.shape
    axes = tuple(a.astype(np.float64) for a in grid.axis_centres())

    # Pixels without a usable return (NaN, -inf, 0, negative) become NaN; voxels outside the
    # image or behind the camera look up an extra NaN pixel, so all their tests are False.
    with np.errstate(invalid="ignore"):
        depth = np.where(depth > 0, depth, np.float32(np.nan))
    depth_ext = np.append(depth.ravel(), np.float32(np.nan))
    label_ext = np.append(label.ravel(), 0)

    # Voxel centres -> homogeneous pixel coordinates: K (R_CS p_S + p_CS).
    X_CS = obs.X_SC.inverse()
    M = K @ X_CS.rotation().matrix()
    m = K @ X_CS.translation()
    z = _separable(M[2], m[2], axes)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_z = np.float32(1.0) / z
        u = _separable(M[0], m[0], axes)
        u *= inv_z
        u += np.float32(0.5)
        np.floor(u, out=u)
        v = _separable(M[1], m[1], axes)
        v *= inv_z
        v += np.float32(0.5)
        np.floor(v, out=v)
        inside = (z > _MIN_Z) & (u >= 0) & (u < W) & (v >= 0) & (v < H)
        v *= W
        v += u
        v[~inside] = H * W
        pix = v.astype(np.int64)

    d = depth_ext[pix]
    lab = label_ext[pix]
    tolerance = sensor.tolerance_voxels * h
    with np.errstate(invalid="ignore"):
        sdf = np.minimum(d, np.float32(sensor.max_range))  # +inf / beyond range: free up to it
        sdf -= z
        free = sdf > tolerance
    if sensor.hit_rule == "end_point":
        hit_flat, hit_lab = _end_point_hits(grid, depth, label, K, obs.X_SC, sensor.max_range)
    else:
        with np.errstate(invalid="ignore"):
            band = (
                (sdf <= tolerance)
                & (sdf >= -sensor.max_behind_voxels * h)
                & (d <= sensor.max_range)
                & (lab != 0)
            )
        cand = np.flatnonzero(band)
        ix, iy, iz = np.unravel_index(cand, band.shape)
        p_C = np.stack([axes[0][ix], axes[1][iy], axes[2][iz]], -1) @ X_CS.rotation().matrix().T
        p_C += X_CS.translation()
        confirmed = _on_surface(
            depth, K, p_C, pix.ravel()[cand], sensor.behind_voxels * h, tolerance, max_slack=h
        )
        hit_flat = cand[confirmed]
        hit_lab = lab.ravel()[hit_flat]
    hits = np.zeros(free.shape, bool)
    hits.ravel()[hit_flat] = True
    free &= ~hits  # a voxel hit in this frame is not also free in it (as in OctoMap)

    sem = np.zeros(grid.shape[:2] + (NUM_CLASSES,), np.float32)
    ix, iy, _ = np.unravel_index(hit_flat, hits.shape)
    known = (hit_lab >= 1) & (hit_lab < NUM_CLASSES)
    sem[ix[known], iy[known], hit_lab[known]] = 1.0
    bx, by = _board_columns(grid, depth, label, M, m, K, obs.X_SC, sensor)
    sem[bx, by, 0] = 1.0
    return Evidence(hits=hits.astype(np.float32), free=free.astype(np.float32), sem=sem)


def pixel_points_S(depth: np.ndarray, K: np.ndarray, X_SC: RigidTransform, v: np.ndarray,
                   u: np.ndarray) -> np.ndarray:
    """End points ``X_SC (d K^-1 [u, v, 1])`` (N, 3) in S, metres, of pixels (v, u) (depth d
    along z_C, pixel centres at integer coordinates)."""
    rays_C = np.stack([u, v, np.ones_like(u)], axis=1) @ np.linalg.inv(K).T
    p_S = (np.asarray(depth[v, u], np.float64)[:, None] * rays_C) @ X_SC.rotation().matrix().T
    return p_S + X_SC.translation()


def _end_point_hits(
    grid: VoxelGrid,
    depth: np.ndarray,
    label: np.ndarray,
    K: np.ndarray,
    X_SC: RigidTransform,
    max_range: float,
) -> tuple[np.ndarray, np.ndarray]:
    """The ``end_point`` hit rule: flat indices of the voxels that contain the end point of
    an object pixel's ray (label != 0, 0 < d <= max_range), and each one's label (that of
    the pixel whose end point was binned last into it)."""
    with np.errstate(invalid="ignore"):
        keep = (label != 0) & (depth <= max_range)  # NaN (no return) compares False
    v, u = np.nonzero(keep)
    index, inside = grid.index_of(pixel_points_S(depth, K, X_SC, v, u))
    flat = np.ravel_multi_index(tuple(index[inside].T), grid.shape)
    labels = label[v, u][inside]
    order = np.argsort(flat, kind="stable")
    flat, labels = flat[order], labels[order]
    last = np.append(flat[1:] != flat[:-1], True)
    return flat[last], labels[last]


def _on_surface(
    depth: np.ndarray,
    K: np.ndarray,
    p_C: np.ndarray,
    pixels: np.ndarray,
    behind: float,
    tolerance: float,
    max_slack: float,
) -> np.ndarray:
    """Which candidate voxel centres lie on the surface seen through their pixel.

    Args:
        depth: (H, W) depth image, metres along z_C.
        K: intrinsics.
        p_C: (N, 3) voxel centres in C, metres.
        pixels: (N,) flat index of each centre's nearest pixel (its depth is finite).
        behind: largest distance behind the surface, along its normal, metres.
        tolerance: depth tolerance, metres; widened by the depth change across half a pixel
            (at most ``max_slack``) for the foot test, as the foot's pixel is rounded.
        max_slack: cap of that widening, metres.

    Returns:
        (N,) bool: the centre lies at most ``behind`` behind the local surface plane (through
        the pixel's surface point, normal from the depth image) and the surface really exists
        at the centre's foot point on that plane: the foot's own pixel sees it within
        ``tolerance``. The second test rejects centres behind a surface's edge (whose plane
        extends past the object) and beside silhouettes.

    Normals use the one-sided depth differences with the smaller jump, so a depth edge does not
    tilt them; without a finite normal the plane faces the camera.
    """
    H, W = depth.shape
    v, u = np.divmod(pixels, W)
    K_inv = np.linalg.inv(K)

    def point(uu: np.ndarray, vv: np.ndarray) -> np.ndarray:
        d = depth[vv, uu].astype(np.float64)
        return d[:, None] * (np.stack([uu, vv, np.ones_like(uu)], -1) @ K_inv.T)

    p_s = point(u, v)

    def tangent(du: int, dv: int) -> np.ndarray:
        plus = point(np.clip(u + du, 0, W - 1), np.clip(v + dv, 0, H - 1)) - p_s
        minus = p_s - point(np.clip(u - du, 0, W - 1), np.clip(v - dv, 0, H - 1))
        jump_plus = np.nan_to_num(np.abs(plus[:, 2]), nan=np.inf)
        jump_minus = np.nan_to_num(np.abs(minus[:, 2]), nan=np.inf)
        use_plus = (jump_plus <= jump_minus) & (np.linalg.norm(plus, axis=1) > 0)
        return np.where(use_plus[:, None], plus, minus)

    with np.errstate(invalid="ignore", divide="ignore"):
        t_u, t_v = tangent(1, 0), tangent(0, 1)
        # depth change across half a pixel: the rounding error of the foot's pixel
        slack = np.nan_to_num(0.5 * (np.abs(t_u[:, 2]) + np.abs(t_v[:, 2])))
        slack = np.minimum(slack, max_slack)
        n = np.cross(t_u, t_v)
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        frontal = -p_s / np.linalg.norm(p_s, axis=1, keepdims=True)
        n = np.where(np.all(np.isfinite(n), axis=1, keepdims=True), n, frontal)
        n *= np.where(np.sum(n * p_s, axis=1, keepdims=True) > 0, -1.0, 1.0)  # face the camera
        offset = np.sum((p_C - p_s) * n, axis=1)  # > 0 in front of the plane
        foot = p_C - offset[:, None] * n
        uvw = foot @ K.T
        uf = np.floor(uvw[:, 0] / uvw[:, 2] + 0.5)
        vf = np.floor(uvw[:, 1] / uvw[:, 2] + 0.5)
        seen = (uvw[:, 2] > _MIN_Z) & (uf >= 0) & (uf <= W - 1) & (vf >= 0) & (vf <= H - 1)
        rows, cols = np.where(seen, vf, 0).astype(np.int64), np.where(seen, uf, 0).astype(np.int64)
        d_foot = depth[rows, cols]
        return seen & (offset >= -behind) & (np.abs(d_foot - foot[:, 2]) <= tolerance + slack)


def _board_columns(
    grid: VoxelGrid,
    depth: np.ndarray,
    label: np.ndarray,
    M: np.ndarray,
    m: np.ndarray,
    K: np.ndarray,
    X_SC: RigidTransform,
    sensor: SensorModel,
) -> tuple[np.ndarray, np.ndarray]:
    """Column indices (ix, iy) whose centre point on the board (z_S = 0) is seen, unoccluded,
    through a label-0 pixel: that pixel's ray ends within ``board_voxels`` of the board plane.

    ``M``, ``m`` map a point p_S to homogeneous pixel coordinates ``M p_S + m``.
    """
    H, W = depth.shape
    xs, ys, _ = grid.axis_centres()
    px, py = np.meshgrid(xs, ys, indexing="ij")
    with np.errstate(divide="ignore", invalid="ignore"):
        z = M[2, 0] * px + M[2, 1] * py + m[2]
        u = np.floor((M[0, 0] * px + M[0, 1] * py + m[0]) / z + 0.5)
        v = np.floor((M[1, 0] * px + M[1, 1] * py + m[1]) / z + 0.5)
        seen = (z > _MIN_Z) & (u >= 0) & (u <= W - 1) & (v >= 0) & (v <= H - 1)
    ix, iy = np.nonzero(seen)
    u, v = u[ix, iy].astype(np.int64), v[ix, iy].astype(np.int64)
    d = depth[v, u].astype(np.float64)
    # Height of the pixel's end point: z_S = d * (R_SC K^-1 [u, v, 1])_z + p_SC,z.
    a = X_SC.rotation().matrix()[2] @ np.linalg.inv(K)
    with np.errstate(invalid="ignore"):
        z_S = d * (a[0] * u + a[1] * v + a[2]) + X_SC.translation()[2]
        keep = (
            (label[v, u] == 0)
            & (d <= sensor.max_range)
            & (np.abs(z_S) <= sensor.board_voxels * grid.voxel_size)
        )
    return ix[keep], iy[keep]


def apply_evidence(belief: Belief, evidence: Evidence, weights: NaiveWeights) -> Belief:
    """A new belief: ``alpha += hit*hits``, ``beta += free*free``, ``sem += semantic*sem``.

    Raises:
        MsdmError: when the evidence does not fit the belief's grid or a weight is invalid.
    """
    weights.validate()
    for name, a, want in (
        ("hits", evidence.hits, belief.alpha.shape),
        ("free", evidence.free, belief.beta.shape),
        ("sem", evidence.sem, belief.sem.shape),
    ):
        if a.shape != want:
            raise MsdmError(f"evidence {name}: shape {a.shape} does not fit the belief's {want}")
    return Belief(
        alpha=belief.alpha + np.float32(weights.hit) * evidence.hits,
        beta=belief.beta + np.float32(weights.free) * evidence.free,
        sem=belief.sem + np.float32(weights.semantic) * evidence.sem,
        voxel_size=belief.voxel_size,
    )


@dataclass
class NaiveUpdater:
    """The naive belief update as an updater object (``update(belief, evidence) -> Belief``)."""

    weights: NaiveWeights

    def update(self, belief: Belief, evidence: Evidence) -> Belief:
        """:func:`apply_evidence` with this updater's weights."""
        return apply_evidence(belief, evidence, self.weights)


def integrate(
    belief: Belief,
    obs: Observation,
    grid: VoxelGrid,
    weights: NaiveWeights,
    sensor: SensorModel | None = None,
) -> Belief:
    """One naive update: ``apply_evidence(belief, observation_evidence(grid, obs), weights)``."""
    return apply_evidence(belief, observation_evidence(grid, obs, sensor), weights)
