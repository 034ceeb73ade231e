"""What the map keeps of v_a's prediction once a push has been executed.

Two rules (``rule``):

* ``"blend"``, the authors' (``run_cnabu_pipeline.py``): v_a's prediction and the belief
  before the push are mixed by v_a's change probability per voxel
  (:func:`~msdm_drake.learning.push_model.change_blend`), both when the policies score a push
  (Eq. 3) and as the map after it; what the change head calls unchanged keeps its evidence.
* ``"forget"`` (below): the prediction as it is, but for a *disturbed region*, forgotten.

An aborted push (stopped inside the shelf) leaves, under either rule, the belief before it
with the disturbed region forgotten.

The policies value a push by v_a's predicted belief (Eq. 3). Under ``forget``, after the push
is executed the map takes that prediction, except in the disturbed region, where it forgets:
there
every concentration keeps only ``keep`` of its evidence above the uniform prior,
``alpha <- 1 + keep (alpha - 1)``, ``beta <- 1 + keep (beta - 1)`` and likewise each
semantic concentration of the region's columns. With the default ``keep = 0`` the region
is unknown again, so the 95 % completion rule cannot end the episode before the region has
been looked at again, and v_o rebuilds it from the views that follow, as it builds any
unobserved space.

Why: v_a cannot yet say where a pushed object went (on held-out pushes it finds about a
quarter of the voxels a push newly fills, and its occupancy IoU is only 0.02-0.03 above
"nothing moved"; `docs/research/pushes.md`), and v_o, trained on static scenes, trusts a
confident prior: evidence left where an object has gone misleads it, and the views
after the push do not correct it.

The region (``region``):

* ``"map"`` (the default): every column. The map starts over from the prior after a push.
* ``"corridor"``: the columns whose centre lies within ``half_width`` of the push line (the
  fingertip's start -> end in the plane) and between ``behind`` before the start and
  ``reach`` beyond the end, all heights: the gripper, what it shoves, and what that shoves.

Why the whole map: on the shelf the occluders stand in rows, and a push shoves the whole
row, often 3 or 4 objects by about 10 cm, some of them out of any corridor drawn around the
push line. Measured on 20 handcrafted tuning scenes that the evaluation never sees
(``experiments/scenes/make_handcrafted.py --first-seed 100000``), budget 10, in the 5
episodes where ``msdm`` pushed, the mean final occupancy IoU was 0.793 with the corridor,
0.796 with a wider one (15 cm, 25 cm past the end), 0.811 with the corridor and the
columns of every occupied blob the gripper touches swept along the push, 0.775 keeping 20 %
of the evidence everywhere, and **0.851 with the whole map forgotten** (better than the
corridor in each of the 5; ``msm`` reached 0.886 in the same scenes without pushing). With
``keep = 1`` (any region) the map takes v_a's prediction as it is: the paper's rule.

Points and lengths are metres in the shelf frame S; arrays are in the grid's ``[x, y, z]``
order.
"""

# No "from __future__ import annotations": yaml_load_typed needs evaluated field types.

from dataclasses import dataclass

import numpy as np

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.belief import Belief, scaled_evidence
from msdm_drake.mapping.grid import VoxelGrid

#: Values of ``PushResetConfig.region``.
REGIONS = ("map", "corridor")
#: Values of ``PushResetConfig.rule``.
RULES = ("forget", "blend")


@dataclass
class PushResetConfig:
    """The disturbed region of an executed push and what the map keeps there.

    Attributes:
        rule: ``"forget"`` or ``"blend"`` (module docstring).
        keep: share of the evidence above the prior kept in the region, in [0, 1]
            (0: forget it, 1: keep v_a's prediction unchanged).
        region: ``"map"`` (every column) or ``"corridor"`` (the next three lengths).
        behind: the region starts this far before the push start, m.
        reach: the region ends this far beyond the push end, m.
        half_width: the region's half width across the push line, m.
    """

    rule: str = "forget"
    keep: float = 0.0
    region: str = "map"
    behind: float = 0.05
    reach: float = 0.15
    half_width: float = 0.10

    def validate(self) -> None:
        """Raise :class:`MsdmError` unless the parameters are consistent."""
        if self.rule not in RULES:
            raise MsdmError(f"policy: push_reset.rule {self.rule!r} is not one of "
                            f"{', '.join(RULES)}")
        if not 0.0 <= self.keep <= 1.0:
            raise MsdmError(f"policy: push_reset.keep {self.keep} is not in [0, 1]")
        if self.region not in REGIONS:
            raise MsdmError(f"policy: push_reset.region {self.region!r} is not one of "
                            f"{', '.join(REGIONS)}")
        for name in ("behind", "reach", "half_width"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value >= 0.0):
                raise MsdmError(f"policy: push_reset.{name} must be a finite length >= 0 m, "
                                f"got {value}")


def disturbed_columns(grid: VoxelGrid, start_S: np.ndarray, end_S: np.ndarray,
                      config: PushResetConfig) -> np.ndarray:
    """(X, Y) bool: the columns of the disturbed region of the push ``start_S -> end_S``
    (fingertip points, m, in S; only x and y are used)."""
    start, end = np.asarray(start_S, float)[:2], np.asarray(end_S, float)[:2]
    length = float(np.linalg.norm(end - start))
    if not length > 0.0:
        raise MsdmError(f"push reset: the push from {start_S} to {end_S} has no length")
    if config.region == "map":
        return np.ones(grid.shape[:2], bool)
    ux, uy = (end - start) / length
    xs, ys, _ = grid.axis_centres()
    dx, dy = xs[:, None] - start[0], ys[None, :] - start[1]
    along = dx * ux + dy * uy
    across = np.abs(dx * uy - dy * ux)
    return ((along >= -config.behind) & (along <= length + config.reach)
            & (across <= config.half_width))


def reset_disturbed(belief: Belief, start_S: np.ndarray, end_S: np.ndarray,
                    config: PushResetConfig) -> Belief:
    """A copy of ``belief`` with the disturbed region of the push discounted to ``keep``
    (module docstring); the belief outside the region is unchanged."""
    columns = disturbed_columns(belief.grid, start_S, end_S, config)
    out = belief.copy()
    keep = np.float32(config.keep)
    for field in (out.alpha, out.beta, out.sem):
        field[columns] = scaled_evidence(field[columns], keep)
    return out
