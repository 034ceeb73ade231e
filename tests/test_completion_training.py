"""Map dataset, training of v_o (loss, files, resume, determinism) and weight-file refusals."""

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import torch
import torch.nn.functional as F
from column_views import column_views
from pydrake.common.yaml import yaml_load_typed
from tiny_datasets import dataset_fixture, epoch_pairs

from msdm_drake.config_files import load_config
from msdm_drake.errors import MsdmError
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.evidential_loss import evidential_beta_loss, evidential_dirichlet_loss
from msdm_drake.learning.map_dataset import (
    MapDataset,
    collate_sequences,
    read_manifest,
    split_scenes,
    write_manifest,
    write_map_shard,
)
from msdm_drake.learning.networks import BeliefTensors, NetOutput
from msdm_drake.learning.train_completion import (
    CompletionTrainConfig,
    _step_losses,
    train_completion,
)
from msdm_drake.learning.weights import card_path, load_weights, save_weights
from msdm_drake.mapping.belief import NUM_CLASSES
from msdm_drake.mapping.grid import VoxelGrid

GRID = VoxelGrid(0.02)  # 40 x 20 x 20
NUM_VIEWS = 6


def _scene(rng):
    """Boxes standing on the board, and per-view evidence of the columns each view sees."""
    nx, ny, nz = GRID.shape
    occ = np.zeros(GRID.shape, np.uint8)
    sem = np.zeros((nx, ny), np.uint8)
    for _ in range(rng.integers(1, 4)):
        x0, y0 = rng.integers(0, nx - 8), rng.integers(0, ny - 6)
        w, d, h = rng.integers(3, 8), rng.integers(3, 6), rng.integers(3, nz - 4)
        occ[x0:x0 + w, y0:y0 + d, :h] = 1
        sem[x0:x0 + w, y0:y0 + d] = rng.integers(1, NUM_CLASSES)
    hits, free, votes = column_views(rng, occ, sem, NUM_VIEWS, 0.4)
    return dict(gt_occ=occ, gt_sem=sem, hits=hits, free=free, sem=votes,
                views=np.arange(NUM_VIEWS))


dataset = dataset_fixture("scene", _scene, write_map_shard, write_manifest, GRID, NUM_VIEWS,
                          seed=0)


def _config(dataset, out, **kw):
    base = dict(data_dir=str(dataset), out_file=str(out), epochs=2, lr=3e-3, batch_size=2,
                seed=0, anneal_epochs=0, base_channels=8, levels=2, val_fraction=0.25,
                max_views=4, progress=False)
    return CompletionTrainConfig(**{**base, **kw})


# --- dataset -------------------------------------------------------------------------------

def test_shard_round_trip_and_atomic_write(dataset):
    m = read_manifest(dataset)
    assert m.shape == GRID.shape and m.num_views == NUM_VIEWS and len(m.shards) == 8
    assert not list(dataset.glob("*.tmp"))
    with np.load(dataset / m.shards[0]) as npz:
        assert npz["hits"].dtype == np.float16 and npz["gt_occ"].dtype == np.uint8
        assert npz["sem"].shape == (NUM_VIEWS,) + GRID.shape[:2] + (NUM_CLASSES,)
    with pytest.raises(MsdmError, match="hits has shape"):
        s = _scene(np.random.default_rng(1))
        s["hits"] = s["hits"][:, :-1]
        write_map_shard(dataset / "bad.npz", **s)


def test_sequences_are_seeded_without_replacement_and_mirrored(dataset):
    plain = MapDataset(dataset, max_views=10, seed=3)
    lengths = set()
    for epoch in range(4):
        plain.set_epoch(epoch)
        for i in range(len(plain)):
            item = plain[i]
            lengths.add(item.hits.shape[0])
            assert 1 <= item.hits.shape[0] <= NUM_VIEWS
    assert len(lengths) > 1
    again = MapDataset(dataset, max_views=10, seed=3)
    again.set_epoch(3)
    torch.testing.assert_close(again[2].hits, plain[2].hits)
    # Views without replacement: every chosen row of evidence is distinct.
    item = plain[0]
    rows = {tuple(np.flatnonzero(h.numpy())) for h in item.hits}
    assert len(rows) == item.hits.shape[0]
    mirrored = MapDataset(dataset, max_views=10, seed=3, augment=True)
    flips = 0
    for a, b in epoch_pairs(plain, mirrored, 4):
        if torch.equal(a.gt_occ, b.gt_occ):
            torch.testing.assert_close(a.hits, b.hits)
            continue
        flips += 1
        torch.testing.assert_close(b.gt_occ, a.gt_occ.flip(0))
        torch.testing.assert_close(b.gt_sem, a.gt_sem.flip(0))
        torch.testing.assert_close(b.hits, a.hits.flip(1))
        torch.testing.assert_close(b.free, a.free.flip(1))
        torch.testing.assert_close(b.sem, a.sem.flip(1))
    assert flips > 0
    batch = collate_sequences([plain[0], plain[1]])
    assert batch.valid.sum(1).tolist() == [plain[0].hits.shape[0], plain[1].hits.shape[0]]


