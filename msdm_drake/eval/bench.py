"""``msdm bench``: what each part of the pipeline costs, side by side with OctoMap.

Everything is measured in one scenario (``BenchConfig.scenario_name``: its compartment,
camera, candidate views, weights and msdm policy) on the same recorded observations:
:func:`record_frames` renders them once from a shipped handcrafted scene with the
:class:`~msdm_drake.scene.station.ShelfStation` (depth + labels from the first, middle and
last candidate view).
Each figure is the median wall time of ``repeats`` runs after one untimed warm-up, seconds.

* **Integration** of one frame: the naive update (:func:`~msdm_drake.mapping.naive_update.
  integrate`) and OctoMap's ``insertPointCloud`` at the same resolution, with the same rays
  and maximum range (:mod:`~msdm_drake.eval.octomap_compare`), their ratio and the agreement
  of the two occupied-voxel sets. The naive update runs under both of its hit rules
  (:class:`~msdm_drake.mapping.naive_update.SensorModel`). Under ``end_point``, OctoMap's own
  sensor model (the voxel that *contains* a ray's end point is hit), the two must agree:
  that is ``ratio`` and ``occupied``. The default ``surface_band`` rule marks the voxels whose
  *centre* lies on or just behind the measured surface (the ground truth counts a voxel
  occupied when its centre is inside an object), so a surface lands in voxels up to one apart
  from OctoMap's: ``ratio_surface_band`` and ``occupied_surface_band``, whose exact IoU stays
  well below 1 while nearly every occupied voxel of either has one of the other's within one
  voxel (``within_one_voxel``).
* **Information gain** (:class:`~msdm_drake.planning.information_gain.ViewRays`): the
  precomputation, all |V| single views, all view pairs and all views on K beliefs (the K
  predicted post-push beliefs of a decision), against the per-ray Python loop of
  :mod:`~msdm_drake.planning.reference_information_gain` (all single views, and the pairs of
  the first ``reference_pair_views`` views built from the reference's per-view visibilities):
  the largest relative difference and the ratio.
* **Networks**: v_o (one belief update) and v_a (K predicted pushes in one batch).
* **Pushes**: sampling and motion planning of K candidates; at the headline voxel size, the
  simulated execution of the ``slow_repeats`` best-ranked ones on the bench scene
  (:func:`bench_push_execution`).
* **Decision**: one full ``msdm`` decision with its stages (``DecisionInfo.timings``).
  :func:`benchmark_decision` times the same on a made-up two-box belief, with or without
  push motion planning (``plan_pushes``), outside ``msdm bench``.
* **Episode**: the wall time of a ``msdm`` episode of ``episode_budget`` actions on
  ``episode_scene`` in the episode Diagram (the arm simulated between views, pushes executed
  in physics; the 95 % completion stop is switched off so that it takes all its steps).
* **Scaling**: the same at every voxel size and (for the information gain) every |V|. Views
  beyond the shipped ones are jittered copies of them (information-gain timing only).

The shipped weights exist at 1 cm only (and a weights file that does not fit the current
network is replaced too); elsewhere the networks have random weights of the shipped
architecture, which costs the same; the result records which (``weights``). Beliefs: v_o's
after the recorded frames where its weights are shipped, else the naive update's.

``device`` is the torch device of the information gain (and of the policy's evaluations);
the networks run on the CPU. Peak memory is the process's ``ru_maxrss`` after each part.
"""

from __future__ import annotations

import copy
import dataclasses
import os
import platform
import resource
import statistics
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch
from pydrake.systems.sensors import CameraConfig

from msdm_drake.allocator import malloc_settings
from msdm_drake.data.push_execution import execute_push, rank_pushes
from msdm_drake.errors import MsdmError
from msdm_drake.eval.episode import DEMO_SCENE, WALL_SCENE, locate, run_episode
from msdm_drake.eval.octomap_compare import (
    frame_rays,
    import_octomap,
    insert_frame,
    occupied_agreement,
    octomap_occupied,
)
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.networks import CompletionNet
from msdm_drake.learning.push_model import PushModel
from msdm_drake.learning.push_net import PushNet
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.map_completion import StopRule
from msdm_drake.mapping.naive_update import (
    NaiveWeights,
    SensorModel,
    integrate,
    observation_evidence,
)
from msdm_drake.planning.actions import DecisionInfo, PushAction, ViewAction
from msdm_drake.planning.agents import make_policy
from msdm_drake.planning.information_gain import DEFAULT_RAY_STRIDE, ViewRays, binary_entropy
from msdm_drake.planning.msdm_policy import push_params, straight_line_sweep
from msdm_drake.planning.policies import PolicyConfig, PolicyResources
from msdm_drake.planning.push_motion import PushPlanner
from msdm_drake.planning.push_sampler import PushSamplerConfig, box_scene_belief, sample_pushes
from msdm_drake.planning.reference_information_gain import reference_visibility
from msdm_drake.scene.observation import Observation
from msdm_drake.scene.scene_file import load_scene
from msdm_drake.scene.shelf import ShelfPlacement
from msdm_drake.scene.station import ShelfStation, StationConfig
from msdm_drake.scene.views import CandidateViews, load_views, make_kinematic_model
from msdm_drake.systems.episode_diagram import (
    DEFAULT_SCENARIO,
    EpisodeConfig,
    load_episode_config,
)
from msdm_drake.timing import median_time

