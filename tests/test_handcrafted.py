"""The handcrafted set: in every file some object is invisible from every candidate view."""

from pathlib import Path

import pytest

from msdm_drake.eval.scene_check import visible_pixels
from msdm_drake.scene.scene_file import load_scene
from msdm_drake.scene.station import ShelfStation

FILES = sorted((Path(__file__).parents[1] / "experiments/scenes/handcrafted").glob("*.yaml"))


@pytest.fixture(scope="module")
def station():
    return ShelfStation(label_mode="object")


def test_there_are_26_handcrafted_scenes():
    assert len(FILES) == 26


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_some_object_is_invisible_from_every_view(path, station):
    scene = load_scene(path)
    pixels = visible_pixels(scene, station=station)
    assert len(station.views) >= 30
    assert pixels.min() == 0, f"every object of {path.name} is seen: {pixels.tolist()}"
    assert pixels.max() > 0  # the occluders themselves are seen
