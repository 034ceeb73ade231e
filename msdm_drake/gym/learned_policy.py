"""An agent from a learned policy, for ``msdm evaluate`` beside random, msm and msdm.

A learned policy is any callable ``act(observation, action_mask) -> action index`` over the
environment's observation and action layout (:mod:`msdm_drake.gym.observations`,
docs/gym.md), e.g. a Stable-Baselines3 ``MaskablePPO`` or ``PPO`` model wrapped by
``examples/train_ppo.py``'s ``load_policy``. A batch names it by a factory::

    agents:
      - name: ppo
        learned_policy: examples/train_ppo.py:load_policy   # FILE.py:FUNCTION or module:FUNCTION
        learned_policy_argument: runs/ppo/policy.zip        # passed to FUNCTION (optional)

:func:`load_act` calls ``FUNCTION(argument)`` (``FUNCTION()`` without one) once per process
and :class:`LearnedPolicy` asks the callable at each decision, on the observation the
environment would give; an invalid action is an error of the episode (a failed record
naming it).
"""

from __future__ import annotations

import functools
import hashlib
import importlib
import importlib.util
from collections.abc import Callable
from pathlib import Path

import numpy as np

from msdm_drake.errors import MsdmError
from msdm_drake.gym.observations import (
    ObservationLayout,
    action_of,
    check_action,
    offer_actions,
)
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.planning.msdm_policy import PushingPolicy
from msdm_drake.planning.policies import PolicyResources
from msdm_drake.systems.episode_diagram import EpisodeConfig

#: ``act(observation, action_mask) -> action index``.
ActFn = Callable[[dict, np.ndarray], int]


def _module_of(target: str):
    if target.endswith(".py"):
        path = Path(target)
        if not path.is_file():
            raise MsdmError(f"learned policy: {path} does not exist")
        spec = importlib.util.spec_from_file_location(f"_msdm_learned_{path.stem}", path)
        module = importlib.util.module_from_spec(spec)
        try:
            spec.loader.exec_module(module)
        except Exception as error:  # The user's file: say which, and why.
            raise MsdmError(f"learned policy: {path} failed to load: "
                            f"{type(error).__name__}: {error}") from None
        return module
    try:
        return importlib.import_module(target)
    except ImportError as error:
        raise MsdmError(f"learned policy: module {target} does not import: {error}") from None


@functools.lru_cache(maxsize=4)
def load_act(spec: str, argument: str = "") -> ActFn:
    """The callable of ``spec`` (``FILE.py:FUNCTION`` or ``module:FUNCTION``): what
    ``FUNCTION(argument)`` returns (``FUNCTION()`` with an empty argument); cached per
    process. :class:`MsdmError` naming the problem for a bad spec, file or function."""
    target, _, name = spec.rpartition(":")
    if not target or not name:
        raise MsdmError(f"learned policy {spec!r}: expected FILE.py:FUNCTION or "
                        f"module:FUNCTION")
    factory = getattr(_module_of(target), name, None)
    if not callable(factory):
        raise MsdmError(f"learned policy: {target} has no function {name}")
    try:
        act = factory(argument) if argument else factory()
    except Exception as error:
        raise MsdmError(f"learned policy: {spec}({argument!r}) failed: "
                        f"{type(error).__name__}: {error}") from None
    if not callable(act):
        raise MsdmError(f"learned policy: {spec} returned {type(act).__name__}, not a "
                        f"callable (observation, action_mask) -> action")
    return act


def learned_policy_info(spec: str, argument: str = "") -> dict:
    """The batch meta's record of a learned policy: the spec, its argument and the sha256 of
    the file(s) they name (so a resume notices a changed policy)."""
    digest = hashlib.sha256()
    for part in (spec.rpartition(":")[0], argument):
        path = Path(part)
        if part and path.is_file():
            digest.update(path.read_bytes())
    return {"weights": f"{spec} {argument}".strip(), "sha256": digest.hexdigest(),
            "evidential": None}


class LearnedPolicy(PushingPolicy):
    """Asks ``act`` at each decision (module docstring).

    Args:
        resources: as ``msdm``'s (v_o, v_a, the push planner: the pushes offered).
        act: the learned policy.
        budget: the episode's budget (the observation's ``step`` bound).
        height_bins: B of the observation (as the environment it was trained in).
        name: the agent's name in records.
    """

    uses_completion = True

    def __init__(self, resources: PolicyResources, act: ActFn, budget: int,
                 height_bins: int = 8, name: str = "learned"):
        self.name, self.act = name, act
        self.layout = ObservationLayout(resources.grid, resources.views,
                                        resources.config.k_pushes, budget, height_bins)
        super().__init__(resources)

    def _decide(self, belief, q, step, info, steps_left):
        steps_left = self.layout.budget - step if steps_left is None else steps_left
        offer = offer_actions(self, self.layout, belief, q, step, steps_left,
                              int(self.rng.integers(2**63)))
        observation = self.layout.observe(belief, offer.candidates, q, step)
        a = check_action(offer, self.layout, self.act(observation, offer.mask.copy()))
        return action_of(self, self.layout, offer, a, belief)


def make_learned_agent(spec: str, argument: str, config: EpisodeConfig,
                       budget: int) -> tuple[LearnedPolicy, CompletionModel]:
    """The learned agent of ``spec`` in the scenario ``config``, and its v_o."""
    from msdm_drake.gym.shelf_mapping_env import policy_resources

    resources = policy_resources(config)
    return (LearnedPolicy(resources, load_act(spec, argument), budget),
            resources.completion_model)
