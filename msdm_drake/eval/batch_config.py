"""Evaluation batch configs (``msdm evaluate --config FILE``) and the episodes they name.

A batch config is a YAML file of :class:`BatchConfig` (``pydrake.common.yaml.yaml_load_typed``
through :func:`~msdm_drake.config_files.load_config`; every key but ``scene_sets`` and
``agents`` is optional)::

    results: experiments/results/fig3.jsonl   # JSON lines, one per episode (--out overrides)
    scenario_file: ""           # file of named scenarios (default: the package's)
    scenario_name: default      # the episode scenario (--scenario-name overrides)
    kinematic_views: true       # fast view-to-view moves (pushes stay simulated)
    voxel_size: null                          # override the scenario's voxel size, m
    budgets: [5, 10]
    derive_budgets: true        # run the largest budget only, smaller ones = its first steps
    repeats: 4                  # seeds per scene for the stochastic agents (random, rmc)
    seed: 0                     # episode seeds are seed, seed + 1, ..., seed + repeats - 1
    save_beliefs: false         # keep each episode's final belief (.npz) beside the results
    scene_sets:
      - name: random
        random: {first_seed: 1000000, count: 100}   # sampled + settled scenes, by seed
      - name: handcrafted
        folder: experiments/scenes/handcrafted      # every *.yaml scene file in the folder
    agents:
      - name: random
      - name: msm
      - name: msm_plain                             # a variant: another name, overrides
        agent: msm
        completion_weights: models/completion_plain.pt
      - name: msdm_blend                            # a variant in another scenario
        agent: msdm
        scenario_name: my_blend_variant
      - name: ppo                                   # a learned policy (docs/gym.md)
        learned_policy: examples/train_ppo.py:load_policy
        learned_policy_argument: runs/ppo/policy.zip

**Scene sets.** ``random``: scenes sampled by :func:`~msdm_drake.scene.settle.
sample_settled_scene` of ``kind`` (``random`` or ``structured``) for the seeds
``first_seed .. first_seed + count - 1`` (named ``<kind>_<seed>``; the training data used
seeds 0-399 and the held-out maps 500000+, so the default evaluation seeds start at
1000000), optionally with a fixed number of ``objects``. ``folder``: every ``*.yaml`` file of
a folder, sorted by file name (``limit``: the first N only); a scene is named by its ``name``
or else its file stem. ``files``: a list of scene files. Scene names must be unique across
the sets (an episode is identified by scene name, agent name, budget and seed).

**Agents.** ``name`` is what the results and the report call the agent; ``agent`` the policy
it runs (``random``, ``rmc``, ``msm``, ``msdm``, ``vpp``; default: ``name``);
``scenario_name`` runs it in another scenario of the batch's scenario file (paired with the
others on the same scenes and seeds: how a study compares settings; default: the batch's);
``completion_weights`` / ``push_weights`` replace the scenario's weights files;
``repeats`` replaces the batch's repeats (default: ``repeats`` for the stochastic agents
:data:`STOCHASTIC_AGENTS`, 1 for the others, as in the paper). ``learned_policy``
(``FILE.py:FUNCTION`` or ``module:FUNCTION``, with ``learned_policy_argument``) runs a policy
learned in the Gymnasium environment instead (its policy is ``learned``: the environment's
observations and actions, msdm's models; :mod:`msdm_drake.gym.learned_policy`; needs the
``gym`` extra).

**Budgets.** With ``derive_budgets`` (default) each (scene, agent, seed) runs once at the
largest budget and every smaller budget's record is read from that episode's first steps
(:func:`~msdm_drake.eval.batch.derive_record`). This is exact because the budget enters a
decision only through the ``steps_left`` of ``Policy.decide`` (and of ``Policy.last_push``,
with ``push_before_stop``), and only to rule out a push when ``views_after_push`` or fewer
actions are left (``PolicyConfig``); the stopping rule
(``stop_reason``: budget first, then completion) does the rest. So a budget-5 episode is the
budget-10 episode stopped after step 5 unless the latter pushed within steps 3-5 (with the
default ``views_after_push: 3``); such a record is run on its own
(:func:`~msdm_drake.eval.batch.derivable`). ``tests/test_batch.py`` checks it (budget 2
vs the first two steps of budget 3, for every agent), so every agent's smaller budgets are
derived.

Paths (scene folders, weights, the scenario) are looked up in the working directory, then in
the source checkout (:func:`~msdm_drake.eval.episode.locate`); ``results`` is relative to the
working directory.
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

import dataclasses
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import List, Optional

from msdm_drake.config_files import load_config
from msdm_drake.errors import MsdmError
from msdm_drake.planning.agents import AGENTS
from msdm_drake.scene.sampler import MAX_REQUESTED_OBJECTS, SCENE_KINDS
from msdm_drake.scene.scene_file import load_scene
from msdm_drake.systems.episode_diagram import EpisodeConfig, load_episode_config

#: Agents whose choices are random (repeated ``repeats`` times per scene, paper Sec. III-C).
STOCHASTIC_AGENTS = frozenset({"random", "rmc"})
#: Largest budget, repeats and random-scene count a batch may ask for (a typo such as
#: ``count: 1000000000`` is refused instead of planning for hours).
MAX_BUDGET = 1000
MAX_REPEATS = 1000
MAX_RANDOM_SCENES = 100_000
#: Agent names: used in file names.
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


@dataclass
class RandomScenes:
    """Sampled and settled scenes ``<kind>_<seed>`` for ``count`` seeds from ``first_seed``."""

    first_seed: int = 1000000
    count: int = 1
    kind: str = "random"
    objects: Optional[int] = None


@dataclass
class SceneSet:
    """A named set of scenes: exactly one of ``random``, ``folder`` and ``files``."""

    name: str = ""
    random: Optional[RandomScenes] = None
    folder: str = ""
    files: List[str] = field(default_factory=list)
    limit: Optional[int] = None


@dataclass
class AgentEntry:
    """An agent of the batch: a name, the policy it runs and its overrides."""

    name: str = ""
    agent: str = ""
    scenario_name: str = ""
    completion_weights: str = ""
    push_weights: str = ""
    repeats: Optional[int] = None
    learned_policy: str = ""
    learned_policy_argument: str = ""

    @property
    def policy(self) -> str:
        return "learned" if self.learned_policy else (self.agent or self.name)


@dataclass
class BatchConfig:
    """An evaluation batch (see the module docstring)."""

    results: str = ""
    scenario_file: str = ""
    scenario_name: str = "default"
    kinematic_views: bool = True
    voxel_size: Optional[float] = None
    budgets: List[int] = field(default_factory=lambda: [5, 10])
    derive_budgets: bool = True
    repeats: int = 4
    seed: int = 0
    save_beliefs: bool = False
    scene_sets: List[SceneSet] = field(default_factory=list)
    agents: List[AgentEntry] = field(default_factory=list)


@dataclass(frozen=True)
class SceneRef:
    """One scene of a set: a file, or a sampled scene (``kind``, ``seed``, ``objects``)."""

    scene_set: str
    name: str
    file: str | None = None
    kind: str | None = None
    seed: int | None = None
    objects: int | None = None


@dataclass
class ResolvedAgent:
    """An agent with its episode scenario (weights overrides applied) and its model files;
    ``scenario_name`` is empty when that scenario is the batch's."""

    name: str
    policy: str
    repeats: int
    episode_config: EpisodeConfig
    models: dict  # kind -> {"weights": path, "sha256": ..., "evidential": ...}
    scenario_name: str = ""
    learned_policy: tuple[str, str] | None = None  # (spec, argument) of a learned policy


