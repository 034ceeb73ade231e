"""The episode Diagram: arm motions, the planner's state machine, the episode record, pushes
in simulation and ``msdm run`` / ``msdm demo``. Small scenes, 2 cm grid, budgets of 1-2."""

import dataclasses
import json
import subprocess
import sys

import numpy as np
import pytest
from pydrake.math import RigidTransform
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import EventStatus
from records import untimed

from msdm_drake.cli import main
from msdm_drake.errors import MsdmError
from msdm_drake.eval.batch import scenario_differences
from msdm_drake.eval.episode import WALL_SCENE, locate, make_agent, run_episode
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.map_completion import StopRule
from msdm_drake.planning.actions import PushAction, ViewAction
from msdm_drake.planning.policy_config import PushRules
from msdm_drake.planning.push_motion import PushPlanner
from msdm_drake.planning.push_sampler import R_SF_PUSH, PushCandidate
from msdm_drake.scene.robot import Q_HOME, ik_seeds, solve_frame_ik
from msdm_drake.scene.scene_file import Scene, SceneObject, load_scene, save_scene
from msdm_drake.scene.views import load_views, make_kinematic_model
from msdm_drake.systems.arm_motion import (
    ArmMotionError,
    ArmMotionPlanner,
    rest_to_rest,
    retrace,
)
from msdm_drake.systems.episode_diagram import (
    SCENARIO_FILE,
    EpisodeConfig,
    build_episode_diagram,
    load_episode_config,
    scenario_to_dict,
)
from msdm_drake.systems.scene_viewer import localhost_meshcat

GRID = VoxelGrid(0.02)
SCENE = Scene((SceneObject("master_chef_can", (0.0, 0.14, 0.0)),
               SceneObject("cracker_box", (-0.2, 0.2, 0.0), (0, 0, 10))), "can_and_box")
HANDCRAFTED = locate(WALL_SCENE, "wall scene")  # hc_00_wall
METRICS = ("occ_iou", "sem_miou", "occ_ece", "sem_mece", "completion")
STEP_KEYS = {"t", "action", *METRICS, "decision_s"}
FINAL_KEYS = {*METRICS, "pushes", "steps"}


def _config(**planner) -> EpisodeConfig:
    config = EpisodeConfig(voxel_size=GRID.voxel_size)
    config.planner = dataclasses.replace(config.planner, **planner)
    return config


def _run(*args, **kwargs) -> dict:
    """``run_episode`` with fast view moves, as the batches run."""
    return run_episode(*args, kinematic_views=True, **kwargs)


@pytest.fixture(scope="module")
def model():
    return make_kinematic_model()


@pytest.fixture(scope="module")
def views(model):
    return load_views(model=model)


@pytest.fixture(scope="module")
def motion(model):
    return ArmMotionPlanner(model)


# Arm motions.


def test_direct_motion_is_within_velocity_limits_and_at_rest_at_its_ends(motion, views):
    m = motion.plan(views.q[0], views.q[35], t0=2.0)
    trajectory = m.trajectory
    assert m.route == "direct" and m.clearance >= motion.config.min_clearance - 1e-6
    assert trajectory.start_time() == 2.0
    np.testing.assert_allclose(trajectory.value(2.0).ravel(), views.q[0], atol=1e-12)
    np.testing.assert_allclose(trajectory.value(trajectory.end_time()).ravel(), views.q[35],
                               atol=1e-12)
    for t in (trajectory.start_time(), trajectory.end_time()):
        np.testing.assert_allclose(trajectory.EvalDerivative(t, 1).ravel(), 0.0, atol=1e-9)
    times = np.linspace(2.0, trajectory.end_time(), 401)
    speed = max(np.max(np.abs(trajectory.EvalDerivative(t, 1).ravel()) / motion.velocity_limits)
                for t in times)
    acceleration = max(np.max(np.abs(trajectory.EvalDerivative(t, 2).ravel())) for t in times)
    assert speed <= motion.config.speed_factor + 1e-6
    assert acceleration <= motion.config.acceleration_limit + 1e-6
    # Time-optimal for the straight segment: the slowest joint reaches one of its limits.
    assert (speed > motion.config.speed_factor - 1e-3
            or acceleration > motion.config.acceleration_limit - 1e-3)
    # Along the straight joint-space segment (what the clearance check samples).
    dq = views.q[35] - views.q[0]
    for t in times[::40]:
        step = trajectory.value(t).ravel() - views.q[0]
        np.testing.assert_allclose(step, (step @ dq) / (dq @ dq) * dq, atol=1e-9)
    fast = motion.plan(views.q[0], views.q[35], speed_factor=1.0, min_duration=0.2).trajectory
    assert fast.end_time() == pytest.approx(motion.profile(views.q[0], views.q[35], 1.0, 0.2)[0])
    assert fast.end_time() < trajectory.end_time() - 2.0


