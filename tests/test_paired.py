"""Paired differences with bootstrap intervals (``msdm_drake.eval.paired``)."""

import numpy as np
import pytest

from msdm_drake.errors import MsdmError
from msdm_drake.eval.paired import paired_difference, scene_means


def test_a_small_consistent_difference_is_told_from_the_spread_over_scenes():
    rng = np.random.default_rng(0)
    hardness = rng.uniform(0.5, 0.9, 40)  # Scenes differ far more than the agents do.
    second = {f"s{i}": h for i, h in enumerate(hardness)}
    first = {f"s{i}": h + 0.004 + rng.normal(0, 0.002) for i, h in enumerate(hardness)}
    d = paired_difference(first, second)
    assert d.n == 40 and d.mean == pytest.approx(np.mean([first[k] - second[k] for k in first]))
    assert 0.0 < d.low < d.mean < d.high < 0.01
    assert d.better > 30 and d.better + d.worse + d.ties == 40
    # Unpaired, the same means are 0.004 apart against a spread of about 0.1.
    assert np.std(list(second.values())) > 20 * d.mean


def test_noise_alone_gives_an_interval_that_contains_zero():
    rng = np.random.default_rng(1)
    first = {i: rng.normal() for i in range(50)}
    second = {i: rng.normal() for i in range(50)}
    d = paired_difference(first, second, seed=3)
    assert d.low < 0.0 < d.high
    assert paired_difference(first, second, seed=3) == d  # Seeded.


def test_lower_is_better_swaps_won_and_lost_not_the_sign():
    first, second = {"a": 0.01, "b": 0.02, "c": 0.03}, {"a": 0.02, "b": 0.02, "c": 0.05}
    d = paired_difference(first, second, higher_is_better=False)
    assert d.mean == pytest.approx(-0.01) and (d.better, d.worse, d.ties) == (2, 0, 1)
    up = paired_difference(first, second)
    assert (up.better, up.worse, up.ties) == (0, 2, 1)


def test_only_shared_scenes_count_and_degenerate_cases_are_exact():
    d = paired_difference({"a": 1.0, "b": 2.0, "x": 9.0}, {"a": 0.5, "b": 1.5, "y": 0.0})
    assert (d.n, d.mean, d.low, d.high) == (2, 0.5, 0.5, 0.5)
    one = paired_difference({"a": 0.3}, {"a": 0.1})
    assert one.n == 1 and one.low == one.high == pytest.approx(0.2)
    with pytest.raises(MsdmError, match="share no scene"):
        paired_difference({"a": 1.0}, {"b": 1.0})
    with pytest.raises(MsdmError, match="not finite"):
        paired_difference({"a": float("nan"), "b": 1.0}, {"a": 1.0, "b": 1.0})


def test_scene_means_average_repeats_and_skip_missing_values():
    records = [{"scene": "a", "v": 1.0}, {"scene": "a", "v": 3.0}, {"scene": "b", "v": None},
               {"scene": "b", "v": 4.0}, {"scene": "c", "v": float("nan")}]
    assert scene_means(records, lambda r: r["v"]) == {"a": 2.0, "b": 4.0}
