"""The ``msdm`` agent: the paper's 2-step greedy policy over views and pushes (Sec. II-G).

Each decision, on the current belief Φ_t:

1. **Views** (``view_ig``): the best pair of available views (Eq. 2, exact branch and bound,
   see :mod:`~msdm_drake.planning.policies`), ``(v_t*, v_t+1*)`` and ``IG(v_t*, v_t+1*)``.
2. **Push sampling** (``push_sampling``): K = ``k_pushes`` candidates from the belief
   (:func:`~msdm_drake.planning.push_sampler.sample_pushes`, Sec. II-F), seeded from the
   episode's seed; with ``max_moved_objects`` only those whose planar rollout moves at most
   that many of the belief's objects (:func:`few_moved`).
3. **Push planning** (``push_planning``): every candidate is motion-planned from the current
   arm configuration (:meth:`PushPlanner.plan_candidates`); each failure goes to
   ``info.failed_pushes`` as ``"push i: reason"``. The planned swept volume, start and end
   form ζ (Sec. II-E).
4. **Push prediction** (``push_prediction``): v_a predicts the post-push belief Φ̃_θ of every
   planned candidate, all in one batch.
5. **Push IG** (``push_ig``): the OIG of the views on every predicted belief in one batched
   call; ``θ*, v_θ* = argmax_θ max_v IG(v | Φ̃_θ)`` (Eq. 3). With ``policy.push_ig``'s
   screen, a coarse-ray OIG of every view ranks the views of each predicted belief and only
   the best few are evaluated at the full ray stride (:class:`~msdm_drake.planning.
   policy_config.PushGainConfig`). After a push every view may be
   taken (the camera has left the views; see "Views visited").
6. **Decision** (Eq. 4): the view ``v_t*`` if ``γ IG(v_t*, v_t+1*) > IG(v_θ* | Φ̃_θ*)``, else
   the push θ* (a :class:`PushAction` carrying Φ̃_θ*, its disturbed region forgotten
   (:mod:`~msdm_drake.planning.push_reset`; by default the whole map), and
   ``fallback_view = v_t*``). No candidate, or none planned, means the view; so do the
   budget's last ``views_after_push`` steps (steps 2-5 are skipped: after a push the map
   starts over, and the views after it rebuild it), and likewise before step
   ``first_push_step``, before ``views_before_push`` views and after ``max_pushes`` pushes
   (``PolicyBase.may_push``).

:meth:`~msdm_drake.planning.policies.PolicyBase.last_push` runs the same steps with γ = 0 when
the completion stop comes and the planner asks (``push_before_stop``): the best push, if any,
instead of stopping.

Without a push planner in the resources (tests, decision benchmarks) step 3 gives every
candidate its straight-line sweep (below) instead of a plan, and such a push cannot be
executed.

With ``lazy_planning`` steps 3-5 are reordered to plan as little as possible: every
candidate gets the swept volume of the gripper moved along its straight entry and push
lines (:func:`straight_line_sweep`), all are predicted and scored in one batch each, and
then planned in order of decreasing push gain, only while that gain still beats
``γ IG(v_t*, v_t+1*)``, until one plan succeeds; that candidate is predicted and scored
again with its planned swept volume, and step 6 uses those.

``info.values``: ``best_view`` (v_t*), ``view_gain``, ``view_pair_gain``, ``next_view``
(v_t+1*), ``gamma``, ``view_value`` (γ times the pair gain), ``push_candidates``,
``push_planned``, with ``max_moved_objects`` ``push_candidates_moving_too_many`` (those
dropped), with lazy planning ``push_gain_estimate`` (the best push gain with the
straight-line sweeps) and, when a push was scored, ``push_gain`` and ``push_view`` (v_θ*).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from msdm_drake.learning.planar_rollout import belief_objects, rollout_push
from msdm_drake.learning.push_model import PushParams, change_blend
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.actions import DecisionInfo, PushAction, ViewAction
from msdm_drake.planning.policies import PolicyBase, PolicyResources
from msdm_drake.planning.push_reset import reset_disturbed
from msdm_drake.planning.push_sampler import PushCandidate, gripper_footprint, sample_pushes

#: Push timing stages, always present in ``info.timings`` of the agents that push.
PUSH_STAGES = ("push_sampling", "push_planning", "push_prediction", "push_ig")


def straight_line_sweep(grid: VoxelGrid, candidate: PushCandidate) -> np.ndarray:
    """Bool grid of the voxels the gripper covers moving along the candidate's straight
    lines, pre-push point → start → end, in push orientation (the arm is left out).

    The fingertip is put on the centre of every voxel column that points at most half a
    voxel apart along the lines fall in (:func:`~msdm_drake.planning.push_sampler.
    gripper_footprint`): an estimate of the planned swept volume, for ranking pushes.
    """
    points = []
    for a, b in ((candidate.pre_push_S, candidate.start_S), (candidate.start_S, candidate.end_S)):
        n = max(2, int(np.ceil(np.linalg.norm(b - a) / (grid.voxel_size / 2))) + 1)
        points.append(a + np.linspace(0.0, 1.0, n)[:, None] * (b - a))
    columns = np.unique(np.floor((np.concatenate(points)[:, :2] - grid.lower[:2])
                                 / grid.voxel_size).astype(np.int64), axis=0)
    out = np.zeros(grid.shape, bool)
    for i, j in columns:
        out[tuple(gripper_footprint(grid, (int(i), int(j)), candidate.height).T)] = True
    return out


def push_params(candidate: PushCandidate) -> PushParams:
    """ζ of a candidate whose ``swept`` is set."""
    return PushParams(candidate.swept, np.asarray(candidate.start_S, float),
                      np.asarray(candidate.end_S, float), candidate.prior_motion)


def few_moved(belief: Belief, candidates: list[PushCandidate], limit: int,
              grid: VoxelGrid, margin: float = 0.0) -> list[PushCandidate]:
    """The candidates whose planar rollout over the belief's objects moves at most ``limit``
    of them (``PushRules.max_moved_objects``), in their order, each with its rollout's
    motion field as ``prior_motion`` (v_a's planar prior reuses it). With ``margin`` (m,
    ``PushRules.moved_object_margin``) an object with a column within that distance (in
    whole voxels, steps between edge-sharing columns) of a column a moved object covers
    before or after the push counts as moved too."""
    objects = belief_objects(belief.p_occupied(), belief.sem_probs(), grid)
    cells = int(round(margin / grid.voxel_size))
    kept = []
    for c in candidates:
        rollout = rollout_push(objects, np.asarray(c.start_S, float),
                               np.asarray(c.end_S, float), grid)
        moved = len(rollout.moved)
        if cells and moved:
            near = ndimage.binary_dilation(rollout.moved_columns, iterations=cells)
            moved = len(np.unique(objects.labels[near & (objects.labels > 0)]))
        if moved <= limit:
            c.prior_motion = rollout.field
            kept.append(c)
    return kept


@dataclass(eq=False)
class ScoredPush:
    """A push θ with its predicted belief and its best view on it (Eq. 3)."""

    index: int
    candidate: PushCandidate
    predicted: Belief
    gain: float
    view: int


class PushBranch:
    """Sampling, planning, prediction and scoring of pushes (shared by ``msdm`` and ``vpp``)."""

    def __init__(self, resources: PolicyResources):
        self.resources = resources
        self.config = resources.config
        self.sampler = resources.config.push_sampler

    def sample(self, belief: Belief, seed: int, info: DecisionInfo) -> list[PushCandidate]:
        started = time.perf_counter()
        k = self.config.k_pushes
        candidates = sample_pushes(belief, self.sampler, seed, k) if k > 0 else []
        limit = self.config.push_rules.max_moved_objects
        if limit and candidates:
            sampled = len(candidates)
            candidates = few_moved(belief, candidates, limit, self.resources.grid,
                                   self.config.push_rules.moved_object_margin)
            info.values["push_candidates_moving_too_many"] = float(sampled - len(candidates))
        info.timings["push_sampling"] += time.perf_counter() - started
        info.values["push_candidates"] = float(len(candidates))
        return candidates

    def estimate_sweeps(self, candidates: list[PushCandidate], info: DecisionInfo) -> None:
        """Gives every candidate its :func:`straight_line_sweep` (timed as planning)."""
        started = time.perf_counter()
        for c in candidates:
            c.swept = straight_line_sweep(self.resources.grid, c)
        info.timings["push_planning"] += time.perf_counter() - started

    def plan(self, candidates: list[PushCandidate], indices: list[int], q: np.ndarray,
             info: DecisionInfo) -> list[bool]:
        """Motion-plans ``candidates`` (numbered ``indices`` in the sample) from ``q``;
        records failures; returns which succeeded. Without a push planner every candidate
        gets its straight-line sweep and counts as planned."""
        if not self.resources.plans_pushes:
            missing = [c for c in candidates if c.swept is None]
            self.estimate_sweeps(missing, info)
            return [True] * len(candidates)
        started = time.perf_counter()
        self.resources.push_planner.plan_candidates(candidates, q)
        info.timings["push_planning"] += time.perf_counter() - started
        for i, c in zip(indices, candidates):
            if not c.plan_ok:
                info.failed_pushes.append(f"push {i}: {c.reason}")
        return [bool(c.plan_ok) for c in candidates]

    def predict(self, belief: Belief, candidates: list[PushCandidate],
                info: DecisionInfo) -> list[Belief]:
        """v_a's post-push beliefs of ``candidates``, one batch (blended with ``belief``
        through the change head under ``push_reset.rule: blend``)."""
        started = time.perf_counter()
        zetas = [push_params(c) for c in candidates]
        model = self.resources.push_model
        out = ([change_blend(belief, post, change)
                for post, change in model.predict_batch(belief, zetas)]
               if self.config.push_reset.rule == "blend" else model.predict_beliefs(belief, zetas))
        info.timings["push_prediction"] += time.perf_counter() - started
        return out

    def action(self, belief: Belief, candidate: PushCandidate, predicted: Belief,
               fallback_view: int, gain: float) -> PushAction:
        """The push action from ``belief``: the map takes ``predicted`` (v_a's; under
        ``push_reset.rule: forget`` with the push's disturbed region forgotten, by default
        the whole map), or, should the push be aborted inside the shelf, ``belief`` with that
        region forgotten."""
        reset = self.resources.config.push_reset

        def forgotten(b: Belief) -> Belief:
            return reset_disturbed(b, candidate.start_S, candidate.end_S, reset)

        after = predicted if reset.rule == "blend" else forgotten(predicted)
        return PushAction(candidate, after, fallback_view=fallback_view, gain=gain,
                          aborted=forgotten(belief))

    def gains(self, beliefs: list[Belief], info: DecisionInfo) -> np.ndarray:
        """(B, V) OIG of the views on every belief (``policy.push_ig``): every view, or with
        a screen each belief's best ``views`` of the screen's ranking (ties: the lower view)
        at ``ray_stride`` and ``-inf`` for the others, so that the row maximum is the
        push's score either way."""
        started = time.perf_counter()
        p = np.stack([b.p_occupied() for b in beliefs])
        rays, screen = self.resources.rays, self.resources.screen_rays()
        if screen is None or self.config.push_ig.views >= rays.num_views:
            out = rays.information_gain_batch(p).double().cpu().numpy()
        else:
            ranked = screen.information_gain_batch(p).double().cpu().numpy()
            top = np.argsort(-ranked, axis=1, kind="stable")[:, :self.config.push_ig.views]
            out = np.full(ranked.shape, -np.inf)
            np.put_along_axis(out, top, rays.information_gain_of(p, top).double().cpu()
                              .numpy(), axis=1)
        info.timings["push_ig"] += time.perf_counter() - started
        return out

    def best(self, belief: Belief, candidates: list[PushCandidate], indices: list[int],
             info: DecisionInfo) -> ScoredPush | None:
        """Eq. (3) over ``candidates`` (swept volumes set): predict, score, argmax."""
        if not candidates:
            return None
        predicted = self.predict(belief, candidates, info)
        gains = self.gains(predicted, info)
        k, v = np.unravel_index(int(np.argmax(gains)), gains.shape)
        return ScoredPush(indices[k], candidates[k], predicted[k], float(gains[k, v]), int(v))