#: Result format tag.
FORMAT = "msdm-bench/1"
#: Largest camera jitter of the synthesized extra views: position (m) and rotation (rad).
_JITTER = (0.02, 0.05)


@dataclass
class BenchConfig:
    """What ``msdm bench`` measures.

    Attributes:
        voxel_sizes: grid voxel sizes of the scaling table, metres.
        view_counts: |V| of the information-gain scaling table.
        headline_voxel: voxel size of the headline figures and the targets, metres.
        headline_views: |V| of the headline information-gain figures.
        k_pushes: K of the stage figures (v_a on K, information gain on K predicted
            beliefs, push sampling and planning); the msdm decision and episode use the
            scenario's own K.
        device: torch device of the information gain, ``cpu`` or ``cuda``.
        repeats: timed runs per figure (median reported).
        slow_repeats: timed runs of the slow figures (push planning, decisions).
        scene: the scene whose frames are recorded (a shipped handcrafted one).
        frames: recorded frames (evenly spread over the candidate views).
        reference: time the per-ray Python reference of the information gain.
        reference_pair_views: the reference's pairs are those of the first this many views.
        episode_budget: actions of the timed episode (0: no episode).
        episode_scene: the timed episode's scene (default: the demo's, where msdm pushes).
        seed: seed of push sampling, decisions, jittered views and random weights.
        scenario_file: the file of named scenarios (None: the package's).
        scenario_name: the scenario whose station (compartment, camera, candidate views),
            weights and msdm policy every figure uses.
    """

    voxel_sizes: list[float] = field(default_factory=lambda: [0.01, 0.005])
    view_counts: list[int] = field(default_factory=lambda: [10, 30, 100])
    headline_voxel: float = 0.01
    headline_views: int = 30
    k_pushes: int = 10
    device: str = "cpu"
    repeats: int = 5
    slow_repeats: int = 3
    scene: str = WALL_SCENE
    frames: int = 3
    reference: bool = True
    reference_pair_views: int = 10
    episode_budget: int = 10
    episode_scene: str = DEMO_SCENE
    seed: int = 0
    scenario_file: str | None = None
    scenario_name: str = DEFAULT_SCENARIO

    def scenario(self) -> EpisodeConfig:
        """The scenario the figures are measured in (:func:`load_episode_config`)."""
        return load_episode_config(self.scenario_file, self.scenario_name)

    def validate(self) -> None:
        """Raise :class:`MsdmError` unless the settings are usable here."""
        clear_height = self.scenario().station.clear_height
        for h in self.voxel_sizes:
            try:
                VoxelGrid(h, clear_height)
            except MsdmError as e:
                raise MsdmError(f"bench: scenario {self.scenario_name}: {e}") from None
        if not self.voxel_sizes or not self.view_counts or min(self.view_counts) < 1:
            raise MsdmError("bench: need at least one voxel size and view counts >= 1")
        if self.repeats < 1 or self.slow_repeats < 1 or self.frames < 1 or self.k_pushes < 1:
            raise MsdmError("bench: repeats, slow_repeats, frames and k_pushes must be >= 1")
        if self.episode_budget < 0:
            raise MsdmError(f"bench: episode_budget must be >= 0, got {self.episode_budget}")
        check_device(self.device)


def check_device(device: str) -> torch.device:
    """``device`` as a torch device; :class:`MsdmError` for an unknown one or a missing GPU."""
    if device not in ("cpu", "cuda"):
        raise MsdmError(f"device {device!r}: expected cpu or cuda")
    if device == "cuda" and not torch.cuda.is_available():
        raise MsdmError(f"device cuda: no CUDA GPU is visible to torch {torch.__version__} "
                        f"(built {'with' if torch.version.cuda else 'without'} CUDA); "
                        f"use --device cpu")
    return torch.device(device)


