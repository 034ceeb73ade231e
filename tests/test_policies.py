"""The agents (random, rmc, msm, msdm, vpp): view choice, Eqs. (2)-(4), pushes, memory."""

import numpy as np
import pytest
import torch
from pydrake.math import RigidTransform

from msdm_drake.config_files import load_config
from msdm_drake.errors import MsdmError
from msdm_drake.learning.push_model import PushModel
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.map_completion import StopRule
from msdm_drake.planning.actions import DecisionInfo, PolicyMemory, PushAction, ViewAction
from msdm_drake.planning.agents import AGENTS, make_policy
from msdm_drake.planning.msdm_policy import PushBranch, few_moved, straight_line_sweep
from msdm_drake.planning.policies import (
    PolicyConfig,
    PolicyResources,
    ViewGains,
    ViewMemory,
    stop_reason,
)
from msdm_drake.planning.policy_config import PushGainConfig, PushRules
from msdm_drake.planning.push_motion import PushPlanner
from msdm_drake.planning.push_reset import PushResetConfig, disturbed_columns
from msdm_drake.planning.push_sampler import PushCandidate
from msdm_drake.scene.robot import Q_HOME
from msdm_drake.scene.shelf import ShelfPlacement
from msdm_drake.scene.views import CandidateViews, ViewSetConfig, make_kinematic_model, view_specs

GRID = VoxelGrid(0.02)  # 40 x 20 x 20
#: Evidence of a (very) confident voxel: p = 1e-4 or 1 - 1e-4, entropy ~1e-3 nats.
E = 9999.0
#: An arm configuration at none of the views.
Q_AWAY = Q_HOME + 1.0
STAGES = {"view_ig", "push_sampling", "push_planning", "push_prediction", "push_ig", "total"}


def _views() -> CandidateViews:
    """The six default views at y = -0.3 m, z = 0.25 m (x from -0.3 to 0.3 m); S = W and
    made-up, distinct arm configurations."""
    specs = [s for s in view_specs(ViewSetConfig()) if s.name.endswith("_y-30_z+25")]
    q = Q_HOME + np.outer(np.arange(len(specs)), [0.3, 0, 0, 0, 0, 0])
    return CandidateViews(tuple(s.name for s in specs), q, tuple(s.X_SC for s in specs),
                          RigidTransform())


VIEWS = _views()


def wall_belief() -> Belief:
    """Known free everywhere, a confident wall across the shelf at y in [0.20, 0.22] m (full
    width and height) and unknown behind it: no view can see behind the wall."""
    b = Belief.prior(GRID)
    b.beta[:] = E
    b.alpha[:, 10, :], b.beta[:, 10, :] = E, 1.0
    b.beta[:, 11:, :] = 1.0
    return b


class RevealingModel:
    """Stand-in for v_a: every push removes the wall (it becomes known free), so the space
    behind it is visible in the predicted belief; ``reveal=False`` predicts no change."""

    voxel_size = GRID.voxel_size

    def __init__(self, reveal: bool = True):
        self.reveal = reveal
        self.batches: list[int] = []

    def predict_beliefs(self, belief, zetas):
        self.batches.append(len(zetas))
        out = []
        for z in zetas:
            assert z.swept.shape == GRID.shape and z.swept.any()
            b = belief.copy()
            if self.reveal:
                b.alpha[:, 10, :], b.beta[:, 10, :] = 1.0, E
            out.append(b)
        return out

    def predict_batch(self, belief, zetas):
        """``predict_beliefs`` with the change head's probabilities: the wall's voxels change
        (p = 1), nothing else does."""
        change = np.zeros(GRID.shape, np.float32)
        if self.reveal:
            change[:, 10, :] = 1.0
        return [(b, change) for b in self.predict_beliefs(belief, zetas)]


