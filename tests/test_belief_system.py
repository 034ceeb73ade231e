"""BeliefSystem and BeliefVisualizer in diagrams: fixed analytic images and a real RgbdSensor."""

import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.geometry import Meshcat, MeshcatParams, RenderLabel
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.sensors import CameraInfo, ImageDepth32F, ImageLabel16I
from repo_scripts import load_script
from synthetic_depth import observation

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.metrics import evaluate_belief
from msdm_drake.mapping.naive_update import NaiveWeights, integrate
from msdm_drake.planning.actions import PushAction, ViewAction
from msdm_drake.planning.push_sampler import PushCandidate
from msdm_drake.systems.belief_system import ActionMessage, BeliefSystem
from msdm_drake.systems.belief_visualizer import CLASS_COLORS, BeliefVisualizer

GRID = VoxelGrid(0.01)
WALL = ([-0.3, 0.2, 0.0], [0.3, 0.35, 0.4], 3)


def _images(obs):
    H, W = obs.depth.shape
    depth, label = ImageDepth32F(W, H), ImageLabel16I(W, H)
    depth.mutable_data[:, :, 0] = obs.depth
    label.mutable_data[:, :, 0] = obs.label
    return depth, label


def _fixed(system, obs, label=None):
    context = system.CreateDefaultContext()
    depth, label_image = _images(obs)
    if label is not None:
        label_image.mutable_data[:, :, 0] = label
    system.GetInputPort("depth_image").FixValue(context, depth)
    system.GetInputPort("label_image").FixValue(context, label_image)
    system.GetInputPort("X_WC").FixValue(context, obs.X_WC)
    return context


def test_forced_update_matches_the_naive_integration():
    obs = observation([0.0, -0.3, 0.2], [0.0, 0.5, 0.2], [WALL])
    system = BeliefSystem(GRID, obs.X_WS, obs.K, NaiveWeights())
    context = _fixed(system, obs)
    assert system.GetOutputPort("belief").Eval(context).completion() == 0.0
    system.ExecuteForcedEvents(context)
    got = system.GetOutputPort("belief").Eval(context)
    want = integrate(Belief.prior(GRID), obs, GRID, NaiveWeights())
    for field in ("alpha", "beta", "sem"):
        np.testing.assert_array_equal(getattr(got, field), getattr(want, field))
    system.ExecuteForcedEvents(context)  # a second forced event integrates again
    np.testing.assert_array_equal(system.get_belief(context).alpha, 1 + 2 * (want.alpha - 1))


def test_reserved_labels_read_as_background_and_sizes_are_checked():
    obs = observation([0.0, -0.3, 0.2], [0.0, 0.5, 0.2], [WALL], width=64, height=48)
    info = CameraInfo(64, 48, obs.K[0, 0], obs.K[1, 1], obs.K[0, 2], obs.K[1, 2])
    system = BeliefSystem(GRID, obs.X_WS, info)
    for reserved in (RenderLabel.kEmpty, RenderLabel.kDontCare, RenderLabel.kUnspecified):
        context = _fixed(system, obs, label=np.full(obs.label.shape, int(reserved)))
        system.ExecuteForcedEvents(context)
        b = system.get_belief(context)
        assert b.alpha.max() == 1.0 and b.beta.max() > 1.0  # free space only, no hits
    small = observation([0.0, -0.3, 0.2], [0.0, 0.5, 0.2], [WALL], width=32, height=24)
    with pytest.raises(MsdmError, match="32x24"):
        system.ExecuteForcedEvents(_fixed(system, small))


def test_observe_port_integrates_once_per_request():
    obs = observation([0.0, -0.3, 0.2], [0.0, 0.5, 0.2], [WALL], width=64, height=48)
    system = BeliefSystem(GRID, obs.X_WS, obs.K, observe_period=0.1)
    context = _fixed(system, obs)
    observe = system.GetInputPort("observe")
    observe.FixValue(context, [0.0])
    simulator = Simulator(system, context)
    simulator.AdvanceTo(0.35)
    assert system.get_belief(context).completion() == 0.0
    observe.FixValue(context, [1.0])
    simulator.AdvanceTo(0.75)
    once = integrate(Belief.prior(GRID), system.observation(context), GRID, NaiveWeights())
    np.testing.assert_array_equal(system.get_belief(context).alpha, once.alpha)
    observe.FixValue(context, [2.0])
    simulator.AdvanceTo(0.95)
    np.testing.assert_array_equal(system.get_belief(context).alpha, 1 + 2 * (once.alpha - 1))


def test_action_port_integrates_views_and_takes_push_predictions():
    obs = observation([0.0, -0.3, 0.2], [0.0, 0.5, 0.2], [WALL], width=64, height=48)
    system = BeliefSystem(GRID, obs.X_WS, obs.K, action_period=0.1)
    context = _fixed(system, obs)
    action, count = system.GetInputPort("action"), system.GetOutputPort("action_count")
    action.FixValue(context, AbstractValue.Make(ActionMessage()))
    simulator = Simulator(system, context)
    simulator.AdvanceTo(0.25)
    assert system.get_belief(context).completion() == 0.0 and count.Eval(context)[0] == 0
    action.FixValue(context, AbstractValue.Make(ActionMessage(1, ViewAction(3))))
    simulator.AdvanceTo(0.65)  # several checks, one integration per count
    once = integrate(Belief.prior(GRID), system.observation(context), GRID, NaiveWeights())
    np.testing.assert_array_equal(system.get_belief(context).alpha, once.alpha)
    assert count.Eval(context)[0] == 1
    predicted = Belief.prior(GRID)
    predicted.alpha[:, :, :3] = 7.0
    push = PushAction(PushCandidate.between([0.0, 0.05, 0.05], [0.0, 0.15, 0.05]), predicted, 3)
    action.FixValue(context, AbstractValue.Make(ActionMessage(2, push)))
    simulator.AdvanceTo(0.85)
    np.testing.assert_array_equal(system.get_belief(context).alpha, predicted.alpha)
    assert system.get_belief(context) is not predicted and count.Eval(context)[0] == 2
    action.FixValue(context, AbstractValue.Make(ActionMessage(3, "look left")))
    with pytest.raises(MsdmError, match="expected a ViewAction or a PushAction"):
        simulator.AdvanceTo(1.05)