# Measuring.


def peak_memory_mb() -> float:
    """The process's peak resident set so far (``ru_maxrss``), MiB."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


# Inputs.


@dataclass(eq=False)
class Recording:
    """The recorded frames and the station's views."""

    frames: list[Observation]
    views: CandidateViews
    scene: str


def record_frames(scene: str, frames: int, station_config: StationConfig) -> Recording:
    """Renders ``frames`` observations of ``scene`` from evenly spread candidate views."""
    path = locate(scene, "bench scene")
    station = ShelfStation(load_scene(path), station_config)
    views = station.views
    chosen = np.unique(np.linspace(0, len(views) - 1, frames).round().astype(int))
    return Recording([station.renderer.observe(int(k)) for k in chosen], views, path.stem)


def view_poses(views: CandidateViews, count: int, seed: int) -> list[np.ndarray]:
    """``count`` camera poses X_SC (4 x 4, S): the shipped views (evenly spread when fewer
    are asked for), then jittered copies of them (up to :data:`_JITTER`)."""
    shipped = [views.X_SC(k).GetAsMatrix4() for k in range(len(views))]
    if count <= len(shipped):
        return [shipped[k] for k in np.linspace(0, len(shipped) - 1, count).round().astype(int)]
    rng = np.random.default_rng(seed)
    poses = list(shipped)
    while len(poses) < count:
        T = shipped[len(poses) % len(shipped)].copy()
        axis = rng.normal(size=3)
        angle = rng.uniform(0, _JITTER[1])
        K = np.cross(np.eye(3), axis / np.linalg.norm(axis))
        R = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K
        T[:3, :3] = T[:3, :3] @ R
        T[:3, 3] += rng.uniform(-_JITTER[0], _JITTER[0], 3)
        poses.append(T)
    return poses


@dataclass(eq=False)
class Models:
    """v_o and v_a on one grid, and whether their weights are the shipped ones."""

    completion: CompletionModel
    push: PushModel
    weights: str  # "shipped" or "random (<why>)"


def _random_model(cls, path: str, grid: VoxelGrid):
    """A model of ``cls`` on ``grid`` with random weights and the architecture of the weights
    file at ``path`` (its network config with ``grid``'s shape), or the current defaults
    where the file does not load."""
    try:
        shipped = cls.load(locate(path, "weights")).net.config
    except MsdmError:
        return cls.create(grid)
    if cls is PushModel:
        return PushModel(PushNet(dataclasses.replace(shipped, voxel_size=grid.voxel_size,
                                                     shape=grid.shape)))
    return CompletionModel(CompletionNet(dataclasses.replace(shipped, shape=grid.shape)),
                           grid.voxel_size)


def load_models(grid: VoxelGrid, completion_path: str, push_path: str, seed: int) -> Models:
    """The shipped models when they fit ``grid`` and the current networks, else models of
    their architecture (the current defaults where a file does not fit) with random
    weights, seeded."""
    torch.manual_seed(seed)
    reasons, nets = [], {}
    for kind, cls, path in (("completion", CompletionModel, completion_path),
                            ("push", PushModel, push_path)):
        try:
            nets[kind] = cls.load(locate(path, f"{kind} weights"), grid)
        except MsdmError as error:
            reasons.append(f"{kind}: {error}")
            nets[kind] = _random_model(cls, path, grid)
    weights = "shipped" if not reasons else "random (" + "; ".join(reasons) + ")"
    return Models(nets["completion"], nets["push"], weights)


def belief_of(grid: VoxelGrid, frames: Sequence[Observation], models: Models) -> Belief:
    """The belief after the frames: v_o's with shipped weights, else the naive update's."""
    belief = Belief.prior(grid)
    for obs in frames:
        if models.weights == "shipped":
            belief = models.completion.update(belief, observation_evidence(grid, obs))
        else:
            belief = integrate(belief, obs, grid, NaiveWeights())
    return belief


# The parts.


