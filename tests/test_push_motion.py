"""Push motion planning on the UR5 + shelf model, and the swept volume."""

import time

import numpy as np
import pytest
from pydrake.common.yaml import yaml_load_typed
from pydrake.geometry import Mesh, Role
from pydrake.math import RigidTransform, RollPitchYaw
from scipy.spatial import ConvexHull

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.push_motion import (
    SEGMENTS,
    PushMotionConfig,
    PushPlanner,
    benchmark_push_planning,
)
from msdm_drake.planning.push_sampler import (
    PushCandidate,
    PushSamplerConfig,
    box_scene_belief,
    encode_push,
    sample_pushes,
)
from msdm_drake.planning.swept_volume import (
    HULL_TOLERANCE,
    outer_hull,
    robot_geometry,
    swept_volume,
    voxelize,
)
from msdm_drake.scene.robot import Q_HOME, arm_position_indices, ik_seeds, solve_frame_ik
from msdm_drake.scene.shelf import WORKSPACE_MAX
from msdm_drake.scene.views import make_kinematic_model

GRID = VoxelGrid(0.01)


@pytest.fixture(scope="module")
def planner():
    return PushPlanner(make_kinematic_model(), grid=GRID)


@pytest.fixture(scope="module")
def front_push(planner):
    """A reachable push near the front centre, planned from the home configuration."""
    candidate = PushCandidate.between([0.0, 0.08, 0.05], [0.03, 0.18, 0.05])
    (planned,) = planner.plan_candidates([candidate], Q_HOME)
    return planned


def _fingertip_S(planner, q):
    planner.model.set_q(q)
    X_WF = planner.model.handles.fingertip.CalcPoseInWorld(planner.model.plant_context)
    return planner.model.X_WS.inverse().multiply(X_WF)


def test_config_loads_typed_from_yaml():
    config = yaml_load_typed(schema=PushMotionConfig, data="min_distance: 0.01\npush_speed: 0.05\n")
    assert (config.min_distance, config.push_speed, config.num_control_points) == (0.01, 0.05, 6)


def test_front_push_is_planned(front_push):
    assert front_push.plan_ok and front_push.reason == ""
    plan = front_push.plan
    assert list(plan.segments) == list(SEGMENTS)
    t = 0.0
    for name in SEGMENTS:  # Contiguous, in order, from t = 0.
        t0, t1 = plan.segments[name]
        assert t0 == pytest.approx(t) and t1 > t0
        t = t1
    assert plan.trajectory.start_time() == 0.0 and plan.trajectory.end_time() == pytest.approx(t)
    np.testing.assert_allclose(plan.trajectory.value(0.0).ravel(), Q_HOME, atol=1e-9)
    np.testing.assert_allclose(plan.trajectory.value(t).ravel(), plan.q_pre_push, atol=1e-9)
    assert 0.0 < plan.planning_time <= front_push.planning_time


def test_front_push_respects_limits_and_clears_the_shelf(planner, front_push):
    plant, traj = planner.model.plant, front_push.plan.trajectory
    indices = arm_position_indices(plant, planner.model.handles)
    lower, upper = plant.GetPositionLowerLimits()[indices], plant.GetPositionUpperLimits()[indices]
    v_max = plant.GetVelocityUpperLimits()[indices]
    for t in np.linspace(traj.start_time(), traj.end_time(), 400):
        q, v = traj.value(t).ravel(), traj.EvalDerivative(t, 1).ravel()
        assert np.all(q >= lower) and np.all(q <= upper)
        assert np.all(np.abs(v) <= v_max + 1e-9)
        assert planner.model.clearance(q, 0.01) > 0.0, f"collision at t = {t:.3f} s"
    assert np.abs(traj.EvalDerivative(traj.end_time(), 1)).max() < 1e-9


