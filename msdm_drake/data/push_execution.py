"""Executes a planned push in the station's physics, and what it did to the scene.

**Wiring.** :func:`execute_push` wraps the station's diagram once (per diagram; cached, see
:class:`PushExecutor`) in an outer Diagram::

    TrajectorySource(q(t), derivative order 1) ──[q_d, q̇_d]──► station.ur5.desired_state
    station.query_object ──► MeshcatVisualizer   (only with a Meshcat)

so the arm's joint PD actuators (station docstring) track the plan's ``q(t)`` with its
derivative as the desired velocity. Each push replaces the source's trajectory
(``UpdateTrajectory``) and reuses one Simulator and its context.

**Start state.** The simulation starts from the station context's current plant state (the
objects where the station has them, at rest or not) with the simulation clock at the
plan's t = 0 (the station context's own time is left alone). The plan starts at the arm
configuration it was planned from, ``q(0)``. When the station's arm is elsewhere (more than
:data:`START_TOLERANCE` rad in a joint) it is moved there kinematically, at rest, if
``ExecutionConfig.move_arm_to_start`` (the batch path, where views are taken by moving the
arm kinematically; ``q(0)`` is a configuration outside the shelf, so this teleport meets no
object), otherwise it is an error.

**Stopping.** The trajectory runs to its end (approach, entry, push, retreat; the source
holds the last configuration at zero velocity afterwards), then up to ``settle_time`` more
seconds, stopping early, after ``min_settle_time``, once every object still on the board is
slower than the rest tolerances (``sleep.rest_speed``, ``sleep.rest_angular_speed``; checked
every ``sleep.check_interval``). ``max_wall_s`` caps the wall-clock time; a simulation cut
short returns ``completed = False``.

**Afterwards** the final state of the station diagram is copied back into the station's
context, so ``station.renderer.observe`` renders the new configuration. The station keeps every
object, also those that left; the outcome's :attr:`PushOutcome.scene` holds the objects that
stayed, and :attr:`PushOutcome.lost` every other one, with its index, class, where it went
and why (never silently dropped). An object is *lost* when, in this order, its origin is more
than ``settle.FALLEN_DEPTH`` below the board (pushed off the shelf), or it extends outside
the shelf's interior by more than :data:`CONTACT_SLACK` (out of the workspace); one outside
by less is moved back inside by its overshoot (the contact's give, not a loss). Objects that
stay keep their scene order; :func:`valid_scene` also drops objects that interpenetrate (as
``settle`` does) to give a scene that ``load_scene`` accepts.

**Sleeping objects.** At the start every resting object is put to sleep, and it wakes when
the robot or a moving object comes near (:mod:`msdm_drake.scene.sleeping_objects`, settings
``ExecutionConfig.sleep``). :attr:`PushOutcome.simulated` lists the objects that were ever
awake; ``sleep.enabled = False`` simulates every object throughout.

**Tracking error** is the largest distance between the fingertip's actual position and its
position at the desired ``q(t)``, sampled every ``sleep.check_interval`` while the trajectory
runs, metres.

:func:`rank_pushes` orders planned candidates by the belief's uncertainty around their swept
volumes (what ``msdm push execute`` executes first).
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

import dataclasses
import time
import weakref
from dataclasses import dataclass, field

import numpy as np
from pydrake.math import RollPitchYaw
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import TrajectorySource
from scipy.ndimage import binary_dilation

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import Belief
from msdm_drake.planning.push_motion import PushPlan
from msdm_drake.planning.push_sampler import PushCandidate
from msdm_drake.scene.scene_file import Scene, SceneObject
from msdm_drake.scene.scene_geometry import drop_interpenetrating, object_bounds_S
from msdm_drake.scene.settle import FALLEN_DEPTH, shelf_exit
from msdm_drake.scene.shelf import WORKSPACE_MAX, WORKSPACE_MIN
from msdm_drake.scene.sleeping_objects import SleepConfig, SleepingObjects
from msdm_drake.scene.station import ShelfStation

#: Largest joint difference (rad) between the station's arm and the plan's q(0) that counts
#: as "already there".
START_TOLERANCE = 1e-3


@dataclass
class ExecutionConfig:
    """How a push is simulated (seconds unless stated; load with ``yaml_load_typed``).

    Attributes:
        settle_time: most simulated time after the trajectory's end.
        min_settle_time: least simulated time after the trajectory's end.
        max_wall_s: wall-clock limit of one execution (0: none).
        move_arm_to_start: move the arm kinematically to the plan's q(0) when it is
            elsewhere (module docstring); False: that is an error.
        realtime_rate: Simulator target realtime rate (0: as fast as possible; 1 to watch
            it in Meshcat).
        sleep: sleeping objects; also the interval of every check (tracking error,
            settling) and the rest tolerances of settling.
    """

    settle_time: float = 1.0
    min_settle_time: float = 0.1
    max_wall_s: float = 60.0
    move_arm_to_start: bool = True
    realtime_rate: float = 0.0
    sleep: SleepConfig = field(default_factory=SleepConfig)


#: Largest overshoot of the shelf's interior, metres, after which a pushed object still stays
#: (moved back inside by it, :func:`place_after_push`). Compliant contact lets an object pressed
#: on the board or against a wall sink in by millimetres, and a tilted one reaches a little
#: past the board with its lower edge: in the first 465 dataset pushes 22 of 46 "lost"
#: objects were outside by 2-10 mm, still standing on the shelf, and were missing from the
#: post-push ground truth.
CONTACT_SLACK = 0.01


@dataclass(frozen=True)
class LostObject:
    """An object the push took out of the scene.

    Attributes:
        index: its index in the scene before the push.
        class_name: its class.
        xyz: where its origin ended, metres, in S.
        reason: one line, e.g. ``"pushed off the shelf"``.
    """

    index: int
    class_name: str
    xyz: tuple[float, float, float]
    reason: str

    def to_dict(self) -> dict:
        return {"index": self.index, "class": self.class_name,
                "xyz": [round(v, 4) for v in self.xyz], "reason": self.reason}


@dataclass(frozen=True)
class PushOutcome:
    """What an executed push did.

    Attributes:
        scene: the objects that stayed in the workspace, at their final poses in S, in the
            order of the scene before (same name).
        kept: for each object of ``scene``, its index in the scene before the push.
        lost: the objects that left (module docstring), by index.
        displacement: (N, 3) final minus initial origin of every object before the push,
            metres, in S (lost ones included).
        still_moving: indices (scene before) of objects on the board that were not at rest
            when the simulation stopped.
        simulated: indices (scene before) of the objects that were awake at some time
            (the others slept through the push and did not move).
        max_tracking_error: largest fingertip tracking error, metres.
        sim_time: simulated seconds.
        wall_time: wall-clock seconds of the simulation.
        completed: False when ``max_wall_s`` cut the simulation short.
    """

    scene: Scene
    kept: tuple[int, ...]
    lost: tuple[LostObject, ...]
    displacement: np.ndarray
    still_moving: tuple[int, ...]
    simulated: tuple[int, ...]
    max_tracking_error: float
    sim_time: float
    wall_time: float
    completed: bool

    def to_dict(self) -> dict:
        """JSON-ready summary (no scene)."""
        return {"kept": list(self.kept), "lost": [o.to_dict() for o in self.lost],
                "max_displacement": float(np.max(np.linalg.norm(self.displacement, axis=1),
                                                 initial=0.0)),
                "still_moving": list(self.still_moving), "simulated": list(self.simulated),
                "max_tracking_error": self.max_tracking_error, "sim_time": self.sim_time,
                "wall_time": self.wall_time, "completed": self.completed}


def scene_object_at(obj: SceneObject, X_SO) -> SceneObject:
    """``obj`` moved to the pose ``X_SO`` (class and scale kept)."""
    rpy_deg = np.rad2deg(RollPitchYaw(X_SO.rotation()).vector())
    return SceneObject(obj.class_name, tuple(float(v) for v in X_SO.translation()),
                       tuple(float(v) for v in rpy_deg), obj.scale)


def place_after_push(obj: SceneObject, catalog) -> tuple[SceneObject, str | None]:
    """``obj`` where a push left it, as the scene after the push holds it, and why it is lost
    (None: it stays).

    An object outside the shelf's interior by at most :data:`CONTACT_SLACK` stays, translated
    back inside by its overshoot along each axis; beyond that, or fallen, it is lost.
    """
    left = shelf_exit(obj, catalog)
    if left is None:
        return obj, None
    if not left.fallen and left.overshoot_m <= CONTACT_SLACK:
        lo, hi = object_bounds_S(obj, catalog)
        shift = np.maximum(WORKSPACE_MIN - lo, 0.0) - np.maximum(hi - WORKSPACE_MAX, 0.0)
        return dataclasses.replace(obj, xyz=tuple(float(v) for v in np.add(obj.xyz, shift))), None
    return obj, "pushed off the shelf" if left.fallen else (
        f"pushed out of the workspace along {left.axis} by {left.overshoot_m * 1000:.0f} mm")


class PushExecutor:
    """The outer Diagram (station + trajectory source [+ Meshcat]) and its Simulator.

    Built by :func:`execute_push` on first use for a station's current diagram. A Drake
    system belongs to one diagram only, so a station diagram that already sits in another
    diagram cannot be wrapped (``MsdmError``).
    """

    def __init__(self, station: ShelfStation, meshcat=None):
        self.station_diagram = station.diagram
        self.meshcat = meshcat
        builder = DiagramBuilder()
        try:
            self._station_system = builder.AddSystem(station.diagram)
        except RuntimeError as e:
            raise MsdmError(f"cannot wrap the station's diagram for push execution ({e}); "
                            f"the diagram already belongs to another diagram") from None
        q_home = station.handles.q_home
        placeholder = _hold(q_home)
        self._source = builder.AddSystem(TrajectorySource(placeholder, 1, True))
        self._source.set_name("push_trajectory")
        builder.Connect(self._source.get_output_port(),
                        self._station_system.GetInputPort("ur5.desired_state"))
        if meshcat is not None:
            from pydrake.geometry import MeshcatVisualizer

            MeshcatVisualizer.AddToBuilder(
                builder, self._station_system.GetOutputPort("query_object"), meshcat)
        self.diagram = builder.Build()
        self.diagram.set_name("push_execution")
        self.simulator = Simulator(self.diagram)
        self.context = self.simulator.get_mutable_context()
        self.station_context = self.diagram.GetMutableSubsystemContext(self._station_system,
                                                                       self.context)
        plant = station.plant
        self.plant_context = plant.GetMyMutableContextFromRoot(self.context)
        self._scratch = plant.CreateDefaultContext()  # Forward kinematics of desired q(t).

    def _fingertip(self, station: ShelfStation, context) -> np.ndarray:
        return station.handles.fingertip.CalcPoseInWorld(context).translation()

    def run(self, station: ShelfStation, plan: PushPlan, config: ExecutionConfig) -> PushOutcome:
        plant, handles = station.plant, station.handles
        trajectory = plan.trajectory
        q0 = trajectory.value(trajectory.start_time()).ravel()
        q_now = station.arm_positions()
        if np.max(np.abs(q_now - q0)) > START_TOLERANCE:
            if not config.move_arm_to_start:
                raise MsdmError(f"the arm is at {np.round(q_now, 3).tolist()} rad, the push plan "
                                f"starts at {np.round(q0, 3).tolist()} rad")
            station.set_arm_positions(q0)
        scene_before = station.scene
        X_before = station.object_poses()
        self._source.UpdateTrajectory(trajectory)
        self.station_context.SetStateAndParametersFrom(station.context)
        t_end = trajectory.end_time()
        self.context.SetTime(trajectory.start_time())
        self.simulator.set_target_realtime_rate(config.realtime_rate)
        self.simulator.Initialize()
        if self.meshcat is not None:
            self.meshcat.StartRecording(set_visualizations_while_recording=True)

        bodies = [plant.get_body(b) for b in station.object_bodies]
        X_SW = station.X_WS.inverse()

        def moving() -> list[int]:
            out = []
            for k, body in enumerate(bodies):
                p_S = X_SW.multiply(plant.EvalBodyPoseInWorld(self.plant_context,
                                                              body).translation())
                V = plant.EvalBodySpatialVelocityInWorld(self.plant_context, body)
                if p_S[2] > -FALLEN_DEPTH and not config.sleep.at_rest(V):
                    out.append(k)
            return out

        started = time.perf_counter()
        sleepers = SleepingObjects(station, self.context, config.sleep)
        sleepers.fall_asleep()
        completed, tracking, still = True, 0.0, []
        t = trajectory.start_time()
        t_stop = t_end + config.settle_time
        try:
            while t < t_stop - 1e-9:
                t = min(t + config.sleep.check_interval, t_end if t < t_end - 1e-9 else t_stop)
                self.simulator.AdvanceTo(t)
                sleepers.check()
                if t <= t_end + 1e-9:  # Tracking the trajectory.
                    plant.SetPositions(self._scratch, handles.model_instance,
                                       trajectory.value(t).ravel())
                    error = self._fingertip(station, self.plant_context) - self._fingertip(
                        station, self._scratch)
                    tracking = max(tracking, float(np.linalg.norm(error)))
                elif t >= t_end + config.min_settle_time - 1e-9:  # Settling.
                    still = moving()
                    if not still:
                        break
                if config.max_wall_s > 0 and time.perf_counter() - started > config.max_wall_s:
                    completed = False
                    still = moving()
                    break
        finally:
            sleepers.release()
        wall = time.perf_counter() - started
        if self.meshcat is not None:
            self.meshcat.StopRecording()
            self.meshcat.PublishRecording()
        station.context.SetStateAndParametersFrom(self.station_context)

        X_after = station.object_poses()
        kept, objects, lost = [], [], []
        for k, (obj, X) in enumerate(zip(scene_before.objects, X_after)):
            moved, reason = place_after_push(scene_object_at(obj, X), station.catalog)
            if reason is None:
                kept.append(k)
                objects.append(moved)
            else:
                lost.append(LostObject(k, obj.class_name, moved.xyz, reason))
        displacement = np.array([Xa.translation() - Xb.translation()
                                 for Xa, Xb in zip(X_after, X_before)]).reshape(-1, 3)
        return PushOutcome(Scene(tuple(objects), scene_before.name), tuple(kept), tuple(lost),
                           displacement, tuple(still), sleepers.simulated(), tracking,
                           float(t - trajectory.start_time()), wall, completed)


def _hold(q: np.ndarray):
    """A trajectory that holds ``q`` (the source's placeholder before the first push)."""
    from pydrake.trajectories import PiecewisePolynomial

    return PiecewisePolynomial.FirstOrderHold([0.0, 1.0], np.column_stack([q, q]))


#: One executor per station, for the station's current diagram (rebuilt after set_scene).
_EXECUTORS: "weakref.WeakKeyDictionary[ShelfStation, PushExecutor]" = weakref.WeakKeyDictionary()


def push_executor(station: ShelfStation, meshcat=None) -> PushExecutor:
    """The station's cached :class:`PushExecutor` (built for its current diagram).

    Asking for a Meshcat the cached executor lacks (or another one) rebuilds the station's
    diagram (``set_scene`` with the same scene), keeping its plant state, and wraps the new
    one: the old diagram cannot join a second outer diagram.
    """
    executor = _EXECUTORS.get(station)
    if executor is not None and executor.station_diagram is station.diagram and (
            meshcat is None or executor.meshcat is meshcat):
        return executor
    if executor is not None and executor.station_diagram is station.diagram:
        state = station.plant.GetPositionsAndVelocities(station.plant_context)
        time_now = station.context.get_time()
        station.set_scene(station.scene)
        station.plant.SetPositionsAndVelocities(station.plant_context, state)
        station.context.SetTime(time_now)
    executor = PushExecutor(station, meshcat)
    _EXECUTORS[station] = executor
    return executor


def execute_push(station: ShelfStation, plan: PushPlan,
                 config: ExecutionConfig | None = None, *, settle_time: float | None = None,
                 max_wall_s: float | None = None, meshcat=None) -> PushOutcome:
    """Simulates ``plan`` on ``station`` and leaves the station in the final state.

    See the module docstring for the wiring, the start state and the outcome.
    ``settle_time`` and ``max_wall_s`` override the ``config`` fields (default
    ``ExecutionConfig()``); ``meshcat`` draws the motion and publishes it as a recording.
    """
    config = dataclasses.replace(config or ExecutionConfig())
    if settle_time is not None:
        config.settle_time = settle_time
    if max_wall_s is not None:
        config.max_wall_s = max_wall_s
    if config.settle_time < 0 or config.min_settle_time < 0:
        raise MsdmError(f"push execution: settle times must be >= 0, got {config}")
    config.sleep.validate()
    return push_executor(station, meshcat).run(station, plan, config)


def valid_scene(outcome: PushOutcome, catalog=None) -> tuple[Scene, tuple[LostObject, ...]]:
    """``outcome.scene`` without objects that interpenetrate (deeper than
    ``scene_geometry.PENETRATION_TOLERANCE``; of a pair the higher one goes, as in
    ``settle``), and those objects, so that the scene passes ``load_scene``'s checks."""
    from msdm_drake.scene.catalog import DEFAULT_CATALOG

    catalog = catalog or DEFAULT_CATALOG
    scene = outcome.scene
    gone: dict[int, str] = {}
    drop_interpenetrating(scene.objects, gone, lambda lower, depth: (
        f"interpenetrates object {outcome.kept[lower]} ({scene.objects[lower].class_name}) "
        f"by {depth * 1000:.1f} mm after the push"), catalog)
    removed = tuple(LostObject(outcome.kept[k], scene.objects[k].class_name, scene.objects[k].xyz,
                               reason) for k, reason in sorted(gone.items()))
    kept = tuple(o for k, o in enumerate(scene.objects) if k not in gone)
    return Scene(kept, scene.name), removed


def push_uncertainty(belief: Belief, candidate: PushCandidate, dilation: int = 2) -> float:
    """Summed occupancy entropy (nats) of the voxels within ``dilation`` voxels of the
    candidate's swept volume: how much unknown space the push disturbs and uncovers."""
    if candidate.swept is None:
        return 0.0
    near = binary_dilation(candidate.swept, iterations=dilation) if dilation > 0 else (
        candidate.swept.astype(bool))
    return float(belief.entropy()[near].sum())


def rank_pushes(belief: Belief, candidates: list[PushCandidate],
                dilation: int = 2) -> list[PushCandidate]:
    """The planned candidates (``plan_ok``), most uncertain neighbourhood first
    (:func:`push_uncertainty`; ties keep the sampler's order)."""
    planned = [c for c in candidates if c.plan_ok]
    scores = [push_uncertainty(belief, c, dilation) for c in planned]
    order = sorted(range(len(planned)), key=lambda k: (-scores[k], k))
    return [planned[k] for k in order]