def test_a_short_move_is_a_triangle_at_the_acceleration_limit(motion):
    q_a = Q_HOME.copy()
    q_b = q_a + np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.2])  # 0.2 rad of the last wrist joint
    duration, _ = motion.profile(q_a, q_b, min_duration=0.0)
    assert duration == pytest.approx(2.0 * np.sqrt(0.2 / motion.config.acceleration_limit))
    trajectory = rest_to_rest(q_a, q_b, 0.0, duration, motion.config.acceleration_limit / 0.2)
    peak = trajectory.EvalDerivative(0.5 * duration, 1).ravel()[5]
    assert peak == pytest.approx(np.sqrt(0.2 * motion.config.acceleration_limit))
    np.testing.assert_allclose(trajectory.value(duration).ravel(), q_b, atol=1e-12)
    # Held to min_duration, the same move cruises slower and still ends at rest at q_b.
    slow = motion.plan(q_a, q_b, min_duration=1.0).trajectory
    assert slow.end_time() == pytest.approx(1.0)
    np.testing.assert_allclose(slow.EvalDerivative(1.0, 1).ravel(), 0.0, atol=1e-9)


def test_folded_view_is_reached_by_turning_a_wrist_the_other_way(motion, model, views):
    # View 12 (top left) folds the arm; the straight interpolation from anywhere else passes
    # through self-collision, the same pose with wrist 1 a revolution lower does not.
    k = views.names.index("x-30_y-30_z+40")
    m = motion.plan(views.q[k + 1], views.q[k])
    turns = (m.goal - views.q[k]) / (2 * np.pi)
    np.testing.assert_allclose(turns, np.round(turns), atol=1e-12)
    assert np.any(np.round(turns) != 0) and m.route == "direct"
    X_error = model.camera_pose(m.goal).InvertAndCompose(model.camera_pose(views.q[k]))
    assert np.linalg.norm(X_error.translation()) < 1e-9


def _fingertip_ik(model, p_S, seeds):
    X_WF = RigidTransform(model.X_WS.rotation().multiply(R_SF_PUSH), model.X_WS.multiply(p_S))
    return solve_frame_ik(model.plant, model.plant_context, model.handles,
                          model.handles.fingertip, X_WF, seeds, min_distance=0.005,
                          stop_at_first=True)


def test_leaving_the_shelf_goes_through_a_safe_intermediate(motion, model, views):
    q_pre = _fingertip_ik(model, np.array([0.0, -0.05, 0.05]), ik_seeds(8, spread=0.6))
    q_in = _fingertip_ik(model, np.array([0.0, 0.2, 0.05]), [q_pre, *ik_seeds(8, spread=0.6)])
    goal = views.q[views.names.index("x+30_y-30_z+10")]
    with pytest.raises(ArmMotionError, match="every direct and via route"):
        motion.plan(q_in, goal, via=())
    m = motion.plan(q_in, goal, via=(q_pre,))
    assert m.route == "via 0" and m.clearance >= 0.0


def test_a_start_in_collision_is_refused(motion, views):
    folded = Q_HOME.copy()
    folded[2] = 3.1  # the forearm folded onto the upper arm
    with pytest.raises(ArmMotionError, match="start configuration in collision"):
        motion.plan(folded, views.q[0])


def test_retrace_goes_back_along_the_path(views):
    trajectory = rest_to_rest(views.q[0], views.q[5], 0.0, 2.0, acceleration=2.0)
    q_now = trajectory.value(1.2).ravel() + 0.01
    back = retrace(trajectory, 1.2, q_now, t0=5.0)
    assert back.start_time() == 5.0 and back.end_time() == pytest.approx(6.2)
    np.testing.assert_allclose(back.value(5.0).ravel(), q_now)
    np.testing.assert_allclose(back.value(6.2).ravel(), views.q[0], atol=1e-12)
    np.testing.assert_allclose(back.EvalDerivative(6.2, 1).ravel(), 0.0, atol=1e-9)
    # 0.8 s after its start the way back is where the trajectory was 0.8 s before 1.2 s.
    np.testing.assert_allclose(back.value(5.8).ravel(), trajectory.value(0.4).ravel(), atol=2e-3)


