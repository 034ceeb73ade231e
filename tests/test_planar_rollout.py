"""The planar rollout of a push: what the gripper reaches moves along the push and shoves what
stands ahead of it, the columns an object leaves are vacated, low objects pass under."""

import numpy as np
import pymunk
import pytest
import torch

from msdm_drake.learning import planar_rollout
from msdm_drake.learning.planar_rollout import (
    belief_objects,
    object_blobs,
    rollout_push,
)
from msdm_drake.learning.push_prior import free_vacated, planar_push_prior
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.push_motion import PushMotionConfig

GRID = VoxelGrid(0.02)  # 40 x 20 x 20, x in [-0.4, 0.4], y in [0, 0.4]; column 20 at x 0.01
K = 15


def _scene(*boxes):
    """p(occupied) and class probabilities of confident boxes ``(i0, i1, j0, j1, z1, cls)``
    (columns [i0, i1) x [j0, j1), z bins [0, z1)) in free space."""
    p = np.full(GRID.shape, 0.05)
    sem = np.zeros(GRID.shape[:2] + (K,))
    sem[..., 0] = 1.0
    for i0, i1, j0, j1, z1, cls in boxes:
        p[i0:i1, j0:j1, :z1] = 0.95
        sem[i0:i1, j0:j1] = 0.0
        sem[i0:i1, j0:j1, cls] = 1.0
    return p, sem


def _rollout(p, sem, start, end, grid):
    return rollout_push(belief_objects(p, sem, grid), start, end, grid).field


def _push(y0, y1, x=0.01, z=0.05):
    return np.array([x, y0, z]), np.array([x, y1, z])


def test_objects_are_cut_by_class():
    p, sem = _scene((18, 22, 8, 11, 6, 3), (18, 22, 11, 14, 6, 5), (30, 33, 5, 8, 6, 5))
    labels, n = object_blobs(p, sem)
    assert n == 3
    assert len(np.unique(labels[18:22, 8:14])) == 2  # touching, but of two classes
    assert (labels == 0).sum() == 40 * 20 - 4 * 6 - 9


def test_an_object_is_one_body_outlined_by_its_border_runs():
    # Two touching objects of two classes in the same rows: each keeps its own runs.
    p, sem = _scene((18, 22, 8, 11, 6, 3), (22, 24, 8, 11, 3, 5))
    objects = belief_objects(p, sem, GRID)
    big = objects.objects[int(objects.labels[18, 8])]
    small = objects.objects[int(objects.labels[22, 8])]
    assert big.mass == 4 * 3 * 6 and small.mass == 2 * 3 * 3
    assert sorted(map(tuple, big.cells)) == [(i, j) for i in range(18, 22) for j in range(8, 11)]
    assert np.allclose(big.centre, [0.0, 19.0])        # cm: x 0.00, y 0.19 m
    assert abs(big.top - 0.11) < 1e-9 and abs(small.top - 0.05) < 1e-9
    # 4 x 3 cells: full first and last rows, the two end cells of the middle row.
    assert len(big.boxes) == 4 and len(small.boxes) == 3
    xs = sorted({round(x, 6) for corners in big.boxes for x, _ in corners})
    half = 0.5 * 2.0 * 0.92                              # cm: a cell's half width, shrunk
    assert np.isclose(xs[0], -3.0 - half) and np.isclose(xs[-1], 3.0 + half)


def test_a_box_in_front_of_the_fingers_moves_along_the_push_and_vacates_behind():
    p, sem = _scene((18, 22, 8, 11, 6, 3))          # near face at y = 0.16 m
    start, end = _push(0.09, 0.21)                   # 5 cm past contact
    field = _rollout(p, sem, start, end, GRID)
    new = np.abs(field.displacement).sum(-1) > 0
    assert new.sum() >= 8
    dx, dy = field.displacement[new].mean(0)
    assert abs(dx) < 0.01 and 0.035 <= dy <= 0.06
    assert not field.known[18:22, 8].any()           # the box's back row is left
    assert field.known[:16].all() and field.known[24:].all()


def test_a_push_that_meets_nothing_moves_nothing():
    p, sem = _scene((18, 22, 8, 11, 6, 3))
    field = _rollout(p, sem, *_push(0.02, 0.1), GRID)
    assert not field.displacement.any() and field.known.all()


def test_the_box_ahead_is_shoved_by_the_box_the_fingers_push():
    p, sem = _scene((18, 22, 8, 11, 6, 3), (18, 22, 11, 14, 6, 5))
    field = _rollout(p, sem, *_push(0.09, 0.21), GRID)
    labels, _ = object_blobs(p, sem)
    moved = np.abs(field.displacement[..., 1]) > 0.02
    assert moved[18:22, 15:17].any()                  # the second box's new front rows
    # Only the first box's back rows are left empty: the first box fills the second's.
    assert set(np.unique(labels[~field.known])) == {labels[20, 9]}


def test_the_rollout_names_the_pushed_row_as_moved_and_not_the_box_aside():
    p, sem = _scene((18, 22, 8, 11, 6, 3), (18, 22, 11, 14, 6, 5), (30, 33, 8, 11, 6, 5))
    objects = belief_objects(p, sem, GRID)
    labels = objects.labels
    row = rollout_push(objects, *_push(0.09, 0.21), GRID)
    assert row.moved == {labels[20, 9], labels[20, 12]}
    # The columns the row covers before and after, not the box aside.
    assert row.moved_columns[18:22, 8:14].all() and row.moved_columns[18:22, 14].any()
    assert not row.moved_columns[30:33].any() and not row.moved_columns[:16].any()
    nothing = rollout_push(objects, *_push(0.02, 0.1), GRID)
    assert nothing.moved == frozenset() and not nothing.moved_columns.any()


