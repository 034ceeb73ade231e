"""Is the map after a push worse because of the scene the push left, or because of what the
map kept? msdm's views after its last push against msm run from scratch on that scene.

For each scene: msdm runs one episode (``diagrams/episode.yaml`` with ``--gamma`` and
``--min-push-angle`` set, kinematic view moves as in the batches) and saves the scene as it
left it (``run_episode(save_scene_to=...)``); where msdm pushed, msm runs from scratch on
that scene and on the original one. ``moved_on_reload`` is how far (m) any object moved in
msm's episode on the left scene: objects that rest against each other after a push may
settle again when the scene is loaded, and then the comparison is not like for like
(None: one fell off the shelf). ``hidden``: the objects that no candidate view shows a pixel
of in the original scene, with the pixels all views show of each after msdm's pushes (0:
still hidden; None: off the shelf), so whether the pushes revealed what the scene hid. The
tuning run of the README ("Pushes and the map"), about 2 min:

    python experiments/scenes/make_handcrafted.py --first-seed 100000 --count 20 \\
        --out data/handcrafted_tuning
    python experiments/post_push_scene.py --gamma 0.9 --min-push-angle 70 \\
        --scenes data/handcrafted_tuning/hc_02_alcove.yaml \\
        data/handcrafted_tuning/hc_08_alcove.yaml \\
        data/handcrafted_tuning/hc_11_alcove.yaml data/handcrafted_tuning/hc_15_wall.yaml \\
        --out experiments/post_push_scene.json

and every tuning scene at γ = 0.8 (msdm pushes in all 20), about 8 min:

    python experiments/post_push_scene.py --gamma 0.8 --scenes data/handcrafted_tuning/hc_*.yaml \
        --out experiments/post_push_scene_g08.json
"""

import argparse
import tempfile
from pathlib import Path

import numpy as np

from msdm_drake.eval.episode import run_episode
from msdm_drake.eval.results import write_json_atomic
from msdm_drake.eval.scene_check import visible_pixels
from msdm_drake.scene.scene_file import load_scene
from msdm_drake.scene.station import ShelfStation, StationConfig
from msdm_drake.systems.episode_diagram import load_episode_config


def _ious(record: dict, after: int = 0) -> list[float]:
    return [round(s["occ_iou"], 4) for s in record["steps"][after:]]


def hidden_after(scene, left, off_shelf: list[int], station: ShelfStation) -> list[dict]:
    """The objects of ``scene`` no view shows, with the pixels all views show of each in
    ``left`` (the scene after the pushes, without the ``off_shelf`` objects)."""
    before = visible_pixels(scene, station)
    kept = [i for i in range(len(scene.objects)) if i not in off_shelf]
    after = visible_pixels(left, station) if left.objects else []
    return [{"index": int(i), "class": scene.objects[i].class_name,
             "pixels_after": int(after[kept.index(i)]) if i in kept else None}
            for i in np.flatnonzero(before == 0)]


def compare(scene_path: Path, config, budget: int, folder: Path,
            station: ShelfStation) -> dict | None:
    """One scene's row, or None when msdm did not push there."""
    left_path = folder / f"{scene_path.stem}_left.yaml"
    scene = load_scene(scene_path)
    msdm = run_episode(scene, "msdm", budget, 0, config, save_scene_to=left_path)
    pushes = [i for i, s in enumerate(msdm["steps"]) if s["action"] == "push"]
    if not pushes:
        return None
    left = load_scene(left_path, check_geometry=False)
    off_shelf = [o["index"] for o in msdm["final"]["objects_off_shelf"]]
    hidden = hidden_after(scene, left, off_shelf, station)
    again = folder / f"{scene_path.stem}_again.yaml"
    on_left = run_episode(left, "msm", budget, 0, config, save_scene_to=again)
    settled = load_scene(again, check_geometry=False).objects
    moved = (None if len(settled) != len(left.objects) else  # one fell off the shelf
             max(np.linalg.norm(np.subtract(a.xyz, b.xyz)) for a, b in zip(settled, left.objects)))
    undisturbed = run_episode(scene, "msm", budget, 0, config)
    return {"scene": scene_path.stem, "pushes": len(pushes),
            "msdm_after_last_push": _ious(msdm, pushes[-1] + 1),
            "msm_on_left_scene": _ious(on_left), "msm_on_scene": _ious(undisturbed),
            "final": {"msdm": msdm["final"]["occ_iou"], "msm_on_left_scene":
                      on_left["final"]["occ_iou"], "msm_on_scene": undisturbed["final"]["occ_iou"]},
            "moved_on_reload": None if moved is None else round(float(moved), 4),
            "hidden": hidden}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", nargs="+", type=Path, required=True)
    parser.add_argument("--gamma", type=float, default=1.1)
    parser.add_argument("--min-push-angle", type=float, default=0.0)
    parser.add_argument("--budget", type=int, default=10)
    parser.add_argument("--config", help="episode YAML (default: diagrams/episode.yaml)")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    config = load_episode_config(args.config)
    config.planner.kinematic_views = True
    config.policy.gamma = args.gamma
    config.policy.push_sampler.min_push_angle_deg = args.min_push_angle
    rows = []
    station = ShelfStation(config=StationConfig(label_mode="object"))
    with tempfile.TemporaryDirectory() as folder:
        for path in args.scenes:
            row = compare(path, config, args.budget, Path(folder), station)
            print(row if row else f"{path.stem}: msdm did not push", flush=True)
            if row:
                rows.append(row)
    write_json_atomic(args.out, {"gamma": args.gamma, "min_push_angle_deg": args.min_push_angle,
                                 "budget": args.budget, "rows": rows})


if __name__ == "__main__":
    main()
