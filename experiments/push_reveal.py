"""How much space no candidate view could see does each simulated push make visible, by the
push's direction (`experiments/pushes.md`, "Oblique pushes reveal more, but not enough").

For every push of a push dataset (``msdm-pushes/1``): the candidate views' rays are cast
through the true occupancy before and after the push (``ViewRays.view_visibility``, the
information gain's rays, default stride); a voxel is *seen* when some view's visibility of it
exceeds 0.5. *Revealed*: voxels no view saw before the push and some view sees after it (free
or occupied); ``revealed_occupied``: those occupied after the push. *Hidden*, the other way:
voxels some view saw before the push and none sees after it; ``hidden_occupied``: those
occupied after the push (mostly the inside of objects pushed into space a view saw, which no
view sees on any object). ``seen_occupied_before`` / ``_after``: the occupied voxels some
view sees (the objects' visible surface) before / after the push, and ``occupied_before`` /
``_after`` all of them. The push's angle is
between its direction and +y_S (0: straight into the shelf, 90: sideways), degrees. Writes
one row per push and the means per angle bin:

    python experiments/push_reveal.py --data data/pushes_test --out experiments/push_reveal.json
"""

import argparse

import numpy as np

from msdm_drake.eval.results import write_json_atomic
from msdm_drake.learning.map_dataset import load_npz
from msdm_drake.learning.push_dataset import read_push_manifest
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.planning.information_gain import DEFAULT_RAY_STRIDE
from msdm_drake.planning.policies import view_rays_for
from msdm_drake.scene.views import load_views

#: The arrays of a push shard this script reads (not the pre-push views' evidence).
FIELDS = ("gt_occ_pre", "gt_occ_post", "start", "end")
#: Edges of the summary's angle bins, degrees from +y_S (the last bin holds 90).
ANGLE_EDGES = (0.0, 20.0, 45.0, 70.0, 90.0)


def push_row(rays, shape, arrays) -> dict:
    """Visibility change and direction of one push (module docstring)."""
    seen = []
    for key in ("gt_occ_pre", "gt_occ_post"):
        visibility = rays.view_visibility(arrays[key].astype(np.float32)).amax(0)
        seen.append(visibility.reshape(shape).numpy() > 0.5)
    pre, post = arrays["gt_occ_pre"] > 0, arrays["gt_occ_post"] > 0
    revealed = ~seen[0] & seen[1]
    hidden = seen[0] & ~seen[1]
    push = arrays["end"] - arrays["start"]
    return {"angle_deg": float(np.degrees(np.arctan2(abs(push[0]), push[1]))),
            "length": float(np.linalg.norm(push[:2])),
            "unseen_before": int((~seen[0]).sum()), "revealed": int(revealed.sum()),
            "revealed_occupied": int((revealed & post).sum()), "hidden": int(hidden.sum()),
            "hidden_occupied": int((hidden & post).sum()),
            "seen_occupied_before": int((seen[0] & pre).sum()),
            "seen_occupied_after": int((seen[1] & post).sum()),
            "occupied_before": int(pre.sum()), "occupied_after": int(post.sum()),
            "changed": int((pre ^ post).sum())}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="data/pushes_test")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    manifest = read_push_manifest(args.data)
    grid = VoxelGrid(manifest.voxel_size)
    rays = view_rays_for(grid, load_views(), DEFAULT_RAY_STRIDE)
    rows = []
    for i in range(len(manifest.shards)):
        arrays = load_npz(manifest.directory / manifest.shards[i], FIELDS, "push shard")
        rows.append({"push": manifest.shards[i], **push_row(rays, grid.shape, arrays)})
        print(f"push {i + 1} of {len(manifest.shards)}", flush=True)
    bins = np.minimum(np.searchsorted(ANGLE_EDGES, [r["angle_deg"] for r in rows], "right") - 1,
                      len(ANGLE_EDGES) - 2)
    summary = []
    for b, (low, high) in enumerate(zip(ANGLE_EDGES[:-1], ANGLE_EDGES[1:])):
        rows_in = [r for r, rb in zip(rows, bins) if rb == b]
        summary.append({"angle_deg": [low, high], "pushes": len(rows_in),
                        **{k: float(np.mean([r[k] for r in rows_in])) if rows_in else None
                           for k in ("revealed", "revealed_occupied", "hidden", "hidden_occupied",
                                     "seen_occupied_before", "seen_occupied_after",
                                     "changed", "length")}})
    write_json_atomic(args.out, {"data": args.data, "stride": DEFAULT_RAY_STRIDE,
                                 "by_angle": summary, "pushes": rows})
    for s in summary:
        print(s)


if __name__ == "__main__":
    main()