class FakePlanner:
    """Stand-in for PushPlanner: candidates with an even index in the order planned fail."""

    grid = GRID

    def __init__(self):
        self.planned = 0

    def plan_candidates(self, candidates, q_current):
        for c in candidates:
            ok = self.planned % 2 == 1
            self.planned += 1
            c.plan_ok, c.reason = ok, "" if ok else "made-up failure"
            if ok:
                c.swept = straight_line_sweep(GRID, c)
        return [c for c in candidates if c.plan_ok]


def resources(push_model=None, planner=None, **config) -> PolicyResources:
    """Resources of a policy whose PolicyConfig (and PushRules) fields are ``config``."""
    config.setdefault("ray_stride", 16)
    rules = {k: config.pop(k) for k in list(config) if k in PushRules.__dataclass_fields__}
    policy = PolicyConfig(**config, push_rules=PushRules(**rules))
    return PolicyResources.build(VIEWS, GRID, policy, push_model=push_model,
                                 push_planner=planner)


def decide(policy, belief, q=Q_AWAY, step=0, steps_left=None):
    info = DecisionInfo()
    return policy.decide(belief, q, step, info, steps_left), info


def test_make_policy_agents_and_errors():
    res = resources(push_model=RevealingModel())
    assert AGENTS == ("random", "rmc", "msm", "msdm", "vpp")
    flags = {name: make_policy(name, res).uses_completion for name in AGENTS}
    assert flags == {"random": False, "rmc": True, "msm": True, "msdm": True, "vpp": True}
    assert {name: make_policy(name, res).name for name in AGENTS} == {a: a for a in AGENTS}
    with pytest.raises(MsdmError, match="unknown agent"):
        make_policy("greedy", res)
    with pytest.raises(MsdmError, match="push model"):
        make_policy("msdm", resources())
    # Without a push planner the pushes are not motion-planned (tests, decision benchmarks).
    assert not res.plans_pushes and resources(planner=FakePlanner()).plans_pushes



def test_rays_are_cast_now_or_on_first_use():
    """The rays are those of the resources' views at the config's stride; ``cast_rays=False``
    (the Gymnasium environment) defers them to first use."""
    eager = resources()
    assert "rays" in vars(eager)
    lazy = PolicyResources.build(VIEWS, GRID, PolicyConfig(ray_stride=12), cast_rays=False)
    assert "rays" not in vars(lazy)
    assert (lazy.rays.num_views, lazy.rays.stride, lazy.rays.grid) == (len(VIEWS), 12, GRID)
    assert "rays" in vars(lazy)


def test_config_from_yaml_and_stop_reason(tmp_path):
    path = tmp_path / "policy.yaml"
    path.write_text("gamma: 1.3\nk_pushes: 4\npush_sampler: {max_length: 0.1}\n")
    config = load_config(path, PolicyConfig)
    assert (config.gamma, config.k_pushes, config.push_sampler.max_length) == (1.3, 4, 0.1)
    assert not hasattr(PolicyConfig(k_pushes=4).push_sampler, "k")  # K is k_pushes alone
    with pytest.raises(MsdmError, match="gamma"):
        PolicyConfig(gamma=0.0).validate()
    belief = wall_belief()
    assert stop_reason(belief, 5, 5) == "budget"
    assert stop_reason(belief, 1, 5) is None  # ~47 % of the voxels are unknown.
    voxels = PolicyConfig(stop=StopRule("voxels", 0.5))
    assert stop_reason(belief, 1, 5, voxels) == "completion"
    # A predicted (post-push) belief is never complete; the budget still ends the episode.
    assert stop_reason(belief, 1, 5, voxels, after_push=True) is None
    assert stop_reason(belief, 5, 5, after_push=True) == "budget"


def _run_views(policy, belief, n):
    """n decisions, the arm reaching each chosen view."""
    chosen, q = [], Q_AWAY
    for step in range(n):
        action, _ = decide(policy, belief, q, step)
        assert isinstance(action, ViewAction)
        policy.observe(action)
        chosen.append(action.view)
        q = VIEWS.q[action.view]
    return chosen


