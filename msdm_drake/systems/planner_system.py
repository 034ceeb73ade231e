"""PlannerSystem: an agent's policy driving the UR5 through an episode, as a LeafSystem.

The policy (:class:`~msdm_drake.planning.actions.Policy`) is a plain member; everything a
decision depends on besides the belief and the arm state lives in the Context: the state is
one immutable :class:`PlannerState` (the phase, the plans, the step records and the policy's
memory, :class:`~msdm_drake.planning.actions.PolicyMemory`, restored into the policy before
each of its calls), replaced on every periodic unrestricted update (every ``period``
seconds) by a small state machine. A cloned Context therefore goes on exactly as the
original would:

``decide``
    Stop (phase ``done``) when :func:`~msdm_drake.planning.policies.stop_reason` says so
    (``budget`` actions taken, or the belief's completion reached ``policy.stop``'s threshold; with
    ``push_before_stop`` a completion stop first asks ``policy.last_push`` for a push, and
    stops only if it gives none). Otherwise call ``policy.decide(belief, q, step, info,
    steps_left)`` (``steps_left`` = budget - step; wall time = the step's ``decision_s``;
    an :class:`~msdm_drake.planning.actions.AwaitAction` leaves the state as it is, to ask
    again at the next update) and plan the action's *legs*, trajectories followed one after
    the other:

    * :class:`ViewAction` → one ``move`` leg to the view (:mod:`~msdm_drake.systems.
      arm_motion`).
    * :class:`PushAction` → a ``move`` leg to the push plan's first configuration if the arm
      is not there (farther than ``push_start_tolerance``), then the ``push`` leg: the
      plan's trajectory (approach, entry, push, retreat); the simulated physics moves the
      objects. If the plan is missing or its start cannot be reached, the push is recorded
      as failed and the action becomes ``ViewAction(fallback_view)``.
``execute``
    Follow the legs. While pushing, a joint tracking error above ``max_tracking_error``
    (the arm is blocked) aborts the push: a ``retreat`` leg retraces the executed part of
    the plan back to its start. Aborted during the approach, nothing in the shelf was
    touched: a ``move`` leg goes on to the fallback view and the action becomes that view.
    Aborted once the gripper had begun to enter the shelf, objects may have moved: the
    step stays a push whose belief is the action's ``aborted`` one (the map before it with
    the push's region forgotten; a policy that gives none gets the fallback view instead).
    Either way the failure is recorded.
``settle``
    Hold the last configuration until the arm rests (joint errors below
    ``settle_position_tolerance``, speeds below ``settle_velocity_tolerance``) or
    ``settle_timeout`` has passed, then emit the action on ``action`` (count + 1).
``integrate``
    Wait until the belief system reports the action handled (``action_count``): a view was
    integrated, or the belief became the push's prediction. Then tell the policy what the
    step executed (``policy.observe``: the view, the fallback view of a push not executed,
    or the push), record the step (:class:`StepRecord`) and go on deciding in the same
    update.

A motion that cannot be planned for a view ends the episode (phase ``done``, ``stop``
starting with ``error``).

**Batch setting** ``kinematic_views``: every view ``move`` leg runs at the joints' full
velocity limits (not ``motion.speed_factor`` of them) and takes at least
``kinematic_view_duration`` seconds; the stiff joint PD tracks it and the settle test waits
for it, so the camera jumps between views in a fraction of the simulated time. (Faster
moves are not tracked: a 1.9 rad move squeezed into 0.2 s left the arm's real path off the
checked one, stuck against the shelf.) Pushes are always simulated with their planned
timing. Same Diagram, same state machine: only the leg durations change.

Each motion is planned from the commanded configuration ``q_hold`` while the arm rests
within ``settle_position_tolerance`` of it (:meth:`PlannerSystem._plan_start`).

Ports: see :class:`PlannerSystem`.
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

import dataclasses
import time
from dataclasses import dataclass, field

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import Context, EventStatus, LeafSystem, State

from msdm_drake.errors import MsdmError
from msdm_drake.lifetime import weak_callback
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.map_completion import StopRule
from msdm_drake.planning.actions import (
    AwaitAction,
    DecisionInfo,
    Policy,
    PolicyMemory,
    PushAction,
    ViewAction,
)
from msdm_drake.planning.policies import stop_reason
from msdm_drake.planning.policy_config import PolicyConfig
from msdm_drake.scene.robot import Q_HOME
from msdm_drake.scene.views import CandidateViews, KinematicModel
from msdm_drake.systems.arm_motion import (
    ArmMotionConfig,
    ArmMotionError,
    ArmMotionPlanner,
    retrace,
)
from msdm_drake.systems.belief_system import ActionMessage


@dataclass
class PlannerConfig:
    """How the planner carries actions out (load with ``yaml_load_typed``).

    Attributes:
        period: seconds between state-machine updates.
        kinematic_view_duration: shortest view move with the batch speed-up
            ``kinematic_views`` (a :class:`PlannerSystem` argument), seconds.
        motion: joint-space motions (speed, clearance).
        settle_position_tolerance: largest joint error of an arm at rest, rad.
        settle_velocity_tolerance: largest joint speed of an arm at rest, rad/s.
        settle_timeout: the action is emitted after this long even if the arm has not come
            to rest, seconds.
        push_start_tolerance: largest joint distance from a push plan's first
            configuration at which the plan starts without a move there first, rad.
        max_tracking_error: joint tracking error that aborts a push, rad.
    """

    period: float = 0.05
    kinematic_view_duration: float = 0.2
    motion: ArmMotionConfig = field(default_factory=ArmMotionConfig)
    settle_position_tolerance: float = 0.01
    settle_velocity_tolerance: float = 0.05
    settle_timeout: float = 3.0
    push_start_tolerance: float = 0.02
    max_tracking_error: float = 0.15

    def validate(self) -> None:
        """Raise :class:`MsdmError` unless every value is positive."""
        for name in ("period", "kinematic_view_duration", "settle_position_tolerance",
                     "settle_velocity_tolerance", "settle_timeout", "push_start_tolerance",
                     "max_tracking_error"):
            if not getattr(self, name) > 0:
                raise MsdmError(f"planner config: {name} must be > 0, got {getattr(self, name)}")
        self.motion.validate()


@dataclass
class PlannerOptions:
    """One episode's planner: everything :class:`PlannerSystem` needs besides the policy, the
    candidate views and the arm model.

    Attributes:
        budget: actions (views and pushes) of the episode.
        config: how actions are carried out (the scenario's ``planner`` section).
        stop: when the episode stops on map completion (the scenario's ``policy.stop``).
        push_before_stop: before stopping on completion, ask the policy for a last push
            (``policy.last_push``, the scenario's ``policy.push_rules.push_before_stop``);
            stop if it gives none.
        kinematic_views: the batch speed-up: view moves at the joints' full velocity limits
            (module docstring).
        q_initial: the arm's configuration at time 0, rad.
        grid: the grid of the ``belief`` input (its port's model value).
    """

    budget: int = 10
    config: PlannerConfig = field(default_factory=PlannerConfig)
    stop: StopRule = field(default_factory=StopRule)
    push_before_stop: bool = False
    kinematic_views: bool = False
    q_initial: np.ndarray = field(default_factory=lambda: Q_HOME.copy())
    grid: VoxelGrid = field(default_factory=VoxelGrid)


@dataclass(frozen=True)
class Leg:
    """One trajectory of an action: ``kind`` is ``move``, ``push`` or ``retreat``; the
    ``trajectory`` (q, rad) starts at its time 0 when the leg starts."""

    kind: str
    trajectory: object

    @property
    def duration(self) -> float:
        return self.trajectory.end_time() - self.trajectory.start_time()


@dataclass(frozen=True, eq=False)
class StepRecord:
    """One executed step of the episode.

    Attributes:
        t: 1-based step number.
        time: simulated time when the belief had taken the step in, seconds.
        action: ``"view"`` or ``"push"``.
        view: the view index (view steps), else None.
        push: ``(start_S, end_S, length)`` of an executed push (metres, frame S), else None.
        decision_s: wall time of the policy's decision, seconds.
        failed_push: why the push the policy chose was not executed (the step is then its
            fallback view), else "".
        info: the policy's :class:`DecisionInfo` of the decision.
    """

    t: int
    time: float
    action: str
    view: int | None
    push: tuple | None
    decision_s: float
    failed_push: str
    info: DecisionInfo


@dataclass(frozen=True)
class PlannerStatus:
    """What a display shows: the step (0-based count of steps taken), the budget, the phase
    and a one-line text."""

    step: int = 0
    budget: int = 0
    phase: str = "decide"
    text: str = ""


@dataclass(frozen=True, eq=False)
class PlannerState:
    """The planner's whole state (immutable; every update makes a new one).

    Attributes:
        phase: ``decide``, ``execute``, ``settle``, ``integrate`` or ``done``.
        step: steps taken.
        q_hold: configuration commanded when no leg runs, rad.
        action: the action being carried out.
        push: the push being attempted (its failure may have turned ``action`` into a view).
        failed_push: why ``push`` was not executed, or "".
        legs, leg_index, leg_start: the legs, the one running and its start time (s).
        settle_start: when the last leg ended, seconds.
        message: the latest emitted action message.
        decision_s, info: wall time and info of the current action's decision.
        records: the steps taken.
        stop: why the episode ended (``budget``, ``completion``, ``error: ...``), or "".
        memory: what the policy remembers (its seed, random generator state, views visited,
            pushes): restored into the policy before each of its calls and taken from it
            after, so that the policy's next decision is a function of the belief, the arm
            state and this state alone.
    """

    phase: str
    step: int
    q_hold: np.ndarray
    action: ViewAction | PushAction | None = None
    push: PushAction | None = None
    failed_push: str = ""
    legs: tuple = ()
    leg_index: int = 0
    leg_start: float = 0.0
    settle_start: float = 0.0
    message: ActionMessage = ActionMessage()
    decision_s: float = 0.0
    info: DecisionInfo | None = None
    records: tuple = ()
    stop: str = ""
    memory: PolicyMemory | None = None

    def __deepcopy__(self, memo) -> "PlannerState":
        # Immutable by contract (no member is ever modified in place), so Drake's copies of
        # the abstract state share it: the predicted belief and the plans are never copied.
        return self


class PlannerSystem(LeafSystem):
    """Carries out a policy's actions with the arm (the state machine: module docstring).

    .. pydrake_system::

        name: PlannerSystem
        input_ports:
        - belief
        - ur5.state
        - action_count
        output_ports:
        - ur5.desired_state
        - action
        - status

    Ports:
        belief: the current :class:`~msdm_drake.mapping.belief.Belief` (abstract; frame S).
        ur5.state: ``[q, v]`` of the six arm joints (rad, rad/s; joint order of
            ``UR5_JOINT_NAMES``), e.g. the station's ``ur5.state``.
        action_count: 1-vector, the count of the last action message the belief system handled
            (:class:`~msdm_drake.systems.belief_system.BeliefSystem`'s ``action_count``).
        ur5.desired_state: ``[q_d, v_d]`` (rad, rad/s): the current leg's trajectory at the
            context time, else the held configuration at rest. Depends on time and state only.
        action: :class:`~msdm_drake.systems.belief_system.ActionMessage`, the latest executed
            action and its count (for the belief system's ``action`` input).
        status: :class:`PlannerStatus` (step, budget, phase, one-line text) for displays.
    """

    def __init__(self, policy: Policy, views: CandidateViews, model: KinematicModel,
                 options: PlannerOptions = PlannerOptions()):
        """
        Args:
            policy: the agent (a plain member; what it remembers lives in the Context:
                :class:`PlannerState`. The default Context starts from the policy's memory
                at construction: ``reset`` it before, or call :meth:`SetPolicySeed`).
            views: the candidate views (their ``q`` are the view moves' goals).
            model: arm + shelf model for the motions' clearance checks (its context is
                changed by planning).
            options: the episode's budget, stop rule and motion settings.
        """
        super().__init__()
        options.config.validate()
        if options.budget < 0:
            raise MsdmError(f"budget must be >= 0, got {options.budget}")
        self.policy = policy
        self._views = views
        self._motion = ArmMotionPlanner(model, options.config.motion)
        self._config = options.config
        self._kinematic_views = bool(options.kinematic_views)
        self._budget = int(options.budget)
        self._stop_config = PolicyConfig(stop=options.stop)
        self._push_before_stop = bool(options.push_before_stop)
        self._belief_port = self.DeclareAbstractInputPort(
            "belief", AbstractValue.Make(Belief.prior(options.grid)))
        self._state_port = self.DeclareVectorInputPort("ur5.state", 12)
        self._count_port = self.DeclareVectorInputPort("action_count", 1)
        initial = PlannerState("decide", 0, np.array(options.q_initial, float),
                               memory=policy.memory())
        self._state_index = self.DeclareAbstractState(AbstractValue.Make(initial))
        state_ticket = {self.abstract_state_ticket(self._state_index)}
        self.DeclareVectorOutputPort("ur5.desired_state", 12, weak_callback(self._calc_desired),
                                     prerequisites_of_calc={self.time_ticket(), *state_ticket})
        self.DeclareAbstractOutputPort("action", lambda: AbstractValue.Make(ActionMessage()),
                                       weak_callback(self._calc_action),
                                       prerequisites_of_calc=state_ticket)
        self.DeclareAbstractOutputPort("status", lambda: AbstractValue.Make(PlannerStatus()),
                                       weak_callback(self._calc_status),
                                       prerequisites_of_calc=state_ticket)
        self.DeclarePeriodicUnrestrictedUpdateEvent(options.config.period, 0.0,
                                                   weak_callback(self._on_update))

    def SetPolicySeed(self, context: Context, seed: int) -> None:
        """Starts the episode in ``context`` with the policy's memory of a fresh episode of
        ``seed`` (``policy.reset(seed)``), whatever the policy remembered before."""
        self.policy.reset(seed)
        state = context.get_mutable_abstract_state(self._state_index)
        state.set_value(dataclasses.replace(state.get_value(), memory=self.policy.memory()))

    def get_state(self, context: Context) -> PlannerState:
        """The :class:`PlannerState` in this system's ``context``."""
        return context.get_abstract_state(self._state_index).get_value()

    # Outputs.

    def _calc_desired(self, context: Context, output) -> None:
        s = self.get_state(context)
        if s.phase != "execute":
            output.SetFromVector(np.concatenate([s.q_hold, np.zeros(6)]))
            return
        leg = s.legs[s.leg_index]
        trajectory = leg.trajectory
        tau = min(max(context.get_time() - s.leg_start, 0.0), leg.duration)
        t = trajectory.start_time() + tau
        v = trajectory.EvalDerivative(t, 1).ravel() if tau < leg.duration else np.zeros(6)
        output.SetFromVector(np.concatenate([trajectory.value(t).ravel(), v]))

    def _calc_action(self, context: Context, output: AbstractValue) -> None:
        output.set_value(self.get_state(context).message)

    def _calc_status(self, context: Context, output: AbstractValue) -> None:
        s = self.get_state(context)
        output.set_value(PlannerStatus(s.step, self._budget, s.phase, describe(s, self._budget)))

    # The state machine.

    def _on_update(self, context: Context, state: State) -> EventStatus:
        s = self.get_state(context)
        t = context.get_time()
        x = self._state_port.Eval(context)
        q, v = np.asarray(x[:6]), np.asarray(x[6:])
        if s.phase == "execute":
            s = self._execute(s, t, q)
        if s.phase == "settle":
            c = self._config
            resting = (np.max(np.abs(q - s.q_hold)) < c.settle_position_tolerance
                       and np.max(np.abs(v)) < c.settle_velocity_tolerance)
            if resting or t - s.settle_start >= c.settle_timeout:
                message = ActionMessage(s.message.count + 1, s.action)
                s = dataclasses.replace(s, phase="integrate", message=message)
        if s.phase == "integrate" and self._count_port.Eval(context)[0] >= s.message.count:
            s = self._record(s, t)
        if s.phase == "decide":
            s = self._decide(s, t, self._plan_start(s, q), self._belief_port.Eval(context))
        if s is self.get_state(context):
            return EventStatus.DidNothing()
        state.get_mutable_abstract_state(self._state_index).set_value(s)
        return EventStatus.Succeeded()

    def _plan_start(self, s: PlannerState, q: np.ndarray) -> np.ndarray:
        """Where the next motion starts: the commanded ``q_hold`` while the measured ``q``
        rests within ``settle_position_tolerance`` of it, else ``q`` (a settle that timed out).

        Starting at the command makes each new trajectory continue the reference the joint
        controllers already track (no step in the reference), and the start-collision check
        is made on the configuration that was checked when it was planned, not on one
        shifted by the controllers' tracking error.
        """
        if np.max(np.abs(q - s.q_hold)) < self._config.settle_position_tolerance:
            return s.q_hold.copy()
        return q

    def _decide(self, s: PlannerState, t: float, q: np.ndarray, belief: Belief) -> PlannerState:
        before = s
        after_push = bool(s.records) and s.records[-1].action == "push"
        reason = stop_reason(belief, s.step, self._budget, self._stop_config, after_push)
        last_chance = reason == "completion" and self._push_before_stop
        if reason is not None and not last_chance:
            return dataclasses.replace(s, phase="done", stop=reason)
        info = DecisionInfo()
        started = time.perf_counter()
        self.policy.restore(s.memory)
        decide = self.policy.last_push if last_chance else self.policy.decide
        action = decide(belief, q.copy(), s.step, info, steps_left=self._budget - s.step)
        if isinstance(action, AwaitAction):  # Ask again at the next update.
            return before
        s = dataclasses.replace(s, memory=self.policy.memory())
        if action is None:
            return dataclasses.replace(s, phase="done", stop=reason)
        decision_s = time.perf_counter() - started
        s = dataclasses.replace(s, action=action, push=None, failed_push="", info=info,
                                decision_s=decision_s)
        if isinstance(action, PushAction):
            return self._start_push(s, t, q, action)
        if isinstance(action, ViewAction):
            return self._start_view(s, t, q, action, ())
        raise MsdmError(f"policy {self.policy.name}: decide returned "
                        f"{type(action).__name__}, not a ViewAction or PushAction")

    def _view_leg(self, q_from: np.ndarray, view: int) -> Leg:
        if not 0 <= view < len(self._views):
            raise ArmMotionError(f"view {view} does not exist ({len(self._views)} views)")
        c = self._config
        if self._kinematic_views:
            motion = self._motion.plan(q_from, self._views.q[view], speed_factor=1.0,
                                       min_duration=c.kinematic_view_duration)
        else:
            motion = self._motion.plan(q_from, self._views.q[view])
        return Leg("move", motion.trajectory)

    def _start_view(self, s: PlannerState, t: float, q: np.ndarray, action: ViewAction,
                    before: tuple) -> PlannerState:
        """Runs the legs ``before``, then the move to the view of ``action``."""
        q_from = before[-1].trajectory.value(before[-1].trajectory.end_time()).ravel() \
            if before else q
        try:
            leg = self._view_leg(q_from, action.view)
        except ArmMotionError as error:
            return dataclasses.replace(s, phase="done",
                                       stop=f"error: no motion to view {action.view}: {error}")
        return dataclasses.replace(s, phase="execute", action=action, legs=(*before, leg),
                                   leg_index=0, leg_start=t)

    def _start_push(self, s: PlannerState, t: float, q: np.ndarray,
                    push: PushAction) -> PlannerState:
        s = dataclasses.replace(s, push=push)
        plan = push.candidate.plan
        if plan is None:
            return self._fall_back(s, t, q, "push has no motion plan", ())
        trajectory = plan.trajectory
        q_start = trajectory.value(trajectory.start_time()).ravel()
        legs = []
        if np.max(np.abs(q - q_start)) > self._config.push_start_tolerance:
            try:
                legs.append(Leg("move", self._motion.plan(q, q_start).trajectory))
            except ArmMotionError as error:
                return self._fall_back(s, t, q, f"push start unreachable: {error}", ())
        legs.append(Leg("push", trajectory))
        return dataclasses.replace(s, phase="execute", legs=tuple(legs), leg_index=0,
                                   leg_start=t)

    def _fall_back(self, s: PlannerState, t: float, q: np.ndarray, reason: str,
                   before: tuple) -> PlannerState:
        s = dataclasses.replace(s, failed_push=reason)
        return self._start_view(s, t, q, ViewAction(s.push.fallback_view), before)

    def _execute(self, s: PlannerState, t: float, q: np.ndarray) -> PlannerState:
        leg = s.legs[s.leg_index]
        tau = t - s.leg_start
        if leg.kind == "push":
            trajectory = leg.trajectory
            at = trajectory.start_time() + min(tau, leg.duration)
            error = float(np.max(np.abs(q - trajectory.value(at).ravel())))
            if error > self._config.max_tracking_error:
                back = Leg("retreat", retrace(trajectory, at, q))
                reason = (f"push aborted {min(tau, leg.duration):.2f} s into its plan: "
                          f"joint tracking error {error:.3f} rad")
                push = s.push
                entered = at >= push.candidate.plan.segments["entry"][0]
                if not entered or push.aborted is None:
                    return self._fall_back(s, t, q, reason, (back,))
                return dataclasses.replace(
                    s, action=dataclasses.replace(push, predicted=push.aborted),
                    failed_push=reason, legs=(back,), leg_index=0, leg_start=t)
        if tau < leg.duration:
            return s
        if s.leg_index + 1 < len(s.legs):
            return dataclasses.replace(s, leg_index=s.leg_index + 1, leg_start=t)
        q_end = leg.trajectory.value(leg.trajectory.end_time()).ravel()
        return dataclasses.replace(s, phase="settle", q_hold=q_end, legs=(), leg_index=0,
                                   settle_start=t)

    def _record(self, s: PlannerState, t: float) -> PlannerState:
        action = s.action
        self.policy.restore(s.memory)
        self.policy.observe(action)
        s = dataclasses.replace(s, memory=self.policy.memory())
        push = None
        if isinstance(action, PushAction):
            c = action.candidate
            push = (np.asarray(c.start_S, float).copy(), np.asarray(c.end_S, float).copy(),
                    float(c.length))
        record = StepRecord(t=s.step + 1, time=t,
                            action="push" if push is not None else "view",
                            view=action.view if isinstance(action, ViewAction) else None,
                            push=push, decision_s=s.decision_s, failed_push=s.failed_push,
                            info=s.info)
        return dataclasses.replace(s, phase="decide", step=s.step + 1,
                                   records=(*s.records, record))


def describe(s: PlannerState, budget: int) -> str:
    """A one-line description of the state, e.g. ``step 3/10 · moving to view 17``."""
    head = f"step {min(s.step + 1, budget)}/{budget}"
    action = s.action
    what = (f"view {action.view}" if isinstance(action, ViewAction)
            else "push" if isinstance(action, PushAction) else "")
    if s.phase == "done":
        return f"done after {s.step} step{'' if s.step == 1 else 's'} ({s.stop})"
    if s.phase == "decide":
        return f"{head} · deciding"
    if s.phase == "execute":
        kind = s.legs[s.leg_index].kind
        if kind == "push":
            return f"{head} · pushing {s.push.candidate.length * 100:.0f} cm"
        if kind == "retreat":
            return f"{head} · push aborted, retreating"
        return f"{head} · moving to {what}" if isinstance(action, ViewAction) \
            else f"{head} · moving to the push start"
    if s.phase == "settle":
        return f"{head} · settling at {what}" if isinstance(action, ViewAction) \
            else f"{head} · settling after the push"
    return f"{head} · updating the belief ({what})"