def test_fingertip_follows_the_push_line(planner, front_push):
    c, plan = front_push, front_push.plan
    t0, t1 = plan.segments["push"]
    for t in np.linspace(t0, t1, 60):
        X_SF = _fingertip_S(planner, plan.trajectory.value(t).ravel())
        r = X_SF.translation() - c.start_S
        along = r.dot(c.direction)
        assert -0.003 <= along <= c.length + 0.003
        assert np.linalg.norm(r - along * c.direction) < 0.004
        assert X_SF.translation()[2] == pytest.approx(c.height, abs=0.004)
        tool_axis = X_SF.rotation().matrix()[:, 2]
        assert tool_axis @ [0.0, 1.0, 0.0] > np.cos(np.radians(5.0))  # Points into the shelf.
    np.testing.assert_allclose(_fingertip_S(planner, plan.q_start).translation(), c.start_S,
                               atol=2e-3)
    np.testing.assert_allclose(_fingertip_S(planner, plan.q_end).translation(), c.end_S,
                               atol=2e-3)
    assert plan.max_line_deviation <= PushMotionConfig().max_line_deviation
    # The retreat retraces entry and push: it ends at the pre-push configuration.
    retreat = plan.segments["retreat"]
    np.testing.assert_allclose(plan.trajectory.value(retreat[0]).ravel(), plan.q_end, atol=1e-9)
    X_end = _fingertip_S(planner, plan.trajectory.value(retreat[1]).ravel())
    np.testing.assert_allclose(X_end.translation(), c.pre_push_S, atol=2e-3)
    # ... retreat_speedup times faster, along the same path.
    speedup = PushMotionConfig().retreat_speedup
    forward = plan.segments["push"][1] - plan.segments["entry"][0]
    assert retreat[1] - retreat[0] == pytest.approx(forward / speedup)
    for s in np.linspace(0.0, 1.0, 9):
        np.testing.assert_allclose(
            plan.trajectory.value(retreat[0] + s * (retreat[1] - retreat[0])).ravel(),
            plan.trajectory.value(plan.segments["push"][1] - s * forward).ravel(), atol=1e-9)


def test_retreat_speedup_beyond_the_velocity_limits_is_refused():
    with pytest.raises(MsdmError, match="retreat_speedup"):
        PushPlanner(make_kinematic_model(), PushMotionConfig(retreat_speedup=3.0), GRID)


def test_swept_volume_covers_the_push_and_stays_near_the_gripper(planner, front_push):
    c, plan, swept = front_push, front_push.plan, front_push.swept
    assert swept.shape == GRID.shape and swept.dtype == bool
    t0, t1 = plan.segments["push"]
    for t in np.linspace(t0, t1, 30):
        # Half a voxel behind the fingertip, between the closed fingers.
        p = _fingertip_S(planner, plan.trajectory.value(t).ravel()).translation()
        index, inside = GRID.index_of(p - [0.0, GRID.voxel_size / 2, 0.0])
        assert inside and swept[tuple(index)]
    centres = GRID.centres()[swept]
    # Nothing in front of the fingertip's farthest reach, nothing far beside the path of
    # the gripper and wrist, nothing above the wrist.
    assert centres[:, 1].max() <= max(c.start_S[1], c.end_S[1]) + GRID.voxel_size
    assert centres[:, 0].min() >= min(c.start_S[0], c.end_S[0]) - 0.2
    assert centres[:, 0].max() <= max(c.start_S[0], c.end_S[0]) + 0.2
    assert centres[:, 2].max() <= c.height + 0.25
    # The approach stays outside the shelf: it sweeps no voxel.
    geometry = robot_geometry(planner.model)
    assert not swept_volume(planner.model, geometry, plan.trajectory, GRID,
                            plan.segments["approach"]).any()
    zeta = encode_push(c, GRID)
    assert zeta["swept"].sum() == swept.sum()


def test_approach_around_the_shelf_top_is_optimized(planner):
    """From above the shelf's top board the joint-space path would cut through it."""
    m = planner.model
    X_WF = m.X_WS.multiply(RigidTransform(RollPitchYaw(np.pi, 0, 0), [0.2, 0.02, 0.46]))
    q_current = solve_frame_ik(m.plant, m.plant_context, m.handles, m.handles.fingertip, X_WF,
                               ik_seeds(8, spread=0.6), min_distance=0.01)
    assert q_current is not None
    plan = planner.plan(PushCandidate.between([0.0, 0.08, 0.05], [0.03, 0.18, 0.05]), q_current)
    assert plan.approach_optimized
    np.testing.assert_allclose(plan.trajectory.value(0.0).ravel(), q_current, atol=1e-6)
    t0, t1 = plan.segments["approach"]
    for t in np.linspace(t0, t1, 200):
        assert m.clearance(plan.trajectory.value(t).ravel(), 0.01) > 0.0


