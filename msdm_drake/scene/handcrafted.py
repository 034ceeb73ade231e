"""Handcrafted scenes that only a push can fully reveal (the paper's 26 challenging scenes).

Each scene is built from a *template*: a small *hidden* object stands behind (and beside) tall
occluders, close to the back wall, so that no candidate view in front of the opening sees a
single pixel of it; random distractors fill the rest of the board. The templates:

- ``wall``: two or three tall boxes side by side, broad face to the front, the hidden object
  right behind their middle.
- ``corner``: the hidden object in a back corner, a tall box in front of it and the side wall
  beside it, a second occluder closing the gap toward the centre.
- ``alcove``: occluders on the front and both sides of the hidden object (a U open to the
  back wall).

:func:`handcrafted_candidate` is pure geometry; whether the hidden object is really invisible
is checked by rendering every candidate view (``experiments/scenes/make_handcrafted.py`` keeps
only candidates that pass, and ``tests/test_handcrafted.py`` proves it for every file).
"""

from __future__ import annotations

import numpy as np

from msdm_drake.errors import MsdmError
from msdm_drake.scene.catalog import DEFAULT_CATALOG, Catalog
from msdm_drake.scene.scene_file import Scene, SceneObject
from msdm_drake.scene.scene_geometry import find_geometry_problems
from msdm_drake.scene.shelf import WORKSPACE_MAX

TEMPLATES = ("wall", "corner", "alcove")
#: Classes small enough to hide behind the occluders.
HIDDEN_CLASSES = ("tuna_fish_can", "gelatin_box", "pudding_box", "potted_meat_can",
                  "tomato_soup_can", "mug")
#: Tall, broad classes used as occluders, with the yaw (deg) that turns their broad side front.
OCCLUDERS = {"cracker_box": 90.0, "windex_bottle": 90.0, "bleach_cleanser": 90.0,
             "wood_block": 0.0}
_GAP = 0.004
_DISTRACTORS = ("master_chef_can", "sugar_box", "mustard_bottle", "chips_can", "tomato_soup_can",
                "tuna_fish_can", "pudding_box", "gelatin_box", "mug", "potted_meat_can")


def _half_extents(name: str, yaw_deg: float, scale: float, catalog: Catalog) -> np.ndarray:
    """Half extents (x, y) in S of an upright object at that yaw, metres."""
    from msdm_drake.scene.scene_geometry import object_bounds_S

    lo, hi = object_bounds_S(SceneObject(name, (0.0, 0.0, 0.0), (0.0, 0.0, yaw_deg), scale),
                             catalog)
    return ((hi - lo) / 2)[:2]


def _occluder_row(rng, x_centre: float, y_front: float, count: int, catalog: Catalog):
    """``count`` occluders side by side, centred on ``x_centre``, front faces at ``y_front``."""
    names = [str(rng.choice(list(OCCLUDERS))) for _ in range(count)]
    halves = [_half_extents(n, OCCLUDERS[n], 1.0, catalog) for n in names]
    width = sum(2 * h[0] for h in halves) + _GAP * (count - 1)
    x = x_centre - width / 2
    objs = []
    for n, h in zip(names, halves):
        objs.append(SceneObject(n, (x + h[0], y_front + h[1], 0.0), (0.0, 0.0, OCCLUDERS[n])))
        x += 2 * h[0] + _GAP
    return objs, width


def _hidden(rng, x: float, catalog: Catalog, y_back=WORKSPACE_MAX[1]) -> SceneObject:
    name = str(rng.choice(HIDDEN_CLASSES))
    yaw = float(rng.uniform(0, 360))
    h = _half_extents(name, yaw, 1.0, catalog)
    return SceneObject(name, (x, y_back - h[1] - _GAP, 0.0), (0.0, 0.0, yaw))


def _wall(rng, catalog):
    x = float(rng.uniform(-0.15, 0.15))
    hidden = _hidden(rng, x, catalog)
    lo_y = hidden.xyz[1] - _half_extents(hidden.class_name, hidden.rpy_deg[2], 1.0, catalog)[1]
    occ, _ = _occluder_row(rng, x, 0.0, int(rng.integers(2, 4)), catalog)
    depth = max(_half_extents(o.class_name, o.rpy_deg[2], 1.0, catalog)[1] for o in occ) * 2
    y_front = lo_y - _GAP - depth
    occ = [SceneObject(o.class_name, (o.xyz[0], o.xyz[1] + y_front, 0.0), o.rpy_deg) for o in occ]
    return hidden, occ


