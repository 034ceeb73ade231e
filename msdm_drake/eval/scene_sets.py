"""``msdm scene sample-set``: a committed set of sampled scenes, each with at least
``min_hidden`` objects that no candidate view sees, holding at least ``min_hidden_share`` of
the scene's occupied voxels (the hard evaluation and tuning sets).

Seeds ``seed, seed + 1, ...`` are sampled and settled in the station's compartment
(:func:`~msdm_drake.scene.settle.sample_settled_scene`) until ``count`` scenes pass; a
scene passes when at least ``min_hidden`` of its objects show in no pixel of any candidate
view (:func:`~msdm_drake.eval.hidden_objects.visible_pixels`, rendered) and those objects
hold at least ``min_hidden_share`` of its ground-truth occupied voxels. Each kept scene is
written as ``<kind>_<seed>.yaml`` and ``index.json`` lists them with their hidden objects and
the share of the occupied voxels those hold, the seeds tried and the settings. A rerun into
the same folder with the same settings reuses the scene files already there (their rendering
is cached), so an interrupted run goes on where it stopped.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path


from msdm_drake.errors import MsdmError
from msdm_drake.eval.hidden_objects import hidden_indices, hidden_voxel_share, visible_pixels
from msdm_drake.files import write_text_atomic
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.scene.sampled_kinds import SCENE_KINDS
from msdm_drake.scene.scene_file import load_scene, save_scene
from msdm_drake.scene.settle import sample_settled_scene
from msdm_drake.scene.station import ShelfStation, StationConfig

INDEX_FORMAT = "msdm-scene-set/1"
#: Seeds tried per scene asked for before the set gives up.
MAX_TRIES_PER_SCENE = 50


@dataclass(frozen=True)
class SceneSetJob:
    """What to sample (module docstring).

    Attributes:
        out: the set's folder.
        kind: the sampler's scene kind.
        count: scenes in the set.
        seed: the first seed tried.
        min_hidden: least number of hidden objects a scene must have.
        station: the world (compartment, camera, candidate views).
        scenario: the scenario's name, recorded in the index.
        max_tries: seeds tried before giving up (None: ``count * MAX_TRIES_PER_SCENE``).
        min_hidden_share: least share of the scene's occupied voxels the hidden objects
            hold (0 to 1).
    """

    out: str
    kind: str
    count: int
    seed: int
    min_hidden: int
    station: StationConfig
    scenario: str = ""
    max_tries: int | None = None
    min_hidden_share: float = 0.0

    def settings(self) -> dict:
        return {"kind": self.kind, "seed": self.seed, "min_hidden": self.min_hidden,
                "min_hidden_share": self.min_hidden_share,
                "scenario": self.scenario, "clear_height": self.station.clear_height,
                "views": self.station.views.key_fields()}


def sample_scene_set(job: SceneSetJob, progress=None) -> dict:
    """Samples the set (module docstring); returns the index written to ``index.json``.

    ``progress(kept, tried)`` is called after each seed tried.

    Raises:
        MsdmError: bad settings, a folder holding a set of other settings, or fewer than
            ``count`` passing scenes within the seeds tried.
    """
    if job.kind not in SCENE_KINDS:
        raise MsdmError(f"scene set: kind must be one of {', '.join(SCENE_KINDS)}, got "
                        f"{job.kind!r}")
    if job.count < 1 or job.min_hidden < 0:
        raise MsdmError(f"scene set: need count >= 1 and min_hidden >= 0, got {job.count} "
                        f"and {job.min_hidden}")
    if not 0.0 <= job.min_hidden_share < 1.0:
        raise MsdmError(f"scene set: min_hidden_share {job.min_hidden_share} is not in [0, 1)")
    out = Path(job.out)
    index_path = out / "index.json"
    if index_path.exists():
        try:
            old = json.loads(index_path.read_text())
        except (OSError, ValueError):
            raise MsdmError(f"{index_path}: not a scene set index; use another folder") from None
        if old.get("format") != INDEX_FORMAT or old.get("settings") != json.loads(
                json.dumps(job.settings())):
            raise MsdmError(f"{out} holds a scene set of other settings; use another folder")
    out.mkdir(parents=True, exist_ok=True)
    grid = VoxelGrid(0.01, job.station.clear_height)
    station = None
    kept, tried = [], 0
    tries = job.max_tries or job.count * MAX_TRIES_PER_SCENE
    for seed in range(job.seed, job.seed + tries):
        if len(kept) == job.count:
            break
        tried += 1
        path = out / f"{job.kind}_{seed}.yaml"
        if not path.exists():
            save_scene(sample_settled_scene(job.kind, seed,
                                            clear_height=job.station.clear_height).scene, path)
        scene = load_scene(path)  # What the file holds (rounded) is what is checked.
        if station is None:
            station = ShelfStation(scene, job.station, label_mode="object")
        pixels = visible_pixels(scene, job.station, station=station)
        hidden = hidden_indices(pixels)
        share = (hidden_voxel_share(ground_truth(scene, grid), hidden)
                 if len(hidden) >= job.min_hidden else 0.0)  # No voxelisation when too few.
        if len(hidden) >= job.min_hidden and share >= job.min_hidden_share:
            kept.append({"file": path.name, "seed": seed, "objects": len(scene.objects),
                         "hidden": hidden, "hidden_voxel_share": round(share, 4)})
        else:
            path.unlink()
        if progress is not None:
            progress(len(kept), tried)
    if len(kept) < job.count:
        raise MsdmError(f"scene set: only {len(kept)} of {tried} {job.kind} scenes have "
                        f"{job.min_hidden} hidden objects holding {job.min_hidden_share:g} of "
                        f"the occupied voxels; lower --min-hidden or --min-hidden-share, or "
                        f"use another kind")
    index = {"format": INDEX_FORMAT, "settings": job.settings(), "tried": tried,
             "scenes": kept}
    write_text_atomic(index_path, json.dumps(index, indent=1) + "\n")
    return index