def test_min_views_bounds_the_sequence_lengths(dataset):
    lengths = set()
    long_only = MapDataset(dataset, max_views=5, seed=3, min_views=4)
    for epoch in range(6):
        long_only.set_epoch(epoch)
        lengths |= {long_only[i].hits.shape[0] for i in range(len(long_only))}
    assert lengths == {4, 5}


def test_bad_datasets_are_refused(tmp_path):
    with pytest.raises(MsdmError, match="has no manifest.json"):
        read_manifest(tmp_path)
    write_manifest(tmp_path, voxel_size=0.02, shape=GRID.shape, num_classes=NUM_CLASSES,
                   num_views=NUM_VIEWS, shards=["a.npz"])
    with pytest.raises(MsdmError, match="names shard a.npz, which does not exist"):
        read_manifest(tmp_path)
    (tmp_path / "a.npz").write_bytes(b"garbage")
    with pytest.raises(MsdmError, match="a.npz is unreadable"):
        MapDataset(tmp_path)[0]


def test_split_is_by_scene_and_seeded():
    train, val = split_scenes(10, 0.2, seed=5)
    assert len(val) == 2 and sorted(train + val) == list(range(10))
    assert split_scenes(10, 0.2, seed=5) == (train, val)
    assert len(split_scenes(3, 0.1, seed=0)[1]) == 1


# --- training ------------------------------------------------------------------------------

def test_training_writes_files_and_loss_decreases(dataset, tmp_path):
    out = tmp_path / "completion.pt"
    metrics = train_completion(_config(dataset, out))
    assert metrics["epochs_completed"] == 2 and len(metrics["history"]) == 2
    first, last = metrics["history"]
    assert last["train_loss"] < first["train_loss"]
    assert 0.0 <= last["val_occ_iou"] <= 1.0 and 0.0 <= last["val_occ_ece"] <= 1.0
    assert out.is_file() and card_path(out).is_file() and out.with_suffix(".ckpt").is_file()
    card = json.loads(card_path(out).read_text())
    assert card["grid"] == {"voxel_size": 0.02, "shape": [40, 20, 20]}
    assert card["data"]["train_scenes"] == 6 and card["data"]["val_scenes"] == 2
    assert card["metrics"]["val_occ_iou"] == pytest.approx(last["val_occ_iou"])
    model = CompletionModel.load(out, GRID, evidential=True)
    assert model.evidential


def test_resume_continues_at_the_right_epoch_and_is_deterministic(dataset, tmp_path):
    straight = train_completion(_config(dataset, tmp_path / "a.pt"))
    first = train_completion(_config(dataset, tmp_path / "b.pt", epochs=1))
    assert first["epochs_completed"] == 1
    resumed = train_completion(_config(dataset, tmp_path / "b.pt", epochs=2))
    assert [h["epoch"] for h in resumed["history"]] == [1, 2]
    assert resumed["history"] == straight["history"]
    a = CompletionModel.load(tmp_path / "a.pt").net.state_dict()
    b = CompletionModel.load(tmp_path / "b.pt").net.state_dict()
    assert all(torch.equal(a[k], b[k]) for k in a)
    with pytest.raises(MsdmError, match="checkpoint .* lr"):
        train_completion(_config(dataset, tmp_path / "b.pt", epochs=3, lr=1e-4))


