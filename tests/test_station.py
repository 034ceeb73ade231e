"""ShelfStation: ports, observations (frames, labels, depth against geometry), per-object
visibility, the arm's joint PD control, rebuilds and the typed YAML config."""

import time

import numpy as np
import pytest
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed
from pydrake.geometry import RenderLabel
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource
from pydrake.systems.sensors import CameraConfig
from scipy.ndimage import binary_dilation

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.scene.camera import camera_K, clean_labels
from msdm_drake.scene.catalog import DEFAULT_CATALOG
from msdm_drake.scene.scene_file import Scene, SceneObject
from msdm_drake.scene.scene_geometry import check_scene_geometry
from msdm_drake.scene.shelf import INTERIOR, WORKSPACE_MAX, WORKSPACE_MIN
from msdm_drake.scene.station import ShelfStation, StationConfig, load_station_config

SCENE = Scene((
    SceneObject("cracker_box", (0.0, 0.15, 0.0), (0, 0, 20)),
    SceneObject("master_chef_can", (-0.2, 0.1, 0.0)),
    SceneObject("mustard_bottle", (0.2, 0.25, 0.0), (0, 0, -30)),
))
# Two same-class cans either side, and a tuna can hidden behind a crosswise cracker box.
HIDDEN_SCENE = Scene((
    SceneObject("tomato_soup_can", (-0.15, 0.1, 0.0)),
    SceneObject("tomato_soup_can", (0.15, 0.1, 0.0)),
    SceneObject("cracker_box", (0.0, 0.1, 0.0), (0, 0, 90)),
    SceneObject("tuna_fish_can", (0.0, 0.3, 0.0)),
))
CENTRE_VIEW = "x+6_y-30_z+25"
LOW_VIEW = "x+6_y-30_z+10"


@pytest.fixture(scope="module")
def station():
    check_scene_geometry(SCENE)
    return ShelfStation(SCENE)


@pytest.fixture(scope="module")
def object_station():
    check_scene_geometry(HIDDEN_SCENE)
    return ShelfStation(HIDDEN_SCENE, label_mode="object")


def test_exported_ports(station):
    d = station.diagram
    for name in ("depth_image", "label_image", "color_image", "X_WC", "ur5.state",
                 "query_object", "body_poses"):
        assert d.HasOutputPort(name), name
    assert d.HasInputPort("ur5.desired_state")
    assert d.GetInputPort("ur5.desired_state").size() == 12
    assert d.GetOutputPort("ur5.state").size() == 12


def test_observation_fields_and_frames(station):
    k = station.views.names.index(CENTRE_VIEW)
    obs = station.renderer.observe(k)
    h, w = station.config.camera.height, station.config.camera.width
    assert obs.depth.shape == (h, w) and obs.depth.dtype == np.float32
    assert obs.label.shape == (h, w) and obs.label.dtype == np.int16
    assert obs.view == k
    assert np.allclose(obs.K, camera_K(station.config.camera))
    assert obs.K[0, 0] == pytest.approx(w / 2 / np.tan(np.radians(58.0) / 2))
    X_WC = station.handles.camera.CalcPoseInWorld(station.plant_context)
    assert np.allclose(obs.X_WC.GetAsMatrix4(), X_WC.GetAsMatrix4())
    assert np.allclose(obs.X_WC.GetAsMatrix4(), station.views.X_WC[k].GetAsMatrix4(), atol=1e-9)
    assert np.allclose(obs.X_WS.GetAsMatrix4(), station.config.placement.X_WS.GetAsMatrix4())
    X_SC = obs.X_SC
    assert X_SC.translation()[1] < 0
    z_C_in_S = X_SC.rotation().col(2)
    assert z_C_in_S[1] > 0.8  # Looking into the shelf.
    # The optical axis reaches the interior box.
    p = X_SC.translation() + z_C_in_S * (0.2 - X_SC.translation()[1]) / z_C_in_S[1]
    assert np.all(p > WORKSPACE_MIN) and np.all(p < WORKSPACE_MAX)
    assert np.allclose(station.arm_positions(), station.views.q[k])
    other = station.renderer.observe(station.views.q[0])
    assert other.view == -1
    # Observations own their data: the next render does not change an earlier one.
    assert np.allclose(obs.X_WC.GetAsMatrix4(), X_WC.GetAsMatrix4())
    assert not np.allclose(other.X_WC.GetAsMatrix4(), X_WC.GetAsMatrix4())


