"""The UR5 arm (example-robot-data) with a Robotiq-2F-85-sized gripper and a wrist camera mount.

World frame W = the UR5's ``base_link`` frame (z up), welded at identity.

Model source: ``ur5_robot.urdf`` of the ``example-robot-data`` wheel (BSD-3), found under its
``cmeel.prefix/share/example-robot-data``. Drake cannot read its STL/DAE meshes, so
:func:`ur5_urdf_path` converts them once to OBJ with trimesh and caches them with a rewritten
URDF under ``$MSDM_CACHE_DIR/ur5-v<N>`` (default ``~/.cache/msdm_drake``). The rewrite

- points every mesh at the cached OBJ (each DAE submesh keeps its own colour),
- drops the URDF's ``world`` link and ``world_joint`` (we weld ``base_link`` to W ourselves),
- drops the ``<gazebo>`` blocks,
- keeps joint position limits (±2π for all joints but the elbow, ±π), velocity limits
  (3.15 / 3.2 rad/s) and effort limits (150 / 28 N·m; the ``<transmission>`` blocks become
  Drake ``JointActuator``\\ s).

IK (:func:`solve_frame_ik`) searches the full limits from several seeds and keeps the solution
nearest ``q_home``, each ±2π joint wrapped to the equivalent angle nearest ``q_home``.

Gripper: one rigid body ``gripper`` welded to ``tool0`` (frame G = tool0; z along the tool
axis, pointing away from the flange). Dimensions follow the Robotiq 2F-85: a coupling + body
cylinder of 0.075 m diameter and 0.06 m length, then two fingers 0.02 m wide and 0.045 m long.
The fingers are fixed closed (the pushing tool; grasping is not modelled, the real gripper
opens to 0.085 m). A camera housing (0.09 × 0.03 × 0.025 m, a RealSense-D435-like box) sits
on the −y side of the body, so the camera looks along the tool axis from just "above" the
fingers (above in the image: the camera's −y axis is G's −y axis).

Named frames (model instance ``ur5``):

- ``tool0``: the UR flange frame.
- ``fingertip``: centre between the fingertips, X_tool0_fingertip = [0, 0, 0.105] m, axes of
  tool0.
- ``camera``: Drake camera frame C (x right, y down, z forward = tool axis),
  X_tool0_C = :data:`X_TOOL0_CAMERA` = [0, −0.0525, 0.045] m, axes of tool0.

Perception: the arm links are rendered with their collision meshes (see
:func:`_perceive_collision_meshes`), the gripper with its primitives; all of them carry the
background label ``RenderLabel(0)``, so label images hold only object labels.
"""

from __future__ import annotations

import functools
import shutil
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

import numpy as np
from pydrake.geometry import (
    Box,
    Cylinder,
    PerceptionProperties,
    Rgba,
    Role,
)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import CoulombFriction, MultibodyPlant
from pydrake.multibody.tree import (
    FixedOffsetFrame,
    Frame,
    ModelInstanceIndex,
    RigidBody,
    SpatialInertia,
    UnitInertia,
)
from pydrake.solvers import Solve

from msdm_drake.errors import MsdmError
from msdm_drake.scene.body_geometry import register_geometry
from msdm_drake.scene.cache import cache_root
from msdm_drake.scene.shelf import BACKGROUND_LABEL

#: Model instance name of the arm and gripper.
UR5_MODEL_NAME = "ur5"
#: The six arm joints, base to wrist (the order of q everywhere).
UR5_JOINT_NAMES = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)
#: Home configuration, rad. With the default shelf placement it puts the camera at
#: S (0, -0.3, 0.25) m looking at S (0, 0.2, 0.1), image upright (elbow up, behind the base).
#: IK keeps to its branch (same elbow sign) so that views and pushes share one arm posture.
Q_HOME = np.array([0.8492, -2.0915, 2.4379, 0.0342, 0.8866, 2.8936])

#: Gripper coupling + body cylinder: radius and length along the tool axis, metres.
GRIPPER_BODY_RADIUS = 0.0375
GRIPPER_BODY_LENGTH = 0.06
#: One finger: width (along tool0 y), thickness (along tool0 x), length (tool axis), metres.
FINGER_WIDTH = 0.02
FINGER_THICKNESS = 0.01
FINGER_LENGTH = 0.045
#: Gripper mass (Robotiq 2F-85 + camera), kg.
GRIPPER_MASS = 0.99
#: Fingertip frame in tool0: the centre between the closed fingertips.
X_TOOL0_FINGERTIP = RigidTransform([0.0, 0.0, GRIPPER_BODY_LENGTH + FINGER_LENGTH])
#: Camera frame C in tool0 (Drake camera axes: x right, y down, z forward = tool axis).
X_TOOL0_CAMERA = RigidTransform([0.0, -0.0525, 0.045])
_CAMERA_HOUSING_SIZE = (0.09, 0.03, 0.025)
#: Friction of the gripper's finger pads and body.
GRIPPER_FRICTION = 0.6

