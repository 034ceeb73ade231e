"""experiments/post_push_fusion.py: fusing the maps from before and after a push."""

import numpy as np
import pytest
from repo_scripts import load_script

fusion = load_script("experiments/post_push_fusion.py")


def _maps():
    # Two columns of one voxel each: column 0 the push changed, column 1 it did not.
    before = np.array([[[0.95]], [[0.05]]])  # sure: occupied, free
    after = np.array([[[0.2]], [[0.6]]])     # unsure in both
    return before, after


def test_outside_the_region_the_surer_map_fills_in_and_inside_the_after_map_stays():
    before, after = _maps()
    region = np.array([[True], [False]])
    for rule in fusion.RULES:
        fused = fusion.fuse(before, after, region, rule)
        assert fused[0, 0, 0] == 0.2   # the push's region: after the push, whatever M0 says
        assert fused[1, 0, 0] == 0.05  # elsewhere M0, surer, wins
    nowhere = np.zeros((2, 1), bool)
    np.testing.assert_array_equal(fusion.fuse(before, after, nowhere, "fill"), before)


def test_the_fill_rule_keeps_a_sure_after_map_that_the_confident_rule_overrides():
    before = np.array([[[0.99]]])
    after = np.array([[[0.05]]])  # sure, and less so than before
    nowhere = np.zeros((1, 1), bool)
    assert fusion.fuse(before, after, nowhere, "fill")[0, 0, 0] == 0.05
    assert fusion.fuse(before, after, nowhere, "confident")[0, 0, 0] == 0.99
    with pytest.raises(ValueError, match="unknown fusion rule 'mean'"):
        fusion.fuse(before, after, nowhere, "mean")


def test_the_changed_region_is_the_changed_columns_grown_by_two_voxels():
    before = np.zeros((9, 9, 3), bool)
    after = before.copy()
    after[4, 4, 2] = True
    region = fusion.changed_columns(before, after)
    assert region[4, 4] and region[4, 2] and region[6, 4] and region[5, 5]
    assert not region[4, 1] and not region[7, 4] and region.sum() == 13


def test_the_summary_compares_the_pushing_episodes_with_msm_and_msdm():
    variants = {f"{g}:{r}": 0.0 for g in fusion.REGIONS for r in fusion.RULES}
    rows = [{"scene": "a", "msm": 0.8, "msdm": 0.7, "before_push": 0.5,
             "before_push_against_after": 0.4, **variants, "changed:fill": 0.9},
            {"scene": "b", "msm": 0.6, "msdm": 0.6}]  # msdm did not push
    out = fusion.summary(rows)
    assert (out["scenes"], out["pushed"]) == (2, 1)
    assert out["msm_mean"] == pytest.approx(0.7) and out["msm_pushed_mean"] == 0.8
    assert out["changed:fill"] == {"mean": 0.9, "minus_msdm": pytest.approx(0.2),
                                   "minus_msm": pytest.approx(0.1), "won": 1, "lost": 0}
    assert out["msdm"]["lost"] == 1
