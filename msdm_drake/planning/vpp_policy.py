"""The ``vpp`` agent: a heuristic view/push switching baseline after Dengler et al. (2023).

Dengler et al., "Viewpoint Push Planning for Mapping of Unknown Confined Spaces" (IROS
2023), look with next-best views and switch to pushing once views stop paying off; their
push is chosen by a learned (reinforcement learning) policy. This is **not** their learned
policy (their weights do not fit this simulator): it keeps the switching idea and picks the
push by a hand-made heuristic, so that the paper's comparison (Sec. III-B) has a
switching baseline on the same belief machinery as the other agents.

Each decision, on the current belief:

1. **Views** (``view_ig``): the available view of largest single OIG, gain ``g``. The
   reference ``g_0`` is the largest ``g`` of the episode so far (not the first decision's:
   on the uniform prior the first view's gain is held down by the half-opaque unknown
   space, and later gains exceed it).
2. **Switch**: push only if ``g < vpp_threshold * g_0`` and fewer than
   ``vpp_max_consecutive_pushes`` pushes were chosen in a row (after a push it looks) and
   more than ``views_after_push`` steps of the budget are left. Otherwise take the view.
3. **Heuristic push**: sample K candidates (as ``msdm``), give each the straight-line
   gripper sweep, and score it by :func:`occlusion_score`: the uncertain voxels hidden
   behind confident-occupied ones that lie in the shadow (seen from the opening, along
   +y_S) of the likely-occupied columns the push sweeps into, i.e. the occluded space the
   push could uncover by moving an occluder. Candidates with a positive score are
   motion-planned best first until one plan succeeds (failures go to
   ``info.failed_pushes``); that one is scored again with its planned sweep.
4. The push's post-push belief is v_a's prediction (one network pass), like ``msdm``'s, and
   the map forgets likewise (:mod:`~msdm_drake.planning.push_reset`; by default all of it);
   ``PushAction.gain`` is the best view's OIG on the prediction. No candidate with a
   positive score, or none planned: the view.

``info.values``: ``best_view``, ``view_gain``, ``reference_gain`` (``g_0``),
``vpp_threshold`` and, when it considered pushing, ``push_candidates``, ``push_planned``,
``push_score``, ``push_gain`` and ``push_view``.
"""

from __future__ import annotations

import time

import numpy as np
from scipy.ndimage import binary_dilation

from msdm_drake.planning.actions import ViewAction
from msdm_drake.planning.msdm_policy import PUSH_STAGES, PushingPolicy
from msdm_drake.planning.push_sampler import PushSamplerConfig


def occluded_uncertain(p_occ: np.ndarray, confidence: float) -> np.ndarray:
    """Bool [x, y, z]: uncertain voxels (``1 - confidence < p < confidence``) behind a
    confident-occupied voxel of their (x, z) column, seen from the opening (smaller y)."""
    occupied = p_occ >= confidence
    behind = np.zeros_like(occupied)
    behind[:, 1:] = np.logical_or.accumulate(occupied, axis=1)[:, :-1]
    return behind & (p_occ > 1.0 - confidence) & (p_occ < confidence)


def occlusion_score(p_occ: np.ndarray, swept: np.ndarray, occluded: np.ndarray,
                    config: PushSamplerConfig) -> int:
    """Number of ``occluded`` voxels in the shadow (along +y_S) of what the push moves.

    What it moves: the likely-occupied voxels (p > ``config.likely_occupied``), at every
    height, of the columns [x, y] where a likely-occupied voxel lies within one voxel (in x
    and y) of the sweep.
    """
    likely = p_occ > config.likely_occupied
    near = binary_dilation(swept, np.ones((3, 3, 1), bool))
    columns = np.any(near & likely, axis=2)
    if not columns.any():
        return 0
    # The whole object moves: its likely-occupied voxels at every height of those columns.
    shadow = np.logical_or.accumulate(likely & columns[:, :, None], axis=1)
    return int(np.count_nonzero(shadow & occluded))


class VppPolicy(PushingPolicy):
    """``vpp``: IG views, heuristic pushes once view gains have dropped (module docstring)."""

    name = "vpp"

    def reset(self, seed: int) -> None:
        super().reset(seed)
        self.reference_gain = 0.0

    def _memory_extra(self) -> tuple:
        """``g_0``, the largest best-view gain of the episode so far (nats)."""
        return (("reference_gain", float(self.reference_gain)),)

    def _restore_extra(self, extra: dict) -> None:
        self.reference_gain = float(extra["reference_gain"])

    def _decide(self, belief, q, step, info, steps_left):
        seed = int(self.rng.integers(2**63))
        c = self.config
        gains = self._view_gains(belief, info)
        a, g = gains.best_single(self.view_memory.available())
        self.reference_gain = max(g, self.reference_gain)
        info.values.update(best_view=float(a), view_gain=g, reference_gain=self.reference_gain,
                           vpp_threshold=c.vpp_threshold)
        view = ViewAction(a, g)
        if (g >= c.vpp_threshold * self.reference_gain
                or self.view_memory.pushes_in_a_row >= c.vpp_max_consecutive_pushes
                or not self.may_push(steps_left, step)):
            return view
        for stage in PUSH_STAGES:
            info.timings.setdefault(stage, 0.0)
        push = self._heuristic_push(belief, q, seed, info)
        if push is None:
            return view
        candidate, predicted = push
        started = time.perf_counter()
        post = self.resources.rays.information_gain(predicted).double().cpu().numpy()
        info.timings["push_ig"] += time.perf_counter() - started
        v = int(np.argmax(post))
        info.values.update(push_gain=float(post[v]), push_view=float(v))
        return self.branch.action(belief, candidate, predicted, a, float(post[v]))

    def _heuristic_push(self, belief, q, seed, info):
        branch = self.branch
        candidates = branch.sample(belief, seed, info)
        info.values["push_planned"] = 0.0
        if not candidates:
            return None
        branch.estimate_sweeps(candidates, info)
        started = time.perf_counter()
        p = belief.p_occupied()
        occluded = occluded_uncertain(p, branch.sampler.confidence)
        scores = np.array([occlusion_score(p, cand.swept, occluded, branch.sampler)
                           for cand in candidates])
        info.timings["push_planning"] += time.perf_counter() - started
        for i in np.argsort(-scores, kind="stable"):
            if scores[i] <= 0:
                break
            candidate = candidates[i]
            if branch.plan([candidate], [int(i)], q, info)[0]:
                info.values["push_planned"] = 1.0
                info.values["push_score"] = float(
                    occlusion_score(p, candidate.swept, occluded, branch.sampler))
                return candidate, branch.predict(belief, [candidate], info)[0]
        return None
