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
                print_status: bool = False,
                completion: CompletionModel | None = None) -> dict:
    """Runs one episode and returns its record (module docstring).

    Args:
        scene: a scene file or a :class:`Scene`.
        agent: an agent name (``random``, ``rmc``, ``msm``, ``msdm``, ``vpp``; its models
            are loaded from the config's weight paths) or a ready :class:`Policy` (with
            ``completion``, v_o, when its ``uses_completion`` is True).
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
        completion: v_o for a ready ``agent`` (an agent name loads its own).
    """
    if save_belief is not None:
        save_belief = check_output_file(save_belief, "belief file (save_belief)")
    if save_scene_to is not None:
        save_scene_to = check_output_file(save_scene_to, "scene file (save_scene_to)")
    if isinstance(agent, str):
        config = config or EpisodeConfig()
        config.validate()
        policy, completion = make_agent(agent, config)
    else:
        policy = agent
    runner = EpisodeRunner(scene, policy, budget, seed, config, meshcat, completion, observer,
                           kinematic_views=kinematic_views, print_status=print_status)
    try:
        runner.advance()
        return runner.finish(save_belief, save_scene_to)
    finally:
        runner.close()


class EpisodeRunner:
    """One episode of the Diagram, simulated in parts: what :func:`run_episode` does, for
    callers that act between the steps (the Gymnasium environment, :mod:`msdm_drake.gym`).

    Build it (the Diagram, the simulator at time 0, the hidden objects), :meth:`advance` the
    simulation (until the planner is done, or until a condition holds: it is checked after
    every simulator step), read ``steps`` (the records of the steps taken so far, as in the
    episode record), :meth:`finish` for the record, and :meth:`close` to free the Diagram.

    Args:
        scene: a scene file or a :class:`Scene`.
        policy: the agent, ready (its ``reset(seed)`` is called here).
        budget, seed, config, meshcat, observer, kinematic_views, print_status: as
            :func:`run_episode`'s.
        completion: v_o, for a policy whose ``uses_completion`` is True (else None).
    """

    def __init__(self, scene: str | Path | Scene, policy: Policy, budget: int, seed: int,
                 config: EpisodeConfig | None = None, meshcat=None,
                 completion: CompletionModel | None = None,
                 observer: EpisodeObserver | None = None, *, kinematic_views: bool = False,
                 print_status: bool = False):
        self._started = time.perf_counter()
        if budget < 0:
            raise MsdmError(f"budget must be >= 0, got {budget}")
        config = config or EpisodeConfig()
        config.validate()
        if isinstance(scene, Scene):
            self.scene_name = scene.name or "scene"
        else:
            path = Path(scene)
            scene = load_scene(path)
            self.scene_name = scene.name or path.stem
        self.config, self.policy, self.budget, self.seed = config, policy, int(budget), int(seed)
        self._observer = observer
        policy.reset(seed)
        episode = build_episode_diagram(scene, policy, config, int(budget), meshcat, completion,
                                        kinematic_views=kinematic_views,
                                        print_status=print_status)
        self.episode = episode
        self.hidden = hidden_objects(scene, config.station, views=episode.station.views)
        self.simulator = Simulator(episode.diagram)  # The default context: the scene at t = 0.
        settings = copy.copy(config.simulator)
        if meshcat is None:
            settings.target_realtime_rate = 0.0
        ApplySimulatorConfig(settings, self.simulator)
        self.context = self.simulator.get_mutable_context()
        self._planner_context = episode.planner.GetMyContextFromRoot(self.context)
        self._belief_context = episode.belief_system.GetMyContextFromRoot(self.context)
        self.tracker = _SceneTracker(episode)
        self.steps: list[dict] = []
        self._until: Callable[[], bool] | None = None
        self.error = ""
        self.simulator.set_monitor(self._monitor)
        self.simulator.Initialize()
        self._sleepers = SleepingObjects(episode.station, self.context, config.sleep)
        self._sleepers.fall_asleep()

    def _monitor(self, root_context) -> EventStatus:
        state = self.episode.planner.get_state(self._planner_context)
        for record in state.records[len(self.steps):]:
            truth, moved = self.tracker.update(root_context)
            belief = self.belief()
            if self._observer is not None:
                self._observer(len(self.steps), belief, truth)
            self.steps.append(_step_entry(record, _metrics(belief, truth,
                                                           self.tracker.now_indices(self.hidden)),
                                          moved))
        if state.phase == "done":
            return EventStatus.ReachedTermination(self.episode.planner, "episode done")
        if self._until is not None and self._until():
            return EventStatus.ReachedTermination(self.episode.planner, "caller's condition")
        return EventStatus.Succeeded()

    @property
    def done(self) -> bool:
        """Whether the episode has ended (the planner is done, or a time limit was hit)."""
        return bool(self.error) or self.planner_state().phase == "done"

    def planner_state(self):
        """The planner's :class:`~msdm_drake.systems.planner_system.PlannerState` now."""
        return self.episode.planner.get_state(self._planner_context)

    def belief(self) -> Belief:
        """The belief system's belief now (read-only)."""
        return self.episode.belief_system.get_belief(self._belief_context)

    def arm_positions(self) -> np.ndarray:
        """The UR5's six joint positions now, rad."""
        return np.asarray(self.episode.planner.GetInputPort("ur5.state").Eval(
            self._planner_context))[:6].copy()

    def metrics_now(self) -> dict:
        """The step metrics (:func:`_metrics`) of the belief now against the ground truth."""
        truth, _ = self.tracker.update(self.context)
        return _metrics(self.belief(), truth, self.tracker.now_indices(self.hidden))

    def advance(self, until: Callable[[], bool] | None = None) -> None:
        """Simulates until the episode is done or ``until()`` is True (checked after every
        simulator step), or a time limit of the config is reached (``error`` set)."""
        config = self.config
        self._until = until
        try:
            while not self.done and not (until is not None and until()):
                if self.context.get_time() >= config.max_sim_time:
                    self.error = (f"error: still running at the simulated-time limit "
                                  f"{config.max_sim_time} s")
                    break
                if time.perf_counter() - self._started >= config.max_wall_time:
                    self.error = (f"error: still running at the wall-clock limit "
                                  f"{config.max_wall_time} s")
                    break
                self.simulator.AdvanceTo(min(self.context.get_time()
                                             + config.sleep.check_interval,
                                             config.max_sim_time))
                self._sleepers.check()
        finally:
            self._until = None

    def finish(self, save_belief: Path | None = None, save_scene_to: Path | None = None) -> dict:
        """The episode record as it stands (``final`` of the belief now), after writing the
        belief and the scene where asked (paths already checked)."""
        episode, context, tracker = self.episode, self.context, self.tracker
        self._sleepers.release()
        episode.diagram.ForcedPublish(context)  # Displays show the final belief and status.
        state = self.planner_state()
        belief = self.belief()
        truth, _ = tracker.update(context)
        if self._observer is not None:
            self._observer(None, belief, truth)
        steps = self.steps
        final = _metrics(belief, truth, tracker.now_indices(self.hidden))
        final.update({
            "hidden_objects": list(self.hidden),
            "pushes": len(executed_pushes(steps)),
            "steps": len(steps),
            "failed_pushes": sum("failed_push" in s for s in steps),
            "stop": self.error or state.stop,
            "objects_off_shelf": [{"index": i,
                                   "class": episode.station.scene.objects[i].class_name}
                                  for i in tracker.off_shelf],
            "sim_time": round(context.get_time(), 4),
            "wall_s": time.perf_counter() - self._started,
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
        return {"scene": self.scene_name, "agent": self.policy.name, "budget": self.budget,
                "seed": self.seed, "steps": steps, "final": final}

    def close(self) -> None:
        """Frees the Diagram (else it stays in memory for good: :mod:`msdm_drake.lifetime`);
        the runner cannot be used after."""
        if self.simulator is None:
            return
        self._sleepers.release()
        self.simulator = None
        release_diagram(self.episode.diagram)
