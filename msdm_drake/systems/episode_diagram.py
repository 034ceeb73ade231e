"""The episode Diagram: station, belief, planner (and Meshcat) wired into one Drake Diagram.

Systems (names in the Diagram) and connections, ``source.output → destination.input``:

=====================================  ===============================================
``shelf_station.depth_image``          ``belief.depth_image``
``shelf_station.label_image``          ``belief.label_image``
``shelf_station.X_WC``                 ``belief.X_WC``
``belief.belief``                      ``planner.belief`` (and the BeliefVisualizer)
``belief.action_count``                ``planner.action_count``
``planner.action``                     ``belief.action``
``shelf_station.ur5.state``            ``planner.ur5.state``
``planner.ur5.desired_state``          ``shelf_station.ur5.desired_state``
``planner.status``                     :class:`StatusHud` (Meshcat and/or stdout)
=====================================  ===============================================

With a Meshcat the station draws itself (Drake's ``ApplyVisualizationConfig`` inside
:func:`MakeShelfStation`'s Diagram).

The planner's loop: it decides on ``belief`` and ``ur5.state``, drives the arm through
``ur5.desired_state`` (the station's joint PD controllers), emits the executed action on
``action``, the belief system integrates the camera images (a view) or takes v_a's
prediction (a push) and reports it on ``action_count``, and the planner decides again.

``msdm run``, ``msdm demo`` and evaluation batches all build this Diagram
(:func:`build_episode_diagram`); the batch speed-up ``kinematic_views`` is an option of its
planner, not another diagram. They simulate it with
:func:`~msdm_drake.eval.episode.run_episode`, which advances the ``Simulator`` in steps of
``sleep.check_interval`` and lets the resting objects sleep in between
(:mod:`~msdm_drake.scene.sleeping_objects`: 15 times cheaper view moves); a ``Simulator`` of
your own runs the Diagram as well, every object awake.

**Scenarios.** An episode's scenario is an :class:`EpisodeConfig`. The package ships one
file of named scenarios, :data:`SCENARIO_FILE` (``msdm_drake/scenarios/episode.scenarios.yaml``:
``default``, ``cautious_pushes``, ``paper_pushes``, ``v_o_pushed``), each a child that
merges ``default`` and changes only what differs; :func:`load_episode_config` reads one by
name (``yaml_load_typed(child_name=...)``; every key optional, defaults below). The budget,
fast view moves, Meshcat and status printing are options of the command that runs the
episode (arguments of :func:`build_episode_diagram`), not scenario settings.

**Status display.** Meshcat 1.51 has no text element, so :class:`StatusHud` shows the
planner's status line as the label of a (decorative) button in Meshcat's controls panel,
replaced whenever the line changes, and optionally prints each new line to stdout.
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

from dataclasses import dataclass, field
from importlib.resources import files
from pathlib import Path

from pydrake.common.value import AbstractValue
from pydrake.geometry import Meshcat
from pydrake.systems.analysis import SimulatorConfig
from pydrake.systems.framework import Context, Diagram, DiagramBuilder, EventStatus, LeafSystem

from msdm_drake.config_files import PicklesDrakeConfigs, load_config, plain_yaml_of
from msdm_drake.errors import MsdmError
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.lifetime import weak_callback
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.actions import Policy
from msdm_drake.planning.policy_config import PolicyConfig
from msdm_drake.scene.camera import camera_info
from msdm_drake.scene.scene_file import Scene
from msdm_drake.scene.sleeping_objects import SleepConfig
from msdm_drake.scene.station import ShelfStation, StationConfig
from msdm_drake.scene.views import make_kinematic_model
from msdm_drake.systems.belief_system import BeliefSystem
from msdm_drake.systems.belief_visualizer import BeliefVisualizer
from msdm_drake.systems.planner_system import (
    PlannerConfig,
    PlannerOptions,
    PlannerStatus,
    PlannerSystem,
)


@dataclass
class EpisodeConfig(PicklesDrakeConfigs):
    """One episode's scenario (load with :func:`load_episode_config`).

    Attributes:
        voxel_size: edge of a map voxel, metres.
        completion_weights: v_o weights file (for the agents that use map completion);
            a relative path is looked up in the working directory, then among the package's
            data (``models/`` holds the shipped weights).
        push_weights: v_a weights file (for ``msdm`` and ``vpp``), looked up likewise.
        simulator: Drake's ``SimulatorConfig`` of the episode's ``Simulator``; its
            ``target_realtime_rate`` (default 1: real time) applies when Meshcat is on, else
            the episode runs as fast as it can.
        max_sim_time: an episode still running at this simulated time is stopped with an
            error, seconds.
        max_wall_time: likewise for wall-clock time, seconds.
        planner: how actions are carried out (arm motions, settling, push aborts).
        policy: how the agents decide (``gamma``, ``k_pushes`` = K, the completion ``stop``).
        station: the simulated world (shelf placement, camera, views, contact, arm gains).
        sleep: resting objects asleep while nothing comes near (``sleep.enabled: false``
            simulates every object throughout).
    """

    voxel_size: float = 0.01
    completion_weights: str = "models/completion.pt"
    push_weights: str = "models/push.pt"
    simulator: SimulatorConfig = field(
        default_factory=lambda: SimulatorConfig(target_realtime_rate=1.0))
    max_sim_time: float = 600.0
    max_wall_time: float = 3600.0
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    policy: PolicyConfig = field(default_factory=PolicyConfig)
    station: StationConfig = field(default_factory=StationConfig)
    sleep: SleepConfig = field(default_factory=SleepConfig)

    @property
    def grid(self) -> VoxelGrid:
        """The belief's grid: ``voxel_size`` over the station's compartment."""
        return VoxelGrid(self.voxel_size, self.station.clear_height)

    def validate(self) -> None:
        """Raise :class:`MsdmError` unless the values fit together."""
        self.station.validate()
        self.grid  # Raises for a size that does not divide the compartment.
        self.policy.push_sampler.validate(self.station.clear_height)
        if not (self.max_sim_time > 0 and self.max_wall_time > 0
                and self.simulator.target_realtime_rate >= 0):
            raise MsdmError("episode config: max_sim_time and max_wall_time must be > 0 and "
                            "simulator.target_realtime_rate >= 0")
        self.station.validate()
        self.planner.validate()
        self.policy.validate()
        self.sleep.validate()


def scenario_to_dict(config: EpisodeConfig) -> dict:
    """The scenario as plain YAML/JSON values, Drake's config types included, a variant's
    tag as its ``_tag`` key (the form a batch's meta file keeps; ``yaml_load_typed`` reads it
    back)."""
    from pydrake.common.yaml import yaml_dump_typed

    return plain_yaml_of(yaml_dump_typed(config))


#: The package's file of named scenarios.
SCENARIO_FILE = files("msdm_drake") / "scenarios" / "episode.scenarios.yaml"
#: The scenario an episode runs when none is named.
DEFAULT_SCENARIO = "default"


def load_episode_config(path: str | Path | None = None,
                        name: str = DEFAULT_SCENARIO) -> EpisodeConfig:
    """Reads the scenario ``name`` of the scenario file ``path`` (default:
    :data:`SCENARIO_FILE`), a mapping of named :class:`EpisodeConfig` children; keys left out
    keep their defaults.

    Raises:
        MsdmError: a missing file, an unknown name (the message lists the names), a bad key
            or value (named), or values that do not fit together.
    """
    path = SCENARIO_FILE if path is None else path
    config = load_config(path, EpisodeConfig, defaults=EpisodeConfig(), child_name=name)
    try:
        config.validate()
    except MsdmError as e:
        raise MsdmError(f"{path}: {name}: {e}") from None
    return config


class StatusHud(LeafSystem):
    """Shows the planner's status line in Meshcat and/or on stdout.

    .. pydrake_system::

        name: StatusHud
        input_ports:
        - status

    ``status`` is a :class:`~msdm_drake.systems.planner_system.PlannerStatus`. Every
    ``period`` seconds (and on forced publishes) a changed line replaces the label of a
    button in Meshcat's controls panel (``meshcat`` given) and is printed (``print_lines``).
    """

    def __init__(self, meshcat: Meshcat | None, print_lines: bool, period: float = 0.1):
        super().__init__()
        self._meshcat, self._print = meshcat, print_lines
        self._shown = ""
        self.DeclareAbstractInputPort("status", AbstractValue.Make(PlannerStatus()))
        self.DeclarePeriodicPublishEvent(period, 0.0, weak_callback(self._on_publish))
        self.DeclareForcedPublishEvent(weak_callback(self._on_publish))

    def _on_publish(self, context: Context) -> EventStatus:
        text = self.get_input_port().Eval(context).text
        if text == self._shown:
            return EventStatus.DidNothing()
        if self._meshcat is not None:
            if self._shown:
                self._meshcat.DeleteButton(self._shown)
            self._meshcat.AddButton(text)
        if self._print:
            print(f"[t = {context.get_time():7.2f} s] {text}", flush=True)
        self._shown = text
        return EventStatus.Succeeded()


@dataclass(eq=False)
class EpisodeDiagram:
    """The built Diagram and handles on its parts.

    Attributes:
        diagram: the Diagram. Its default context (``CreateDefaultContext()``, or a plain
            ``Simulator(diagram)``) is the episode's start: the objects at their scene poses
            and the arm at rest at ``q_home`` (the plant's defaults), the prior belief, the
            policy's memory for the seed it was reset with, time 0.
        station: the ShelfStation (its ``diagram`` is a subsystem).
        belief_system, planner: the subsystems.
        grid: the map grid.
    """

    diagram: Diagram
    station: ShelfStation
    belief_system: BeliefSystem
    planner: PlannerSystem
    grid: VoxelGrid


def MakeShelfStation(scenario: EpisodeConfig, scene: Scene,
                     meshcat: Meshcat | None = None) -> Diagram:
    """The simulated world of ``scenario`` holding ``scene``, as one Diagram to add to your
    own: the plant, scene graph, UR5 and wrist camera of
    :class:`~msdm_drake.scene.station.ShelfStation` with its exported ports
    (``ur5.desired_state`` in; ``depth_image``, ``label_image``, ``color_image``, ``X_WC``,
    ``ur5.state``, ``query_object``, ``body_poses`` out). The scene's object poses and the
    arm's home posture are the plant's defaults, so its default context starts in the scene.
    With ``meshcat`` the station draws itself there.
    """
    scenario.station.validate()
    return ShelfStation(scene, scenario.station, meshcat=meshcat).diagram


def build_episode_diagram(scene: Scene, policy: Policy, config: EpisodeConfig, budget: int,
                          meshcat: Meshcat | None = None,
                          completion_model: CompletionModel | None = None, *,
                          kinematic_views: bool = False,
                          print_status: bool = False) -> EpisodeDiagram:
    """The episode Diagram of ``scene`` for ``policy`` (see the module docstring).

    Args:
        config: the scenario.
        budget: actions (views and pushes) of the episode.
        meshcat: draw the station, the belief and the status there.
        completion_model: v_o, required when ``policy.uses_completion`` (the belief system
            then integrates views with it; else with the naive update).
        kinematic_views: the batch speed-up: view moves at the joints' full velocity limits
            (:class:`~msdm_drake.systems.planner_system.PlannerSystem`).
        print_status: print each new planner status line to stdout.
    """
    config.validate()
    if policy.uses_completion and completion_model is None:
        raise MsdmError(f"agent {policy.name} integrates views with the completion model "
                        f"v_o; none was given")
    grid = config.grid
    station = ShelfStation(scene, config.station, meshcat=meshcat)
    builder = DiagramBuilder()
    builder.AddSystem(station.diagram)
    updater = completion_model if policy.uses_completion else None
    belief = builder.AddSystem(BeliefSystem(grid, station.X_WS, camera_info(config.station.camera),
                                            updater=updater, action_period=config.planner.period))
    belief.set_name("belief")
    planner = builder.AddSystem(PlannerSystem(
        policy, station.views, make_kinematic_model(config.station.placement),
        PlannerOptions(budget, config.planner, config.policy.stop,
                       config.policy.push_rules.push_before_stop, kinematic_views,
                       station.handles.q_home, grid)))
    planner.set_name("planner")
    for port in ("depth_image", "label_image", "X_WC"):
        builder.Connect(station.diagram.GetOutputPort(port), belief.GetInputPort(port))
    builder.Connect(belief.GetOutputPort("belief"), planner.GetInputPort("belief"))
    builder.Connect(belief.GetOutputPort("action_count"), planner.GetInputPort("action_count"))
    builder.Connect(planner.GetOutputPort("action"), belief.GetInputPort("action"))
    builder.Connect(station.diagram.GetOutputPort("ur5.state"), planner.GetInputPort("ur5.state"))
    builder.Connect(planner.GetOutputPort("ur5.desired_state"),
                    station.diagram.GetInputPort("ur5.desired_state"))
    if meshcat is not None:
        visualizer = builder.AddSystem(BeliefVisualizer(meshcat, station.X_WS))
        visualizer.set_name("belief_visualizer")
        builder.Connect(belief.GetOutputPort("belief"), visualizer.get_input_port())
    if meshcat is not None or print_status:
        hud = builder.AddSystem(StatusHud(meshcat, print_status))
        hud.set_name("status_hud")
        builder.Connect(planner.GetOutputPort("status"), hud.get_input_port())
    diagram = builder.Build()
    diagram.set_name("msdm_episode")
    return EpisodeDiagram(diagram, station, belief, planner, grid)
