"""The wrist RGB-D + label camera: Drake's ``CameraConfig``, its intrinsics, labels.

The camera is described by Drake's own :class:`~pydrake.systems.sensors.CameraConfig`
(:func:`wrist_camera_config` gives the station's) and added with ``ApplyCameraConfig``. The
camera frame C is Drake's: x right, y down, z forward (optical axis); it is the ``camera``
frame of the UR5 model (:mod:`msdm_drake.scene.robot`), mounted on the gripper and looking
along the tool axis. Depth is measured along z_C in metres, valid within
``[z_near, z_far]``.
"""

import math

import numpy as np
from pydrake.geometry import (
    PerceptionProperties,
    RenderLabel,
    Role,
    RoleAssign,
)
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.sensors import ApplyCameraConfig, CameraConfig, CameraInfo

from msdm_drake.errors import MsdmError
from msdm_drake.scene.robot import UR5_MODEL_NAME

#: Name of the RenderEngineVtk that renders the wrist camera.
RENDERER_NAME = "msdm_vtk"
#: Name of the wrist camera (``CameraConfig.name``; its RgbdSensor is
#: ``rgbd_sensor_wrist_camera``).
CAMERA_NAME = "wrist_camera"
#: The camera frame C of the UR5 model that the camera is mounted at (``X_PB.base_frame``).
CAMERA_FRAME = f"{UR5_MODEL_NAME}::camera"


#: Horizontal field of view of the wrist camera, degrees.
FOV_X_DEG = 58.0


def wrist_camera_config() -> CameraConfig:
    """The station's wrist camera: 640 × 480, horizontal field of view :data:`FOV_X_DEG` with
    square pixels, principal point at the image centre ``(w/2 - 0.5, h/2 - 0.5)``; depth valid
    from 0.07 to 1.5 m (nearer returns read 0, farther ``inf``); clipping planes at 0.01 and
    3.0 m; mounted at the ``camera`` frame itself.

    The focal length is given in pixels (``FocalLength``, x = y): a YAML file that sets a
    field of view instead (``focal: !FovDegrees {x: 60}``) then starts from an empty one, so
    the other axis follows from square pixels rather than from a merged default.
    """
    f = 640 / 2 / math.tan(math.radians(FOV_X_DEG) / 2)
    config = CameraConfig(width=640, height=480, focal=CameraConfig.FocalLength(x=f, y=f),
                          clipping_near=0.01, clipping_far=3.0, z_near=0.07, z_far=1.5,
                          renderer_name=RENDERER_NAME, renderer_class="RenderEngineVtk",
                          name=CAMERA_NAME, rgb=True, depth=True, label=True)
    config.X_PB.base_frame = CAMERA_FRAME
    return config


def check_wrist_camera(camera: CameraConfig) -> None:
    """Raise :class:`MsdmError` for a camera this package cannot use.

    The image size, focal length, principal point, depth range, clipping planes and background
    are free, with square pixels (the information gain's rays assume them). The mounting is
    not: the candidate views are solved for the ``camera`` frame, so ``X_PB`` must be that
    frame (``ur5::camera``) with no offset and ``X_BC``, ``X_BD`` identity; the camera
    renders every time step (``output_delay`` 0); the renderer is the VTK one named
    ``msdm_vtk``. Nothing is published (the station's LCM bus is a null one),
    so ``fps``, ``lcm_bus`` and the publishing flags have no effect.
    """
    where = "station.camera"
    try:
        camera.MakeCameras()  # Drake's own checks (sizes, ranges, focal lengths)
    except (RuntimeError, ValueError) as e:
        raise MsdmError(f"{where}: {str(e).splitlines()[0]}") from None
    fx, fy = camera.focal_x(), camera.focal_y()
    if not math.isclose(fx, fy, rel_tol=1e-9):
        raise MsdmError(f"{where}.focal: pixels must be square, got focal lengths x {fx:.6g} "
                        f"and y {fy:.6g} px (give one field of view, or x and y equal)")
    identity = np.eye(4)
    for name in ("X_PB", "X_BC", "X_BD"):
        transform = getattr(camera, name)
        if not np.allclose(transform.GetDeterministicValue().GetAsMatrix4(), identity):
            raise MsdmError(f"{where}.{name}: the camera sits at the UR5's camera frame; "
                            f"a pose offset is not supported")
    if camera.X_PB.base_frame != CAMERA_FRAME:
        raise MsdmError(f"{where}.X_PB.base_frame must be {CAMERA_FRAME!r} (the frame the "
                        f"candidate views are solved for), got {camera.X_PB.base_frame!r}")
    if camera.output_delay != 0:
        raise MsdmError(f"{where}.output_delay must be 0 (images of the current pose)")
    if camera.renderer_name != RENDERER_NAME or camera.renderer_class not in (
            "", "RenderEngineVtk"):
        raise MsdmError(f"{where}: the renderer must be the VTK one named {RENDERER_NAME!r}")


def camera_info(camera: CameraConfig) -> CameraInfo:
    """Drake intrinsics of ``camera``."""
    color, _ = camera.MakeCameras()
    return color.core().intrinsics()


def camera_K(camera: CameraConfig) -> np.ndarray:
    """(3, 3) pinhole intrinsics, pixels: ``[u, v, 1]^T ~ K p_C``."""
    return np.array(camera_info(camera).intrinsic_matrix())


def add_wrist_camera(builder, camera: CameraConfig, plant: MultibodyPlant, scene_graph,
                     lcm_buses):
    """Adds the camera (``ApplyCameraConfig``; the renderer too, if ``scene_graph`` has none of
    its name) and returns its ``RgbdSensor``. ``lcm_buses`` holds the null bus ``default``:
    no image is published."""
    check_wrist_camera(camera)
    ApplyCameraConfig(config=camera, builder=builder, lcm_buses=lcm_buses, plant=plant,
                      scene_graph=scene_graph)
    return builder.GetSubsystemByName(f"rgbd_sensor_{camera.name}")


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
