"""The ``msdm`` command line. Only this module parses arguments.

Every user error (:class:`~msdm_drake.errors.MsdmError`) ends the command with exit status 2
and a one-line message on stderr, never a traceback.
"""

from __future__ import annotations

import argparse
import json
import math
import sys

from msdm_drake.allocator import keep_freed_memory
from msdm_drake.config_files import MAX_SEED
from msdm_drake.errors import MsdmError
from msdm_drake.files import check_output_file, check_output_folder, describe_os_error
from msdm_drake.planning.agent_names import AGENTS
from msdm_drake.scene.sampled_kinds import SCENE_KINDS


class _Parser(argparse.ArgumentParser):
    """argparse, with usage errors as one line and exit status 2."""

    def error(self, message):
        self.exit(2, f"msdm: error: {message} (see {self.prog} --help)\n")


def _integer(low: int, high: int | None = None):
    """An argparse type: an integer in ``[low, high]``."""
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
        if value < low or (high is not None and value > high):
            span = f">= {low}" if high is None else f"in {low}..{high}"
            raise argparse.ArgumentTypeError(f"must be an integer {span}, got {text}")
        return value
    return parse


def _number(low: float = 0.0):
    """An argparse type: a finite number >= ``low``."""
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        if not math.isfinite(value) or value < low:
            raise argparse.ArgumentTypeError(f"must be a finite number >= {low}, got {text}")
        return value
    return parse


_SEED = _integer(0, MAX_SEED)
#: Actions of the ``msdm demo`` episode.
DEMO_BUDGET = 10
#: ``msdm demo``'s scenario: the tall compartment, where msdm pushes on the demo scene (in
#: the authors' world today's push method takes views only there; issue 39).
DEMO_SCENARIO = "tall_compartment"
_POSITIVE = _integer(1)


def _scene_sample(args) -> None:
    from msdm_drake.scene.scene_file import save_scene
    from msdm_drake.scene.settle import sample_settled_scene

    check_output_file(args.out, "scene file")
    result = sample_settled_scene(args.kind, args.seed, args.objects,
                                  clear_height=_episode_config(args).station.clear_height)
    save_scene(result.scene, args.out)
    for removed in result.removed:
        print(f"removed object {removed.index} ({removed.object.class_name}): {removed.reason}",
              file=sys.stderr)
    print(f"{args.out}: {len(result.scene.objects)} objects ({args.kind}, seed {args.seed})")


def _scene_sample_set(args) -> None:
    from tqdm import tqdm

    from msdm_drake.eval.scene_sets import SceneSetJob, sample_scene_set

    check_output_folder(args.out, "scene set")
    job = SceneSetJob(args.out, args.kind, args.count, args.seed, args.min_hidden,
                      _episode_config(args).station, args.scenario_name,
                      min_hidden_share=args.min_hidden_share)
    with tqdm(total=args.count, desc="scenes", unit="scene") as bar:
        def progress(kept: int, tried: int) -> None:
            bar.n = kept
            bar.set_postfix(tried=tried)
            bar.refresh()

        index = sample_scene_set(job, progress)
    hidden = [len(s["hidden"]) for s in index["scenes"]]
    shares = [s["hidden_voxel_share"] for s in index["scenes"]]
    print(f"{args.out}: {len(hidden)} {args.kind} scenes of {index['tried']} tried, "
          f"{min(hidden)}-{max(hidden)} hidden objects each, holding "
          f"{sum(shares) / len(shares):.1%} of the occupied voxels on average")


def _scene_check(args) -> None:
    from msdm_drake.eval.scene_check import check_scene_file

    report = check_scene_file(args.file, config=_episode_config(args).station)
    if args.json:
        print(json.dumps(report))
        return
    print(f"{args.file}: valid, {report['objects']} objects, "
          f"{report['occupied_voxels']} occupied voxels at {report['voxel_size']} m")
    for o in report["visible_pixels"]:
        print(f"  object {o['index']:2d} {o['class']:<18s} {o['pixels']:8d} visible pixels "
              f"over {report['views']} views")
    print(f"  hidden from every view: {len(report['hidden_objects'])} objects "
          f"{report['hidden_objects']}, {report['hidden_voxel_share']:.1%} of the occupied "
          f"voxels")


def _scene_show(args) -> None:
    from msdm_drake.systems.scene_viewer import show_scene

    show_scene(args.file, wait=not args.no_wait, voxel_size=args.voxel, host=args.meshcat_host)


