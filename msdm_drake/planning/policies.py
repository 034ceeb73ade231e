"""The agents' shared machinery and the view-only agents (Sec. III-B): the resources, the
view memory and view gains, :class:`PolicyBase`, ``random`` / ``rmc`` and ``msm``. All five
agents are built by :func:`~msdm_drake.planning.agents.make_policy` from one
:class:`PolicyResources`; ``msdm`` and ``vpp`` live in their own modules, above this one.

=========  ===============  =========================================================
agent      belief update    decision
=========  ===============  =========================================================
random     naive            a uniformly random view not visited yet
rmc        v_o              the same random views (ablation: completion, no planning)
msm        v_o              views only: the first view of the best pair, Eq. (2)
msdm       v_o, v_a         best view pair vs. best push, Eqs. (2)-(4) (msdm_policy)
vpp        v_o, v_a         information-gain views, a heuristic push once view gains
                            have fallen below a threshold (vpp_policy)
=========  ===============  =========================================================

**Views visited.** A policy remembers the views the camera visited since the last executed
push ("spent" views) and never chooses one of them while an unspent view remains; it never
chooses the view the camera is at while another view remains. Whoever runs the policy tells
it what each step executed (:meth:`PolicyBase.observe`; ``PlannerSystem`` does, once the
step is integrated): the view taken (a push's ``fallback_view`` where the push was not
executed), or the push. After an executed push the scene changed, the camera is at no view
(no picture was taken where the retreat ends) and every view is unspent again (a view seen
before the push may now see new space).

**Information gain** (:mod:`~msdm_drake.planning.information_gain`). Eq. (2)'s best pair is
found exactly by branch and bound over the per-voxel gains ``H(n) vis_v(n)`` of one
visibility pass: ``IG(a, b) <= IG(a) + IG(b)``, so pairs are tried in order of decreasing
single gains and the search stops once that bound cannot beat the best pair found. Of the
two views of the pair, the one with the larger single gain is taken first (Eq. 2 ranks
unordered sets of views; ``v_t*`` is the one of the two that is worth more alone).

All randomness of an episode comes from :meth:`reset`'s seed; with the same seed and the same
beliefs a policy makes the same decisions. What a policy remembers between decisions (seed,
random generator state, views visited, pushes, and ``vpp``'s reference gain) is a value,
:class:`~msdm_drake.planning.actions.PolicyMemory`: :meth:`PolicyBase.memory` takes it,
:meth:`PolicyBase.restore` sets it. Stopping (budget or ``policy.stop``) is the episode
runner's, with :func:`stop_reason`.
"""

from __future__ import annotations

import copy
import time
from collections import OrderedDict
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import torch
from pydrake.systems.sensors import CameraConfig

from msdm_drake.errors import MsdmError
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.push_model import PushModel
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.actions import (
    AwaitAction,
    DecisionInfo,
    PolicyMemory,
    PushAction,
    ViewAction,
)
from msdm_drake.planning.information_gain import ViewRays, binary_entropy
from msdm_drake.planning.policy_config import PolicyConfig
from msdm_drake.planning.push_motion import PushPlanner
from msdm_drake.scene.camera import camera_K, wrist_camera_config
from msdm_drake.scene.views import CandidateViews

__all__ = ["PolicyConfig", "PolicyResources", "stop_reason", "view_rays_for", "ViewGains",
           "ViewMemory", "PolicyBase", "RandomPolicy", "MsmPolicy"]

#: Built ViewRays kept by :func:`view_rays_for` (a few grids / view sets per process).
_RAYS_CACHE: OrderedDict[tuple, ViewRays] = OrderedDict()
_RAYS_CACHE_SIZE = 4