@dataclass
class Batch:
    """A loaded, checked batch config: its scenes and agents resolved."""

    config: BatchConfig
    source: str
    results: Path
    episode_config: EpisodeConfig
    scenes: list[SceneRef]
    agents: list[ResolvedAgent]

    def seeds(self, agent: ResolvedAgent) -> list[int]:
        return [self.config.seed + r for r in range(agent.repeats)]

    @property
    def budgets(self) -> list[int]:
        return sorted(set(self.config.budgets))

    def derives(self, agent: ResolvedAgent) -> bool:
        """True when the agent's smaller budgets are read from its largest-budget episode."""
        return self.config.derive_budgets

    def episode_count(self) -> int:
        """Records the batch produces (scenes x agents x seeds x budgets)."""
        return sum(len(self.scenes) * len(self.seeds(a)) * len(self.budgets) for a in self.agents)

    def describe(self) -> dict:
        """A JSON-ready summary (the batch meta file, ``--dry-run``)."""
        sets: dict[str, int] = {}
        for s in self.scenes:
            sets[s.scene_set] = sets.get(s.scene_set, 0) + 1
        return {"config": self.source, "results": str(self.results),
                "scenario": {"file": self.config.scenario_file or "(the package's)",
                             "name": self.config.scenario_name},
                "kinematic_views": self.config.kinematic_views, "scene_sets": sets,
                "agents": {a.name: {"policy": a.policy, "seeds": self.seeds(a),
                                    "models": a.models} for a in self.agents},
                "budgets": self.budgets, "derive_budgets": self.config.derive_budgets,
                "records": self.episode_count()}


