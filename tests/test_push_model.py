"""Push dynamics v_a: zeta encoding, network and wrapper, push dataset, training, weight files."""

import json
from pathlib import Path

import numpy as np
import pytest
import torch
from column_views import column_views
from pydrake.common.yaml import yaml_load_typed
from tiny_datasets import dataset_fixture, epoch_pairs

from msdm_drake.errors import MsdmError
from msdm_drake.learning import train_push as train_push_module
from msdm_drake.learning.checkpoints import resume_checkpoint
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.map_dataset import read_manifest
from msdm_drake.learning.networks import BeliefTensors, residual_concentration
from msdm_drake.learning.object_motion import MotionField
from msdm_drake.learning.push_dataset import (
    PushDataset,
    collate_pushes,
    read_push_manifest,
    write_push_manifest,
    write_push_shard,
)
from msdm_drake.learning.push_model import PushModel, PushParams, change_blend
from msdm_drake.learning.push_net import ZETA_SIGMA, PushNetConfig, PushTensors, encode_push
from msdm_drake.learning.push_prior import planar_push_prior, push_prior
from msdm_drake.learning.train_push import PushTrainConfig, train_push
from msdm_drake.learning.weights import card_path
from msdm_drake.mapping.belief import NUM_CLASSES, Belief
from msdm_drake.mapping.grid import VoxelGrid

GRID = VoxelGrid(0.02)  # 40 x 20 x 20
NUM_VIEWS = 5
TRAIN_CONFIGS = Path(__file__).parents[1] / "experiments" / "train"


def _centre(grid, i, j, k):
    xs, ys, zs = grid.axis_centres()
    return np.array([xs[i], ys[j], zs[k]], np.float32)


def _push_sample(rng, grid=GRID):
    """A box on the board pushed along +y by a fingertip at z bin 1; views of the pre-push box."""
    nx, ny, nz = grid.shape
    w, d, h = rng.integers(3, 7), rng.integers(3, 6), rng.integers(3, nz - 6)
    x0, y0 = rng.integers(8, nx - 8 - w), rng.integers(2, ny - d - 6)
    shift = int(rng.integers(2, 5))
    cls = rng.integers(1, NUM_CLASSES)
    occ = {s: np.zeros(grid.shape, np.uint8) for s in ("pre", "post")}
    sem = {s: np.zeros((nx, ny), np.uint8) for s in ("pre", "post")}
    for s, dy in (("pre", 0), ("post", shift)):
        occ[s][x0:x0 + w, y0 + dy:y0 + dy + d, :h] = 1
        sem[s][x0:x0 + w, y0 + dy:y0 + dy + d] = cls
    xc = x0 + w // 2
    swept = np.zeros(grid.shape, bool)
    swept[xc, y0 - 1:y0 + shift, 0:3] = True
    hits, free, votes = column_views(rng, occ["pre"], sem["pre"], NUM_VIEWS, 0.5)
    return dict(gt_occ_pre=occ["pre"], gt_occ_post=occ["post"], gt_sem_pre=sem["pre"],
                gt_sem_post=sem["post"], hits=hits, free=free, sem=votes,
                views=np.arange(NUM_VIEWS), swept=swept, start=_centre(grid, xc, y0 - 1, 1),
                end=_centre(grid, xc, y0 + shift - 1, 1), push_height=_centre(grid, 0, 0, 1)[2])


dataset = dataset_fixture("push", _push_sample, write_push_shard, write_push_manifest, GRID,
                          NUM_VIEWS, seed=0)


def _config(dataset, out, **kw):
    base = dict(data_dir=str(dataset), out_file=str(out), completion_weights="", epochs=2,
                lr=3e-3, batch_size=2, seed=0, anneal_epochs=0, base_channels=8, levels=2,
                val_fraction=0.25, max_views=4, progress=False)
    return PushTrainConfig(**{**base, **kw})


def _random_belief(grid, seed):
    rng = np.random.default_rng(seed)
    nx, ny, nz = grid.shape
    return Belief(alpha=(1 + 4 * rng.random(grid.shape)).astype(np.float32),
                  beta=(1 + 4 * rng.random(grid.shape)).astype(np.float32),
                  sem=(1 + 3 * rng.random((nx, ny, NUM_CLASSES))).astype(np.float32),
                  voxel_size=grid.voxel_size)


