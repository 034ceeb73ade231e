"""``msdm generate pushes``: the push-dynamics dataset (format ``msdm-pushes/1``).

Per sample ``i`` (kind alternating random / structured as ``generate_maps``; attempt ``a``
uses the scene seed ``seed + i + a * RETRY_SEED_STRIDE``, attempt 0 the seed ``seed + i``):

1. sample and settle a scene (``sample_settled_scene``) and load it into the station;
2. observe it from **every** candidate view (camera moved kinematically) and keep each
   view's naive evidence from a zero prior (``observation_evidence``, as ``msdm-maps/1``);
3. build a naive belief (uniform prior + ``NaiveWeights()``) from ``views_before`` distinct
   views drawn at random (seeded), and put the arm at the last of them (the robot has just
   taken it) — :func:`prepare_pushes`;
4. sample push candidates from that belief (``sample_pushes`` with the job's
   ``PushSamplerConfig``, same generator) and plan them, in the sampler's order, from that
   arm configuration until one has a plan; failed ones are recorded with their reasons;
5. execute it in the station's physics (:func:`~msdm_drake.data.push_execution.execute_push`);
   if the simulation is cut short by its wall-clock limit the next candidate is tried from
   the state before;
6. write the shard: ground truth of the scene before (``ground_truth``) and of the outcome's
   scene after (objects that left the workspace are gone from it), all views' evidence, the
   swept volume of the plan (approach, entry and push), start, end and push height.

A sample whose scene yields no candidate, no plan or no completed execution is retried with
the next attempt's scene seed, up to ``max_attempts``; after that it is recorded in
``skipped.jsonl`` (one JSON line per sample: index and, per attempt, scene seed and reason)
and has no shard. Beside each shard ``push_<i>.json`` records the scene before and after,
the belief views, every failed candidate, the executed push and its outcome (objects lost,
tracking error, timings).

Interrupting loses nothing: files are written atomically under their final names, the
manifest (shards in sample order) is rewritten atomically after every sample, and a rerun
skips the samples that have a shard or a ``skipped.jsonl`` line (delete that file to retry
them). The same arguments give the same dataset with any number of workers (each a spawned
process with its own station and planner), as long as no execution hits ``max_wall_s``. The
manifest records those arguments (``generation``: seed, retry stride, kinds, plant step,
sampling and execution settings; :func:`generation_record`), and a rerun into a directory
generated with other ones is refused before anything is written. A sampling or execution
setting that a manifest does not record (it was written before the setting existed) counts
as that setting's default.
"""

from __future__ import annotations

import json
import multiprocessing
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import numpy as np
from tqdm import tqdm

from msdm_drake.data.dataset_dir import (
    observed_views,
    open_dataset_dir,
    station_key,
    world_record,
)
from msdm_drake.data.push_execution import ExecutionConfig, PushOutcome, execute_push
from msdm_drake.data.scene_kinds import DEFAULT_KINDS, scene_kind
from msdm_drake.scene.sampled_kinds import SCENE_KINDS
from msdm_drake.errors import MsdmError
from msdm_drake.eval.results import write_json_atomic
from msdm_drake.files import write_text_atomic
from msdm_drake.learning.push_dataset import (
    PUSHES_FORMAT,
    write_push_manifest,
    write_push_shard,
)
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.mapping.naive_update import (
    Evidence,
    NaiveWeights,
    apply_evidence,
    observation_evidence,
)
from msdm_drake.planning.push_motion import PushPlanner
from msdm_drake.planning.push_sampler import (
    DEFAULT_PUSH_CANDIDATES,
    PushCandidate,
    PushSamplerConfig,
    sample_pushes,
)
from msdm_drake.scene.scene_file import scene_to_dict
from msdm_drake.scene.settle import sample_settled_scene
from msdm_drake.scene.station import ShelfStation, StationConfig
from msdm_drake.scene.views import make_kinematic_model

