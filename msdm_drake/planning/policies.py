"""The agents of the paper's experiments (Sec. III-B): ``random``, ``rmc``, ``msm``, ``msdm``,
``vpp``, built by :func:`make_policy` from one :class:`PolicyResources`.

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
beliefs a policy makes the same decisions. Stopping (budget or ``stop_completion``) is the
episode runner's, with :func:`stop_reason`.
"""

from __future__ import annotations

import statistics
import time
from collections import OrderedDict
from dataclasses import astuple, dataclass, field, replace

import numpy as np
import torch

from msdm_drake.errors import MsdmError
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.push_model import PushModel
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.actions import DecisionInfo, Policy, PushAction, ViewAction
from msdm_drake.planning.information_gain import DEFAULT_RAY_STRIDE, ViewRays, binary_entropy
from msdm_drake.planning.policy_config import AGENTS, PolicyConfig
from msdm_drake.planning.push_motion import PushPlanner
from msdm_drake.planning.push_sampler import PushSamplerConfig, box_scene_belief
from msdm_drake.scene.camera import WristCameraConfig
from msdm_drake.scene.views import CandidateViews

__all__ = ["AGENTS", "PolicyConfig", "PolicyResources", "make_policy", "stop_reason",
           "view_rays_for", "ViewGains", "ViewMemory", "PolicyBase", "RandomPolicy",
           "MsmPolicy", "benchmark_decision"]

#: Built ViewRays kept by :func:`view_rays_for` (a few grids / view sets per process).
_RAYS_CACHE: OrderedDict[tuple, ViewRays] = OrderedDict()
_RAYS_CACHE_SIZE = 4