# Episodes.


@pytest.fixture(scope="module")
def random_records():
    """Two episodes of the random agent, same seed (fast view moves)."""
    return [_run(SCENE, "random", 2, 3, _config()) for _ in range(2)]


def test_record_has_the_design_keys_and_metrics_in_range(random_records):
    record = random_records[0]
    assert {k: record[k] for k in ("scene", "agent", "budget", "seed")} == {
        "scene": "can_and_box", "agent": "random", "budget": 2, "seed": 3}
    assert len(record["steps"]) == 2 and FINAL_KEYS <= set(record["final"])
    assert [s["t"] for s in record["steps"]] == [1, 2]
    views = [s["view"] for s in record["steps"]]
    assert views[0] != views[1] and all(isinstance(v, int) for v in views)
    for entry in [*record["steps"], record["final"]]:
        for key in METRICS:
            assert 0.0 <= entry[key] <= 1.0, (key, entry[key])
    for step in record["steps"]:
        assert STEP_KEYS <= set(step) and step["action"] == "view" and step["decision_s"] >= 0
    # A naive voxel needs five agreeing views to be confident (belief mass 20 / 22 >= 0.9).
    assert record["steps"][1]["completion"] == record["steps"][0]["completion"] == 0.0
    final = record["final"]
    assert (final["steps"], final["pushes"], final["stop"]) == (2, 0, "budget")
    assert final["occ_iou"] == record["steps"][-1]["occ_iou"]
    json.dumps(record)


def test_same_seed_same_record(random_records):
    assert untimed(random_records[0]) == untimed(random_records[1])


class Scripted:
    """A scripted test policy: its decisions follow from the step alone, so it remembers
    nothing the planner must keep (``memory()`` is None)."""

    def memory(self):
        return None

    def restore(self, memory) -> None:
        assert memory is None


class ScriptedViews(Scripted):
    """A naive-update policy that takes the given views in order."""

    name, uses_completion = "scripted", False

    def __init__(self, views):
        self.views = list(views)

    def reset(self, seed):
        pass

    def decide(self, belief, q, step, info, steps_left=None):
        return ViewAction(self.views[step])

    def observe(self, executed):
        pass


def test_the_observer_sees_each_step_and_the_final_map_the_record_scores(tmp_path):
    seen = []

    def observer(step, belief, truth):
        p = belief.alpha / (belief.alpha + belief.beta)
        seen.append((step, float(np.count_nonzero((p > 0.5) & truth.occupancy))
                     / np.count_nonzero((p > 0.5) | truth.occupancy), belief.alpha.copy()))

    path = tmp_path / "belief.npz"
    record = _run(SCENE, ScriptedViews([0, 18]), 2, 0, _config(), save_belief=path,
                         observer=observer)
    assert [s for s, _, _ in seen] == [0, 1, None]
    assert [iou for _, iou, _ in seen] == pytest.approx(
        [s["occ_iou"] for s in record["steps"]] + [record["final"]["occ_iou"]])
    assert not np.array_equal(seen[0][2], seen[1][2])  # each step's own map, not a view
    np.testing.assert_array_equal(seen[-1][2], np.load(path)["occ_alpha"])


def test_sleeping_objects_leave_a_view_only_episode_as_it_was(tmp_path):
    # A settled scene, the same views with every object simulated throughout: the maps are
    # the same (the arm never touches the objects and settles at the views alike). The
    # ground truth may differ by a face of voxels: awake, the resting objects drift by
    # hundredths of a millimetre, and this scene's faces lie on voxel centres.
    saved = []
    for enabled in (True, False):
        config = _config()
        config.sleep = dataclasses.replace(config.sleep, enabled=enabled)
        path = tmp_path / f"sleep_{enabled}.npz"
        _run(HANDCRAFTED, ScriptedViews([0, 18, 35]), 3, 0, config, save_belief=path)
        saved.append(np.load(path))
    asleep, awake = saved
    for key in ("occ_alpha", "occ_beta", "sem_alpha"):
        np.testing.assert_allclose(asleep[key], awake[key], atol=1e-4)
    assert np.count_nonzero(asleep["gt_occ"] != awake["gt_occ"]) <= 0.002 * awake["gt_occ"].size
    np.testing.assert_array_equal(asleep["gt_sem"], awake["gt_sem"])