def test_a_checkpoint_of_other_data_in_the_same_directory_is_refused(dataset, tmp_path):
    data = tmp_path / "maps"
    shutil.copytree(dataset, data)
    train_completion(_config(data, tmp_path / "c.pt", epochs=1))
    manifest = json.loads((data / "manifest.json").read_text())
    manifest["generation"] = {"seed": 12345}  # Regenerated with another seed.
    (data / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(MsdmError, match="checkpoint .* data_manifest"):
        train_completion(_config(data, tmp_path / "c.pt", epochs=2))


def test_time_limit_stops_after_an_epoch_and_still_writes_weights(dataset, tmp_path):
    out = tmp_path / "short.pt"
    metrics = train_completion(_config(dataset, out, epochs=3, max_minutes=1e-6))
    assert metrics["epochs_completed"] == 1 and metrics["stopped_early"]
    assert json.loads(card_path(out).read_text())["training"]["stopped_early"]


def test_fine_tuning_starts_from_the_weights_and_records_them(dataset, tmp_path):
    parent = tmp_path / "parent.pt"
    trained = train_completion(_config(dataset, parent, epochs=1))
    parent_card = json.loads(card_path(parent).read_text())
    # One epoch at a tiny learning rate keeps the parent's weights and validation loss.
    child = tmp_path / "child.pt"
    tuned = train_completion(_config(dataset, child, epochs=1, lr=1e-9, min_views=3,
                                     init_weights=str(parent)))
    fresh = train_completion(_config(dataset, tmp_path / "fresh.pt", epochs=1, lr=1e-9))
    a = CompletionModel.load(parent).net.state_dict()
    b = CompletionModel.load(child).net.state_dict()
    assert all(torch.allclose(a[k].float(), b[k].float(), atol=1e-5) for k in a)
    assert tuned["val_loss"] == pytest.approx(trained["val_loss"], rel=1e-4)
    assert tuned["val_loss"] != pytest.approx(fresh["val_loss"], rel=1e-3)  # not a random start
    card = json.loads(card_path(child).read_text())["training"]
    assert card["initialised_from"]["sha256"] == parent_card["sha256"]
    parent_time = parent_card["training"]["time_s"]
    assert parent_card["training"]["total_time_s"] == parent_time
    assert card["total_time_s"] == pytest.approx(card["time_s"] + parent_time, abs=0.11)
    assert card["min_views"] == 3
    with pytest.raises(MsdmError, match="init_weights .* differs"):
        train_completion(_config(dataset, tmp_path / "wide.pt", epochs=1, base_channels=4,
                                 init_weights=str(parent)))
    with pytest.raises(MsdmError, match="init_weights .*: no such weights file"):
        train_completion(_config(dataset, tmp_path / "x.pt", init_weights=str(tmp_path / "no")))
    with pytest.raises(MsdmError, match="min_views 5 exceeds max_views 4"):
        train_completion(_config(dataset, tmp_path / "x.pt", min_views=5))


def test_plain_twin_trains(dataset, tmp_path):
    out = tmp_path / "plain.pt"
    metrics = train_completion(_config(dataset, out, epochs=1, plain=True))
    assert np.isfinite(metrics["val_loss"])
    assert not CompletionModel.load(out, GRID).evidential
    with pytest.raises(MsdmError, match="plain completion model, not evidential"):
        CompletionModel.load(out, GRID, evidential=True)


def test_semantic_kl_weight_scales_only_the_semantic_kl_term():
    torch.manual_seed(0)
    shape = (1, 4, 3, 2)
    alpha, beta = 1.0 + 3.0 * torch.rand(shape), 1.0 + 3.0 * torch.rand(shape)
    sem = 1.0 + 3.0 * torch.rand(shape[:3] + (NUM_CLASSES,))
    out = NetOutput(BeliefTensors(alpha, beta, sem), None, None)
    gt_occ = (torch.rand(shape) > 0.5).float()
    onehot = F.one_hot(torch.randint(0, NUM_CLASSES, shape[:3]), NUM_CLASSES).float()

    def loss(semantic_kl_weight, kl_weight=0.7):
        config = CompletionTrainConfig(semantic_kl_weight=semantic_kl_weight)
        return float(_step_losses(out, gt_occ, onehot, config, kl_weight))

    occ = float(evidential_beta_loss(alpha, beta, gt_occ, kl_weight=0.7))
    sem_no_kl = float(evidential_dirichlet_loss(sem, onehot, kl_weight=0.0))
    sem_kl = float(evidential_dirichlet_loss(sem, onehot, kl_weight=1.0)) - sem_no_kl
    assert loss(0.0) == pytest.approx(occ + sem_no_kl, rel=1e-5)
    assert loss(0.5) == pytest.approx(occ + sem_no_kl + 0.5 * 0.7 * sem_kl, rel=1e-5)
    assert loss(1.0) == pytest.approx(occ + sem_no_kl + 0.7 * sem_kl, rel=1e-5)
    with pytest.raises(MsdmError, match="semantic_kl_weight must be in"):
        CompletionTrainConfig(data_dir="d", out_file="o.pt", semantic_kl_weight=-1.0).validate()


def test_config_loads_from_yaml(tmp_path):
    cfg = yaml_load_typed(schema=CompletionTrainConfig,
                          data="data_dir: maps\nepochs: 3\nplain: true\nlr: 0.0005\n")
    assert (cfg.data_dir, cfg.epochs, cfg.plain, cfg.lr) == ("maps", 3, True, 5e-4)
    assert cfg.checkpoint().name == "completion.ckpt"


# --- weight files --------------------------------------------------------------------------

@pytest.fixture()
def saved(tmp_path):
    torch.manual_seed(0)
    model = CompletionModel.create(GRID, base_channels=4, levels=1)
    path = tmp_path / "m.pt"
    model.save(path, {"metrics": {"val_occ_iou": 0.5}})
    return path


def test_weights_round_trip(saved):
    card = json.loads(card_path(saved).read_text())
    assert card["weights_file"] == "m.pt" and len(card["sha256"]) == 64
    assert card["config"]["shape"] == [40, 20, 20] and card["metrics"]["val_occ_iou"] == 0.5
    model = CompletionModel.load(saved, GRID)
    assert model.net.config.base_channels == 4 and model.voxel_size == 0.02


def test_refuses_missing_files(saved, tmp_path):
    with pytest.raises(MsdmError, match="nope.pt does not exist"):
        CompletionModel.load(tmp_path / "nope.pt")
    card_path(saved).unlink()
    with pytest.raises(MsdmError, match="model card .*m.json .* does not exist"):
        CompletionModel.load(saved)


def test_refuses_truncated_or_modified_file(saved):
    data = saved.read_bytes()
    saved.write_bytes(data[: len(data) // 2])
    with pytest.raises(MsdmError, match="m.pt does not match the sha256"):
        CompletionModel.load(saved)


def test_refuses_checksum_mismatch(saved):
    card = json.loads(card_path(saved).read_text())
    card["sha256"] = "0" * 64
    card_path(saved).write_text(json.dumps(card))
    with pytest.raises(MsdmError, match="sha256"):
        CompletionModel.load(saved)


def test_refuses_corrupt_file_even_with_matching_card(saved):
    import hashlib

    saved.write_bytes(b"not a torch file at all")
    card = json.loads(card_path(saved).read_text())
    card["sha256"] = hashlib.sha256(saved.read_bytes()).hexdigest()
    card_path(saved).write_text(json.dumps(card))
    with pytest.raises(MsdmError, match="m.pt is not a weights file msdm_drake wrote"):
        CompletionModel.load(saved)


def test_refuses_wrong_grid(saved):
    with pytest.raises(MsdmError, match="voxel size 0.02 m, not 0.01 m"):
        CompletionModel.load(saved, VoxelGrid(0.01))
    with pytest.raises(MsdmError, match=r"grid \(40, 20, 20\), not \(40, 20, 10\)"):
        load_weights(saved, kind="completion", shape=(40, 20, 10))


def test_refuses_wrong_classes_and_kind(tmp_path):
    config = {"kind": "completion", "voxel_size": 0.02, "shape": [40, 20, 20],
              "num_classes": 14, "evidential": True}
    save_weights(tmp_path / "c.pt", {"w": torch.zeros(1)}, config, {})
    with pytest.raises(MsdmError, match="predicts 14 classes, not 15"):
        CompletionModel.load(tmp_path / "c.pt")
    save_weights(tmp_path / "push.pt", {"w": torch.zeros(1)},
                 {**config, "kind": "push", "num_classes": 15}, {})
    with pytest.raises(MsdmError, match="holds a 'push' model, not 'completion'"):
        CompletionModel.load(tmp_path / "push.pt")


def test_the_shipped_v_o_recipe_is_two_stages_within_an_hour():
    train = Path(__file__).resolve().parents[1] / "experiments" / "train"
    first, second = (load_config(train / name, CompletionTrainConfig,
                                 defaults=CompletionTrainConfig())
                     for name in ("completion.yaml", "completion_long.yaml"))
    assert not first.init_weights and second.init_weights == first.out_file
    assert (first.min_views, second.min_views, second.max_views) == (1, 5, 10)
    assert first.semantic_kl_weight == second.semantic_kl_weight == 0.1
    assert first.max_minutes + second.max_minutes <= 60
    card = json.loads((train.parents[1] / "models" / "completion.json").read_text())
    assert card["training"]["initialised_from"]["file"] == first.out_file
    assert card["training"]["total_time_s"] <= 60 * 60
