"""Evaluation batches: every episode of a batch config, run locally or on Ray, into one
results file (``msdm evaluate``).

A batch (:func:`~msdm_drake.eval.batch_config.load_batch`) is split into *runs*
(:class:`EpisodeTask`): one episode of one agent on one scene with one seed, at the largest of
the budgets it still needs. A run yields one record per budget: the episode's own, and those
read from its first steps (:func:`derive_record`; see ``batch_config`` for why that is exact),
or run on their own where the run pushed where a smaller budget would not (:func:`derivable`).
The records of a run are appended to the results file together, durably
(:class:`~msdm_drake.eval.results.ResultsWriter`), as soon as the run ends.

**Records.** The docs/design.md episode record of :func:`~msdm_drake.eval.episode.run_episode`,
with ``agent`` = the batch's agent name, plus:

* ``status``: ``"ok"``, or ``"failed"`` for a run that raised; a failed record has
  ``error`` (one line), ``traceback``, no steps and ``final: {"error": ...}``, and the batch
  goes on;
* ``scene_set``, ``policy`` (the agent the name runs), ``models`` (``{kind: {"weights",
  "sha256", "evidential"}}``);
* ``derived_from``: on a record read from the first steps of a longer episode, that
  episode's budget. Its ``final`` holds the metrics of its last step, the counts over its
  steps, ``stop: "budget"`` (unless the episode ended earlier), ``sim_time`` of that step and
  ``wall_s`` prorated by simulated time (``wall_s_estimated: true``);
* ``final.reliability`` (on the records of the episode's final belief): per-bin sums of the
  reliability diagrams of the final belief, ``{"bins": 10, "occ": {"count", "sum_p",
  "sum_y"}, "sem": {...}}`` (occupancy: every voxel's p(occupied) against the ground truth;
  semantics: the one-vs-rest probability of every class present in the ground truth, over
  every column, summed over those classes). Sums pool across episodes; the bins are those of
  :mod:`~msdm_drake.mapping.metrics`.

**Resume.** Without ``--resume`` an existing non-empty results file is refused. With it the
runs whose keys all have a record are skipped, and a run missing some budgets runs only
those. The batch's meta file ``RESULTS.meta.json`` (written atomically) keeps the scenario
and the models' sha256 per agent; resuming with another scenario or other weights under the
same agent name is refused, unless ``rerun_changed`` (``--rerun-changed``) asks to run those
agents again: then their records made with the earlier weights (each record names its
models' sha256) no longer count as done, so their episodes run again and the new records,
written after the old ones, are what ``latest_records`` and the report read; the old ones
stay in the file as history. (A record counts as done only while it was made with the
agent's current weights, so a rerun that is interrupted resumes where it stopped.) Its
``sessions`` list the command, backend, workers, cores and wall time of every session.

**Backends.** ``local``: ``workers`` = 1 runs the episodes in this process; more start that
many ``spawn`` processes (each with ``torch`` threads = cores / workers unless
``OMP_NUM_THREADS`` is set; a worker dies with its parent). A worker process that dies
(crash, out of memory) is replaced and the runs it may have held are retried once, then
recorded as failed. ``ray``: every run is a Ray task (1 CPU) on the cluster at ``address``
(``auto``, ``ray://host:10001``, ...) or, without one, on a local instance started for the
batch; the results file is written by this process only. Every node of a cluster needs
msdm_drake installed and the batch's files (scene folders, weights) at the same absolute
paths (paths are resolved here before the tasks are sent).

Random scenes are sampled and settled once, by the first run that needs them, and cached as
scene files in ``RESULTS.scenes/`` (atomically); every run loads the cached file, so all
agents and sessions see the same scene. With ``save_beliefs`` the final belief of every
episode is kept in ``RESULTS.beliefs/<scene>__<agent>__b<budget>__s<seed>.npz``
(``run_episode``'s ``save_belief`` format).
"""