def test_gripper_stays_out_of_the_image(station):
    for k in range(len(station.views)):
        depth = station.renderer.observe(k).depth
        assert not (depth == 0).any(), station.views.names[k]  # Nothing nearer than 7 cm.
        assert np.nanmin(depth) > 0.15, station.views.names[k]


def test_label_classes_match_the_scene(station):
    ids = {DEFAULT_CATALOG.by_name(o.class_name).id for o in SCENE.objects}
    for name in (CENTRE_VIEW, "x-30_y-15_z+25", "x+30_y-30_z+40"):
        labels = set(np.unique(station.renderer.observe(station.views.names.index(name)).label))
        assert labels <= ids | {0}, name
        assert 0 in labels
    centre = station.renderer.observe(station.views.names.index(CENTRE_VIEW)).label
    assert set(np.unique(centre)) == ids | {0}


def test_robot_and_shelf_are_labelled_background(station):
    inspector = station.scene_graph.model_inspector()
    plant = station.plant
    robot_bodies = set(plant.GetBodyIndices(station.handles.model_instance))
    rendered = set()
    for geometry_id in inspector.GetAllGeometryIds():
        props = inspector.GetPerceptionProperties(geometry_id)
        if props is None:
            continue
        body = plant.GetBodyFromFrameId(inspector.GetFrameId(geometry_id))
        if body.index() in robot_bodies or body.index() == plant.world_body().index():
            assert props.GetProperty("label", "id") == RenderLabel(0), inspector.GetName(
                geometry_id)
            rendered.add(body.name())
    links = {"base_link", "shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link",
             "wrist_2_link", "wrist_3_link", "gripper", "world"}
    assert links <= rendered  # Every link is rendered (so it occludes), with label 0.


def test_reserved_labels_become_background():
    raw = np.array([[0, 3, int(RenderLabel.kEmpty)], [int(RenderLabel.kDontCare),
                    int(RenderLabel.kDoNotRender), 14]], dtype=np.int16)
    assert clean_labels(raw).tolist() == [[0, 3, 0], [0, 0, 14]]


def _points_S(obs):
    """Back-projects the valid depth pixels into S."""
    v, u = np.nonzero(np.isfinite(obs.depth) & (obs.depth > 0))
    z = obs.depth[v, u].astype(float)
    K = obs.K
    p_C = np.stack([(u - K[0, 2]) * z / K[0, 0], (v - K[1, 2]) * z / K[1, 1], z], axis=1)
    X = obs.X_SC
    return p_C @ X.rotation().matrix().T + X.translation(), obs.label[v, u]


def test_depth_agrees_with_the_geometry(station):
    grid = VoxelGrid(0.01)
    gt = ground_truth(SCENE, grid)
    near_object = binary_dilation(gt.occupancy, np.ones((3, 3, 3), bool))
    for name in (CENTRE_VIEW, "x-18_y-15_z+10", "x+30_y-15_z+40"):
        p_S, labels = _points_S(station.renderer.observe(station.views.names.index(name)))
        inside = np.all((p_S >= WORKSPACE_MIN) & (p_S <= WORKSPACE_MAX), axis=1)
        p = p_S[inside]
        assert len(p) > 50_000, name
        x, y, z = p.T
        w, d, h = INTERIOR
        near_board = np.minimum.reduce([z, h - z, x + w / 2, w / 2 - x, d - y]) <= grid.voxel_size
        idx, in_grid = grid.index_of(p)
        idx = np.clip(idx, 0, np.array(grid.shape) - 1)
        explained = near_board | near_object[idx[:, 0], idx[:, 1], idx[:, 2]]
        assert explained.mean() >= 0.95, (name, explained.mean())
        # Object pixels land on their object.
        on_object = labels[inside] > 0
        assert near_object[idx[on_object, 0], idx[on_object, 1], idx[on_object, 2]].mean() > 0.98


