"""The geometric push prior: the corridor's content moves by the push length past contact,
swept voxels become free, the rest of the belief is untouched."""

import numpy as np
import torch

from msdm_drake.learning.push_prior import KEEP, SWEPT_FREE, contact_gap, push_prior
from msdm_drake.mapping.grid import VoxelGrid

GRID = VoxelGrid(0.02)  # 40 x 20 x 20, x in [-0.4, 0.4], y in [0, 0.4]


def _axes(z=False):
    axes = [torch.tensor(a, dtype=torch.float32) for a in GRID.axis_centres()]
    return axes if z else axes[:2]


def _scene(box_j=(8, 11), box_i=(19, 21)):
    """Free everywhere, a confident box in columns x box_i, y box_j, z bins 0-5."""
    shape = (1,) + GRID.shape
    alpha, beta = torch.ones(shape), torch.full(shape, 20.0)
    alpha[0, box_i[0]:box_i[1], box_j[0]:box_j[1], :6] = 20.0
    beta[0, box_i[0]:box_i[1], box_j[0]:box_j[1], :6] = 1.0
    sem = torch.ones((1,) + GRID.shape[:2] + (15,))
    sem[0, box_i[0]:box_i[1], box_j[0]:box_j[1], 3] = 30.0
    return alpha, beta, sem


def _push(y0, y1, x=0.0, z=0.03):
    return (torch.tensor([[x, y0, z]], dtype=torch.float32),
            torch.tensor([[x, y1, z]], dtype=torch.float32))


def _occupied_rows(alpha, beta):
    p = (alpha / (alpha + beta))[0, 20, :, 2].numpy()
    return np.flatnonzero(p > 0.5)


def test_contact_gap_is_the_distance_to_the_first_occupied_column():
    alpha, beta, _ = _scene()                 # box rows y 8-10: centres 0.17-0.21 m
    start, end = _push(0.09, 0.21)
    p_column = (alpha / (alpha + beta)).amax(-1)
    gap = float(contact_gap(p_column, start, end, *_axes())[0])
    assert abs(gap - 0.075) <= 0.011        # the box's near face is at y = 0.16 m
    start, end = _push(0.01, 0.07)           # never reaches the box
    assert abs(float(contact_gap(p_column, start, end, *_axes())[0]) - 0.06) < 1e-6


def test_box_moves_by_the_push_length_past_contact():
    alpha, beta, sem = _scene()
    start, end = _push(0.09, 0.21)            # length 0.12 m, contact after ~0.08 m
    swept = torch.zeros_like(alpha)
    a, b, s = push_prior(alpha, beta, sem, swept, start, end, *_axes(z=True))
    rows = _occupied_rows(a, b)
    # Contact at the box's near face (y 0.16 m, gap 0.07 m): shift 0.05 m = 2.5 voxels.
    assert len(rows) == 3 and rows[0] - 8 in (2, 3) and np.all(np.diff(rows) == 1)
    assert s[0, 20, rows, 3].min() == 30.0 and s[0, 20, 8, 3] == 1.0
    # Columns outside the corridor keep their belief exactly.
    outside = torch.ones(GRID.shape[:2], dtype=torch.bool)
    outside[16:25] = False
    assert torch.equal(a[0][outside], alpha[0][outside])


def test_no_contact_moves_nothing_and_swept_voxels_become_free():
    alpha, beta, sem = _scene()
    start, end = _push(0.01, 0.07)
    swept = torch.zeros_like(alpha)
    swept[0, 20, 1:4, 1:3] = 1.0
    alpha[0, 20, 2, 1] = 6.0
    a, b, s = push_prior(alpha, beta, sem, swept, start, end, *_axes(z=True))
    assert np.array_equal(_occupied_rows(a, b), np.arange(8, 11))
    assert float(a[0, 20, 2, 1]) == 1.0 + KEEP * 5.0
    assert float(b[0, 20, 2, 1]) == 20.0 + SWEPT_FREE
    untouched = swept[0] < 0.5
    assert torch.equal(b[0][untouched], beta[0][untouched])
    assert torch.equal(s, sem)
