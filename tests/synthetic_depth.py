"""Analytic depth + label images of axis-aligned boxes and the board, for tests (no renderer).

A pixel's ray is ``p_S(t) = p_SC + t R_SC K^-1 [u, v, 1]``; because the ray direction has
z_C = 1, the parameter t of the first intersection is exactly Drake's depth along z_C.
"""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from msdm_drake.scene.observation import Observation


def intrinsics(width: int = 640, height: int = 480, f: float = 440.0) -> np.ndarray:
    """Pinhole K with Drake's principal point convention (pixel centres at integers)."""
    return np.array([[f, 0, width / 2 - 0.5], [0, f, height / 2 - 0.5], [0, 0, 1.0]])


def look_at(eye_S, target_S) -> RigidTransform:
    """X_SC of a Drake camera (x right, y down, z forward) at ``eye_S`` looking at ``target_S``."""
    eye, target = np.asarray(eye_S, float), np.asarray(target_S, float)
    z = target - eye
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    if np.linalg.norm(x) < 1e-9:
        x = np.array([1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return RigidTransform(RotationMatrix(np.column_stack([x, y, z])), eye)


def render_boxes(K, X_SC: RigidTransform, width: int, height: int, boxes, board: bool = True):
    """Depth (float32, inf for no hit) and label (int16) images of ``boxes`` seen from X_SC.

    Args:
        boxes: iterable of ``(lower_S, upper_S, label)`` axis-aligned boxes, metres.
        board: also render the infinite board plane z_S = 0 with label 0.
    """
    us, vs = np.meshgrid(np.arange(width), np.arange(height))
    rays_C = np.stack([us, vs, np.ones_like(us)], -1).astype(float) @ np.linalg.inv(K).T
    dirs = rays_C @ X_SC.rotation().matrix().T
    origin = X_SC.translation()
    depth = np.full((height, width), np.inf)
    label = np.zeros((height, width), np.int16)
    with np.errstate(divide="ignore", invalid="ignore"):
        if board:
            t = -origin[2] / dirs[..., 2]
            ok = (t > 0) & (t < depth)
            depth[ok], label[ok] = t[ok], 0
        for lower, upper, lab in boxes:
            t1 = (np.asarray(lower) - origin) / dirs
            t2 = (np.asarray(upper) - origin) / dirs
            t_near = np.nanmax(np.minimum(t1, t2), axis=-1)
            t_far = np.nanmin(np.maximum(t1, t2), axis=-1)
            ok = (t_near <= t_far) & (t_near > 0) & (t_near < depth)
            depth[ok], label[ok] = t_near[ok], lab
    return depth.astype(np.float32), label


def observation(
    eye_S, target_S, boxes, width=640, height=480, board=True, X_WS=None
) -> Observation:
    """An Observation of ``boxes`` from a camera at ``eye_S`` looking at ``target_S``."""
    X_WS = X_WS if X_WS is not None else RigidTransform(RollPitchYaw(0, 0, 0.3), [0.5, -0.2, 0.7])
    K = intrinsics(width, height)
    X_SC = look_at(eye_S, target_S)
    depth, label = render_boxes(K, X_SC, width, height, boxes, board)
    return Observation(depth=depth, label=label, K=K, X_WC=X_WS.multiply(X_SC), X_WS=X_WS)


def junk_depth_images(height: int, width: int) -> st.SearchStrategy[np.ndarray]:
    """float32 depth images mixing plausible depths (m) with NaN, +-inf, +-0 and extreme
    magnitudes. The constants are float32 values, so that every allowed hypothesis version
    accepts them for a float32 array."""
    constants = [float(np.float32(v)) for v in
                 (np.nan, np.inf, -np.inf, 0.0, -0.0, 1e30, -1e30, 1e-30)]
    return hnp.arrays(np.float32, (height, width), elements=st.one_of(
        st.floats(-2.0, 3.0, width=32), st.sampled_from(constants)))


def junk_label_images(height: int, width: int) -> st.SearchStrategy[np.ndarray]:
    """int16 label images of any value."""
    return hnp.arrays(np.int16, (height, width), elements=st.integers(-32768, 32767))
