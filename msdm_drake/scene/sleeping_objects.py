"""Resting objects put to sleep while nothing comes near them, the hot path of every
simulation of the shelf (push execution, episodes).

Contact between the compliant hydroelastic objects and the board dominates the cost of
simulating the station (measured here at a 2 ms plant step: ~0.08 s per simulated second for
the arm alone, 1.2 to 1.5 s with the five objects of a handcrafted scene at rest, cylinders
dearest; about half at the 4 ms default). Most objects
are far from the arm most of the time, so :meth:`SleepingObjects.fall_asleep` puts every
resting object to sleep (one at rest now that stays at rest over 10 ms simulated in a
scratch context: an object placed in the air has zero velocity too): it is set to zero
velocity, made weightless (an
``applied_spatial_force`` on the plant cancels its weight at its centre of mass, so it floats
exactly where it rests) and transient collision filters in the context exclude its pairs with
the shelf and with the other sleepers. A sleeper still collides with the robot and with awake
objects, and :meth:`SleepingObjects.check` (called every ``check_interval`` of simulated
time) wakes it (filters removed, weight back) as soon as the robot, or an awake object moving
faster than ``wake_speed``, comes within ``wake_distance`` (signed-distance query; at the
default 2 cm and 20 ms a body must move faster than 1 m/s to reach a sleeper unnoticed). An
awake object that rests (``rest_speed``, ``rest_angular_speed``) for ``rest_checks`` checks in
a row, farther than ``wake_distance`` from the robot and from moving objects, falls asleep
again (several checks, so that an object toppling over is not frozen at the top of its arc).
:meth:`SleepingObjects.release` removes the filters and forces. (Locking the sleepers'
joints, ``Joint.Lock``, instead crashed Drake 1.51's SAP solver with a segmentation fault as
soon as a locked body touched anything.)
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

from dataclasses import dataclass

import numpy as np
from pydrake.geometry import CollisionFilterDeclaration, GeometrySet
from pydrake.multibody.math import SpatialForce, SpatialVelocity
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.multibody.tree import BodyIndex
from pydrake.systems.analysis import Simulator

from msdm_drake.errors import MsdmError
from msdm_drake.scene.station import ShelfStation

#: Simulated time, seconds, over which an object must stay at rest to be put to sleep at the
#: start (:meth:`SleepingObjects.fall_asleep`): an unsupported object is 0.1 m/s fast by then.
PROBE_TIME = 0.01


@dataclass
class SleepConfig:
    """When resting objects sleep and wake (load with ``yaml_load_typed``).

    Attributes:
        enabled: let resting objects sleep (False: every object is simulated throughout).
        check_interval: simulated time between checks, seconds.
        rest_speed: an object rests when its origin is slower than this, m/s ...
        rest_angular_speed: ... and it turns slower than this, rad/s.
        wake_distance: a sleeping object wakes when the robot or a moving object comes
            this near, metres.
        wake_speed: an awake object counts as moving above this speed, m/s.
        rest_checks: an awake object falls asleep again after resting for this many checks
            in a row away from the robot and from moving objects.
    """

    enabled: bool = True
    check_interval: float = 0.02
    rest_speed: float = 0.005
    rest_angular_speed: float = 0.05
    wake_distance: float = 0.02
    wake_speed: float = 0.01
    rest_checks: int = 5

    def validate(self) -> None:
        """Raise :class:`MsdmError` unless every value is positive."""
        for name in ("check_interval", "rest_speed", "rest_angular_speed", "wake_distance",
                     "wake_speed", "rest_checks"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value > 0):
                raise MsdmError(f"sleep config: {name} must be > 0, got {value}")

    def at_rest(self, V: SpatialVelocity) -> bool:
        """Whether a body of spatial velocity ``V`` rests (``rest_speed``,
        ``rest_angular_speed``)."""
        return bool(np.linalg.norm(V.translational()) <= self.rest_speed
                    and np.linalg.norm(V.rotational()) <= self.rest_angular_speed)


class SleepingObjects:
    """Resting objects asleep: weightless and at rest, without contact with the shelf or
    with other sleepers (module docstring).

    Owns the transient collision filters in ``context`` (a root context holding the
    station's plant and scene graph) and the plant's ``applied_spatial_force`` input, which
    must be unconnected; :meth:`release` undoes all of them.
    """

    def __init__(self, station: ShelfStation, context, config: SleepConfig):
        plant, scene_graph = station.plant, station.scene_graph
        self.station, self.plant, self.config, self.context = station, plant, config, context
        self.plant_context = plant.GetMyMutableContextFromRoot(context)
        self.scene_graph, self.sg_context = scene_graph, scene_graph.GetMyMutableContextFromRoot(
            context)
        self.bodies = [plant.get_body(b) for b in station.object_bodies]
        self.owner = {}  # geometry id -> object index, or -1 for the robot
        for k, body in enumerate(self.bodies):
            for g in plant.GetCollisionGeometriesForBody(body):
                self.owner[g] = k
        robot = set(plant.GetBodyIndices(station.handles.model_instance))
        static = []
        for i in range(plant.num_bodies()):
            body = plant.get_body(BodyIndex(i))
            for g in plant.GetCollisionGeometriesForBody(body):
                if body.index() in robot:
                    self.owner[g] = -1
                elif g not in self.owner:
                    static.append(g)
        self.geometries = [plant.GetCollisionGeometriesForBody(b) for b in self.bodies]
        self.static = GeometrySet(static)
        g_W = plant.gravity_field().gravity_vector()
        self.lift = []  # The force that cancels each object's weight, at its centre of mass.
        for body in self.bodies:
            force = ExternallyAppliedSpatialForce()
            force.body_index = body.index()
            force.p_BoBq_B = body.CalcCenterOfMassInBodyFrame(self.plant_context)
            force.F_Bq_W = SpatialForce(np.zeros(3), -body.get_mass(self.plant_context) * g_W)
            self.lift.append(force)
        self.filters: dict[int, list] = {}
        self.asleep: set[int] = set()
        self.slept: set[int] = set()  # Asleep at the start.
        self.woken: set[int] = set()
        self.rest_count: dict[int, int] = {}  # Checks in a row at rest, of awake objects.
        self._forces()

    def _forces(self) -> None:
        self.plant.get_applied_spatial_force_input_port().FixValue(
            self.plant_context, [self.lift[k] for k in sorted(self.asleep)])

    def _at_rest(self, k: int) -> bool:
        return self.config.at_rest(
            self.plant.EvalBodySpatialVelocityInWorld(self.plant_context, self.bodies[k]))

    def _sleep(self, k: int) -> None:
        manager = self.scene_graph.collision_filter_manager(self.sg_context)
        self.plant.SetFreeBodySpatialVelocity(self.plant_context, self.bodies[k],
                                              SpatialVelocity.Zero())
        mine = GeometrySet(self.geometries[k])
        ids = [manager.ApplyTransient(CollisionFilterDeclaration().ExcludeBetween(
            mine, self.static))]
        for j in self.asleep:
            ids.append(manager.ApplyTransient(CollisionFilterDeclaration().ExcludeBetween(
                mine, GeometrySet(self.geometries[j]))))
            self.filters[j].append(ids[-1])
        self.filters[k] = ids
        self.asleep.add(k)

    def _in_equilibrium(self) -> set[int]:
        """The objects that stay at rest over :data:`PROBE_TIME` of simulation from the
        current state (the arm held where it is), simulated in a scratch context of the
        station's diagram: zero velocity alone also holds for an object placed in the air."""
        station = self.station
        probe = station.diagram.CreateDefaultContext()
        probe.SetTimeStateAndParametersFrom(station.diagram.GetMyContextFromRoot(self.context))
        q = self.plant.GetPositions(self.plant_context, station.handles.model_instance)
        station.diagram.GetInputPort("ur5.desired_state").FixValue(
            probe, np.concatenate([q, np.zeros(len(q))]))
        simulator = Simulator(station.diagram, probe)
        simulator.AdvanceTo(probe.get_time() + PROBE_TIME)
        plant_probe = station.diagram.GetSubsystemContext(self.plant, probe)
        return {k for k, body in enumerate(self.bodies) if self.config.at_rest(
            self.plant.EvalBodySpatialVelocityInWorld(plant_probe, body))}

    def fall_asleep(self) -> None:
        """Puts every object to sleep, at zero velocity, that rests now and stays at rest
        when simulated a little (:meth:`_in_equilibrium`); the others stay awake until
        :meth:`check` finds them resting."""
        if not self.config.enabled:
            return
        resting = {k for k in range(len(self.bodies)) if self._at_rest(k)}
        still = self._in_equilibrium() if resting else set()
        for k in sorted(resting & still):
            self._sleep(k)
        self.slept = set(self.asleep)
        self._forces()

    def _wake(self, k: int) -> None:
        manager = self.scene_graph.collision_filter_manager(self.sg_context)
        for filter_id in self.filters.pop(k):
            if manager.IsActive(filter_id):
                manager.RemoveDeclaration(filter_id)
        self.asleep.discard(k)

    def simulated(self) -> tuple[int, ...]:
        """Objects awake at some time: never asleep or woken by :meth:`check`."""
        return tuple(k for k in range(len(self.bodies)) if k not in self.slept or k in self.woken)

    def check(self) -> None:
        """Wakes sleepers within ``wake_distance`` of the robot or of a moving object; puts
        awake objects to sleep again that rested for ``rest_checks`` checks in a row away
        from both."""
        if not self.config.enabled:
            return
        moving, resting = set(), []
        for k in range(len(self.bodies)):
            if k in self.asleep:
                continue
            V = self.plant.EvalBodySpatialVelocityInWorld(self.plant_context, self.bodies[k])
            if np.linalg.norm(V.translational()) > self.config.wake_speed:
                moving.add(k)
            self.rest_count[k] = self.rest_count.get(k, 0) + 1 if self._at_rest(k) else 0
            if self.rest_count[k] >= self.config.rest_checks:
                resting.append(k)
        if not self.asleep and not resting:
            return
        query = self.scene_graph.get_query_output_port().Eval(self.sg_context)
        wake, near = set(), set()
        for pair in query.ComputeSignedDistancePairwiseClosestPoints(self.config.wake_distance):
            a, b = self.owner.get(pair.id_A, -2), self.owner.get(pair.id_B, -2)
            for one, other in ((a, b), (b, a)):
                if other == -1 or other in moving:
                    (wake if one in self.asleep else near).add(one)
        changed = bool(wake)
        for k in wake:
            self._wake(k)
            self.woken.add(k)
        for k in resting:
            if k not in near:
                self._sleep(k)
                self.rest_count[k] = 0
                changed = True
        if changed:
            self._forces()

    def release(self) -> None:
        """Wakes everyone (no filters or forces left in the context)."""
        for k in list(self.asleep):
            self._wake(k)
        self._forces()