#: Name of the camera housing's collision geometry on the gripper body.
CAMERA_HOUSING = "camera_housing"
#: Version of the converted model and the gripper / camera mount; bump on any change.
MODEL_VERSION = 2
_PACKAGE = "example-robot-data"
_URDF_IN_SHARE = "robots/ur_description/urdf/ur5_robot.urdf"
_ALUMINIUM = Rgba(0.75, 0.75, 0.78, 1.0)
_BLACK = Rgba(0.12, 0.12, 0.12, 1.0)


@dataclass(frozen=True)
class Ur5Handles:
    """What :func:`add_ur5_with_gripper` added.

    Attributes:
        model_instance: the ``ur5`` model instance (arm + gripper).
        tool0: the UR flange frame.
        fingertip: centre between the fingertips (axes of tool0).
        camera: the wrist camera frame C (x right, y down, z forward).
        gripper_body: the gripper body (its frame is tool0).
        joint_names: the arm joints in q order.
        q_home: home configuration, rad.
    """

    model_instance: ModelInstanceIndex
    tool0: Frame
    fingertip: Frame
    camera: Frame
    gripper_body: RigidBody
    joint_names: tuple[str, ...]
    q_home: np.ndarray


def _share_dir() -> Path:
    try:
        dist = metadata.distribution(_PACKAGE)
    except metadata.PackageNotFoundError:
        raise MsdmError(f"the {_PACKAGE} package is not installed "
                        f"(pip install {_PACKAGE}==6.0.0); it provides the UR5 model") from None
    share = Path(dist.locate_file("cmeel.prefix/share/example-robot-data"))
    if not (share / _URDF_IN_SHARE).is_file():
        raise MsdmError(f"{share / _URDF_IN_SHARE}: UR5 URDF not found in {_PACKAGE}")
    return share


def _resolve(filename: str, share: Path) -> Path:
    prefix = f"package://{_PACKAGE}/"
    if not filename.startswith(prefix):
        raise MsdmError(f"unexpected mesh reference {filename!r} in the UR5 URDF")
    return share / filename[len(prefix):]


def _convert_visual(src: Path, out_dir: Path) -> list[tuple[str, tuple[float, ...]]]:
    """Writes each submesh of a DAE as OBJ; returns (file name, rgba) per submesh."""
    import trimesh

    scene = trimesh.load(src, force="scene")
    parts = []
    for k, node in enumerate(scene.graph.nodes_geometry):
        X, geometry_name = scene.graph[node]
        mesh = scene.geometry[geometry_name].copy()
        mesh.apply_transform(X)
        try:
            rgba = tuple(float(c) / 255 for c in mesh.visual.material.main_color)
        except AttributeError:
            rgba = tuple(_ALUMINIUM.rgba)
        name = f"{src.stem}_{k}.obj"
        smooth = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False)
        smooth.export(out_dir / name, include_normals=True)  # RenderEngineVtk needs normals.
        parts.append((name, rgba))
    return parts


def _convert_collision(src: Path, out_dir: Path) -> str:
    import trimesh

    name = f"{src.stem}.obj"
    trimesh.load(src, force="mesh").export(out_dir / name, include_normals=True)
    return name


def _rewrite_urdf(share: Path, out: Path) -> str:
    """Converts the meshes into ``out`` and returns the rewritten URDF text."""
    (out / "visual").mkdir()
    (out / "collision").mkdir()
    root = ET.parse(share / _URDF_IN_SHARE).getroot()
    for element in root.findall("gazebo"):
        root.remove(element)
    for link in root.findall("link"):
        if link.get("name") == "world":
            root.remove(link)
    for joint in root.findall("joint"):
        if joint.get("name") == "world_joint":
            root.remove(joint)
    for link in root.findall("link"):
        for visual in link.findall("visual"):
            mesh = visual.find("geometry/mesh")
            if mesh is None:
                continue
            link.remove(visual)
            for name, rgba in _convert_visual(_resolve(mesh.get("filename"), share),
                                              out / "visual"):
                v = ET.SubElement(link, "visual")
                ET.SubElement(ET.SubElement(v, "geometry"), "mesh",
                              filename=f"../visual/{name}")
                material = ET.SubElement(v, "material", name=name[:-4])
                ET.SubElement(material, "color", rgba=" ".join(f"{c:.4f}" for c in rgba))
        for collision in link.findall("collision"):
            mesh = collision.find("geometry/mesh")
            if mesh is not None:
                name = _convert_collision(_resolve(mesh.get("filename"), share),
                                          out / "collision")
                mesh.set("filename", f"../collision/{name}")
    return ET.tostring(root, encoding="unicode")