@pytest.mark.parametrize("agent", ["random", "rmc"])
def test_random_views_deterministic_and_distinct(agent):
    res, belief = resources(), Belief.prior(GRID)
    policy = make_policy(agent, res)
    policy.reset(3)
    first = _run_views(policy, belief, 10)
    policy.reset(3)
    assert _run_views(policy, belief, 10) == first
    assert sorted(first[:6]) == list(range(6))  # Every view once before any repeats...
    assert all(a != b for a, b in zip(first, first[1:]))  # ...and never the same twice.
    runs = set()
    for seed in range(6):
        policy.reset(seed)
        runs.add(tuple(_run_views(policy, belief, 6)))
    assert len(runs) > 1
    other = make_policy("random" if agent == "rmc" else "rmc", res)
    other.reset(3)
    assert _run_views(other, belief, 10) == first  # rmc = random's views, with v_o.


def test_best_pair_is_exact():
    rays = resources().rays
    p = np.random.default_rng(0).beta(0.4, 0.4, GRID.shape).astype(np.float32)
    gains = ViewGains.of(rays, p)
    pairs = rays.pair_information_gain(p).numpy().astype(float)
    np.testing.assert_allclose(gains.single, np.diag(pairs), rtol=1e-4)
    for available in (np.ones(6, bool), np.array([1, 0, 1, 1, 0, 1], bool)):
        a, b, gain = gains.best_pair(available)
        masked = np.where(np.outer(available, available) & ~np.eye(6, dtype=bool), pairs, -1)
        assert gain == pytest.approx(masked.max(), rel=1e-4)
        assert pairs[a, b] == pytest.approx(masked.max(), rel=1e-4)
        assert available[a] and available[b] and a != b and gains.single[a] >= gains.single[b]
    assert gains.best_pair(np.eye(6, dtype=bool)[2]) == (2, 2, gains.single[2])


def test_msm_looks_at_the_unknown_side_and_never_revisits():
    belief = Belief.prior(GRID)  # Known free right half (x > 0), unknown left half.
    belief.beta[20:] = E
    res = resources()
    policy = make_policy("msm", res)
    action, info = decide(policy, belief)
    single = res.rays.information_gain(belief).numpy()
    assert action.view == int(np.argmax(single))
    assert VIEWS.names[action.view].startswith("x-")
    assert action.gain == pytest.approx(single[action.view], rel=1e-4)
    assert info.values["view_pair_gain"] >= info.values["view_gain"]
    assert set(info.timings) == {"view_ig", "total"}
    policy.reset(0)
    chosen = _run_views(policy, belief, 8)
    assert sorted(chosen[:6]) == list(range(6))
    assert chosen[6] != chosen[5] and chosen[7] != chosen[6]


def test_msdm_pushes_when_only_a_push_reveals_space():
    model = RevealingModel()
    policy = make_policy("msdm", resources(push_model=model))
    policy.reset(0)
    action, info = decide(policy, wall_belief())
    assert isinstance(action, PushAction)
    v = info.values
    assert v["push_gain"] > v["gamma"] * v["view_pair_gain"]
    assert action.gain == v["push_gain"] and action.fallback_view == v["best_view"]
    # By default the map forgets everything after a push (push_reset).
    for field in (action.predicted.alpha, action.predicted.beta, action.predicted.sem):
        assert (field == 1.0).all()
    # With the corridor, the map takes v_a's belief (wall gone, known free) with the
    # disturbed region forgotten.
    corridor = PushResetConfig(region="corridor")
    model = RevealingModel()
    policy = make_policy("msdm", resources(push_model=model, push_reset=corridor))
    policy.reset(0)
    action, info = decide(policy, wall_belief())
    v = info.values
    region = disturbed_columns(GRID, action.candidate.start_S, action.candidate.end_S, corridor)
    assert region[:, 10].any() and not region[:, 10].all()
    assert action.predicted.alpha[:, 10].max() == 1.0
    assert (action.predicted.beta[:, 10][~region[:, 10]] == E).all()
    assert (action.predicted.alpha[region] == 1.0).all()
    assert (action.predicted.beta[region] == 1.0).all()
    assert action.candidate.swept is not None and v["push_candidates"] == 10
    assert model.batches == [10]  # One batch for all candidates.
    assert STAGES <= set(info.timings) and info.failed_pushes == []
    # Deterministic given the seed.
    policy.reset(0)
    again, _ = decide(policy, wall_belief())
    np.testing.assert_array_equal(again.candidate.start_S, action.candidate.start_S)
    np.testing.assert_array_equal(again.candidate.end_S, action.candidate.end_S)


