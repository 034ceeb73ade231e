"""``msdm generate maps``: the map-completion dataset (format ``msdm-maps/1``).

Per scene ``i`` (kind ``kinds[i % len(kinds)]``, by default alternating random / structured;
seed ``seed + i``; the kinds: ``scene_kinds.KINDS``): sample and settle the scene
(:func:`scene_of_kind`; a ``pushed`` scene then takes one simulated push), compute its ground
truth on the grid, observe it from every candidate view with the station (camera moved
kinematically) and store each view's naive evidence from a prior of zero
(:func:`~msdm_drake.mapping.naive_update.observation_evidence`), one shard per scene
(:func:`~msdm_drake.learning.map_dataset.write_map_shard`).

Interrupting loses nothing: shards are written atomically under their final name only when
complete, the manifest is rewritten (atomically) after every shard, and a rerun skips the
shards that exist. The same arguments give the same dataset, with any number of workers.
The manifest records the seed and the kinds (``generation``; with ``pushed`` scenes also their
push settings), and a rerun into a directory generated with other ones (or another voxel
size) is refused before anything is written.
"""

from __future__ import annotations

import multiprocessing
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm import tqdm

from msdm_drake.data.dataset_dir import (
    observed_views,
    open_dataset_dir,
    station_key,
    world_record,
)
from msdm_drake.data.pushed_scenes import PushedScenes, pushed_generation
from msdm_drake.data.scene_kinds import DEFAULT_KINDS, KINDS, scene_kind
from msdm_drake.errors import MsdmError
from msdm_drake.learning.map_dataset import MAPS_FORMAT, write_manifest, write_map_shard
from msdm_drake.mapping.belief import NUM_CLASSES
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.mapping.naive_update import observation_evidence
from msdm_drake.scene.handcrafted import sample_handcrafted
from msdm_drake.scene.scene_file import Scene
from msdm_drake.scene.settle import sample_settled_scene, settle_scene
from msdm_drake.scene.station import ShelfStation, StationConfig


@dataclass(frozen=True)
class MapGenerationJob:
    """What to generate.

    Attributes:
        out: dataset directory.
        scenes: number of scenes.
        seed: seed of scene 0 (scene ``i`` uses ``seed + i``).
        voxel_size: grid voxel size, metres.
        workers: processes (each renders with its own station).
        kinds: the scene kinds, cycled over the scene index (each of :data:`KINDS`).
        station: the world: the compartment (its clear height), the camera and the
            candidate views the scenes are observed from.
        views_per_scene: observe each scene from this many of the candidate views, drawn
            without replacement (seeded by the scene's seed); None: from every view.
    """

    out: str
    scenes: int
    seed: int = 0
    voxel_size: float = 0.01
    workers: int = 1
    kinds: tuple[str, ...] = DEFAULT_KINDS
    station: StationConfig = field(default_factory=StationConfig)
    views_per_scene: int | None = None

    def validate(self) -> None:
        """Raise :class:`MsdmError` on an unknown or missing scene kind."""
        bad = [k for k in self.kinds if k not in KINDS]
        if bad or not self.kinds:
            raise MsdmError(f"generate maps: scene kinds must be some of {', '.join(KINDS)}, "
                            f"got {', '.join(self.kinds) or 'none'}")
        if self.views_per_scene is not None and self.views_per_scene < 1:
            raise MsdmError(f"generate maps: views_per_scene must be >= 1, got "
                            f"{self.views_per_scene}")
        self.station.validate()


def shard_name(i: int) -> str:
    return f"scene_{i:05d}.npz"


_pushed_scenes: PushedScenes | None = None
_station: ShelfStation | None = None


def _pushed(voxel_size: float, station: StationConfig) -> PushedScenes:
    """The process's pushed-scene maker on a ``voxel_size`` grid in ``station``'s world."""
    global _pushed_scenes
    if (_pushed_scenes is None or _pushed_scenes.worker.grid.voxel_size != voxel_size
            or station_key(_pushed_scenes.worker.station.config) != station_key(station)):
        _pushed_scenes = PushedScenes(voxel_size, station)
    return _pushed_scenes


