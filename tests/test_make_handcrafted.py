"""experiments/scenes/make_handcrafted.py: handcrafted scenes, their occluders spread apart."""

import pytest
from repo_scripts import load_script

from msdm_drake.scene.scene_file import Scene, SceneObject
from msdm_drake.scene.scene_geometry import find_geometry_problems

make = load_script("experiments/scenes/make_handcrafted.py")


def test_the_occluders_beside_the_hidden_object_move_away_from_it_and_nothing_else_moves():
    scene = Scene((SceneObject("tuna_fish_can", (0.0, 0.35, 0.0)),
                   SceneObject("cracker_box", (-0.1, 0.27, 0.0)),
                   SceneObject("cracker_box", (0.005, 0.27, 0.0)),   # in line: stays
                   SceneObject("cracker_box", (0.1, 0.27, 0.0)),
                   SceneObject("mug", (0.3, 0.1, 0.0))), "s")          # a distractor
    moved = make.spread_occluders(scene, occluders=3, spread=0.03)
    assert [o.xyz[0] for o in moved.objects] == pytest.approx([0.0, -0.13, 0.005, 0.13, 0.3])
    assert [o.xyz[1:] for o in moved.objects] == [o.xyz[1:] for o in scene.objects]


def test_a_spaced_candidate_is_a_valid_scene_with_wider_gaps_than_its_template():
    for seed in range(400000, 400050):
        scene = make.candidate(seed, "wall", 0.03)
        if scene is not None:
            break
    assert scene is not None and not find_geometry_problems(scene)
    plain = make.handcrafted_candidate(seed, "wall")[0]
    n = len(make.handcrafted_candidate(seed, "wall", distractors=0)[0].objects) - 1
    xs = sorted(abs(o.xyz[0] - plain.objects[0].xyz[0]) for o in plain.objects[1:n + 1])
    xs_spaced = sorted(abs(o.xyz[0] - scene.objects[0].xyz[0]) for o in scene.objects[1:n + 1])
    assert xs_spaced[-1] == pytest.approx(xs[-1] + 0.03)
    assert scene.objects[n + 1:] == plain.objects[n + 1:]  # the distractors stay


def test_without_a_spread_the_candidate_is_the_template_s_own():
    for seed in range(0, 20):
        drawn = make.handcrafted_candidate(seed, "corner")
        assert make.candidate(seed, "corner") == (None if drawn is None else drawn[0])
