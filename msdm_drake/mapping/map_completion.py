"""Map completion: when a belief counts as a finished map (paper Sec. II-G, "stop at map
completion").

Two measures, chosen by :attr:`StopRule.measure`:

- ``columns`` (the default, the authors' own): the share of top-down semantic columns whose
  largest class probability, after a ``median_filter`` × ``median_filter`` median filter
  over the columns, exceeds ``column_confidence`` (their code: 0.85, a 5 × 5 filter). The
  background class counts: an empty stretch of board whose columns say "background" with
  confidence is mapped. Every column of the shelf weighs the same, so a hidden object's
  columns are ~5 % of the measure, not the ~0.2 % of the voxels that it is in 3D.
- ``voxels``: the share of confident voxels (:meth:`~msdm_drake.mapping.belief.Belief.
  completion`, ``CONFIDENT_BELIEF``), dominated by the empty air of the compartment.

The episode stops once the measure reaches ``threshold`` (paper: 95 %; the authors' code uses
99 %).
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import median_filter

from msdm_drake.errors import MsdmError

STOP_MEASURES = ("columns", "voxels")


def column_confidence_map(belief, size: int = 5) -> np.ndarray:
    """(X, Y) float32: each column's largest class probability (Dirichlet mean), median
    filtered over ``size`` × ``size`` columns (1: unfiltered; edges reflected)."""
    top = belief.sem_probs().max(axis=-1).astype(np.float32)
    return top if size == 1 else median_filter(top, size=size)


def column_completion(belief, confidence: float = 0.85, size: int = 5) -> float:
    """Share of the columns whose filtered largest class probability exceeds ``confidence``."""
    return float((column_confidence_map(belief, size) > confidence).mean())


@dataclass
class StopRule:
    """When an episode stops on map completion (module docstring).

    Attributes:
        measure: ``"columns"`` (semantic columns, the authors') or ``"voxels"`` (confident
            3D voxels).
        threshold: stop once the measure reaches this share, in (0, 1] (paper: 0.95).
        column_confidence: ``columns``: a column is mapped once its filtered largest class
            probability exceeds this, in (0, 1).
        median_filter: ``columns``: the median filter's width, columns (odd; 1: none).
    """

    measure: str = "columns"
    threshold: float = 0.95
    column_confidence: float = 0.85
    median_filter: int = 5

    def validate(self) -> None:
        """Raise :class:`MsdmError` naming the first setting out of its range."""
        where = "policy.stop"
        if self.measure not in STOP_MEASURES:
            raise MsdmError(f"{where}.measure must be one of {', '.join(STOP_MEASURES)}, got "
                            f"{self.measure!r}")
        if not 0.0 < self.threshold <= 1.0:
            raise MsdmError(f"{where}.threshold must be in (0, 1], got {self.threshold}")
        if not 0.0 < self.column_confidence < 1.0:
            raise MsdmError(f"{where}.column_confidence must be in (0, 1), got "
                            f"{self.column_confidence}")
        if not (1 <= self.median_filter <= 15 and self.median_filter % 2 == 1):
            raise MsdmError(f"{where}.median_filter must be odd, 1 to 15 columns, got "
                            f"{self.median_filter}")

    def completion(self, belief) -> float:
        """The belief's completion by this rule's measure, in [0, 1]."""
        if self.measure == "voxels":
            return belief.completion()
        return column_completion(belief, self.column_confidence, self.median_filter)

    def complete(self, belief) -> bool:
        """Whether the belief is complete: its completion reached ``threshold``."""
        return self.completion(belief) >= self.threshold
