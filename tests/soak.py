"""Soak test: many consecutive episodes in one process, watching memory, files and threads.

    nice -n 10 env OMP_NUM_THREADS=1 python tests/soak.py --out tests/soak.json

(The soak run of the long-run checks in ``tests/test_long_runs.py``; not collected by pytest,
run it from the repository root as above: 50 episodes, 86 s of episode wall time in the
committed ``tests/soak.json``.)

Runs ``--episodes`` (50) episodes one after the other in this process through the batch
runner that ``msdm evaluate --workers 1`` uses (:func:`~msdm_drake.eval.batch.run_task`):
the agents random, rmc, msm, msdm and vpp in turn, with the shipped weights at 1 cm, on the
handcrafted scenes in turn, budget ``--budget`` (5), fast view moves (the batch setting;
pushes are simulated), with glibc's malloc tuned as the ``msdm`` command tunes it
(:func:`~msdm_drake.allocator.keep_freed_memory`; ``--default-malloc`` leaves it alone). After
each episode (and a ``gc.collect()``) it records the resident set size (``VmRSS``), the open
file descriptors (``/proc/self/fd``) and the threads (``/proc/self/task``); at the end, the
process's peak resident set size (``VmHWM``) and its malloc setting
(:func:`~msdm_drake.allocator.malloc_settings`; ``{}``: glibc's defaults). Targets: RSS growth
from episode 5 to the last under 10 %, and no more descriptors or threads at the end than
after episode 5.
"""

import argparse
import gc
import json
import os
import sys
import tempfile
import time
from pathlib import Path

from msdm_drake.allocator import keep_freed_memory, malloc_settings
from msdm_drake.eval.batch import plan_tasks, run_task
from msdm_drake.eval.batch_config import load_batch

REPO = Path(__file__).resolve().parents[1]  # tests/soak.py -> the repository root
AGENTS = ("random", "rmc", "msm", "msdm", "vpp")
#: Episode after which memory is taken as warmed up (imports, first renders, model loads).
WARM = 5


def _status_mb(field: str) -> float:
    """``field`` of ``/proc/self/status`` (``VmRSS``: resident now; ``VmHWM``: the peak), MB."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith(f"{field}:"):
            return int(line.split()[1]) / 1024
    raise RuntimeError(f"no {field} in /proc/self/status")


def _sample() -> dict:
    gc.collect()
    return {"rss_mb": round(_status_mb("VmRSS"), 1), "fds": len(os.listdir("/proc/self/fd")),
            "threads": len(os.listdir("/proc/self/task"))}


def _tasks(episodes: int, budget: int, scenes: Path, work: Path) -> list:
    """``episodes`` runs of the agents in turn on the scenes in turn."""
    config = work / "soak.yaml"
    config.write_text(
        f"results: {work / 'soak.jsonl'}\nkinematic_views: true\nbudgets: [{budget}]\n"
        f"repeats: 1\nscene_sets:\n  - name: handcrafted\n    folder: {scenes}\n"
        "agents:\n" + "".join(f"  - name: {a}\n" for a in AGENTS))
    batch = load_batch(config)
    by_key = {(t.scene.name, t.agent): t for t in plan_tasks(batch)}
    names = [s.name for s in batch.scenes]
    return [by_key[names[(i // len(AGENTS)) % len(names)], AGENTS[i % len(AGENTS)]]
            for i in range(episodes)]


def soak(episodes: int, budget: int, scenes: Path) -> dict:
    """Runs the episodes; returns the per-episode samples and the summary."""
    samples = []
    with tempfile.TemporaryDirectory(prefix="msdm_soak_") as work:
        tasks = _tasks(episodes, budget, scenes, Path(work))
        start = _sample()
        for i, task in enumerate(tasks, 1):
            started = time.perf_counter()
            (record,) = run_task(task)
            sample = {"episode": i, "agent": task.agent, "scene": task.scene.name,
                      "status": record["status"], "steps": len(record["steps"]),
                      "wall_s": round(time.perf_counter() - started, 2), **_sample()}
            samples.append(sample)
            print(json.dumps(sample), flush=True)
    warm, last = samples[min(WARM, episodes) - 1], samples[-1]
    growth = 100.0 * (last["rss_mb"] - warm["rss_mb"]) / warm["rss_mb"]
    summary = {
        "episodes": episodes, "budget": budget, "agents": list(AGENTS),
        "setting": "shipped weights, 1 cm grid, fast view moves (kinematic_views), "
                   "pushes simulated", "malloc": malloc_settings(),
        "start": start, f"episode_{WARM}": warm, f"episode_{episodes}": last,
        "rss_growth_percent": round(growth, 2),
        "max_rss_mb": max(s["rss_mb"] for s in samples),
        "peak_rss_mb": round(_status_mb("VmHWM"), 1),
        "failed": sum(s["status"] != "ok" for s in samples),
        "wall_s": round(sum(s["wall_s"] for s in samples), 1),
        "targets": {"rss_growth_under_10_percent": growth < 10.0,
                    "no_fd_leak": last["fds"] <= warm["fds"],
                    "no_thread_leak": last["threads"] <= warm["threads"]},
    }
    return {"summary": summary, "samples": samples}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--budget", type=int, default=5)
    parser.add_argument("--scenes", type=Path, default=REPO / "experiments" / "scenes" /
                        "handcrafted", help="folder of scene files")
    parser.add_argument("--out", type=Path, help="JSON file for the samples and the summary")
    parser.add_argument("--default-malloc", action="store_true",
                        help="leave glibc's malloc as it is (the msdm command tunes it)")
    args = parser.parse_args()
    if args.episodes < WARM:
        parser.error(f"--episodes must be >= {WARM}")
    if not args.default_malloc:
        keep_freed_memory()
    result = soak(args.episodes, args.budget, args.scenes)
    if args.out:
        args.out.write_text(json.dumps(result, indent=1) + "\n")
    print(json.dumps(result["summary"], indent=1))
    return 0 if all(result["summary"]["targets"].values()) else 1


if __name__ == "__main__":
    sys.exit(main())