def view_rays_for(grid: VoxelGrid, views: CandidateViews, stride: int,
                  camera: CameraConfig | None = None,
                  device: str = "cpu") -> ViewRays:
    """The :class:`ViewRays` of ``views`` over ``grid``, built once per process and reused
    (keyed by voxel size, stride, camera, device and the views' poses in S; ``camera``
    default: the wrist camera)."""
    camera = wrist_camera_config() if camera is None else camera
    poses = [views.X_SC(k).GetAsMatrix4() for k in range(len(views))]
    intrinsics = (camera.width, camera.height, camera_K(camera).tobytes(), camera.z_near,
                  camera.z_far)
    key = (float(grid.voxel_size), int(stride), intrinsics, str(device),
           np.round(np.array(poses), 9).tobytes())
    rays = _RAYS_CACHE.get(key)
    if rays is None:
        rays = ViewRays.build(grid, poses, camera, stride, device)
        _RAYS_CACHE[key] = rays
        while len(_RAYS_CACHE) > _RAYS_CACHE_SIZE:
            _RAYS_CACHE.popitem(last=False)
    _RAYS_CACHE.move_to_end(key)
    return rays


@dataclass(eq=False)
class PolicyResources:
    """Everything an agent may need, built once per grid and view set.

    Attributes:
        grid: the voxel grid (frame S).
        views: the candidate views V (index k = view k).
        config: decision parameters.
        completion_model: v_o; the belief system uses it for the agents whose
            ``uses_completion`` is True (the policies themselves never call it).
        push_model: v_a; required by ``msdm`` and ``vpp``.
        push_planner: motion planner of the pushes of ``msdm`` and ``vpp``. None (tests and
            decision benchmarks only): pushes are not planned; each gets the straight-line
            gripper swept volume and no plan, and a system cannot execute it.
        camera: the camera the rays are cast with (None: the wrist camera); the push
            score's screen rays (:meth:`screen_rays`) use it too.
    """

    grid: VoxelGrid
    views: CandidateViews
    config: PolicyConfig = field(default_factory=PolicyConfig)
    completion_model: CompletionModel | None = None
    push_model: PushModel | None = None
    push_planner: PushPlanner | None = None
    camera: CameraConfig | None = None

    @classmethod
    def build(cls, views: CandidateViews, grid: VoxelGrid = VoxelGrid(),
              config: PolicyConfig | None = None, *,
              camera: CameraConfig | None = None,
              completion_model: CompletionModel | None = None,
              push_model: PushModel | None = None,
              push_planner: PushPlanner | None = None,
              cast_rays: bool = True) -> PolicyResources:
        """Resources for ``views`` over ``grid``; ``cast_rays``: build their :attr:`rays`
        now (about 15 s at 1 cm for the authors' 300 views, once per process) rather than on
        first use (for a caller that scores no view, such as the Gymnasium environment)."""
        config = config or PolicyConfig()
        config.validate()
        resources = cls(grid, views, config, completion_model, push_model, push_planner,
                        camera)
        if cast_rays:
            _ = resources.rays  # built now, so that no decision's time includes it
        return resources

    @cached_property
    def rays(self) -> ViewRays:
        """The information-gain rays of ``views`` at ``config.ray_stride``, cast with
        ``camera`` (built on first use, shared per process: :func:`view_rays_for`)."""
        return view_rays_for(self.grid, self.views, self.config.ray_stride, self.camera,
                             self.config.device)

    def screen_rays(self) -> ViewRays | None:
        """The (cached) rays of ``views`` at ``config.push_ig.screen_stride``, None without a
        screen (built on first use: only the pushing agents score pushes)."""
        stride = self.config.push_ig.screen_stride
        return (view_rays_for(self.grid, self.views, stride, self.camera, self.config.device)
                if stride else None)

    @property
    def plans_pushes(self) -> bool:
        """Whether pushes are motion-planned (a ``push_planner`` is given)."""
        return self.push_planner is not None

    def validate(self, agent: str) -> None:
        """Raise :class:`MsdmError` unless the resources fit each other and ``agent``."""
        self.config.validate()
        if len(self.views) == 0:
            raise MsdmError("policy: no candidate views")
        for name, model in (("completion", self.completion_model), ("push", self.push_model)):
            if model is not None and abs(model.voxel_size - self.grid.voxel_size) > 1e-9:
                raise MsdmError(f"policy: {name} model is for voxel size {model.voxel_size} m, "
                                f"grid is {self.grid.voxel_size} m")
        if agent in ("msdm", "vpp") and self.push_model is None:
            raise MsdmError(f"agent {agent} needs a push model (v_a)")
        if self.push_planner is not None and self.push_planner.grid != self.grid:
            raise MsdmError(f"policy: push planner grid {self.push_planner.grid.voxel_size} m "
                            f"differs from {self.grid.voxel_size} m")


