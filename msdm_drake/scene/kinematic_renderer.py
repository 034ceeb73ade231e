"""The fast kinematic camera of the batches and the data generators: the wrist camera's
images at any arm configuration, without simulating.

:class:`KinematicRenderer` works over a :class:`~msdm_drake.scene.station.ShelfStation`
(its ``renderer``): it sets the arm kinematically in the station's context (objects stay
where they are, the arm is left there) and evaluates the station Diagram's ``depth_image``
and ``label_image`` ports. The simulated episode renders through the same ports while the
arm moves under physics.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from msdm_drake.errors import MsdmError
from msdm_drake.scene.camera import clean_labels
from msdm_drake.scene.observation import Observation


class KinematicRenderer:
    """Renders the station's wrist camera from a candidate view index or an arm q (rad).

    Args:
        station: the :class:`~msdm_drake.scene.station.ShelfStation` it renders; its
            context is changed (the arm's configuration).
    """

    def __init__(self, station):
        self.station = station

    def _arm_at(self, view: int | np.ndarray) -> int:
        """Moves the arm to a view index or a configuration; returns the view index or -1."""
        views = self.station.views
        if isinstance(view, (int, np.integer)):
            if not 0 <= view < len(views):
                raise MsdmError(f"view {view}: there are {len(views)} candidate views")
            self.station.set_arm_positions(views.q[view])
            return int(view)
        self.station.set_arm_positions(view)
        return -1

    def _labels(self) -> np.ndarray:
        station = self.station
        image = station.diagram.GetOutputPort("label_image").Eval(station.context)
        return clean_labels(image.data[:, :, 0])

    def render_labels(self, view: int | np.ndarray) -> np.ndarray:
        """(H, W) int16 label image in the station's label mode, Drake's reserved values
        mapped to 0."""
        self._arm_at(view)
        return self._labels()

    def observe(self, view: int | np.ndarray) -> Observation:
        """Depth (m along z_C) and class labels; ``label`` holds class ids in either label
        mode."""
        station = self.station
        index = self._arm_at(view)
        depth = station.diagram.GetOutputPort("depth_image").Eval(station.context).data[:, :, 0]
        label = self._labels()
        if station.label_mode == "object":
            label = station.label_to_class[label]
        return Observation(depth=np.array(depth, dtype=np.float32), label=label,
                           K=station.K.copy(), X_WC=station.camera_pose(), X_WS=station.X_WS,
                           view=index)

    def object_visible_pixels(self, views: Sequence[int] | None = None) -> np.ndarray:
        """[len(views), num objects] int counts of pixels showing each object per view
        (default: every candidate view). Needs a station with ``label_mode="object"`` (class
        ids are shared by same-class objects)."""
        station = self.station
        if station.label_mode != "object":
            raise MsdmError("object_visible_pixels needs a station with label_mode='object'")
        views = range(len(station.views)) if views is None else views
        n = len(station.scene.objects)
        counts = [np.bincount(self.render_labels(int(k)).ravel(), minlength=n + 1)[1:]
                  for k in views]
        return np.array(counts, dtype=np.int64).reshape(-1, n)