def _geometric_prior(belief, zeta, grid=GRID):
    """``push_prior`` of a numpy belief and ``PushParams``: (alpha, beta, sem), batch of 1."""
    xs, ys, zs = (torch.tensor(a, dtype=torch.float32) for a in grid.axis_centres())
    return push_prior(
        *(torch.from_numpy(a)[None] for a in (belief.alpha, belief.beta, belief.sem)),
        torch.from_numpy(zeta.swept.astype(np.float32))[None],
        torch.from_numpy(zeta.start_S.astype(np.float32))[None],
        torch.from_numpy(zeta.end_S.astype(np.float32))[None], xs, ys, zs)


def _params(grid, seed):
    s = _push_sample(np.random.default_rng(seed), grid)
    return PushParams(swept=s["swept"], start_S=s["start"], end_S=s["end"])


# --- zeta encoding, network, wrapper -------------------------------------------------------

def test_zeta_encoding_places_blobs_path_direction_and_heights():
    xs, ys, _ = (torch.as_tensor(a, dtype=torch.float32) for a in GRID.axis_centres())
    start, end = _centre(GRID, 10, 4, 1), _centre(GRID, 10, 9, 1)   # 10 cm along +y
    swept = torch.zeros((1,) + GRID.shape)
    swept[0, 10, 4:10, 0:3] = 1
    zeta = PushTensors(swept, torch.from_numpy(start)[None], torch.from_numpy(end)[None])
    enc = encode_push(zeta, xs, ys, 0.4)[0]
    nz = GRID.shape[2]
    assert enc.shape == (nz + 6,) + GRID.shape[:2]
    torch.testing.assert_close(enc[:nz], swept[0].permute(2, 0, 1))
    start_blob, end_blob, ux, uy, h_start, h_end = enc[nz:]
    assert divmod(int(start_blob.argmax()), GRID.shape[1]) == (10, 4) and start_blob.max() == 1
    assert divmod(int(end_blob.argmax()), GRID.shape[1]) == (10, 9)
    # One sigma beside the path the field is exp(-1/2) of the unit direction (0, 1).
    offset = round(ZETA_SIGMA / GRID.voxel_size)
    assert float(uy[10, 6]) == pytest.approx(1.0) and float(ux.abs().max()) < 1e-6
    assert float(uy[10 + offset, 6]) == pytest.approx(np.exp(-0.5), rel=1e-4)
    torch.testing.assert_close(h_start, torch.full_like(h_start, 0.03 / 0.4))
    torch.testing.assert_close(h_end, h_start)
    still = PushTensors(swept, zeta.start, zeta.start)
    assert torch.isfinite(encode_push(still, xs, ys, 0.4)).all()


@pytest.mark.parametrize("voxel_size", [0.02, 0.01])
def test_shapes_and_alphas_at_least_one(voxel_size):
    grid = VoxelGrid(voxel_size)
    torch.manual_seed(0)
    model = PushModel.create(grid, base_channels=8, levels=3)
    assert model.net.config.in_channels == 3 * grid.shape[2] + NUM_CLASSES + 7
    post, change_p = model.predict(Belief.prior(grid), _params(grid, 0))
    post.validate()
    assert post.alpha.shape == post.beta.shape == change_p.shape == grid.shape
    assert post.sem.shape == grid.shape[:2] + (NUM_CLASSES,)
    for a in (post.alpha, post.beta, post.sem):
        assert (a >= 1.0).all()
    assert change_p.dtype == np.float32 and ((change_p > 0) & (change_p < 1)).all()


def test_batch_predict_equals_single_predict():
    torch.manual_seed(0)
    model = PushModel.create(GRID, base_channels=8, levels=2)
    torch.nn.init.normal_(model.net.head.weight, std=0.05)  # the head starts at zero
    belief = _random_belief(GRID, 1)
    zetas = [_params(GRID, seed) for seed in range(3)]
    batch = model.predict_batch(belief, zetas)
    assert len(batch) == 3 and model.predict_batch(belief, []) == []
    for zeta, (post_b, change_b) in zip(zetas, batch):
        post, change = model.predict(belief, zeta)
        for a, b in ((post.alpha, post_b.alpha), (post.beta, post_b.beta),
                     (post.sem, post_b.sem), (change, change_b)):
            np.testing.assert_allclose(a, b, rtol=1e-5, atol=1e-5)
    assert not np.allclose(batch[0][1], batch[1][1])