#: Attempt ``a`` of sample ``i`` uses the scene seed ``seed + i + a * RETRY_SEED_STRIDE``: far
#: above the seeds datasets and evaluations start from (the evaluation's random scenes are
#: 1000000-1000099). With a stride of 10^6, retries of a dataset seeded 0 had drawn 4 of the
#: first 465 pushes (samples 0, 14, 30 and 80) in evaluation scenes.
RETRY_SEED_STRIDE = 1_000_000_000
SKIPPED_FILE = "skipped.jsonl"


@dataclass
class PushGenerationJob:
    """What to generate.

    Attributes:
        out: dataset directory.
        scenes: number of samples (one scene and one push each).
        seed: seed of sample 0 (module docstring); must be >= 0.
        voxel_size: grid voxel size, metres.
        workers: processes.
        views_before: views in the belief the pushes are sampled from.
        max_attempts: scenes tried per sample before it is skipped.
        objects: objects per scene (None: the sampler's random count).
        sampler: push sampling parameters.
        execution: push simulation parameters.
        station: the world (compartment, camera, candidate views).
        views_per_scene: the candidate views each sample observes (drawn as for the map
            dataset, ``dataset_dir.observed_views``); None: every view.
        kinds: the sampler's scene kinds, cycled over the sample index (random and
            structured by default; dense and hard for the authors' world).
    """

    out: str
    scenes: int
    seed: int = 0
    voxel_size: float = 0.01
    workers: int = 1
    views_before: int = 3
    max_attempts: int = 3
    objects: int | None = None
    sampler: PushSamplerConfig = field(default_factory=PushSamplerConfig)
    execution: ExecutionConfig = field(default_factory=ExecutionConfig)
    station: StationConfig = field(default_factory=StationConfig)
    views_per_scene: int | None = None
    kinds: tuple[str, ...] = DEFAULT_KINDS

    def validate(self) -> None:
        if self.scenes < 1 or self.workers < 1 or self.views_before < 1 or (
                self.max_attempts < 1):
            raise MsdmError(f"generate pushes: scenes, workers, views_before and max_attempts "
                            f"must be >= 1, got {self.scenes}, {self.workers}, "
                            f"{self.views_before}, {self.max_attempts}")
        if self.seed < 0:
            raise MsdmError(f"generate pushes: seed must be >= 0, got {self.seed}")
        if self.objects is not None and self.objects < 1:
            raise MsdmError(f"generate pushes: objects must be >= 1, got {self.objects}")
        bad = [k for k in self.kinds if k not in SCENE_KINDS]
        if bad or not self.kinds:
            raise MsdmError(f"generate pushes: scene kinds must be some of "
                            f"{', '.join(SCENE_KINDS)}, got {', '.join(self.kinds) or 'none'}")
        self.sampler.validate(self.station.clear_height)


def shard_name(i: int) -> str:
    return f"push_{i:05d}.npz"


def _point(p) -> list[float]:
    return [round(float(v), 4) for v in p]


def belief_from_evidence(grid: VoxelGrid, evidence, weights: NaiveWeights | None = None) -> Belief:
    """The naive belief: uniform prior plus each evidence (``Evidence``) in turn."""
    belief = Belief.prior(grid)
    for e in evidence:
        belief = apply_evidence(belief, e, weights or NaiveWeights())
    return belief


def prepare_pushes(station: ShelfStation, grid: VoxelGrid, rng: np.random.Generator,
                   views_before: int, sampler: PushSamplerConfig,
                   evidence: dict[int, Evidence] | None = None,
                   k: int = DEFAULT_PUSH_CANDIDATES):
    """Belief from ``views_before`` random views, arm at the last one, and ``k`` push
    candidates.

    ``evidence``: the evidence of the views already observed, by candidate-view index; the
    belief views are drawn from those (else from every candidate view, observed now).
    Returns ``(belief, belief_views, candidates)``; the candidates are not planned. The
    station's arm is left at the last belief view.
    """
    views = station.views
    pool = np.arange(len(views)) if evidence is None else np.array(sorted(evidence))
    chosen = [int(k) for k in rng.choice(pool, size=min(views_before, len(pool)),
                                         replace=False)]
    if evidence is None:
        used = [observation_evidence(grid, station.renderer.observe(k)) for k in chosen]
    else:
        used = [evidence[k] for k in chosen]
    belief = belief_from_evidence(grid, used)
    station.set_arm_positions(views.q[chosen[-1]])
    return belief, chosen, sample_pushes(belief, sampler, rng, k)