def _locate(path: str, what: str) -> Path:
    from msdm_drake.eval.episode import locate

    return locate(path, what)


def _model_info(path: Path) -> dict:
    """Weights path, and the sha256 and evidential flag of its model card (when readable)."""
    info = {"weights": str(path), "sha256": None, "evidential": None}
    card = path.with_suffix(".json")
    try:
        data = json.loads(card.read_text())
        info["sha256"] = data.get("sha256")
        info["evidential"] = data.get("config", {}).get("evidential")
    except (OSError, ValueError, AttributeError):
        pass
    return info


def _scene_refs(s: SceneSet, where: str) -> list[SceneRef]:
    kinds = [k for k, on in (("random", s.random is not None), ("folder", bool(s.folder)),
                             ("files", bool(s.files))) if on]
    if len(kinds) != 1:
        raise MsdmError(f"{where}: give exactly one of random, folder or files"
                        f"{' (got ' + ', '.join(kinds) + ')' if kinds else ''}")
    if s.limit is not None and s.limit < 1:
        raise MsdmError(f"{where}: limit must be >= 1, got {s.limit}")
    if s.random is not None:
        r = s.random
        if r.kind not in SCENE_KINDS:
            raise MsdmError(f"{where}: random.kind {r.kind!r} is not one of "
                            f"{', '.join(SCENE_KINDS)}")
        if not 1 <= r.count <= MAX_RANDOM_SCENES or r.first_seed < 0:
            raise MsdmError(f"{where}: random needs count in 1..{MAX_RANDOM_SCENES} and "
                            f"first_seed >= 0, got count {r.count}, first_seed {r.first_seed}")
        if r.objects is not None and not 1 <= r.objects <= MAX_REQUESTED_OBJECTS:
            raise MsdmError(f"{where}: random.objects must be in 1..{MAX_REQUESTED_OBJECTS}, "
                            f"got {r.objects}")
        count = r.count if s.limit is None else min(r.count, s.limit)
        return [SceneRef(s.name, f"{r.kind}_{seed}", kind=r.kind, seed=seed, objects=r.objects)
                for seed in range(r.first_seed, r.first_seed + count)]
    if s.folder:
        folder = _locate(s.folder, f"{where}: scene folder")
        if not folder.is_dir():
            raise MsdmError(f"{where}: scene folder {folder} is not a folder")
        files = sorted(folder.glob("*.yaml"))
        if not files:
            raise MsdmError(f"{where}: scene folder {folder} holds no *.yaml scene files")
    else:
        files = [_locate(f, f"{where}: scene file") for f in s.files]
    files = files if s.limit is None else files[:s.limit]
    refs = []
    for f in files:
        scene = load_scene(f)  # A bad scene file is a config error, before anything runs.
        refs.append(SceneRef(s.name, scene.name or f.stem, file=str(f.resolve())))
    return refs


def _resolve_agent(entry: AgentEntry, where: str, base: EpisodeConfig, repeats: int,
                   scenario_of) -> ResolvedAgent:
    from msdm_drake.eval.episode import model_files

    if not entry.name or not _NAME.match(entry.name):
        raise MsdmError(f"{where}: name must be letters, digits, '_', '.' or '-', got "
                        f"{entry.name!r}")
    if entry.learned_policy and entry.agent:
        raise MsdmError(f"{where} ({entry.name}): give agent or learned_policy, not both")
    if entry.policy not in AGENTS and not entry.learned_policy:
        raise MsdmError(f"{where}: unknown agent {entry.policy!r}; expected one of "
                        f"{', '.join(AGENTS)} (or give agent: for a variant)")
    if entry.repeats is not None and not 1 <= entry.repeats <= MAX_REPEATS:
        raise MsdmError(f"{where}: repeats must be in 1..{MAX_REPEATS}, got {entry.repeats}")
    if entry.scenario_name:
        try:
            base = scenario_of(entry.scenario_name)
        except MsdmError as e:
            raise MsdmError(f"{where} ({entry.name}): scenario: {e}") from None
    config = dataclasses.replace(base)
    if entry.completion_weights:
        config.completion_weights = entry.completion_weights
    if entry.push_weights:
        config.push_weights = entry.push_weights
    try:  # Missing weights or a bad learned policy: fail before any episode.
        files = model_files("msdm" if entry.learned_policy else entry.policy, config)
        learned = _learned(entry)
    except MsdmError as e:
        raise MsdmError(f"{where} ({entry.name}): {e}") from None
    config.completion_weights = str(files.get("completion", config.completion_weights))
    config.push_weights = str(files.get("push", config.push_weights))
    if entry.repeats is not None:
        n = entry.repeats
    else:
        n = repeats if entry.policy in STOCHASTIC_AGENTS else 1
    models = {kind: _model_info(Path(path)) for kind, path in files.items()}
    if learned is not None:
        from msdm_drake.gym.learned_policy import learned_policy_info

        models["learned"] = learned_policy_info(*learned)
    return ResolvedAgent(entry.name, entry.policy, n, config, models, entry.scenario_name,
                         learned)