def test_object_mode_counts_pixels_per_object(object_station):
    st = object_station
    low = st.views.names.index(LOW_VIEW)
    counts = st.renderer.object_visible_pixels()
    assert counts.shape == (len(st.views), len(HIDDEN_SCENE.objects))
    assert counts[low, 0] > 100 and counts[low, 1] > 100  # Same class, counted apart.
    assert counts[low, 2] > 1000
    assert counts[low, 3] == 0  # Hidden behind the box ...
    assert counts[:, 3].max() > 0  # ... but seen from some (higher) view.
    # The observation still carries class ids.
    obs = st.renderer.observe(low)
    assert set(np.unique(obs.label)) == {0, 2, 4}
    assert (obs.label == 4).sum() == counts[low, 0] + counts[low, 1]


def test_object_pixels_need_object_labels(station):
    with pytest.raises(MsdmError, match="label_mode"):
        station.renderer.object_visible_pixels([0])


def test_arm_tracks_desired_state():
    station = ShelfStation(Scene())
    q_goal = station.views.q[0]
    builder = DiagramBuilder()
    diagram = builder.AddSystem(station.diagram)
    source = builder.AddSystem(ConstantVectorSource(np.r_[q_goal, np.zeros(6)]))
    builder.Connect(source.get_output_port(), diagram.GetInputPort("ur5.desired_state"))
    simulator = Simulator(builder.Build())
    plant_context = station.plant.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    station.plant.SetPositions(plant_context, station.handles.model_instance,
                               station.handles.q_home)
    simulator.AdvanceTo(0.6)
    x = station.plant.GetPositionsAndVelocities(plant_context, station.handles.model_instance)
    assert np.abs(x[:6] - q_goal).max() < 2e-3
    assert np.abs(x[6:]).max() < 0.05


def test_set_scene_rebuilds_quickly_and_poses_follow(object_station):
    start = time.perf_counter()
    object_station.set_scene(SCENE)
    elapsed = time.perf_counter() - start
    assert elapsed < 2.0
    for X_SO, obj in zip(object_station.object_poses(), SCENE.objects):
        assert np.allclose(X_SO.GetAsMatrix4(), obj.X_SO.GetAsMatrix4(), atol=1e-9)
    obs = object_station.renderer.observe(object_station.views.names.index(CENTRE_VIEW))
    assert set(np.unique(obs.label)) == {0, 1, 2, 5}
    object_station.set_scene(HIDDEN_SCENE)


def test_config_loads_from_yaml(tmp_path):
    config = yaml_load_typed(schema=StationConfig, data="""
shelf_xyz: [0.0, 0.62, 0.01]
camera: {width: 320, height: 240, focal: !FovDegrees {y: 45.0}}

views: {y_S: [-0.3]}
plant: {time_step: 0.001}
""")
    assert config.placement.xyz == (0.0, 0.62, 0.01)
    assert config.camera.width == 320 and config.camera.focal.y == 45.0
    assert config.camera.focal.x is None  # A new field of view: square pixels, no merged x.
    assert config.camera.z_near == 0.07  # The wrist camera's, not CameraConfig's own default.
    assert config.views.y_S == [-0.3]
    assert config.plant.time_step == 0.001 and config.plant.discrete_contact_approximation == "sap"
    with pytest.raises(MsdmError, match="label_mode"):
        ShelfStation(Scene(), label_mode="instance")
    path = tmp_path / "station.yaml"
    path.write_text("shelf_xyz: [0.0, 0.6, 0.0]\nbogus: 1\n")
    with pytest.raises(MsdmError, match="bogus"):
        load_station_config(path)
    with pytest.raises(MsdmError, match="arm_kp"):
        ShelfStation(Scene(), StationConfig(arm_kp=[1.0]))


