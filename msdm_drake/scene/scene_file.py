"""Scene files (``msdm-scene/1``): read, write and validate.

A scene lists the objects on the shelf board with poses in the shelf frame S (docs/design.md):

.. code-block:: yaml

    format: msdm-scene/1
    name: behind_the_cracker_box        # optional
    objects:
      - class: cracker_box               # a catalog class name
        xyz: [0.05, 0.08, 0.0]           # m, in S; object origin = centre of its bottom face
        rpy_deg: [0, 0, 15]              # roll, pitch, yaw, degrees
        scale: 1.0                       # optional, default 1.0

Every problem is a :class:`MsdmError` whose one-line message names the file, the object
(index and class) and the problem; :func:`load_scene` also checks the geometry
(:mod:`~msdm_drake.scene.scene_geometry`).

The scene types :class:`Scene` and :class:`SceneObject` are defined in
:mod:`~msdm_drake.scene.objects` (the lowest of the scene modules) and re-exported here;
the layers are ``objects`` < ``scene_geometry`` < ``scene_file``.
"""

from __future__ import annotations

import math
from pathlib import Path

import yaml

from msdm_drake.config_files import read_yaml_file
from msdm_drake.errors import MsdmError
from msdm_drake.files import write_text_atomic
from msdm_drake.scene.catalog import DEFAULT_CATALOG, Catalog
from msdm_drake.scene.objects import Scene, SceneObject  # defined there, re-exported
from msdm_drake.scene.scene_geometry import check_scene_geometry

SCENE_FORMAT = "msdm-scene/1"
#: Allowed range of an object's scale factor.
SCALE_RANGE = (0.5, 1.5)
_OBJECT_KEYS = {"class", "xyz", "rpy_deg", "scale"}
_SCENE_KEYS = {"format", "name", "objects"}


#: Largest roll, pitch or yaw a scene file may give, degrees (a larger one is a typo, and far
#: beyond it float64 cannot even tell whole degrees apart).
MAX_ANGLE_DEG = 360.0


def _vector(value, what: str, where: str) -> tuple[float, float, float]:
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise MsdmError(f"{where}: {what} must be a list of 3 numbers, got {value!r}")
    out = []
    for v in value:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not _finite(v):
            raise MsdmError(f"{where}: {what} must be 3 finite numbers, got {value!r}")
        out.append(float(v))
    return tuple(out)


def _finite(v: int | float) -> bool:
    """Whether ``v`` is a finite float (an int too large for a float is not)."""
    try:
        return math.isfinite(float(v))
    except OverflowError:
        return False


def scene_from_dict(data, source: str = "scene", catalog: Catalog = DEFAULT_CATALOG) -> Scene:
    """Builds a :class:`Scene` from parsed YAML, checking types and keys (not geometry)."""
    if not isinstance(data, dict):
        raise MsdmError(f"{source}: expected a mapping with 'format' and 'objects', "
                        f"got {type(data).__name__}")
    unknown = set(map(str, data)) - _SCENE_KEYS
    if unknown:
        raise MsdmError(f"{source}: unknown key(s) {sorted(unknown)}")
    if data.get("format") != SCENE_FORMAT:
        raise MsdmError(f"{source}: format must be {SCENE_FORMAT!r}, got {data.get('format')!r}")
    name = data.get("name", "")
    if name is None:
        name = ""
    if not isinstance(name, str):
        raise MsdmError(f"{source}: name must be a string, got {name!r}")
    raw_objects = data.get("objects")
    if raw_objects is None:
        raw_objects = []
    if not isinstance(raw_objects, list):
        raise MsdmError(f"{source}: objects must be a list, got {type(raw_objects).__name__}")
    objects = []
    for i, o in enumerate(raw_objects):
        where = f"{source}: object {i}"
        if not isinstance(o, dict):
            raise MsdmError(f"{where}: expected a mapping with class, xyz, rpy_deg, got {o!r}")
        unknown = set(map(str, o)) - _OBJECT_KEYS
        if unknown:
            raise MsdmError(f"{where}: unknown key(s) {sorted(unknown)}")
        cls = o.get("class")
        if not isinstance(cls, str):
            raise MsdmError(f"{where}: class must be a class name, got {cls!r}")
        where = f"{source}: object {i} ({cls})"
        try:
            catalog.by_name(cls)
        except MsdmError as e:
            raise MsdmError(f"{where}: {e}") from None
        if "xyz" not in o:
            raise MsdmError(f"{where}: missing xyz")
        xyz = _vector(o["xyz"], "xyz", where)
        rpy = _vector(o.get("rpy_deg", [0, 0, 0]), "rpy_deg", where)
        if max(abs(a) for a in rpy) > MAX_ANGLE_DEG:
            raise MsdmError(f"{where}: rpy_deg must be 3 angles within +-{MAX_ANGLE_DEG:g} "
                            f"degrees, got {list(rpy)}")
        scale = o.get("scale", 1.0)
        if isinstance(scale, bool) or not isinstance(scale, (int, float)) or not (
            SCALE_RANGE[0] <= scale <= SCALE_RANGE[1]
        ):
            raise MsdmError(f"{where}: scale must be a number in [{SCALE_RANGE[0]}, "
                            f"{SCALE_RANGE[1]}], got {scale!r}")
        objects.append(SceneObject(cls, xyz, rpy, float(scale)))
    return Scene(tuple(objects), name)


def scene_to_dict(scene: Scene) -> dict:
    """The YAML-ready mapping of a scene (rounded to 0.1 mm and 0.01 degree)."""
    data = {"format": SCENE_FORMAT}
    if scene.name:
        data["name"] = scene.name
    data["objects"] = [
        {
            "class": o.class_name,
            "xyz": [round(v, 4) + 0.0 for v in o.xyz],
            "rpy_deg": [round(v, 2) + 0.0 for v in o.rpy_deg],
            "scale": round(o.scale, 4),
        }
        for o in scene.objects
    ]
    return data


def load_scene(path: str | Path, catalog: Catalog = DEFAULT_CATALOG, check_geometry=True) -> Scene:
    """Reads and validates a scene file; raises :class:`MsdmError` naming the problem."""
    path = Path(path)
    _, data = read_yaml_file(path, "scene")
    if data is None:
        raise MsdmError(f"{path}: empty scene file")
    scene = scene_from_dict(data, str(path), catalog)
    if check_geometry:
        check_scene_geometry(scene, catalog, source=str(path))
    return scene


def save_scene(scene: Scene, path: str | Path) -> None:
    """Writes a scene file atomically."""
    write_text_atomic(path, yaml.safe_dump(scene_to_dict(scene), sort_keys=False,
                                           default_flow_style=None))