def stop_reason(belief: Belief, steps_taken: int, budget: int,
                config: PolicyConfig = PolicyConfig(), after_push: bool = False) -> str | None:
    """Why an episode stops before its next action: ``"budget"`` once ``budget`` actions
    were taken, ``"completion"`` once ``config.stop`` says the map is complete (paper
    Sec. II-G; :class:`~msdm_drake.mapping.map_completion.StopRule`), else None.

    ``after_push``: the last action was a push, so ``belief`` is v_a's prediction, not an
    observed map; it never counts as complete. A push is chosen for the view that follows it
    (Eq. 3-4 score the pair push + view), and a predicted belief confident enough to stop on
    would end the episode before anything confirmed what the push did."""
    if steps_taken >= budget:
        return "budget"
    if not after_push and config.stop.complete(belief):
        return "completion"
    return None


# Shared machinery.


class ViewMemory:
    """The views spent since the last executed push and the view the camera is at (see the
    module docstring)."""

    def __init__(self, num_views: int):
        self._num_views = num_views
        self.reset()

    def reset(self) -> None:
        self.spent: set[int] = set()
        self.current: int | None = None
        self.pushes_in_a_row = 0
        self.pushes_executed = 0

    def restore(self, spent, current: int | None, pushes_in_a_row: int,
                pushes_executed: int) -> None:
        """Sets the memory to the given values (those of a :class:`~msdm_drake.planning.
        actions.PolicyMemory`); :class:`MsdmError` for a view that does not exist or a
        negative count."""
        spent = {int(v) for v in spent}
        for v in sorted(spent) + ([] if current is None else [current]):
            if not 0 <= v < self._num_views:
                raise MsdmError(f"policy memory: view {v} does not exist "
                                f"({self._num_views} views)")
        if pushes_in_a_row < 0 or pushes_executed < 0:
            raise MsdmError(f"policy memory: push counts must be >= 0, got {pushes_in_a_row} "
                            f"and {pushes_executed}")
        self.spent = spent
        self.current = None if current is None else int(current)
        self.pushes_in_a_row = int(pushes_in_a_row)
        self.pushes_executed = int(pushes_executed)

    def observe(self, executed: ViewAction | PushAction) -> None:
        """Updates the memory with what the last step executed."""
        if isinstance(executed, PushAction):
            self.spent.clear()
            self.current = None
            self.pushes_executed += 1
            return
        if not 0 <= executed.view < self._num_views:
            raise MsdmError(f"executed view {executed.view} does not exist "
                            f"({self._num_views} views)")
        self.current = executed.view
        self.spent.add(executed.view)

    def available(self) -> np.ndarray:
        """(V,) bool: the views a policy may choose now."""
        v = self._num_views
        ok = np.ones(v, bool)
        ok[list(self.spent)] = False
        if not ok.any():
            ok[:] = True
        if self.current is not None and v > 1:
            ok[self.current] = False
            if not ok.any():
                ok[:] = True
                ok[self.current] = False
        return ok

    def record(self, action: ViewAction | PushAction) -> ViewAction | PushAction:
        """Notes a decided action (``pushes_in_a_row`` counts the pushes decided in a row,
        executed or not)."""
        self.pushes_in_a_row = self.pushes_in_a_row + 1 if isinstance(action, PushAction) else 0
        return action