def test_beliefs_without_the_change_head_are_the_batch_beliefs_exactly():
    torch.manual_seed(0)
    model = PushModel.create(GRID, base_channels=8, levels=2)
    torch.nn.init.normal_(model.net.head.weight, std=0.05)
    torch.nn.init.normal_(model.net.head.bias, std=0.05)
    belief = _random_belief(GRID, 1)
    zetas = [_params(GRID, seed) for seed in range(3)]
    beliefs = model.predict_beliefs(belief, zetas)
    assert len(beliefs) == 3 and model.predict_beliefs(belief, []) == []
    for post, (post_b, _) in zip(beliefs, model.predict_batch(belief, zetas)):
        for a, b in ((post.alpha, post_b.alpha), (post.beta, post_b.beta),
                     (post.sem, post_b.sem)):
            np.testing.assert_array_equal(a, b)


def test_the_change_blend_mixes_the_beliefs_by_the_change_probability():
    pre, post = _random_belief(GRID, 1), _random_belief(GRID, 2)
    p = np.zeros(GRID.shape, np.float32)
    p[3, :, :] = 1.0  # Column x = 3 changes wholly; in column (5, 0) one voxel half changes.
    p[5, 0, 2] = 0.5
    out = change_blend(pre, post, p)
    np.testing.assert_allclose(out.alpha[3], post.alpha[3])
    np.testing.assert_allclose(out.beta[0], pre.beta[0])
    np.testing.assert_allclose(out.alpha[5, 0, 2], 0.5 * (pre.alpha[5, 0, 2] + post.alpha[5, 0, 2]),
                               rtol=1e-6)
    np.testing.assert_allclose(out.sem[3], post.sem[3])  # Columns by their largest change.
    np.testing.assert_allclose(out.sem[5, 0], 0.5 * (pre.sem[5, 0] + post.sem[5, 0]), rtol=1e-6)
    np.testing.assert_allclose(out.sem[0], pre.sem[0])
    with pytest.raises(MsdmError, match="within"):
        change_blend(pre, post, p + 1.0)
    with pytest.raises(MsdmError, match="one shape"):
        change_blend(pre, post, p[:, :, :3])


def test_predict_refuses_another_grid_or_bad_params():
    model = PushModel.create(GRID, base_channels=8, levels=1)
    with pytest.raises(MsdmError, match="voxel size 0.01 m differs"):
        model.predict(Belief.prior(VoxelGrid(0.01)), _params(GRID, 0))
    p = _params(GRID, 0)
    with pytest.raises(MsdmError, match="push 0: swept shape"):
        model.predict(Belief.prior(GRID), PushParams(p.swept[:-1], p.start_S, p.end_S))
    with pytest.raises(MsdmError, match="push 0: end_S must be 3 finite metres"):
        model.predict(Belief.prior(GRID), PushParams(p.swept, p.start_S, np.full(3, np.nan)))
    other = MotionField(np.zeros((4, 4, 2), np.float32), np.ones((4, 4), bool))
    with pytest.raises(MsdmError, match="push 0: prior motion field of shape"):
        model.predict(Belief.prior(GRID), PushParams(p.swept, p.start_S, p.end_S, other))


# --- push dataset --------------------------------------------------------------------------

def test_push_shard_round_trip_and_refusals(dataset, tmp_path):
    m = read_push_manifest(dataset)
    assert m.shape == GRID.shape and m.num_views == NUM_VIEWS and len(m.shards) == 8
    assert not list(dataset.glob("*.tmp"))
    with np.load(dataset / m.shards[0]) as npz:
        assert npz["hits"].dtype == np.float16 and npz["swept"].dtype == np.uint8
        assert npz["start"].dtype == np.float32 and npz["push_height"].shape == ()
    with pytest.raises(MsdmError, match="is not an msdm-maps/1 manifest"):
        read_manifest(dataset)
    s = _push_sample(np.random.default_rng(1))
    with pytest.raises(MsdmError, match=r"swept has shape \(40, 20, 19\)"):
        write_push_shard(tmp_path / "bad.npz", **{**s, "swept": s["swept"][..., :-1]})
    with pytest.raises(MsdmError, match="start = .* is not finite"):
        write_push_shard(tmp_path / "bad.npz", **{**s, "start": np.array([np.nan, 0, 0])})
    assert not (tmp_path / "bad.npz").exists()