def candidate_record(c: PushCandidate) -> dict:
    """JSON-ready description of a (planned or not) candidate."""
    return {"start": _point(c.start_S), "end": _point(c.end_S), "length": round(c.length, 4),
            "height": round(c.height, 4), "plan_ok": c.plan_ok, "reason": c.reason,
            "planning_time": round(c.planning_time, 3),
            "swept_voxels": int(c.swept.sum()) if c.swept is not None else 0}


def execute_first(station: ShelfStation, planner: PushPlanner,
                  candidates: list[PushCandidate], execution: ExecutionConfig
                  ) -> tuple[PushCandidate | None, PushOutcome | None, list[dict]]:
    """Plans the candidates in order from the arm's configuration and executes each plan that
    succeeds until one execution completes (one cut short is undone).

    Returns ``(the executed candidate, its outcome, the failed candidates' records)``; the
    first two are None when none completed. The station is left after the executed push.
    """
    q_current = station.arm_positions()
    state = station.plant.GetPositionsAndVelocities(station.plant_context)
    failures = []
    for c in candidates:
        planner.plan_candidates([c], q_current)
        if not c.plan_ok:
            failures.append(candidate_record(c))
            continue
        outcome = execute_push(station, c.plan, execution)
        if outcome.completed:
            return c, outcome, failures
        c.reason = (f"execution cut short after {outcome.wall_time:.1f} s wall "
                    f"({outcome.sim_time:.2f} s simulated)")
        failures.append(candidate_record(c))
        station.plant.SetPositionsAndVelocities(station.plant_context, state)
    return None, None, failures


class PushWorker:
    """One worker's grid, station and push planner (a push dataset's samples, or the
    ``pushed`` scenes of a map dataset, ``pushed_scenes``)."""

    def __init__(self, voxel_size: float, station: StationConfig | None = None):
        station = station or StationConfig()
        self.grid = VoxelGrid(voxel_size, station.clear_height)
        self.station = ShelfStation(config=station)
        #: The station this worker built (``dataset_dir.station_key``).
        self.key = station_key(station)
        self.planner = PushPlanner(make_kinematic_model(self.station.config.placement),
                                   grid=self.grid)

    def attempt(self, job: PushGenerationJob, i: int, attempt: int):
        """One try of sample ``i``: ``(arrays, record)`` or ``(None, reason)``."""
        started = time.perf_counter()
        scene_seed = job.seed + i + attempt * RETRY_SEED_STRIDE
        settled = sample_settled_scene(scene_kind(i, job.kinds), scene_seed, job.objects,
                                       clear_height=job.station.clear_height)
        scene = settled.scene
        if not scene.objects:
            return None, "the settled scene is empty"
        station, grid = self.station, self.grid
        station.set_scene(scene)
        views = observed_views(len(station.views), job.views_per_scene, scene_seed)
        evidence = [observation_evidence(grid, station.renderer.observe(int(k))) for k in views]
        observed = time.perf_counter()
        rng = np.random.default_rng([job.seed, i, attempt])
        _, belief_views, candidates = prepare_pushes(
            station, grid, rng, job.views_before, job.sampler,
            {int(k): e for k, e in zip(views, evidence)})
        if not candidates:
            return None, "no push candidates in the belief"
        chosen, outcome, failures = execute_first(station, self.planner, candidates,
                                                  job.execution)
        if chosen is None:
            reasons = sorted({f["reason"] for f in failures})
            return None, f"none of {len(candidates)} candidates was executed ({'; '.join(reasons)})"
        gt_pre, gt_post = ground_truth(scene, grid), ground_truth(outcome.scene, grid)
        arrays = dict(gt_occ_pre=gt_pre.occupancy, gt_occ_post=gt_post.occupancy,
                      gt_sem_pre=gt_pre.semantic, gt_sem_post=gt_post.semantic,
                      hits=np.stack([e.hits for e in evidence]),
                      free=np.stack([e.free for e in evidence]),
                      sem=np.stack([e.sem for e in evidence]), views=views, swept=chosen.swept,
                      start=chosen.start_S, end=chosen.end_S, push_height=chosen.height)
        record = {"sample": i, "shard": shard_name(i), "kind": scene_kind(i, job.kinds),
                  "scene_seed": scene_seed, "attempt": attempt,
                  "settle_removed": [{"index": r.index, "class": r.object.class_name,
                                      "reason": r.reason} for r in settled.removed],
                  "scene_before": scene_to_dict(scene), "scene_after": scene_to_dict(outcome.scene),
                  "belief_views": belief_views, "candidates": len(candidates),
                  "failed_candidates": failures, "push": candidate_record(chosen),
                  "outcome": outcome.to_dict(),
                  "changed_voxels": int((gt_pre.occupancy != gt_post.occupancy).sum()),
                  "timing": {"observe_s": round(observed - started, 2),
                             "total_s": round(time.perf_counter() - started, 2)}}
        return arrays, record