def _learned(entry: AgentEntry) -> tuple[str, str] | None:
    """``(spec, argument)`` of the entry's learned policy, loaded once to check it."""
    if not entry.learned_policy:
        return None
    try:
        from msdm_drake.gym.learned_policy import load_act
    except ImportError as error:
        raise MsdmError(f"learned_policy needs the gym extra (pip install -e \".[gym]\"): "
                        f"{error}") from None
    load_act(entry.learned_policy, entry.learned_policy_argument)
    return entry.learned_policy, entry.learned_policy_argument


def load_batch(path: str | Path, results: str | Path | None = None,
               scenario_file: str | Path | None = None,
               scenario_name: str | None = None) -> Batch:
    """Reads and checks a batch config; ``results``, ``scenario_file`` and ``scenario_name``
    replace its ``results``, ``scenario_file`` and ``scenario_name``.

    Raises:
        MsdmError: a one-line message naming the file and the problem (unknown keys, no
            scene sets or agents, duplicate names, unknown agents, missing folders, scene
            files or weights, bad budgets or repeats).
    """
    path = Path(path)
    config = load_config(path, BatchConfig, defaults=BatchConfig())
    where = str(path)
    out = str(results) if results else config.results
    if not out:
        raise MsdmError(f"{where}: no results file (set results: or pass --out)")
    if not config.budgets or any(not 1 <= b <= MAX_BUDGET for b in config.budgets):
        raise MsdmError(f"{where}: budgets must be a non-empty list of integers in "
                        f"1..{MAX_BUDGET}, got {config.budgets}")
    if not 1 <= config.repeats <= MAX_REPEATS:
        raise MsdmError(f"{where}: repeats must be in 1..{MAX_REPEATS}, got {config.repeats}")
    if config.seed < 0:
        raise MsdmError(f"{where}: seed must be >= 0, got {config.seed}")
    if not config.scene_sets:
        raise MsdmError(f"{where}: no scene_sets")
    if not config.agents:
        raise MsdmError(f"{where}: no agents")
    if scenario_file:
        config.scenario_file = str(scenario_file)
    if scenario_name:
        config.scenario_name = str(scenario_name)
    try:
        scenario_file = (_locate(config.scenario_file, "scenario file")
                         if config.scenario_file else None)
    except MsdmError as e:
        raise MsdmError(f"{where}: scenario: {e}") from None

    def scenario_of(name: str) -> EpisodeConfig:
        scenario = load_episode_config(scenario_file, name)
        if config.voxel_size is not None:
            scenario.voxel_size = float(config.voxel_size)
        scenario.validate()
        return scenario

    try:
        base = scenario_of(config.scenario_name)
    except MsdmError as e:
        raise MsdmError(f"{where}: scenario: {e}") from None

    scenes: list[SceneRef] = []
    set_names = set()
    for i, s in enumerate(config.scene_sets):
        here = f"{where}: scene_sets[{i}]"
        if not s.name or not _NAME.match(s.name):
            raise MsdmError(f"{here}: name must be letters, digits, '_', '.' or '-', got "
                            f"{s.name!r}")
        if s.name in set_names:
            raise MsdmError(f"{here}: duplicate scene set name {s.name!r}")
        set_names.add(s.name)
        try:
            scenes.extend(_scene_refs(s, f"{here} ({s.name})"))
        except MsdmError as e:
            message = str(e)
            raise MsdmError(message if message.startswith(here) else f"{here}: {message}") \
                from None
    seen: dict[str, str] = {}
    for ref in scenes:
        if ref.name in seen:
            raise MsdmError(f"{where}: scene name {ref.name!r} appears twice (sets "
                            f"{seen[ref.name]} and {ref.scene_set}); names must be unique")
        seen[ref.name] = ref.scene_set

    agents: list[ResolvedAgent] = []
    for i, entry in enumerate(config.agents):
        agent = _resolve_agent(entry, f"{where}: agents[{i}]", base, config.repeats,
                               scenario_of)
        if any(a.name == agent.name for a in agents):
            raise MsdmError(f"{where}: agents[{i}]: duplicate agent name {agent.name!r}")
        agents.append(agent)
    return Batch(config, str(path), Path(out), base, scenes, agents)