def bench_integration(grid: VoxelGrid, obs: Observation, repeats: int,
                      octomap: bool = True) -> dict:
    """Naive update under both hit rules and (with ``octomap``) OctoMap on one frame (module
    docstring). ``naive_s`` / ``occupied_surface_band`` are the default rule's; ``ratio`` and
    ``occupied`` compare OctoMap with the naive update under its own ``end_point`` rule."""
    weights = NaiveWeights()
    end_point = SensorModel(hit_rule="end_point")

    def ours(sensor: SensorModel | None = None) -> Belief:
        return integrate(Belief.prior(grid), obs, grid, weights, sensor)

    result = {"pixels": int(np.asarray(obs.depth).size),
              "naive_s": median_time(ours, repeats),
              "naive_end_point_s": median_time(lambda: ours(end_point), repeats)}
    if not octomap:
        return result
    module = import_octomap()
    points, origin, on_object = frame_rays(obs)
    result["octomap_rays"] = len(points)
    result["octomap_s"] = median_time(
        lambda: insert_frame(module, grid.voxel_size, points, origin), repeats)
    result["ratio"] = result["octomap_s"] / result["naive_end_point_s"]
    result["ratio_surface_band"] = result["octomap_s"] / result["naive_s"]
    theirs = octomap_occupied(insert_frame(module, grid.voxel_size, points, origin), grid)
    result["occupied"] = occupied_agreement(ours(end_point).p_occupied() > 0.5, theirs, points,
                                            on_object, grid)
    result["occupied_surface_band"] = occupied_agreement(ours().p_occupied() > 0.5, theirs,
                                                         points, on_object, grid)
    return result


def _reference_gains(grid: VoxelGrid, poses: Sequence[np.ndarray], p: np.ndarray,
                     stride: int, pair_views: int, camera: CameraConfig | None) -> dict:
    """The per-ray Python reference: single gains of all views, pair gains of the first
    ``pair_views`` views (from the per-view visibilities, one loop over voxels per pair)."""
    from pydrake.math import RigidTransform

    flat = np.asarray(p, float).ravel()
    entropy = binary_entropy(torch.from_numpy(flat)).numpy().tolist()
    started = time.perf_counter()
    visible = [reference_visibility(grid, RigidTransform(T), p, camera, stride=stride)
               for T in poses]
    singles = [sum(entropy[k] * v for k, v in vis.items()) for vis in visible]
    views_s = time.perf_counter() - started
    started = time.perf_counter()
    pairs = {}
    for a in range(min(pair_views, len(poses))):
        for b in range(a + 1, min(pair_views, len(poses))):
            va, vb = visible[a], visible[b]
            pairs[a, b] = sum(entropy[k] * max(va.get(k, 0.0), vb.get(k, 0.0))
                              for k in va.keys() | vb.keys())
    pairs_s = time.perf_counter() - started
    return {"singles": singles, "pairs": pairs, "views_s": views_s, "pairs_s": pairs_s}


def bench_information_gain(grid: VoxelGrid, poses: Sequence[np.ndarray], p: np.ndarray,
                           k: int, repeats: int, device: torch.device, reference: bool = False,
                           reference_pair_views: int = 10,
                           camera: CameraConfig | None = None) -> dict:
    """ViewRays precomputation and evaluators (module docstring) with ``camera`` (None: the
    wrist camera), optionally against the reference."""
    sync = torch.cuda.synchronize if device.type == "cuda" else (lambda: None)
    started = time.perf_counter()
    rays = ViewRays.build(grid, poses, camera, device=device)
    build_s = time.perf_counter() - started
    p_t = torch.as_tensor(p, dtype=torch.float32, device=device)
    batch = p_t.expand(k, *p_t.shape).contiguous()
    result = {"views": len(poses), "steps": rays.num_steps, "build_s": build_s,
              "views_s": median_time(lambda: rays.information_gain(p_t), repeats, sync),
              "pairs_s": median_time(lambda: rays.pair_information_gain(p_t), repeats, sync),
              "batch_k": k,
              "batch_s": median_time(lambda: rays.information_gain_batch(batch), repeats, sync)}
    if reference:
        ref = _reference_gains(grid, poses, p, rays.stride, reference_pair_views, camera)
        singles = rays.information_gain(p_t).double().cpu().numpy()
        pairs = rays.pair_information_gain(p_t).double().cpu().numpy()
        rel = [abs(singles[a] - g) / max(abs(g), 1e-12) for a, g in enumerate(ref["singles"])]
        rel += [abs(pairs[a, b] - g) / max(abs(g), 1e-12) for (a, b), g in ref["pairs"].items()]
        n_pairs = len(poses) * (len(poses) - 1) // 2
        per_pair = ref["pairs_s"] / max(len(ref["pairs"]), 1)
        result["reference"] = {
            "views_s": ref["views_s"], "pairs_measured": len(ref["pairs"]),
            "pairs_measured_s": ref["pairs_s"],
            "pairs_all_s": ref["views_s"] + per_pair * n_pairs,
            "max_rel_diff": float(max(rel)),
            "views_ratio": ref["views_s"] / result["views_s"],
            "pairs_ratio": (ref["views_s"] + per_pair * n_pairs) / result["pairs_s"]}
    return result


