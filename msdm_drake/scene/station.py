"""ShelfStation: the simulated world as one Drake Diagram, and fast kinematic observations.

The diagram holds a discrete MultibodyPlant (SAP solver, hydroelastic contact with every
geometry compliant — the contact used by ``settle``, so pushed boxes slide instead of
rocking on single points), its SceneGraph with a headless RenderEngineVtk, the shelf (at
``X_WS``), the UR5 + gripper (:mod:`~msdm_drake.scene.robot`), the scene's objects and the
wrist camera: Drake's ``CameraConfig`` added with ``ApplyCameraConfig``
(:mod:`~msdm_drake.scene.camera`), an RgbdSensor at the UR5's ``camera`` frame. Its LCM bus is
a null one (``memq://null``): no image is published and no socket opened. With a Meshcat,
``ApplyVisualizationConfig`` adds Drake's visualizers (illustration, proximity, inertia,
contact forces) on that bus and Meshcat.

Arm control: every arm joint has a PD-controlled ``JointActuator`` (the plant's implicit PD,
stable at any gain with SAP), driven by the ``ur5.desired_state`` input ``[q_d, v_d]``, and
the arm's gravity is disabled — an ideal gravity-compensated joint position controller. With
the input disconnected the controllers are disarmed and the arm holds still (no gravity).

.. pydrake_system::

    name: ShelfStation.diagram
    input_ports:
    - ur5.desired_state
    output_ports:
    - depth_image
    - label_image
    - color_image
    - X_WC
    - ur5.state
    - query_object
    - body_poses

- ``depth_image``: ImageDepth32F, metres along z_C; ``inf`` beyond the camera's ``z_far``, 0
  nearer than its ``z_near``.
- ``label_image``: ImageLabel16I, ``RenderLabel`` = class id (``label_mode="class"``) or
  object index + 1 (``"object"``); 0 for shelf and robot; Drake's reserved values (kEmpty, ...)
  where no geometry is hit.
- ``X_WC``: RigidTransform, camera frame C in W (C: x right, y down, z forward).
- ``ur5.state``: ``[q, v]`` of the six arm joints, rad and rad/s.
- ``ur5.desired_state``: ``[q_d, v_d]``, same layout.

``ShelfStation.renderer`` (:class:`~msdm_drake.scene.kinematic_renderer.KinematicRenderer`)
is the batch path: it sets the arm configuration kinematically in the station's one reused
context and renders, without simulating. ``MakeShelfStation`` (in
:mod:`~msdm_drake.systems.episode_diagram`) gives the station's Diagram alone.
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import Meshcat, RenderLabel, SceneGraphConfig
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlantConfig
from pydrake.multibody.tree import PdControllerGains
from pydrake.systems.framework import DiagramBuilder, LeafSystem
from pydrake.systems.lcm import ApplyLcmBusConfig
from pydrake.systems.sensors import CameraConfig
from pydrake.visualization import ApplyVisualizationConfig, VisualizationConfig

from msdm_drake.config_files import PicklesDrakeConfigs
from msdm_drake.errors import MsdmError
from msdm_drake.lifetime import release_diagram, weak_callback
from msdm_drake.scene.camera import (
    add_wrist_camera,
    camera_info,
    check_wrist_camera,
    set_body_label,
    wrist_camera_config,
)
from msdm_drake.scene.catalog import DEFAULT_CATALOG, Catalog
from msdm_drake.scene.contact import (
    add_contact_plant,
    compliant_scene_graph_config,
    sap_plant_config,
)
from msdm_drake.scene.kinematic_renderer import KinematicRenderer
from msdm_drake.scene.objects import (
    add_scene_objects,
    object_poses_in_shelf,
    set_default_object_poses,
)
from msdm_drake.scene.robot import add_ur5_with_gripper
from msdm_drake.scene.scene_file import Scene
from msdm_drake.scene.scene_geometry import check_fits_under
from msdm_drake.scene.shelf import (
    CLEAR_HEIGHT_RANGE,
    TALL_CLEAR_HEIGHT,
    ShelfPlacement,
    add_shelf,
)
from msdm_drake.scene.views import CandidateViews, ViewSetConfig, load_views

LABEL_MODES = ("class", "object")


@dataclass
class StationConfig(PicklesDrakeConfigs):
    """Everything a :class:`ShelfStation` is built from (load with ``yaml_load_typed``).

    Attributes:
        shelf_xyz: position of the shelf frame S in W, metres (:class:`ShelfPlacement`).
        clear_height: the compartment's clear height, metres (board top to the top board's
            underside; the mapped grid's height). 0.40 is the tall compartment;
            :func:`~msdm_drake.scene.sampler.lowest_clear_height` the lowest that every
            catalog object stands upright in.
        camera: the wrist camera, Drake's ``CameraConfig``
            (:func:`~msdm_drake.scene.camera.wrist_camera_config`; what may change:
            :func:`~msdm_drake.scene.camera.check_wrist_camera`).
        views: the candidate view grid.
        plant: Drake's ``MultibodyPlantConfig``: a discrete plant with the SAP solver,
            ``time_step`` 4 ms: a push's outcome is chaotic at any step (the bench pushes of
            hc_00_wall moved an object 1.8 cm at 1 ms, 4.4 cm at 2 ms, 0.9 cm at 3 ms and
            1.8 cm at 4 ms), so a smaller step buys no accuracy, and 4 ms halves the cost
            of a push (slowest bench push 5.0 s at 2 ms, 2.6 s at 4 ms). ``settle`` keeps
            its own 2 ms step.
        scene_graph: Drake's ``SceneGraphConfig``: every geometry compliant-hydroelastic,
            ``hydroelastic_modulus`` 1e7 Pa, curved shapes meshed at ``resolution_hint``
            1 cm (:mod:`~msdm_drake.scene.contact`).
        visualization: Drake's ``VisualizationConfig``, applied when the station is given a
            Meshcat (illustration, proximity and inertia geometry, contact forces).
        arm_kp: PD stiffness per arm joint, N·m/rad (q order of ``UR5_JOINT_NAMES``).
        arm_kd: PD damping per arm joint, N·m·s/rad.
    """

    shelf_xyz: list[float] = field(default_factory=lambda: list(ShelfPlacement().xyz))
    clear_height: float = TALL_CLEAR_HEIGHT
    camera: CameraConfig = field(default_factory=wrist_camera_config)
    views: ViewSetConfig = field(default_factory=ViewSetConfig)
    plant: MultibodyPlantConfig = field(default_factory=lambda: sap_plant_config(0.004))
    scene_graph: SceneGraphConfig = field(default_factory=compliant_scene_graph_config)
    visualization: VisualizationConfig = field(default_factory=VisualizationConfig)
    arm_kp: list[float] = field(default_factory=lambda: [2000.0, 2000.0, 1000.0, 200.0,
                                                         200.0, 100.0])
    arm_kd: list[float] = field(default_factory=lambda: [150.0, 150.0, 80.0, 10.0, 10.0, 5.0])

    def validate(self) -> None:
        """Raise :class:`MsdmError` unless the step, the contact parameters and the arm gains
        are usable (positive, and six gains of each kind) and the camera is one the station
        can mount (:func:`~msdm_drake.scene.camera.check_wrist_camera`)."""
        check_wrist_camera(self.camera)
        self.views.validate()
        proximity = self.scene_graph.default_proximity_properties
        where = "scene_graph.default_proximity_properties"
        low, high = CLEAR_HEIGHT_RANGE
        if not (math.isfinite(self.clear_height) and low <= self.clear_height <= high):
            raise MsdmError(f"station config: clear_height must be between {low} and {high} "
                            f"m, got {self.clear_height}")
        for name, value in (("plant.time_step", self.plant.time_step),
                            (f"{where}.hydroelastic_modulus", proximity.hydroelastic_modulus),
                            (f"{where}.resolution_hint", proximity.resolution_hint)):
            if value is None or not (math.isfinite(value) and value > 0):
                raise MsdmError(f"station config: {name} must be a finite number > 0, got "
                                f"{value}")
        for name in ("arm_kp", "arm_kd"):
            gains = getattr(self, name)
            if len(gains) != 6 or not all(math.isfinite(g) and g >= 0 for g in gains):
                raise MsdmError(f"station config: {name} needs 6 finite values >= 0 (one per "
                                f"arm joint), got {gains}")

    @property
    def placement(self) -> ShelfPlacement:
        return ShelfPlacement(tuple(float(v) for v in self.shelf_xyz),
                              float(self.clear_height))


class FramePoseSystem(LeafSystem):
    """Pose X_WF of a plant frame F from the plant's body poses.

    .. pydrake_system::

        name: FramePoseSystem
        input_ports:
        - body_poses
        output_ports:
        - X_WC

    ``body_poses`` is the plant's ``body_poses`` output; the output (named ``output_name``)
    is a RigidTransform.
    """

    def __init__(self, frame, output_name: str = "X_WC"):
        super().__init__()
        self._body_index = int(frame.body().index())
        self._X_BF = frame.GetFixedPoseInBodyFrame()
        self._poses = self.DeclareAbstractInputPort(
            "body_poses", AbstractValue.Make([RigidTransform()]))
        self.DeclareAbstractOutputPort(output_name, lambda: AbstractValue.Make(RigidTransform()),
                                       weak_callback(self._calc))

    def _calc(self, context, output) -> None:
        X_WB = self._poses.Eval(context)[self._body_index]
        output.set_value(X_WB.multiply(self._X_BF))


class ShelfStation:
    """The shelf, the UR5 with its wrist camera and a scene's objects (module docstring).

    ``diagram`` is the Drake Diagram (rebuilt by :meth:`set_scene`; the scene and the arm's
    home are its plant's defaults); the station keeps one context of it, ``context``, for
    kinematic changes and its ``renderer``. To use the diagram inside a larger one,
    add ``station.diagram`` to that builder and work with that diagram's context.
    """

    def __init__(self, scene: Scene = Scene(), config: StationConfig | None = None,
                 catalog: Catalog = DEFAULT_CATALOG, label_mode: str = "class",
                 meshcat: Meshcat | None = None):
        """
        Args:
            label_mode: ``"class"`` (label image = class ids, what the belief reads) or
                ``"object"`` (object index + 1, for counting each object's pixels).
            meshcat: draw the station there (``ApplyVisualizationConfig`` with
                ``config.visualization``, inside the station's Diagram).
        """
        self._meshcat = meshcat
        self.config = config or StationConfig()
        if label_mode not in LABEL_MODES:
            raise MsdmError(f"label_mode must be one of {LABEL_MODES}, got {label_mode!r}")
        self.label_mode = label_mode
        self.config.validate()
        self.catalog = catalog
        self.X_WS = self.config.placement.X_WS
        self.K = np.array(camera_info(self.config.camera).intrinsic_matrix())
        self._views: CandidateViews | None = None
        self.renderer = KinematicRenderer(self)
        self.set_scene(scene)

    # -- building ------------------------------------------------------------------------

    def set_scene(self, scene: Scene) -> None:
        """Rebuilds the diagram with ``scene``'s objects, at their scene poses, arm at home.

        The previous diagram is released (:func:`~msdm_drake.lifetime.release_diagram`): it
        must not be part of another diagram still in use.
        """
        if getattr(self, "diagram", None) is not None:
            self.context = self.plant_context = None
            release_diagram(self.diagram)
        config = self.config
        builder = DiagramBuilder()
        plant, scene_graph = add_contact_plant(builder, config.plant, config.scene_graph)
        check_fits_under(scene, config.clear_height, self.catalog, scene.name or "scene")
        add_shelf(plant, self.X_WS, config.clear_height)
        handles = add_ur5_with_gripper(plant, scene_graph)
        bodies = add_scene_objects(plant, scene, self.catalog)
        if self.label_mode == "object":
            for i, b in enumerate(bodies):
                set_body_label(plant, scene_graph, plant.get_body(b), RenderLabel(i + 1))
        for name, kp, kd in zip(handles.joint_names, config.arm_kp, config.arm_kd):
            joint = plant.GetJointByName(name, handles.model_instance)
            actuator = next(plant.get_joint_actuator(a) for a in plant.GetJointActuatorIndices()
                            if plant.get_joint_actuator(a).joint().index() == joint.index())
            actuator.set_controller_gains(PdControllerGains(p=kp, d=kd))
        plant.set_gravity_enabled(handles.model_instance, False)
        # The scene is the plant's default state: every new context starts in it.
        set_default_object_poses(plant, bodies, scene, self.X_WS)
        for name, q in zip(handles.joint_names, handles.q_home):
            plant.GetJointByName(name, handles.model_instance).set_default_angle(float(q))
        plant.Finalize()
        # A null LCM bus: the camera and the visualizer publish nothing and open no socket.
        lcm_buses = ApplyLcmBusConfig({"default": None}, builder)
        # Added after Finalize, so that the renderer loads each (relabelled) geometry once.
        sensor = add_wrist_camera(builder, config.camera, plant, scene_graph, lcm_buses)
        if self._meshcat is not None:
            ApplyVisualizationConfig(config.visualization, builder, lcm_buses=lcm_buses,
                                     plant=plant, scene_graph=scene_graph,
                                     meshcat=self._meshcat)
        # RgbdSensor's body_pose_in_world is the gripper body's pose X_WB, not X_WC.
        camera_pose = builder.AddSystem(FramePoseSystem(handles.camera))
        camera_pose.set_name("camera_pose")
        builder.Connect(plant.get_body_poses_output_port(), camera_pose.get_input_port())

        builder.ExportOutput(sensor.depth_image_32F_output_port(), "depth_image")
        builder.ExportOutput(sensor.label_image_output_port(), "label_image")
        builder.ExportOutput(sensor.color_image_output_port(), "color_image")
        builder.ExportOutput(camera_pose.get_output_port(), "X_WC")
        builder.ExportOutput(plant.get_state_output_port(handles.model_instance), "ur5.state")
        builder.ExportInput(plant.get_desired_state_input_port(handles.model_instance),
                            "ur5.desired_state")
        builder.ExportOutput(scene_graph.get_query_output_port(), "query_object")
        builder.ExportOutput(plant.get_body_poses_output_port(), "body_poses")
        self.diagram = builder.Build()
        self.diagram.set_name("shelf_station")

        self.plant, self.scene_graph, self.handles = plant, scene_graph, handles
        self.scene = scene
        self.object_bodies = bodies
        self.label_to_class = np.array([0] + [self.catalog.by_name(o.class_name).id
                                               for o in scene.objects], dtype=np.int16)
        self.context = self.diagram.CreateDefaultContext()
        # The plant's defaults are the scene: objects at their poses, the arm at q_home, at rest.
        self.plant_context = plant.GetMyMutableContextFromRoot(self.context)

    # -- state ---------------------------------------------------------------------------

    @property
    def views(self) -> CandidateViews:
        """The candidate views for this station's placement (loaded on first use)."""
        if self._views is None:
            self._views = load_views(self.config.placement, self.config.views)
        return self._views

    def set_arm_positions(self, q: np.ndarray) -> None:
        """Sets the arm joints to ``q`` (rad) at zero velocity, kinematically."""
        instance = self.handles.model_instance
        self.plant.SetPositions(self.plant_context, instance, np.asarray(q, dtype=float))
        self.plant.SetVelocities(self.plant_context, instance, np.zeros(6))

    def arm_positions(self) -> np.ndarray:
        """Current arm joint positions, rad."""
        return self.plant.GetPositions(self.plant_context, self.handles.model_instance)

    def object_poses(self) -> list[RigidTransform]:
        """Current poses X_SO of the scene's objects, in scene order."""
        return object_poses_in_shelf(self.plant, self.plant_context, self.object_bodies,
                                     self.X_WS)

    def camera_pose(self) -> RigidTransform:
        """Current camera pose X_WC (a copy, not a view of the context's cache)."""
        return RigidTransform(self.diagram.GetOutputPort("X_WC").Eval(self.context))


def load_station_config(path: str | Path) -> StationConfig:
    """Reads a :class:`StationConfig` YAML file (unknown keys are errors)."""
    from pydrake.common.yaml import yaml_load_typed

    path = Path(path)
    try:
        return yaml_load_typed(schema=StationConfig, filename=str(path))
    except FileNotFoundError:
        raise MsdmError(f"{path}: no such station config") from None
    except RuntimeError as e:
        raise MsdmError(f"{path}: invalid station config ({e})") from None
