"""The names of the agents of the paper's experiments, importable without torch (the command
line's choices); :mod:`~msdm_drake.planning.agents` makes the policies."""

#: Agent names, in the order of the paper's Fig. 3.
AGENTS = ("random", "rmc", "msm", "msdm", "vpp")