def _views(args) -> None:
    from msdm_drake.scene.views import load_views, view_specs

    config = _episode_config(args).station
    views = load_views(config.placement, config.views)
    records = []
    for k, name in enumerate(views.names):
        X_SC = views.X_SC(k)
        pitch, yaw = views.pitch_yaw_deg(k)
        records.append({"index": k, "name": name, "q": views.q[k].round(6).tolist(),
                        "camera_xyz_S": X_SC.translation().round(4).tolist(),
                        "view_direction_S": X_SC.rotation().col(2).round(4).tolist(),
                        "pitch_deg": round(pitch, 2), "yaw_deg": round(yaw, 2)})
    if args.json:
        print(json.dumps(records))
        return
    for r in records:
        x, y, z = r["camera_xyz_S"]
        print(f"view {r['index']:3d} {r['name']:<18s} camera at ({x:+.3f}, {y:+.3f}, {z:+.3f}) m "
              f"in S, pitch {r['pitch_deg']:+6.1f}°, yaw {r['yaw_deg']:+6.1f}°, "
              f"q = {[round(v, 3) for v in r['q']]}")
    z = [r["camera_xyz_S"][2] for r in records]
    pitch, yaw = ([abs(r[k]) for r in records] for k in ("pitch_deg", "yaw_deg"))
    print(f"{len(records)} of {len(view_specs(config.views))} candidate views reachable; "
          f"cameras {min(z):.3f}-{max(z):.3f} m above the board, |pitch| <= {max(pitch):.1f}°, "
          f"|yaw| <= {max(yaw):.1f}°")


def _generate_maps(args) -> None:
    from msdm_drake.data.generate_maps import MapGenerationJob, generate_maps

    check_output_folder(args.out, "map dataset")
    kinds = {} if args.kinds is None else {
        "kinds": tuple(k.strip() for k in args.kinds.split(",") if k.strip())}
    out = generate_maps(MapGenerationJob(out=args.out, scenes=args.scenes, seed=args.seed,
                                         voxel_size=args.voxel, workers=args.workers,
                                         station=_episode_config(args).station,
                                         views_per_scene=args.views_per_scene, **kinds))
    print(f"{out}: {args.scenes} scenes")


def _add_training_args(p, config_name: str) -> None:
    """The options both trainers take: a config file and overrides of its common fields."""
    p.add_argument("--config", help=f"YAML of {config_name} fields")
    p.add_argument("--epochs", type=_POSITIVE)
    p.add_argument("--max-minutes", type=_number(), dest="max_minutes")
    p.add_argument("--seed", type=_SEED)
    p.add_argument("--batch-size", type=_POSITIVE, dest="batch_size")


def _training_config(path, defaults):
    """``defaults`` updated from the training config file ``path`` (if given), checked."""
    if not path:
        return defaults
    from msdm_drake.config_files import load_config

    config = load_config(path, type(defaults), defaults=defaults)
    try:
        config.validate()
    except MsdmError as e:
        raise MsdmError(f"{path}: {e}") from None
    return config


def _train_completion(args) -> None:
    from msdm_drake.learning.train_completion import CompletionTrainConfig, train_completion

    check_output_file(args.out, "weights file")
    config = _training_config(args.config, CompletionTrainConfig())
    config.data_dir = args.data
    config.out_file = args.out
    config.plain = args.plain or config.plain
    for name in ("epochs", "max_minutes", "seed", "batch_size"):
        if getattr(args, name) is not None:
            setattr(config, name, getattr(args, name))
    result = train_completion(config)
    print(json.dumps({k: v for k, v in result.items() if k != "history"}))


def _generate_pushes(args) -> None:
    from msdm_drake.data.generate_pushes import PushGenerationJob, generate_pushes

    check_output_folder(args.out, "push dataset")
    result = generate_pushes(PushGenerationJob(
        out=args.out, scenes=args.scenes, seed=args.seed, voxel_size=args.voxel,
        workers=args.workers, views_before=args.views_before, objects=args.objects,
        station=_episode_config(args).station, views_per_scene=args.views_per_scene,
        **({} if args.kinds is None else {
            "kinds": tuple(k.strip() for k in args.kinds.split(",") if k.strip())})))
    skipped = f", skipped {result['skipped']} (see skipped.jsonl)" if result["skipped"] else ""
    print(f"{result['out']}: {result['shards']} pushes of {args.scenes} samples{skipped}")


