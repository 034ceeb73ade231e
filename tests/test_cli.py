"""The command line: scene sample / check / views, and one-line errors with exit status 2."""

import errno
import json
import os
import pickle
import subprocess
from pathlib import Path

import pytest
from console import console_script

from msdm_drake.cli import main
from msdm_drake.errors import MsdmError
from msdm_drake.files import atomic_write, describe_os_error, write_text_atomic
from msdm_drake.learning.weights import CARD_FORMAT, card_path, sha256_of
from msdm_drake.scene.scene_file import Scene, SceneObject, save_scene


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
    hidden = [o["index"] for o in report["visible_pixels"] if o["pixels"] == 0]
    assert report["hidden_objects"] == hidden and 0.0 <= report["hidden_voxel_share"] <= 1.0


def test_scene_check_names_the_hidden_objects(capsys):
    wall = str(Path(__file__).parents[1] / "experiments" / "scenes" / "handcrafted"
               / "hc_00_wall.yaml")
    assert main(["scene", "check", wall, "--scenario-name", "tall_compartment"]) == 0
    out = capsys.readouterr().out
    assert "hidden from every view: 1 objects [0]" in out  # Its 36 views.
    assert main(["scene", "check", wall, "--json", "--scenario-name", "nope"]) == 2


def test_views_json(capsys):
    assert main(["views", "--json"]) == 0
    views = json.loads(capsys.readouterr().out)
    assert len(views) >= 30
    assert all(v["camera_xyz_S"][1] < 0 for v in views)  # in front of the opening


def test_the_authors_views_are_within_their_geometry(capsys):
    """At least 90 of the 300 array views reached, each 5-25 cm above the board (to the IK's
    position tolerance), level within 15° and turned at most ~55° (the authors' arrays)."""
    assert main(["views", "--json", "--scenario-name", "authors"]) == 0
    views = json.loads(capsys.readouterr().out)
    assert len(views) >= 90
    for v in views:
        assert 0.05 - 0.0035 <= v["camera_xyz_S"][2] <= 0.25 + 0.0035
        assert abs(v["pitch_deg"]) <= 15.0 and abs(v["yaw_deg"]) <= 56.0
    assert max(abs(v["yaw_deg"]) for v in views) > 45.0
    assert main(["views", "--scenario-name", "authors"]) == 0
    assert f"{len(views)} of 300 candidate views reachable" in capsys.readouterr().out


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


# Output paths are checked before any work, and a failed write leaves nothing behind.


def _no_work(monkeypatch, target: str) -> None:
    def refuse(*args, **kwargs):
        raise AssertionError(f"{target} ran before the output path was checked")

    monkeypatch.setattr(target, refuse)


def test_save_scene_into_a_file_fails_before_the_episode(tmp_path, capsys, monkeypatch):
    _no_work(monkeypatch, "msdm_drake.eval.episode.build_episode_diagram")
    scene = tmp_path / "scene.yaml"
    save_scene(Scene((SceneObject("master_chef_can", (0.0, 0.14, 0.0)),), "can"), scene)
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    assert main(["run", "--scene", str(scene), "--agent", "random", "--budget", "1", "--seed",
                 "0", "--save-scene", str(blocker / "after.yaml")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "a_file is a file, not a folder" in err


@pytest.mark.parametrize("argv, target", [
    (["scene", "sample", "--seed", "1", "--out", "{folder}"],
     "msdm_drake.scene.settle.sample_settled_scene"),
    (["report", "{results}", "--out", "{file}"], "msdm_drake.eval.report.make_report"),
    (["generate", "maps", "--scenes", "1", "--out", "{file}"],
     "msdm_drake.data.generate_maps.generate_maps"),
    (["train", "completion", "--data", "{folder}", "--out", "{folder}"],
     "msdm_drake.learning.train_completion.train_completion"),
])
def test_every_output_path_is_checked_first_and_nothing_is_left(tmp_path, capsys, monkeypatch,
                                                                argv, target):
    _no_work(monkeypatch, target)
    folder = tmp_path / "existing_folder"
    folder.mkdir()
    file = tmp_path / "C.log"
    file.write_text("a file\n")
    results = tmp_path / "r.jsonl"
    results.write_text("")
    values = {"folder": folder, "file": file, "results": results}
    assert main([a.format(**values) for a in argv]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err and "Errno" not in err, err
    assert ("is a folder; expected a file path" in err or "is a file; expected a folder" in err)
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["C.log", "existing_folder",
                                                           "r.jsonl"]


def test_a_failed_write_leaves_no_temporary_file(tmp_path):
    target = tmp_path / "out.txt"
    target.write_text("old")
    with pytest.raises(RuntimeError), atomic_write(target) as f:
        f.write("half of the new content")
        raise RuntimeError("disk full")
    assert target.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["out.txt"]
    with pytest.raises(MsdmError, match="is a folder"):
        write_text_atomic(tmp_path, "x")
    assert [p.name for p in tmp_path.iterdir()] == ["out.txt"]


def test_os_errors_name_the_path_and_what_was_expected():
    message = describe_os_error(FileExistsError(errno.EEXIST, "File exists", "C.log"))
    assert message == "C.log: exists and is not a folder"


# A weights file this package did not write: one line, and no advice to unpickle it.


def test_a_foreign_weights_file_is_one_line_that_says_what_to_do(tmp_path):
    weights = tmp_path / "foreign.pt"
    with open(weights, "wb") as f:
        pickle.dump({"model": "not ours"}, f, protocol=5)  # torch warns on protocol 5
    card_path(weights).write_text(json.dumps({"format": CARD_FORMAT, "weights_file": weights.name,
                                              "sha256": sha256_of(weights)}))
    scene = tmp_path / "scene.yaml"
    save_scene(Scene((SceneObject("master_chef_can", (0.0, 0.14, 0.0)),), "can"), scene)
    scenario = tmp_path / "episode.yaml"
    scenario.write_text(f"default:\n  voxel_size: 0.02\n  completion_weights: {weights}\n")
    result = subprocess.run([console_script(), "run", "--scene", str(scene), "--agent", "msm",
                             "--budget", "1", "--seed", "0", "--scenario-file", str(scenario)],
                            capture_output=True, text=True, timeout=240, cwd=tmp_path,
                            env={**os.environ, "OMP_NUM_THREADS": "1"})
    assert result.returncode == 2 and result.stderr.count("\n") == 1, result.stderr
    assert "foreign.pt is not a weights file msdm_drake wrote" in result.stderr
    assert "msdm train" in result.stderr and "models/" in result.stderr
    assert "weights_only" not in result.stderr and "Warning" not in result.stderr