def test_msdm_blends_v_a_s_prediction_through_the_change_head():
    """``push_reset.rule: blend``: the push is scored on, and the map after it is, the blend
    of the belief and v_a's prediction by the change probability: the wall (p = 1) takes the
    prediction (free), everything else keeps its evidence, nothing is forgotten."""
    blend = PushResetConfig(rule="blend")
    policy = make_policy("msdm", resources(push_model=RevealingModel(), push_reset=blend))
    policy.reset(0)
    action, info = decide(policy, wall_belief())
    assert isinstance(action, PushAction)
    pre = wall_belief()
    wall = action.predicted
    assert (wall.alpha[:, 10] == 1.0).all() and (wall.beta[:, 10] == E).all()
    for field in ("alpha", "beta"):
        kept = np.ones(GRID.shape[1], bool)
        kept[10] = False
        np.testing.assert_array_equal(getattr(action.predicted, field)[:, kept],
                                      getattr(pre, field)[:, kept])
    assert info.values["push_gain"] > 0.0


def test_the_push_score_screen_keeps_the_best_views():
    """``policy.push_ig``: with a coarse-ray screen, each predicted belief's score is the
    best of its screened views at the full stride, never above the full enumeration's; on
    these small cases (six views, random beliefs) three screened views give the full
    enumeration's scores, and with ``views`` >= V it is the full one."""
    rng = np.random.default_rng(3)
    beliefs = []
    for _ in range(6):
        b = Belief.prior(GRID)
        b.alpha[:] = rng.uniform(0.2, 5.0, GRID.shape)
        b.beta[:] = rng.uniform(0.2, 5.0, GRID.shape)
        beliefs.append(b)
    full = PushBranch(resources()).gains(beliefs, DecisionInfo(timings={"push_ig": 0.0}))
    for views in (2, 3, 6):
        branch = PushBranch(resources(push_ig=PushGainConfig(screen_stride=32, views=views)))
        info = DecisionInfo(timings={"push_ig": 0.0})
        screened = branch.gains(beliefs, info)
        assert (np.isfinite(screened).sum(axis=1) == min(views, 6)).all()
        kept = np.isfinite(screened)
        np.testing.assert_allclose(screened[kept], full[kept], rtol=1e-6)
        assert (screened.max(axis=1) <= full.max(axis=1) * (1 + 1e-6)).all()
        if views >= 3:
            np.testing.assert_allclose(screened.max(axis=1), full.max(axis=1), rtol=1e-6)
        assert np.argmax(screened) == np.argmax(full) and info.timings["push_ig"] > 0
    with pytest.raises(MsdmError, match="screen_stride must be 0 or a multiple"):
        resources(push_ig=PushGainConfig(screen_stride=20))
    with pytest.raises(MsdmError, match="views must be >= 1"):
        resources(push_ig=PushGainConfig(screen_stride=32, views=0))


