"""Shelf-world and mapping figures: render, ground truth, sample + settle, naive integration,
v_o inference.

    python experiments/bench/bench_world.py --out experiments/bench/world.json

Medians over repeats, warm-up excluded, on whatever machine runs it (the JSON records the
core count and load average).
"""

import argparse
import json
import os
import statistics
import time

from msdm_drake.eval.results import write_json_atomic
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.mapping.naive_update import observation_evidence
from msdm_drake.scene.settle import benchmark_sample_and_settle, sample_settled_scene
from msdm_drake.scene.station import ShelfStation


def _median(fn, repeats: int) -> float:
    fn()  # warm-up
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out")
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--completion", default="models/completion.pt")
    args = parser.parse_args()
    scene = sample_settled_scene("random", 7, 15).scene
    station = ShelfStation(scene)
    views = iter(range(10**9))
    result = {
        "cores": os.cpu_count(), "load_average": os.getloadavg()[0],
        "objects": len(scene.objects), "views": len(station.views),
        "render_640x480_s": _median(
            lambda: station.renderer.observe(next(views) % len(station.views)), args.repeats),
        "ground_truth_1cm_s": _median(lambda: ground_truth(scene, VoxelGrid(0.01)), args.repeats),
        "ground_truth_5mm_s": _median(lambda: ground_truth(scene, VoxelGrid(0.005)), args.repeats),
    }
    obs = station.renderer.observe(0)
    for voxel in (0.01, 0.005):
        grid = VoxelGrid(voxel)
        result[f"naive_integration_{voxel * 1000:g}mm_s"] = _median(
            lambda: observation_evidence(grid, obs), args.repeats)
    grid = VoxelGrid(0.01)
    model = CompletionModel.load(args.completion, grid)
    evidence = observation_evidence(grid, obs)
    result["v_o_inference_1cm_s"] = _median(lambda: model.update(Belief.prior(grid), evidence),
                                            args.repeats)
    rows = benchmark_sample_and_settle("random", range(10), 15)
    result["sample_settle_15_objects_s"] = {
        "median": statistics.median(r[2] for r in rows), "max": max(r[2] for r in rows),
        "objects_kept": [r[1] for r in rows]}
    print(json.dumps(result, indent=2))
    if args.out:
        write_json_atomic(args.out, result)


if __name__ == "__main__":
    main()
