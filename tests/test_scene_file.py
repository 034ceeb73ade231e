"""Scene files: every problem of ``load_scene`` is an MsdmError naming the file and the object."""

import math

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from msdm_drake.errors import MsdmError
from msdm_drake.scene.sampler import sample_scene
from msdm_drake.scene.scene_file import Scene, SceneObject, load_scene, save_scene
from msdm_drake.scene.settle import settle_scene

VALID = {
    "format": "msdm-scene/1",
    "name": "three",
    "objects": [
        {"class": "cracker_box", "xyz": [-0.2, 0.2, 0.0], "rpy_deg": [0, 0, 15], "scale": 1.0},
        {"class": "mug", "xyz": [0.0, 0.1, 0.0]},
        {"class": "tomato_soup_can", "xyz": [0.2, 0.3, 0.0], "rpy_deg": [0, 0, -40],
         "scale": 0.9},
    ],
}


def _write(tmp_path, text: str | bytes, name="scene.yaml"):
    path = tmp_path / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text, encoding="utf-8")
    return path


def _with(obj_index: int, **changes) -> str:
    data = yaml.safe_load(yaml.safe_dump(VALID))
    data["objects"][obj_index].update(changes)
    return yaml.safe_dump(data)


def _same_scene(a: Scene, b: Scene):
    assert a.name == b.name
    assert [o.class_name for o in a.objects] == [o.class_name for o in b.objects]
    for p, q in zip(a.objects, b.objects):
        assert np.allclose(p.xyz, q.xyz, atol=1e-4)
        assert p.scale == pytest.approx(q.scale, abs=1e-4)
        R = p.X_SO.rotation().inverse().multiply(q.X_SO.rotation())
        assert abs(R.ToAngleAxis().angle()) < np.deg2rad(0.02)


def test_valid_file_loads(tmp_path):
    scene = load_scene(_write(tmp_path, yaml.safe_dump(VALID)))
    assert scene.name == "three"
    assert scene.objects[1] == SceneObject("mug", (0.0, 0.1, 0.0), (0.0, 0.0, 0.0), 1.0)
    assert scene.objects[2].scale == 0.9


def test_round_trip_of_sampled_and_settled_scenes(tmp_path):
    for kind in ("random", "structured"):
        sampled = sample_scene(kind, 5, 10)
        settled = settle_scene(sampled).scene
        for scene in (sampled, settled):
            path = tmp_path / f"{kind}.yaml"
            save_scene(scene, path)
            loaded = load_scene(path)
            _same_scene(scene, loaded)
            save_scene(loaded, path)
            assert load_scene(path) == loaded
    save_scene(Scene(), tmp_path / "sub" / "empty.yaml")
    assert load_scene(tmp_path / "sub" / "empty.yaml") == Scene()


# (file text, text the message must contain besides the file name)
OBJECT_ERRORS = {
    "unknown class": (_with(1, **{"class": "spam_can"}), "object 1 (spam_can): unknown class"),
    "class not a name": (_with(1, **{"class": 7}), "object 1: class must be a class name"),
    "outside the shelf": (_with(1, xyz=[0.45, 0.1, 0.0]),
                          "object 1 (mug): outside the shelf along x"),
    "below the board": (_with(1, xyz=[0.0, 0.1, -0.05]),
                        "object 1 (mug): outside the shelf along z"),
    "overlapping": (_with(1, xyz=[-0.2, 0.2, 0.0]),
                    "object 0 (cracker_box) and object 1 (mug): interpenetrate"),
    "unknown object key": (_with(1, colour="red"), "object 1: unknown key(s) ['colour']"),
    "missing xyz": (yaml.safe_dump({"format": "msdm-scene/1", "objects": [{"class": "mug"}]}),
                    "object 0 (mug): missing xyz"),
    "NaN": (_with(1, xyz=[math.nan, 0.1, 0.0]), "object 1 (mug): xyz must be 3 finite numbers"),
    "infinity": (_with(1, rpy_deg=[0, math.inf, 0]), "object 1 (mug): rpy_deg must be 3 finite"),
    "huge float": (_with(1, xyz=[1e300, 0.1, 0.0]), "object 1 (mug): outside the shelf"),
    "huge int": (_with(1, xyz=[10**400, 0, 0]), "object 1 (mug): xyz must be 3 finite numbers"),
    "float overflow": (_with(1).replace("- 0.0\n  - 0.1", "- 1.0e+999\n  - 0.1"),
                       "object 1 (mug): xyz must be 3 finite numbers"),
    "huge scale": (_with(1, scale=1e30), "object 1 (mug): scale must be a number in"),
    "NaN scale": (_with(1, scale=math.nan), "object 1 (mug): scale must be a number in"),
    "bool scale": (_with(1, scale=True), "object 1 (mug): scale must be"),
    "string xyz": (_with(1, xyz="0 0 0"), "object 1 (mug): xyz must be a list of 3 numbers"),
    "two numbers": (_with(1, xyz=[0.0, 0.1]), "object 1 (mug): xyz must be a list of 3 numbers"),
    "strings in rpy": (_with(1, rpy_deg=["a", "b", "c"]), "object 1 (mug): rpy_deg must be 3"),
    "absurd angle": (_with(1, rpy_deg=[0, 0.125, 2**63]),
                     "object 1 (mug): rpy_deg must be 3 angles within +-360 degrees"),
    "bools in xyz": (_with(1, xyz=[True, 0.1, 0.0]), "object 1 (mug): xyz must be 3 finite"),
    "dict rpy": (_with(1, rpy_deg={"yaw": 3}), "object 1 (mug): rpy_deg must be a list"),
    "entry not a mapping": (yaml.safe_dump({**VALID, "objects": VALID["objects"][:1] + ["mug"]}),
                            "object 1: expected a mapping"),
}

