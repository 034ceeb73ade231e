"""``ShelfMappingEnv``: a Gymnasium environment over the episode Diagram (``msdm/ShelfMapping-v0``).

One action is a whole step of an episode, a view move or a push, whose simulated duration
varies (a kinematic view move ≈ 0.2 s, a push several seconds), so the environment is a thin
``gymnasium.Env`` over the same Diagram as ``msdm run`` rather than Drake's
``pydrake.gym.DrakeGymEnv``, which advances a fixed ``time_step`` per step: ``step`` hands
the action to the planner (:class:`~msdm_drake.planning.external_policy.ExternalPolicy`)
and simulates until the planner asks for the next one or the episode ends
(:class:`~msdm_drake.eval.episode.EpisodeRunner`, the code path of ``msdm run`` and
``msdm evaluate``).

**Actions** ``Discrete(V + K)``: ``a < V`` takes candidate view ``a``; ``V + j`` executes
push candidate ``j`` of the observation's ``pushes`` (sampled from the current belief and
motion-planned from the arm's configuration, as ``msdm`` samples them). ``info
["action_mask"]`` (also :meth:`action_masks`, the name ``sb3_contrib``'s ``MaskablePPO``
calls) marks the valid ones: views not visited since the start or the last push, and the
pushes that were planned while the scenario's push rules allow a push now. An invalid
action raises :class:`InvalidActionError`.

**Observations** (a ``Dict`` of ``float32`` boxes; X, Y, Z the grid's voxels along x, y, z
of the shelf frame S, B height bins, C = 15 classes):

* ``occupancy`` (B, X, Y) in [0, 1]: the belief's mean occupancy probability over each
  height bin (the Z voxels split into B bins, the lowest first);
* ``uncertainty`` (B, X, Y) in [0, 1]: the mean over each bin of 12 × the Beta variance
  (1 at the uniform prior, 0 when certain);
* ``semantics`` (C, X, Y) in [0, 1]: the top-down Dirichlet map's class probabilities;
* ``views`` (V, 5): each candidate view's camera position in S (m, in [-2, 2]) and its
  pitch and yaw (degrees, in [-180, 180]; :meth:`CandidateViews.pitch_yaw_deg`);
* ``pushes`` (K, 6): each push candidate's start and end in S (m, in [-2, 2]); zeros
  where there is none;
* ``joints`` (6,): the UR5's joint positions, rad, in [-2π, 2π];
* ``step`` (1,): the steps taken, in [0, budget].

**Reward** ``iou`` (default): the step's gain in occupancy IoU against the simulation's
ground truth; ``entropy``: the decrease of the belief's mean per-voxel occupancy entropy
(nats), the belief's own information gain, needing no ground truth. **Terminated** once the
episode stops on map completion (or on an error: ``info["error"]``), **truncated** at the
budget. ``info["metrics"]`` holds the step's record entry (occ_iou, sem_miou, ECEs,
completion, hidden-object recall, ...; its wall times left out); at the end
``info["record"]`` is the episode record of ``msdm run``.

**Determinism**: ``reset(seed=s)`` draws the scene (from the scene folder, or a generated
scene of the given kind) and seeds the episode from ``s``; the same seed gives the same
observations and rewards.
"""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium
import numpy as np
import torch
from gymnasium import spaces

from msdm_drake.errors import MsdmError
from msdm_drake.eval.episode import EpisodeRunner, load_models, locate
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.planning.actions import DecisionInfo, PushAction, ViewAction
from msdm_drake.planning.external_policy import ExternalPolicy
from msdm_drake.planning.information_gain import binary_entropy
from msdm_drake.planning.msdm_policy import PUSH_STAGES
from msdm_drake.planning.policies import PolicyResources
from msdm_drake.planning.push_motion import PushPlanner
from msdm_drake.scene.sampled_kinds import SCENE_KINDS
from msdm_drake.scene.scene_file import Scene, load_scene
from msdm_drake.scene.settle import sample_settled_scene
from msdm_drake.scene.views import load_views, make_kinematic_model
from msdm_drake.systems.episode_diagram import load_episode_config

REWARDS = ("iou", "entropy")
_POSITION_BOUND = 2.0  # m
_JOINT_BOUND = 2 * math.pi
#: The wall-clock parts of a step's record entry, left out of ``info["metrics"]`` (the same
#: seed gives the same info).
_TIMED = ("decision_s", "decision")


class InvalidActionError(MsdmError, ValueError):
    """An action outside the action space, or one ``info["action_mask"]`` marks invalid."""