_generator: PushWorker | None = None


def _generate_one(args: tuple[PushGenerationJob, int]) -> tuple[int, str | None, dict | None]:
    """Sample ``i``: ``(i, shard name, None)`` or ``(i, None, skip record)``."""
    job, i = args
    global _generator
    if (_generator is None or _generator.grid.voxel_size != job.voxel_size
            or _generator.key != station_key(job.station)):
        _generator = PushWorker(job.voxel_size, job.station)
    out = Path(job.out)
    attempts = []
    for attempt in range(job.max_attempts):
        arrays, result = _generator.attempt(job, i, attempt)
        if arrays is not None:
            write_json_atomic(out / shard_name(i).replace(".npz", ".json"),
                              {**result, "previous_attempts": attempts})
            write_push_shard(out / shard_name(i), **arrays)
            return i, shard_name(i), None
        attempts.append({"scene_seed": job.seed + i + attempt * RETRY_SEED_STRIDE,
                         "reason": result})
    return i, None, {"sample": i, "attempts": attempts}


def read_skipped(out: Path) -> dict[int, dict]:
    """The skipped samples recorded in ``out/skipped.jsonl``, by index."""
    path = out / SKIPPED_FILE
    if not path.exists():
        return {}
    records = {}
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines()):
        if line.strip():
            try:
                record = json.loads(line)
                records[int(record["sample"])] = record
            except (ValueError, KeyError, TypeError):
                raise MsdmError(f"{path}: line {n + 1} is not a skipped-sample record") from None
    return records


def generation_record(job: PushGenerationJob) -> dict:
    """The parameters every sample of the job's dataset shares (the manifest's
    ``generation``): seeds and retry stride, scene kinds, belief views, attempts, objects,
    the station's plant step and the sampling and execution settings (not the number of
    samples: a rerun may grow the dataset; nor the realtime rate, which changes no sample)."""
    return {"seed": job.seed, "retry_seed_stride": RETRY_SEED_STRIDE,
            "kinds": list(job.kinds), "views_before": job.views_before,
            "max_attempts": job.max_attempts, "objects": job.objects,
            "time_step": job.station.plant.time_step,
            "world": world_record(job.station, job.views_per_scene),
            "sampler": {**asdict(job.sampler), "k": DEFAULT_PUSH_CANDIDATES},
            "execution": {k: v for k, v in asdict(job.execution).items()
                          if k != "realtime_rate"}}