from __future__ import annotations

import ctypes
import dataclasses
import datetime
import json
import os
import shlex
import signal
import sys
import time
import traceback
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm import tqdm

from msdm_drake.errors import MsdmError
from msdm_drake.eval.batch_config import Batch, SceneRef
from msdm_drake.eval.results import (
    ResultsWriter,
    failed,
    finished_keys,
    read_results,
    record_key,
    write_json_atomic,
)
from msdm_drake.mapping.metrics import MAP_METRICS, N_BINS
from msdm_drake.systems.episode_diagram import EpisodeConfig, scenario_to_dict

METRICS = (*MAP_METRICS, "completion")
#: The step metrics of the records made since the authors' metrics were added.
RECALL_METRICS = ("occ_confusion", "hidden_occ_recall", "hidden_sem_recall")
#: Seconds between rewrites of the meta file while a batch runs.
_META_PERIOD = 30.0
#: Times a run lost with a dead worker process is started again before it counts as failed.
_CRASH_RETRIES = 1


@dataclass
class EpisodeTask:
    """One run: ``policy`` as ``agent`` on ``scene`` with ``seed`` at ``run_budget``,
    recorded at every budget of ``budgets`` (all <= ``run_budget``)."""

    scene: SceneRef
    agent: str
    policy: str
    seed: int
    run_budget: int
    budgets: tuple[int, ...]
    episode_config: EpisodeConfig
    models: dict
    scene_cache: str
    belief_dir: str | None = None
    crashes: int = 0
    kinematic_views: bool = True
    learned_policy: tuple[str, str] | None = None

    def keys(self) -> list[tuple[str, str, int, int]]:
        return [(self.scene.name, self.agent, b, self.seed) for b in self.budgets]

    def label(self) -> str:
        return f"{self.scene.name} {self.agent} seed {self.seed} budget {self.run_budget}"


def side_path(results: Path, suffix: str) -> Path:
    """``RESULTS<suffix>`` beside the results file, the ``.jsonl`` left out."""
    stem = results.name.removesuffix(".jsonl")
    return results.with_name(stem + suffix)


def plan_tasks(batch: Batch, done: set[tuple] = frozenset()) -> list[EpisodeTask]:
    """The runs that produce every record of ``batch`` whose key is not in ``done``."""
    scene_cache = str(side_path(batch.results, ".scenes").resolve())
    belief_dir = str(side_path(batch.results, ".beliefs").resolve()) \
        if batch.config.save_beliefs else None
    tasks = []
    for scene in batch.scenes:
        for agent in batch.agents:
            for seed in batch.seeds(agent):
                missing = [b for b in batch.budgets
                           if (scene.name, agent.name, b, seed) not in done]
                if not missing:
                    continue
                groups = [tuple(missing)] if batch.derives(agent) else [(b,) for b in missing]
                for budgets in groups:
                    tasks.append(EpisodeTask(scene, agent.name, agent.policy, seed,
                                             max(budgets), budgets, agent.episode_config,
                                             agent.models, scene_cache, belief_dir,
                                             kinematic_views=batch.config.kinematic_views,
                                             learned_policy=agent.learned_policy))
    return tasks


# Running one run (in whatever process).


def load_task_scene(ref: SceneRef, scene_cache: str | Path, clear_height: float):
    """The :class:`~msdm_drake.scene.scene_file.Scene` of ``ref``, named ``ref.name``: the
    scene file, or the cached settled sample (sampled and settled in a compartment
    ``clear_height`` tall, and cached, if new)."""
    from msdm_drake.scene.scene_file import load_scene, save_scene

    if ref.file is not None:
        return dataclasses.replace(load_scene(ref.file), name=ref.name)
    cache = Path(scene_cache) / f"{ref.name}.yaml"
    if not cache.exists():
        from msdm_drake.scene.settle import sample_settled_scene

        result = sample_settled_scene(ref.kind, ref.seed, ref.objects,
                                      clear_height=clear_height)
        save_scene(dataclasses.replace(result.scene, name=ref.name), cache)
    # Always the cached (rounded) file, so that every run sees the same scene; it passed the
    # geometry checks when it was settled.
    return dataclasses.replace(load_scene(cache, check_geometry=False), name=ref.name)