@dataclass
class ViewGains:
    """Per-voxel gains ``H(n) vis_v(n)`` of every view on one belief, and the best choices.

    Attributes:
        voxel_gain: (V, N) float32 torch tensor.
        single: (V,) float64 numpy, IG of every view alone (nats).
    """

    voxel_gain: torch.Tensor
    single: np.ndarray

    @classmethod
    def of(cls, rays: ViewRays, belief_or_p) -> ViewGains:
        p = belief_or_p.p_occupied() if isinstance(belief_or_p, Belief) else belief_or_p
        vis = rays.view_visibility(p)
        entropy = binary_entropy(torch.as_tensor(p, dtype=torch.float32,
                                                 device=vis.device).reshape(-1))
        voxel_gain = vis.mul_(entropy)
        return cls(voxel_gain, voxel_gain.sum(dim=1, dtype=torch.float64).cpu().numpy())

    def pair(self, a: int, b: int) -> float:
        """IG of views a and b together (nats)."""
        if a == b:
            return float(self.single[a])
        return float(torch.maximum(self.voxel_gain[a], self.voxel_gain[b])
                     .sum(dtype=torch.float64))

    def best_single(self, available: np.ndarray) -> tuple[int, float]:
        """The available view of largest gain (ties: lowest index) and its gain."""
        gains = np.where(available, self.single, -np.inf)
        k = int(np.argmax(gains))
        return k, float(gains[k])

    def best_pair(self, available: np.ndarray) -> tuple[int, int, float]:
        """Eq. (2) over the available views: ``(v_t*, v_t+1*, IG(v_t*, v_t+1*))``.

        Exact branch and bound (module docstring); ``v_t*`` has the larger single gain. With
        one available view returns ``(k, k, IG(k))``.
        """
        ids = np.flatnonzero(available)
        order = ids[np.lexsort((ids, -self.single[ids]))]  # Gain descending, index ascending.
        if len(order) == 1:
            return int(order[0]), int(order[0]), float(self.single[order[0]])
        best = (int(order[0]), int(order[1]), -np.inf)
        s = self.single
        for i, a in enumerate(order[:-1]):
            if s[a] + s[order[i + 1]] <= best[2]:
                break
            for b in order[i + 1:]:
                if s[a] + s[b] <= best[2]:
                    break
                gain = self.pair(int(a), int(b))
                if gain > best[2]:
                    best = (int(a), int(b), gain)
        return best