def _train_push(args) -> None:
    from pathlib import Path

    from msdm_drake.learning.train_push import PushTrainConfig, train_push

    check_output_file(args.out, "weights file")
    config = _training_config(args.config, PushTrainConfig())
    config.data_dir = args.data
    config.out_file = args.out
    if args.completion is not None:
        config.completion_weights = "" if args.completion.lower() == "none" else args.completion
    if config.completion_weights and not Path(config.completion_weights).is_file():
        raise MsdmError(f"{config.completion_weights}: no such completion weights file (train "
                        f"v_o with `msdm train completion`, or pass --completion none for the "
                        f"naive-update fallback)")
    for name in ("epochs", "max_minutes", "seed", "batch_size"):
        if getattr(args, name) is not None:
            setattr(config, name, getattr(args, name))
    result = train_push(config)
    print(json.dumps({k: v for k, v in result.items() if k != "history"}))


def _push_records(pushes) -> list[dict]:
    from msdm_drake.data.generate_pushes import candidate_record
    from msdm_drake.data.push_execution import push_uncertainty, rank_pushes

    rank = {id(c): r for r, c in enumerate(rank_pushes(pushes.belief, pushes.candidates))}
    return [{"index": i, **candidate_record(c), "rank": rank.get(id(c)),
             "uncertainty": round(push_uncertainty(pushes.belief, c), 2) if c.plan_ok else None}
            for i, c in enumerate(pushes.candidates)]


def _push_sample(args) -> None:
    from msdm_drake.data.generate_pushes import plan_scene_pushes
    from msdm_drake.scene.scene_file import load_scene

    pushes = plan_scene_pushes(load_scene(args.scene), args.seed, args.k, args.views)
    records = _push_records(pushes)
    if args.json:
        print(json.dumps(records))
        return
    print(f"{args.scene}: {len(records)} candidates from views {pushes.belief_views} "
          f"(seed {args.seed})")
    for r in records:
        status = f"rank {r['rank']}, {r['swept_voxels']} swept voxels" if r["plan_ok"] else (
            f"failed: {r['reason']}")
        print(f"  {r['index']:2d} {r['start']} -> {r['end']} m, {r['length'] * 100:.1f} cm, "
              f"planned in {r['planning_time']:.2f} s, {status}")


def _push_execute(args) -> None:
    from dataclasses import replace
    from pathlib import Path

    from msdm_drake.data.generate_pushes import plan_scene_pushes
    from msdm_drake.data.push_execution import (
        ExecutionConfig,
        execute_push,
        rank_pushes,
        valid_scene,
    )
    from msdm_drake.scene.scene_file import load_scene, save_scene

    scene = load_scene(args.scene)
    check_output_file(args.out, "scene file")
    meshcat = None
    if args.meshcat:
        from msdm_drake.systems.scene_viewer import localhost_meshcat

        meshcat = localhost_meshcat(args.meshcat_host)
        print(f"Meshcat: {meshcat.web_url()}", flush=True)
    pushes = plan_scene_pushes(scene, args.seed, args.k, args.views)
    ranked = rank_pushes(pushes.belief, pushes.candidates)
    if not ranked:
        reasons = sorted({c.reason for c in pushes.candidates}) or ["no candidates sampled"]
        raise MsdmError(f"{args.scene}: no valid push among {len(pushes.candidates)} candidates "
                        f"(seed {args.seed}): {'; '.join(reasons)}")
    push = ranked[0]
    outcome = execute_push(pushes.station, push.plan, ExecutionConfig(
        realtime_rate=1.0 if meshcat is not None else 0.0), meshcat=meshcat)
    after, removed = valid_scene(outcome)
    name = scene.name or Path(args.scene).stem
    save_scene(replace(after, name=f"{name}_pushed"), args.out)
    for lost in outcome.lost + removed:
        print(f"removed object {lost.index} ({lost.class_name}): {lost.reason}, at "
              f"{[round(v, 3) for v in lost.xyz]} m", file=sys.stderr)
    moved = sum(float(d) > 0.005 for d in (outcome.displacement ** 2).sum(1) ** 0.5)
    record = {"push": _push_records(pushes)[pushes.candidates.index(push)],
              "outcome": outcome.to_dict(), "removed": [o.to_dict() for o in removed],
              "out": str(args.out)}
    if args.json:
        print(json.dumps(record))
    else:
        print(f"{args.out}: pushed {push.start_S.round(3).tolist()} -> "
              f"{push.end_S.round(3).tolist()} m; {moved} objects moved > 5 mm, "
              f"{len(after.objects)} of {len(scene.objects)} objects left; "
              f"{outcome.sim_time:.1f} s simulated in {outcome.wall_time:.1f} s")
    if meshcat is not None and args.wait:
        import time

        print("serving until Ctrl-C", flush=True)
        while True:
            time.sleep(1.0)