def bin_sums(p: np.ndarray, y: np.ndarray, n_bins: int = N_BINS) -> dict:
    """Per-bin count, sum of p and sum of positives (the bins of ``mapping.metrics``)."""
    p = np.asarray(p, np.float64).ravel()
    y = np.asarray(y).ravel().astype(np.float64)
    b = np.minimum((p * n_bins).astype(np.int64), n_bins - 1)
    return {"count": np.bincount(b, minlength=n_bins).astype(int).tolist(),
            "sum_p": np.bincount(b, weights=p, minlength=n_bins).round(4).tolist(),
            "sum_y": np.bincount(b, weights=y, minlength=n_bins).round(4).tolist()}


def reliability_summary(occ_alpha, occ_beta, sem_alpha, gt_occ, gt_sem,
                        n_bins: int = N_BINS) -> dict:
    """The ``final.reliability`` of a belief against its ground truth (module docstring)."""
    p_occ = np.asarray(occ_alpha, np.float64) / (np.asarray(occ_alpha, np.float64)
                                                 + np.asarray(occ_beta, np.float64))
    sem = np.asarray(sem_alpha, np.float64)
    probs = sem / sem.sum(axis=-1, keepdims=True)
    gt_sem = np.asarray(gt_sem)
    total = {"count": np.zeros(n_bins), "sum_p": np.zeros(n_bins), "sum_y": np.zeros(n_bins)}
    for c in np.unique(gt_sem):
        sums = bin_sums(probs[..., int(c)], gt_sem == c, n_bins)
        for k in total:
            total[k] += np.asarray(sums[k])
    return {"bins": n_bins, "occ": bin_sums(p_occ, np.asarray(gt_occ, bool), n_bins),
            "sem": {"count": total["count"].astype(int).tolist(),
                    "sum_p": total["sum_p"].round(4).tolist(),
                    "sum_y": total["sum_y"].round(4).tolist()}}


def derive_record(record: dict, budget: int) -> dict:
    """The record of ``budget`` (<= the record's budget) read from the record's first steps
    (see the module docstring for what ``final`` holds)."""
    total = int(record["budget"])
    if budget > total:
        raise ValueError(f"cannot derive budget {budget} from an episode of budget {total}")
    out = dict(record)
    out["budget"] = int(budget)
    if budget == total:
        return out
    out["derived_from"] = total
    steps = record["steps"]
    final = dict(record["final"])
    if len(steps) > budget or (len(steps) == budget and final.get("stop") != "budget"):
        # It would have stopped for its budget after step `budget` (the budget is checked
        # before the completion, and before any later error).
        if len(steps) > budget:
            last = steps[budget - 1]
            kept = steps[:budget]
            final = {k: last[k] for k in (*METRICS, *RECALL_METRICS) if k in last}
            if "hidden_objects" in record["final"]:
                final["hidden_objects"] = record["final"]["hidden_objects"]
            final.update({
                "pushes": sum(s["action"] == "push" for s in kept),
                "steps": budget,
                "failed_pushes": sum("failed_push" in s for s in kept),
                "sim_time": last.get("sim_time"),
            })
            wall, sim = record["final"].get("wall_s"), record["final"].get("sim_time")
            if wall is not None and sim and last.get("sim_time") is not None:
                final["wall_s"] = wall * float(last["sim_time"]) / float(sim)
                final["wall_s_estimated"] = True
            out["steps"] = kept
        final["stop"] = "budget"
        final.pop("error", None)
    out["final"] = final
    return out