@pytest.mark.parametrize("agent", ["msdm", "vpp"])
@pytest.mark.parametrize("views_after_push", [1, 3])
def test_no_push_without_views_after_it(agent, views_after_push):
    """A push needs ``views_after_push`` steps after it: with fewer left, the agents look."""
    policy = make_policy(agent, resources(push_model=RevealingModel(),
                                          views_after_push=views_after_push))
    if agent == "vpp":
        decide(policy, Belief.prior(GRID))  # Sets the reference gain; vpp then pushes.
    n = views_after_push
    for steps_left, kind in ((n, ViewAction), (n + 1, PushAction), (None, PushAction)):
        policy.view_memory.reset()
        action, info = decide(policy, wall_belief(), Q_AWAY, 1, steps_left)
        assert isinstance(action, kind), steps_left
    policy.view_memory.reset()
    action, info = decide(policy, wall_belief(), Q_AWAY, 1, n)
    assert "push_candidates" not in info.values  # Nothing sampled.


@pytest.mark.parametrize("agent", ["msdm", "vpp"])
@pytest.mark.parametrize("max_pushes, after_a_push", [(1, ViewAction), (0, PushAction)])
def test_max_pushes_limits_the_executed_pushes(agent, max_pushes, after_a_push):
    """With ``max_pushes`` 1 the agents push once, then look (0: no limit); a push that was
    not executed does not count."""
    policy = make_policy(agent, resources(push_model=RevealingModel(), max_pushes=max_pushes,
                                          vpp_max_consecutive_pushes=2))
    if agent == "vpp":
        decide(policy, Belief.prior(GRID))  # Sets the reference gain; vpp then pushes.
    policy.view_memory.reset()
    first, _ = decide(policy, wall_belief(), Q_AWAY, 1)
    assert isinstance(first, PushAction)
    policy.observe(ViewAction(first.fallback_view))  # Not executed: fell back.
    assert policy.view_memory.pushes_executed == 0
    policy.view_memory.record(ViewAction(0))  # Another view, so that vpp may push again.
    second, _ = decide(policy, wall_belief(), Q_AWAY, 2)
    assert isinstance(second, PushAction)
    policy.observe(second)  # That push was executed.
    then, info = decide(policy, wall_belief(), Q_AWAY, 3)
    assert isinstance(then, after_a_push) and policy.view_memory.pushes_executed == 1
    assert ("push_candidates" in info.values) == (max_pushes == 0)
    with pytest.raises(MsdmError, match="max_pushes"):
        PushRules(max_pushes=-1).validate()


def _action_kinds(agent: str, steps, **rules) -> list[type]:
    """The action types ``agent`` (with push ``rules``) takes on the wall belief at
    ``steps``, each action executed."""
    policy = make_policy(agent, resources(push_model=RevealingModel(),
                                          vpp_max_consecutive_pushes=2, **rules))
    if agent == "vpp":
        decide(policy, Belief.prior(GRID))  # Sets the reference gain; vpp then pushes.
    policy.view_memory.reset()
    kinds = []
    for step in steps:
        action, _ = decide(policy, wall_belief(), Q_AWAY, step)
        policy.observe(action)
        kinds.append(type(action))
    return kinds


@pytest.mark.parametrize("agent", ["msdm", "vpp"])
def test_views_before_push(agent):
    """With ``views_before_push`` 2 the agents look twice before a push, since the start and
    since the last executed push."""
    kinds = _action_kinds(agent, range(1, 7), views_before_push=2)
    assert kinds == [ViewAction, ViewAction, PushAction, ViewAction, ViewAction, PushAction]
    with pytest.raises(MsdmError, match="views_before_push"):
        PushRules(views_before_push=-1).validate()


@pytest.mark.parametrize("agent", ["msdm", "vpp"])
def test_first_push_step(agent):
    """With ``first_push_step`` 3 (the authors') no push before the episode's fourth step;
    with ``views_before_push`` 1 a view follows every push."""
    kinds = _action_kinds(agent, range(6), first_push_step=3, views_before_push=1)
    assert kinds == [ViewAction, ViewAction, ViewAction, PushAction, ViewAction, PushAction]
    with pytest.raises(MsdmError, match="first_push_step"):
        PushRules(first_push_step=-1).validate()


