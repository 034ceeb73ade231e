"""``msdm diagram``: the episode Diagram's Graphviz text and its rendering (random agent, no
weights; a 2 cm grid and a two-object scene)."""

import shutil

import pytest

from msdm_drake.cli import main
from msdm_drake.errors import MsdmError
from msdm_drake.eval.episode import make_agent
from msdm_drake.scene.scene_file import Scene, SceneObject, save_scene
from msdm_drake.systems import diagram_picture
from msdm_drake.systems.diagram_picture import episode_graphviz, render_graphviz
from msdm_drake.systems.episode_diagram import EpisodeConfig

SCENE = Scene((SceneObject("master_chef_can", (0.0, 0.14, 0.0)),
               SceneObject("cracker_box", (-0.2, 0.2, 0.0), (0, 0, 10))), "can_and_box")
HAS_DOT = shutil.which("dot") is not None
NO_DOT = "Graphviz's `dot` is not installed (apt-get install graphviz); SVG rendering not tested"


@pytest.fixture(scope="module")
def dot_sources() -> dict[int, str]:
    config = EpisodeConfig(voxel_size=0.02)
    policy, completion = make_agent("random", config)
    return {depth: episode_graphviz(SCENE, policy, config, completion, max_depth=depth)
            for depth in (1, 2)}


def test_dot_names_the_systems_and_ports(dot_sources):
    source = dot_sources[1]
    assert source.lstrip().startswith("digraph")
    for name in ("msdm_episode", "shelf_station", "belief", "planner"):
        assert f"name={name}" in source
    for port in ("depth_image", "label_image", "X_WC", "action_count", "ur5.desired_state"):
        assert port in source
    assert "name=plant" not in source  # Depth 1 keeps the station closed.
    for name in ("plant", "scene_graph", "rgbd_sensor_wrist_camera"):
        assert f"name={name}" in dot_sources[2]


@pytest.mark.skipif(not HAS_DOT, reason=NO_DOT)
def test_renders_svg(dot_sources, tmp_path):
    out = render_graphviz(dot_sources[1], tmp_path / "sub" / "episode.svg")
    text = out.read_text()
    assert text.lstrip().startswith("<?xml") and "<svg" in text
    assert "name=shelf_station" in text and "name=planner" in text
    assert not list(out.parent.glob(".*.tmp"))


def test_dot_output_needs_no_graphviz(dot_sources, tmp_path, monkeypatch):
    monkeypatch.setattr(diagram_picture.shutil, "which", lambda name: None)
    out = render_graphviz(dot_sources[1], tmp_path / "episode.dot")
    assert out.read_text() == dot_sources[1]


def test_missing_dot_is_one_line_error(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(diagram_picture.shutil, "which", lambda name: None)
    with pytest.raises(MsdmError, match="install graphviz"):
        render_graphviz("digraph {}", tmp_path / "x.svg")
    assert main(["diagram", "--out", str(tmp_path / "x.svg")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "install graphviz" in err and "apt-get" in err
    assert not (tmp_path / "x.svg").exists()


def test_bad_arguments(tmp_path, capsys):
    assert main(["diagram", "--out", str(tmp_path / "x.txt")]) == 2
    assert "unknown picture format" in capsys.readouterr().err
    with pytest.raises(MsdmError, match="depth"):
        episode_graphviz(SCENE, None, EpisodeConfig(), max_depth=0)


def test_cli_writes_the_dot_text(tmp_path, capsys):
    scene = tmp_path / "scene.yaml"
    save_scene(SCENE, scene)
    config = tmp_path / "episode.yaml"
    config.write_text("coarse:\n  voxel_size: 0.02\n")
    out = tmp_path / "episode.dot"
    assert main(["diagram", "--scene", str(scene), "--scenario-file", str(config),
                 "--scenario-name", "coarse",
                 "--out", str(out)]) == 0
    assert "name=shelf_station" in out.read_text()
    assert str(out) in capsys.readouterr().out