def test_the_wrist_camera_is_a_drake_camera_config():
    """The camera is Drake's CameraConfig added by ApplyCameraConfig: its intrinsics are the
    sensor's, nothing publishes images, and a mounting the views do not fit is refused."""
    station = ShelfStation(Scene(), StationConfig(camera=_camera(
        width=320, height=240, focal=CameraConfig.FovDegrees(x=58.0))))
    sensor = station.diagram.GetSubsystemByName("rgbd_sensor_wrist_camera")
    assert station.renderer.observe(0).depth.shape == (240, 320)
    np.testing.assert_allclose(station.K, camera_K(station.config.camera))
    assert station.K[0, 2] == 159.5
    assert station.K[0, 0] == station.K[1, 1] == pytest.approx(160 / np.tan(np.radians(29)))
    assert not any("Publisher" in type(s).__name__ for s in station.diagram.GetSystems())
    assert sensor.depth_image_32F_output_port() is not None
    for changes, problem in (({"output_delay": 0.1}, "output_delay"),
                             ({"renderer_name": "other"}, "renderer"),
                             ({"width": -4}, "station.camera"),
                             ({"focal": CameraConfig.FocalLength(x=500.0, y=600.0)}, "square")):
        with pytest.raises(MsdmError, match=problem):
            ShelfStation(Scene(), StationConfig(camera=_camera(**changes)))
    offset = _camera()
    offset.X_PB.translation = [0.0, 0.0, 0.01]
    with pytest.raises(MsdmError, match="X_PB"):
        ShelfStation(Scene(), StationConfig(camera=offset))
    other_frame = _camera()
    other_frame.X_PB.base_frame = "ur5::tool0"
    with pytest.raises(MsdmError, match="base_frame"):
        ShelfStation(Scene(), StationConfig(camera=other_frame))


def _camera(**changes):
    from msdm_drake.scene.camera import wrist_camera_config

    camera = wrist_camera_config()
    for name, value in changes.items():
        setattr(camera, name, value)
    return camera


def test_the_station_diagram_starts_in_its_scene():
    """MakeShelfStation: the scene's object poses and the arm's home posture are the plant's
    defaults, so a plain default context (and a plain Simulator) starts in the scene."""
    from msdm_drake.systems.episode_diagram import EpisodeConfig, MakeShelfStation

    diagram = MakeShelfStation(EpisodeConfig(), HIDDEN_SCENE)
    context = diagram.CreateDefaultContext()
    reference = ShelfStation(HIDDEN_SCENE)  # Its own context is set to the scene explicitly.
    x = diagram.GetOutputPort("ur5.state").Eval(context)
    np.testing.assert_array_equal(x, np.concatenate([reference.handles.q_home, np.zeros(6)]))
    plant = diagram.GetSubsystemByName("plant")
    poses = diagram.GetOutputPort("body_poses").Eval(context)
    for index, X_SO in zip(reference.object_bodies, reference.object_poses()):
        X_WO = poses[int(index)]
        np.testing.assert_allclose(reference.X_WS.inverse().multiply(X_WO).GetAsMatrix4(),
                                   X_SO.GetAsMatrix4(), atol=1e-12)
    assert plant.num_bodies() == reference.plant.num_bodies()
    Simulator(diagram).AdvanceTo(0.02)  # Runs as it is (no input: the arm holds still).


def test_a_station_config_pickles_with_its_drake_config_types():
    """Batch workers get their scenario pickled; Drake's config types travel as YAML."""
    import pickle

    config = StationConfig()
    config.plant.time_step = 0.003
    config.scene_graph.default_proximity_properties.hydroelastic_modulus = 2e7
    copy = pickle.loads(pickle.dumps(config))
    assert copy.plant.time_step == 0.003 and copy.plant.discrete_contact_approximation == "sap"
    assert copy.scene_graph.default_proximity_properties.hydroelastic_modulus == 2e7
    assert copy.arm_kp == config.arm_kp
    for name in ("camera", "visualization"):  # Drake's config types compare by identity.
        assert yaml_dump_typed(getattr(copy, name)) == yaml_dump_typed(getattr(config, name))
    assert copy.camera.X_PB.base_frame == "ur5::camera"


def test_the_kinematic_renderer_is_the_station_seen_through_its_own_ports(station):
    """KinematicRenderer: the arm set kinematically, the images those of the station
    Diagram's ports for that context (no second renderer, no simulation)."""
    k = 3
    obs = station.renderer.observe(k)
    depth = station.diagram.GetOutputPort("depth_image").Eval(station.context).data[:, :, 0]
    np.testing.assert_array_equal(obs.depth, depth)
    assert np.allclose(station.arm_positions(), station.views.q[k]) and obs.view == k
    with pytest.raises(MsdmError, match="candidate views"):
        station.renderer.observe(len(station.views))