def test_sequences_are_seeded_and_mirroring_negates_x(dataset):
    plain = PushDataset(dataset, max_views=10, seed=3)
    mirrored = PushDataset(dataset, max_views=10, seed=3, augment=True)
    nx = GRID.shape[0]
    flips = 0
    for a, b in epoch_pairs(plain, mirrored, 2):
        assert 1 <= a.hits.shape[0] <= NUM_VIEWS
        if torch.equal(a.start, b.start):
            torch.testing.assert_close(a.gt_occ_post, b.gt_occ_post)
            continue
        flips += 1
        for name in ("gt_occ_pre", "gt_occ_post", "gt_sem_pre", "gt_sem_post", "swept"):
            torch.testing.assert_close(getattr(b, name), getattr(a, name).flip(0))
        for name in ("hits", "free", "sem"):
            torch.testing.assert_close(getattr(b, name), getattr(a, name).flip(1))
        torch.testing.assert_close(b.start, a.start * torch.tensor([-1.0, 1.0, 1.0]))
        # The mirrored point lies in the mirrored voxel.
        i_a, _ = GRID.index_of(a.end.numpy())
        i_b, _ = GRID.index_of(b.end.numpy())
        assert i_b[0] == nx - 1 - i_a[0] and (i_b[1:] == i_a[1:]).all()
    assert flips > 0
    again = PushDataset(dataset, max_views=10, seed=3)
    again.set_epoch(1)
    torch.testing.assert_close(again[1].hits, plain[1].hits)
    batch = collate_pushes([plain[0], plain[1]])
    assert batch.start.shape == (2, 3) and batch.swept.shape == (2,) + GRID.shape
    assert batch.valid.sum(1).tolist() == [plain[0].hits.shape[0], plain[1].hits.shape[0]]


# --- training ------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def trained(dataset, tmp_path_factory):
    """Two epochs of training on the naive beliefs: (weights file, metrics)."""
    out = tmp_path_factory.mktemp("trained") / "push.pt"
    return out, train_push(_config(dataset, out))


def test_training_writes_files_and_loss_decreases(trained):
    out, metrics = trained
    assert metrics["epochs_completed"] == 2
    first, last = metrics["history"]
    assert last["train_loss"] < first["train_loss"]
    for key in ("val_occ_iou", "val_occ_ece", "val_sem_miou", "val_change_iou",
                "val_baseline_occ_iou", "val_baseline_occ_ece", "val_baseline_sem_miou"):
        assert 0.0 <= last[key] <= 1.0
    card = json.loads(card_path(out).read_text())
    assert card["config"]["kind"] == "push" and card["pre_push_beliefs"]["source"] == "naive update"
    assert card["data"]["train_pushes"] == 6 and card["data"]["val_pushes"] == 2
    assert card["metrics"]["val_baseline_occ_iou"] == pytest.approx(last["val_baseline_occ_iou"])
    assert PushModel.load(out, GRID).net.config.base_channels == 8


def test_resume_continues_at_the_right_epoch_and_is_deterministic(dataset, trained, tmp_path):
    straight_file, straight = trained
    first = train_push(_config(dataset, tmp_path / "b.pt", epochs=1))
    assert first["epochs_completed"] == 1
    resumed = train_push(_config(dataset, tmp_path / "b.pt", epochs=2))
    assert [h["epoch"] for h in resumed["history"]] == [1, 2]
    assert resumed["history"] == straight["history"]
    a = PushModel.load(straight_file).net.state_dict()
    b = PushModel.load(tmp_path / "b.pt").net.state_dict()
    assert all(torch.equal(a[k], b[k]) for k in a)
    with pytest.raises(MsdmError, match="checkpoint .* lr"):
        train_push(_config(dataset, tmp_path / "b.pt", epochs=3, lr=1e-4))
    with pytest.raises(MsdmError, match="is a push checkpoint, not completion"):
        net = CompletionModel.create(GRID, base_channels=4, levels=1).net
        resume_checkpoint(tmp_path / "b.ckpt", resume_fields={}, net=net,
                          optimizer=torch.optim.Adam(net.parameters()), what="completion")