@functools.lru_cache(maxsize=None)
def ur5_urdf_path() -> Path:
    """Path of the cached, Drake-readable UR5 URDF; converts the model on first use.

    The conversion (~1 s) writes into a temporary folder that is renamed into place, so
    concurrent processes never see a partial model; a folder lacking its URDF is rebuilt.
    """
    final = cache_root() / f"ur5-v{MODEL_VERSION}"
    urdf = final / "urdf" / "ur5.urdf"
    if urdf.is_file():
        return urdf
    if final.exists():
        shutil.rmtree(final, ignore_errors=True)
    final.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".ur5-", dir=final.parent))
    tmp.chmod(0o755)
    try:
        text = _rewrite_urdf(_share_dir(), tmp)
        (tmp / "urdf").mkdir()
        (tmp / "urdf" / "ur5.urdf").write_text(text, encoding="utf-8")
        try:
            tmp.rename(final)
        except OSError:
            if not urdf.is_file():  # Neither we nor a concurrent process succeeded.
                raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return urdf


def _register(plant, body, X_BG, shape, name, rgba: Rgba, friction) -> None:
    register_geometry(plant, body, X_BG, shape, shape, (name, f"{name}_visual"), rgba,
                      BACKGROUND_LABEL, friction)


def _add_gripper(plant: MultibodyPlant, instance, tool0: Frame) -> RigidBody:
    length, radius = GRIPPER_BODY_LENGTH, GRIPPER_BODY_RADIUS
    G = UnitInertia.SolidCylinder(radius, length, [0, 0, 1])
    M_GGcm = SpatialInertia(GRIPPER_MASS, np.zeros(3), G)
    body = plant.AddRigidBody("gripper", instance, M_GGcm.Shift([0, 0, -length / 2]))
    plant.WeldFrames(tool0, body.body_frame(), RigidTransform())
    friction = CoulombFriction(GRIPPER_FRICTION, GRIPPER_FRICTION)
    _register(plant, body, RigidTransform([0, 0, length / 2]), Cylinder(radius, length),
              "gripper_body", _BLACK, friction)
    for side, sign in (("left", -1), ("right", 1)):
        X_GF = RigidTransform([sign * FINGER_THICKNESS / 2, 0, length + FINGER_LENGTH / 2])
        _register(plant, body, X_GF, Box(FINGER_THICKNESS, FINGER_WIDTH, FINGER_LENGTH),
                  f"finger_{side}", _ALUMINIUM, friction)
    p_housing = X_TOOL0_CAMERA.translation() - [0, 0, _CAMERA_HOUSING_SIZE[2] / 2]
    _register(plant, body, RigidTransform(p_housing), Box(*_CAMERA_HOUSING_SIZE),
              CAMERA_HOUSING, _BLACK, friction)
    return body


def _perceive_collision_meshes(plant: MultibodyPlant, scene_graph, instance, gripper) -> None:
    """Renders the arm links with their coarse collision meshes, labelled 0.

    The parser gives the fine visual meshes (~95 k triangles) the perception role with
    ``RenderLabel(body index)``; the camera rarely sees the arm, so its perception role moves
    to the collision meshes (~7 k triangles), which makes building a renderer ~4x faster.
    The visual meshes keep their illustration role (Meshcat).
    """
    source_id = plant.get_source_id()
    inspector = scene_graph.model_inspector()
    for body_index in plant.GetBodyIndices(instance):
        body = plant.get_body(body_index)
        if body.index() == gripper.index():
            continue
        for geometry_id in plant.GetVisualGeometriesForBody(body):
            if inspector.GetPerceptionProperties(geometry_id) is not None:
                scene_graph.RemoveRole(source_id, geometry_id, Role.kPerception)
        for geometry_id in plant.GetCollisionGeometriesForBody(body):
            perception = PerceptionProperties()
            perception.AddProperty("phong", "diffuse", _ALUMINIUM)
            perception.AddProperty("label", "id", BACKGROUND_LABEL)
            scene_graph.AssignRole(source_id, geometry_id, perception)