def _zetas(grid: VoxelGrid, belief: Belief, k: int, seed: int) -> list:
    """K push parametrizations from the belief's push candidates (straight-line sweeps);
    repeated when fewer are sampled, a fixed push when none is."""
    from msdm_drake.planning.push_sampler import PushCandidate

    candidates = sample_pushes(belief, PushSamplerConfig(), seed, k) or [
        PushCandidate.between([0.0, 0.05, 0.05], [0.0, 0.15, 0.05])]
    out = []
    for i in range(k):
        c = candidates[i % len(candidates)]
        c.swept = straight_line_sweep(grid, c)
        out.append(push_params(c))
    return out


def bench_networks(grid: VoxelGrid, models: Models, frames: Sequence[Observation], k: int,
                   repeats: int, seed: int) -> dict:
    """v_o on one frame's evidence and v_a on K pushes of the belief after the frames."""
    belief = belief_of(grid, frames, models)
    evidence = observation_evidence(grid, frames[-1])
    zetas = _zetas(grid, belief, k, seed)
    return {"weights": models.weights,
            "v_o_s": median_time(lambda: models.completion.update(belief, evidence), repeats),
            "v_a_k": k,
            "v_a_s": median_time(lambda: models.push.predict_batch(belief, zetas), repeats)}


def bench_pushes(grid: VoxelGrid, belief: Belief, planner: PushPlanner, q: np.ndarray, k: int,
                 repeats: int, seed: int) -> dict:
    """Sampling and motion planning of K candidates from the arm at ``q`` (seeds seed + r)."""
    sampling, planning, counts, planned = [], [], [], []
    for r in range(repeats + 1):  # run 0: warm-up
        started = time.perf_counter()
        candidates = sample_pushes(belief, PushSamplerConfig(), seed + r, k)
        sampled = time.perf_counter()
        ok = planner.plan_candidates(candidates, q)
        if r:
            sampling.append(sampled - started)
            planning.append(time.perf_counter() - sampled)
            counts.append(len(candidates))
            planned.append(len(ok))
    return {"k": k, "sampling_s": statistics.median(sampling),
            "planning_s": statistics.median(planning),
            "candidates": statistics.median(counts), "planned": statistics.median(planned)}


def bench_push_execution(scene: str, station_config: StationConfig, grid: VoxelGrid,
                         belief: Belief, q: np.ndarray, k: int, count: int, seed: int) -> dict:
    """Simulated execution of the ``count`` best-ranked (:func:`~msdm_drake.data.
    push_execution.rank_pushes`) of K candidates planned from ``q`` on ``scene``, each from
    the scene's resting state. Wall times are those of the simulation loop
    (``PushOutcome.wall_time``); ``max_wall_s`` is the slowest push."""
    station = ShelfStation(load_scene(locate(scene, "bench scene")), station_config)
    planner = PushPlanner(make_kinematic_model(station_config.placement), grid=grid)
    planned = planner.plan_candidates(sample_pushes(belief, PushSamplerConfig(), seed, k), q)
    ranked = rank_pushes(belief, planned)[:count]
    start = station.context.Clone()
    runs = []
    for candidate in ranked:
        station.context.SetStateAndParametersFrom(start)
        outcome = execute_push(station, candidate.plan)
        runs.append({"wall_s": outcome.wall_time, "sim_s": outcome.sim_time,
                     "objects": len(station.scene.objects),
                     "simulated_objects": len(outcome.simulated),
                     "completed": outcome.completed})
    walls = [r["wall_s"] for r in runs]
    return {"pushes": len(runs),
            "median_wall_s": statistics.median(walls) if walls else None,
            "max_wall_s": max(walls) if walls else None,
            "median_sim_s": statistics.median(r["sim_s"] for r in runs) if runs else None,
            "runs": runs}


