"""The robot's factorised map belief: Beta occupancy per voxel, Dirichlet semantics per column.

Occupancy: every voxel ``[x, y, z]`` of the :class:`~msdm_drake.mapping.grid.VoxelGrid` (frame
S) holds an independent Beta(alpha, beta) over "the voxel centre lies inside an object";
p(occupied) is its mean ``alpha / (alpha + beta)``. Semantics: every column ``[x, y]`` of the
top-down map holds an independent Dirichlet over the :data:`NUM_CLASSES` class ids of
docs/design.md (0 = background, 1..14 = objects); the class probabilities are its mean.
The uniform prior is alpha = beta = 1 and all Dirichlet concentrations 1.

The arrays are compact float32 numpy so that Drake can deep-copy a Belief held as abstract
state cheaply.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.grid import VoxelGrid

#: Number of semantic classes: background 0 plus the 14 object classes of docs/design.md.
NUM_CLASSES = 15

#: A voxel is *confident* when at least CONFIDENT_BELIEF of its opinion is evidence for one
#: outcome. In the subjective-logic reading of a Beta (Sensoy et al. 2018), evidence
#: e_occ = alpha - 1 and e_free = beta - 1 give the belief masses b = e / (alpha + beta) and the
#: uncertainty mass u = 2 / (alpha + beta), with b_occ + b_free + u = 1; confident means
#: max(b_occ, b_free) >= CONFIDENT_BELIEF. A *dogmatic* belief (``Belief.dogmatic``: the plain
#: twin, whose concentrations are fixed pseudo-counts that measure no evidence) has u = 0 and
#: b = its probabilities, so it is confident when p <= 0.1 or p >= 0.9.
#: :meth:`Belief.completion` is the share of confident voxels, and the policy stops once it
#: reaches 95 % (paper Sec. II-G).
#: Why evidence and not the mean alone: shelves are about 3 % occupied, so a completion model
#: can be calibrated and still put p <= 0.1 on every voxel it never saw. With a mean-only
#: threshold the evidential v_o declared 95 % after 3-6 views on the handcrafted scenes while
#: 1-16 % of the objects' voxels sat at p <= 0.1 (Beta concentration ~7, against ~100 for space
#: it did see), and stopped there at occupancy IoU 0.48-0.87. Its concentration says which
#: voxels it has not seen, and the rule now reads it: the paper's "improper early termination"
#: of over-confident completion. With the naive update's default weights five agreeing
#: observations make a voxel confident (b_free = 20 / 22); see
#: ``experiments/model_evals/completion_curve.json`` for the curves of all three updaters.
CONFIDENT_BELIEF = 0.9

#: Smallest admissible Beta / Dirichlet parameter. The evidential models output
#: ``1 + evidence >= 1``; anything below this floor (zero, negative) has no proper mean.
MIN_CONCENTRATION = 1e-3


def scaled_evidence(concentration, factor):
    """Concentrations of a Beta or Dirichlet over the uniform prior (1 + evidence) with their
    evidence multiplied by ``factor``: ``1 + factor (concentration - 1)`` (numpy arrays and
    torch tensors alike; factor 0 gives the prior, 1 the concentrations themselves)."""
    return 1.0 + factor * (concentration - 1.0)


@dataclass(eq=False)
class Belief:
    """Occupancy and semantic belief over the grid of one voxel size.

    Attributes:
        alpha: (X, Y, Z) float32 Beta "occupied" concentrations, indexed ``[x, y, z]`` in S.
        beta: (X, Y, Z) float32 Beta "free" concentrations.
        sem: (X, Y, NUM_CLASSES) float32 Dirichlet concentrations of the top-down map ``[x, y]``.
        voxel_size: edge of a voxel, metres; with the arrays' z count (the compartment's
            height) it fixes the grid.
        dogmatic: True when the concentrations are pseudo-counts that carry a probability but
            no evidence (the plain twin's output); confidence then rests on the mean alone
            (see :data:`CONFIDENT_BELIEF`).
    """

    alpha: np.ndarray
    beta: np.ndarray
    sem: np.ndarray
    voxel_size: float
    dogmatic: bool = False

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
        """The grid this belief lives on (its height from the arrays' z count)."""
        return VoxelGrid(self.voxel_size, self.alpha.shape[2] * self.voxel_size)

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

    def occupancy_opinion(self) -> tuple[np.ndarray, np.ndarray]:
        """(b_occ, b_free): (X, Y, Z) float32 belief masses of "occupied" and "free".

        ``(alpha - 1) / (alpha + beta)`` and ``(beta - 1) / (alpha + beta)`` (the rest is the
        uncertainty mass); for a dogmatic belief p(occupied) and 1 - p.
        """
        if self.dogmatic:
            p = self.p_occupied()
            return p, 1.0 - p
        total = self.alpha + self.beta
        return (self.alpha - 1.0) / total, (self.beta - 1.0) / total

    def confident(self) -> np.ndarray:
        """(X, Y, Z) bool, True where the voxel is confident (see :data:`CONFIDENT_BELIEF`)."""
        b_occ, b_free = self.occupancy_opinion()
        return np.maximum(b_occ, b_free) >= CONFIDENT_BELIEF

    def completion(self) -> float:
        """Share of voxels that are confident (see :data:`CONFIDENT_BELIEF`), in [0, 1]."""
        return float(self.confident().mean())

    def copy(self) -> Belief:
        """A deep copy."""
        return Belief(self.alpha.copy(), self.beta.copy(), self.sem.copy(), self.voxel_size,
                      self.dogmatic)

    def validate(self) -> None:
        """Raise :class:`MsdmError` unless shapes, dtypes and values form a proper belief.

        Checks: the shapes match the grid of ``voxel_size``, the arrays are float32 and every
        parameter is finite and at least :data:`MIN_CONCENTRATION`.
        """
        alpha = getattr(self.alpha, "shape", ())
        if len(alpha) != 3 or alpha[2] < 1:
            raise MsdmError(f"belief alpha: expected a 3D (X, Y, Z) array, got shape {alpha}")
        shape = self.grid.shape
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
