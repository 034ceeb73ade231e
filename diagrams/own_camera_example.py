"""Wire a BeliefSystem to your own camera: a plain RgbdSensor in a diagram built from scratch.

The scene: a shelf board (label 0) and two boxes whose RenderLabel is their class id
(2 cracker_box, 5 mustard_bottle), seen by an RgbdSensor with RenderEngineVtk from the front.
One forced event integrates the frame; the script prints what the belief now knows.

    python diagrams/own_camera_example.py            # headless, prints a summary
    python diagrams/own_camera_example.py --meshcat  # also draws it at a localhost URL
"""

import argparse
import time

import numpy as np
from pydrake.geometry import (
    Box,
    ClippingRange,
    ColorRenderCamera,
    DepthRange,
    DepthRenderCamera,
    GeometryInstance,
    IllustrationProperties,
    MakeRenderEngineVtk,
    Meshcat,
    MeshcatParams,
    MeshcatVisualizer,
    PerceptionProperties,
    RenderCameraCore,
    RenderEngineVtkParams,
    RenderLabel,
    Rgba,
)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.sensors import CameraInfo, RgbdSensor

from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.naive_update import NaiveWeights
from msdm_drake.systems.belief_system import BeliefSystem
from msdm_drake.systems.belief_visualizer import BeliefVisualizer

#: Pose of the shelf frame S in the world: board top 0.5 m above the floor, 0.6 m ahead.
X_WS = RigidTransform([0.0, 0.6, 0.5])
#: (centre in S, size, class id, colour) of the boxes standing on the board, metres.
BOXES = [
    ([-0.1, 0.15, 0.1], [0.16, 0.06, 0.2], 2, Rgba(0.8, 0.3, 0.2, 1.0)),
    ([0.15, 0.22, 0.09], [0.05, 0.08, 0.18], 5, Rgba(0.9, 0.8, 0.1, 1.0)),
]
#: Camera eye and target in S, metres.
EYE_S, TARGET_S = np.array([0.0, -0.35, 0.35]), np.array([0.0, 0.2, 0.05])


def camera_pose_in_shelf(eye: np.ndarray, target: np.ndarray) -> RigidTransform:
    """X_SC of a Drake camera (x right, y down, z forward) at ``eye`` looking at ``target``."""
    z = (target - eye) / np.linalg.norm(target - eye)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    return RigidTransform(RotationMatrix(np.column_stack([x, np.cross(z, x), z])), eye)


def _add_box(plant, name: str, X_SB: RigidTransform, size, label: RenderLabel, rgba: Rgba):
    instance = GeometryInstance(X_WS.multiply(X_SB), Box(*size), name)
    illustration = IllustrationProperties()
    illustration.AddProperty("phong", "diffuse", rgba)
    perception = PerceptionProperties()
    perception.AddProperty("phong", "diffuse", rgba)
    perception.AddProperty("label", "id", label)
    instance.set_illustration_properties(illustration)
    instance.set_perception_properties(perception)
    plant.RegisterVisualGeometry(plant.world_body(), instance)


def build(
    meshcat: Meshcat | None = None, grid: VoxelGrid | None = None
) -> tuple[Diagram, BeliefSystem]:
    """The diagram plant + scene graph + RgbdSensor -> BeliefSystem (-> BeliefVisualizer)."""
    grid = grid or VoxelGrid()
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, time_step=0.0)
    scene_graph.AddRenderer("vtk", MakeRenderEngineVtk(RenderEngineVtkParams()))
    board = RigidTransform([0.0, 0.2, -0.01])  # 2 cm thick, top face at z_S = 0
    _add_box(plant, "board", board, [0.8, 0.4, 0.02], RenderLabel.kDontCare, Rgba(0.6, 0.5, 0.4, 1))
    for i, (centre, size, cls, rgba) in enumerate(BOXES):
        _add_box(plant, f"box{i}", RigidTransform(centre), size, RenderLabel(cls), rgba)
    plant.Finalize()

    info = CameraInfo(width=640, height=480, fov_y=np.pi / 3)
    core = RenderCameraCore("vtk", info, ClippingRange(0.01, 3.0), RigidTransform())  # X_BC = I
    sensor = builder.AddSystem(
        RgbdSensor(
            parent_id=scene_graph.world_frame_id(),
            X_PB=X_WS.multiply(camera_pose_in_shelf(EYE_S, TARGET_S)),
            color_camera=ColorRenderCamera(core, show_window=False),
            depth_camera=DepthRenderCamera(core, DepthRange(0.02, 1.5)),
        )
    )
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    belief = builder.AddSystem(BeliefSystem(grid, X_WS, info, NaiveWeights()))
    belief.set_name("belief")
    builder.Connect(sensor.depth_image_32F_output_port(), belief.GetInputPort("depth_image"))
    builder.Connect(sensor.label_image_output_port(), belief.GetInputPort("label_image"))
    builder.Connect(sensor.body_pose_in_world_output_port(), belief.GetInputPort("X_WC"))
    if meshcat is not None:
        MeshcatVisualizer.AddToBuilder(builder, scene_graph, meshcat)
        viz = builder.AddSystem(BeliefVisualizer(meshcat, X_WS))
        builder.Connect(belief.GetOutputPort("belief"), viz.get_input_port())
    return builder.Build(), belief


def summary(belief: Belief) -> dict[str, float | int | list[int]]:
    """What the belief knows: completion, voxel counts and the classes seen in the top view."""
    p = belief.p_occupied()
    classes = belief.sem_argmax()
    return {
        "completion": belief.completion(),
        "voxels_occupied": int(np.count_nonzero(p > 0.5)),
        "voxels_free": int(np.count_nonzero(p < 0.5)),
        "columns_background": int(np.count_nonzero(belief.sem_probs()[..., 0] > 0.5)),
        "classes_seen": sorted(int(c) for c in np.unique(classes[classes > 0])),
    }


def main(argv: list[str] | None = None) -> dict[str, float | int | list[int]]:
    """Build, integrate one frame, print the summary (and serve Meshcat with --meshcat)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--meshcat", action="store_true", help="draw in Meshcat on localhost")
    args = parser.parse_args(argv)
    meshcat = Meshcat(MeshcatParams(host="localhost")) if args.meshcat else None
    diagram, belief = build(meshcat)
    context = diagram.CreateDefaultContext()
    start = time.perf_counter()
    diagram.ExecuteForcedEvents(context)  # render, integrate, publish
    elapsed = time.perf_counter() - start
    result = summary(belief.get_belief(belief.GetMyContextFromRoot(context)))
    for key, value in result.items():
        print(f"{key}: {value}")
    print(f"render + update: {elapsed:.2f} s")
    if meshcat is not None:
        print(f"Meshcat: {meshcat.web_url()}  (Ctrl-C to quit)")
        try:
            while True:
                time.sleep(1.0)
        except KeyboardInterrupt:
            pass
    return result


if __name__ == "__main__":
    main()
