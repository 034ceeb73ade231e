"""One episode: an agent maps a scene in the simulated Diagram; the docs/design.md episode record.

:func:`run_episode` builds the episode Diagram (:func:`~msdm_drake.systems.episode_diagram.
build_episode_diagram`), simulates it with a Drake ``Simulator`` until the planner is done
(budget spent or the belief complete), and returns the record::

    {"scene": "hc_00_wall", "agent": "msdm", "budget": 10, "seed": 0,
     "steps": [{"t": 1, "action": "view", "view": 17, "occ_iou": 0.61, "sem_miou": 0.40,
                "occ_ece": 0.03, "sem_mece": 0.21, "completion": 0.55, "decision_s": 0.8,
                "decision": {"timings": {...}, "values": {...}, "unplanned_pushes": 0},
                "sim_time": 3.1}, ...],
     "final": {"occ_iou": ..., "sem_miou": ..., "occ_ece": ..., "sem_mece": ...,
               "completion": ..., "pushes": 1, "steps": 6, "failed_pushes": 0,
               "stop": "budget", "objects_off_shelf": [], "sim_time": 41.2, "wall_s": 95.0}}

A push step has ``"push": {"start": [x, y, z], "end": [x, y, z], "length": m,
"objects_moved": [{"index": i, "class": name, "distance": m}]}`` (frame S, metres; the
objects whose origin the push displaced by more than :data:`MOVED_DISTANCE`) instead of
``"view"``; a step whose chosen push could not be executed carries ``"failed_push":
reason`` and is its fallback view, or, for a push aborted inside the shelf, a push step
whose belief forgot the push's region (:mod:`~msdm_drake.systems.planner_system`).
``final["pushes"]`` counts the pushes carried out, ``final["failed_pushes"]`` the others.

Every step and ``final`` also carry ``occ_confusion`` (``[tp, fp, fn, tn]`` voxels of
p(occupied) > 0.5 against the ground truth: a report pools them into the authors' occupancy
figure) and ``hidden_occ_recall`` / ``hidden_sem_recall``
(:func:`~msdm_drake.mapping.metrics.hidden_object_recall`; null without hidden objects);
``final["hidden_objects"]`` lists the objects no candidate view saw at the start
(:mod:`~msdm_drake.eval.hidden_objects`).
``final`` has an ``"error"`` when the episode ended on an error (no motion to a view, or the
simulated- or wall-time limit).

**Ground truth is the current scene.** Each step's metrics compare the belief right after
the step with the ground truth of the objects where the simulation has them then (poses from
the plant; recomputed only when they moved). Objects whose origin has left the shelf's box
(pushed off, fallen) are listed in ``final["objects_off_shelf"]``; they occupy no voxel.

``decision`` is the policy's :class:`~msdm_drake.planning.actions.DecisionInfo`: wall time
per stage, the scalars it recorded (gains, ...) and how many push candidates had no motion
plan; ``sim_time`` is the simulated time at which the belief had taken the step in.

Same scene, agent, budget, seed and config give the same record, timings (``decision_s``,
``decision["timings"]``, ``wall_s``) aside.

An ``observer`` (:data:`EpisodeObserver`) sees each step's belief and ground truth as its
metrics are taken, and the final ones once more at the end (step index None): the batch's
reliability bins and experiments that need the maps themselves read them there, instead of
from a saved file.
"""

from __future__ import annotations

import copy
import time
from collections.abc import Callable
from importlib.resources import files
from pathlib import Path

import numpy as np
from pydrake.math import RollPitchYaw
from pydrake.systems.analysis import ApplySimulatorConfig, Simulator
from pydrake.systems.framework import EventStatus

