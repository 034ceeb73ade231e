"""``experiments/push_reveal.py``: what a push makes visible to, and hides from, every view."""

import numpy as np
from repo_scripts import load_script

from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.information_gain import DEFAULT_RAY_STRIDE
from msdm_drake.planning.policies import view_rays_for
from msdm_drake.scene.views import load_views

push_reveal = load_script("experiments/push_reveal.py")


def _arrays(pre: np.ndarray, post: np.ndarray) -> dict:
    return {"gt_occ_pre": pre.astype(np.uint8), "gt_occ_post": post.astype(np.uint8),
            "start": np.array([0.0, 0.02, 0.05], np.float32),
            "end": np.array([0.0, 0.12, 0.05], np.float32)}


def test_moving_a_wall_reveals_what_it_hid_and_putting_it_back_hides_it():
    grid = VoxelGrid(0.01)
    rays = view_rays_for(grid, load_views(), DEFAULT_RAY_STRIDE)
    walled = np.zeros(grid.shape, bool)
    walled[:, 10, :30] = True          # a wall across the shelf, 10 cm in, 30 cm high
    walled[35:45, 30:35, :5] = True    # a box behind it
    open_ = walled.copy()
    open_[:, 10, :30] = False
    opened = push_reveal.push_row(rays, grid.shape, _arrays(walled, open_))
    assert opened["revealed"] > 0 and opened["revealed_occupied"] > 0
    assert opened["hidden"] == 0 and opened["hidden_occupied"] == 0
    closed = push_reveal.push_row(rays, grid.shape, _arrays(open_, walled))
    assert closed["hidden"] == opened["revealed"]
    assert closed["revealed"] == 0
    assert closed["seen_occupied_before"] == opened["seen_occupied_after"] > 0
    assert (opened["occupied_before"], opened["occupied_after"]) == (walled.sum(), open_.sum())
    assert opened["angle_deg"] == 0.0 and abs(opened["length"] - 0.1) < 1e-6
