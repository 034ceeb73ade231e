"""Held-out evaluation of map completion: naive update vs v_o vs the plain twin.

For every scene of an ``msdm-maps/1`` dataset (use one generated with seeds training never
saw), ``repeats`` random sequences of ``views`` distinct views (seeded per scene and repeat)
are integrated from the prior by each updater, and the metrics of
:func:`~msdm_drake.mapping.metrics.evaluate_belief` are averaged over scenes and repeats
(:func:`evaluate_completion`), and every two updaters are compared scene by scene
(:mod:`~msdm_drake.eval.paired`: the mean per-scene difference with its bootstrap interval
over the scenes); :func:`completion_curve` follows the share of confident voxels
view by view for several confidence thresholds (what the 95 % stopping rule reads).
"""

from __future__ import annotations

import itertools
import json
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
from tqdm import tqdm

from msdm_drake.eval.paired import paired_difference
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.map_dataset import MapManifest, load_npz, read_manifest, split_scenes
from msdm_drake.learning.weights import card_path
from msdm_drake.mapping.belief import CONFIDENT_BELIEF, Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.metrics import (
    LOWER_IS_BETTER,
    MAP_METRICS,
    evaluate_belief,
    occupancy_iou,
)
from msdm_drake.mapping.naive_update import Evidence, NaiveUpdater, NaiveWeights


def _updaters(models: dict[str, str | Path | None], grid: VoxelGrid) -> dict:
    return {name: (NaiveUpdater(NaiveWeights()) if path is None
                   else CompletionModel.load(path, grid))
            for name, path in models.items()}


def _scenes(data_dir: str | Path, models: dict[str, str | Path | None], fields: tuple[str, ...],
            scenes: int | None, progress: bool
            ) -> tuple[VoxelGrid, dict, int, Iterator[tuple[int, dict]]]:
    """The dataset's grid, the updaters of ``models`` on it, the number of scenes read (the
    first ``scenes``, all: None) and an iterator of ``(scene index, its arrays fields)``."""
    manifest = read_manifest(data_dir)
    grid = VoxelGrid.of_shape(manifest.voxel_size, manifest.shape)
    shards = manifest.shards[:scenes]
    runs = ((s, load_npz(manifest.directory / shard, fields, "map shard"))
            for s, shard in enumerate(tqdm(shards, desc="scenes", disable=not progress)))
    return grid, _updaters(models, grid), len(shards), runs


def beliefs_after(updater, belief: Belief, evidence: list[Evidence]) -> Iterator[Belief]:
    """The belief after each view's ``evidence``, integrated from ``belief`` by ``updater``."""
    for e in evidence:
        belief = updater.update(belief, e)
        yield belief


def _random_evidence(arrays: dict, rng: np.random.Generator, views: int) -> list[Evidence]:
    chosen = rng.choice(arrays["hits"].shape[0], size=views, replace=False)
    return [Evidence(arrays["hits"][k].astype(np.float32), arrays["free"][k].astype(np.float32),
                     arrays["sem"][k].astype(np.float32)) for k in chosen]


def validation_scenes(weights: str | Path) -> tuple[MapManifest, list[int]]:
    """The dataset ``weights`` trained on (its card's ``data_dir``) and the indices of its
    validation scenes (the card's ``val_fraction`` and ``split_seed``)."""
    training = json.loads(card_path(weights).read_text())["training"]
    manifest = read_manifest(training["data_dir"])
    _, val_ids = split_scenes(len(manifest.shards), training["val_fraction"],
                              training["split_seed"])
    return manifest, val_ids


def validation_evidence(weights: str | Path, views: int, scenes: int | None = None,
                        split: tuple[MapManifest, list[int]] | None = None
                        ) -> Iterator[tuple[np.ndarray, list[Evidence]]]:
    """For the first ``scenes`` (all without) :func:`validation_scenes` of ``weights`` (never
    held-out maps; ``split``: those already read): the scene's ``gt_sem`` and ``views`` random
    views' evidence, seeded by ``[1, scene]``."""
    manifest, val_ids = split or validation_scenes(weights)
    for i in val_ids[:scenes]:
        arrays = load_npz(manifest.directory / manifest.shards[i],
                          ("gt_sem", "hits", "free", "sem"), "map shard")
        yield arrays["gt_sem"], _random_evidence(arrays, np.random.default_rng([1, i]), views)


