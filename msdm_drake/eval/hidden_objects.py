"""The objects of a scene that no candidate view sees, found by rendering every view.

An object is *hidden* when it shows in no pixel of any candidate view's label image, with the
arm at each view and every object where the scene has it (the episode's start). Rendering
every view costs ~0.02 s a view, so the per-object pixel counts are cached on disk under
``$MSDM_CACHE_DIR/visibility/<key>.json``, the key a hash of the scene, of the station
config (shelf placement, camera, view settings, ...) and, when known, of the views' joint
configurations (the IK solutions the view settings were solved to).
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np

from msdm_drake.files import write_text_atomic
from msdm_drake.mapping.ground_truth import GroundTruth
from msdm_drake.scene.cache import cache_root
from msdm_drake.scene.catalog import DEFAULT_CATALOG, Catalog
from msdm_drake.scene.scene_file import Scene, scene_to_dict
from msdm_drake.scene.station import ShelfStation, StationConfig
from msdm_drake.scene.views import CandidateViews

_FORMAT = 1


def visibility_key(scene: Scene, config: StationConfig,
                   views: CandidateViews | None = None) -> str:
    """Hash of everything the rendered pixel counts depend on (``views``: the candidate
    views the counts are rendered from, when known; their joint positions to 1e-6 rad)."""
    from pydrake.common.yaml import yaml_dump_typed

    q = None if views is None else np.round(views.q, 6).tolist()
    blob = json.dumps({"format": _FORMAT, "scene": scene_to_dict(scene),
                       "station": yaml_dump_typed(config), "views_q": q}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


def _cache_file(key: str) -> Path:
    return cache_root() / "visibility" / f"{key}.json"


def visible_pixels(scene: Scene, config: StationConfig | None = None,
                   catalog: Catalog = DEFAULT_CATALOG,
                   station: ShelfStation | None = None,
                   views: CandidateViews | None = None) -> np.ndarray:
    """[num objects] int, pixels showing each object summed over every candidate view.

    Read from the cache when there; else rendered (on ``station`` if given: it must have
    ``label_mode="object"`` and ``config``; its scene is replaced) and cached. ``views``:
    the candidate views of a station of ``config`` (``station``'s when given), part of the
    cache key.
    """
    config = config or (station.config if station is not None else StationConfig())
    if not scene.objects:
        return np.zeros(0, dtype=np.int64)
    key = visibility_key(scene, config, station.views if station is not None else views)
    path = _cache_file(key)
    try:
        counts = json.loads(path.read_text())["pixels"]
        if len(counts) == len(scene.objects):
            return np.array(counts, dtype=np.int64)
    except (OSError, ValueError, KeyError, TypeError):
        pass
    if station is None:
        station = ShelfStation(scene, config, catalog, label_mode="object")
    else:
        station.set_scene(scene)
    counts = station.renderer.object_visible_pixels().sum(axis=0)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(path, json.dumps({"pixels": [int(c) for c in counts]}))
    return counts


def hidden_indices(pixels: np.ndarray) -> list[int]:
    """Indices of the objects whose :func:`visible_pixels` count is 0."""
    return [int(i) for i in np.flatnonzero(np.asarray(pixels) == 0)]


def hidden_objects(scene: Scene, config: StationConfig | None = None,
                   catalog: Catalog = DEFAULT_CATALOG,
                   views: CandidateViews | None = None) -> tuple[int, ...]:
    """Indices of the objects no candidate view sees (:func:`visible_pixels` == 0)."""
    return tuple(hidden_indices(visible_pixels(scene, config, catalog, views=views)))


def hidden_voxel_share(truth: GroundTruth, hidden) -> float:
    """Share of ``truth``'s occupied voxels that belong to the objects ``hidden`` (0 for an
    empty scene)."""
    occupied = int(truth.occupancy.sum())
    if not occupied or not len(hidden):
        return 0.0
    return int(np.isin(truth.objects, list(hidden)).sum()) / occupied