class _ShiftUpdater:
    """A stand-in for a learned model: records the evidence and returns a chosen belief."""

    def __init__(self, result):
        self.result, self.calls = result, []

    def update(self, belief, evidence):
        self.calls.append(evidence)
        return self.result(belief)


def test_custom_updater_is_used_and_its_output_validated():
    obs = observation([0.0, -0.3, 0.2], [0.0, 0.5, 0.2], [WALL], width=64, height=48)
    good = _ShiftUpdater(lambda b: Belief(b.alpha + 1, b.beta, b.sem, b.voxel_size))
    system = BeliefSystem(GRID, obs.X_WS, obs.K, updater=good)
    context = _fixed(system, obs)
    system.ExecuteForcedEvents(context)
    assert len(good.calls) == 1 and good.calls[0].hits.shape == GRID.shape
    np.testing.assert_array_equal(system.get_belief(context).alpha, 2.0)
    bad = _ShiftUpdater(lambda b: Belief(b.alpha * np.nan, b.beta, b.sem, b.voxel_size))
    system = BeliefSystem(GRID, obs.X_WS, obs.K, updater=bad)
    with pytest.raises(MsdmError, match="non-finite"):
        system.ExecuteForcedEvents(_fixed(system, obs))


def test_set_belief_validates_and_copies():
    obs = observation([0.0, -0.3, 0.2], [0.0, 0.5, 0.2], [WALL], width=32, height=24)
    system = BeliefSystem(GRID, obs.X_WS, obs.K)
    context = system.CreateDefaultContext()
    b = Belief.prior(GRID)
    b.alpha[0, 0, 0] = 9.0
    system.set_belief(context, b)
    b.alpha[0, 0, 0] = 1.0
    assert system.get_belief(context).alpha[0, 0, 0] == 9.0
    with pytest.raises(MsdmError, match="voxel size"):
        system.set_belief(context, Belief.prior(VoxelGrid(0.005)))


@pytest.fixture(scope="module")
def meshcat():
    return Meshcat(MeshcatParams(host="localhost"))


def test_visualizer_draws_one_cloud_per_opacity_level(meshcat):
    obs = observation([0.0, -0.3, 0.2], [0.0, 0.5, 0.2], [WALL], width=64, height=48)
    builder = DiagramBuilder()
    system = builder.AddSystem(BeliefSystem(GRID, obs.X_WS, obs.K))
    viz = builder.AddSystem(BeliefVisualizer(meshcat, obs.X_WS, prefix="/test_belief", levels=3))
    builder.Connect(system.GetOutputPort("belief"), viz.get_input_port())
    for name in ("depth_image", "label_image", "X_WC"):
        builder.ExportInput(system.GetInputPort(name), name)
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    depth, label = _images(obs)
    diagram.GetInputPort("depth_image").FixValue(context, depth)
    diagram.GetInputPort("label_image").FixValue(context, label)
    diagram.GetInputPort("X_WC").FixValue(context, obs.X_WC)
    diagram.ExecuteForcedEvents(context)  # integrate, then publish
    assert not viz.semantic_mode()
    assert meshcat.HasPath("/test_belief/level1")  # one hit: p = 5/6, certainty 2/3
    assert not meshcat.HasPath("/test_belief/level2")
    b = Belief.prior(GRID)
    b.alpha[:5, :5, :5] = 1e3
    viz.draw(b, semantic=True)
    assert meshcat.HasPath("/test_belief/level2") and not meshcat.HasPath("/test_belief/level1")
    assert CLASS_COLORS.shape == (15, 3)


def _load_example():
    return load_script("diagrams/own_camera_example.py")


def test_own_camera_example_wires_a_plain_rgbd_sensor(capsys):
    example = _load_example()
    result = example.main([])
    assert "completion:" in capsys.readouterr().out
    assert result["classes_seen"] == [2, 5]
    # compare with the boxes' ground truth
    diagram, system = example.build()
    context = diagram.CreateDefaultContext()
    diagram.ExecuteForcedEvents(context)
    belief = system.get_belief(system.GetMyContextFromRoot(context))
    c = GRID.centres()
    gt_occ = np.zeros(GRID.shape, bool)
    gt_sem = np.zeros(GRID.shape[:2], np.uint8)
    for centre, size, cls, _ in example.BOXES:
        inside = np.all(np.abs(c - centre) < np.asarray(size) / 2, axis=-1)
        gt_occ |= inside
        gt_sem[inside.any(-1)] = cls
    p = belief.p_occupied()
    assert np.count_nonzero((p > 0.5) & gt_occ) > 0.9 * np.count_nonzero(p > 0.5)
    assert np.count_nonzero((p < 0.5) & gt_occ) < 0.01 * gt_occ.sum()  # hardly any carving
    assert np.all(p[:, :, 0][gt_sem == 0] <= 0.5)  # the board (kDontCare) gives no hits
    metrics = evaluate_belief(belief, gt_occ, gt_sem)
    # One naive observation takes seen voxels to Beta(5, 1) / Beta(1, 5), belief mass 4 / 6,
    # short of the 0.9 that completion counts (five agreeing observations reach it).
    assert metrics["sem_miou"] > 0.5 and metrics["completion"] == 0.0