FILE_ERRORS = {
    "wrong format": (yaml.safe_dump({**VALID, "format": "msdm-scene/2"}), "format must be"),
    "missing format": (yaml.safe_dump({"objects": VALID["objects"]}), "format must be"),
    "unknown scene key": (yaml.safe_dump({**VALID, "shelf": 2}), "unknown key(s) ['shelf']"),
    "objects not a list": (yaml.safe_dump({**VALID, "objects": {"a": 1}}),
                           "objects must be a list"),
    "name not a string": (yaml.safe_dump({**VALID, "name": [1]}), "name must be a string"),
    "not a mapping": ("- a\n- b\n", "expected a mapping"),
    "a number": ("42\n", "expected a mapping"),
    "bad YAML": ("format: msdm-scene/1\nobjects: [\n  {class: mug\n", "not valid YAML at line"),
    "tab indentation": ("format: msdm-scene/1\nobjects:\n\t- class: mug\n", "not valid YAML"),
    "python tag": ("!!python/object/apply:os.system ['true']\n", "not valid YAML"),
    "empty file": ("", "empty scene file"),
    "only a comment": ("# nothing here\n", "empty scene file"),
    "binary junk": (bytes(range(256)) * 4, "cannot read scene file"),
    "NUL bytes": ("format: msdm-scene/1\x00\x01\n", "not valid YAML"),
    "deep nesting": ("[" * 5000 + "]" * 5000, "nested too deeply"),
}


@pytest.mark.parametrize("case", sorted(OBJECT_ERRORS) + sorted(FILE_ERRORS))
def test_errors_are_one_line_naming_the_file_and_the_problem(tmp_path, case):
    text, expected = {**OBJECT_ERRORS, **FILE_ERRORS}[case]
    path = _write(tmp_path, text)
    with pytest.raises(MsdmError) as e:
        load_scene(path)
    message = str(e.value)
    assert message.startswith(f"{path}: ")
    assert expected in message
    assert "\n" not in message


def test_missing_file_and_directory(tmp_path):
    with pytest.raises(MsdmError, match="no such scene file"):
        load_scene(tmp_path / "nope.yaml")
    with pytest.raises(MsdmError, match=str(tmp_path)):
        load_scene(tmp_path)


def _assert_rejected_or_valid(path, must_name: str = ""):
    try:
        scene = load_scene(path)
    except MsdmError as e:
        assert str(e).startswith(f"{path}: ")
        assert must_name in str(e)
    else:
        assert isinstance(scene, Scene)


JUNK_SETTINGS = settings(max_examples=60, deadline=None,
                         suppress_health_check=[HealthCheck.function_scoped_fixture])


@JUNK_SETTINGS
@given(junk=st.binary(max_size=300))
def test_random_bytes_are_rejected_cleanly(tmp_path, junk):
    _assert_rejected_or_valid(_write(tmp_path, junk))


@JUNK_SETTINGS
@given(junk=st.text(alphabet=st.sampled_from(list("{}[]:,-&*!|>'\"%@`# \n\t.eE+0123456789abc")),
                    max_size=200))
def test_random_yaml_punctuation_is_rejected_cleanly(tmp_path, junk):
    _assert_rejected_or_valid(_write(tmp_path, "format: msdm-scene/1\n" + junk))


JUNK_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers(min_value=-10**500, max_value=10**500)
    | st.floats(allow_nan=True, allow_infinity=True) | st.text(max_size=10),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=5), inner,
                                                                max_size=3),
    max_leaves=8,
)


@JUNK_SETTINGS
@given(index=st.integers(0, 2), key=st.sampled_from(["class", "xyz", "rpy_deg", "scale"]),
       value=JUNK_VALUES)
def test_junk_object_fields_name_the_object(tmp_path, index, key, value):
    path = _write(tmp_path, _with(index, **{key: value}))
    _assert_rejected_or_valid(path, f"object {index}")


@JUNK_SETTINGS
@given(data=JUNK_VALUES)
def test_junk_documents_are_rejected_cleanly(tmp_path, data):
    _assert_rejected_or_valid(_write(tmp_path, yaml.safe_dump(data)))
