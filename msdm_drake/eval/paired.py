"""Paired comparisons: is one agent (or model) really better than another on the same scenes?

Two agents evaluated on the same scenes differ by much less than either's spread over the
scenes (a hard scene is hard for both), so mean ± std per agent cannot tell a 0.004 IoU
difference from noise. The paired difference can: per scene, the difference of the two
means (each over that scene's repeats), then the mean of those differences over the scenes
with a bootstrap confidence interval that resamples *scenes* (repeats of one scene are not
independent). ``better`` / ``worse`` / ``ties`` count the scenes where the first beats,
loses to or equals the second on the metric's own sense (higher IoU, lower ECE is better).

The interval is SciPy's bootstrap (``scipy.stats.bootstrap``, percentile method, seeded) of
the mean difference; with fewer than two scenes, or when every scene's difference is the
same, it is that single value.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Iterable, Mapping
from dataclasses import asdict, dataclass

import numpy as np
from scipy import stats

from msdm_drake.errors import MsdmError

#: Confidence level of the intervals.
CONFIDENCE = 0.95
#: Bootstrap resamples.
RESAMPLES = 9999


@dataclass
class PairedDifference:
    """``first - second`` over paired scenes.

    Attributes:
        n: scenes in both.
        mean: mean over the scenes of the per-scene difference.
        low, high: its ``CONFIDENCE`` bootstrap interval.
        better, worse, ties: scenes where the first is better than, worse than, equal to
            the second (in the metric's sense).
    """

    n: int
    mean: float
    low: float
    high: float
    better: int
    worse: int
    ties: int

    def to_dict(self) -> dict:
        return asdict(self)


def paired_difference(first: Mapping, second: Mapping, higher_is_better: bool = True,
                      seed: int = 0) -> PairedDifference:
    """The paired difference of two ``{scene: value}`` maps over the scenes in both.

    Raises:
        MsdmError: when no scene is in both, or a paired value is not finite.
    """
    scenes = sorted(set(first) & set(second), key=str)
    if not scenes:
        raise MsdmError("paired difference: the two sides share no scene")
    d = np.array([float(first[s]) - float(second[s]) for s in scenes])
    if not np.isfinite(d).all():
        raise MsdmError("paired difference: a paired value is not finite")
    signed = d if higher_is_better else -d
    mean = float(d.mean())
    if d.size < 2 or np.ptp(d) == 0.0:
        low = high = mean
    else:
        ci = stats.bootstrap((d,), np.mean, confidence_level=CONFIDENCE,
                             n_resamples=RESAMPLES, method="percentile",
                             rng=np.random.default_rng(seed)).confidence_interval
        low, high = float(ci.low), float(ci.high)
    return PairedDifference(n=int(d.size), mean=mean, low=low, high=high,
                            better=int((signed > 0).sum()), worse=int((signed < 0).sum()),
                            ties=int((signed == 0).sum()))


def scene_means(records: Iterable[dict], value: Callable[[dict], float | None],
                key: Callable[[dict], object] = lambda r: r["scene"]) -> dict:
    """``{key(record): mean of value(record)}`` over the records with a finite value (one
    scene's repeats averaged)."""
    groups = defaultdict(list)
    for r in records:
        v = value(r)
        if v is not None and np.isfinite(v):
            groups[key(r)].append(float(v))
    return {k: float(np.mean(v)) for k, v in groups.items()}