from msdm_drake.errors import MsdmError
from msdm_drake.eval.hidden_objects import hidden_objects
from msdm_drake.eval.results import executed_pushes
from msdm_drake.files import atomic_write, check_output_file
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.push_model import PushModel
from msdm_drake.lifetime import release_diagram
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.ground_truth import GroundTruth, ground_truth
from msdm_drake.mapping.metrics import (
    evaluate_belief,
    hidden_object_recall,
    occupancy_confusion,
)
from msdm_drake.planning.actions import Policy
from msdm_drake.planning.agents import make_policy
from msdm_drake.planning.policies import PolicyResources
from msdm_drake.planning.push_motion import PushPlanner
from msdm_drake.scene.scene_file import Scene, SceneObject, load_scene, save_scene
from msdm_drake.scene.shelf import WORKSPACE_MAX, WORKSPACE_MIN
from msdm_drake.scene.sleeping_objects import SleepingObjects
from msdm_drake.scene.views import load_views, make_kinematic_model
from msdm_drake.systems.episode_diagram import (
    EpisodeConfig,
    EpisodeDiagram,
    build_episode_diagram,
)
from msdm_drake.systems.planner_system import StepRecord

#: The learned models each agent needs.
MODELS_NEEDED = {"random": (), "rmc": ("completion",), "msm": ("completion",),
                 "msdm": ("completion", "push"), "vpp": ("completion", "push")}
#: The package's data (``models/``: the shipped weights; ``scenarios/``: the scenario file and
#: the demo scenes), where :func:`locate` looks after the working directory.
PACKAGE_DATA = files("msdm_drake")
#: The scene of ``msdm demo``: a corner scene where msdm takes two views, pushes, and ends
#: above msm (one of the handcrafted scenes, ``hc_16_corner``).
DEMO_SCENE = "scenarios/hc_16_corner.yaml"
#: A handcrafted scene of five objects before a wall (``hc_00_wall``): the scene of the
#: bench's frames.
WALL_SCENE = "scenarios/hc_00_wall.yaml"
#: An object whose origin is farther than this outside the shelf's box has left it, m.
_OFF_SHELF_MARGIN = 0.02
#: An object whose origin moved farther than this during a step has moved, m.
MOVED_DISTANCE = 0.005
#: ``observer(step, belief, truth)``: the 0-based step index (None for the episode's final
#: state), the belief after it and the ground truth then, both read-only.
EpisodeObserver = Callable[[int | None, Belief, GroundTruth], None]


def locate(path: str | Path, what: str) -> Path:
    """``path`` as given if it exists (absolute, or relative to the working directory), else
    relative to the package's data (:data:`PACKAGE_DATA`, e.g. ``models/completion.pt``);
    :class:`MsdmError` naming ``what`` if neither exists."""
    path = Path(path)
    if path.exists() or path.is_absolute():
        if not path.exists():
            raise MsdmError(f"{what} {path} does not exist")
        return path
    packaged = Path(str(PACKAGE_DATA / path.as_posix()))
    if packaged.exists():
        return packaged
    raise MsdmError(f"{what} {path} does not exist (looked in {Path.cwd()} and in the "
                    f"package's data, {PACKAGE_DATA})")


def _train_hint(kind: str, path: str) -> str:
    data = "maps" if kind == "completion" else "pushes"
    return (f"train it with `msdm train {kind} --data DIR --out {path}` "
            f"(DIR from `msdm generate {data}`)")


def model_files(agent: str, config: EpisodeConfig) -> dict[str, Path]:
    """The weights files of the learned models ``agent`` needs, by kind (``completion``,
    ``push``), located (:func:`locate`) but not read.

    Raises:
        MsdmError: unknown agent, or a missing weights file (the message names the file and
            how to make it).
    """
    if agent not in MODELS_NEEDED:
        raise MsdmError(f"unknown agent {agent!r}; expected one of {', '.join(MODELS_NEEDED)}")
    files = {}
    for kind in MODELS_NEEDED[agent]:
        path = config.completion_weights if kind == "completion" else config.push_weights
        try:
            files[kind] = locate(path, f"{kind} model weights")
        except MsdmError as e:
            raise MsdmError(f"agent {agent} needs the {kind} model: {e}; "
                            f"{_train_hint(kind, path)}") from None
    return files