def _views_reached(config, policy, budget, kinematic_views, until=20.0):
    """Runs the episode Diagram; the planner's final state and (view, arm state [q, v]) at
    each recorded step."""
    episode = build_episode_diagram(SCENE, policy, config, budget,
                                    kinematic_views=kinematic_views)
    simulator = Simulator(episode.diagram)
    context = simulator.get_mutable_context()
    station_context = episode.station.diagram.GetMyContextFromRoot(context)
    planner_context = episode.planner.GetMyContextFromRoot(context)
    arm = []

    def monitor(_):
        state = episode.planner.get_state(planner_context)
        if len(state.records) > len(arm):
            x = episode.station.diagram.GetOutputPort("ur5.state").Eval(station_context)
            arm.append((state.records[-1].view, np.array(x)))
        if state.phase == "done":
            return EventStatus.ReachedTermination(episode.planner, "done")
        return EventStatus.Succeeded()

    simulator.set_monitor(monitor)
    simulator.AdvanceTo(until)
    return episode, context, episode.planner.get_state(planner_context), arm


def test_arm_moves_to_each_view_in_the_simulated_diagram():
    config = _config()
    policy, _ = make_agent("random", config)
    policy.reset(1)
    episode, context, state, arm = _views_reached(config, policy, 2, kinematic_views=False)
    assert state.phase == "done" and state.stop == "budget" and len(arm) == 2
    q_views = episode.station.views.q
    for view, x in arm:
        assert np.max(np.abs(x[:6] - q_views[view])) < config.planner.settle_position_tolerance
        assert np.max(np.abs(x[6:])) < config.planner.settle_velocity_tolerance
    assert np.max(np.abs(arm[0][1][:6] - arm[1][1][:6])) > 0.1
    belief = episode.belief_system.get_belief(episode.belief_system.GetMyContextFromRoot(context))
    assert (belief.alpha + belief.beta > 2.0).any()  # both observations were integrated


def test_kinematic_view_moves_are_tracked_to_the_view():
    # 1 -> 15 is a 1.9 rad move via home; squeezed into 0.2 s the real arm cut the corner,
    # stuck in the shelf and never reached view 15.
    config = _config()
    episode, _, state, arm = _views_reached(config, ScriptedViews([16, 14, 1, 15]), 4,
                                            kinematic_views=True)
    assert state.stop == "budget" and [view for view, _ in arm] == [16, 14, 1, 15]
    q_views = episode.station.views.q
    for view, x in arm:
        assert np.max(np.abs(x[:6] - q_views[view])) < config.planner.settle_position_tolerance


def test_episode_stops_once_the_belief_is_complete_enough():
    config = _config()
    config.policy.stop = StopRule("voxels", 0.001)
    record = _run(SCENE, "random", 9, 0, config)
    # A naive voxel is confident after five agreeing views, so no earlier stop is possible.
    assert 5 <= record["final"]["steps"] < 9 and record["final"]["stop"] == "completion"
    assert record["steps"][3]["completion"] == 0.0 < record["steps"][-1]["completion"]


class PushThenLook(Scripted):
    """A scripted agent: the push ``candidate`` (planned at decision time), then view 9."""

    name = "push_then_look"
    uses_completion = False

    def __init__(self, planner: PushPlanner, candidate: PushCandidate):
        self.planner, self.candidate = planner, candidate
        self.predicted = Belief.prior(GRID)
        self.aborted = Belief.prior(GRID)
        self.aborted.beta[:] = 1000.0  # complete, unlike the prediction: tells them apart
        self.entry_from_start = False  # make the plan's entry begin at t = 0
        self.observed = []

    def reset(self, seed):
        self.observed = []

    def observe(self, executed):
        """Notes what the planner says each step executed: ("view", k) or ("push", the
        belief the push left)."""
        self.observed.append(("view", executed.view) if isinstance(executed, ViewAction)
                             else ("push", executed.predicted))

    def decide(self, belief, q, step, info, steps_left=None):
        if step > 0:
            return ViewAction(9)
        (planned,) = self.planner.plan_candidates([dataclasses.replace(self.candidate)], q)
        if self.entry_from_start:
            segments = {**planned.plan.segments, "entry": (0.0, planned.plan.segments["entry"][1])}
            planned.plan = dataclasses.replace(planned.plan, segments=segments)
        return PushAction(planned, self.predicted, fallback_view=9, aborted=self.aborted)