def _episode_config(args):
    from msdm_drake.systems.episode_diagram import load_episode_config

    return load_episode_config(args.scenario_file, args.scenario_name)


def _episode(args, scene_path, agent: str, budget: int, seed: int, print_status: bool):
    """Runs one episode for ``msdm run`` / ``msdm demo``; returns its record."""
    from dataclasses import replace
    from pathlib import Path

    from msdm_drake.eval.episode import model_files, run_episode
    from msdm_drake.scene.scene_file import load_scene
    from msdm_drake.scene.scene_geometry import check_scene_geometry

    config = _episode_config(args)
    scene = load_scene(scene_path, check_geometry=False)
    if not getattr(args, "skip_geometry_check", False):
        try:
            check_scene_geometry(scene, source=str(scene_path))
        except MsdmError as e:
            raise MsdmError(f"{e} (a scene that --save-scene wrote after a push may rest a few "
                            f"mm into the shelf or another object: add --skip-geometry-check)"
                            ) from None
    scene = scene if scene.name else replace(scene, name=Path(scene_path).stem)
    model_files(agent, config)  # Missing weights: fail before anything starts.
    meshcat = None
    if args.meshcat:
        from msdm_drake.systems.scene_viewer import localhost_meshcat

        meshcat = localhost_meshcat(args.meshcat_host)
        print(f"Meshcat: {meshcat.web_url()}", flush=True)
    return run_episode(scene, agent, budget, seed, config, meshcat,
                       save_belief=getattr(args, "save_belief", None),
                       save_scene_to=getattr(args, "save_scene", None),
                       kinematic_views=getattr(args, "kinematic_views", False),
                       print_status=print_status)


def _print_record(record: dict) -> None:
    names = (("occ_iou", "occ IoU"), ("sem_miou", "sem mIoU"), ("occ_ece", "occ ECE"),
             ("sem_mece", "sem mECE"), ("completion", "completion"))

    def metrics(entry):
        return "  ".join(f"{label} {entry[key]:.3f}" for key, label in names)

    print(f"{record['scene']}: agent {record['agent']}, budget {record['budget']}, "
          f"seed {record['seed']}")
    for s in record["steps"]:
        what = (f"push {s['push']['length'] * 100:.0f} cm" if s["action"] == "push"
                else f"view {s['view']}")
        failed = f"  (push failed: {s['failed_push']})" if "failed_push" in s else ""
        print(f"  step {s['t']:2d}: {what:<12s} {metrics(s)}  decision {s['decision_s']:.2f} s"
              f"{failed}")
    f = record["final"]
    pushes = "1 push" if f["pushes"] == 1 else f"{f['pushes']} pushes"
    print(f"  final:         {metrics(f)}  {f['steps']} steps, {pushes}, "
          f"stop: {f['stop']}, {f['sim_time']:.1f} s simulated in {f['wall_s']:.1f} s")


def _run(args) -> None:
    record = _episode(args, args.scene, args.agent, args.budget, args.seed, print_status=False)
    if args.json:
        print(json.dumps(record))
    else:
        _print_record(record)


def _demo(args) -> None:
    from msdm_drake.eval.episode import DEMO_SCENE, locate

    scene = args.scene or locate(DEMO_SCENE, "demo scene")
    _print_record(_episode(args, scene, args.agent, DEMO_BUDGET, 0, print_status=True))


def _diagram(args) -> None:
    from msdm_drake.eval.episode import DEMO_SCENE, locate, make_agent
    from msdm_drake.scene.scene_file import load_scene
    from msdm_drake.systems.diagram_picture import (
        dot_executable,
        episode_graphviz,
        output_format,
        render_graphviz,
    )

    check_output_file(args.out, "picture")
    if output_format(args.out) != "dot":
        dot_executable()  # No Graphviz: fail before building anything.
    config = _episode_config(args)
    scene = load_scene(args.scene or locate(DEMO_SCENE, "demo scene"))
    policy, completion = make_agent(args.agent, config)
    meshcat = None
    if args.meshcat:
        from msdm_drake.systems.scene_viewer import localhost_meshcat

        meshcat = localhost_meshcat()
    source = episode_graphviz(scene, policy, config, completion, args.depth, meshcat)
    print(f"{render_graphviz(source, args.out)}: the episode Diagram (agent {args.agent}, "
          f"depth {args.depth}{', with Meshcat' if meshcat is not None else ''})")


