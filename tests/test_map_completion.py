"""Map completion (``policy.stop``): the authors' semantic-column measure and the 3D one."""

import numpy as np
import pytest

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.map_completion import StopRule, column_completion, column_confidence_map
from msdm_drake.planning.policies import stop_reason
from msdm_drake.planning.policy_config import PolicyConfig

GRID = VoxelGrid(0.02)  # 40 x 20 columns


def _labelled(top: float) -> Belief:
    """A prior belief whose every column puts probability ``top`` on background."""
    belief = Belief.prior(GRID)
    rest = (1.0 - top) / (NUM_CLASSES - 1)
    belief.sem[:] = rest
    belief.sem[..., 0] = top
    belief.sem *= 50.0  # The measure reads the mean alone.
    return belief


def test_columns_count_once_their_top_class_is_confident():
    assert column_completion(Belief.prior(GRID)) == 0.0  # 1/15 everywhere.
    assert column_completion(_labelled(0.9)) == 1.0
    assert column_completion(_labelled(0.8)) == 0.0
    assert column_completion(_labelled(0.9), confidence=0.95) == 0.0


def test_the_median_filter_ignores_a_speck_but_not_a_patch():
    belief = _labelled(0.9)
    belief.sem[10, 10] = 1.0  # One unlabelled column (uniform) amid mapped ones.
    assert column_completion(belief) == 1.0
    assert column_completion(belief, size=1) == pytest.approx(1 - 1 / 800)
    belief.sem[20:25, 5:10] = 1.0  # A 5 x 5 patch: an unseen object's footprint.
    completion = column_completion(belief)
    assert 1 - 25 / 800 <= completion < 1.0
    np.testing.assert_array_equal(column_confidence_map(belief, 1).shape, GRID.shape[:2])


def test_the_stop_rule_measures_columns_or_voxels():
    belief = _labelled(0.9)  # Every column labelled; every voxel at the prior.
    assert StopRule().complete(belief)
    assert not StopRule("voxels").complete(belief)
    assert stop_reason(belief, 1, 5, PolicyConfig()) == "completion"
    assert stop_reason(belief, 1, 5, PolicyConfig(stop=StopRule("voxels"))) is None
    belief.beta[:] = 50.0  # Every voxel confidently free.
    assert StopRule("voxels").completion(belief) == 1.0


@pytest.mark.parametrize("rule, problem", [
    (StopRule(measure="pixels"), "measure"), (StopRule(threshold=0.0), "threshold"),
    (StopRule(column_confidence=1.0), "column_confidence"),
    (StopRule(median_filter=4), "median_filter"), (StopRule(median_filter=0), "median_filter"),
])
def test_a_bad_stop_rule_is_refused(rule, problem):
    with pytest.raises(MsdmError, match=f"policy.stop.{problem}"):
        PolicyConfig(stop=rule).validate()
