"""The ``msdm`` command line. Only this module parses arguments.

Every user error (:class:`~msdm_drake.errors.MsdmError`) ends the command with exit status 2
and a one-line message on stderr, never a traceback.
"""

from __future__ import annotations

import argparse
import json
import sys

from msdm_drake.errors import MsdmError


class _Parser(argparse.ArgumentParser):
    """argparse, with usage errors as one line and exit status 2."""

    def error(self, message):
        self.exit(2, f"msdm: error: {message} (see {self.prog} --help)\n")


def _scene_sample(args) -> None:
    from msdm_drake.scene.scene_file import save_scene
    from msdm_drake.scene.settle import sample_settled_scene

    result = sample_settled_scene(args.kind, args.seed, args.objects)
    save_scene(result.scene, args.out)
    for removed in result.removed:
        print(f"removed object {removed.index} ({removed.object.class_name}): {removed.reason}",
              file=sys.stderr)
    print(f"{args.out}: {len(result.scene.objects)} objects ({args.kind}, seed {args.seed})")


def _scene_check(args) -> None:
    from msdm_drake.eval.scene_check import check_scene_file

    report = check_scene_file(args.file)
    if args.json:
        print(json.dumps(report))
        return
    print(f"{args.file}: valid, {report['objects']} objects, "
          f"{report['occupied_voxels']} occupied voxels at {report['voxel_size']} m")
    for o in report["visible_pixels"]:
        print(f"  object {o['index']:2d} {o['class']:<18s} {o['pixels']:8d} visible pixels "
              f"over {report['views']} views")


def _scene_show(args) -> None:
    from msdm_drake.systems.scene_viewer import show_scene

    show_scene(args.file, wait=not args.no_wait, voxel_size=args.voxel)


def _views(args) -> None:
    from msdm_drake.scene.station import StationConfig
    from msdm_drake.scene.views import load_views

    config = StationConfig()
    views = load_views(config.placement, config.views)
    records = []
    for k, name in enumerate(views.names):
        X_SC = views.X_SC(k)
        records.append({"index": k, "name": name, "q": views.q[k].round(6).tolist(),
                        "camera_xyz_S": X_SC.translation().round(4).tolist(),
                        "view_direction_S": X_SC.rotation().col(2).round(4).tolist()})
    if args.json:
        print(json.dumps(records))
        return
    for r in records:
        x, y, z = r["camera_xyz_S"]
        print(f"view {r['index']:2d} {r['name']:<18s} camera at ({x:+.3f}, {y:+.3f}, {z:+.3f}) m "
              f"in S, q = {[round(v, 3) for v in r['q']]}")


def _generate_maps(args) -> None:
    from msdm_drake.data.generate_maps import MapGenerationJob, generate_maps

    if args.scenes < 1 or args.workers < 1:
        raise MsdmError(f"--scenes and --workers must be >= 1, got {args.scenes}, {args.workers}")
    out = generate_maps(MapGenerationJob(out=args.out, scenes=args.scenes, seed=args.seed,
                                         voxel_size=args.voxel, workers=args.workers))
    print(f"{out}: {args.scenes} scenes")


def _train_completion(args) -> None:
    from msdm_drake.config_files import load_config
    from msdm_drake.learning.train_completion import CompletionTrainConfig, train_completion

    config = CompletionTrainConfig()
    if args.config:
        config = load_config(args.config, CompletionTrainConfig, defaults=config)
    config.data_dir = args.data
    config.out_file = args.out
    config.plain = args.plain or config.plain
    for name in ("epochs", "max_minutes", "seed", "batch_size"):
        if getattr(args, name) is not None:
            setattr(config, name, getattr(args, name))
    result = train_completion(config)
    print(json.dumps({k: v for k, v in result.items() if k != "history"}))


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="msdm", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    scene = sub.add_parser("scene", help="sample, validate or visualise scene files")
    scene_sub = scene.add_subparsers(dest="scene_command", required=True, parser_class=_Parser)
    p = scene_sub.add_parser("sample", help="sample and settle a scene, write it to --out")
    p.add_argument("--kind", choices=["random", "structured"], default="random")
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--objects", type=int, default=None, help="number of objects (default: random)")
    p.add_argument("--out", required=True)
    p.set_defaults(func=_scene_sample)
    p = scene_sub.add_parser("check", help="validate a scene file and report what is visible")
    p.add_argument("file")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_scene_check)
    p = scene_sub.add_parser("show", help="show a scene in Meshcat and print its URL")
    p.add_argument("file")
    p.add_argument("--voxel", type=float, default=0.01, help="ground-truth voxel size, m")
    p.add_argument("--no-wait", action="store_true", help="exit after drawing (default: "
                   "serve until Ctrl-C)")
    p.set_defaults(func=_scene_show)

    p = sub.add_parser("views", help="list the candidate views (camera poses in S, arm q)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_views)
    generate = sub.add_parser("generate", help="generate training data (resumable)")
    generate_sub = generate.add_subparsers(dest="generate_command", required=True,
                                           parser_class=_Parser)
    p = generate_sub.add_parser("maps", help="map-completion dataset (msdm-maps/1)")
    p.add_argument("--scenes", type=int, required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--seed", type=int, default=0, help="seed of scene 0 (scene i: seed + i)")
    p.add_argument("--voxel", type=float, default=0.01, help="voxel size, m")
    p.set_defaults(func=_generate_maps)

    train = sub.add_parser("train", help="train the learned models")
    train_sub = train.add_subparsers(dest="train_command", required=True, parser_class=_Parser)
    p = train_sub.add_parser("completion", help="train v_o (map completion); resumes from its "
                             "checkpoint")
    p.add_argument("--data", required=True, help="msdm-maps/1 dataset directory")
    p.add_argument("--out", required=True, help="weights file to write (card: same stem .json)")
    p.add_argument("--plain", action="store_true", help="train the non-evidential twin")
    p.add_argument("--config", help="YAML of CompletionTrainConfig fields")
    p.add_argument("--epochs", type=int)
    p.add_argument("--max-minutes", type=float, dest="max_minutes")
    p.add_argument("--seed", type=int)
    p.add_argument("--batch-size", type=int, dest="batch_size")
    p.set_defaults(func=_train_completion)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        args.func(args)
    except MsdmError as e:
        print(f"msdm: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("msdm: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