def test_last_push_takes_the_best_push_whatever_the_views_gain():
    """``last_push``: asked (the planner asks with ``push_before_stop``), msdm gives its best
    push even where Eq. (4) takes the view; never after an executed push, never msm."""
    config = dict(push_model=RevealingModel(), gamma=1e6)
    policy = make_policy("msdm", resources(**config))
    policy.reset(0)
    assert isinstance(decide(policy, wall_belief())[0], ViewAction)  # Eq. (4): the view
    policy.reset(0)
    info = DecisionInfo()
    push = policy.last_push(wall_belief(), Q_AWAY, 1, info)
    assert isinstance(push, PushAction) and info.values["gamma"] == 0.0
    assert info.values["push_gain"] > 0 and "total" in info.timings
    policy.observe(push)
    assert policy.last_push(wall_belief(), Q_AWAY, 2, DecisionInfo()) is None  # pushed already
    msm = make_policy("msm", resources(**config))
    msm.reset(0)
    assert msm.last_push(wall_belief(), Q_AWAY, 1, DecisionInfo()) is None


def test_views_after_push_must_be_positive():
    with pytest.raises(MsdmError, match="views_after_push"):
        PushRules(views_after_push=0).validate()


def test_max_moved_objects_drops_the_pushes_that_shove_a_row():
    belief = Belief.prior(GRID)
    belief.beta[:] = 20.0                                  # free around the boxes
    for i0, i1, j0, j1, cls in ((18, 22, 8, 11, 3), (18, 22, 11, 14, 5), (30, 33, 8, 11, 5)):
        belief.alpha[i0:i1, j0:j1, :6], belief.beta[i0:i1, j0:j1, :6] = 50.0, 1.0
        belief.sem[i0:i1, j0:j1, cls] = 50.0
    row = PushCandidate.between([0.01, 0.09, 0.05], [0.01, 0.21, 0.05])     # box 1 into box 2
    single = PushCandidate.between([0.23, 0.09, 0.05], [0.23, 0.21, 0.05])  # box 3 alone
    empty = PushCandidate.between([-0.2, 0.05, 0.05], [-0.2, 0.15, 0.05])   # meets nothing
    kept = few_moved(belief, [row, single, empty], 1, GRID)
    assert [id(c) for c in kept] == [id(single), id(empty)]
    # v_a's planar prior reuses the filter's rollouts.
    assert single.prior_motion.displacement[30:33, 8:16].any()
    assert not empty.prior_motion.displacement.any() and empty.prior_motion.known.all()
    assert len(few_moved(belief, [row, single, empty], 2, GRID)) == 3
    with pytest.raises(MsdmError, match="max_moved_objects"):
        PushRules(max_moved_objects=-1).validate()


def test_moved_object_margin_counts_the_neighbours_of_a_moved_object():
    """A box 4 cm beside the pushed one (2 cm voxels): the rollout moves only the pushed box,
    but within a 6 cm margin the neighbour counts as moved too; 2 cm does not reach it."""
    belief = Belief.prior(GRID)
    belief.beta[:] = 20.0
    for i0, i1, cls in ((18, 22, 3), (24, 28, 5)):         # 2 free columns (4 cm) between
        belief.alpha[i0:i1, 8:11, :6], belief.beta[i0:i1, 8:11, :6] = 50.0, 1.0
        belief.sem[i0:i1, 8:11, cls] = 50.0
    push = PushCandidate.between([0.01, 0.09, 0.05], [0.01, 0.21, 0.05])  # the first box only
    assert few_moved(belief, [push], 1, GRID, margin=0.02) == [push]
    assert few_moved(belief, [push], 1, GRID, margin=0.06) == []
    assert few_moved(belief, [push], 2, GRID, margin=0.06) == [push]
    with pytest.raises(MsdmError, match="moved_object_margin"):
        PushRules(moved_object_margin=-0.01).validate()