@pytest.fixture(scope="module")
def push_agent():
    candidate = PushCandidate.between([0.0, 0.05, 0.05], [0.0, 0.15, 0.05])
    return PushThenLook(PushPlanner(make_kinematic_model(), grid=GRID), candidate)


class PushBeforeStopping(PushThenLook):
    """Views only, and the planned push as the last push the first time it is asked; its
    prediction is complete, so the view after it completes the map again."""

    name = "push_before_stopping"

    def __init__(self, planner: PushPlanner, candidate: PushCandidate):
        super().__init__(planner, candidate)
        self.predicted.beta[:] = 1000.0

    def reset(self, seed):
        super().reset(seed)
        self.asked = []

    def decide(self, belief, q, step, info, steps_left=None):
        return ViewAction(18)

    def last_push(self, belief, q, step, info, steps_left=None):
        self.asked.append(step)
        return super().decide(belief, q, 0, info) if len(self.asked) == 1 else None


def test_push_before_stop_pushes_once_instead_of_stopping_on_completion(push_agent):
    """With ``push_before_stop`` the planner asks the policy for a last push when the
    completion stop comes (the naive map of 5 views passes 1 %), and stops once it gives
    none."""
    config = _config()
    config.policy = dataclasses.replace(config.policy, stop=StopRule("voxels", 0.01),
                                        push_rules=PushRules(push_before_stop=True))
    agent = PushBeforeStopping(push_agent.planner, push_agent.candidate)
    record = _run(SCENE, agent, 10, 0, config)
    assert [step["action"] for step in record["steps"]] == ["view"] * 5 + ["push", "view"]
    assert agent.asked == [5, 7] and record["final"]["stop"] == "completion"
    config.policy = dataclasses.replace(config.policy, push_rules=PushRules())
    record = _run(SCENE, agent, 10, 0, config)
    assert [step["action"] for step in record["steps"]] == ["view"] * 5 and agent.asked == []
    assert record["final"]["stop"] == "completion"


def test_push_moves_the_object_and_the_belief_becomes_the_prediction(push_agent, tmp_path):
    after = tmp_path / "after" / "scene.yaml"
    record = _run(SCENE, push_agent, 2, 0, _config(), save_scene_to=after)
    push, view = record["steps"]
    assert push["action"] == "push" and view == {**view, "action": "view", "view": 9}
    assert push["push"]["start"] == [0.0, 0.05, 0.05] and push["push"]["length"] == 0.1
    assert push_agent.observed == [("push", push_agent.predicted), ("view", 9)]
    (moved,) = push["push"]["objects_moved"]  # the can, pushed along +y
    assert moved["index"] == 0 and moved["class"] == "master_chef_can"
    assert 0.03 < moved["distance"] < 0.12
    assert push["completion"] == 0.0  # the (prior) prediction replaced the belief
    assert view["occ_iou"] > push["occ_iou"] == 0.0  # and the view updated it
    final = record["final"]
    assert (final["pushes"], final["failed_pushes"], final["objects_off_shelf"]) == (1, 0, [])
    # The scene as the push left it: the can moved by the recorded distance, the box stayed.
    saved = load_scene(after, check_geometry=False)
    assert [o.class_name for o in saved.objects] == [o.class_name for o in SCENE.objects]
    shift = [np.linalg.norm(np.subtract(a.xyz, b.xyz)) for a, b in zip(saved.objects,
                                                                      SCENE.objects)]
    assert shift[0] == pytest.approx(moved["distance"], abs=1e-3) and shift[1] < 0.002


def test_a_bad_output_path_fails_before_the_episode_runs(tmp_path, monkeypatch):
    def no_episode(*args, **kwargs):
        raise AssertionError("the episode started before its output paths were checked")

    monkeypatch.setattr("msdm_drake.eval.episode.build_episode_diagram", no_episode)
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    with pytest.raises(MsdmError, match="a_file is a file, not a folder, so the belief file"):
        _run(SCENE, "random", 1, 0, _config(), save_belief=blocker / "belief.npz")
    with pytest.raises(MsdmError, match="is a folder; expected a file path for the scene file"):
        _run(SCENE, "random", 1, 0, _config(), save_scene_to=tmp_path)