def load_models(agent: str, config: EpisodeConfig) -> dict:
    """The learned models ``agent`` needs, by kind, checked against the config's grid
    (:class:`MsdmError` for a missing or unfit weights file)."""
    return {kind: (CompletionModel if kind == "completion" else PushModel).load(path, config.grid)
            for kind, path in model_files(agent, config).items()}


def make_agent(agent: str, config: EpisodeConfig) -> tuple[Policy, CompletionModel | None]:
    """The policy ``agent`` with its resources, and the completion model (or None)."""
    models = load_models(agent, config)
    placement = config.station.placement
    views = load_views(placement, config.station.views)
    planner = None
    if "push" in models:
        planner = PushPlanner(make_kinematic_model(placement), grid=config.grid)
    resources = PolicyResources.build(views, config.grid, config.policy,
                                      camera=config.station.camera,
                                      completion_model=models.get("completion"),
                                      push_model=models.get("push"), push_planner=planner)
    return make_policy(agent, resources), models.get("completion")


def object_poses_now(episode: EpisodeDiagram, context) -> list:
    """Poses X_SO of the scene's objects where the simulation (root ``context``) has them."""
    station = episode.station
    plant = station.plant
    plant_context = plant.GetMyContextFromRoot(context)
    X_SW = station.X_WS.inverse()
    return [X_SW.multiply(plant.EvalBodyPoseInWorld(plant_context, plant.get_body(body)))
            for body in station.object_bodies]


def scene_at(scene: Scene, poses: list) -> tuple[Scene, list[int]]:
    """``scene`` with its objects at ``poses`` (X_SO), and the indices of the objects that
    have left the shelf's box (left out of the returned scene)."""
    objects, off = [], []
    low, high = WORKSPACE_MIN - _OFF_SHELF_MARGIN, WORKSPACE_MAX + _OFF_SHELF_MARGIN
    for i, (X_SO, obj) in enumerate(zip(poses, scene.objects)):
        p = X_SO.translation()
        if np.any(p < low) or np.any(p > high):
            off.append(i)
            continue
        rpy = np.rad2deg(RollPitchYaw(X_SO.rotation()).vector())
        objects.append(SceneObject(obj.class_name, tuple(float(v) for v in p),
                                   tuple(float(v) for v in rpy), obj.scale))
    return Scene(tuple(objects), scene.name), off


class _SceneTracker:
    """The objects' poses at each step, the scene they make now (``scene``, off-shelf objects
    left out) and its ground truth (recomputed only when the objects moved)."""

    def __init__(self, episode: EpisodeDiagram):
        self._episode = episode
        self._key: bytes | None = None
        self.truth: GroundTruth | None = None
        self.off_shelf: list[int] = []
        #: The scene index of each object of ``scene`` (those off the shelf left out).
        self.kept: list[int] = list(range(len(episode.station.scene.objects)))
        scene = episode.station.scene
        self.scene: Scene = scene
        self.positions = np.array([o.xyz for o in scene.objects], float).reshape(-1, 3)

    def update(self, context) -> tuple[GroundTruth, list[dict]]:
        """The current ground truth, and the objects that moved (more than
        :data:`MOVED_DISTANCE`) since the last update: ``[{"index", "class", "distance"}]``."""
        episode = self._episode
        poses = object_poses_now(episode, context)
        positions = np.array([X.translation() for X in poses], float).reshape(-1, 3)
        distance = np.linalg.norm(positions - self.positions, axis=1)
        objects = episode.station.scene.objects
        moved = [{"index": int(i), "class": objects[i].class_name,
                  "distance": round(float(distance[i]), 4)}
                 for i in np.flatnonzero(distance > MOVED_DISTANCE)]
        self.positions = positions
        scene, off = scene_at(episode.station.scene, poses)
        self.scene = scene
        key = (np.round([o.xyz + o.rpy_deg for o in scene.objects], 4).tobytes()
               + np.array(off, np.int64).tobytes())
        if key != self._key:
            self.truth = ground_truth(scene, episode.grid, episode.station.catalog)
            self._key, self.off_shelf = key, off
            self.kept = [i for i in range(len(objects)) if i not in set(off)]
        return self.truth, moved

    def now_indices(self, indices) -> list[int]:
        """The given scene indices as indices into the current ``scene`` (off-shelf objects
        dropped)."""
        wanted = set(indices)
        return [c for c, i in enumerate(self.kept) if i in wanted]


