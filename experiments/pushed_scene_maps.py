"""Is a scene a push left harder to map, or harder for v_o? (issue #5)

For each push of a push dataset (``msdm generate pushes``), both the scene before the push
and the scene it left are mapped from the prior by the naive update and by the shipped v_o,
from the same ``--views`` random candidate views (seeded by the push's index), and each map is
scored against its own scene's ground truth (occupancy IoU after every view). Pushes that put
an object off the shelf are left out. The pairs ``after - before`` say whether the pushed
scene maps worse, and for which updater:

    python experiments/pushed_scene_maps.py --data data/pushes_tune --pushes 90 \\
        --out experiments/pushed_scene_maps.json                        # about 4 min

(``data/pushes_tune``: ``msdm generate pushes --scenes 200 --seed 7000000 --out
data/pushes_tune --workers 2``.)
"""

import argparse
import json
from pathlib import Path

import numpy as np

from msdm_drake.eval.completion_eval import beliefs_after
from msdm_drake.eval.paired import paired_difference
from msdm_drake.eval.results import write_json_atomic
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.mapping.metrics import occupancy_iou
from msdm_drake.mapping.naive_update import NaiveUpdater, NaiveWeights, observation_evidence
from msdm_drake.scene.scene_file import scene_from_dict
from msdm_drake.scene.station import ShelfStation

#: The two scenes of a push record that are mapped.
SCENES = ("scene_before", "scene_after")


def iou_by_view(updater, grid: VoxelGrid, evidence: list, gt_occ) -> list[float]:
    """Occupancy IoU after each view's ``evidence`` integrated from the prior by ``updater``."""
    return [round(occupancy_iou(belief.p_occupied(), gt_occ), 4)
            for belief in beliefs_after(updater, Belief.prior(grid), evidence)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", required=True, help="a push dataset")
    parser.add_argument("--pushes", type=int, default=90, help="the first N pushes")
    parser.add_argument("--views", type=int, default=5)
    parser.add_argument("--completion", default="models/completion.pt")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    grid = VoxelGrid(0.01)
    updaters = {"naive": NaiveUpdater(NaiveWeights()),
                "v_o": CompletionModel.load(args.completion, grid)}
    station, rows = None, []
    for i in range(args.pushes):
        record_path = Path(args.data) / f"push_{i:05d}.json"
        if not record_path.exists():
            continue
        record = json.loads(record_path.read_text())
        if record["outcome"]["lost"]:
            continue
        row = {"push": i}
        for key in SCENES:
            scene = scene_from_dict(record[key], f"{record_path} {key}")
            if station is None:
                station = ShelfStation(scene)
            else:
                station.set_scene(scene)
            if key == SCENES[0]:
                views = np.random.default_rng(i).choice(len(station.views), args.views,
                                                        replace=False)
            gt_occ = ground_truth(scene, grid).occupancy
            evidence = [observation_evidence(grid, station.observe(int(v))) for v in views]
            for name, updater in updaters.items():
                row[f"{key}_{name}"] = iou_by_view(updater, grid, evidence, gt_occ)
        rows.append(row)
        print(i, {k: v[-1] for k, v in row.items() if k != "push"}, flush=True)
    keys = [k for k in rows[0] if k != "push"]
    result = {"data": args.data, "views": args.views, "pushes": len(rows),
              "mean_iou_by_view": {k: np.mean([r[k] for r in rows], axis=0).round(4).tolist()
                                   for k in keys},
              "after - before": {
                  name: paired_difference({r["push"]: r[f"scene_after_{name}"][-1] for r in rows},
                                          {r["push"]: r[f"scene_before_{name}"][-1] for r in rows}
                                          ).to_dict() for name in updaters},
              "rows": rows}
    write_json_atomic(args.out, result)
    print(json.dumps({k: v for k, v in result.items() if k != "rows"}, indent=1))


if __name__ == "__main__":
    main()
