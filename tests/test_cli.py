"""The command line: scene sample / check / views, and one-line errors with exit status 2."""

import json

import pytest

from msdm_drake.cli import main


def test_sample_then_check_json(tmp_path, capsys):
    out = tmp_path / "scene.yaml"
    assert main(["scene", "sample", "--kind", "structured", "--seed", "4", "--objects", "6",
                 "--out", str(out)]) == 0
    capsys.readouterr()
    assert main(["scene", "check", str(out), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["valid"] and 1 <= report["objects"] <= 6
    assert report["occupied_voxels"] > 0 and report["views"] >= 30
    assert len(report["visible_pixels"]) == report["objects"]
    assert any(o["pixels"] > 0 for o in report["visible_pixels"])


def test_views_json(capsys):
    assert main(["views", "--json"]) == 0
    views = json.loads(capsys.readouterr().out)
    assert len(views) >= 30
    assert all(v["camera_xyz_S"][1] < 0 for v in views)  # in front of the opening


@pytest.mark.parametrize("text", ["format: msdm-scene/2\nobjects: []\n",
                                  "format: msdm-scene/1\nobjects:\n  - class: teapot\n"
                                  "    xyz: [0, 0.1, 0]\n",
                                  "objects: [\n"])
def test_bad_scene_is_one_line_exit_2(tmp_path, capsys, text):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    assert main(["scene", "check", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(path) in err and "Traceback" not in err


def test_usage_error_exit_2(capsys):
    with pytest.raises(SystemExit) as e:
        main(["scene", "sample", "--kind", "nope", "--seed", "1", "--out", "x.yaml"])
    assert e.value.code == 2
    assert capsys.readouterr().err.count("\n") == 1


def test_an_unwritable_output_is_one_line_exit_2(tmp_path, capsys):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    out = blocker / "scene.yaml"  # its folder would have to be a file
    assert main(["scene", "sample", "--seed", "1", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "a_file" in err and "Traceback" not in err