def completion_curve(data_dir: str | Path, models: dict[str, str | Path | None],
                     views: int = 10, thresholds: tuple[float, ...] = (0.8, 0.9, 0.95),
                     scenes: int | None = None, seed: int = 0,
                     progress: bool = True) -> dict:
    """Map completion view by view: the mean share of voxels whose belief mass on one outcome
    is at least ``c`` (``Belief.occupancy_opinion``), after each of ``views`` random views, per
    updater and threshold ``c``, over the first ``scenes`` scenes (all: None).

    Also, per updater at ``c = belief.CONFIDENT_BELIEF``, ``"objects_confident_free"``: the
    share of the ground truth's occupied voxels that the belief calls confidently free (what
    a stop at 95 % completion would leave wrongly settled); and view by view the occupancy
    IoU (``"occ_iou"``, p > 0.5) and the voxels wrongly called occupied, as a share of the
    ground truth's occupied ones (``"false_occupied"``).

    Returns:
        ``{name: {str(c): [share after view 1, ..., after view N], "objects_confident_free":
        [...], "occ_iou": [...], "false_occupied": [...]}}`` plus ``"_protocol"``.
    """
    grid, updaters, count, runs = _scenes(data_dir, models, ("gt_occ", "hits", "free", "sem"),
                                          scenes, progress)
    sums = {name: np.zeros((len(thresholds), views)) for name in updaters}
    missed = {name: np.zeros(views) for name in updaters}
    iou = {name: np.zeros(views) for name in updaters}
    false = {name: np.zeros(views) for name in updaters}
    for s, arrays in runs:
        gt_occ = arrays["gt_occ"] > 0
        evidence = _random_evidence(arrays, np.random.default_rng([seed, s]), views)
        for name, updater in updaters.items():
            for t, belief in enumerate(beliefs_after(updater, Belief.prior(grid), evidence)):
                b_occ, b_free = belief.occupancy_opinion()
                mass = np.maximum(b_occ, b_free)
                for i, c in enumerate(thresholds):
                    sums[name][i, t] += float((mass >= c).mean())
                missed[name][t] += float((b_free[gt_occ] >= CONFIDENT_BELIEF).mean())
                p = belief.p_occupied()
                iou[name][t] += occupancy_iou(p, gt_occ)
                occupied = p > 0.5
                false[name][t] += float((occupied & ~gt_occ).sum() / max(gt_occ.sum(), 1))
    result = {name: {**{str(c): (sums[name][i] / count).round(4).tolist()
                        for i, c in enumerate(thresholds)},
                     "objects_confident_free": (missed[name] / count).round(4).tolist(),
                     "occ_iou": (iou[name] / count).round(4).tolist(),
                     "false_occupied": (false[name] / count).round(4).tolist()}
              for name in updaters}
    result["_protocol"] = {"data": str(data_dir), "scenes": count, "views": views,
                           "seed": seed, "criterion": "max(b_occ, b_free) >= c"}
    return result


def evaluate_completion(data_dir: str | Path, models: dict[str, str | Path | None],
                        views: int = 5, repeats: int = 2, seed: int = 0,
                        progress: bool = True) -> dict[str, dict[str, float]]:
    """Mean metrics per updater after ``views`` random views.

    Args:
        models: name -> weights file, or None for the naive update.
    Returns:
        name -> {occ_iou, sem_miou, occ_ece, sem_mece, completion, update_s}; ``"_paired"``:
        ``"a - b"`` -> metric -> :class:`~msdm_drake.eval.paired.PairedDifference` as a dict,
        for every two updaters ``a`` before ``b`` in ``models`` (per scene the mean over its
        repeats); and ``"_protocol"`` describing the run.
    """
    grid, updaters, count, scenes = _scenes(
        data_dir, models, ("gt_occ", "gt_sem", "hits", "free", "sem"), None, progress)
    per_scene: dict[str, dict[str, dict[int, float]]] = {name: {} for name in updaters}
    times = {name: 0.0 for name in updaters}
    for s, arrays in scenes:
        for r in range(repeats):
            evidence = _random_evidence(arrays, np.random.default_rng([seed, s, r]), views)
            for name, updater in updaters.items():
                prior = Belief.prior(grid)
                start = time.perf_counter()
                *_, belief = beliefs_after(updater, prior, evidence)
                times[name] += (time.perf_counter() - start) / views
                for key, value in evaluate_belief(belief, arrays["gt_occ"] > 0,
                                                  arrays["gt_sem"]).items():
                    per_scene[name].setdefault(key, {})
                    per_scene[name][key][s] = per_scene[name][key].get(s, 0.0) + value / repeats
    runs = count * repeats
    result = {name: {**{k: float(np.mean(list(v.values()))) for k, v in per_scene[name].items()},
                     "update_s": times[name] / runs} for name in updaters}
    result["_paired"] = {
        f"{a} - {b}": {key: paired_difference(per_scene[a][key], per_scene[b][key],
                                              higher_is_better=key not in LOWER_IS_BETTER
                                              ).to_dict()
                       for key in MAP_METRICS}
        for a, b in itertools.combinations(updaters, 2)}
    result["_protocol"] = {"data": str(data_dir), "scenes": count,
                           "views": views, "repeats": repeats, "seed": seed}
    return result