def add_ur5_with_gripper(plant: MultibodyPlant, scene_graph) -> Ur5Handles:
    """Adds the UR5 + gripper, welds ``base_link`` to W at identity (before ``Finalize``)."""
    parser = Parser(plant, scene_graph)
    (instance,) = parser.AddModels(str(ur5_urdf_path()))
    plant.RenameModelInstance(instance, UR5_MODEL_NAME)
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link", instance))
    tool0 = plant.GetFrameByName("tool0", instance)
    gripper = _add_gripper(plant, instance, tool0)
    fingertip = plant.AddFrame(FixedOffsetFrame("fingertip", tool0, X_TOOL0_FINGERTIP))
    camera = plant.AddFrame(FixedOffsetFrame("camera", tool0, X_TOOL0_CAMERA))
    _perceive_collision_meshes(plant, scene_graph, instance, gripper)
    return Ur5Handles(instance, tool0, fingertip, camera, gripper, UR5_JOINT_NAMES,
                      Q_HOME.copy())


def arm_position_indices(plant: MultibodyPlant, handles: Ur5Handles) -> np.ndarray:
    """Indices of the arm joints (q order) in the plant's full position vector."""
    return np.array([plant.GetJointByName(n, handles.model_instance).position_start()
                     for n in handles.joint_names])


def _wrap_toward(q: np.ndarray, q_nominal: np.ndarray, lower, upper) -> np.ndarray:
    """The 2π-equivalent of each joint angle nearest ``q_nominal`` that stays within limits."""
    k = np.round((q_nominal - q) / (2 * np.pi))
    wrapped = q + 2 * np.pi * k
    return np.where((wrapped >= lower) & (wrapped <= upper), wrapped, q)


def ik_seeds(count: int = 8, seed: int = 0, spread: float = 0.4) -> list[np.ndarray]:
    """Deterministic IK seeds: ``Q_HOME``, then ``count - 1`` Gaussian perturbations of it.

    ``spread`` is the standard deviation of the perturbations, rad.
    """
    rng = np.random.default_rng(seed)
    return [Q_HOME.copy(), *(Q_HOME + rng.normal(0.0, spread, (count - 1, 6)))]


def solve_frame_ik(
    plant: MultibodyPlant,
    plant_context,
    handles: Ur5Handles,
    frame: Frame,
    X_WF: RigidTransform,
    seeds: list[np.ndarray],
    *,
    q_nominal: np.ndarray = Q_HOME,
    position_tolerance: float = 1e-3,
    angle_tolerance: float = 1e-3,
    min_distance: float | None = 0.01,
    stop_at_first: bool = False,
    keep_elbow_sign: bool = True,
) -> np.ndarray | None:
    """Arm configuration q (6,) that puts ``frame`` at ``X_WF``, or None.

    Solves ``InverseKinematics`` from every seed (or until the first success with
    ``stop_at_first``) with a position constraint (box of half-width ``position_tolerance``,
    metres), an orientation constraint (``angle_tolerance``, rad), the joint limits and, when
    ``min_distance`` is set, a ``MinimumDistanceLowerBoundConstraint`` (metres) over all
    collision pairs not filtered (arm-arm, arm-shelf, arm-objects). With ``keep_elbow_sign``
    a solution must bend the elbow like ``q_nominal`` (the same arm posture branch). Of the
    solutions it returns the one nearest ``q_nominal``, each joint wrapped by 2π towards it.
    Other positions of the plant (free objects) stay as in ``plant_context``, which the call
    leaves unchanged.
    """
    indices = arm_position_indices(plant, handles)
    q_full = plant.GetPositions(plant_context).copy()
    lower = plant.GetPositionLowerLimits()[indices]
    upper = plant.GetPositionUpperLimits()[indices]
    others = np.setdiff1d(np.arange(plant.num_positions()), indices)
    best, best_distance = None, np.inf
    for seed in seeds:
        ik = InverseKinematics(plant, plant_context, with_joint_limits=True)
        q = ik.q()
        tol = np.full(3, position_tolerance)
        ik.AddPositionConstraint(frame, np.zeros(3), plant.world_frame(),
                                 X_WF.translation() - tol, X_WF.translation() + tol)
        ik.AddOrientationConstraint(frame, RotationMatrix(), plant.world_frame(),
                                    X_WF.rotation(), angle_tolerance)
        if len(others):
            ik.prog().AddBoundingBoxConstraint(q_full[others], q_full[others], q[others])
        if min_distance is not None:
            ik.AddMinimumDistanceLowerBoundConstraint(min_distance, min_distance + 0.05)
        guess = q_full.copy()
        guess[indices] = np.clip(seed, lower, upper)
        result = Solve(ik.prog(), guess)
        if not result.is_success():
            continue
        q_arm = _wrap_toward(result.GetSolution(q)[indices], q_nominal, lower, upper)
        if keep_elbow_sign and np.sign(q_arm[2]) != np.sign(q_nominal[2]):
            continue
        distance = float(np.linalg.norm(q_arm - q_nominal))
        if distance < best_distance:
            best, best_distance = q_arm, distance
        if stop_at_first:
            break
    plant.SetPositions(plant_context, q_full)
    return best