def _failed_records(task: EpisodeTask, error: str, trace: str, wall_s: float) -> list[dict]:
    return [{"scene": task.scene.name, "agent": task.agent, "budget": b, "seed": task.seed,
             "steps": [], "final": {"error": error, "wall_s": wall_s}, "status": "failed",
             "error": error, "traceback": trace, "scene_set": task.scene.scene_set,
             "policy": task.policy, "models": task.models, "run_budget": task.run_budget}
            for b in task.budgets]


def derivable(record: dict, budget: int, views_after_push: int) -> bool:
    """Whether the record of ``budget`` is ``record``'s first steps: not when ``record``
    (of a larger budget) pushed within the last ``views_after_push`` steps up to step
    ``budget``, because with budget ``budget`` the agents look there instead (a push needs
    ``views_after_push`` steps after it; ``PushRules.views_after_push``)."""
    if budget >= int(record["budget"]):
        return True
    first = max(budget - views_after_push, 0)  # Steps first + 1 .. budget, 0-based below.
    return not any(s["action"] == "push" for s in record["steps"][first:budget])


def _run_record(task: EpisodeTask, budget: int) -> dict:
    """One episode of the task at ``budget``, its final reliability bins added."""
    from msdm_drake.eval.episode import run_episode

    scene = load_task_scene(task.scene, task.scene_cache,
                            task.episode_config.station.clear_height)
    belief_path = None
    if task.belief_dir is not None:
        Path(task.belief_dir).mkdir(parents=True, exist_ok=True)
        belief_path = Path(task.belief_dir) / (
            f"{task.scene.name}__{task.agent}__b{budget}__s{task.seed}.npz")
    reliability = {}

    def observe_final(step, belief, truth) -> None:
        if step is None:
            reliability.update(reliability_summary(belief.alpha, belief.beta, belief.sem,
                                                   truth.occupancy, truth.semantic))

    agent, completion = task.policy, None
    if task.learned_policy is not None:
        from msdm_drake.gym.learned_policy import make_learned_agent

        agent, completion = make_learned_agent(*task.learned_policy, task.episode_config,
                                               task.run_budget)
        agent.name = task.agent
    record = run_episode(scene, agent, budget, task.seed, task.episode_config,
                         save_belief=belief_path, observer=observe_final,
                         kinematic_views=task.kinematic_views, completion=completion)
    record["final"]["reliability"] = reliability
    return {"scene": task.scene.name, "agent": task.agent, "budget": record["budget"],
            "seed": record["seed"], "steps": record["steps"], "final": record["final"],
            "status": "ok", "scene_set": task.scene.scene_set, "policy": task.policy,
            "models": task.models}


def run_task(task: EpisodeTask) -> list[dict]:
    """Runs one run and returns its records (one per budget of the task: read from the run
    where :func:`derivable`, else run at that budget too); an exception becomes failed
    records (``status: failed``), never a raise (KeyboardInterrupt aside)."""
    started = time.perf_counter()
    try:
        record = _run_record(task, task.run_budget)
        n = task.episode_config.policy.push_rules.views_after_push
        return [derive_record(record, b) if derivable(record, b, n) else _run_record(task, b)
                for b in task.budgets]
    except Exception as e:  # noqa: BLE001 - a failing episode must not stop the batch.
        message = str(e).strip().splitlines()[0] if str(e).strip() else ""
        error = f"{type(e).__name__}: {message}" if message else type(e).__name__
        trace = "".join(traceback.format_exception(e)[-12:])
        return _failed_records(task, error, trace, time.perf_counter() - started)


# Backends.


def _init_worker(threads: int | None, parent: int) -> None:
    """Spawned worker setup: die with the parent, leave Ctrl-C to it, set torch threads."""
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
    if os.getppid() != parent:
        os._exit(1)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if threads:
        import torch

        torch.set_num_threads(threads)


