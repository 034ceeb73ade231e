"""The environment's observations and actions, shared by :class:`~msdm_drake.gym.
shelf_mapping_env.ShelfMappingEnv` and the batch agent of a learned policy
(:class:`~msdm_drake.gym.learned_policy.LearnedPolicy`), so a policy trained in the one sees
the same observation and action layout in the other.

:class:`ObservationLayout` builds the ``Dict`` space and the observation of a belief (the
layout: docs/gym.md); :func:`offer_actions` gives the valid actions of a decision (the views
not visited, the pushes sampled from the belief and motion-planned from the arm's
configuration while the push rules allow one) and :func:`action_of` turns an action index
into the :class:`ViewAction` or :class:`PushAction` the planner executes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.actions import DecisionInfo, PushAction, ViewAction
from msdm_drake.planning.msdm_policy import PUSH_STAGES, PushingPolicy
from msdm_drake.planning.push_sampler import PushCandidate
from msdm_drake.scene.views import CandidateViews

POSITION_BOUND = 2.0  # m
JOINT_BOUND = 2 * math.pi  # rad


class InvalidActionError(MsdmError, ValueError):
    """An action outside the action space, or one the action mask marks invalid."""


class ObservationLayout:
    """The observation space and observations for one grid, view set, K and budget.

    Args:
        grid: the belief's grid (X, Y, Z voxels).
        views: the candidate views (V).
        num_pushes: K, the push candidates offered per decision.
        budget: actions per episode (the ``step`` entry's bound).
        height_bins: B, the height bins of the 2.5D channels.
    """

    def __init__(self, grid: VoxelGrid, views: CandidateViews, num_pushes: int, budget: int,
                 height_bins: int = 8):
        if not 1 <= height_bins <= grid.shape[2]:
            raise MsdmError(f"height_bins must be in 1..{grid.shape[2]}, got {height_bins}")
        self.grid, self.num_views, self.num_pushes = grid, len(views), int(num_pushes)
        self.budget, self.height_bins = int(budget), int(height_bins)
        self._bins = np.array_split(np.arange(grid.shape[2]), height_bins)
        self._views = np.array([[*views.X_SC(i).translation(), *views.pitch_yaw_deg(i)]
                                for i in range(len(views))], np.float32)

    @property
    def num_actions(self) -> int:
        """V + K."""
        return self.num_views + self.num_pushes

    def space(self) -> spaces.Dict:
        """The ``Dict`` of ``float32`` boxes (docs/gym.md)."""
        x, y, _ = self.grid.shape
        b, v, k = self.height_bins, self.num_views, self.num_pushes
        unit = {"low": 0.0, "high": 1.0, "dtype": np.float32}
        view_low = np.array([-POSITION_BOUND] * 3 + [-180.0] * 2, np.float32)
        return spaces.Dict({
            "occupancy": spaces.Box(shape=(b, x, y), **unit),
            "uncertainty": spaces.Box(shape=(b, x, y), **unit),
            "semantics": spaces.Box(shape=(NUM_CLASSES, x, y), **unit),
            "views": spaces.Box(np.tile(view_low, (v, 1)), np.tile(-view_low, (v, 1)),
                                dtype=np.float32),
            "pushes": spaces.Box(-POSITION_BOUND, POSITION_BOUND, (k, 6), np.float32),
            "joints": spaces.Box(-JOINT_BOUND, JOINT_BOUND, (6,), np.float32),
            "step": spaces.Box(0.0, float(self.budget), (1,), np.float32),
        })

    def observe(self, belief: Belief, candidates: list[PushCandidate], q: np.ndarray,
                step: int) -> dict:
        """The observation of ``belief`` with the offered ``candidates``, the arm at ``q``
        (rad) after ``step`` steps."""
        p = belief.p_occupied()
        a, b = belief.alpha, belief.beta
        n = a + b
        variance = np.clip(12.0 * a * b / (n * n * (n + 1.0)), 0.0, 1.0)
        pushes = np.zeros((self.num_pushes, 6), np.float32)
        for j, c in enumerate(candidates[:self.num_pushes]):
            pushes[j] = np.clip(np.r_[c.start_S, c.end_S], -POSITION_BOUND, POSITION_BOUND)
        return {
            "occupancy": np.stack([p[:, :, z].mean(axis=2) for z in self._bins]
                                  ).astype(np.float32),
            "uncertainty": np.stack([variance[:, :, z].mean(axis=2) for z in self._bins]
                                    ).astype(np.float32),
            "semantics": np.moveaxis(belief.sem_probs(), -1, 0).astype(np.float32),
            "views": self._views.copy(),
            "pushes": pushes,
            "joints": np.clip(q, -JOINT_BOUND, JOINT_BOUND).astype(np.float32),
            "step": np.array([min(step, self.budget)], np.float32),
        }


@dataclass(eq=False)
class Offer:
    """The valid actions of one decision: ``mask`` ((V + K,) bool) and the push candidates
    that the action indices V, V + 1, ... name."""

    mask: np.ndarray
    candidates: list[PushCandidate]


def offer_actions(policy: PushingPolicy, layout: ObservationLayout, belief: Belief,
                  q: np.ndarray, step: int, steps_left: int, seed: int) -> Offer:
    """The views ``policy`` may take now and, while its push rules allow a push
    (``PolicyBase.may_push``), up to K push candidates sampled from ``belief`` (seeded by
    ``seed``) and motion-planned from ``q``: a push index is valid when its plan was found."""
    mask = np.zeros(layout.num_actions, bool)
    mask[:layout.num_views] = policy.view_memory.available()
    candidates: list[PushCandidate] = []
    if layout.num_pushes and policy.may_push(steps_left, step):
        info = DecisionInfo(timings=dict.fromkeys(PUSH_STAGES, 0.0))
        candidates = policy.branch.sample(belief, seed, info)[:layout.num_pushes]
        if candidates:
            ok = policy.branch.plan(candidates, list(range(len(candidates))), q, info)
            mask[layout.num_views:layout.num_views + len(candidates)] = ok
    return Offer(mask, candidates)


def check_action(offer: Offer, layout: ObservationLayout, action) -> int:
    """``action`` as a valid index of ``offer``; :class:`InvalidActionError` naming why not."""
    try:
        a = int(action)
    except (TypeError, ValueError):
        raise InvalidActionError(f"action {action!r} is not an integer") from None
    if not 0 <= a < layout.num_actions:
        raise InvalidActionError(f"action {a} is outside 0..{layout.num_actions - 1}")
    if not offer.mask[a]:
        if a < layout.num_views:
            why = f"view {a} was visited since the start or the last push"
        elif a - layout.num_views >= len(offer.candidates):
            why = (f"push candidate {a - layout.num_views} does not exist now "
                   f"({len(offer.candidates)} offered)")
        else:
            why = (f"push candidate {a - layout.num_views} has no motion plan "
                   f"({offer.candidates[a - layout.num_views].reason})")
        raise InvalidActionError(f"action {a} is not valid now ({why}); see the action mask")
    return a


def action_of(policy: PushingPolicy, layout: ObservationLayout, offer: Offer, a: int,
              belief: Belief) -> ViewAction | PushAction:
    """The planner's action for the valid index ``a``: the view, or the push with v_a's
    predicted belief (``policy.push_reset``) and the first valid view as its fallback."""
    if a < layout.num_views:
        return ViewAction(a)
    candidate = offer.candidates[a - layout.num_views]
    info = DecisionInfo(timings=dict.fromkeys(PUSH_STAGES, 0.0))
    predicted = policy.branch.predict(belief, [candidate], info)[0]
    fallback = int(np.flatnonzero(offer.mask[:layout.num_views])[0])
    return policy.branch.action(belief, candidate, predicted, fallback, float("nan"))