def generate_pushes(job: PushGenerationJob, progress: bool = True) -> dict:
    """Generates (or completes) the dataset; returns ``{"out", "shards", "skipped"}``.

    Raises:
        MsdmError: bad job parameters, or a dataset in ``job.out`` generated with other
            sampling or execution settings (``dataset_dir.open_dataset_dir``; settings a
            manifest predates count as their defaults).
    """
    job.validate()
    generation = generation_record(job)
    defaults = generation_record(replace(job, sampler=PushSamplerConfig(),
                                         execution=ExecutionConfig(), station=StationConfig(),
                                         views_per_scene=None))
    out, grid, num_views = open_dataset_dir(job.out, PUSHES_FORMAT, job.voxel_size, generation,
                                            defaults, job.station)
    num_views = min(job.views_per_scene or num_views, num_views)  # Views per shard.
    skipped = read_skipped(out)
    done = {i for i in range(job.scenes) if (out / shard_name(i)).exists()}
    todo = [(job, i) for i in range(job.scenes) if i not in done and i not in skipped]

    def write_manifest() -> None:
        if not done:  # A manifest names at least one shard.
            return
        write_push_manifest(out, voxel_size=job.voxel_size, shape=grid.shape,
                            num_classes=NUM_CLASSES, num_views=num_views,
                            shards=[shard_name(i) for i in sorted(done)],
                            generation=generation)

    def record(result: tuple[int, str | None, dict | None]) -> None:
        i, name, skip = result
        if name is not None:
            done.add(i)
        else:
            skipped[i] = skip
            write_text_atomic(out / SKIPPED_FILE,
                              "".join(json.dumps(skipped[k]) + "\n" for k in sorted(skipped)))
        write_manifest()

    bar = tqdm(total=job.scenes, initial=job.scenes - len(todo), desc="pushes",
               disable=not progress)
    if job.workers <= 1 or len(todo) <= 1:
        for args in todo:
            record(_generate_one(args))
            bar.update()
    else:
        with multiprocessing.get_context("spawn").Pool(min(job.workers, len(todo))) as pool:
            for result in pool.imap_unordered(_generate_one, todo):
                record(result)
                bar.update()
    bar.close()
    write_manifest()  # Also when nothing was left to do (the job grew nothing, or shrank).
    return {"out": str(out), "shards": len(done),
            "skipped": sorted(k for k in skipped if k < job.scenes)}



@dataclass
class ScenePushes:
    """Push candidates for one scene file (``msdm push sample`` / ``push execute``).

    Attributes:
        station: the station holding the scene, arm at the last belief view.
        belief: the naive belief of the ``belief_views``.
        belief_views: the candidate views the belief was built from, in order.
        candidates: every sampled candidate, planned (``plan_ok`` True or False).
        q_start: the arm configuration the candidates were planned from, rad.
    """

    station: ShelfStation
    belief: Belief
    belief_views: list[int]
    candidates: list[PushCandidate]
    q_start: np.ndarray


def plan_scene_pushes(scene, seed: int, k: int = 10, views_before: int = 3,
                      voxel_size: float = 0.01,
                      sampler: PushSamplerConfig | None = None) -> ScenePushes:
    """Belief from ``views_before`` random views of ``scene`` (seeded by ``seed``), ``k``
    push candidates sampled from it with the same generator, each planned from the arm at
    the last belief view (as in the dataset, :func:`prepare_pushes`)."""
    if k < 1 or views_before < 1 or seed < 0:
        raise MsdmError(f"push sampling: need k >= 1, views_before >= 1 and seed >= 0, got "
                        f"{k}, {views_before}, {seed}")
    sampler = sampler or PushSamplerConfig()
    grid = VoxelGrid(voxel_size)
    station = ShelfStation(scene)
    rng = np.random.default_rng(seed)
    belief, views, candidates = prepare_pushes(station, grid, rng, views_before, sampler, k=k)
    q_start = station.arm_positions()
    planner = PushPlanner(make_kinematic_model(station.config.placement), grid=grid)
    planner.plan_candidates(candidates, q_start)
    return ScenePushes(station, belief, views, candidates, q_start)