def bench_decision(grid: VoxelGrid, views: CandidateViews, models: Models, belief: Belief,
                   q: np.ndarray, repeats: int, seed: int, scenario: EpisodeConfig,
                   device: str, taken: list[int]) -> dict:
    """Median stage timings of one ``msdm`` decision under ``scenario``'s policy (its K;
    fresh episode each repeat) at the first step its push rules allow a push (step
    ``max(1, first_push_step)``, the frames' ``views`` already taken), so that the decision
    weighs pushes against views."""
    planner = PushPlanner(make_kinematic_model(scenario.station.placement), grid=grid)
    config = dataclasses.replace(scenario.policy, device=device)
    k = config.k_pushes
    started = time.perf_counter()
    resources = PolicyResources.build(views, grid, config, camera=scenario.station.camera,
                                      completion_model=models.completion,
                                      push_model=models.push, push_planner=planner)
    setup_s = time.perf_counter() - started
    policy = make_policy("msdm", resources)
    timings: dict[str, list[float]] = {}
    actions = []
    step = max(1, config.push_rules.first_push_step)
    for r in range(repeats + 1):  # run 0: warm-up
        policy.reset(seed + r)
        for view in taken:
            policy.observe(ViewAction(view))
        info = DecisionInfo()
        action = policy.decide(belief, q, step, info)
        if r:
            for stage, seconds in info.timings.items():
                timings.setdefault(stage, []).append(seconds)
            actions.append(type(action).__name__)
    return {"views": len(views), "k": k, "step": step, "weights": models.weights,
            "rays_setup_s": setup_s,
            "stages_s": {s: statistics.median(v) for s, v in timings.items()},
            "total_s": statistics.median(timings["total"]), "actions": actions}


def benchmark_decision(voxel_size: float = 0.01, k: int = 10, repeats: int = 3,
                       seed: int = 0, lazy_planning: bool = False, plan_pushes: bool = True,
                       stride: int = DEFAULT_RAY_STRIDE,
                       push_model_path: str | None = None) -> dict:
    """Median wall time per stage of one ``msdm`` decision, seconds, on a made-up belief (no
    recorded frames; :func:`bench_decision` is ``msdm bench``'s, on recorded ones).

    Setup (not timed in the stages): the default candidate views (``load_views``), their rays
    at ``stride`` px, a push model (``push_model_path``, else an untrained
    ``PushModel.create`` seeded with ``seed``: same cost), the push planner on the default
    shelf placement. ``plan_pushes`` False leaves the planner out: the pushes are not
    motion-planned (each gets its straight-line gripper sweep), which times the rest of a
    decision alone. The belief is a two-box scene (two confident boxes, free around them,
    unknown behind them: :func:`~msdm_drake.planning.push_sampler.box_scene_belief`), the arm
    at view 0; each repeat is a fresh episode (``reset(seed + r)``) deciding at step 1.

    Returns:
        ``voxel_size``, ``stride``, ``views``, ``k``, ``threads``, ``lazy_planning``,
        ``plan_pushes``, ``setup_s`` and per stage (``view_ig``, ``push_sampling``,
        ``push_planning``, ``push_prediction``, ``push_ig``, ``total``) the median wall
        seconds (``<stage>_s``), ``cpu_s`` the median process CPU seconds of a decision
        (all threads; steadier than wall time on a shared machine), plus the median numbers
        of candidates, planned candidates and the actions taken.
    """
    started = time.perf_counter()
    grid = VoxelGrid(voxel_size)
    model = make_kinematic_model(ShelfPlacement())
    views = load_views(model=model)
    torch.manual_seed(seed)
    push_model = (PushModel.load(push_model_path, grid) if push_model_path
                  else PushModel.create(grid))
    planner = PushPlanner(make_kinematic_model(ShelfPlacement()), grid=grid) if plan_pushes \
        else None  # None: the policy gives the pushes straight-line sweeps, plans none.
    config = PolicyConfig(k_pushes=k, lazy_planning=lazy_planning, ray_stride=stride)
    resources = PolicyResources.build(views, grid, config, push_model=push_model,
                                      push_planner=planner)
    policy = make_policy("msdm", resources)
    belief = _boxes_belief(grid, [([-0.25, 0.08, 0.0], [-0.12, 0.16, 0.2]),
                                  ([0.05, 0.12, 0.0], [0.15, 0.2, 0.15])])
    setup = time.perf_counter() - started
    stages = ("view_ig", "push_sampling", "push_planning", "push_prediction", "push_ig",
              "total")
    times = {s: [] for s in stages}
    cpu = []
    counts = {"candidates": [], "planned": []}
    actions = []
    for r in range(repeats):
        policy.reset(seed + r)
        info = DecisionInfo()
        cpu_started = time.process_time()
        action = policy.decide(belief, views.q[0], 1, info)
        cpu.append(time.process_time() - cpu_started)
        for s in stages:
            times[s].append(info.timings.get(s, 0.0))
        counts["candidates"].append(info.values.get("push_candidates", 0.0))
        counts["planned"].append(info.values.get("push_planned", 0.0))
        actions.append("push" if isinstance(action, PushAction) else "view")
    result = {"voxel_size": voxel_size, "stride": stride, "views": len(views), "k": k,
              "threads": torch.get_num_threads(), "lazy_planning": lazy_planning,
              "plan_pushes": plan_pushes, "setup_s": setup}
    result.update({f"{s}_s": statistics.median(v) for s, v in times.items()})
    result["cpu_s"] = statistics.median(cpu)
    result.update({s: statistics.median(v) for s, v in counts.items()})
    result["actions"] = actions
    return result


