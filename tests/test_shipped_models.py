"""The shipped weights load safely, match their model cards and stay small."""

import json
from pathlib import Path

import pytest

from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.push_model import PushModel
from msdm_drake.mapping.grid import VoxelGrid

MODELS = Path(__file__).parents[1] / "models"


@pytest.mark.parametrize("name, evidential", [("completion", True), ("completion_plain", False)])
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