def test_an_object_below_the_gripper_is_passed_over():
    p, sem = _scene((18, 22, 8, 11, 1, 3))           # 2 cm tall; the gripper's underside
    field = _rollout(p, sem, *_push(0.09, 0.21, z=0.07), GRID)  # is 3.25 cm up
    assert not field.displacement.any() and field.known.all()


def test_the_planar_prior_moves_the_box_and_frees_what_it_left():
    p, sem = _scene((18, 22, 8, 11, 6, 3))
    alpha = torch.as_tensor(1 + 20 * p, dtype=torch.float32)[None]
    beta = torch.as_tensor(1 + 20 * (1 - p), dtype=torch.float32)[None]
    sem_alpha = torch.as_tensor(1 + 20 * sem, dtype=torch.float32)[None]
    start, end = (torch.as_tensor(v, dtype=torch.float32)[None] for v in _push(0.09, 0.21))
    swept = torch.zeros_like(alpha)
    a, b, s = planar_push_prior(alpha, beta, sem_alpha, swept, start, end, GRID)
    rows = np.flatnonzero((a / (a + b))[0, 20, :, 2].numpy() > 0.5)
    assert len(rows) == 3 and rows[0] - 8 in (2, 3)
    left = rows[0] - 1
    assert float(a[0, 20, left, 0]) == 1.0
    assert float(b[0, 20, left, 0]) == float(alpha[0, 20, left, 0] + beta[0, 20, left, 0] - 1)
    assert int(s[0, 20, left].argmax()) == 0 and int(s[0, 20, rows[0]].argmax()) == 3
    assert torch.allclose(s.sum(-1), sem_alpha.sum(-1))
    assert torch.equal(a[0, :16], alpha[0, :16]) and torch.equal(b[0, 24:], beta[0, 24:])


def test_the_planar_prior_uses_a_rollout_made_already_and_rolls_out_the_others():
    p, sem = _scene((18, 22, 8, 11, 6, 3))
    alpha = torch.as_tensor(1 + 20 * p, dtype=torch.float32)[None].expand(2, *p.shape)
    beta = torch.as_tensor(1 + 20 * (1 - p), dtype=torch.float32)[None].expand(2, *p.shape)
    sem_alpha = torch.as_tensor(1 + 20 * sem, dtype=torch.float32)[None].expand(2, *sem.shape)
    pushes = [_push(0.09, 0.21), _push(0.09, 0.15)]
    start, end = (torch.as_tensor(np.stack(v), dtype=torch.float32) for v in zip(*pushes))
    swept = torch.zeros_like(alpha)
    rolled = planar_push_prior(alpha, beta, sem_alpha, swept, start, end, GRID)
    first = _rollout(p, sem, *pushes[0], GRID)
    reused = planar_push_prior(alpha, beta, sem_alpha, swept, start, end, GRID, (first, None))
    assert all(torch.equal(x, y) for x, y in zip(rolled, reused))
    # A given field is used as it is: the box left where it stood, vacated.
    still = planar_push_prior(alpha, beta, sem_alpha, swept, start, end, GRID,
                              (_rollout(p, sem, *_push(0.02, 0.1), GRID), None))
    assert torch.equal(still[0][0], alpha[0]) and not torch.equal(rolled[0][0], alpha[0])


def test_free_vacated_touches_only_the_unknown_columns():
    alpha, beta = torch.rand(1, 4, 3, 2) + 1, torch.rand(1, 4, 3, 2) + 1
    sem = torch.rand(1, 4, 3, K) + 1
    known = torch.ones(1, 4, 3, dtype=torch.bool)
    known[0, 1, 2] = False
    a, b, s = free_vacated(alpha, beta, sem, known)
    assert torch.equal(a[known], alpha[known]) and torch.equal(s[known], sem[known])
    assert torch.all(a[0, 1, 2] == 1)
    assert torch.allclose(b[0, 1, 2], alpha[0, 1, 2] + beta[0, 1, 2] - 1)
    assert torch.allclose(s[0, 1, 2, 1:], torch.ones(K - 1))


def test_a_box_against_the_back_wall_stops_the_gripper():
    p, sem = _scene((18, 22, 17, 20, 6, 3))          # back face at the wall, y = 0.40 m
    field = _rollout(p, sem, *_push(0.2, 0.38), GRID)   # 4 cm into the box
    assert np.abs(field.displacement[..., 1]).max() <= 0.01
    assert field.known.sum() >= 40 * 20 - 3           # nothing vanishes into the wall


def test_the_gripper_moves_at_the_executed_push_speeds():
    """On an empty shelf the gripper enters at 20 cm/s and pushes at 10 cm/s: the speeds of
    the planned pushes that made v_a's data (``PushMotionConfig``'s defaults)."""
    space = pymunk.Space()
    positions = []
    step = space.step

    def traced_step(dt):
        step(dt)
        pusher, = (b for b in space.bodies if b.body_type == pymunk.Body.DYNAMIC)
        positions.append(pusher.position.y)

    space.step = traced_step
    waypoints = (np.array([0.0, 0.0]), np.array([0.0, 0.1]), np.array([0.0, 0.2]))
    planar_rollout._push(space, 1.0, waypoints)
    y = np.array(positions)  # cm
    speed = np.diff(y) / planar_rollout.TIME_STEP  # cm/s
    entering = speed[(y[1:] > 2.0) & (y[1:] < 9.0)]
    pushing = speed[(y[1:] > 12.0) & (y[1:] < 19.0)]
    assert np.median(entering) == pytest.approx(100.0 * PushMotionConfig().entry_speed, rel=0.15)
    assert np.median(pushing) == pytest.approx(100.0 * PushMotionConfig().push_speed, rel=0.05)
    assert y[-1] == pytest.approx(20.0, abs=0.2)