class PolicyBase:
    """Seed, view memory and the choice of views shared by all agents.

    Attributes:
        seed: the episode's seed.
        rng: the numpy random generator seeded with it (all of the episode's randomness).
        view_memory: the views visited and the pushes (:class:`ViewMemory`).

    Their values (and a subclass's, through :meth:`_memory_extra` and
    :meth:`_restore_extra`) are what :meth:`memory` takes and :meth:`restore` sets.
    """

    name = "base"
    uses_completion = True

    def __init__(self, resources: PolicyResources):
        self.resources = resources
        self.config = resources.config
        self.view_memory = ViewMemory(len(resources.views))
        self.reset(0)

    def reset(self, seed: int) -> None:
        """Starts an episode: forgets the views visited; all randomness derives from
        ``seed``."""
        self.seed = int(seed)
        self.rng = np.random.default_rng(self.seed)
        self.view_memory.reset()

    def memory(self) -> PolicyMemory:
        """A snapshot of what the policy remembers now (see :class:`~msdm_drake.planning.
        actions.PolicyMemory`)."""
        m = self.view_memory
        return PolicyMemory(seed=self.seed, rng_state=copy.deepcopy(self.rng.bit_generator.state),
                            spent=frozenset(m.spent), current=m.current,
                            pushes_in_a_row=m.pushes_in_a_row,
                            pushes_executed=m.pushes_executed, extra=self._memory_extra())

    def restore(self, memory: PolicyMemory) -> None:
        """Sets what the policy remembers to exactly ``memory``: a later :meth:`decide` gives
        the action that the policy that took the snapshot would have given. Raises
        :class:`MsdmError` for a snapshot that does not fit this policy."""
        extra = dict(memory.extra)
        if len(extra) != len(memory.extra) or set(extra) != set(dict(self._memory_extra())):
            raise MsdmError(f"policy memory: {self.name} keeps "
                            f"{sorted(dict(self._memory_extra())) or 'no extra values'}, the "
                            f"snapshot has {sorted(extra) or 'none'}")
        state = copy.deepcopy(memory.rng_state)
        rng = np.random.default_rng(int(memory.seed))
        if state.get("bit_generator") != type(rng.bit_generator).__name__:
            raise MsdmError(f"policy memory: random generator {state.get('bit_generator')!r}, "
                            f"expected {type(rng.bit_generator).__name__!r}")
        rng.bit_generator.state = state
        self.view_memory.restore(memory.spent, memory.current, memory.pushes_in_a_row,
                                 memory.pushes_executed)
        self.seed, self.rng = int(memory.seed), rng
        self._restore_extra(extra)

    def _memory_extra(self) -> tuple:
        """The policy-specific part of :meth:`memory`, ``(name, value)`` pairs."""
        return ()

    def _restore_extra(self, extra: dict) -> None:
        """Sets the policy-specific part of the memory (names as :meth:`_memory_extra`'s)."""

    def decide(self, belief: Belief, q: np.ndarray, step: int, info: DecisionInfo,
               steps_left: int | None = None) -> ViewAction | PushAction:
        started = time.perf_counter()
        action = self._decide(belief, np.asarray(q, float), step, info, steps_left)
        info.timings["total"] = time.perf_counter() - started
        if isinstance(action, AwaitAction):
            return action
        if isinstance(action, ViewAction):
            info.values["view"] = float(action.view)
        return self.view_memory.record(action)

    def observe(self, executed: ViewAction | PushAction) -> None:
        """What the last step executed: the view taken (a push's fallback view where the
        push was not executed) or the push (executed, or aborted inside the shelf)."""
        self.view_memory.observe(executed)

    def _decide(self, belief, q, step, info, steps_left):
        raise NotImplementedError

    def last_push(self, belief: Belief, q: np.ndarray, step: int, info: DecisionInfo,
                  steps_left: int | None = None) -> PushAction | None:
        """The push taken instead of stopping on completion, or None: a push was executed in
        the episode already, the agent does not push, or no push may be taken or planned
        now. Arguments as :meth:`decide`'s. Whoever stops the episode decides whether to ask
        (``PlannerSystem`` asks with ``PushRules.push_before_stop``)."""
        started = time.perf_counter()
        if self.view_memory.pushes_executed:
            return None
        action = self._last_push(belief, np.asarray(q, float), step, info, steps_left)
        info.timings["total"] = time.perf_counter() - started
        return None if action is None else self.view_memory.record(action)

    def _last_push(self, belief, q, step, info, steps_left):
        return None

    def may_push(self, steps_left: int | None, step: int) -> bool:
        """Whether a push may be taken now, at ``step`` (steps taken so far): at least
        ``first_push_step`` steps taken, ``views_before_push`` views taken since the start
        or the last executed push, ``views_after_push`` steps of the budget left after it,
        fewer than ``max_pushes`` pushes executed so far."""
        config = self.config
        memory = self.view_memory
        rules = config.push_rules
        return (step >= rules.first_push_step
                and len(memory.spent) >= rules.views_before_push
                and (steps_left is None or steps_left > rules.views_after_push)
                and (rules.max_pushes == 0 or memory.pushes_executed < rules.max_pushes))

    def _view_gains(self, belief: Belief, info: DecisionInfo) -> ViewGains:
        started = time.perf_counter()
        gains = ViewGains.of(self.resources.rays, belief)
        info.timings["view_ig"] = time.perf_counter() - started
        return gains

    def _pair_choice(self, gains: ViewGains, info: DecisionInfo) -> tuple[int, int, float]:
        started = time.perf_counter()
        a, b, pair = gains.best_pair(self.view_memory.available())
        info.timings["view_ig"] = info.timings.get("view_ig", 0.0) + time.perf_counter() - started
        info.values.update(best_view=float(a), view_gain=float(gains.single[a]),
                           view_pair_gain=pair, next_view=float(b))
        return a, b, pair


class RandomPolicy(PolicyBase):
    """``random`` (naive update) and ``rmc`` (v_o): a uniformly random available view."""

    def __init__(self, resources: PolicyResources, name: str = "random",
                 uses_completion: bool = False):
        self.name, self.uses_completion = name, uses_completion
        super().__init__(resources)

    def _decide(self, belief, q, step, info, steps_left):
        return ViewAction(int(self.rng.choice(np.flatnonzero(self.view_memory.available()))))


class MsmPolicy(PolicyBase):
    """``msm``: map completion and information-gain views, no pushes: ``v_t*`` of Eq. (2)."""

    name = "msm"
    uses_completion = True

    def _decide(self, belief, q, step, info, steps_left):
        a, _, _ = self._pair_choice(self._view_gains(belief, info), info)
        return ViewAction(a, float(info.values["view_gain"]))
