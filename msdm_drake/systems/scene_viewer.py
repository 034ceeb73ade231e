"""``msdm scene show``: a scene in Drake's Meshcat with its views and ground truth.

Draws the station (shelf, UR5 + gripper at home, objects) with Drake's visualizers, every
candidate view as a camera frustum at its pose X_WC, and the ground-truth voxels coloured by
class under ``/ground_truth`` (hide or show it, and the views, in Meshcat's scene tree).
Meshcat listens on localhost unless the caller names another host.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat, MeshcatParams, MeshcatVisualizer, Rgba
from pydrake.perception import BaseField, Fields, PointCloud
from pydrake.systems.framework import DiagramBuilder

from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.scene.scene_file import load_scene
from msdm_drake.scene.station import ShelfStation
from msdm_drake.systems.belief_visualizer import CLASS_COLORS

#: Depth of the drawn frusta, metres.
FRUSTUM_DEPTH = 0.08


#: The interface Meshcat listens on unless the user asks for another (``--meshcat-host``).
MESHCAT_HOST = "localhost"


def localhost_meshcat(host: str = MESHCAT_HOST) -> Meshcat:
    """A Meshcat server bound to ``host``: localhost (never all interfaces, as Drake's own
    default is) unless the user explicitly names another interface."""
    return Meshcat(MeshcatParams(host=host))


def draw_views(meshcat: Meshcat, station: ShelfStation, prefix: str = "/views") -> None:
    """Each candidate view as a frustum (apex at the camera, FRUSTUM_DEPTH deep)."""
    w, h = station.config.camera.width, station.config.camera.height
    K = station.K
    corners = np.array([[0, 0], [w, 0], [w, h], [0, h]], float)
    rays = np.c_[(corners - K[:2, 2]) / np.diag(K)[:2], np.ones(4)] * FRUSTUM_DEPTH
    apex = np.zeros((4, 3))
    starts = np.concatenate([apex, rays]).T
    ends = np.concatenate([rays, np.roll(rays, -1, axis=0)]).T
    for k, X_WC in enumerate(station.views.X_WC):
        path = f"{prefix}/{k:02d}_{station.views.names[k]}"
        meshcat.SetLineSegments(path, starts, ends, 1.0, Rgba(0.1, 0.4, 0.9, 1.0))
        meshcat.SetTransform(path, X_WC)


def draw_ground_truth(meshcat: Meshcat, station: ShelfStation, voxel_size: float,
                      path: str = "/ground_truth") -> int:
    """Occupied ground-truth voxels as a class-coloured point cloud; returns their count."""
    grid = VoxelGrid(voxel_size)
    gt = ground_truth(station.scene, grid, station.catalog)
    idx = np.argwhere(gt.occupancy)
    cloud = PointCloud(len(idx), Fields(BaseField.kXYZs | BaseField.kRGBs))
    cloud.mutable_xyzs()[:] = (grid.centres()[gt.occupancy]).T
    cloud.mutable_rgbs()[:] = CLASS_COLORS[gt.classes[gt.occupancy]].T
    meshcat.SetObject(path, cloud, point_size=voxel_size)
    meshcat.SetTransform(path, station.X_WS)
    return len(idx)


def show_scene(path: str | Path, wait: bool = True, voxel_size: float = 0.01,
               meshcat: Meshcat | None = None, host: str = MESHCAT_HOST) -> Meshcat:
    """Draws the scene file ``path`` and prints the Meshcat URL; with ``wait``, serves until
    Ctrl-C. Without ``meshcat`` a server is started on ``host`` (after the file is read)."""
    scene = load_scene(path)
    meshcat = meshcat or localhost_meshcat(host)
    station = ShelfStation(scene)
    builder = DiagramBuilder()
    station_system = builder.AddSystem(station.diagram)
    MeshcatVisualizer.AddToBuilder(builder, station_system.GetOutputPort("query_object"), meshcat)
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    sub_context = diagram.GetMutableSubsystemContext(station_system, context)
    sub_context.SetStateAndParametersFrom(station.context)
    diagram.ForcedPublish(context)
    draw_views(meshcat, station)
    voxels = draw_ground_truth(meshcat, station, voxel_size)
    print(f"{path}: {len(scene.objects)} objects, {len(station.views)} views, {voxels} "
          f"ground-truth voxels at {voxel_size} m")
    print(f"Meshcat: {meshcat.web_url()}", flush=True)
    if wait:
        print("serving until Ctrl-C", flush=True)
        while True:
            time.sleep(1.0)
    return meshcat