class _LocalBackend:
    name = "local"

    def __init__(self, workers: int, threads: int | None = None):
        self.workers = max(1, int(workers))
        if threads is None and self.workers > 1 and not os.environ.get("OMP_NUM_THREADS"):
            threads = max(1, (os.cpu_count() or 1) // self.workers)
        self.threads = threads

    def run(self, tasks: list[EpisodeTask], on_done) -> None:
        if self.workers == 1:
            for task in tasks:
                on_done(task, run_task(task))
            return
        self._run_pool(deque(tasks), on_done)

    def _new_pool(self):
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        return ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context("spawn"),
                                   initializer=_init_worker, initargs=(self.threads, os.getpid()))

    @staticmethod
    def _kill(pool) -> None:
        processes = list((getattr(pool, "_processes", None) or {}).values())
        pool.shutdown(wait=False, cancel_futures=True)
        for p in processes:
            if p.is_alive():
                p.kill()
        for p in processes:
            p.join(5)

    def _run_pool(self, pending: deque, on_done) -> None:
        from concurrent.futures import FIRST_COMPLETED, wait
        from concurrent.futures.process import BrokenProcessPool

        pool = self._new_pool()
        running: dict = {}
        try:
            while pending or running:
                while pending and len(running) < self.workers:
                    task = pending.popleft()
                    running[pool.submit(run_task, task)] = task
                done, _ = wait(list(running), return_when=FIRST_COMPLETED)
                broken = False
                for future in done:
                    task = running.pop(future)
                    try:
                        records = future.result()
                    except BrokenProcessPool:
                        broken = True
                        running[future] = task  # Handled below with the others in flight.
                        continue
                    except Exception as e:  # noqa: BLE001 - e.g. a record that won't pickle.
                        records = _failed_records(task, f"{type(e).__name__}: {e}",
                                                  traceback.format_exc(), 0.0)
                    on_done(task, records)
                if broken:
                    lost = list(running.values())
                    running.clear()
                    self._kill(pool)
                    for task in reversed(lost):
                        task.crashes += 1
                        if task.crashes > _CRASH_RETRIES:
                            on_done(task, _failed_records(
                                task, "worker process died (crash or out of memory) while "
                                "it ran this episode", "", 0.0))
                        else:
                            pending.appendleft(task)
                    pool = self._new_pool()
        finally:
            self._kill(pool)


class _RayBackend:
    name = "ray"

    def __init__(self, workers: int | None, address: str | None):
        try:
            import ray  # noqa: F401
        except ImportError:
            raise MsdmError("the ray backend needs Ray: pip install 'msdm_drake[ray]' "
                            "(or pip install 'ray>=2.9,<3')") from None
        self.workers = workers
        self.address = address or None

    def run(self, tasks: list[EpisodeTask], on_done) -> None:
        import ray

        started_here = False
        if not ray.is_initialized():
            kwargs = {"include_dashboard": False, "logging_level": "WARNING",
                      "log_to_driver": False}
            if self.address is None:
                kwargs["num_cpus"] = self.workers or os.cpu_count() or 1
            try:
                ray.init(address=self.address, **kwargs)
            except (ConnectionError, RuntimeError, ValueError) as e:
                where = self.address or "a local instance"
                raise MsdmError(f"cannot start or reach the Ray cluster at {where}: "
                                f"{str(e).splitlines()[0] if str(e) else type(e).__name__}") \
                    from None
            started_here = True
        try:
            capacity = self.workers or max(1, int(ray.cluster_resources().get("CPU", 1)))
            remote = ray.remote(num_cpus=1, max_retries=_CRASH_RETRIES)(run_task)
            pending = deque(tasks)
            running: dict = {}
            try:
                while pending or running:
                    while pending and len(running) < capacity:
                        task = pending.popleft()
                        running[remote.remote(task)] = task
                    ready, _ = ray.wait(list(running), num_returns=1)
                    for ref in ready:
                        task = running.pop(ref)
                        try:
                            records = ray.get(ref)
                        except Exception as e:  # noqa: BLE001 - worker died, task error.
                            text = str(e).strip().splitlines()
                            records = _failed_records(
                                task, f"{type(e).__name__}: {text[0] if text else ''}",
                                "\n".join(text[-12:]), 0.0)
                        on_done(task, records)
            except KeyboardInterrupt:
                for ref in running:
                    ray.cancel(ref, force=True)
                raise
        finally:
            if started_here:
                ray.shutdown()


