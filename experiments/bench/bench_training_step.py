"""What one v_o training step costs: forward, loss and backward at one batch of real sequences.

    OMP_NUM_THREADS=2 python experiments/bench/bench_training_step.py --data data/maps \
        --out experiments/bench/training_step.json

One step of ``train_completion`` (the first view of each of ``--batch`` training scenes from
the prior, the shipped architecture, random weights, the full KL weight), median wall time of
``--repeats`` runs after a warm-up, split into the network's forward pass, the loss and the
backward pass. The occupancy loss is timed twice: ``evidential_beta_loss`` (the closed form)
and the same loss as the two-class Dirichlet of stacked (occupied, free) concentrations,
which is how it was computed before; the two agree (``tests/test_evidential_loss.py``).
"""

import argparse
import json
import os
import statistics
import time

import torch
import torch.nn.functional as F

from msdm_drake.eval.results import write_json_atomic
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.evidential_loss import evidential_beta_loss, evidential_dirichlet_loss
from msdm_drake.learning.map_dataset import MapDataset, collate_sequences, read_manifest
from msdm_drake.learning.networks import EvidenceTensors, prior_belief
from msdm_drake.mapping.belief import NUM_CLASSES
from msdm_drake.mapping.grid import VoxelGrid


def _stacked_beta_loss(alpha, beta, target, *, kl_weight, weight, reduction):
    """The occupancy loss as the stacked two-class Dirichlet loss (the form before)."""
    return evidential_dirichlet_loss(torch.stack((alpha, beta), -1),
                                     torch.stack((target, 1.0 - target), -1), dim=-1,
                                     kl_weight=kl_weight, weight=weight, reduction=reduction)


def _time_step(net, belief, evidence, gt_occ, onehot, occupancy_loss, repeats: int) -> dict:
    """Median forward / loss / backward seconds of one step with ``occupancy_loss``."""
    parts = {"forward_s": [], "loss_s": [], "backward_s": []}
    for i in range(repeats + 1):
        net.zero_grad(set_to_none=True)
        t0 = time.perf_counter()
        out = net(belief, evidence)
        t1 = time.perf_counter()
        occ = occupancy_loss(out.belief.alpha, out.belief.beta, gt_occ, kl_weight=1.0,
                             weight=None, reduction="none").mean()
        sem = evidential_dirichlet_loss(out.belief.sem, onehot, dim=-1, kl_weight=0.1)
        loss = occ + sem
        t2 = time.perf_counter()
        loss.backward()
        t3 = time.perf_counter()
        if i:  # the first run is the warm-up
            for key, value in zip(parts, (t1 - t0, t2 - t1, t3 - t2)):
                parts[key].append(value)
    result = {key: statistics.median(values) for key, values in parts.items()}
    result["step_s"] = sum(result.values())
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="data/maps")
    parser.add_argument("--batch", type=int, default=8)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--out")
    args = parser.parse_args()
    manifest = read_manifest(args.data)
    dataset = MapDataset(args.data, list(range(args.batch)), max_views=1, seed=0)
    batch = collate_sequences([dataset[i] for i in range(args.batch)])
    torch.manual_seed(0)
    net = CompletionModel.create(VoxelGrid(manifest.voxel_size), evidential=True,
                                 base_channels=16, levels=3, evidence_residual="log").net
    belief = prior_belief(args.batch, tuple(batch.gt_occ.shape[1:]), NUM_CLASSES)
    evidence = EvidenceTensors(batch.hits[:, 0], batch.free[:, 0], batch.sem[:, 0])
    onehot = F.one_hot(batch.gt_sem, NUM_CLASSES).float()
    result = {"cores": os.cpu_count(), "torch_threads": torch.get_num_threads(),
              "load_average": os.getloadavg()[0], "batch": args.batch,
              "grid": list(manifest.shape), "repeats": args.repeats}
    for name, loss in (("closed_form", evidential_beta_loss),
                       ("stacked_dirichlet", _stacked_beta_loss)):
        result[name] = _time_step(net, belief, evidence, batch.gt_occ, onehot, loss,
                                  args.repeats)
    result["speed_up"] = result["stacked_dirichlet"]["step_s"] / result["closed_form"]["step_s"]
    print(json.dumps(result, indent=2))
    if args.out:
        write_json_atomic(args.out, result)


if __name__ == "__main__":
    main()
