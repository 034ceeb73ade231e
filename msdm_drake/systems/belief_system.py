"""BeliefSystem: the map belief as the abstract state of a Drake LeafSystem."""

from dataclasses import dataclass
from typing import Protocol

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import RenderLabel
from pydrake.math import RigidTransform
from pydrake.systems.framework import Context, EventStatus, LeafSystem, State
from pydrake.systems.sensors import CameraInfo, ImageDepth32F, ImageLabel16I

from msdm_drake.errors import MsdmError
from msdm_drake.lifetime import weak_callback
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.naive_update import (
    Evidence,
    NaiveUpdater,
    NaiveWeights,
    SensorModel,
    observation_evidence,
)
from msdm_drake.planning.actions import PushAction, ViewAction
from msdm_drake.scene.observation import Observation


@dataclass(frozen=True)
class ActionMessage:
    """The value of an ``action`` port: the latest executed action and its serial number.

    Attributes:
        count: 1 for the first action of an episode, +1 for each next one; 0 with no action
            yet. A receiver acts once per count.
        action: the executed action (None while ``count`` is 0): a :class:`ViewAction` whose
            view the camera is now at, or a :class:`PushAction` that was carried out.
    """

    count: int = 0
    action: ViewAction | PushAction | None = None

    def __deepcopy__(self, memo) -> "ActionMessage":
        # Immutable by contract (the action's arrays are never written), so Drake's copies
        # of the abstract value can share it; this keeps the predicted belief uncopied.
        return self


class BeliefUpdater(Protocol):
    """Anything that turns a belief and one observation's evidence into the next belief."""

    def update(self, belief: Belief, evidence: Evidence) -> Belief:
        """The posterior belief; must not modify ``belief`` in place."""


