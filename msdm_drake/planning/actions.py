"""What a policy decides: take a view, or push. The contract between policies and systems.

A :class:`Policy` looks at the current belief and the arm's configuration and returns an
action. The systems (``PlannerSystem``, ``BeliefSystem``) carry it out: a
:class:`ViewAction` moves the camera to candidate view ``view`` and integrates the new
observation (naive update or v_o); a :class:`PushAction` executes its planned push in the
simulated physics and replaces the belief by ``predicted`` (v_a's prediction, paper Eq. 3-4).

What a policy remembers between decisions is a value, :class:`PolicyMemory`
(:meth:`Policy.memory`, :meth:`Policy.restore`), so that a system can keep it in its Drake
Context. This module is the bottom of the policy modules: ``policy_config`` < ``policies``
< ``msdm_policy`` < ``vpp_policy`` < ``agents`` all import it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from msdm_drake.mapping.belief import Belief
from msdm_drake.planning.push_sampler import PushCandidate


@dataclass(frozen=True)
class ViewAction:
    """Observe from candidate view ``view``.

    Attributes:
        view: candidate view index.
        gain: the information gain the policy expected (NaN when it did not compute one).
    """

    view: int
    gain: float = float("nan")


@dataclass(frozen=True)
class AwaitAction:
    """No action yet: ``PlannerSystem`` stays in its decide phase (the arm holding still) and
    asks again at its next update. What a policy driven from outside the Diagram returns
    until it has been given its action (:class:`~msdm_drake.planning.external_policy.
    ExternalPolicy`, the Gymnasium environment's)."""


@dataclass(eq=False)
class PushAction:
    """Execute a planned push.

    Attributes:
        candidate: the push, planned (``candidate.plan`` and ``candidate.swept`` set).
        predicted: the belief the map becomes once the push has been executed: v_a's
            prediction with the disturbed region forgotten (:mod:`~msdm_drake.planning.
            push_reset`; by default the region is the whole map).
        fallback_view: the view to take instead if the push cannot be executed.
        gain: IG(best view | predicted belief) that made the policy choose the push.
        aborted: the belief the map becomes if the push is aborted once the gripper has
            begun to enter the shelf, where the objects may have moved: the belief before
            the push with the same region forgotten (``push_reset``); the aborted push is
            then a step of its own. None: such an abort counts as moving nothing and the
            fallback view is taken, as for a push that never started.
    """

    candidate: PushCandidate
    predicted: Belief
    fallback_view: int
    gain: float = float("nan")
    aborted: Belief | None = None


@dataclass
class DecisionInfo:
    """How a decision was made, for episode records and benchmarks.

    Attributes:
        timings: seconds per stage (e.g. ``"view_ig"``, ``"push_sampling"``,
            ``"push_planning"``, ``"push_prediction"``, ``"push_ig"``).
        values: scalars worth recording (e.g. ``"view_pair_gain"``, ``"push_gain"``).
        failed_pushes: reasons of candidates that could not be planned.
    """

    timings: dict[str, float] = field(default_factory=dict)
    values: dict[str, float] = field(default_factory=dict)
    failed_pushes: list[str] = field(default_factory=list)


@dataclass(frozen=True)
class PolicyMemory:
    """Everything a policy's next decision depends on besides the belief and the arm.

    A snapshot: :meth:`Policy.memory` makes one, :meth:`Policy.restore` sets a policy of the
    same kind (same agent, same resources) to it, after which it decides as the policy that
    made the snapshot would have.

    Attributes:
        seed: the episode's seed (:meth:`Policy.reset`).
        rng_state: the state of the policy's numpy random generator,
            ``Generator.bit_generator.state`` (a deep copy).
        spent: the views visited since the start or the last executed push (view indices).
        current: the view the camera is at, None after an executed push or before any view.
        pushes_in_a_row: pushes decided in a row (executed or not) up to the last decision.
        pushes_executed: pushes executed in the episode.
        extra: policy-specific values as ``(name, value)`` pairs, e.g.
            ``(("reference_gain", 0.3),)`` for ``vpp`` (nats); empty for the other agents.
    """

    seed: int
    rng_state: dict
    spent: frozenset[int]
    current: int | None
    pushes_in_a_row: int
    pushes_executed: int
    extra: tuple = ()


class Policy(Protocol):
    """An agent's decision rule.

    Attributes:
        name: agent name (``random``, ``rmc``, ``msm``, ``msdm``, ``vpp``).
        uses_completion: whether views are integrated with v_o (else the naive update).
    """

    name: str
    uses_completion: bool

    def reset(self, seed: int) -> None:
        """Starts an episode; all randomness of the episode derives from ``seed``."""

    def decide(self, belief: Belief, q: np.ndarray, step: int, info: DecisionInfo,
               steps_left: int | None = None) -> ViewAction | PushAction | AwaitAction:
        """The next action given the belief, the arm configuration q (rad) and the 0-based
        step; fills ``info``. ``steps_left`` counts the actions the budget still allows,
        this one included (None: unbounded); a push is scored with the view after it
        (Eq. 3), so no push is chosen when it is 1. :class:`AwaitAction`: ask again later
        (a policy acting from outside the Diagram)."""

    def observe(self, executed: ViewAction | PushAction) -> None:
        """What the last step executed: the view taken (a push's ``fallback_view`` where the
        push was not executed) or the push (executed, or aborted once inside the shelf)."""

    def last_push(self, belief: Belief, q: np.ndarray, step: int, info: DecisionInfo,
                  steps_left: int | None = None) -> PushAction | None:
        """A push to take instead of stopping on completion, or None (``PlannerSystem``
        asks only with ``PushRules.push_before_stop``; see ``PolicyBase.last_push``)."""

    def memory(self) -> PolicyMemory:
        """A snapshot of what the policy remembers now (seed, random generator state, views
        visited, pushes): everything its next decision depends on besides the belief, the
        arm configuration and the arguments of :meth:`decide`."""

    def restore(self, memory: PolicyMemory) -> None:
        """Sets what the policy remembers to exactly ``memory`` (a snapshot of a policy of
        the same kind): a later :meth:`decide` then gives the action the policy that made
        the snapshot would have given. Raises ``MsdmError`` for a snapshot that does not fit
        (a view the policy does not have, policy-specific values of another agent)."""