def test_the_kl_weight_anneals_up_to_its_cap(dataset, tmp_path, monkeypatch):
    weights = []
    losses = train_push_module._push_losses

    def recording(out, batch, config, kl_weight):
        weights.append(kl_weight)
        return losses(out, batch, config, kl_weight)

    monkeypatch.setattr(train_push_module, "_push_losses", recording)
    train_push(_config(dataset, tmp_path / "k.pt", epochs=3, anneal_epochs=1, max_kl_weight=0.25))
    assert sorted(set(weights)) == [0.0, 0.25]
    assert weights[0] == 0.0 and weights[-1] == 0.25
    with pytest.raises(MsdmError, match="max_kl_weight must be in"):
        train_push(_config(dataset, tmp_path / "m.pt", max_kl_weight=0.0))


def test_validation_every_few_epochs_and_always_the_last(dataset, tmp_path):
    metrics = train_push(_config(dataset, tmp_path / "c.pt", epochs=3, validate_every=2))
    validated = ["val_occ_iou" in h for h in metrics["history"]]
    assert validated == [False, True, True] and "val_occ_iou" in metrics
    with pytest.raises(MsdmError, match="validate_every must be in"):
        train_push(_config(dataset, tmp_path / "d.pt", validate_every=0))


def test_training_on_completion_beliefs(dataset, tmp_path):
    torch.manual_seed(0)
    v_o = tmp_path / "completion.pt"
    CompletionModel.create(GRID, base_channels=4, levels=1).save(v_o, {})
    out = tmp_path / "push.pt"
    metrics = train_push(_config(dataset, out, epochs=1, completion_weights=str(v_o)))
    assert np.isfinite(metrics["val_loss"])
    beliefs = json.loads(card_path(out).read_text())["pre_push_beliefs"]
    assert beliefs["source"] == "completion model v_o" and len(beliefs["sha256"]) == 64
    fine = tmp_path / "fine.pt"
    CompletionModel.create(VoxelGrid(0.01), base_channels=4, levels=1).save(fine, {})
    with pytest.raises(MsdmError, match="voxel size 0.01 m, not 0.02 m"):
        train_push(_config(dataset, tmp_path / "x.pt", completion_weights=str(fine)))


def test_config_loads_from_yaml():
    cfg = yaml_load_typed(schema=PushTrainConfig,
                          data="data_dir: pushes\ncompletion_weights: ''\nepochs: 3\n")
    assert (cfg.data_dir, cfg.completion_weights, cfg.epochs) == ("pushes", "", 3)
    assert cfg.checkpoint().name == "push.ckpt"


@pytest.mark.parametrize("path", sorted(TRAIN_CONFIGS.glob("push*.yaml")), ids=lambda p: p.name)
def test_the_committed_push_training_configs_load(path):
    cfg = yaml_load_typed(schema=PushTrainConfig, filename=str(path))
    assert cfg.data_dir and cfg.epochs > 0


# --- weight files --------------------------------------------------------------------------

def test_weights_refusals(tmp_path):
    torch.manual_seed(0)
    completion = tmp_path / "completion.pt"
    CompletionModel.create(GRID, base_channels=4, levels=1).save(completion, {})
    with pytest.raises(MsdmError, match="holds a 'completion' model, not 'push'"):
        PushModel.load(completion)
    push = tmp_path / "push.pt"
    PushModel.create(GRID, base_channels=8, levels=1).save(push, {"metrics": {}})
    with pytest.raises(MsdmError, match="holds a 'push' model, not 'completion'"):
        CompletionModel.load(push)
    with pytest.raises(MsdmError, match="voxel size 0.02 m, not 0.01 m"):
        PushModel.load(push, VoxelGrid(0.01))
    push.write_bytes(push.read_bytes()[:100])
    with pytest.raises(MsdmError, match="push.pt does not match the sha256"):
        PushModel.load(push)


def test_untrained_push_model_predicts_the_geometric_prior():
    """The residual head starts at zero: v_a before training = the push prior."""
    model = PushModel.create(GRID, base_channels=8, levels=2)
    belief = _random_belief(GRID, 1)
    belief.alpha += 0.5  # above the residual's 0.5 evidence floor
    belief.beta += 0.5
    belief.sem += 0.5
    zeta = _params(GRID, 0)
    post, _ = model.predict(belief, zeta)
    alpha, beta, sem = _geometric_prior(belief, zeta)
    # The residual's evidence floor applies to the prior too.
    alpha, beta, sem = (residual_concentration(t, torch.zeros_like(t)) for t in (alpha, beta, sem))
    np.testing.assert_allclose(post.p_occupied(), (alpha / (alpha + beta))[0].numpy(), atol=1e-4)
    np.testing.assert_allclose(post.sem, sem[0].numpy(), rtol=1e-4)