class PushingPolicy(PolicyBase):
    """An agent that pushes: the view choice of :class:`PolicyBase` and a
    :class:`PushBranch` (sample, plan, predict and score pushes) on v_o's maps."""

    uses_completion = True

    def __init__(self, resources: PolicyResources):
        self.branch = PushBranch(resources)
        super().__init__(resources)


class MsdmPolicy(PushingPolicy):
    """``msdm``: Eqs. (2)-(4) with v_o, v_a and the push planner (module docstring)."""

    name = "msdm"

    def _decide(self, belief, q, step, info, steps_left):
        return self._choose(belief, q, step, info, steps_left, self.config.gamma)

    def _last_push(self, belief, q, step, info, steps_left):
        action = self._choose(belief, q, step, info, steps_left, 0.0)
        return action if isinstance(action, PushAction) else None

    def _choose(self, belief: Belief, q: np.ndarray, step: int, info: DecisionInfo,
                steps_left: int | None, gamma: float) -> ViewAction | PushAction:
        """Eq. (4) with the discount ``gamma`` (0: the best push, if any, over the view)."""
        seed = int(self.rng.integers(2**63))
        for stage in PUSH_STAGES:
            info.timings.setdefault(stage, 0.0)
        gains = self._view_gains(belief, info)
        a, _, pair = self._pair_choice(gains, info)
        view_value = gamma * pair
        info.values.update(gamma=gamma, view_value=view_value)
        view = ViewAction(a, float(gains.single[a]))
        if not self.may_push(steps_left, step):
            return view
        push = self._best_push(belief, q, seed, view_value, info)
        if push is None:
            return view
        info.values.update(push_gain=push.gain, push_view=float(push.view))
        if view_value > push.gain:  # Eq. (4)
            return view
        return self.branch.action(belief, push.candidate, push.predicted, a, push.gain)

    def _best_push(self, belief: Belief, q: np.ndarray, seed: int, view_value: float,
                   info: DecisionInfo) -> ScoredPush | None:
        branch = self.branch
        candidates = branch.sample(belief, seed, info)
        info.values["push_planned"] = 0.0
        if not candidates:
            return None
        indices = list(range(len(candidates)))
        if not (self.config.lazy_planning and self.resources.plans_pushes):
            ok = branch.plan(candidates, indices, q, info)
            planned = [i for i in indices if ok[i]]
            info.values["push_planned"] = float(len(planned))
            return branch.best(belief, [candidates[i] for i in planned], planned, info)
        # Lazy: score with estimated sweeps, plan best first while a push could still win.
        branch.estimate_sweeps(candidates, info)
        gains = branch.gains(branch.predict(belief, candidates, info), info).max(axis=1)
        info.values["push_gain_estimate"] = float(gains.max())
        order = np.argsort(-gains, kind="stable")
        for i in order:
            if view_value > gains[i]:
                break
            if branch.plan([candidates[i]], [int(i)], q, info)[0]:
                info.values["push_planned"] = 1.0
                return branch.best(belief, [candidates[i]], [int(i)], info)
        return None