def test_unreachable_back_corner_fails_with_a_reason(planner):
    candidate = PushCandidate.between([-0.3, 0.3, 0.05], [-0.34, 0.39, 0.05])
    started = time.perf_counter()
    assert planner.plan_candidates([candidate], Q_HOME) == []
    assert time.perf_counter() - started < 10.0
    assert candidate.plan_ok is False and candidate.plan is None and candidate.swept is None
    assert candidate.reason == "push end unreachable"


def test_start_against_the_wall_is_in_collision(planner):
    candidate = PushCandidate.between([0.39, 0.1, 0.05], [0.39, 0.2, 0.05])
    assert planner.plan_candidates([candidate], Q_HOME) == []
    assert candidate.reason.startswith("push start in collision with shelf")


def test_sampled_candidates_are_planned(planner):
    belief = box_scene_belief(GRID, [-0.05, 0.1, 0.0], [0.05, 0.2, 0.12])
    candidates = sample_pushes(belief, PushSamplerConfig(), 0, k=3)
    planned = planner.plan_candidates(candidates, Q_HOME)
    assert len(planned) >= 2
    for c in candidates:
        assert c.plan_ok is not None and c.planning_time > 0.0
        assert (c.plan is not None) == c.plan_ok == (c.swept is not None) == (c.reason == "")
    for c in planned:
        assert c.swept.any() and c.plan.max_line_deviation < 0.005


def test_outer_hull_contains_the_mesh_hull_within_tolerance(planner):
    inspector = planner.model.plant.get_geometry_query_input_port().Eval(
        planner.model.plant_context).inspector()
    meshes = [inspector.GetShape(g) for g in inspector.GetAllGeometryIds(Role.kProximity)
              if isinstance(inspector.GetShape(g), Mesh)]
    assert meshes
    for mesh in meshes:
        surface = mesh.GetConvexHull()
        points = np.array([surface.vertex(i) for i in range(surface.num_vertices())])
        planes, vertices = outer_hull(points)
        assert np.all(points @ planes[:, :3].T + planes[:, 3] <= 1e-9)
        facets = ConvexHull(points).equations
        assert np.max(vertices @ facets[:, :3].T + facets[:, 3]) <= HULL_TOLERANCE + 1e-9
        assert len(planes) < len(facets)


@pytest.mark.parametrize("voxel_size", [0.01, 0.005])
def test_voxelize_marks_exactly_the_centres_inside(planner, voxel_size):
    grid = VoxelGrid(voxel_size)
    centres = grid.centres()
    rng = np.random.default_rng(0)
    for primitive in robot_geometry(planner.model).primitives:
        poses = np.array([RigidTransform(RollPitchYaw(*rng.uniform(-np.pi, np.pi, 3)),
                                         rng.uniform([-0.3, 0.05, 0.05], [0.3, 0.35, 0.35])
                                         ).GetAsMatrix4() for _ in range(2)])
        expected = np.zeros(grid.shape, bool)
        for X in poses:  # Brute force over the centres in the geometry's bounding box.
            vertices = primitive.vertices_G @ X[:3, :3].T + X[:3, 3]
            lo, _ = grid.index_of(np.maximum(vertices.min(0), grid.lower))
            hi, _ = grid.index_of(np.minimum(vertices.max(0), WORKSPACE_MAX - 1e-9))
            block = tuple(slice(a, b + 1) for a, b in zip(lo, hi))
            p_G = (centres[block] - X[:3, 3]) @ X[:3, :3]
            inside = np.all(p_G @ primitive.planes[:, :3].T + primitive.planes[:, 3] <= 1e-9, -1)
            if primitive.radius is not None:
                inside &= p_G[..., 0] ** 2 + p_G[..., 1] ** 2 <= primitive.radius**2
            expected[block] |= inside
        np.testing.assert_array_equal(voxelize(grid, primitive, poses), expected,
                                      err_msg=primitive.name)


def test_benchmark_reports_median_timings():
    result = benchmark_push_planning(k=2, repeats=1)
    assert result["k"] == 2 and result["candidates"] == 2
    for key in ("sampling_s", "total_s", "motion_s", "swept_s"):
        assert result[key] > 0.0
    assert result["total_s"] < 30.0
