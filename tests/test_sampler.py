"""Scene sampler (random, structured) and physical settling."""

import numpy as np
import pytest

from msdm_drake.errors import MsdmError
from msdm_drake.scene import settle
from msdm_drake.scene.catalog import DEFAULT_CATALOG
from msdm_drake.scene.sampler import (
    CLASS_FAMILIES,
    SamplerConfig,
    board_area,
    footprint_cover,
    load_sampler_config,
    sample_scene,
)
from msdm_drake.scene.scene_file import Scene, SceneObject
from msdm_drake.scene.scene_geometry import find_geometry_problems, object_bounds_S
from msdm_drake.scene.settle import SettleConfig, sample_settled_scene, settle_scene

KINDS = ("random", "structured")


def _height(obj: SceneObject) -> float:
    return DEFAULT_CATALOG.by_name(obj.class_name).height(obj.scale)


def _unsupported(scene: Scene, tol: float = 0.003) -> list[int]:
    """Objects whose bottom is neither on the board nor on top of another object."""
    bounds = [object_bounds_S(o) for o in scene.objects]
    out = []
    for i, (lo, _) in enumerate(bounds):
        if lo[2] < tol:
            continue
        below = [j for j, (lo_j, hi_j) in enumerate(bounds) if j != i
                 and np.all(lo_j[:2] < bounds[i][1][:2]) and np.all(hi_j[:2] > lo[:2])
                 and abs(hi_j[2] - lo[2]) < tol]
        if not below:
            out.append(i)
    return out


@pytest.mark.parametrize("kind", KINDS)
def test_same_seed_same_scene_and_different_seeds_differ(kind):
    assert sample_scene(kind, 7) == sample_scene(kind, 7)
    assert sample_scene(kind, 7) != sample_scene(kind, 8)
    assert sample_settled_scene(kind, 3, 6) == sample_settled_scene(kind, 3, 6)


@pytest.mark.parametrize("kind", KINDS)
def test_sampled_scenes_are_valid_with_1_to_n_objects(kind):
    for seed in range(25):
        scene = sample_scene(kind, seed)
        assert 1 <= len(scene.objects) <= 15
        assert find_geometry_problems(scene) == []
    assert len(sample_scene(kind, 0, n_objects=1).objects) == 1
    assert 1 <= len(sample_scene(kind, 0, n_objects=4).objects) <= 4
    config = SamplerConfig(min_objects=2, max_objects=3)
    assert all(len(sample_scene(kind, s, config=config).objects) <= 3 for s in range(10))


@pytest.mark.parametrize("kind", KINDS)
def test_settled_scenes_are_valid_and_resting(kind):
    for seed in range(3):
        sampled = sample_scene(kind, seed, 15)
        result = settle_scene(sampled)
        assert 1 <= len(result.scene.objects) == len(result.kept) <= 15
        assert sorted(result.kept + tuple(r.index for r in result.removed)) == list(
            range(len(sampled.objects)))
        assert find_geometry_problems(result.scene) == []
        assert _unsupported(result.scene) == []
        assert result.scene.name == sampled.name


def test_random_scenes_use_many_classes_yaws_and_lying_objects():
    scenes = [sample_scene("random", s, 15, SamplerConfig(lying_probability=1.0))
              for s in range(5)]
    objects = [o for s in scenes for o in s.objects]
    assert len({o.class_name for o in objects}) >= 10
    assert np.std([o.rpy_deg[2] for o in objects]) > 60
    lying = [o for o in objects
             if abs(abs(o.rpy_deg[0]) - 90) < 1 or abs(abs(o.rpy_deg[1]) - 90) < 1]
    assert len(lying) > len(objects) / 3
    for o in lying:
        assert object_bounds_S(o)[0][2] == pytest.approx(0.0, abs=1e-6)
    result = settle_scene(scenes[0])
    assert find_geometry_problems(result.scene) == []
    assert _unsupported(result.scene) == []


def test_class_weights_select_classes():
    weights = {c.name: 0.0 for c in DEFAULT_CATALOG.classes} | {"mug": 1.0, "chips_can": 2.0}
    for kind in KINDS:
        scene = sample_scene(kind, 1, 10, SamplerConfig(class_weights=weights))
        assert {o.class_name for o in scene.objects} <= {"mug", "chips_can"}