def test_untrained_planar_push_model_predicts_the_planar_prior():
    model = PushModel.create(GRID, base_channels=8, levels=2, prior="planar")
    belief = _random_belief(GRID, 2)
    belief.alpha += 0.5
    belief.beta += 0.5
    belief.sem += 0.5
    zeta = _params(GRID, 1)
    post, _ = model.predict(belief, zeta)
    alpha, beta, _ = planar_push_prior(
        *(torch.from_numpy(a)[None] for a in (belief.alpha, belief.beta, belief.sem)),
        *(torch.from_numpy(a.astype(np.float32))[None]
          for a in (zeta.swept, zeta.start_S, zeta.end_S)), GRID)
    alpha, beta = (residual_concentration(t, torch.zeros_like(t)) for t in (alpha, beta))
    np.testing.assert_allclose(post.p_occupied(), (alpha / (alpha + beta))[0].numpy(), atol=1e-4)


@pytest.mark.parametrize("prior", ["corridor", "planar"])
def test_the_output_carries_the_prior_the_residual_was_made_over(prior):
    """``PushNetOutput.prior`` is ``PushNet.prior``'s belief, so a caller that wants both
    (``experiments/evaluate_push_model.py``) plays the push out once."""
    net = PushModel.create(GRID, base_channels=8, levels=2, prior=prior).net.eval()
    belief = _random_belief(GRID, 3)
    zeta = _params(GRID, 2)
    pre = BeliefTensors(*(torch.from_numpy(a)[None] for a in (belief.alpha, belief.beta,
                                                                belief.sem)))
    push = PushTensors(*(torch.from_numpy(a.astype(np.float32))[None]
                         for a in (zeta.swept, zeta.start_S, zeta.end_S)))
    with torch.no_grad():
        out, again = net(pre, push), net.prior(pre, push)
    assert all(torch.equal(a, b) for a, b in zip(out.prior, again))


def test_the_prior_is_named_in_the_weights_and_a_fine_tune_may_change_it(dataset, trained,
                                                                         tmp_path):
    corridor_file, _ = trained
    config = PushModel.load(corridor_file).net.config.to_dict()
    assert config["prior"] == "corridor"
    del config["prior"]  # weights written before the planar prior
    assert PushNetConfig.from_dict(config).prior == "corridor"
    with pytest.raises(ValueError, match="prior must be one of corridor, planar, got 'ahead'"):
        PushNetConfig.from_dict({**config, "prior": "ahead"})
    out = tmp_path / "planar.pt"
    train_push(_config(dataset, out, epochs=1, prior="planar", init_weights=str(corridor_file)))
    assert PushModel.load(out).net.config.prior == "planar"
    with pytest.raises(MsdmError, match="training config: prior must be one of"):
        train_push(_config(dataset, tmp_path / "x.pt", prior="ahead"))


def test_semantic_head_keeps_the_order_of_the_object_classes():
    """A push moves objects, it does not relabel them: whatever the head's weights, every
    column ranks the object classes as the prior does; only background may change place."""
    torch.manual_seed(0)
    model = PushModel.create(GRID, base_channels=8, levels=2)
    torch.nn.init.normal_(model.net.head.weight, std=0.5)
    belief = _random_belief(GRID, 2)
    belief.sem += 0.5  # above the residual's evidence floor
    zeta = _params(GRID, 1)
    post, _ = model.predict(belief, zeta)
    _, _, prior_sem = _geometric_prior(belief, zeta)
    prior_objects = prior_sem[0, ..., 1:].numpy()
    np.testing.assert_array_equal(post.sem[..., 1:].argsort(-1, kind="stable"),
                                  prior_objects.argsort(-1, kind="stable"))
    assert not np.allclose(post.sem, prior_sem[0].numpy(), rtol=1e-2)
    # Background's place among the classes: the number of object classes above it.
    def background_rank(sem):
        return (sem[..., 1:] > sem[..., :1]).sum(-1)

    assert (background_rank(post.sem) != background_rank(prior_sem[0].numpy())).any()