def test_a_predicted_belief_never_ends_the_episode_on_completion(push_agent):
    confident = Belief.prior(GRID)
    confident.beta[:] = 1000.0  # complete (everything confidently free) and wrong
    agent = PushThenLook(push_agent.planner, push_agent.candidate)
    agent.predicted = confident
    config = _config()
    config.policy.stop = StopRule("voxels", 0.5)
    record = _run(SCENE, agent, 3, 0, config)
    assert [s["action"] for s in record["steps"]] == ["push", "view"]
    assert record["steps"][0]["completion"] == 1.0  # complete, yet the view was taken
    assert record["final"]["stop"] == "completion"  # ... and counts once observed


def test_push_blocked_on_its_approach_is_aborted_and_the_fallback_view_taken(push_agent):
    config = _config(max_tracking_error=1e-4)  # any tracking lag counts as blocked
    record = _run(SCENE, push_agent, 1, 0, config)
    (step,) = record["steps"]
    assert step["action"] == "view" and step["view"] == 9
    assert step["failed_push"].startswith("push aborted")
    assert (record["final"]["pushes"], record["final"]["failed_pushes"]) == (0, 1)
    assert push_agent.observed == [("view", 9)]  # the planner says: the fallback view


def test_push_blocked_in_the_shelf_is_a_push_step_with_its_aborted_belief(push_agent):
    agent = PushThenLook(push_agent.planner, push_agent.candidate)
    agent.entry_from_start = True  # so the first tracking lag falls in the entry
    record = _run(SCENE, agent, 2, 0, _config(max_tracking_error=1e-4))
    push, view = record["steps"]
    assert push["action"] == "push" and push["failed_push"].startswith("push aborted")
    assert push["completion"] == 1.0  # the aborted belief, not the prediction (0.0)
    assert view["action"] == "view" and view["view"] == 9
    assert (record["final"]["pushes"], record["final"]["failed_pushes"]) == (0, 1)
    assert agent.observed == [("push", agent.aborted), ("view", 9)]  # objects may have moved


def test_meshcat_shows_the_station_the_belief_and_the_status_line():
    meshcat = localhost_meshcat()
    config = _config()
    config.simulator.target_realtime_rate = 0.0
    record = _run(SCENE, "random", 1, 0, config, meshcat=meshcat)
    assert record["final"]["steps"] == 1
    assert meshcat.HasPath("/drake/illustration") and meshcat.HasPath("/belief")
    status = [b for b in meshcat.GetButtonNames() if b.startswith("done")]
    assert status == ["done after 1 step (budget)"]


def test_completion_agent_integrates_with_v_o(tmp_path):
    path = tmp_path / "completion.pt"
    CompletionModel.create(GRID, base_channels=4, levels=2).save(path, {"note": "untrained"})
    config = _config()
    config.completion_weights = str(path)
    record = _run(SCENE, "rmc", 1, 0, config)
    assert record["agent"] == "rmc" and record["final"]["steps"] == 1


# Configuration and command line.


#: The push settings of the authors' method that ``default`` takes and ``authors`` pins back.
AUTHORS_PUSH_SETTINGS = {
    "policy.k_pushes", "policy.push_ig.screen_stride", "policy.push_ig.views",
    "policy.push_reset.rule", "policy.push_rules.first_push_step",
    "policy.push_rules.views_before_push", "policy.push_sampler.start_points",
    "policy.push_sampler.target_radius"}


def test_the_default_scenario_is_the_authors_world_and_push_method_on_the_code_defaults():
    """``default`` changes the station, the weights and the push method of
    ``EpisodeConfig()`` (the tall compartment's code defaults); ``authors`` is ``default``
    with the code defaults' push method, the one its results were made with."""
    default = load_episode_config(SCENARIO_FILE, "default")
    authors = load_episode_config(None, "authors")
    assert set(scenario_differences(scenario_to_dict(authors),
                                    scenario_to_dict(default))) == AUTHORS_PUSH_SETTINGS
    assert (default.station.clear_height, default.station.views.layout) == (0.31, "arrays")
    assert default.station.camera.focal.y == 58.0
    assert default.completion_weights == "models/authors/completion.pt"
    assert default.push_weights == "models/authors/push.pt"
    policy = default.policy
    assert (policy.k_pushes, policy.push_reset.rule, policy.push_sampler.start_points,
            policy.push_rules.first_push_step, policy.push_rules.max_moved_objects) == (
        80, "blend", "front_faces", 3, 1)
    code = EpisodeConfig()
    for name in ("station", "completion_weights", "push_weights"):
        setattr(authors, name, getattr(code, name))
    assert scenario_to_dict(authors) == scenario_to_dict(code)