def _aligned_same_class_neighbour(scene: Scene, i: int) -> bool:
    a = scene.objects[i]
    for j, b in enumerate(scene.objects):
        if j == i or b.class_name != a.class_name or abs(a.rpy_deg[2] - b.rpy_deg[2]) > 5:
            continue
        dx, dy = abs(a.xyz[0] - b.xyz[0]), abs(a.xyz[1] - b.xyz[1])
        if (dy < 0.008 and dx < 0.25) or (dx < 0.008 and dy < 0.4):
            return True
    return False


def test_structured_scenes_have_rows_and_columns_of_one_class_facing_front():
    fractions, class_counts = [], []
    for seed in range(20):
        scene = sample_scene("structured", seed, 15)
        for o in scene.objects:
            assert o.rpy_deg[:2] == (0.0, 0.0)
            assert min(abs(o.rpy_deg[2]), abs(o.rpy_deg[2] - 90)) <= 2.0 + 1e-9
        fractions.append(np.mean([_aligned_same_class_neighbour(scene, i)
                                  for i in range(len(scene.objects))]))
        class_counts.append(len({o.class_name for o in scene.objects}))
    assert np.mean(fractions) > 0.8
    assert np.mean(class_counts) >= 2.5


@pytest.mark.parametrize("tall_behind", [0.0, 1.0])
def test_structured_tall_behind_short_rule(tall_behind):
    config = SamplerConfig(two_block_probability=1.0, tall_behind_probability=tall_behind,
                           gap_probability=0.0)
    pairs = 0
    for seed in range(20):
        scene = sample_scene("structured", seed, 12, config)
        for a in scene.objects:
            for b in scene.objects:
                if a.class_name == b.class_name or a.xyz[1] <= b.xyz[1] + 0.01:
                    continue
                (alo, ahi), (blo, bhi) = object_bounds_S(a), object_bounds_S(b)
                if min(ahi[0], bhi[0]) - max(alo[0], blo[0]) < 0.01:
                    continue  # not one behind the other
                pairs += 1
                back_taller = _height(a) >= _height(b)
                assert back_taller == (tall_behind == 1.0) or _height(a) == _height(b)
    assert pairs > 10


def test_structured_neighbouring_groups_favour_one_family():
    same = total = 0
    for seed in range(30):
        scene = sample_scene("structured", seed, 15, SamplerConfig(two_block_probability=0.0))
        order = sorted(scene.objects, key=lambda o: o.xyz[0])
        groups = [o.class_name for k, o in enumerate(order)
                  if k == 0 or o.class_name != order[k - 1].class_name]
        for a, b in zip(groups, groups[1:]):
            total += 1
            same += CLASS_FAMILIES[a] == CLASS_FAMILIES[b]
    assert total > 20 and same / total > 0.4


def test_sampler_config_loads_from_yaml_and_is_validated(tmp_path):
    path = tmp_path / "sampler.yaml"
    path.write_text("kind: structured\nmax_objects: 8\nclass_weights: {mug: 3.0}\n")
    config = load_sampler_config(path)
    assert config == SamplerConfig(kind="structured", max_objects=8, class_weights={"mug": 3.0})
    assert sample_scene(None, 0, config=config).name == "structured_0"
    for text, what in [("colour: red\n", "colour"), ("kind: messy\n", "kind"),
                       ("class_weights: {spam: 1.0}\n", "spam"),
                       ("max_objects: 0\n", "min_objects"),
                       ("gap_probability: 2.0\n", "gap_probability"), ("max_objects: many\n", "")]:
        path.write_text(text)
        with pytest.raises(MsdmError, match=str(path)) as e:
            load_sampler_config(path)
        assert what in str(e.value)
    with pytest.raises(MsdmError, match="unknown scene kind"):
        sample_scene("messy", 0)
    with pytest.raises(MsdmError, match="n_objects"):
        sample_scene("random", 0, n_objects=0)