def _metrics(belief: Belief, truth: GroundTruth, hidden: list[int]) -> dict:
    """The map metrics, the occupancy confusion counts and the hidden-object recall
    (``hidden``: indices into ``truth``'s objects)."""
    metrics = {k: float(v) for k, v in evaluate_belief(belief, truth.occupancy,
                                                       truth.semantic).items()}
    metrics["occ_confusion"] = occupancy_confusion(belief.p_occupied(), truth.occupancy)
    occ, sem = hidden_object_recall(belief, truth.objects, truth.semantic, hidden)
    metrics["hidden_occ_recall"], metrics["hidden_sem_recall"] = occ, sem
    return metrics


def _step_entry(record: StepRecord, metrics: dict, moved: list[dict]) -> dict:
    entry = {"t": record.t, "action": record.action}
    if record.push is not None:
        start, end, length = record.push
        entry["push"] = {"start": [round(float(v), 4) for v in start],
                         "end": [round(float(v), 4) for v in end], "length": round(length, 4),
                         "objects_moved": moved}
    else:
        entry["view"] = record.view
    entry.update(metrics)
    entry["decision_s"] = record.decision_s
    info = record.info
    entry["decision"] = {"timings": {k: float(v) for k, v in info.timings.items()},
                         "values": {k: float(v) for k, v in info.values.items()},
                         "unplanned_pushes": len(info.failed_pushes)}
    entry["sim_time"] = round(record.time, 4)
    if record.failed_push:
        entry["failed_push"] = record.failed_push
    return entry


