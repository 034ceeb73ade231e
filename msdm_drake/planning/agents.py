"""The registry of the agents of the paper's experiments (Sec. III-B): their names and
:func:`make_policy`.

=========  ====================================================  =========================
agent      decision                                              policy
=========  ====================================================  =========================
random     a uniformly random view not visited yet (naive map)   :class:`RandomPolicy`
rmc        the same random views, with map completion v_o        :class:`RandomPolicy`
msm        views only: the first view of the best pair, Eq. (2)  :class:`MsmPolicy`
msdm       best view pair vs. best push, Eqs. (2)-(4)            :class:`MsdmPolicy`
vpp        information-gain views, a heuristic push once view    :class:`VppPolicy`
           gains have fallen below a threshold
=========  ====================================================  =========================

This module sits above the policies it lists (:mod:`~msdm_drake.planning.policies`,
:mod:`~msdm_drake.planning.msdm_policy`, :mod:`~msdm_drake.planning.vpp_policy`); none of
them imports it.
"""

from __future__ import annotations

from msdm_drake.errors import MsdmError
from msdm_drake.planning.actions import Policy
from msdm_drake.planning.agent_names import AGENTS
from msdm_drake.planning.msdm_policy import MsdmPolicy
from msdm_drake.planning.policies import MsmPolicy, PolicyResources, RandomPolicy
from msdm_drake.planning.vpp_policy import VppPolicy

__all__ = ["AGENTS", "make_policy"]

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
        return MsdmPolicy(resources)
    return VppPolicy(resources)