def scene_of_kind(kind: str, seed: int, voxel_size: float = 0.01,
                  station: StationConfig | None = None) -> Scene:
    """The settled scene of ``kind`` (one of :data:`KINDS`) for ``seed`` in ``station``'s
    compartment (``pushed``: pushes sampled on a ``voxel_size`` grid)."""
    station = station or StationConfig()
    if kind == "handcrafted":
        return settle_scene(sample_handcrafted(seed), clear_height=station.clear_height).scene
    if kind == "pushed":
        return _pushed(voxel_size, station).scene(seed)
    return sample_settled_scene(kind, seed, clear_height=station.clear_height).scene


def _rendering_station(kinds: tuple[str, ...], voxel_size: float,
                       config: StationConfig) -> ShelfStation:
    """The process's one station for rendering: with ``pushed`` scenes the pushed-scene
    worker's (where the pushes are simulated), otherwise its own."""
    global _station
    if "pushed" in kinds:
        return _pushed(voxel_size, config).worker.station
    if _station is None or station_key(_station.config) != station_key(config):
        _station = ShelfStation(config=config)
    return _station


def _generate_one(args: tuple) -> str:
    i, seed, voxel_size, out, kinds, config, views_per_scene = args
    grid = VoxelGrid(voxel_size, config.clear_height)
    scene = scene_of_kind(scene_kind(i, kinds), seed + i, voxel_size, config)
    station = _rendering_station(kinds, voxel_size, config)
    station.set_scene(scene)
    gt = ground_truth(scene, grid)
    views = observed_views(len(station.views), views_per_scene, seed + i)
    evidence = [observation_evidence(grid, station.renderer.observe(int(k))) for k in views]
    write_map_shard(Path(out) / shard_name(i), gt_occ=gt.occupancy, gt_sem=gt.semantic,
                    hits=np.stack([e.hits for e in evidence]),
                    free=np.stack([e.free for e in evidence]),
                    sem=np.stack([e.sem for e in evidence]), views=views)
    return shard_name(i)


def generation_record(job: MapGenerationJob) -> dict:
    """The parameters every shard of the job's dataset shares (the manifest's
    ``generation``; the number of scenes is not one: a rerun may grow the dataset); with
    ``pushed`` scenes also their push settings (``pushed_scenes.pushed_generation``)."""
    record = {"seed": job.seed, "kinds": list(job.kinds),
              "world": world_record(job.station, job.views_per_scene)}
    if "pushed" in job.kinds:
        record["pushed"] = pushed_generation()
    return record


def generate_maps(job: MapGenerationJob, progress: bool = True) -> Path:
    """Generates (or completes) the dataset; returns its directory.

    Raises:
        MsdmError: bad job parameters, or ``job.out`` holds a dataset generated with other
            ones (``dataset_dir.open_dataset_dir``).
    """
    job.validate()
    generation = generation_record(job)
    out, grid, num_views = open_dataset_dir(
        job.out, MAPS_FORMAT, job.voxel_size, generation,
        {"world": world_record(StationConfig(), None)}, job.station)
    stored = min(job.views_per_scene or num_views, num_views)  # Views per shard.
    done = sorted(shard_name(i) for i in range(job.scenes) if (out / shard_name(i)).exists())
    todo = [(i, job.seed, job.voxel_size, str(out), job.kinds, job.station,
             job.views_per_scene) for i in range(job.scenes)
            if not (out / shard_name(i)).exists()]

    def write() -> None:
        write_manifest(out, voxel_size=job.voxel_size, shape=grid.shape,
                       num_classes=NUM_CLASSES, num_views=stored, shards=sorted(done),
                       generation=generation)

    def record(name: str) -> None:
        done.append(name)
        write()

    bar = tqdm(total=job.scenes, initial=len(done), desc="scenes", disable=not progress)
    if job.workers <= 1:
        for args in todo:
            record(_generate_one(args))
            bar.update()
    else:
        with multiprocessing.get_context("spawn").Pool(job.workers) as pool:
            for name in pool.imap_unordered(_generate_one, todo):
                record(name)
                bar.update()
    bar.close()
    if not todo:
        write()
    return out