class BeliefSystem(LeafSystem):
    """Integrates posed depth + label images into a :class:`Belief` held as abstract state.

    .. pydrake_system::

        name: BeliefSystem
        input_ports:
        - depth_image
        - label_image
        - X_WC
        - observe (optional)
        - action (optional)
        output_ports:
        - belief
        - action_count (optional)

    Ports:
        depth_image: ImageDepth32F, metres along the optical axis of the camera frame C
            (Drake: x right, y down, z forward); inf / 0 / NaN pixels are handled as described
            in :mod:`msdm_drake.mapping.naive_update`.
        label_image: ImageLabel16I of class ids (docs/design.md, RenderLabel = class id). Drake's
            reserved labels (kEmpty, kDoNotRender, kDontCare, kUnspecified, i.e. values above
            RenderLabel.kMaxUnreserved) read as 0, "no object".
        X_WC: RigidTransform, pose of the camera frame C in the world frame W. A plain
            RgbdSensor's ``body_pose_in_world`` is X_WB; it equals X_WC when the camera's
            sensor pose in its body is the identity (compose with X_BC otherwise).
        observe: only when ``observe_period`` is given; a 1-vector holding an observation
            request counter. The camera images are integrated once whenever it exceeds the
            last request handled (a discrete state, initially 0).
        action: only when ``action_period`` is given; an :class:`ActionMessage`. Each new
            message (``count`` above the last handled) is carried out once: a
            :class:`ViewAction` integrates the current images (the camera is at the view), a
            :class:`PushAction` replaces the belief by its ``predicted`` belief (v_a's
            prediction, paper Eq. 3-4).
        belief: the current Belief (compact numpy); treat it as read-only.
        action_count: only with ``action_period``; a 1-vector, the ``count`` of the last
            action message handled (0 before any), so that the sender knows when the
            belief reflects its action.

    Updates are discrete unrestricted-update events, never continuous:

    * forced: ``system.ExecuteForcedEvents(context)`` (or the Diagram's) integrates the
      current images once, unconditionally. Scripts and batch runs that place the camera
      kinematically use this.
    * periodic (with ``observe_period``): every ``observe_period`` seconds the system reads
      ``observe`` and integrates when a new request arrived; the images are only evaluated
      (rendered) then. A simulated diagram raises the counter once the arm rests at a view.
      Each check still costs Drake's copy of the abstract state (~1 MB at 1 cm, ~9 MB at
      5 mm), so keep the period coarse (0.05 - 0.5 s).
    * periodic (with ``action_period``): every ``action_period`` seconds the system reads
      ``action`` and handles a new message as described above.

    The grid lives in the shelf frame S at the fixed pose ``X_WS``. The update itself is the
    ``updater`` (the naive Beta/Dirichlet update with ``weights`` by default, or a learned
    model wrapper, held as a plain member, never as state); its result is validated.
    """

    def __init__(
        self,
        grid: VoxelGrid,
        X_WS: RigidTransform,
        camera: CameraInfo | np.ndarray,
        weights: NaiveWeights | None = None,
        updater: BeliefUpdater | None = None,
        sensor: SensorModel | None = None,
        observe_period: float | None = None,
        action_period: float | None = None,
    ):
        """
        Args:
            grid: the voxel grid in S.
            X_WS: pose of the shelf frame S in the world frame W.
            camera: the camera's CameraInfo (image size is then checked) or its 3x3 K, pixels.
            weights: naive update weights, used when ``updater`` is None (default weights
                when both are None).
            updater: replaces the naive update (``update(belief, evidence) -> Belief``).
            sensor: projective integration geometry (``SensorModel()`` by default).
            observe_period: seconds between checks of the ``observe`` port; None declares no
                such port and no periodic event.
            action_period: seconds between checks of the ``action`` port; None declares no
                ``action`` / ``action_count`` ports and no periodic event.
        """
        super().__init__()
        self._grid = grid
        self._X_WS = X_WS
        if isinstance(camera, CameraInfo):
            self._K = np.asarray(camera.intrinsic_matrix(), dtype=float)
            self._image_size = (camera.height(), camera.width())
        else:
            self._K = np.asarray(camera, dtype=float)
            self._image_size = None
        if self._K.shape != (3, 3):
            raise MsdmError(f"BeliefSystem camera: expected CameraInfo or a 3x3 K, got {camera!r}")
        self._updater = updater if updater is not None else NaiveUpdater(weights or NaiveWeights())
        self._sensor = sensor or SensorModel()

        self._depth_port = self.DeclareAbstractInputPort(
            "depth_image", AbstractValue.Make(ImageDepth32F())
        )
        self._label_port = self.DeclareAbstractInputPort(
            "label_image", AbstractValue.Make(ImageLabel16I())
        )
        self._pose_port = self.DeclareAbstractInputPort(
            "X_WC", AbstractValue.Make(RigidTransform())
        )
        self._belief_index = self.DeclareAbstractState(AbstractValue.Make(Belief.prior(grid)))
        self.DeclareAbstractOutputPort(
            "belief",
            lambda: AbstractValue.Make(Belief.prior(grid)),
            weak_callback(self._calc_belief),
            prerequisites_of_calc={self.abstract_state_ticket(self._belief_index)},
        )
        self.DeclareForcedUnrestrictedUpdateEvent(weak_callback(self._on_forced))
        self._observe_port = None
        if observe_period is not None:
            if not observe_period > 0:
                raise MsdmError(f"BeliefSystem observe_period: {observe_period} s must be > 0")
            self._observe_port = self.DeclareVectorInputPort("observe", 1)
            self._request_index = self.DeclareDiscreteState(np.zeros(1))
            self.DeclarePeriodicUnrestrictedUpdateEvent(observe_period, 0.0,
                                                       weak_callback(self._on_periodic))
        self._action_port = None
        if action_period is not None:
            if not action_period > 0:
                raise MsdmError(f"BeliefSystem action_period: {action_period} s must be > 0")
            self._action_port = self.DeclareAbstractInputPort(
                "action", AbstractValue.Make(ActionMessage()))
            self._handled_index = self.DeclareDiscreteState(np.zeros(1))
            self.DeclareStateOutputPort("action_count", self._handled_index)
            self.DeclarePeriodicUnrestrictedUpdateEvent(action_period, 0.0,
                                                       weak_callback(self._on_action))

    def get_belief(self, context: Context) -> Belief:
        """The belief held in this system's ``context`` (read-only)."""
        return context.get_abstract_state(self._belief_index).get_value()

    def set_belief(self, context: Context, belief: Belief) -> None:
        """Replace the belief in this system's ``context`` (for example to reset an episode)."""
        if belief.voxel_size != self._grid.voxel_size:
            raise MsdmError(
                f"belief voxel size {belief.voxel_size} m differs from the system's "
                f"{self._grid.voxel_size} m"
            )
        belief.validate()
        context.get_mutable_abstract_state(self._belief_index).set_value(belief.copy())

    def observation(self, context: Context) -> Observation:
        """The Observation made of the current input port values."""
        depth = np.array(self._depth_port.Eval(context).data[:, :, 0], dtype=np.float32)
        label = np.array(self._label_port.Eval(context).data[:, :, 0], dtype=np.int16)
        if self._image_size is not None and depth.shape != self._image_size:
            raise MsdmError(
                f"BeliefSystem depth_image: {depth.shape[1]}x{depth.shape[0]} pixels, but the "
                f"camera is {self._image_size[1]}x{self._image_size[0]}"
            )
        label[label > int(RenderLabel.kMaxUnreserved)] = 0
        return Observation(
            depth=depth, label=label, K=self._K, X_WC=self._pose_port.Eval(context), X_WS=self._X_WS
        )

    def _integrate(self, context: Context, state: State) -> None:
        evidence = observation_evidence(self._grid, self.observation(context), self._sensor)
        belief = self._updater.update(self.get_belief(context), evidence)
        belief.validate()
        state.get_mutable_abstract_state(self._belief_index).set_value(belief)

    def _on_forced(self, context: Context, state: State) -> EventStatus:
        self._integrate(context, state)
        return EventStatus.Succeeded()

    def _on_periodic(self, context: Context, state: State) -> EventStatus:
        request = float(self._observe_port.Eval(context)[0])
        if not request > context.get_discrete_state(self._request_index).GetAtIndex(0):
            return EventStatus.DidNothing()
        self._integrate(context, state)
        state.get_mutable_discrete_state(self._request_index).SetAtIndex(0, request)
        return EventStatus.Succeeded()

    def _on_action(self, context: Context, state: State) -> EventStatus:
        message = self._action_port.Eval(context)
        if not message.count > context.get_discrete_state(self._handled_index).GetAtIndex(0):
            return EventStatus.DidNothing()
        action = message.action
        if isinstance(action, ViewAction):
            self._integrate(context, state)
        elif isinstance(action, PushAction):
            predicted = action.predicted
            if predicted.voxel_size != self._grid.voxel_size:
                raise MsdmError(f"push prediction voxel size {predicted.voxel_size} m differs "
                                f"from the system's {self._grid.voxel_size} m")
            predicted.validate()
            state.get_mutable_abstract_state(self._belief_index).set_value(predicted.copy())
        else:
            raise MsdmError(f"BeliefSystem action {message.count}: expected a ViewAction or "
                            f"a PushAction, got {type(action).__name__}")
        state.get_mutable_discrete_state(self._handled_index).SetAtIndex(0, message.count)
        return EventStatus.Succeeded()

    def _calc_belief(self, context: Context, output: AbstractValue) -> None:
        output.set_value(self.get_belief(context))