def view_rays_for(grid: VoxelGrid, views: CandidateViews, stride: int,
                  camera: WristCameraConfig = WristCameraConfig(),
                  device: str = "cpu") -> ViewRays:
    """The :class:`ViewRays` of ``views`` over ``grid``, built once per process and reused
    (keyed by voxel size, stride, camera, device and the views' poses in S)."""
    poses = [views.X_SC(k).GetAsMatrix4() for k in range(len(views))]
    key = (float(grid.voxel_size), int(stride), astuple(camera), str(device),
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
        rays: the precomputed information-gain rays of ``views`` (see :func:`view_rays_for`).
        config: decision parameters.
        completion_model: v_o; the belief system uses it for the agents whose
            ``uses_completion`` is True (the policies themselves never call it).
        push_model: v_a; required by ``msdm`` and ``vpp``.
        push_planner: motion planner of the pushes; required by ``msdm`` and ``vpp`` unless
            ``config.plan_pushes`` is False.
    """

    grid: VoxelGrid
    views: CandidateViews
    rays: ViewRays
    config: PolicyConfig = field(default_factory=PolicyConfig)
    completion_model: CompletionModel | None = None
    push_model: PushModel | None = None
    push_planner: PushPlanner | None = None

    @classmethod
    def build(cls, views: CandidateViews, grid: VoxelGrid = VoxelGrid(),
              config: PolicyConfig | None = None, *,
              camera: WristCameraConfig = WristCameraConfig(),
              completion_model: CompletionModel | None = None,
              push_model: PushModel | None = None,
              push_planner: PushPlanner | None = None) -> PolicyResources:
        """Resources with the (cached) rays of ``views`` at ``config.ray_stride``."""
        config = config or PolicyConfig()
        config.validate()
        rays = view_rays_for(grid, views, config.ray_stride, camera, config.device)
        return cls(grid, views, rays, config, completion_model, push_model, push_planner)

    @property
    def sampler(self) -> PushSamplerConfig:
        """The push sampler config: ``config.push_sampler`` with ``k = config.k_pushes``."""
        return replace(self.config.push_sampler, k=self.config.k_pushes)

    def validate(self, agent: str) -> None:
        """Raise :class:`MsdmError` unless the resources fit each other and ``agent``."""
        self.config.validate()
        if len(self.views) == 0:
            raise MsdmError("policy: no candidate views")
        if self.rays.num_views != len(self.views):
            raise MsdmError(f"policy: the rays hold {self.rays.num_views} views, the view set "
                            f"{len(self.views)}")
        if self.rays.grid != self.grid:
            raise MsdmError(f"policy: rays built for voxel size {self.rays.grid.voxel_size} m, "
                            f"grid is {self.grid.voxel_size} m")
        if self.rays.stride != self.config.ray_stride:
            raise MsdmError(f"policy: rays built with stride {self.rays.stride} px, config "
                            f"asks for {self.config.ray_stride} px")
        for name, model in (("completion", self.completion_model), ("push", self.push_model)):
            if model is not None and abs(model.voxel_size - self.grid.voxel_size) > 1e-9:
                raise MsdmError(f"policy: {name} model is for voxel size {model.voxel_size} m, "
                                f"grid is {self.grid.voxel_size} m")
        if agent in ("msdm", "vpp"):
            if self.push_model is None:
                raise MsdmError(f"agent {agent} needs a push model (v_a)")
            if self.config.plan_pushes and self.push_planner is None:
                raise MsdmError(f"agent {agent} needs a push planner (or plan_pushes: false)")
        if self.push_planner is not None and self.push_planner.grid != self.grid:
            raise MsdmError(f"policy: push planner grid {self.push_planner.grid.voxel_size} m "
                            f"differs from {self.grid.voxel_size} m")


def make_policy(name: str, resources: PolicyResources) -> Policy:
    """The agent ``name`` (one of :data:`AGENTS`), reset with seed 0.

    Raises:
        MsdmError: unknown agent, or resources it cannot work with.
    """
    if name not in AGENTS:
        raise MsdmError(f"unknown agent {name!r}; expected one of {', '.join(AGENTS)}")
    resources.validate(name)
    if name in ("random", "rmc"):
        return RandomPolicy(resources, name=name, uses_completion=name == "rmc")
    if name == "msm":
        return MsmPolicy(resources)
    if name == "msdm":
        from msdm_drake.planning.msdm_policy import MsdmPolicy  # (it imports this module)
        return MsdmPolicy(resources)
    from msdm_drake.planning.vpp_policy import VppPolicy
    return VppPolicy(resources)


def stop_reason(belief: Belief, steps_taken: int, budget: int,
                config: PolicyConfig = PolicyConfig(), after_push: bool = False) -> str | None:
    """Why an episode stops before its next action: ``"budget"`` once ``budget`` actions
    were taken, ``"completion"`` once ``belief.completion() >= config.stop_completion``
    (paper Sec. II-G), else None.

    ``after_push``: the last action was a push, so ``belief`` is v_a's prediction, not an
    observed map; it never counts as complete. A push is chosen for the view that follows it
    (Eq. 3-4 score the pair push + view), and a predicted belief confident enough to stop on
    would end the episode before anything confirmed what the push did."""
    if steps_taken >= budget:
        return "budget"
    if not after_push and belief.completion() >= config.stop_completion:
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
    """Seed, view memory and the choice of views shared by all agents."""

    name = "base"
    uses_completion = True

    def __init__(self, resources: PolicyResources):
        self.resources = resources
        self.config = resources.config
        self.memory = ViewMemory(len(resources.views))
        self.reset(0)

    def reset(self, seed: int) -> None:
        """Starts an episode: forgets the views visited; all randomness derives from
        ``seed``."""
        self.seed = int(seed)
        self.rng = np.random.default_rng(self.seed)
        self.memory.reset()

    def decide(self, belief: Belief, q: np.ndarray, step: int, info: DecisionInfo,
               steps_left: int | None = None) -> ViewAction | PushAction:
        started = time.perf_counter()
        action = self._decide(belief, np.asarray(q, float), step, info, steps_left)
        info.timings["total"] = time.perf_counter() - started
        if isinstance(action, ViewAction):
            info.values["view"] = float(action.view)
        return self.memory.record(action)

    def observe(self, executed: ViewAction | PushAction) -> None:
        """What the last step executed: the view taken (a push's fallback view where the
        push was not executed) or the push (executed, or aborted inside the shelf)."""
        self.memory.observe(executed)

    def _decide(self, belief, q, step, info, steps_left):
        raise NotImplementedError

    def last_push(self, belief: Belief, q: np.ndarray, step: int, info: DecisionInfo,
                  steps_left: int | None = None) -> PushAction | None:
        """The push taken instead of stopping on completion, or None: a push was executed in
        the episode already, the agent does not push, or no push may be taken or planned
        now. Arguments as :meth:`decide`'s. Whoever stops the episode decides whether to ask
        (``PlannerSystem`` asks with ``PolicyConfig.push_before_stop``)."""
        started = time.perf_counter()
        if self.memory.pushes_executed:
            return None
        action = self._last_push(belief, np.asarray(q, float), info, steps_left)
        info.timings["total"] = time.perf_counter() - started
        return None if action is None else self.memory.record(action)

    def _last_push(self, belief, q, info, steps_left):
        return None

    def _may_push(self, steps_left: int | None) -> bool:
        """Whether a push may be taken now: ``views_before_push`` views taken since the start
        or the last executed push, ``views_after_push`` steps of the budget left after it,
        fewer than ``max_pushes`` pushes executed so far."""
        config = self.config
        return (len(self.memory.spent) >= config.views_before_push
                and (steps_left is None or steps_left > config.views_after_push)
                and (config.max_pushes == 0 or self.memory.pushes_executed < config.max_pushes))

    def _view_gains(self, belief: Belief, info: DecisionInfo) -> ViewGains:
        started = time.perf_counter()
        gains = ViewGains.of(self.resources.rays, belief)
        info.timings["view_ig"] = time.perf_counter() - started
        return gains

    def _pair_choice(self, gains: ViewGains, info: DecisionInfo) -> tuple[int, int, float]:
        started = time.perf_counter()
        a, b, pair = gains.best_pair(self.memory.available())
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
        return ViewAction(int(self.rng.choice(np.flatnonzero(self.memory.available()))))


class MsmPolicy(PolicyBase):
    """``msm``: map completion and information-gain views, no pushes: ``v_t*`` of Eq. (2)."""

    name = "msm"
    uses_completion = True

    def _decide(self, belief, q, step, info, steps_left):
        a, _, _ = self._pair_choice(self._view_gains(belief, info), info)
        return ViewAction(a, float(info.values["view_gain"]))


def benchmark_decision(voxel_size: float = 0.01, k: int = 10, repeats: int = 3,
                       seed: int = 0, lazy_planning: bool = False, plan_pushes: bool = True,
                       stride: int = DEFAULT_RAY_STRIDE,
                       push_model_path: str | None = None) -> dict:
    """Median wall time per stage of one ``msdm`` decision, seconds.

    Setup (not timed in the stages): the default candidate views (``load_views``), their rays
    at ``stride`` px, a push model (``push_model_path``, else an untrained
    ``PushModel.create`` seeded with ``seed``: same cost), the push planner on the default
    shelf placement. The belief is a two-box scene (two confident boxes, free around them,
    unknown behind them: :func:`~msdm_drake.planning.push_sampler.box_scene_belief`), the arm
    at view 0; each repeat is a fresh episode (``reset(seed + r)``) deciding at step 1.

    Returns:
        ``voxel_size``, ``views``, ``k``, ``threads``, ``lazy_planning``, ``setup_s`` and per
        stage (``view_ig``, ``push_sampling``, ``push_planning``, ``push_prediction``,
        ``push_ig``, ``total``) the median wall seconds (``<stage>_s``), ``cpu_s`` the median
        process CPU seconds of a decision (all threads; steadier than wall time on a shared
        machine), plus the median numbers of candidates, planned candidates and the actions
        taken.
    """
    from msdm_drake.scene.shelf import ShelfPlacement
    from msdm_drake.scene.views import load_views, make_kinematic_model

    started = time.perf_counter()
    grid = VoxelGrid(voxel_size)
    model = make_kinematic_model(ShelfPlacement())
    views = load_views(model=model)
    torch.manual_seed(seed)
    push_model = (PushModel.load(push_model_path, grid) if push_model_path
                  else PushModel.create(grid))
    planner = PushPlanner(make_kinematic_model(ShelfPlacement()), grid=grid) if plan_pushes \
        else None
    config = PolicyConfig(k_pushes=k, lazy_planning=lazy_planning, plan_pushes=plan_pushes,
                          ray_stride=stride)
    resources = PolicyResources.build(views, grid, config, push_model=push_model,
                                      push_planner=planner)
    policy = make_policy("msdm", resources)
    belief = _boxes_belief(grid, [([-0.25, 0.08, 0.0], [-0.12, 0.16, 0.2]),
                                  ([0.05, 0.12, 0.0], [0.15, 0.2, 0.15])])
    setup = time.perf_counter() - started
    stages = ("view_ig", "push_sampling", "push_planning", "push_prediction", "push_ig",
              "total")
    times = {s: [] for s in stages}
    cpu = []
    counts = {"candidates": [], "planned": []}
    actions = []
    for r in range(repeats):
        policy.reset(seed + r)
        info = DecisionInfo()
        cpu_started = time.process_time()
        action = policy.decide(belief, views.q[0], 1, info)
        cpu.append(time.process_time() - cpu_started)
        for s in stages:
            times[s].append(info.timings.get(s, 0.0))
        counts["candidates"].append(info.values.get("push_candidates", 0.0))
        counts["planned"].append(info.values.get("push_planned", 0.0))
        actions.append("push" if isinstance(action, PushAction) else "view")
    result = {"voxel_size": voxel_size, "stride": stride, "views": len(views), "k": k,
              "threads": torch.get_num_threads(), "lazy_planning": lazy_planning,
              "plan_pushes": plan_pushes, "setup_s": setup}
    result.update({f"{s}_s": statistics.median(v) for s, v in times.items()})
    result["cpu_s"] = statistics.median(cpu)
    result.update({s: statistics.median(v) for s, v in counts.items()})
    result["actions"] = actions
    return result


def _boxes_belief(grid: VoxelGrid, boxes, confidence: float = 0.9) -> Belief:
    """Confident boxes ``[(min_S, max_S), ...]``, unknown behind them (seen from the opening),
    free elsewhere: :func:`~msdm_drake.planning.push_sampler.box_scene_belief` of several
    boxes."""
    singles = [box_scene_belief(grid, lo, hi, confidence) for lo, hi in boxes]
    occupied = np.any([b.alpha > 1 for b in singles], axis=0)
    unknown = np.any([(b.alpha == 1) & (b.beta == 1) for b in singles], axis=0) & ~occupied
    evidence = np.float32(confidence / (1.0 - confidence))
    belief = Belief.prior(grid)
    belief.alpha[occupied] = evidence
    belief.beta[~occupied & ~unknown] = evidence
    return belief