def test_an_unknown_scenario_name_lists_the_names(capsys):
    assert main(["run", "--scene", "x.yaml", "--agent", "random", "--budget", "1", "--seed",
                 "0", "--scenario-name", "fast"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no scenario named 'fast'" in err
    assert "default, authors, tall_compartment, cautious_pushes, paper_pushes" in err


def _scene_file(tmp_path):
    path = tmp_path / "scene.yaml"
    save_scene(SCENE, path)
    config = tmp_path / "episode.yaml"
    config.write_text(f"default:\n  voxel_size: {GRID.voxel_size}\n"
                      f"  completion_weights: {tmp_path}/none.pt\n")
    return path, config


def test_msdm_run_checks_the_scene_geometry_unless_told_not_to(tmp_path, capsys):
    _, config = _scene_file(tmp_path)
    # The can 5 mm into the back wall, as a push can leave it (contact is compliant).
    radius = 0.051  # the master chef can is a cylinder 102 mm across
    scene = tmp_path / "pushed.yaml"
    save_scene(Scene((SceneObject("master_chef_can", (0.0, 0.4 - radius + 0.005, 0.0)),)),
               scene)
    args = ["run", "--scene", str(scene), "--agent", "random", "--budget", "1", "--seed", "0",
            "--json", "--kinematic-views", "--scenario-file", str(config)]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "outside the shelf" in err and "--skip-geometry-check" in err
    assert main([*args, "--skip-geometry-check"]) == 0
    assert json.loads(capsys.readouterr().out)["final"]["steps"] == 1


def test_msdm_run_prints_the_record_and_saves_the_belief(tmp_path, capsys):
    scene, config = _scene_file(tmp_path)
    out = tmp_path / "belief.npz"
    assert main(["run", "--scene", str(scene), "--agent", "random", "--budget", "1", "--seed",
                 "0", "--json", "--kinematic-views", "--scenario-file", str(config),
                 "--save-belief", str(out), "--save-scene", str(tmp_path / "left.yaml")]) == 0
    record = json.loads(capsys.readouterr().out)
    assert record["scene"] == "can_and_box" and record["final"]["steps"] == 1
    with np.load(out) as saved:
        assert set(saved.files) == {"occ_alpha", "occ_beta", "sem_alpha", "gt_occ", "gt_sem"}
        assert saved["occ_alpha"].shape == GRID.shape and saved["gt_sem"].shape == GRID.shape[:2]
    left = load_scene(tmp_path / "left.yaml")  # a view moves nothing: the scene as it was
    assert [o.class_name for o in left.objects] == [o.class_name for o in SCENE.objects]
    np.testing.assert_allclose([o.xyz for o in left.objects], [o.xyz for o in SCENE.objects],
                               atol=1e-3)


def test_demo_takes_another_agent_and_scene_and_exits(tmp_path, capsys):
    scene, config = _scene_file(tmp_path)
    config.write_text(config.read_text()
                      + "  policy: {stop: {measure: voxels, threshold: 0.000001}}\n")
    assert main(["demo", "--agent", "random", "--scene", str(scene), "--scenario-file",
                 str(config), "--scenario-name", "default"]) == 0
    out = capsys.readouterr().out
    assert "can_and_box: agent random, budget 10, seed 0" in out and "stop: completion" in out
    # Without --scenario-name the demo asks the file for its own scenario, the tall one.
    assert main(["demo", "--agent", "random", "--scene", str(scene), "--scenario-file",
                 str(config)]) == 2
    assert "no scenario named 'tall_compartment'" in capsys.readouterr().err


def test_missing_weights_are_named_with_a_hint(tmp_path, capsys):
    scene, config = _scene_file(tmp_path)
    assert main(["run", "--scene", str(scene), "--agent", "msm", "--budget", "1", "--seed", "0",
                 "--scenario-file", str(config)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "none.pt does not exist" in err
    assert "msdm train completion" in err


def test_msdm_run_with_a_bad_scene_file_exits_2_with_one_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: msdm-scene/1\nobjects:\n  - class: teapot\n    xyz: [0, 0.1, 0]\n")
    result = subprocess.run([sys.executable, "-m", "msdm_drake.cli", "run", "--scene", str(bad),
                             "--agent", "random", "--budget", "2", "--seed", "0"],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2 and result.stdout == ""
    (line,) = result.stderr.strip().splitlines()
    assert "teapot" in line and str(bad) in line


class LookAt(Scripted):
    """A scripted agent that always asks for one view."""

    name = "look_at"
    uses_completion = False

    def __init__(self, view: int):
        self.view = view

    def reset(self, seed):
        pass

    def observe(self, executed):
        pass

    def decide(self, belief, q, step, info, steps_left=None):
        return ViewAction(self.view)


def test_a_view_without_motion_ends_the_episode_with_an_error():
    record = _run(SCENE, LookAt(999), 2, 0, _config())
    final = record["final"]
    assert record["steps"] == [] and final["steps"] == 0
    assert final["error"] == final["stop"] and "no motion to view 999" in final["error"]


def test_unknown_agent_is_refused():
    with pytest.raises(MsdmError, match="unknown agent"):
        _run(SCENE, "oracle", 1, 0, _config())


def test_the_shipped_scenarios_change_only_what_their_names_say():
    tall = load_episode_config(None, "tall_compartment")
    assert (EpisodeConfig().policy.stop.measure, tall.policy.stop.measure) == ("columns",
                                                                                "voxels")
    tall.policy.stop.measure = "columns"
    assert scenario_to_dict(tall) == scenario_to_dict(EpisodeConfig())
    tall = load_episode_config(None, "tall_compartment")
    paper = load_episode_config(None, "paper_pushes")
    assert tall.policy.push_rules.max_moved_objects == 1
    assert paper.policy.push_rules.max_moved_objects == 0
    paper.policy.push_rules.max_moved_objects = 1
    assert scenario_to_dict(paper) == scenario_to_dict(tall)
    cautious = load_episode_config(None, "cautious_pushes").policy
    assert cautious.push_rules == PushRules(views_before_push=2, max_pushes=1,
                                            moved_object_margin=0.01, push_before_stop=True)
    assert dataclasses.replace(cautious, gamma=1.1, push_rules=PushRules()) == tall.policy
    k20 = load_episode_config(None, "cautious_pushes_k20").policy
    assert dataclasses.replace(k20, k_pushes=10) == cautious
    pushed = load_episode_config(None, "v_o_pushed")
    assert pushed.completion_weights == "models/completion_pushed.pt"
    pushed.completion_weights = tall.completion_weights
    assert scenario_to_dict(pushed) == scenario_to_dict(load_episode_config(None,
                                                                                "paper_pushes"))


def test_a_cloned_context_goes_on_with_identical_decisions():
    """Everything a decision depends on lives in the Context: a clone taken mid-episode and
    the original, simulated on one after the other with the one shared policy object, take
    the same views (the random agent draws them from its generator, whose state is there)."""
    config = _config()
    policy, _ = make_agent("random", config)
    policy.reset(7)
    episode = build_episode_diagram(SCENE, policy, config, 6, kinematic_views=True)

    def views_after(context, steps: int) -> list[int]:
        planner_context = episode.planner.GetMyContextFromRoot(context)

        def monitor(_):
            state = episode.planner.get_state(planner_context)
            if state.phase == "done" or len(state.records) >= steps:
                return EventStatus.ReachedTermination(episode.planner, "enough steps")
            return EventStatus.Succeeded()

        simulator = Simulator(episode.diagram, context)
        simulator.set_monitor(monitor)
        simulator.AdvanceTo(120.0)
        return [r.view for r in episode.planner.get_state(planner_context).records]

    context = episode.diagram.CreateDefaultContext()
    assert len(views_after(context, 2)) == 2
    clone = context.Clone()
    original = views_after(context, 6)
    cloned = views_after(clone, 6)
    assert len(original) == 6 and cloned == original
    assert len(set(original)) == 6  # no view taken twice: the view memory went on too


def test_set_policy_seed_starts_a_context_at_that_seed():
    """PlannerSystem.SetPolicySeed: the context's policy memory is that of a fresh episode of
    the seed, whatever the policy remembered when the Diagram was built."""
    config = _config()
    policy, _ = make_agent("random", config)
    policy.reset(3)
    episode = build_episode_diagram(SCENE, policy, config, 2, kinematic_views=True)
    context = episode.diagram.CreateDefaultContext()
    planner_context = episode.planner.GetMyMutableContextFromRoot(context)
    episode.planner.SetPolicySeed(planner_context, 7)
    memory = episode.planner.get_state(planner_context).memory
    policy.reset(7)
    assert memory == policy.memory() and memory.seed == 7
