"""BeliefVisualizer: draws a Belief's occupied voxels into Meshcat."""

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import Meshcat
from pydrake.math import RigidTransform
from pydrake.perception import BaseField, Fields, PointCloud
from pydrake.systems.framework import Context, EventStatus, LeafSystem

from msdm_drake.errors import MsdmError
from msdm_drake.lifetime import weak_callback
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid

#: RGB (0..255) of each class id, row = id; 0 = background (grey).
CLASS_COLORS = np.array(
    [
        [128, 128, 128], [31, 119, 180], [255, 127, 14], [44, 160, 44], [214, 39, 40],
        [148, 103, 189], [140, 86, 75], [227, 119, 194], [188, 189, 34], [23, 190, 207],
        [174, 199, 232], [255, 187, 120], [152, 223, 138], [255, 152, 150], [197, 176, 213],
    ],
    dtype=np.uint8,
)


class BeliefVisualizer(LeafSystem):
    """Shows the voxels with p(occupied) > ``threshold`` as Meshcat point clouds.

    .. pydrake_system::

        name: BeliefVisualizer
        input_ports:
        - belief

    Each drawn voxel is a point of the voxel's size at its centre, in the shelf frame S (the
    Meshcat path ``prefix`` carries X_WS). Colour: p(occupied) from orange (0.5) to dark red
    (1), or, in semantic mode, the class colour (:data:`CLASS_COLORS`) of the column's most
    probable class. Opacity: the certainty ``2 p - 1`` rounded up to one of ``levels`` steps;
    each step is one point cloud (one SetObject call), so drawing stays cheap at any grid size.

    Drawing happens on a periodic publish every ``publish_period`` seconds and on forced
    publishes, and only when the belief or the colour mode changed. Clicking the Meshcat
    button ``button`` (when not None) toggles between occupancy and semantic colours.
    """

    def __init__(
        self,
        meshcat: Meshcat,
        X_WS: RigidTransform,
        publish_period: float = 0.25,
        prefix: str = "/belief",
        threshold: float = 0.5,
        semantic: bool = False,
        levels: int = 4,
        button: str | None = "Belief: occupancy / semantics",
    ):
        """
        Args:
            meshcat: where to draw (bind it to localhost for batch runs).
            X_WS: pose of the shelf frame S in the world frame W.
            publish_period: seconds between periodic redraw checks.
            prefix: Meshcat path of the drawing.
            threshold: voxels with p(occupied) above this are drawn, in [0.5, 1).
            semantic: start in semantic colour mode.
            levels: number of opacity steps (point clouds).
            button: label of the Meshcat toggle button, or None for none.
        """
        super().__init__()
        if not 0.5 <= threshold < 1.0 or levels < 1:
            raise MsdmError(f"BeliefVisualizer: threshold {threshold} or levels {levels} invalid")
        self._meshcat = meshcat
        self._prefix = prefix.rstrip("/")
        self._threshold = threshold
        self._semantic = semantic
        self._levels = levels
        self._button = button
        self._drawn: tuple[Belief, bool] | None = None
        if button is not None:
            meshcat.AddButton(button)
        meshcat.SetTransform(self._prefix, X_WS)
        self.DeclareAbstractInputPort("belief", AbstractValue.Make(Belief.prior(VoxelGrid())))
        self.DeclarePeriodicPublishEvent(publish_period, 0.0, weak_callback(self._on_publish))
        self.DeclareForcedPublishEvent(weak_callback(self._on_publish))

    def semantic_mode(self) -> bool:
        """Whether voxels are currently coloured by class (the flag, flipped per button click)."""
        clicks = self._meshcat.GetButtonClicks(self._button) if self._button is not None else 0
        return self._semantic != bool(clicks % 2)

    def _on_publish(self, context: Context) -> EventStatus:
        belief = self.get_input_port().Eval(context)
        semantic = self.semantic_mode()
        if self._drawn is not None and self._drawn[0] is belief and self._drawn[1] == semantic:
            return EventStatus.DidNothing()
        self.draw(belief, semantic)
        self._drawn = (belief, semantic)
        return EventStatus.Succeeded()

    def draw(self, belief: Belief, semantic: bool) -> None:
        """Replace the drawing by ``belief`` (one point cloud per opacity level)."""
        p = belief.p_occupied()
        ix, iy, iz = np.nonzero(p > self._threshold)
        xyz = belief.grid.lower[:, None] + (np.stack([ix, iy, iz]) + 0.5) * belief.voxel_size
        p_shown = p[ix, iy, iz]
        if semantic:
            rgb = CLASS_COLORS[belief.sem_argmax()[ix, iy]].T
        else:
            s = (p_shown - 0.5) * 2.0  # 0 at p = 0.5, 1 at p = 1
            rgb = np.stack([255 - 100 * s, 165 * (1 - s), np.zeros_like(s)]).astype(np.uint8)
        level = np.minimum(np.ceil((2.0 * p_shown - 1.0) * self._levels), self._levels) - 1
        for k in range(self._levels):
            path = f"{self._prefix}/level{k}"
            pick = level == k
            if not pick.any():
                self._meshcat.Delete(path)
                continue
            cloud = PointCloud(int(pick.sum()), Fields(BaseField.kXYZs | BaseField.kRGBs))
            cloud.mutable_xyzs()[:] = xyz[:, pick]
            cloud.mutable_rgbs()[:] = rgb[:, pick]
            self._meshcat.SetObject(path, cloud, point_size=belief.voxel_size)
            self._meshcat.SetProperty(path, "modulated_opacity", (k + 1) / self._levels)
