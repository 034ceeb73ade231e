"""An agent whose actions come from outside the Diagram, one step at a time.

The Gymnasium environment (:mod:`msdm_drake.gym`) hands the agent its next action with
:meth:`ExternalPolicy.set_action` and then simulates; when ``PlannerSystem`` asks for a
decision the policy returns that action, or :class:`~msdm_drake.planning.actions.
AwaitAction` while it has none (the planner then asks again at its next update and
``waiting`` says the Diagram is ready for the next action). It keeps the view memory of every
agent (views visited since the start or the last executed push) and the push branch of
``msdm`` (sampling, planning, v_a) for the actions the environment offers
(:func:`~msdm_drake.gym.observations.offer_actions`).
"""

from __future__ import annotations

from msdm_drake.planning.actions import AwaitAction, PushAction, ViewAction
from msdm_drake.planning.msdm_policy import PushingPolicy
from msdm_drake.planning.policies import PolicyResources


class ExternalPolicy(PushingPolicy):
    """Returns the action it was given (module docstring).

    Attributes:
        waiting: True once the planner asked for a decision and none had been given (reset
            when an action is given).
    """

    uses_completion = True

    def __init__(self, resources: PolicyResources, name: str = "external"):
        self.name = name
        self._pending: ViewAction | PushAction | None = None
        self.waiting = False
        super().__init__(resources)

    def reset(self, seed: int) -> None:
        super().reset(seed)
        self._pending, self.waiting = None, False

    def set_action(self, action: ViewAction | PushAction) -> None:
        """The action of the next decision."""
        self._pending, self.waiting = action, False

    def _decide(self, belief, q, step, info, steps_left):
        if self._pending is None:
            self.waiting = True
            return AwaitAction()
        action, self._pending = self._pending, None
        return action