def make_backend(backend: str, workers: int | None, address: str | None):
    if backend == "local":
        if address:
            raise MsdmError("--address is for the ray backend (--backend ray)")
        return _LocalBackend(workers or 1)
    if backend == "ray":
        return _RayBackend(workers, address)
    raise MsdmError(f"unknown backend {backend!r}; expected local or ray")


# The batch.


def _meta_agents(batch: Batch) -> dict:
    """Per agent: its policy, its models' sha256 and, for an agent in a scenario of its own,
    that scenario's name and contents (``episode_config``, as the batch's)."""
    out = {}
    for a in batch.agents:
        out[a.name] = {"policy": a.policy, "models": {k: v.get("sha256") for k, v in
                                                      a.models.items()}}
        if a.scenario_name:
            out[a.name].update(scenario_name=a.scenario_name,
                               episode_config=scenario_to_dict(a.episode_config))
    return out


def current_records(records: list[dict], batch: Batch) -> list[dict]:
    """The records made with the weights each of the batch's agents has now (a record of
    another agent, or one that names no model's sha256, is kept)."""
    now = {name: agent["models"] for name, agent in _meta_agents(batch).items()}

    def current(r: dict) -> bool:
        models = now.get(r.get("agent"), {})
        return all(not sha or (r.get("models") or {}).get(kind, {}).get("sha256") in (None, sha)
                   for kind, sha in models.items())

    return [r for r in records if current(r)]


def scenario_differences(stored: dict, now: dict, prefix: str = "") -> list[str]:
    """The settings (dotted names) in which the episode scenario ``now`` differs from the
    ``stored`` one (a setting only one of them holds differs too)."""
    out = []
    for key in sorted(set(stored) | set(now)):
        name = f"{prefix}{key}"
        if key not in stored or key not in now:
            out.append(name)
        elif isinstance(stored[key], dict) and isinstance(now[key], dict):
            out += scenario_differences(stored[key], now[key], f"{name}.")
        elif stored[key] != now[key]:
            out.append(name)
    return out


def _check_resume(meta: dict, batch: Batch, episode_config: dict,
                  rerun_changed: bool = False) -> None:
    where = side_path(batch.results, ".meta.json")
    stored = meta.get("episode_config")
    changed = [] if stored is None else scenario_differences(stored, episode_config)
    if changed:
        raise MsdmError(f"{batch.results}: these results were made with another episode "
                        f"scenario (differs in {', '.join(changed)}; see {where.name}); "
                        f"write to another results file")
    for name, now in _meta_agents(batch).items():
        before = meta.get("agents", {}).get(name)
        if before is None:
            continue
        if before.get("policy") != now["policy"]:
            raise MsdmError(f"{batch.results}: agent {name} ran {before.get('policy')} in "
                            f"these results, now {now['policy']}; rename the agent")
        own = (before.get("episode_config"), now.get("episode_config"))
        changed = ([] if own == (None, None) else ["the scenario"] if None in own
                   else scenario_differences(*own))
        if changed:
            raise MsdmError(f"{batch.results}: agent {name} ran in another scenario in these "
                            f"results (differs in {', '.join(changed)}; see {where.name}); "
                            f"rename the agent or write to another results file")
        for kind, sha in now["models"].items():
            old = before.get("models", {}).get(kind)
            if old and sha and old != sha and not rerun_changed:
                raise MsdmError(f"{batch.results}: agent {name}'s {kind} weights changed "
                                f"since these results were written (sha256 {old[:12]} -> "
                                f"{sha[:12]}); pass --rerun-changed to run its episodes "
                                f"again, rename the agent or use another results file")