def test_object_that_falls_off_is_removed_and_reported():
    scene = Scene((
        SceneObject("wood_block", (-0.2, 0.2, 0.0)),
        SceneObject("tomato_soup_can", (0.1, -0.02, 0.0)),  # centre of mass beyond the edge
        SceneObject("sugar_box", (0.2, 0.2, 0.0), (0.0, 0.0, 30.0)),
    ), "edge")
    result = settle_scene(scene)
    assert [(r.index, r.object.class_name) for r in result.removed] == [(1, "tomato_soup_can")]
    assert "fell off the shelf" in result.removed[0].reason
    assert result.kept == (0, 2)
    assert [o.class_name for o in result.scene.objects] == ["wood_block", "sugar_box"]
    assert result.scene.name == "edge"
    assert np.allclose(result.scene.objects[1].xyz, (0.2, 0.2, 0.0), atol=0.002)
    assert result.scene.objects[1].rpy_deg[2] == pytest.approx(30.0, abs=0.5)
    assert find_geometry_problems(result.scene) == []


def test_stacked_object_stays_supported():
    scene = Scene((SceneObject("wood_block", (0.0, 0.2, 0.0)),
                   SceneObject("tuna_fish_can", (0.0, 0.2, 0.2))))
    result = settle_scene(scene)
    assert result.removed == ()
    top = result.scene.objects[1]
    assert object_bounds_S(top)[0][2] == pytest.approx(0.2, abs=0.002)
    assert _unsupported(result.scene) == []


def test_object_still_moving_at_the_end_is_removed():
    scene = Scene((SceneObject("mug", (0.0, 0.2, 0.0)),))
    config = SettleConfig(drop_height=0.05, max_time=0.02, min_time=0.02, check_interval=0.02,
                          max_rounds=1)
    result = settle_scene(scene, config)
    assert result.scene.objects == ()
    assert "still moving" in result.removed[0].reason


def test_interpenetrating_objects_lose_the_higher_one(monkeypatch):
    def no_physics(scene, config, catalog, clear_height):
        return scene, np.zeros(len(scene.objects), dtype=bool), 0.0

    monkeypatch.setattr(settle, "_simulate", no_physics)
    scene = Scene((SceneObject("wood_block", (0.0, 0.2, 0.01)),
                   SceneObject("wood_block", (0.03, 0.2, 0.0)),
                   SceneObject("mug", (0.25, 0.2, 0.0))))
    result = settle_scene(scene)
    assert [r.index for r in result.removed] == [0]
    assert "interpenetrated object 1 (wood_block)" in result.removed[0].reason
    assert result.kept == (1, 2)


# Dense and hard scenes: the authors' density rule.


@pytest.mark.parametrize("kind", ("dense", "hard"))
def test_dense_scenes_cover_the_drawn_share_of_the_board(kind):
    config = SamplerConfig()
    for seed in range(4):
        scene = sample_scene(kind, seed)
        again = sample_scene(kind, seed)
        assert scene == again and scene.name == f"{kind}_{seed}"
        assert not find_geometry_problems(scene)
        assert all(o.rpy_deg[:2] == (0.0, 0.0) for o in scene.objects)  # Upright.
        cover = footprint_cover(scene)
        full = len(scene.objects) == config.dense_max_objects
        assert cover >= config.dense_cover[0] or full, (seed, cover, len(scene.objects))
        # The last object placed may overshoot the drawn share by its own footprint only.
        assert cover < config.dense_cover[1] + 0.03
    assert board_area() == pytest.approx(0.8 * 0.4)
    assert len(sample_scene("dense", 0, n_objects=3).objects) > 3  # The cover decides.


def test_hard_scenes_stand_the_tall_objects_in_front():
    config = SamplerConfig()
    for seed in range(4):
        for obj in sample_scene("hard", seed).objects:
            lo, hi = object_bounds_S(obj)
            if _height(obj) >= config.hard_tall_height:
                assert hi[1] <= 0.2 + 1e-9, obj
            else:
                assert lo[1] >= 0.2 - 1e-9, obj


def test_a_dense_scene_settles_valid():
    result = sample_settled_scene("hard", 1)
    assert len(result.scene.objects) >= 15
    assert not find_geometry_problems(result.scene)


@pytest.mark.parametrize("changes, problem", [
    ({"dense_cover": [0.4, 0.3]}, "dense_cover"), ({"dense_cover": [0.3]}, "dense_cover"),
    ({"dense_cover": [0.0, 0.3]}, "dense_cover"), ({"dense_max_objects": 0}, "dense_max_objects"),
    ({"hard_tall_height": 0.0}, "hard_tall_height"),
])
def test_bad_dense_settings_are_refused(changes, problem):
    with pytest.raises(MsdmError, match=problem):
        sample_scene("dense", 0, config=SamplerConfig(**changes))