def _boxes_belief(grid: VoxelGrid, boxes, confidence: float = 0.9) -> Belief:
    """Confident boxes ``[(min_S, max_S), ...]``, unknown behind them (seen from the opening),
    free elsewhere: :func:`~msdm_drake.planning.push_sampler.box_scene_belief` of several
    boxes."""
    singles = [box_scene_belief(grid, lo, hi, confidence) for lo, hi in boxes]
    occupied = np.any([b.alpha > 1 for b in singles], axis=0)
    unknown = np.any([(b.alpha == 1) & (b.beta == 1) for b in singles], axis=0) & ~occupied
    evidence = np.float32(confidence / (1.0 - confidence))
    belief = Belief.prior(grid)
    belief.alpha[occupied] = evidence
    belief.beta[~occupied & ~unknown] = evidence
    return belief


def bench_episode(scene: str, budget: int, seed: int, models: Models,
                  scenario: EpisodeConfig, device: str, kinematic_views: bool = False) -> dict:
    """Wall time of one ``msdm`` episode of ``budget`` actions in ``scenario`` (no completion
    stop; view moves at the planner's speed unless ``kinematic_views``)."""
    config = copy.deepcopy(scenario)
    config.policy = dataclasses.replace(config.policy, stop=StopRule("voxels", 1.0),
                                        device=device)
    with tempfile.TemporaryDirectory() as tmp:
        if models.weights != "shipped":  # The episode loads weights from files.
            card = {"note": "random weights written by msdm bench"}
            config.completion_weights = str(Path(tmp) / "completion.pt")
            config.push_weights = str(Path(tmp) / "push.pt")
            models.completion.save(config.completion_weights, card)
            models.push.save(config.push_weights, card)
        started = time.perf_counter()
        record = run_episode(locate(scene, "bench scene"), "msdm", budget, seed, config,
                             kinematic_views=kinematic_views)
        wall = time.perf_counter() - started
    final = record["final"]
    decisions = [s["decision_s"] for s in record["steps"]]
    return {"scene": record["scene"], "budget": budget, "steps": final["steps"],
            "pushes": final["pushes"],
            "stop": final["stop"], "wall_s": wall, "sim_time": final["sim_time"],
            "decision_median_s": statistics.median(decisions) if decisions else None,
            "kinematic_views": kinematic_views, "weights": models.weights}


# The run.


def _machine(device: torch.device) -> dict:
    from importlib.metadata import version

    info = {"cores": os.cpu_count(), "load_average_1min": round(os.getloadavg()[0], 2),
            "python": platform.python_version(), "torch": torch.__version__,
            "drake": version("drake"), "device": str(device),
            "torch_threads": torch.get_num_threads(),
            "omp_num_threads": os.environ.get("OMP_NUM_THREADS"),
            "malloc": malloc_settings()}
    if device.type == "cuda":
        info["gpu"] = torch.cuda.get_device_name(device)
    return info