class ShelfMappingEnv(gymnasium.Env):
    """Map a shelf by choosing views and pushes (module docstring).

    Args:
        scenario_name: the episode scenario (``default``: the authors' world).
        scenario_file: a file of named scenarios ("" : the package's).
        scenes: a scene file, a folder of scene files (one is drawn per reset), or a scene
            kind of :data:`SCENE_KINDS` (a scene generated from the reset's seed).
        budget: actions per episode.
        reward: ``iou`` or ``entropy`` (module docstring).
        height_bins: B, the height bins of the 2.5D occupancy channels.
        voxel_size: override the scenario's voxel size, m (None: the scenario's).
        kinematic_views: fast view moves (pushes stay simulated).
    """

    metadata = {"render_modes": []}

    def __init__(self, scenario_name: str = "default", scenario_file: str = "",
                 scenes: str = "experiments/scenes/hard_tune", budget: int = 10,
                 reward: str = "iou", height_bins: int = 8, voxel_size: float | None = None,
                 kinematic_views: bool = True):
        if reward not in REWARDS:
            raise MsdmError(f"reward must be one of {', '.join(REWARDS)}, got {reward!r}")
        if budget < 1:
            raise MsdmError(f"budget must be >= 1, got {budget}")
        config = load_episode_config(scenario_file or None, scenario_name)
        if voxel_size is not None:
            config.voxel_size = float(voxel_size)
        config.validate()
        self.config, self.budget, self.reward_kind = config, int(budget), reward
        self.kinematic_views = bool(kinematic_views)
        self._scene_files, self._scene_kind = self._scene_source(scenes)
        grid = config.grid
        if not 1 <= height_bins <= grid.shape[2]:
            raise MsdmError(f"height_bins must be in 1..{grid.shape[2]}, got {height_bins}")
        self._bins = np.array_split(np.arange(grid.shape[2]), height_bins)
        models = load_models("msdm", config)
        placement = config.station.placement
        self.views = load_views(placement, config.station.views)
        planner = PushPlanner(make_kinematic_model(placement), grid=grid)
        resources = PolicyResources.build(self.views, grid, config.policy,
                                          camera=config.station.camera,
                                          completion_model=models["completion"],
                                          push_model=models["push"], push_planner=planner)
        self.policy = ExternalPolicy(resources)
        self._completion = models["completion"]
        v, k = len(self.views), config.policy.k_pushes
        self.num_views, self.num_pushes = v, k
        self.action_space = spaces.Discrete(v + k)
        x, y, _ = grid.shape
        unit = {"low": 0.0, "high": 1.0, "dtype": np.float32}
        self.observation_space = spaces.Dict({
            "occupancy": spaces.Box(shape=(height_bins, x, y), **unit),
            "uncertainty": spaces.Box(shape=(height_bins, x, y), **unit),
            "semantics": spaces.Box(shape=(NUM_CLASSES, x, y), **unit),
            "views": spaces.Box(np.tile(np.array([-_POSITION_BOUND] * 3 + [-180.0] * 2,
                                                 np.float32), (v, 1)),
                                np.tile(np.array([_POSITION_BOUND] * 3 + [180.0] * 2,
                                                 np.float32), (v, 1)), dtype=np.float32),
            "pushes": spaces.Box(-_POSITION_BOUND, _POSITION_BOUND, (k, 6), np.float32),
            "joints": spaces.Box(-_JOINT_BOUND, _JOINT_BOUND, (6,), np.float32),
            "step": spaces.Box(0.0, float(budget), (1,), np.float32),
        })
        self._views_obs = np.array(
            [[*self.views.X_SC(i).translation(), *self.views.pitch_yaw_deg(i)]
             for i in range(v)], np.float32)
        self._runner: EpisodeRunner | None = None
        self._candidates: list = []
        self._mask = np.zeros(v + k, bool)
        self._last: dict = {}

    @staticmethod
    def _scene_source(scenes: str) -> tuple[list[Path], str]:
        if scenes in SCENE_KINDS:
            return [], scenes
        try:
            where = locate(scenes, "scenes")
        except MsdmError:
            where = None
        files = ([where] if where is not None and where.is_file()
                 else sorted(where.glob("*.yaml")) if where is not None else [])
        if not files:
            raise MsdmError(f"scenes: {scenes} is neither a scene file, a folder of scene "
                            f"files nor one of the kinds {', '.join(SCENE_KINDS)}")
        return files, ""

    def _draw_scene(self, rng: np.random.Generator) -> Scene:
        if self._scene_kind:
            seed = int(rng.integers(2**31))
            return sample_settled_scene(self._scene_kind, seed,
                                        clear_height=self.config.station.clear_height).scene
        return load_scene(self._scene_files[int(rng.integers(len(self._scene_files)))])

    # Gymnasium's API.

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.close()
        rng = self.np_random
        scene = self._draw_scene(rng)
        self._runner = EpisodeRunner(scene, self.policy, self.budget, int(rng.integers(2**31)),
                                     self.config, completion=self._completion,
                                     kinematic_views=self.kinematic_views)
        self._runner.advance(until=lambda: self.policy.waiting)
        self._last = self._runner.metrics_now()
        self._offer(rng)
        return self._observation(), self._info()

    def step(self, action):
        runner = self._runner
        if runner is None or runner.done:
            raise MsdmError("step() called without a running episode: call reset() first")
        try:
            a = int(action)
        except (TypeError, ValueError):
            raise InvalidActionError(f"action {action!r} is not an integer") from None
        if not 0 <= a < self.action_space.n:
            raise InvalidActionError(f"action {a} is outside 0..{self.action_space.n - 1}")
        if not self._mask[a]:
            raise InvalidActionError(f"action {a} is not valid now ({self._describe(a)}); "
                                     f"see info['action_mask']")
        belief = runner.belief()
        before = self._last
        self.policy.set_action(self._action(a, belief))
        steps = len(runner.steps)
        runner.advance(until=lambda: self.policy.waiting and len(runner.steps) > steps)
        entry = runner.steps[-1] if len(runner.steps) > steps else None
        self._last = runner.metrics_now() if entry is None else entry
        reward = self._reward(before, self._last, belief, runner.belief())
        terminated = truncated = False
        info_extra: dict = {}
        if runner.done:
            record = runner.finish()
            stop = record["final"]["stop"]
            truncated = stop == "budget"
            terminated = not truncated
            info_extra["record"] = record
            if "error" in record["final"]:
                info_extra["error"] = record["final"]["error"]
            self._candidates, self._mask = [], np.zeros(self.action_space.n, bool)
        else:
            self._offer(self.np_random)
        info = self._info()
        info.update(info_extra)
        return self._observation(), float(reward), terminated, truncated, info

    def action_masks(self) -> np.ndarray:
        """The valid actions now ((V + K,) bool), as ``info["action_mask"]``."""
        return self._mask.copy()

    def close(self) -> None:
        if self._runner is not None:
            self._runner.close()
            self._runner = None

    # The parts.

    def _offer(self, rng: np.random.Generator) -> None:
        """The valid views and the planned push candidates for the next action."""
        runner, policy = self._runner, self.policy
        step = len(runner.steps)
        mask = np.zeros(self.action_space.n, bool)
        mask[:self.num_views] = policy.available_views()
        self._candidates = []
        if self.num_pushes and policy.may_push(self.budget - step, step):
            info = DecisionInfo(timings=dict.fromkeys(PUSH_STAGES, 0.0))
            belief = runner.belief()
            sampled = policy.branch.sample(belief, int(rng.integers(2**63)), info)
            ok = policy.branch.plan(sampled, list(range(len(sampled))), runner.arm_positions(),
                                    info) if sampled else []
            self._candidates = sampled
            mask[self.num_views:self.num_views + len(sampled)] = ok
        self._mask = mask

    def _action(self, a: int, belief: Belief) -> ViewAction | PushAction:
        if a < self.num_views:
            return ViewAction(a)
        candidate = self._candidates[a - self.num_views]
        info = DecisionInfo(timings=dict.fromkeys(PUSH_STAGES, 0.0))
        branch = self.policy.branch
        predicted = branch.predict(belief, [candidate], info)[0]
        fallback = int(np.flatnonzero(self._mask[:self.num_views])[0])
        return branch.action(belief, candidate, predicted, fallback, float("nan"))

    def _describe(self, a: int) -> str:
        if a < self.num_views:
            return f"view {a} was visited since the start or the last push"
        j = a - self.num_views
        if j >= len(self._candidates):
            return f"push candidate {j} does not exist now ({len(self._candidates)} offered)"
        return f"push candidate {j} has no motion plan ({self._candidates[j].reason})"

    def _reward(self, before: dict, after: dict, belief_before: Belief,
                belief_after: Belief) -> float:
        if self.reward_kind == "iou":
            return float(after["occ_iou"] - before["occ_iou"])
        return float(_mean_entropy(belief_before) - _mean_entropy(belief_after))

    def _observation(self) -> dict:
        runner = self._runner
        belief = runner.belief()
        p = belief.p_occupied()
        a, b = belief.alpha, belief.beta
        n = a + b
        variance = np.clip(12.0 * a * b / (n * n * (n + 1.0)), 0.0, 1.0)
        pushes = np.zeros((self.num_pushes, 6), np.float32)
        for j, c in enumerate(self._candidates):
            pushes[j] = np.clip(np.r_[c.start_S, c.end_S], -_POSITION_BOUND, _POSITION_BOUND)
        return {
            "occupancy": np.stack([p[:, :, z].mean(axis=2) for z in self._bins]).astype(
                np.float32),
            "uncertainty": np.stack([variance[:, :, z].mean(axis=2) for z in self._bins]
                                    ).astype(np.float32),
            "semantics": np.moveaxis(belief.sem_probs(), -1, 0).astype(np.float32),
            "views": self._views_obs.copy(),
            "pushes": pushes,
            "joints": np.clip(runner.arm_positions(), -_JOINT_BOUND, _JOINT_BOUND).astype(
                np.float32),
            "step": np.array([len(runner.steps)], np.float32),
        }

    def _info(self) -> dict:
        metrics = {k: v for k, v in self._last.items() if k not in _TIMED}
        return {"action_mask": self._mask.copy(), "metrics": metrics}


def _mean_entropy(belief: Belief) -> float:
    """The belief's mean per-voxel binary occupancy entropy, nats."""
    return float(binary_entropy(torch.from_numpy(belief.p_occupied())).mean())