def _corner(rng, catalog):
    side = float(rng.choice([-1.0, 1.0]))
    name = str(rng.choice(HIDDEN_CLASSES))
    h = _half_extents(name, 0.0, 1.0, catalog)
    x = side * (WORKSPACE_MAX[0] - h[0] - _GAP)
    hidden = SceneObject(name, (x, WORKSPACE_MAX[1] - h[1] - _GAP, 0.0), (0, 0, 0))
    lo_y = hidden.xyz[1] - h[1]
    occ, width = _occluder_row(rng, 0.0, 0.0, 2, catalog)
    depth = max(_half_extents(o.class_name, o.rpy_deg[2], 1.0, catalog)[1] for o in occ) * 2
    shift = side * (WORKSPACE_MAX[0] - _GAP - width / 2)
    occ = [SceneObject(o.class_name, (o.xyz[0] + shift, o.xyz[1] + lo_y - _GAP - depth, 0.0),
                       o.rpy_deg) for o in occ]
    return hidden, occ


def _alcove(rng, catalog):
    hidden, front = _wall(rng, catalog)
    hx, hy = _half_extents(hidden.class_name, hidden.rpy_deg[2], 1.0, catalog)
    sides = []
    for s in (-1.0, 1.0):
        name = str(rng.choice(["cracker_box", "wood_block", "bleach_cleanser"]))
        yaw = 0.0 if name != "bleach_cleanser" else 90.0
        ex, ey = _half_extents(name, yaw, 1.0, catalog)
        sides.append(SceneObject(name, (hidden.xyz[0] + s * (hx + _GAP + ex),
                                        WORKSPACE_MAX[1] - ey - _GAP, 0.0), (0.0, 0.0, yaw)))
    return hidden, front + sides


_BUILDERS = {"wall": _wall, "corner": _corner, "alcove": _alcove}


def handcrafted_candidate(seed: int, template: str | None = None, distractors: int | None = None,
                          catalog: Catalog = DEFAULT_CATALOG) -> tuple[Scene, int] | None:
    """A candidate scene and the index of its hidden object, or None if the draw is invalid.

    Deterministic in ``seed``. The hidden object is always object 0.
    """
    rng = np.random.default_rng(seed)
    template = template or TEMPLATES[seed % len(TEMPLATES)]
    hidden, occluders = _BUILDERS[template](rng, catalog)
    objects = [hidden] + occluders
    if find_geometry_problems(Scene(tuple(objects)), catalog):
        return None
    n = int(rng.integers(1, 5)) if distractors is None else distractors
    for _ in range(40 * n):
        if len(objects) >= 1 + len(occluders) + n:
            break
        cand = SceneObject(str(rng.choice(_DISTRACTORS)),
                           (float(rng.uniform(-0.35, 0.35)), float(rng.uniform(0.05, 0.35)), 0.0),
                           (0.0, 0.0, float(rng.uniform(0, 360))))
        if not find_geometry_problems(Scene(tuple(objects + [cand])), catalog):
            objects.append(cand)
    objects = [SceneObject(o.class_name, tuple(float(v) for v in o.xyz),
                           tuple(float(v) for v in o.rpy_deg), o.scale) for o in objects]
    return Scene(tuple(objects), f"handcrafted_{template}_{seed}"), 0


#: Candidate seeds :func:`sample_handcrafted` draws from: above those of the committed
#: handcrafted scenes and of the tuning set (``experiments/scenes/make_handcrafted.py``, seeds
#: below 200000), so a training scene is never one of them.
TRAINING_SEEDS = (10_000_000, 2**31 - 1)


def sample_handcrafted(seed: int, catalog: Catalog = DEFAULT_CATALOG) -> Scene:
    """A valid handcrafted-template scene for training data, deterministic in ``seed``: the
    first valid :func:`handcrafted_candidate` among candidate seeds drawn from
    :data:`TRAINING_SEEDS` (the template cycles with the candidate seed; the hidden object may
    be visible, unlike in the committed set)."""
    rng = np.random.default_rng([0x4843, seed])
    for _ in range(1000):
        candidate = handcrafted_candidate(int(rng.integers(*TRAINING_SEEDS)), catalog=catalog)
        if candidate is not None:
            return candidate[0]
    raise MsdmError(f"no valid handcrafted scene in 1000 draws for seed {seed}")