def test_msdm_views_when_a_view_pays_more():
    belief = wall_belief()
    belief.beta[:, :10, 6:] = 1.0  # Unknown in front of the wall, above the push band.
    action, info = decide(make_policy("msdm", resources(push_model=RevealingModel())), belief)
    assert isinstance(action, ViewAction)
    assert info.values["push_candidates"] == 10  # Pushes were there, and lost.
    assert info.values["push_gain"] < info.values["gamma"] * info.values["view_pair_gain"]
    # With no change predicted a push can never beat the pair (gamma > 1).
    action, _ = decide(make_policy("msdm", resources(push_model=RevealingModel(False))),
                       wall_belief())
    assert isinstance(action, ViewAction)


def test_gamma_moves_the_boundary():
    _, info = decide(make_policy("msdm", resources(push_model=RevealingModel())), wall_belief())
    boundary = info.values["push_gain"] / info.values["view_pair_gain"]
    for factor, kind in ((1.01, ViewAction), (0.99, PushAction)):
        policy = make_policy("msdm", resources(push_model=RevealingModel(),
                                               gamma=boundary * factor))
        action, _ = decide(policy, wall_belief())
        assert isinstance(action, kind)


def test_failed_push_plans_are_reported():
    planner = PushPlanner(make_kinematic_model(ShelfPlacement()), grid=GRID)
    policy = make_policy("msdm", resources(push_model=RevealingModel(), planner=planner,
                                           k_pushes=3))
    q_collision = Q_HOME + [0, 0, 0.7, 0, 0, 0]  # Forearm into the upper arm.
    action, info = decide(policy, wall_belief(), q_collision)
    assert isinstance(action, ViewAction)
    assert len(info.failed_pushes) == 3 and info.values["push_planned"] == 0
    assert all("current configuration in collision" in r for r in info.failed_pushes)


def test_lazy_planning_plans_best_first():
    planner = FakePlanner()
    policy = make_policy("msdm", resources(push_model=RevealingModel(), planner=planner,
                                           lazy_planning=True))
    action, info = decide(policy, wall_belief())
    assert isinstance(action, PushAction) and action.candidate.plan_ok
    assert planner.planned == 2 and info.failed_pushes == ["push 0: made-up failure"]
    assert info.values["push_planned"] == 1
    # When the views win on the estimates, nothing is planned at all.
    planner = FakePlanner()
    policy = make_policy("msdm", resources(push_model=RevealingModel(False), planner=planner,
                                           lazy_planning=True))
    action, info = decide(policy, wall_belief())
    assert isinstance(action, ViewAction) and planner.planned == 0


def test_memory_follows_executed_actions():
    memory = ViewMemory(len(VIEWS))
    assert memory.current is None and memory.available().all()
    memory.observe(ViewAction(2))
    assert memory.current == 2 and not memory.available()[2]
    memory.observe(ViewAction(4))
    assert memory.spent == {2, 4} and memory.current == 4
    push = PushAction(candidate=None, predicted=None, fallback_view=1)
    memory.record(push)
    memory.observe(ViewAction(push.fallback_view))  # Not executed; its fallback view was.
    assert memory.spent == {1, 2, 4} and memory.pushes_in_a_row == 1
    assert memory.pushes_executed == 0
    memory.record(push)
    memory.observe(push)  # Executed: the scene changed, every view is worth a look.
    assert memory.spent == set() and memory.available().all()
    assert memory.pushes_executed == 1 and memory.current is None
    memory.record(ViewAction(2))
    assert memory.pushes_in_a_row == 0
    with pytest.raises(MsdmError, match="executed view 99 does not exist"):
        memory.observe(ViewAction(99))


def test_vpp_switches_to_a_heuristic_push_then_looks_again():
    policy = make_policy("vpp", resources(push_model=RevealingModel()))
    first, info = decide(policy, Belief.prior(GRID))
    assert isinstance(first, ViewAction)
    policy.observe(first)
    reference = info.values["reference_gain"]
    push, info = decide(policy, wall_belief(), VIEWS.q[first.view], 1)
    assert info.values["reference_gain"] == reference    # the largest gain so far
    assert isinstance(push, PushAction) and info.values["view_gain"] < 0.6 * reference
    assert info.values["push_score"] > 0 and push.fallback_view != first.view
    assert push.gain == pytest.approx(info.values["push_gain"])
    policy.observe(push)
    after, _ = decide(policy, wall_belief(), Q_AWAY, 2)
    assert isinstance(after, ViewAction)  # One push in a row at most (default).


