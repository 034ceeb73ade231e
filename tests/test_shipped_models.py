"""The shipped weights load safely, match their model cards and stay small, and the shipped
v_o does not fill an occluder row's shadow with occupancy as views accumulate."""

import json
from pathlib import Path

import pytest

from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.push_model import PushModel
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.mapping.metrics import occupancy_iou
from msdm_drake.mapping.naive_update import observation_evidence
from msdm_drake.scene.scene_file import load_scene
from msdm_drake.scene.station import ShelfStation

MODELS = Path(__file__).parents[1] / "models"


@pytest.mark.parametrize("name, evidential", [("completion", True), ("completion_plain", False),
                                             ("completion_pushed", True)])
def test_completion_weights(name, evidential):
    model = CompletionModel.load(MODELS / f"{name}.pt", VoxelGrid(0.01))
    assert model.evidential is evidential
    card = json.loads((MODELS / f"{name}.json").read_text())
    assert card["data"]["train_scenes"] > 0 and "val_occ_iou" in card["metrics"]


def test_push_weights():
    PushModel.load(MODELS / "push.pt", VoxelGrid(0.01))
    card = json.loads((MODELS / "push.json").read_text())
    assert "val_baseline_occ_iou" in card["metrics"]


@pytest.mark.parametrize("path", sorted(MODELS.glob("*.pt")), ids=lambda p: p.name)
def test_weights_are_small(path):
    assert path.stat().st_size <= 25 * 2**20


@pytest.mark.parametrize("name", ["completion", "completion_pushed"])
def test_shipped_v_o_keeps_an_occluder_rows_shadow_open_over_ten_views(name):
    """hc_00_wall seen from the views msm once chose there, low ones among them. The v_o before
    the shipped one called 2565 voxels behind the back row occupied after these 10 views (56 %
    of the objects' volume; IoU 0.89 after 3 views, 0.61 after 10); the shipped one about 250
    (the candidate trained on pushed scenes too, ``completion_pushed``, is held to the same)."""
    grid = VoxelGrid(0.01)
    scene = load_scene(Path(__file__).parents[1] / "experiments" / "scenes" / "handcrafted"
                       / "hc_00_wall.yaml")
    station = ShelfStation(scene)
    truth = ground_truth(scene, grid).occupancy > 0
    model = CompletionModel.load(MODELS / f"{name}.pt", grid)
    belief, ious = Belief.prior(grid), []
    for view in (16, 12, 14, 3, 17, 15, 30, 32, 4, 1):
        belief = model.update(belief, observation_evidence(grid, station.renderer.observe(view)))
        ious.append(occupancy_iou(belief.p_occupied(), truth))
    wrongly_occupied = (belief.p_occupied() > 0.5) & ~truth
    assert wrongly_occupied.sum() <= 0.15 * truth.sum()
    assert ious[-1] >= ious[2] - 0.03