@dataclass
class BatchSummary:
    """What a batch session did."""

    results: str
    planned_runs: int
    runs: int = 0
    records: int = 0
    failed_runs: int = 0
    skipped_records: int = 0
    wall_s: float = 0.0
    interrupted: bool = False
    failures: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


def run_batch(batch: Batch, *, workers: int | None = None, backend: str = "local",
              address: str | None = None, resume: bool = False, retry_failed: bool = False,
              rerun_changed: bool = False, progress: bool = True, dry_run: bool = False,
              command: str | None = None) -> BatchSummary:
    """Runs the batch's episodes not yet in its results file (module docstring).

    Args:
        workers: local: processes (default 1, in this process); ray: tasks in flight
            (default: the cluster's CPUs).
        backend: ``local`` or ``ray``.
        address: the Ray cluster (ray only; default: start a local instance).
        resume: continue an existing results file; without it an existing non-empty file
            is refused.
        retry_failed: with ``resume``, run the failed episodes again.
        rerun_changed: with ``resume``, run the episodes of agents whose weights changed
            again instead of refusing (module docstring, "Resume").
        progress: show a progress bar (stderr) with ETA.
        dry_run: plan only: the summary says how many runs and records would be made.
        command: recorded in the meta file (default: ``sys.argv``).

    Raises:
        MsdmError: existing results without ``resume``, another scenario or other weights
            than the results were made with, a held lock, Ray not installed or unreachable.
    """
    if workers is not None and workers < 1:
        raise MsdmError(f"--workers must be >= 1, got {workers}")
    if retry_failed and not resume:
        raise MsdmError("--retry-failed needs --resume")
    if rerun_changed and not resume:
        raise MsdmError("--rerun-changed needs --resume")
    path = batch.results
    if dry_run:
        return _plan(batch, read_results(path), resume, retry_failed, rerun_changed,
                     dry_run=True)[0]
    # Lock and repair the file before reading it, so that what the summary counts is what
    # the file holds, and no other writer (through any name of the file) can interleave.
    with ResultsWriter(path) as writer:
        if writer.tail.newline_added:
            print(f"msdm evaluate: {path} ended in a complete record without its final "
                  f"newline; kept it and added the newline", file=sys.stderr)
        if writer.tail.cut_bytes:
            print(f"msdm evaluate: cut a torn last line ({writer.tail.cut_bytes} bytes, not a "
                  f"complete record) off {path}; its episode runs again", file=sys.stderr)
        summary, tasks, meta = _plan(batch, read_results(path), resume, retry_failed,
                                     rerun_changed)
        _run_tasks(batch, tasks, summary, meta, writer, workers, backend, address, progress,
                   command)
    return summary


def _plan(batch: Batch, existing, resume: bool, retry_failed: bool, rerun_changed: bool,
          dry_run: bool = False) -> tuple[BatchSummary, list[EpisodeTask], dict]:
    """The summary to fill, the runs to do and the meta file's old content, from the records
    the results file holds; refuses an existing file without ``resume`` (unless a
    ``dry_run``) and a resume whose scenario or weights differ."""
    path = batch.results
    meta_path = side_path(path, ".meta.json")
    if (existing.records or existing.bad_lines) and not resume and not dry_run:
        raise MsdmError(f"{path} already holds {len(existing.records)} records; pass --resume "
                        f"to continue it, or choose another results file (--out)")
    meta = {}
    if resume and meta_path.exists():
        try:
            meta = json.loads(meta_path.read_text())
        except ValueError:
            meta = {}
        _check_resume(meta, batch, _episode_config_dict(batch), rerun_changed)
    done = finished_keys(current_records(existing.records, batch), retry_failed)
    tasks = plan_tasks(batch, done)
    summary = BatchSummary(str(path), len(tasks),
                           skipped_records=len(expected_keys(batch) & done))
    return summary, tasks, meta


