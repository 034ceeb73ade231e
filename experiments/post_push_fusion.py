"""Does the map lose what it knew by starting over after a push? Fuse the map from before
msdm's push with the map after it, and score both against the scene the push left.

    OMP_NUM_THREADS=1 python experiments/post_push_fusion.py \\
        --scenes experiments/scenes/handcrafted --config diagrams/episode_cautious_pushes.yaml \\
        --out experiments/post_push_fusion_hc.json --workers 2

For each scene (``*.yaml`` of ``--scenes``) it runs msdm and, for reference, msm (budget 10,
seed 0, kinematic views, as ``msdm evaluate`` runs them) and keeps, of msdm's episode, the map
just before its first executed push, M0 (the views before the push), and the final map, M1
(the views after it: with ``push_reset.region: map`` the map starts over at the push). Each
fused map keeps M1 inside a *region* and mixes in M0 outside it by a *rule*, and is scored
(occupancy IoU) against the final ground truth, as the episode's own map is:

* regions: ``changed``, the columns whose ground truth the push changed, grown by two voxels
  (an oracle: no policy knows them); ``corridor``, ``push_reset``'s corridor around the push
  line (10 cm either side, 5 cm behind its start, 15 cm past its end).
* rules: ``confident``, per voxel the more confident of M0 and M1 (|p - 0.5|); ``fill``, M0
  only where M1 is unsure (0.1 < p < 0.9) and M0 is not.

If fusing gains little even in the ``changed`` region, the views after a push rebuild what the
map knew before it, and the cost of a push lies in the scene it leaves, not in the map it
forgets (``experiments/pushes.md``, "Nor does the map forget what it knew").
"""

import argparse
import dataclasses
import json
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from scipy import ndimage

from msdm_drake.eval.episode import run_episode
from msdm_drake.eval.results import executed_pushes
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.metrics import occupancy_iou
from msdm_drake.planning.push_reset import PushResetConfig, disturbed_columns
from msdm_drake.systems.episode_diagram import EpisodeConfig, load_episode_config

#: Fusion rules (module docstring).
RULES = ("confident", "fill")
#: Regions where the final map is kept as it is (module docstring).
REGIONS = ("changed", "corridor")
#: A map voxel is sure when its occupancy probability is at most 0.1 or at least 0.9.
_SURE = 0.4
BUDGET, SEED = 10, 0


def fuse(p_before: np.ndarray, p_after: np.ndarray, keep_after: np.ndarray,
         rule: str) -> np.ndarray:
    """The fused occupancy probabilities: ``p_after`` in the columns ``keep_after`` ((X, Y)
    bool) and, elsewhere, ``p_before`` where ``rule`` prefers it (module docstring)."""
    sure_before, sure_after = np.abs(p_before - 0.5), np.abs(p_after - 0.5)
    if rule == "confident":
        prefer = sure_before > sure_after
    elif rule == "fill":
        prefer = (sure_after < _SURE) & (sure_before >= _SURE)
    else:
        raise ValueError(f"unknown fusion rule {rule!r}; expected one of {RULES}")
    return np.where(prefer & ~keep_after[:, :, None], p_before, p_after)


def changed_columns(truth_before: np.ndarray, truth_after: np.ndarray) -> np.ndarray:
    """(X, Y) bool: the columns where the two occupancy grids differ, grown by two voxels."""
    return ndimage.binary_dilation((truth_before != truth_after).any(axis=2), iterations=2)


def _maps(scene: Path, agent: str, config: EpisodeConfig) -> tuple[dict, list]:
    """The episode's record and, per step then for the final state, (p_occ, truth)."""
    seen = []

    def observer(_step, belief, truth):
        seen.append((belief.p_occupied().astype(np.float32), truth.occupancy.copy()))

    return run_episode(scene, agent, BUDGET, SEED, config, observer=observer), seen


def scene_row(scene: Path, config: EpisodeConfig) -> dict:
    """msm's and msdm's final IoU on ``scene``, and the fused maps' when msdm pushed."""
    msm, _ = _maps(scene, "msm", config)
    msdm, seen = _maps(scene, "msdm", config)
    row = {"scene": scene.stem, "msm": msm["final"]["occ_iou"], "msdm": msdm["final"]["occ_iou"]}
    pushes = executed_pushes(msdm["steps"])
    if not pushes or pushes[0] == 0:
        return row
    (p_before, truth_before), (p_after, truth_after) = seen[pushes[0] - 1], seen[-1]
    push = msdm["steps"][pushes[0]]["push"]
    regions = {
        "changed": changed_columns(truth_before, truth_after),
        "corridor": disturbed_columns(VoxelGrid(config.voxel_size), np.array(push["start"]),
                                      np.array(push["end"]), PushResetConfig(region="corridor")),
    }
    row["before_push"] = occupancy_iou(p_before, truth_before)
    row["before_push_against_after"] = occupancy_iou(p_before, truth_after)
    for name, region in regions.items():
        for rule in RULES:
            row[f"{name}:{rule}"] = occupancy_iou(fuse(p_before, p_after, region, rule),
                                                  truth_after)
    return row


def summary(rows: list[dict]) -> dict:
    """Means over the episodes in which msdm pushed, each variant's mean difference to msdm's
    own map and to msm's, and the scenes it wins / loses against msm by more than 0.005."""
    pushed = [r for r in rows if "before_push" in r]
    out = {"scenes": len(rows), "pushed": len(pushed),
           "msm_mean": float(np.mean([r["msm"] for r in rows])),
           "msdm_mean": float(np.mean([r["msdm"] for r in rows]))}
    if not pushed:
        return out
    msm = np.array([r["msm"] for r in pushed])
    msdm = np.array([r["msdm"] for r in pushed])
    variants = ["msdm", "before_push_against_after"] + [
        f"{g}:{rule}" for g in REGIONS for rule in RULES]
    for name in variants:
        v = np.array([r[name] for r in pushed])
        out[name] = {"mean": float(v.mean()), "minus_msdm": float((v - msdm).mean()),
                     "minus_msm": float((v - msm).mean()),
                     "won": int(np.sum(v > msm + 0.005)), "lost": int(np.sum(v < msm - 0.005))}
    out["msm_pushed_mean"] = float(msm.mean())
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", required=True, help="a folder of scene files (*.yaml)")
    parser.add_argument("--config", default="diagrams/episode_cautious_pushes.yaml")
    parser.add_argument("--out", required=True, help="the JSON file to write")
    parser.add_argument("--workers", type=int, default=1)
    args = parser.parse_args()
    scenes = sorted(Path(args.scenes).glob("*.yaml"))
    if not scenes:
        raise SystemExit(f"post_push_fusion: no *.yaml scenes in {args.scenes}")
    config = load_episode_config(args.config)
    config.planner = dataclasses.replace(config.planner, kinematic_views=True)
    with ProcessPoolExecutor(max(1, args.workers)) as pool:
        rows = list(pool.map(scene_row, scenes, [config] * len(scenes)))
    out = {"scenes": args.scenes, "config": args.config, "summary": summary(rows), "rows": rows}
    Path(args.out).write_text(json.dumps(out, indent=1) + "\n")
    json.dump(out["summary"], sys.stdout, indent=1)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
