"""The map forgets what an executed push disturbed (``push_reset``)."""

import numpy as np
import pytest

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.push_reset import (
    PushResetConfig,
    disturbed_columns,
    reset_disturbed,
)

GRID = VoxelGrid(0.01)
START, END = np.array([0.0, 0.10, 0.05]), np.array([0.10, 0.10, 0.05])  # 10 cm along +x_S
CORRIDOR = PushResetConfig(region="corridor")


def _column(x: float, y: float) -> tuple[int, int]:
    idx, _ = GRID.index_of(np.array([x, y, 0.05]))
    return int(idx[0]), int(idx[1])


def test_region_spans_the_push_line_with_its_margins():
    config = PushResetConfig(region="corridor", behind=0.05, reach=0.15, half_width=0.10)
    region = disturbed_columns(GRID, START, END, config)
    assert region.shape == GRID.shape[:2]
    for x, y in ((0.0, 0.10), (0.05, 0.10), (0.10, 0.10), (-0.045, 0.10), (0.245, 0.10),
                 (0.05, 0.005), (0.05, 0.195)):
        assert region[_column(x, y)], (x, y)
    for x, y in ((-0.065, 0.10), (0.265, 0.10), (0.05, 0.215), (0.3, 0.3)):
        assert not region[_column(x, y)], (x, y)
    assert region.sum() == 30 * 20  # Centres x in [-0.045, 0.245], y in [0.005, 0.195] m.


def _random_belief() -> Belief:
    rng = np.random.default_rng(0)
    b = Belief.prior(GRID)
    for field in (b.alpha, b.beta, b.sem):
        field[:] = 1.0 + rng.uniform(0.0, 50.0, field.shape).astype(np.float32)
    return b


def test_by_default_the_whole_map_is_forgotten():
    b = _random_belief()
    assert disturbed_columns(GRID, START, END, PushResetConfig()).all()
    out = reset_disturbed(b, START, END, PushResetConfig())
    for field in (out.alpha, out.beta, out.sem):
        assert (field == 1.0).all()
    assert out.completion() == 0.0


def test_reset_forgets_the_region_and_keeps_the_rest():
    b = _random_belief()
    region = disturbed_columns(GRID, START, END, CORRIDOR)
    out = reset_disturbed(b, START, END, CORRIDOR)
    out.validate()
    for before, after in ((b.alpha, out.alpha), (b.beta, out.beta), (b.sem, out.sem)):
        np.testing.assert_array_equal(after[~region], before[~region])
        assert (after[region] == 1.0).all()
    assert b.alpha[region].min() > 1.0  # The input is left as it was.
    half = reset_disturbed(b, START, END, PushResetConfig(keep=0.5, region="corridor"))
    np.testing.assert_allclose(half.beta[region], 1.0 + 0.5 * (b.beta[region] - 1.0),
                               rtol=1e-6)
    # Kept evidence keeps the side of 0.5 each voxel was on.
    assert ((half.p_occupied() > 0.5) == (b.p_occupied() > 0.5)).all()
    same = reset_disturbed(b, START, END, PushResetConfig(keep=1.0))  # Whole map, all kept.
    np.testing.assert_array_equal(same.alpha, b.alpha)


@pytest.mark.parametrize("field, value", [("keep", -0.1), ("keep", 1.5), ("reach", -0.01),
                                          ("half_width", float("nan")), ("region", "room"),
                                          ("rule", "keep")])
def test_bad_config_is_refused(field, value):
    with pytest.raises(MsdmError, match=f"push_reset.{field}"):
        PushResetConfig(**{field: value}).validate()


def test_a_push_without_length_is_refused():
    with pytest.raises(MsdmError, match="no length"):
        disturbed_columns(GRID, START, START, PushResetConfig())