def _evaluate(args) -> None:
    from msdm_drake.eval.batch import run_batch
    from msdm_drake.eval.batch_config import load_batch

    batch = load_batch(args.config, results=args.out, scenario_file=args.scenario_file,
                       scenario_name=args.scenario_name)
    check_output_file(batch.results, "results file")
    summary = run_batch(batch, workers=args.workers, backend=args.backend,
                        address=args.address, resume=args.resume,
                        retry_failed=args.retry_failed, rerun_changed=args.rerun_changed,
                        progress=not args.no_progress, dry_run=args.dry_run)
    if args.dry_run:
        info = batch.describe()
        print(json.dumps({**info, "runs_to_do": summary.planned_runs,
                          "records_done": summary.skipped_records}))
        return
    failed = (f", {summary.failed_runs} failed (status failed in the results)"
              if summary.failed_runs else "")
    print(f"{summary.results}: {summary.runs} runs, {summary.records} records written"
          f"{failed}; {summary.skipped_records} records were already there; "
          f"{summary.wall_s:.0f} s")


def _report(args) -> None:
    from msdm_drake.eval.report import make_report

    check_output_folder(args.out, "report")
    result = make_report(args.results, args.out)
    missed = [g for g in result["paper_comparison"] if g["status"] == "MISSED"]
    print(f"{args.out}/report.md: {result['records']} records, {result['failed']} failed, "
          f"figures {', '.join(result['figures'].values()) or 'none'}; "
          f"{len(missed)} of the paper's figures missed")


def _list_of(kind, low):
    """An argparse type: comma-separated values of ``kind``, each >= ``low``."""
    def parse(text: str) -> list:
        try:
            values = [kind(v) for v in text.split(",") if v.strip()]
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected comma-separated numbers, got "
                                             f"{text!r}") from None
        if not values or any(not math.isfinite(v) or v < low for v in values):
            raise argparse.ArgumentTypeError(f"expected comma-separated numbers >= {low}, got "
                                             f"{text!r}")
        return values
    return parse


def _bench(args) -> None:
    from msdm_drake.eval.bench import BenchConfig, run_bench
    from msdm_drake.eval.bench_report import write_bench

    if args.out:
        check_output_folder(args.out, "bench results")
    config = BenchConfig(view_counts=args.views, device=args.device, repeats=args.repeats,
                         episode_budget=args.episode_budget, scenario_file=args.scenario_file,
                         scenario_name=args.scenario_name)
    config.voxel_sizes = args.voxel or config.voxel_sizes
    config.headline_voxel = 0.01 if 0.01 in config.voxel_sizes else config.voxel_sizes[0]
    config.headline_views = 30 if 30 in config.view_counts else config.view_counts[0]
    result = run_bench(config, progress=lambda text: print(f"bench: {text}", file=sys.stderr,
                                                           flush=True))
    files = write_bench(result, args.out) if args.out else {}
    if args.json:
        print(json.dumps(result))
        return
    for t in result["headline"]["targets"]:
        value = "n/a" if t["value"] is None else f"{t['value']:.3g}"
        print(f"{'met   ' if t['met'] else 'MISSED'} {t['target']}: {value} "
              f"({t['kind']} {t['limit']:g})")
    print(f"{result['wall_s']:.0f} s" + (f"; wrote {', '.join(str(f) for f in files.values())}"
                                         if files else ""))


def _switch(p: argparse.ArgumentParser, flag: str, help: str | None = None) -> None:
    """An on/off option ``flag`` (``--dry-run`` sets ``args.dry_run``)."""
    p.add_argument(flag, action="store_true", help=help)