def _episode_config_dict(batch: Batch) -> dict:
    """The batch's episode scenario as plain JSON values, with the batch's
    ``kinematic_views`` (how views are run), as the meta file holds it: what a resumed batch
    must run the same."""
    return {**scenario_to_dict(batch.episode_config),
            "kinematic_views": bool(batch.config.kinematic_views)}


def _run_tasks(batch: Batch, tasks: list[EpisodeTask], summary: BatchSummary, meta: dict,
               writer: ResultsWriter, workers, backend, address, progress, command) -> None:
    """Runs ``tasks``, appending each run's records through ``writer`` and keeping the meta
    file up to date."""
    path = batch.results
    meta_path = side_path(path, ".meta.json")
    runner = make_backend(backend, workers, address)
    started = time.perf_counter()
    session = {"command": command or shlex.join(["msdm", *sys.argv[1:]]),
               "started": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
               "backend": runner.name, "workers": workers, "address": address,
               "cores": os.cpu_count(), "omp_num_threads": os.environ.get("OMP_NUM_THREADS"),
               "planned_runs": len(tasks), "runs": 0, "failed_runs": 0, "wall_s": 0.0,
               "interrupted": False}
    meta = {"format": "msdm-batch-meta/1", **meta, "batch": batch.describe(),
            "episode_config": _episode_config_dict(batch),
            "agents": {**meta.get("agents", {}), **_meta_agents(batch)}}
    meta["sessions"] = [*meta.get("sessions", []), session]
    last_meta = [0.0]

    def save_meta(force: bool = False) -> None:
        now = time.perf_counter()
        if force or now - last_meta[0] >= _META_PERIOD:
            session.update(runs=summary.runs, failed_runs=summary.failed_runs,
                           wall_s=round(now - started, 1), interrupted=summary.interrupted)
            write_json_atomic(meta_path, meta)
            last_meta[0] = now

    save_meta(force=True)
    bar = tqdm(total=len(tasks), desc="evaluate", unit="run", disable=not progress,
               dynamic_ncols=True, file=sys.stderr, smoothing=0.05)

    def on_done(task: EpisodeTask, records: list[dict]) -> None:
        writer.append(records)
        summary.runs += 1
        summary.records += len(records)
        if any(failed(r) for r in records):
            summary.failed_runs += 1
            summary.failures.append(f"{task.label()}: {records[0].get('error')}")
            if progress:
                bar.write(f"episode failed: {task.label()}: {records[0].get('error')}",
                          file=sys.stderr)
        bar.update(1)
        bar.set_postfix_str(f"{task.scene.name} {task.agent}"
                            + (f", {summary.failed_runs} failed" if summary.failed_runs
                               else ""), refresh=False)
        save_meta()

    try:
        if tasks:
            runner.run(tasks, on_done)
    except KeyboardInterrupt:
        summary.interrupted = True
        print(f"\nmsdm evaluate: interrupted; {summary.runs} runs saved in {path}, "
              f"continue with --resume", file=sys.stderr)
        raise
    finally:
        bar.close()
        summary.wall_s = time.perf_counter() - started
        save_meta(force=True)


def expected_keys(batch: Batch) -> set[tuple]:
    """Every record key of the batch."""
    return {(s.name, a.name, b, seed) for s in batch.scenes for a in batch.agents
            for seed in batch.seeds(a) for b in batch.budgets}


__all__ = [
    "BatchSummary",
    "EpisodeTask",
    "current_records",
    "derivable",
    "derive_record",
    "expected_keys",
    "load_task_scene",
    "plan_tasks",
    "record_key",
    "reliability_summary",
    "run_batch",
    "run_task",
]
