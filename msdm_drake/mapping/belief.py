"""The robot's factorised map belief: Beta occupancy per voxel, Dirichlet semantics per column.

Occupancy: every voxel ``[x, y, z]`` of the :class:`~msdm_drake.mapping.grid.VoxelGrid` (frame
S) holds an independent Beta(alpha, beta) over "the voxel centre lies inside an object";
p(occupied) is its mean ``alpha / (alpha + beta)``. Semantics: every column ``[x, y]`` of the
top-down map holds an independent Dirichlet over the :data:`NUM_CLASSES` class ids of
DESIGN.md (0 = background, 1..14 = objects); the class probabilities are its mean.
The uniform prior is alpha = beta = 1 and all Dirichlet concentrations 1.

The arrays are compact float32 numpy so that Drake can deep-copy a Belief held as abstract
state cheaply.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.grid import VoxelGrid

#: Number of semantic classes: background 0 plus the 14 object classes of DESIGN.md.
NUM_CLASSES = 15

#: A voxel is *confident* when p(occupied) >= CONFIDENT_P or p(occupied) <= 1 - CONFIDENT_P,
#: i.e. when its binary entropy is at most H(0.9) = 0.325 nats (0.469 bits).
#: :meth:`Belief.completion` is the share of confident voxels, and the policy stops once it
#: reaches 95 % (paper Sec. II-G). With the naive update's default weights two agreeing clean
#: observations make a voxel confident (see :mod:`msdm_drake.mapping.naive_update`).
#: Why 0.9 and not 0.8: at 0.8 the evidential v_o declared 95 % after 1-3 views on the
#: handcrafted scenes (its completions of unseen space reach p <= 0.2 at once), so every agent
#: stopped before budget 5, against the paper's Fig. 3 where all agents still improve from 5
#: to 10 steps. At 0.9, over 10 held-out scenes and random views, v_o passes 95 % after 7
#: views and its plain twin after 3 (the plain model is the over-confident one, as the paper
#: argues); the naive map is at 79 % after 10 (``experiments/evaluate_completion.py --curve``).
CONFIDENT_P = 0.9

#: Smallest admissible Beta / Dirichlet parameter. The evidential models output
#: ``1 + evidence >= 1``; anything below this floor (zero, negative) has no proper mean.
MIN_CONCENTRATION = 1e-3


@dataclass(eq=False)
class Belief:
    """Occupancy and semantic belief over the grid of one voxel size.

    Attributes:
        alpha: (X, Y, Z) float32 Beta "occupied" concentrations, indexed ``[x, y, z]`` in S.
        beta: (X, Y, Z) float32 Beta "free" concentrations.
        sem: (X, Y, NUM_CLASSES) float32 Dirichlet concentrations of the top-down map ``[x, y]``.
        voxel_size: edge of a voxel, metres; fixes the grid and hence the array shapes.
    """

    alpha: np.ndarray
    beta: np.ndarray
    sem: np.ndarray
    voxel_size: float

    @classmethod
    def prior(cls, grid: VoxelGrid) -> Belief:
        """The uniform prior over ``grid``: alpha = beta = 1 and all concentrations 1."""
        nx, ny, nz = grid.shape
        return cls(
            alpha=np.ones((nx, ny, nz), np.float32),
            beta=np.ones((nx, ny, nz), np.float32),
            sem=np.ones((nx, ny, NUM_CLASSES), np.float32),
            voxel_size=float(grid.voxel_size),
        )

    @property
    def grid(self) -> VoxelGrid:
        """The grid this belief lives on."""
        return VoxelGrid(self.voxel_size)

    def p_occupied(self) -> np.ndarray:
        """(X, Y, Z) float32 mean occupancy probability ``alpha / (alpha + beta)``."""
        return self.alpha / (self.alpha + self.beta)

    def entropy(self) -> np.ndarray:
        """(X, Y, Z) float32 binary entropy of p(occupied), in nats (ln 2 = 0.693 at p = 0.5)."""
        p = np.clip(self.p_occupied(), 1e-7, 1.0 - 1e-7)
        return -(p * np.log(p) + (1.0 - p) * np.log1p(-p))

    def sem_probs(self) -> np.ndarray:
        """(X, Y, NUM_CLASSES) float32 mean class probabilities of every column."""
        return self.sem / self.sem.sum(axis=-1, keepdims=True)

    def sem_argmax(self) -> np.ndarray:
        """(X, Y) uint8 most probable class id of every column (ties: the lowest id)."""
        return np.argmax(self.sem, axis=-1).astype(np.uint8)

    def confident(self) -> np.ndarray:
        """(X, Y, Z) bool, True where the voxel is confident (see :data:`CONFIDENT_P`)."""
        p = self.p_occupied()
        return (p >= CONFIDENT_P) | (p <= 1.0 - CONFIDENT_P)

    def completion(self) -> float:
        """Share of voxels that are confident (see :data:`CONFIDENT_P`), in [0, 1]."""
        return float(self.confident().mean())

    def copy(self) -> Belief:
        """A deep copy."""
        return Belief(self.alpha.copy(), self.beta.copy(), self.sem.copy(), self.voxel_size)

    def validate(self) -> None:
        """Raise :class:`MsdmError` unless shapes, dtypes and values form a proper belief.

        Checks: the shapes match the grid of ``voxel_size``, the arrays are float32 and every
        parameter is finite and at least :data:`MIN_CONCENTRATION`.
        """
        shape = VoxelGrid(self.voxel_size).shape
        expected = {"alpha": shape, "beta": shape, "sem": shape[:2] + (NUM_CLASSES,)}
        for name, want in expected.items():
            a = getattr(self, name)
            if not isinstance(a, np.ndarray) or a.shape != want or a.dtype != np.float32:
                got = (getattr(a, "shape", None), getattr(a, "dtype", type(a).__name__))
                raise MsdmError(f"belief {name}: expected float32 {want}, got {got}")
            if not np.all(np.isfinite(a)):
                raise MsdmError(f"belief {name}: {int(np.sum(~np.isfinite(a)))} non-finite values")
            low = float(a.min())
            if low < MIN_CONCENTRATION:
                raise MsdmError(
                    f"belief {name}: minimum {low:g} is below the floor {MIN_CONCENTRATION:g}"
                )