def test_msdm_with_a_real_push_model():
    torch.manual_seed(0)
    model = PushModel.create(GRID, base_channels=4, levels=2)
    policy = make_policy("msdm", resources(push_model=model, k_pushes=4))
    action, info = decide(policy, wall_belief())
    assert isinstance(action, (ViewAction, PushAction))
    assert info.values["push_planned"] == 4 and info.timings["push_prediction"] > 0
    assert np.isfinite(info.values["push_gain"])


def _steps(policy, beliefs, first_step):
    """Decides on each belief in turn and observes the action as executed; the actions as
    comparable keys (a view index, or a push's start, end and fallback view)."""
    keys = []
    for step, belief in enumerate(beliefs, first_step):
        action, _ = decide(policy, belief, Q_AWAY, step)
        policy.observe(action)
        if isinstance(action, PushAction):
            keys.append(("push", tuple(action.candidate.start_S), tuple(action.candidate.end_S),
                         action.fallback_view))
        else:
            keys.append(("view", action.view))
    return keys


@pytest.mark.parametrize("agent", ["random", "msm", "vpp", "msdm"])
def test_memory_snapshot_restores_the_decisions(agent):
    """A snapshot taken mid-episode, restored into a fresh policy of the same kind and into
    the original, gives the same next actions and the same memory afterwards."""
    res = resources(push_model=RevealingModel())
    policy = make_policy(agent, res)
    policy.reset(7)
    half_known = Belief.prior(GRID)
    half_known.beta[20:] = E
    _steps(policy, [Belief.prior(GRID), half_known], 0)
    snapshot = policy.memory()
    assert isinstance(snapshot, PolicyMemory) and snapshot.seed == 7
    assert len(snapshot.spent) == 2 and snapshot.current in snapshot.spent
    if agent == "vpp":
        assert [name for name, _ in snapshot.extra] == ["reference_gain"]
        assert dict(snapshot.extra)["reference_gain"] > 0
    else:
        assert snapshot.extra == ()
    later = [wall_belief(), wall_belief()]
    first = _steps(policy, later, 2)
    after = policy.memory()
    assert after != snapshot
    if agent in ("vpp", "msdm"):
        assert first[0][0] == "push" and after.pushes_executed >= 1  # pushes restored too
    fresh = make_policy(agent, res)  # reset with seed 0
    fresh.restore(snapshot)
    assert fresh.memory() == snapshot
    assert _steps(fresh, later, 2) == first and fresh.memory() == after
    policy.restore(snapshot)
    assert policy.memory() == snapshot
    assert _steps(policy, later, 2) == first and policy.memory() == after


def test_memory_snapshots_are_values_and_must_fit():
    res = resources(push_model=RevealingModel())
    policy = make_policy("random", res)
    policy.reset(3)
    snapshot = policy.memory()
    assert snapshot.rng_state is not policy.memory().rng_state  # a copy, not the generator's
    _run_views(policy, Belief.prior(GRID), 2)
    assert policy.memory() != snapshot  # the snapshot did not follow the policy
    vpp = make_policy("vpp", res)
    with pytest.raises(MsdmError, match="policy memory"):
        vpp.restore(snapshot)  # no reference gain
    with pytest.raises(MsdmError, match="policy memory"):
        policy.restore(vpp.memory())  # random keeps no reference gain
    bad = PolicyMemory(3, snapshot.rng_state, frozenset({99}), None, 0, 0)
    with pytest.raises(MsdmError, match="view 99 does not exist"):
        policy.restore(bad)
