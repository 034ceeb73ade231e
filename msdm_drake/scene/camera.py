"""The wrist RGB-D + label camera: sensor parameters, intrinsics, Drake RgbdSensor, labels.

The camera frame C is Drake's: x right, y down, z forward (optical axis); it is the
``camera`` frame of the UR5 model (:mod:`msdm_drake.scene.robot`), mounted on the gripper and
looking along the tool axis. Depth is measured along z_C in metres.
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

import math
from dataclasses import dataclass

import numpy as np
from pydrake.geometry import (
    ClippingRange,
    ColorRenderCamera,
    DepthRange,
    DepthRenderCamera,
    MakeRenderEngineVtk,
    PerceptionProperties,
    RenderCameraCore,
    RenderEngineVtkParams,
    RenderLabel,
    Role,
    RoleAssign,
)
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.sensors import CameraInfo, RgbdSensor

#: Name of the RenderEngineVtk that renders the wrist camera.
RENDERER_NAME = "msdm_vtk"


@dataclass
class WristCameraConfig:
    """Wrist camera parameters.

    Attributes:
        width, height: image size, pixels.
        fov_x_deg: horizontal field of view, degrees (square pixels; the vertical field of
            view follows from the aspect ratio).
        depth_min, depth_max: valid depth range, metres; nearer returns read 0, farther inf.
        clipping_near, clipping_far: render clipping planes, metres (near <= depth_min).
    """

    width: int = 640
    height: int = 480
    fov_x_deg: float = 58.0
    depth_min: float = 0.07
    depth_max: float = 1.5
    clipping_near: float = 0.01
    clipping_far: float = 3.0

    def camera_info(self) -> CameraInfo:
        """Drake intrinsics: principal point at the image centre, ``(w/2 - 0.5, h/2 - 0.5)``."""
        f = self.width / 2 / math.tan(math.radians(self.fov_x_deg) / 2)
        return CameraInfo(self.width, self.height, f, f,
                          self.width / 2 - 0.5, self.height / 2 - 0.5)

    def K(self) -> np.ndarray:
        """(3, 3) pinhole intrinsics, pixels: ``[u, v, 1]^T ~ K p_C``."""
        return np.array(self.camera_info().intrinsic_matrix())


def add_renderer(scene_graph) -> None:
    """Adds the headless RenderEngineVtk :data:`RENDERER_NAME` to ``scene_graph``."""
    if not scene_graph.HasRenderer(RENDERER_NAME):
        scene_graph.AddRenderer(RENDERER_NAME, MakeRenderEngineVtk(RenderEngineVtkParams()))


def make_wrist_sensor(config: WristCameraConfig, parent_frame_id, X_PC: RigidTransform):
    """An ``RgbdSensor`` (colour, depth, label) whose camera frame is C = P·X_PC.

    ``parent_frame_id`` is the SceneGraph frame of the body P carrying the camera.
    """
    core = RenderCameraCore(RENDERER_NAME, config.camera_info(),
                            ClippingRange(config.clipping_near, config.clipping_far),
                            RigidTransform())
    color = ColorRenderCamera(core, show_window=False)
    depth = DepthRenderCamera(core, DepthRange(config.depth_min, config.depth_max))
    return RgbdSensor(parent_id=parent_frame_id, X_PB=X_PC, color_camera=color,
                      depth_camera=depth)


def set_body_label(plant: MultibodyPlant, scene_graph, body, label: RenderLabel) -> None:
    """Gives every perception geometry of ``body`` the label ``label`` (before rendering).

    SceneGraph cannot replace perception properties in place, so each role is removed and
    assigned anew with the label changed and the other properties (colour) kept.
    """
    inspector = scene_graph.model_inspector()
    for geometry_id in plant.GetVisualGeometriesForBody(body):
        props = inspector.GetPerceptionProperties(geometry_id)
        if props is None:
            continue
        props = PerceptionProperties(props)
        props.UpdateProperty("label", "id", label)
        scene_graph.RemoveRole(plant.get_source_id(), geometry_id, Role.kPerception)
        scene_graph.AssignRole(plant.get_source_id(), geometry_id, props, RoleAssign.kNew)


def clean_labels(label: np.ndarray) -> np.ndarray:
    """Maps Drake's reserved label values (kEmpty, kDontCare, ...; > kMaxUnreserved) to 0."""
    label = np.asarray(label)
    return np.where(label > int(RenderLabel.kMaxUnreserved), 0, label).astype(np.int16)
