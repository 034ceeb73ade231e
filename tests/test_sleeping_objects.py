"""Resting objects sleep while the arm moves between views, and wake when it comes near."""

import numpy as np
import pytest
from pydrake.multibody.math import SpatialVelocity
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from msdm_drake.errors import MsdmError
from msdm_drake.scene.scene_file import Scene, SceneObject
from msdm_drake.scene.sleeping_objects import SleepConfig, SleepingObjects
from msdm_drake.scene.station import ShelfStation
from msdm_drake.scene.views import load_views, make_kinematic_model
from msdm_drake.systems.arm_motion import ArmMotionPlanner

SCENE = Scene((SceneObject("master_chef_can", (0.0, 0.14, 0.0)),
               SceneObject("cracker_box", (-0.2, 0.2, 0.0), (0, 0, 10))), "can_and_box")


def _simulate(trajectory, config: SleepConfig, scene: Scene = SCENE, falling: int | None = None):
    """The station with ``scene``, its arm tracking ``trajectory``, simulated to its end plus
    0.2 s with sleeping objects (object ``falling`` starts at 0.3 m/s downwards); the
    sleepers (released), who slept at the start and at the end, and the object positions
    (m, W) before and after."""
    station = ShelfStation(scene)
    builder = DiagramBuilder()
    builder.AddSystem(station.diagram)
    source = builder.AddSystem(TrajectorySource(trajectory, 1, True))
    builder.Connect(source.get_output_port(), station.diagram.GetInputPort("ur5.desired_state"))
    simulator = Simulator(builder.Build())
    context = simulator.get_mutable_context()
    plant = station.plant
    plant_context = plant.GetMyMutableContextFromRoot(context)
    plant_context.SetStateAndParametersFrom(station.plant_context)
    plant.SetPositions(plant_context, station.handles.model_instance,
                       trajectory.value(trajectory.start_time()).ravel())
    if falling is not None:
        plant.SetFreeBodySpatialVelocity(plant_context, plant.get_body(
            station.object_bodies[falling]), SpatialVelocity(np.zeros(3), [0.0, 0.0, -0.3]))

    def positions():
        return np.array([plant.EvalBodyPoseInWorld(plant_context, plant.get_body(b))
                         .translation() for b in station.object_bodies])

    before = positions()
    simulator.Initialize()
    sleepers = SleepingObjects(station, context, config)
    sleepers.fall_asleep()
    asleep_at_start = set(sleepers.asleep)
    while context.get_time() < trajectory.end_time() + 0.2 - 1e-9:
        simulator.AdvanceTo(context.get_time() + config.check_interval)
        sleepers.check()
    asleep_at_end = set(sleepers.asleep)
    sleepers.release()
    return sleepers, (asleep_at_start, asleep_at_end), before, positions()


@pytest.fixture(scope="module")
def views():
    return load_views(model=make_kinematic_model())


def test_resting_objects_sleep_through_a_view_move_exactly_where_they_rest(views):
    motion = ArmMotionPlanner(make_kinematic_model())
    trajectory = motion.plan(views.q[0], views.q[18]).trajectory
    sleepers, (start, end), before, after = _simulate(trajectory, SleepConfig())
    assert start == end == {0, 1}
    assert sleepers.simulated() == ()
    np.testing.assert_array_equal(after, before)  # Weightless, at rest, touching nothing.
    assert not sleepers.asleep  # Released.

    awake, (start, end), before, after = _simulate(trajectory, SleepConfig(enabled=False))
    assert start == end == set() and awake.simulated() == (0, 1)
    assert np.max(np.abs(after - before)) < 1e-3  # They rest, simulated: sub-millimetre drift.


def test_a_sleeper_wakes_when_a_moving_object_comes_near_and_sleeps_again(views):
    # A pudding box dropped 3 cm beside the sleeping can (1 cm gap): the can wakes as the box
    # lands within wake_distance of it, and both fall asleep once they rest again.
    q = views.q[0]
    hold = PiecewisePolynomial.FirstOrderHold([0.0, 1.0], np.column_stack([q, q]))
    scene = Scene((SCENE.objects[0], SceneObject("pudding_box", (0.0785, 0.14, 0.03))))
    sleepers, (start, end), before, after = _simulate(hold, SleepConfig(), scene, falling=1)
    assert start == {0} and end == {0, 1}
    assert sleepers.simulated() == (0, 1)  # The can was woken.
    assert after[1][2] < before[1][2] - 0.02  # The box fell onto the board.


def test_an_object_placed_in_the_air_is_not_put_to_sleep_but_falls(views):
    q = views.q[0]
    hold = PiecewisePolynomial.FirstOrderHold([0.0, 1.0], np.column_stack([q, q]))
    scene = Scene((SCENE.objects[0], SceneObject("pudding_box", (0.2, 0.14, 0.05))))
    sleepers, (start, end), before, after = _simulate(hold, SleepConfig(), scene)
    assert start == {0} and end == {0, 1}  # It sleeps once it rests on the board.
    assert after[1][2] == pytest.approx(before[1][2] - 0.05, abs=2e-3)


def test_bad_sleep_settings_are_refused():
    for name in ("check_interval", "wake_distance", "rest_checks"):
        config = SleepConfig(**{name: 0})
        with pytest.raises(MsdmError, match=f"sleep config: {name} must be > 0"):
            config.validate()
