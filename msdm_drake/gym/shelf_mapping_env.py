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
budget, or when the simulation fails during an action (a non-finite pose in the plant:
reward 0, the observation before it, ``info["error"]`` naming the scene, episode seed and
step, and a ``RuntimeWarning``; training goes on with the next ``reset``).
``info["metrics"]`` holds the step's record entry (occ_iou, sem_miou, ECEs, completion,
hidden-object recall, ...; its wall times left out); at the end
``info["record"]`` is the episode record of ``msdm run``.

**Determinism**: ``reset(seed=s)`` draws the scene (from the scene folder, or a generated
scene of the given kind) and seeds the episode from ``s``; the same seed gives the same
observations and rewards.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import gymnasium
import numpy as np
import torch
from gymnasium import spaces

from msdm_drake.errors import MsdmError
from msdm_drake.eval.episode import EpisodeRunner, load_models, locate
from msdm_drake.gym.observations import (
    InvalidActionError,
    ObservationLayout,
    Offer,
    action_of,
    check_action,
    offer_actions,
)
from msdm_drake.mapping.belief import Belief
from msdm_drake.planning.external_policy import ExternalPolicy
from msdm_drake.planning.information_gain import binary_entropy
from msdm_drake.planning.policies import PolicyResources
from msdm_drake.planning.push_motion import PushPlanner
from msdm_drake.scene.sampled_kinds import SCENE_KINDS
from msdm_drake.scene.scene_file import Scene, load_scene
from msdm_drake.scene.settle import sample_settled_scene
from msdm_drake.scene.views import load_views, make_kinematic_model
from msdm_drake.systems.episode_diagram import EpisodeConfig, load_episode_config

__all__ = ["InvalidActionError", "ShelfMappingEnv", "REWARDS", "policy_resources"]

REWARDS = ("iou", "entropy")
#: The wall-clock parts of a step's record entry, left out of ``info["metrics"]`` (the same
#: seed gives the same info).
_TIMED = ("decision_s", "decision")


def policy_resources(config: EpisodeConfig) -> PolicyResources:
    """The resources of an agent that offers pushes (v_o, v_a, the push planner, the
    scenario's views and policy settings), as ``msdm``'s, without the information-gain rays
    (the environment scores no view; they are cast if a caller asks for them)."""
    models = load_models("msdm", config)
    placement = config.station.placement
    views = load_views(placement, config.station.views)
    planner = PushPlanner(make_kinematic_model(placement), grid=config.grid)
    return PolicyResources.build(views, config.grid, config.policy,
                                 camera=config.station.camera,
                                 completion_model=models["completion"],
                                 push_model=models["push"], push_planner=planner,
                                 cast_rays=False)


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
        resources = policy_resources(config)
        self.policy = ExternalPolicy(resources)
        self.views = resources.views
        self.layout = ObservationLayout(config.grid, self.views, config.policy.k_pushes,
                                        self.budget, height_bins)
        self.num_views, self.num_pushes = self.layout.num_views, self.layout.num_pushes
        self.action_space = spaces.Discrete(self.layout.num_actions)
        self.observation_space = self.layout.space()
        self._runner: EpisodeRunner | None = None
        self._offer = Offer(np.zeros(self.layout.num_actions, bool), [])
        self._last: dict = {}
        self._last_observation: dict = {}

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
                                     self.config,
                                     completion=self.policy.resources.completion_model,
                                     kinematic_views=self.kinematic_views)
        self._runner.advance(until=lambda: self.policy.waiting)
        self._last = self._runner.metrics_now()
        self._make_offer()
        return self._observe(), self._info()

    def step(self, action):
        runner = self._runner
        if runner is None or runner.done:
            raise MsdmError("step() called without a running episode: call reset() first")
        a = check_action(self._offer, self.layout, action)
        belief = runner.belief()
        before = self._last
        self.policy.set_action(action_of(self.policy, self.layout, self._offer, a, belief))
        steps = len(runner.steps)
        try:
            runner.advance(until=lambda: self.policy.waiting and len(runner.steps) > steps)
        except RuntimeError as error:  # The simulation failed (e.g. a non-finite pose).
            return self._failed(a, error)
        self._last = runner.steps[-1] if len(runner.steps) > steps else runner.metrics_now()
        reward = self._reward(before, self._last, belief, runner.belief())
        terminated = truncated = False
        info_extra: dict = {}
        if runner.done:
            record = runner.finish()
            truncated = record["final"]["stop"] == "budget"
            terminated = not truncated
            info_extra["record"] = record
            if "error" in record["final"]:
                info_extra["error"] = record["final"]["error"]
            self._offer = Offer(np.zeros(self.layout.num_actions, bool), [])
        else:
            self._make_offer()
        info = self._info()
        info.update(info_extra)
        return self._observe(), float(reward), terminated, truncated, info

    def action_masks(self) -> np.ndarray:
        """The valid actions now ((V + K,) bool), as ``info["action_mask"]``."""
        return self._offer.mask.copy()

    def close(self) -> None:
        if self._runner is not None:
            self._runner.close()
            self._runner = None

    # The parts.

    def _make_offer(self) -> None:
        runner = self._runner
        step = len(runner.steps)
        self._offer = offer_actions(self.policy, self.layout, runner.belief(),
                                    runner.arm_positions(), step, self.budget - step,
                                    int(self.np_random.integers(2**63)))

    def _reward(self, before: dict, after: dict, belief_before: Belief,
                belief_after: Belief) -> float:
        if self.reward_kind == "iou":
            return float(after["occ_iou"] - before["occ_iou"])
        return float(_mean_entropy(belief_before) - _mean_entropy(belief_after))

    def _observe(self) -> dict:
        """The observation now (a copy is kept for :meth:`_failed`)."""
        runner = self._runner
        observation = self.layout.observe(runner.belief(), self._offer.candidates,
                                          runner.arm_positions(), len(runner.steps))
        self._last_observation = {k: v.copy() for k, v in observation.items()}
        return observation

    def _failed(self, action: int, error: RuntimeError):
        """Ends the episode whose simulation raised ``error`` during ``action``: truncated,
        reward 0, the observation before the action, ``info["error"]`` naming the scene,
        the episode seed and the step (also warned); the next call must be :meth:`reset`."""
        runner = self._runner
        message = (f"the simulation failed at step {len(runner.steps) + 1} of scene "
                   f"{runner.scene_name} (episode seed {runner.seed}, action {action}): "
                   f"{str(error).strip().splitlines()[0] if str(error).strip() else error!r}")
        warnings.warn(message, RuntimeWarning, stacklevel=3)
        self.close()
        self._offer = Offer(np.zeros(self.layout.num_actions, bool), [])
        info = {"action_mask": self._offer.mask.copy(), "metrics": {}, "error": message}
        return self._last_observation, 0.0, False, True, info

    def _info(self) -> dict:
        metrics = {k: v for k, v in self._last.items() if k not in _TIMED}
        return {"action_mask": self._offer.mask.copy(), "metrics": metrics}


def _mean_entropy(belief: Belief) -> float:
    """The belief's mean per-voxel binary occupancy entropy, nats."""
    return float(binary_entropy(torch.from_numpy(belief.p_occupied())).mean())
