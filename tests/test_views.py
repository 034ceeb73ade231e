"""Candidate views: cached and recomputed IK solutions reach their views without collision,
cover the shelf interior, and the fingertip reaches the front half of the board for pushing."""

import warnings

import numpy as np
import pytest

from msdm_drake.scene.camera import camera_K, wrist_camera_config
from msdm_drake.scene.robot import ik_seeds, solve_frame_ik
from msdm_drake.scene.shelf import WORKSPACE_MAX, WORKSPACE_MIN, ShelfPlacement
from msdm_drake.scene.sampler import lowest_clear_height
from msdm_drake.scene.views import (
    ARRAY_VIEWS_FILE,
    DEFAULT_VIEWS_FILE,
    ViewSetConfig,
    compute_views,
    load_views,
    look_at,
    make_kinematic_model,
    save_views_file,
    view_is_reached,
    view_specs,
    views_cache_file,
    views_key,
)


@pytest.fixture(scope="module")
def model():
    return make_kinematic_model()


@pytest.fixture(scope="module")
def views(model):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # No default view may be dropped.
        return load_views(model=model)


def test_default_views_come_from_the_package_file(views, tmp_path, monkeypatch, model):
    monkeypatch.setenv("MSDM_CACHE_DIR", str(tmp_path))
    assert DEFAULT_VIEWS_FILE.is_file()
    load_views(model=model)
    assert not any(tmp_path.rglob("*.npz"))  # Nothing had to be solved again.
    assert len(views) >= 30
    assert len(views) == len(view_specs(ViewSetConfig()))
    assert views.q.shape == (len(views), 6)


def test_every_default_view_is_reached_and_collision_free(views, model):
    specs = {s.name: s for s in view_specs(ViewSetConfig())}
    for name, q, X_WC in zip(views.names, views.q, views.X_WC):
        assert view_is_reached(model, specs[name], q, ViewSetConfig()), name
        assert model.clearance(q) > 0.005, name
        assert np.allclose(model.camera_pose(q).GetAsMatrix4(), X_WC.GetAsMatrix4())
        lower = model.plant.GetPositionLowerLimits()
        upper = model.plant.GetPositionUpperLimits()
        assert np.all(q >= lower) and np.all(q <= upper), name


def test_a_view_recomputed_by_ik_reaches_it(model):
    config = ViewSetConfig()
    spec = next(s for s in view_specs(config) if s.name == "x-18_y-15_z+25")
    solutions = compute_views(ShelfPlacement(), config, model, only={spec.name})
    q = solutions[spec.name]
    assert view_is_reached(model, spec, q, config)
    assert model.clearance(q) > 0.005


def test_views_look_into_the_shelf_upright(views):
    for k, name in enumerate(views.names):
        X_SC = views.X_SC(k)
        R = X_SC.rotation().matrix()
        assert X_SC.translation()[1] < 0, name  # In front of the opening.
        assert R[1, 2] > 0.8, name  # The optical axis z_C points into the shelf (+y_S).
        assert R[2, 1] < 0, name  # Image down (y_C) points down: upright image.
        assert abs(R[2, 0]) < 2e-3, name  # Image rows are horizontal (IK tolerance).


def test_views_cover_the_interior(views):
    camera = wrist_camera_config()
    K = camera_K(camera)
    axes = [np.arange(lo + 0.01, hi, 0.02) for lo, hi in zip(WORKSPACE_MIN, WORKSPACE_MAX)]
    p_S = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    seen = np.zeros(len(p_S), dtype=int)
    for k in range(len(views)):
        X_CS = views.X_SC(k).inverse()
        p_C = p_S @ X_CS.rotation().matrix().T + X_CS.translation()
        uvw = p_C @ K.T
        u, v = uvw[:, 0] / uvw[:, 2], uvw[:, 1] / uvw[:, 2]
        seen += ((p_C[:, 2] > camera.z_near) & (p_C[:, 2] < camera.z_far)
                 & (u > -0.5) & (u < camera.width - 0.5) & (v > -0.5) & (v < camera.height - 0.5))
    assert (seen >= 1).mean() > 0.97
    assert (seen >= 3).mean() > 0.95


def test_a_stale_cached_view_is_solved_again(model, views, tmp_path, monkeypatch):
    monkeypatch.setenv("MSDM_CACHE_DIR", str(tmp_path))
    placement, config = ShelfPlacement(), ViewSetConfig()
    solutions = dict(zip(views.names, views.q))
    stale = views.names[3]
    solutions[stale] = solutions[stale] + 0.05
    save_views_file(views_cache_file(placement, config), views_key(placement, config),
                    solutions, set())
    fresh = load_views(placement, config, model)
    k = fresh.names.index(stale)
    spec = next(s for s in view_specs(config) if s.name == stale)
    assert view_is_reached(model, spec, fresh.q[k], config)