def targets(headline: dict) -> list[dict]:
    """The timing targets (at the headline voxel size, |V| and K) against the figures."""
    def row(name, value, limit, kind):
        met = value is not None and (value >= limit if kind == ">=" else value <= limit)
        return {"target": name, "value": value, "limit": limit, "kind": kind, "met": bool(met)}

    integration = headline.get("integration", {})
    ig = headline.get("information_gain", {})
    rows = [row("naive integration speed-up over OctoMap", integration.get("ratio"), 10.0, ">="),
            row("occupied-set IoU with OctoMap", integration.get("occupied", {}).get("iou"),
                0.9, ">="),
            row("IG all views (s)", ig.get("views_s"), 0.1, "<="),
            row("IG all view pairs (s)", ig.get("pairs_s"), 0.3, "<="),
            row("one msdm decision (s)", headline.get("decision", {}).get("total_s"), 1.5, "<=")]
    if headline.get("push_execution", {}).get("pushes"):
        rows.append(row("slowest simulated push (s)", headline["push_execution"]["max_wall_s"],
                        5.0, "<="))
    if "episode" in headline:
        rows.append(row("msdm episode wall time (s)", headline["episode"]["wall_s"], 60.0, "<="))
    if "decision_5mm" in headline:
        rows.append(row("one msdm decision at 5 mm (s)", headline["decision_5mm"]["total_s"],
                        5.0, "<="))
    return rows


def run_bench(config: BenchConfig, progress: Callable[[str], None] = lambda _: None) -> dict:
    """All measurements of ``config`` (module docstring) as one JSON-able dict."""
    config.validate()
    device = check_device(config.device)
    started = time.perf_counter()
    episode = config.scenario()
    memory = {}
    progress(f"recording {config.frames} frames of {config.scene} "
             f"(scenario {config.scenario_name})")
    recording = record_frames(config.scene, config.frames, episode.station)
    q = recording.views.q[recording.frames[-1].view]
    memory["frames"] = peak_memory_mb()
    scaling, headline = [], {}
    sizes = sorted(set(config.voxel_sizes) | {config.headline_voxel}, reverse=True)
    for h in sizes:
        grid = VoxelGrid(h, episode.station.clear_height)
        progress(f"{h * 1000:g} mm: integration")
        row = {"voxel_size": h,
               "integration": bench_integration(grid, recording.frames[0], config.repeats)}
        models = load_models(grid, episode.completion_weights, episode.push_weights, config.seed)
        belief = belief_of(grid, recording.frames, models)
        progress(f"{h * 1000:g} mm: networks")
        row["networks"] = bench_networks(grid, models, recording.frames, config.k_pushes,
                                         config.repeats, config.seed)
        row["information_gain"] = []
        for count in sorted(set(config.view_counts) | {config.headline_views}):
            progress(f"{h * 1000:g} mm: information gain, {count} views")
            reference = config.reference and h == config.headline_voxel and (
                count == config.headline_views)
            row["information_gain"].append(bench_information_gain(
                grid, view_poses(recording.views, count, config.seed), belief.p_occupied(),
                config.k_pushes, config.repeats, device, reference, config.reference_pair_views,
                episode.station.camera))
        progress(f"{h * 1000:g} mm: push sampling and planning")
        planner = PushPlanner(make_kinematic_model(episode.station.placement), grid=grid)
        row["pushes"] = bench_pushes(grid, belief, planner, q, config.k_pushes,
                                     config.slow_repeats, config.seed)
        progress(f"{h * 1000:g} mm: msdm decision")
        row["decision"] = bench_decision(grid, recording.views, models, belief, q,
                                         config.slow_repeats, config.seed, episode,
                                         config.device, [f.view for f in recording.frames])
        memory[f"{h * 1000:g}mm"] = peak_memory_mb()
        scaling.append(row)
        if h == config.headline_voxel:
            ig = next(r for r in row["information_gain"] if r["views"] == config.headline_views)
            headline = {"voxel_size": h, "views": config.headline_views, "k": config.k_pushes,
                        "integration": row["integration"], "information_gain": ig,
                        "networks": row["networks"], "pushes": row["pushes"],
                        "decision": row["decision"]}
            progress(f"push execution, {config.slow_repeats} pushes")
            headline["push_execution"] = bench_push_execution(
                config.scene, episode.station, grid, belief, q, config.k_pushes,
                config.slow_repeats, config.seed)
            if config.episode_budget:
                progress(f"msdm episode, {config.episode_budget} actions")
                headline["episode"] = bench_episode(config.episode_scene, config.episode_budget,
                                                    config.seed, models, episode,
                                                    config.device)
                memory["episode"] = peak_memory_mb()
        if abs(h - 0.005) < 1e-12 and headline is not None:
            headline["decision_5mm"] = row["decision"]
    headline["targets"] = targets(headline)
    return {"format": FORMAT, "machine": _machine(device),
            "config": dataclasses.asdict(config), "scene": recording.scene,
            "frames": [int(f.view) for f in recording.frames], "headline": headline,
            "scaling": scaling, "peak_memory_mb": memory,
            "wall_s": time.perf_counter() - started}