def _add_scenario(p: argparse.ArgumentParser, batch: bool = False,
                  name: str = "default") -> None:
    """``--scenario-file`` and ``--scenario-name`` (for a batch: overriding its config's;
    else ``name`` by default)."""
    file_default, name_default = (("the batch config's", "the batch config's") if batch
                                  else ("the package's scenarios", name))
    p.add_argument("--scenario-file", dest="scenario_file", metavar="FILE",
                   help=f"YAML file of named episode scenarios (default: {file_default})")
    p.add_argument("--scenario-name", dest="scenario_name", metavar="NAME",
                   default=None if batch else name,
                   help=f"the scenario of that file: default, cautious_pushes, paper_pushes, "
                        f"v_o_pushed, ... (default: {name_default})")


def _add_world(p: argparse.ArgumentParser) -> None:
    """The world a dataset is generated in: a scenario's station, and the views a sample
    observes."""
    _add_scenario(p)
    p.add_argument("--views-per-scene", type=_POSITIVE, default=None, dest="views_per_scene",
                   help="observe each sample from this many candidate views, drawn at random "
                        "(default: every view)")


def _add_meshcat_host(p: argparse.ArgumentParser) -> None:
    p.add_argument("--meshcat-host", dest="meshcat_host", default="localhost",
                   help="interface Meshcat listens on (default localhost; 0.0.0.0 exposes it "
                   "to every network the machine is on)")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="msdm", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    scene = sub.add_parser("scene", help="sample, validate or visualise scene files")
    scene_sub = scene.add_subparsers(dest="scene_command", required=True, parser_class=_Parser)
    p = scene_sub.add_parser("sample", help="sample and settle a scene, write it to --out")
    p.add_argument("--kind", choices=SCENE_KINDS, default="random")
    p.add_argument("--seed", type=_SEED, required=True)
    p.add_argument("--objects", type=_POSITIVE, default=None,
                   help="number of objects (default: random; dense and hard scenes: from "
                        "their cover)")
    p.add_argument("--out", required=True)
    _add_scenario(p)
    p.set_defaults(func=_scene_sample)
    p = scene_sub.add_parser("sample-set", help="sample scenes until COUNT of them hide at "
                             "least MIN_HIDDEN objects from every view; write them to --out")
    p.add_argument("--kind", choices=SCENE_KINDS, default="hard")
    p.add_argument("--count", type=_POSITIVE, required=True)
    p.add_argument("--seed", type=_SEED, required=True, help="the first seed tried")
    p.add_argument("--min-hidden", type=int, default=4, dest="min_hidden",
                   help="objects no candidate view sees, at least (default 4)")
    p.add_argument("--min-hidden-share", type=float, default=0.0, dest="min_hidden_share",
                   help="share of the occupied voxels those objects hold, at least (0 to 1, "
                        "default 0)")
    p.add_argument("--out", required=True, help="the set's folder")
    _add_scenario(p)
    p.set_defaults(func=_scene_sample_set)
    p = scene_sub.add_parser("check", help="validate a scene file and report what is visible")
    p.add_argument("file")
    _add_scenario(p)
    _switch(p, "--json")
    p.set_defaults(func=_scene_check)
    p = scene_sub.add_parser("show", help="show a scene in Meshcat and print its URL")
    p.add_argument("file")
    p.add_argument("--voxel", type=_number(), default=0.01, help="ground-truth voxel size, m")
    _switch(p, "--no-wait", "exit after drawing (default: serve until Ctrl-C)")
    _add_meshcat_host(p)
    p.set_defaults(func=_scene_show)

    p = sub.add_parser("views", help="list the scenario's reachable candidate views (camera "
                       "poses in S, pitch and yaw, arm q)")
    _switch(p, "--json")
    _add_scenario(p)
    p.set_defaults(func=_views)
    generate = sub.add_parser("generate", help="generate training data (resumable)")
    generate_sub = generate.add_subparsers(dest="generate_command", required=True,
                                           parser_class=_Parser)
    p = generate_sub.add_parser("maps", help="map-completion dataset (msdm-maps/1)")
    p.add_argument("--scenes", type=_POSITIVE, required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--workers", type=_POSITIVE, default=1)
    p.add_argument("--seed", type=_SEED, default=0, help="seed of scene 0 (scene i: seed + i)")
    p.add_argument("--voxel", type=_number(), default=0.01, help="voxel size, m")
    p.add_argument("--kinds", help="scene kinds cycled over the scenes, comma-separated: "
                                   "random, structured, dense, hard, handcrafted, pushed (a "
                                   "scene after one simulated push) (default: "
                                   "random,structured)")
    _add_world(p)
    p.set_defaults(func=_generate_maps)

    p = generate_sub.add_parser("pushes", help="push-dynamics dataset (msdm-pushes/1)")
    p.add_argument("--scenes", type=_POSITIVE, required=True,
                   help="samples (one scene, one push each)")
    p.add_argument("--out", required=True)
    p.add_argument("--workers", type=_POSITIVE, default=1)
    p.add_argument("--seed", type=_SEED, default=0, help="seed of sample 0 (sample i: seed + i)")
    p.add_argument("--views-before", type=_POSITIVE, default=3, dest="views_before",
                   help="random views in the belief the pushes are sampled from")
    p.add_argument("--objects", type=_POSITIVE, default=None,
                   help="objects per scene (default: random)")
    p.add_argument("--kinds", help="scene kinds cycled over the samples, comma-separated: "
                                   "random, structured, dense, hard (default: "
                                   "random,structured)")
    p.add_argument("--voxel", type=_number(), default=0.01, help="voxel size, m")
    _add_world(p)
    p.set_defaults(func=_generate_pushes)

    train = sub.add_parser("train", help="train the learned models")
    train_sub = train.add_subparsers(dest="train_command", required=True, parser_class=_Parser)
    p = train_sub.add_parser("completion", help="train v_o (map completion); resumes from its "
                             "checkpoint")
    p.add_argument("--data", required=True, help="msdm-maps/1 dataset directory")
    p.add_argument("--out", required=True, help="weights file to write (card: same stem .json)")
    _switch(p, "--plain", "train the non-evidential twin")
    _add_training_args(p, "CompletionTrainConfig")
    p.set_defaults(func=_train_completion)

    p = train_sub.add_parser("push", help="train v_a (push dynamics); resumes from its checkpoint")
    p.add_argument("--data", required=True, help="msdm-pushes/1 dataset directory")
    p.add_argument("--out", required=True, help="weights file to write (card: same stem .json)")
    p.add_argument("--completion", help="trained v_o weights building the pre-push beliefs "
                   "(default: models/completion.pt); 'none': the naive update")
    _add_training_args(p, "PushTrainConfig")
    p.set_defaults(func=_train_push)

    push = sub.add_parser("push", help="sample, plan and execute pushes on a scene file")
    push_sub = push.add_subparsers(dest="push_command", required=True, parser_class=_Parser)
    for name, help_text in (("sample", "sample push candidates and plan them"),
                            ("execute", "execute the best-ranked valid push, write the scene")):
        p = push_sub.add_parser(name, help=help_text)
        p.add_argument("--scene", required=True, help="scene file (msdm-scene/1)")
        p.add_argument("--seed", type=_SEED, required=True, help="seeds belief views and sampling")
        p.add_argument("--k", type=_POSITIVE, default=10, help="candidates to sample")
        p.add_argument("--views", type=_POSITIVE, default=3, help="random views in the belief")
        _switch(p, "--json")
    p = push_sub.choices["sample"]
    p.set_defaults(func=_push_sample)
    p = push_sub.choices["execute"]
    p.add_argument("--out", required=True, help="scene file to write after the push")
    _switch(p, "--meshcat", "show the motion in Meshcat (localhost; real time, then "
            "published as a recording)")
    _switch(p, "--wait", "with --meshcat: serve until Ctrl-C")
    _add_meshcat_host(p)
    p.set_defaults(func=_push_execute)

    p = sub.add_parser("run", help="one episode of an agent on a scene (the episode Diagram)")
    p.add_argument("--scene", required=True, help="scene file (msdm-scene/1)")
    p.add_argument("--agent", required=True, choices=AGENTS)
    p.add_argument("--budget", type=_integer(0), required=True, help="actions (views and pushes)")
    p.add_argument("--seed", type=_SEED, required=True)
    _switch(p, "--meshcat", "show it in Meshcat (localhost)")
    _switch(p, "--json", "print the episode record as JSON")
    p.add_argument("--save-belief", dest="save_belief", metavar="FILE.npz",
                   help="write the final belief and ground truth")
    p.add_argument("--save-scene", dest="save_scene", metavar="FILE.yaml",
                   help="write the scene as the episode left it (objects where they rest)")
    _switch(p, "--skip-geometry-check", "run the scene without checking that its objects lie "
            "inside the shelf and apart (for a --save-scene file written after a push)")
    _switch(p, "--kinematic-views", "fast view-to-view moves, as the batches run (pushes stay "
            "simulated)")
    _add_scenario(p)
    _add_meshcat_host(p)
    p.set_defaults(func=_run)
    p = sub.add_parser("demo", help="the full msdm agent on a built-in handcrafted scene, in "
                       "the tall compartment, where it pushes (--scenario-name default: the "
                       "authors' world)")
    _switch(p, "--meshcat", "animate it in Meshcat (localhost)")
    p.add_argument("--scene", help="another scene file")
    p.add_argument("--agent", default="msdm", choices=AGENTS,
                   help="another agent (default msdm; vpp pushes, e.g. on "
                        "experiments/scenes/handcrafted/hc_12_wall.yaml)")
    _add_scenario(p, name=DEMO_SCENARIO)
    _add_meshcat_host(p)
    p.set_defaults(func=_demo)
    p = sub.add_parser("diagram", help="render the episode Diagram's system graph (Graphviz)")
    p.add_argument("--out", required=True, help="picture to write: .svg, .png, .pdf, or .dot "
                   "(the Graphviz text; needs no Graphviz)")
    p.add_argument("--depth", type=_POSITIVE, default=1, help="levels of nested Diagrams to open "
                   "(default 1: the station as one box; 2: its plant, scene graph, camera)")
    _switch(p, "--meshcat", "include the Meshcat visualizers and status display (as in "
            "`msdm demo --meshcat`)")
    p.add_argument("--agent", default="random", choices=AGENTS,
                   help="the planner's agent (default random: needs no weights)")
    p.add_argument("--scene", help="scene file (default: the demo scene)")
    _add_scenario(p)
    p.set_defaults(func=_diagram)
    p = sub.add_parser("evaluate", help="run an evaluation batch into a results file "
                       "(resumable; local processes or Ray)")
    p.add_argument("--config", required=True, help="batch config YAML (experiments/fig3.yaml)")
    p.add_argument("--out", help="results file (JSON lines; default: the config's results)")
    p.add_argument("--workers", type=_POSITIVE, help="local: processes (default 1, in this "
                   "process); ray: tasks in flight (default: the cluster's CPUs)")
    p.add_argument("--backend", choices=["local", "ray"], default="local")
    p.add_argument("--address", help="ray: the cluster (auto, ray://host:10001; default: "
                   "start a local instance)")
    _switch(p, "--resume", "continue the results file, skipping the episodes it holds")
    _switch(p, "--retry-failed", "with --resume: run the failed episodes again")
    _switch(p, "--rerun-changed", "with --resume: run again the episodes of agents whose "
            "weights changed (the new records supersede the old, which stay in the file)")
    _switch(p, "--dry-run", "print what the batch would run (JSON) and exit")
    _switch(p, "--no-progress", "no progress bar")
    _add_scenario(p, batch=True)
    p.set_defaults(func=_evaluate)
    p = sub.add_parser("report", help="Markdown + PNG report of evaluation results")
    p.add_argument("results", nargs="+", help="results files (JSON lines)")
    p.add_argument("--out", required=True, help="report folder")
    p.set_defaults(func=_report)
    p = sub.add_parser("bench", help="time the pipeline's parts side by side with OctoMap "
                       "(needs the bench extra: octomap-python)")
    _switch(p, "--json", "print the result as JSON")
    p.add_argument("--device", choices=["cpu", "cuda"], default="cpu",
                   help="torch device of the information gain (default cpu)")
    p.add_argument("--voxel", type=_list_of(float, 0.0),
                   help="voxel sizes, m, comma-separated, each dividing the scenario's "
                   "compartment (default 0.01,0.005)")
    p.add_argument("--views", type=_list_of(int, 1), default=[10, 30, 100],
                   help="|V| of the information-gain table, comma-separated (default "
                   "10,30,100)")
    p.add_argument("--repeats", type=_POSITIVE, default=5, help="timed runs per figure "
                   "(median; default 5)")
    p.add_argument("--episode-budget", dest="episode_budget", type=_integer(0), default=10,
                   help="actions of the timed msdm episode (0: none; default 10)")
    p.add_argument("--out", help="folder for bench.json, bench.md and bench.png")
    _add_scenario(p)
    p.set_defaults(func=_bench)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    keep_freed_memory()
    try:
        args.func(args)
    except MsdmError as e:
        print(f"msdm: error: {' '.join(str(e).splitlines())}", file=sys.stderr)  # One line.
        return 2
    except OSError as e:  # A file or folder the command could not read or write.
        print(f"msdm: error: {describe_os_error(e)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("msdm: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