@pytest.mark.parametrize("x_S", [-0.35, 0.0, 0.3])
def test_fingertip_reaches_the_front_half_at_board_level(model, x_S):
    """Pushing needs the fingertip 5 cm above the board at y_S = 0.25 m, the tool horizontal
    and pointing into the shelf (yawed by at most 40 degrees)."""
    p_S = np.array([x_S, 0.25, 0.05])
    for yaw in np.deg2rad([0, -20, 20, -40, 40]):
        X_WF = model.X_WS.multiply(look_at(p_S, p_S + [np.sin(yaw), np.cos(yaw), 0.0]))
        q = solve_frame_ik(model.plant, model.plant_context, model.handles,
                           model.handles.fingertip, X_WF, ik_seeds(8, spread=0.6),
                           min_distance=0.005, stop_at_first=True)
        if q is not None:
            break
    assert q is not None
    model.set_q(q)
    X = model.handles.fingertip.CalcPoseInWorld(model.plant_context)
    assert np.linalg.norm(X.translation() - X_WF.translation()) < 2e-3
    assert model.clearance(q) > 0.004


# The authors' camera arrays.

ARRAYS = ViewSetConfig(layout="arrays")


def test_the_arrays_follow_the_authors_geometry():
    specs = view_specs(ARRAYS)
    assert len(specs) == 300 and len({s.name for s in specs}) == 300
    p = np.array([s.X_SC.translation() for s in specs])
    assert p[:, 2].min() > 0.045 and p[:, 2].max() < 0.255  # 5-25 cm above the board.
    assert p[:, 1].min() > -0.31 and p[:, 1].max() <= -0.2 + 1e-9  # In front of the opening.
    assert np.abs(p[:, 0]).max() == pytest.approx(0.3375, abs=1e-3)
    axes = np.array([s.X_SC.rotation().matrix()[:, 2] for s in specs])  # z_C, the view axis.
    pitch = np.degrees(np.arcsin(axes[:, 2]))
    yaw = np.degrees(np.arctan2(axes[:, 0], axes[:, 1]))
    assert np.abs(pitch).max() < 15.0 and 50.0 < np.abs(yaw).max() < 56.0
    for spec, axis in zip(specs, axes):  # Each sheet looks at its aim point.
        sheet = int(spec.name[1])
        target = np.array([ARRAYS.array_target_x[sheet], 0.25, 0.15])
        direction = target - spec.X_SC.translation()
        np.testing.assert_allclose(axis, direction / np.linalg.norm(direction), atol=1e-9)


def test_the_array_views_come_from_the_package_file(tmp_path, monkeypatch):
    """The shipped array views are those of the lowest compartment (the authors' world)."""
    monkeypatch.setenv("MSDM_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr("msdm_drake.scene.views.compute_views",
                        lambda *a, **k: pytest.fail("the shipped array views were solved again"))
    placement = ShelfPlacement(clear_height=lowest_clear_height())
    model = make_kinematic_model(placement)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # The unreachable ones are named in a warning.
        views = load_views(placement, ARRAYS, model)
    assert len(views) >= 90
    specs = {s.name: s for s in view_specs(ARRAYS)}
    for k in range(0, len(views), 17):
        assert view_is_reached(model, specs[views.names[k]], views.q[k], ARRAYS)


def test_the_shipped_keys_match_and_bad_layouts_are_refused():
    from msdm_drake.errors import MsdmError

    with np.load(DEFAULT_VIEWS_FILE) as data:
        assert str(data["key"]) == views_key(ShelfPlacement(), ViewSetConfig())
    with np.load(ARRAY_VIEWS_FILE) as data:
        assert str(data["key"]) == views_key(
            ShelfPlacement(clear_height=lowest_clear_height()), ARRAYS)
    assert views_key(ShelfPlacement(), ARRAYS) != views_key(ShelfPlacement(), ViewSetConfig())
    assert views_key(ShelfPlacement(clear_height=0.3), ViewSetConfig()) != views_key(
        ShelfPlacement(), ViewSetConfig())  # The top board is in the collision checks.
    for config, problem in ((ViewSetConfig(layout="ring"), "layout"),
                            (ViewSetConfig(layout="arrays", array_grid=[1, 10]), "array_grid"),
                            (ViewSetConfig(layout="arrays", array_target_x=[]), "array_target_x"),
                            (ViewSetConfig(z_S=[]), "z_S")):
        with pytest.raises(MsdmError, match=problem):
            config.validate()
