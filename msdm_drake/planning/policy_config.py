"""The agents' decision parameters (paper Sec. II-G and III-B), loadable from YAML.

Load with ``msdm_drake.config_files.load_config(path, PolicyConfig)`` (i.e.
``pydrake.common.yaml.yaml_load_typed``); every key is optional, e.g.::

    gamma: 1.1
    k_pushes: 10
    push_sampler: {min_length: 0.05, max_length: 0.15}
    vpp_threshold: 0.6
    push_reset: {keep: 0.0, region: corridor, reach: 0.15}
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

from dataclasses import dataclass, field

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.map_completion import StopRule
from msdm_drake.planning.information_gain import DEFAULT_RAY_STRIDE
from msdm_drake.planning.push_reset import PushResetConfig
from msdm_drake.planning.push_sampler import PushSamplerConfig


@dataclass
class PushRules:
    """When the pushing agents (msdm, vpp) may push: the settings that gate a push, whatever
    its information gain. The defaults are the paper's but for ``max_moved_objects``.

    Attributes:
        views_after_push: the pushing agents push only while at least this many steps of
            the budget remain after the push (>= 1: a push is scored with the view after
            it, Eq. 3). After a push the map starts over, and v_o needs about 3 views to
            rebuild it (docs/research/pushes_and_the_map.md).
        max_moved_objects: the pushing agents keep only the sampled candidates whose planar
            rollout over the belief's objects (v_a's prior, :func:`~msdm_drake.learning.
            planar_rollout.rollout_push`) moves at most this many objects; 0: every
            candidate (the paper). Default 1: a push that shoves a row leaves a scene v_o
            maps worse, one that moves a single object costs the map little
            (``docs/research/pushes.md``, "Pushes that move one object").
        moved_object_margin: with ``max_moved_objects``, an object within this distance (m,
            rounded to whole voxels, counted in steps between edge-sharing columns) of a
            column that a moved object covers before or after the rollout counts as moved
            too: the plane keeps apart neighbours that the real push shoves. 0: only the
            objects the rollout moves.
        views_before_push: the pushing agents push only once this many distinct views have
            been taken since the episode's start or the last executed push (0: the paper):
            after one view the belief's objects, and so the rollout's count of the objects a
            push moves, are too rough.
        first_push_step: the pushing agents push only once this many steps of the episode
            have been taken (0: from the first; the authors' pipeline: 3).
        max_pushes: the pushing agents push only while fewer than this many pushes have been
            executed in the episode; 0: no limit (the paper).
        push_before_stop: when the map-completion stop (``policy.stop``) would end an
            episode in which no push was executed, ``msdm`` pushes once instead, if a push
            may be taken (``may_push``'s rules) and one is planned: its best push by
            Eq. (3), whatever the view pair's gain
            (:meth:`~msdm_drake.planning.policies.PolicyBase.last_push`);
            the episode then goes on and stops on completion again. False: the paper.
    """

    views_before_push: int = 0
    first_push_step: int = 0
    views_after_push: int = 3
    max_pushes: int = 0
    max_moved_objects: int = 1
    moved_object_margin: float = 0.0
    push_before_stop: bool = False

    def validate(self) -> None:
        """Raise :class:`MsdmError` unless every rule is in its range."""
        if self.views_after_push < 1:
            raise MsdmError(f"policy.push_rules: views_after_push must be >= 1, got "
                            f"{self.views_after_push}")
        if not 0.0 <= self.moved_object_margin <= 0.1:
            raise MsdmError(f"policy.push_rules: moved_object_margin must be in [0, 0.1] m, "
                            f"got {self.moved_object_margin}")
        for name in ("max_moved_objects", "views_before_push", "first_push_step", "max_pushes"):
            if getattr(self, name) < 0:
                raise MsdmError(f"policy.push_rules: {name} must be >= 0, got "
                                f"{getattr(self, name)}")


@dataclass
class PushGainConfig:
    """How a push's score, Eq. (3) ``max_v IG(v | predicted belief)``, is evaluated for the K
    candidates (:meth:`~msdm_drake.planning.msdm_policy.PushBranch.gains`). Every view on
    every predicted belief at ``ray_stride`` costs V x K view evaluations (234 x 10: 1.0 s at
    1 cm on one core); instead a screen ranks every view on every predicted belief with the
    rays of a coarser stride, and only each belief's best ``views`` of that ranking are
    evaluated at ``ray_stride``, the push's score being the best of those (the authors' push
    score uses coarser rays too: 16 px against their views' 8, on every 5th view).

    Attributes:
        screen_stride: ray stride of the screen, pixels (a multiple of ``ray_stride``, the
            coarser the cheaper: x2 is 1/4 of the rays); 0: no screen, every view is
            evaluated at ``ray_stride`` (the full enumeration).
        views: the views per predicted belief kept by the screen (the score is exact
            whenever the best view at ``ray_stride`` ranks among them on the screen; with
            ``views`` >= V it always is).
    """

    screen_stride: int = 0
    views: int = 8

    def validate(self, ray_stride: int) -> None:
        """Raise :class:`MsdmError` unless the screen is coarser than ``ray_stride`` rays."""
        if self.screen_stride and (self.screen_stride <= ray_stride
                                   or self.screen_stride % ray_stride):
            raise MsdmError(f"policy.push_ig: screen_stride must be 0 or a multiple of "
                            f"ray_stride ({ray_stride} px) above it, got {self.screen_stride}")
        if self.views < 1:
            raise MsdmError(f"policy.push_ig: views must be >= 1, got {self.views}")


@dataclass
class PolicyConfig:
    """How the agents decide (the agent names: :data:`~msdm_drake.planning.agents.AGENTS`).

    Attributes:
        gamma: the discount γ of equation (4): a view is taken when
            ``gamma * IG(v_t*, v_t+1*) > IG(v_θ* | predicted belief)`` (paper: 1.1).
        k_pushes: K, the number of push candidates sampled per decision (paper Sec. II-G).
        stop: when an episode stops on map completion (:class:`~msdm_drake.mapping.
            map_completion.StopRule`: semantic columns or confident voxels, threshold 95 %);
            see :func:`~msdm_drake.planning.policies.stop_reason`.
        ray_stride: information-gain ray stride, pixels (one ray per stride x stride block).
        device: torch device of the information-gain evaluations.
        lazy_planning: True (default): predict all K candidates with a straight-line
            gripper swept volume first, then motion-plan them best first, only while one
            could still beat the view pair, stopping at the first plan found; that one is
            predicted again with its planned swept volume (usually 0 or 1 plans a decision:
            one decision 0.7 s instead of 2.4 s at 1 cm). False (the paper's order): plan all
            K candidates, predict the planned ones with v_a, score them. Pushes are
            motion-planned with the resources' ``push_planner``; without one (tests and
            decision benchmarks only) they get the straight-line gripper swept volume and no
            plan, and a system cannot execute them.
        vpp_threshold: the vpp agent pushes once the best view's gain falls below this
            fraction of the largest best view gain of the episode so far.
        vpp_max_consecutive_pushes: pushes the vpp agent makes in a row before it must
            look again.
        push_sampler: push sampling parameters (paper Sec. II-F).
        push_reset: what the map keeps of v_a's prediction in the region an executed push
            disturbed (:mod:`~msdm_drake.planning.push_reset`; default: nothing of the
            whole map).
        push_rules: when the pushing agents (msdm, vpp) may push at all
            (:class:`PushRules`).
        push_ig: how the push score of Eq. (3) is evaluated (:class:`PushGainConfig`).
    """

    gamma: float = 1.1
    k_pushes: int = 10
    stop: StopRule = field(default_factory=StopRule)
    ray_stride: int = DEFAULT_RAY_STRIDE
    device: str = "cpu"
    lazy_planning: bool = True
    vpp_threshold: float = 0.6
    vpp_max_consecutive_pushes: int = 1
    push_sampler: PushSamplerConfig = field(default_factory=PushSamplerConfig)
    push_reset: PushResetConfig = field(default_factory=PushResetConfig)
    push_rules: PushRules = field(default_factory=PushRules)
    push_ig: PushGainConfig = field(default_factory=PushGainConfig)

    def validate(self) -> None:
        """Raise :class:`MsdmError` unless the parameters are consistent."""
        if not self.gamma > 0:
            raise MsdmError(f"policy: gamma must be positive, got {self.gamma}")
        if not 0 <= self.k_pushes <= 1000:
            raise MsdmError(f"policy: k_pushes must be in 0..1000, got {self.k_pushes}")
        self.stop.validate()
        if self.ray_stride < 1:
            raise MsdmError(f"policy: ray_stride must be >= 1 pixel, got {self.ray_stride}")
        if not 0.0 <= self.vpp_threshold <= 1.0:
            raise MsdmError(f"policy: vpp_threshold {self.vpp_threshold} is not in [0, 1]")
        if self.vpp_max_consecutive_pushes < 0:
            raise MsdmError(f"policy: vpp_max_consecutive_pushes must be >= 0, got "
                            f"{self.vpp_max_consecutive_pushes}")
        self.push_rules.validate()
        self.push_sampler.validate()
        self.push_reset.validate()
        self.push_ig.validate(self.ray_stride)