def run_episode(scene: str | Path | Scene, agent: str | Policy, budget: int, seed: int,
                config: EpisodeConfig | None = None, meshcat=None,
                save_belief: str | Path | None = None,
                save_scene_to: str | Path | None = None,
                observer: EpisodeObserver | None = None, *, kinematic_views: bool = False,
                print_status: bool = False) -> dict:
    """Runs one episode and returns its record (module docstring).

    Args:
        scene: a scene file or a :class:`Scene`.
        agent: an agent name (``random``, ``rmc``, ``msm``, ``msdm``, ``vpp``; its models
            are loaded from the config's weight paths) or a ready :class:`Policy` (which then
            gets no completion model: its ``uses_completion`` must be False).
        budget: actions (views and pushes).
        seed: the episode's seed (``policy.reset(seed)``).
        config: the scenario (defaults: :class:`EpisodeConfig`).
        meshcat: show the episode there (at ``config.simulator``'s real-time rate; without
            Meshcat the episode runs as fast as it can).
        save_belief: write the final belief and ground truth to this ``.npz`` file
            (``occ_alpha``, ``occ_beta``, ``sem_alpha``, ``gt_occ``, ``gt_sem``).
        save_scene_to: write the scene as the episode left it (``msdm-scene/1``: the objects
            where the simulation has them at the end, those off the shelf left out) to this
            file. After a push the objects may rest tilted, a few millimetres into the board
            or a wall (contact is compliant): load such a file with ``check_geometry=False``
            (``msdm run --skip-geometry-check``).
        observer: called with each step's belief and ground truth, then with the final ones
            (module docstring).
        kinematic_views: the batch speed-up: fast view moves (pushes stay simulated).
        print_status: print each new planner status line to stdout.
    """
    started = time.perf_counter()
    if save_belief is not None:
        save_belief = check_output_file(save_belief, "belief file (save_belief)")
    if save_scene_to is not None:
        save_scene_to = check_output_file(save_scene_to, "scene file (save_scene_to)")
    if budget < 0:
        raise MsdmError(f"budget must be >= 0, got {budget}")
    config = config or EpisodeConfig()
    config.validate()
    if isinstance(scene, Scene):
        scene_name = scene.name or "scene"
    else:
        path = Path(scene)
        scene = load_scene(path)
        scene_name = scene.name or path.stem
    if isinstance(agent, str):
        policy, completion = make_agent(agent, config)
    else:
        policy, completion = agent, None
    policy.reset(seed)
    episode = build_episode_diagram(scene, policy, config, int(budget), meshcat, completion,
                                    kinematic_views=kinematic_views, print_status=print_status)
    hidden = hidden_objects(scene, config.station, views=episode.station.views)
    simulator = Simulator(episode.diagram)  # The default context is the scene at time 0.
    settings = copy.copy(config.simulator)
    if meshcat is None:
        settings.target_realtime_rate = 0.0
    ApplySimulatorConfig(settings, simulator)
    context = simulator.get_mutable_context()
    planner_context = episode.planner.GetMyContextFromRoot(context)
    belief_context = episode.belief_system.GetMyContextFromRoot(context)
    tracker = _SceneTracker(episode)
    steps: list[dict] = []

    def monitor(root_context) -> EventStatus:
        state = episode.planner.get_state(planner_context)
        for record in state.records[len(steps):]:
            truth, moved = tracker.update(root_context)
            belief = episode.belief_system.get_belief(belief_context)
            if observer is not None:
                observer(len(steps), belief, truth)
            steps.append(_step_entry(record, _metrics(belief, truth,
                                                      tracker.now_indices(hidden)), moved))
        if state.phase == "done":
            return EventStatus.ReachedTermination(episode.planner, "episode done")
        return EventStatus.Succeeded()

    simulator.set_monitor(monitor)
    simulator.Initialize()
    sleepers = SleepingObjects(episode.station, context, config.sleep)
    sleepers.fall_asleep()
    error = ""
    try:
        while episode.planner.get_state(planner_context).phase != "done":
            if context.get_time() >= config.max_sim_time:
                error = (f"error: still running at the simulated-time limit "
                         f"{config.max_sim_time} s")
                break
            if time.perf_counter() - started >= config.max_wall_time:
                error = f"error: still running at the wall-clock limit {config.max_wall_time} s"
                break
            simulator.AdvanceTo(min(context.get_time() + config.sleep.check_interval,
                                    config.max_sim_time))
            sleepers.check()
    finally:
        sleepers.release()
    episode.diagram.ForcedPublish(context)  # Displays show the final belief and status.
    state = episode.planner.get_state(planner_context)
    belief = episode.belief_system.get_belief(belief_context)
    truth, _ = tracker.update(context)
    if observer is not None:
        observer(None, belief, truth)
    final = _metrics(belief, truth, tracker.now_indices(hidden))
    final.update({
        "hidden_objects": list(hidden),
        "pushes": len(executed_pushes(steps)),
        "steps": len(steps),
        "failed_pushes": sum("failed_push" in s for s in steps),
        "stop": error or state.stop,
        "objects_off_shelf": [{"index": i, "class": episode.station.scene.objects[i].class_name}
                              for i in tracker.off_shelf],
        "sim_time": round(context.get_time(), 4),
        "wall_s": time.perf_counter() - started,
    })
    if final["stop"].startswith("error"):
        final["error"] = final["stop"]
    if save_belief is not None:
        with atomic_write(save_belief, "wb") as f:
            np.savez_compressed(f, occ_alpha=belief.alpha, occ_beta=belief.beta,
                                sem_alpha=belief.sem, gt_occ=truth.occupancy,
                                gt_sem=truth.semantic)
    if save_scene_to is not None:
        save_scene(tracker.scene, save_scene_to)
    del simulator
    release_diagram(episode.diagram)  # Else it stays in memory for good (msdm_drake.lifetime).
    return {"scene": scene_name, "agent": policy.name, "budget": int(budget), "seed": int(seed),
            "steps": steps, "final": final}
