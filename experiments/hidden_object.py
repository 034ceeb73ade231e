"""Do msdm's pushes find the object that the handcrafted scenes hide? Score each agent's final
map on that object alone.

Every handcrafted scene hides object 0 (a small box or can) from every candidate view
(``experiments/scenes/make_handcrafted.py``): only a push, or v_o's completion of occluded
space, can put it in the map. For each scene and each *run* (an agent, an episode config and,
optionally, settings changed in it: ``msdm:diagrams/episode.yaml:policy.max_moved_objects=0``;
budget 10, ``--seed`` 0 by default, kinematic views, as ``msdm evaluate`` runs them) the final
map is scored against the final ground truth (where the push left the object) on:

* ``hidden_occ_recall``: the share of the hidden object's voxels the map holds occupied
  (p_occ > 0.5), and ``hidden_occ_p``, their mean p_occ;
* ``hidden_sem_recall``: the share of the columns whose top voxel is the hidden object's in
  which the semantic map's most probable class is the object's class;
* ``others_occ_recall``, ``others_sem_recall``: the same over the scene's other objects'
  voxels and columns, for reference;
* ``hidden_visible_pixels``: the pixels showing the hidden object, summed over every
  candidate view, in the scene as the episode left it (``run_episode(save_scene_to=...)``;
  None when the object left the shelf): above 0, some view could have mapped it; and
  ``hidden_pixels_taken``, those in the views the episode took after its last push;
* ``occ_iou`` and the number of executed pushes, from the episode's record.

The summary gives each run's means and, paired per scene against the first run (msm by
default), the hidden object's recall differences with their bootstrap 95 % intervals; an
episode that pushed the hidden object off the shelf has no hidden-object scores (null) and is
left out of those means and pairs.

The agents on the 26 handcrafted scenes:

    OMP_NUM_THREADS=1 python experiments/hidden_object.py --scenes experiments/scenes/handcrafted \\
        --runs msm:diagrams/episode.yaml msdm:diagrams/episode.yaml \\
        msdm:diagrams/episode_cautious_pushes.yaml \\
        msdm:experiments/seeds/episode_cautious_k20.yaml vpp:diagrams/episode.yaml \\
        --out experiments/hidden_object_hc.json --workers 2

(5 min on 2 cores). The moved-object filter on and off, with the last push's rank (9 min; the
cautious K = 20 scenario ``C=experiments/seeds/episode_cautious_k20.yaml``):

    R=msm:diagrams/episode.yaml
    for f in 1 0; do for r in 0 1 2 3 4; do
        R="$R msdm:$C:policy.max_moved_objects=$f,policy.last_push_rank=$r"; done; done
    python experiments/hidden_object.py --scenes experiments/scenes/handcrafted --runs $R \\
        --out experiments/hidden_object_filter_hc.json --workers 2

and, on the tuning scenes (``data/handcrafted_tuning``, 5 min) and on 40 handcrafted scenes no
setting was chosen on (``data/handcrafted_check``, 3 min; both made by ``make_handcrafted.py``):

    python experiments/hidden_object.py --scenes data/handcrafted_tuning --runs \\
        msm:diagrams/episode.yaml msdm:$C msdm:$C:policy.max_moved_objects=0 \\
        msdm:$C:policy.max_moved_objects=2 msdm:$C:policy.max_moved_objects=3 \\
        msdm:$C:policy.moved_object_margin=0 \\
        msdm:$C:policy.max_moved_objects=2,policy.moved_object_margin=0 \\
        --out experiments/hidden_object_filter_tune.json --workers 2
    python experiments/hidden_object.py --scenes data/handcrafted_check --runs \\
        msm:diagrams/episode.yaml msdm:$C msdm:$C:policy.max_moved_objects=0 \\
        --out experiments/hidden_object_filter_check.json --workers 2
"""

import argparse
import dataclasses
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import yaml

from msdm_drake.errors import MsdmError
from msdm_drake.eval.episode import run_episode
from msdm_drake.eval.paired import paired_difference, scene_means
from msdm_drake.eval.results import executed_pushes, write_json_atomic
from msdm_drake.mapping.belief import Belief
from msdm_drake.mapping.ground_truth import GroundTruth, top_label, top_occupied
from msdm_drake.scene.scene_file import load_scene
from msdm_drake.scene.station import ShelfStation, StationConfig
from msdm_drake.systems.episode_diagram import load_episode_config

#: The runs compared by default: ``agent:episode config``; the first is the reference.
DEFAULT_RUNS = ("msm:diagrams/episode.yaml", "msdm:diagrams/episode.yaml",
                "msdm:diagrams/episode_cautious_pushes.yaml", "vpp:diagrams/episode.yaml")
#: The object every handcrafted scene hides (``handcrafted_candidate``).
HIDDEN = 0
BUDGET = 10
_METRICS = ("hidden_occ_recall", "hidden_occ_p", "hidden_sem_recall", "others_occ_recall",
            "others_sem_recall", "occ_iou", "pushes")


def _mean(values: np.ndarray) -> float:
    """The mean of ``values``, NaN when there are none."""
    return float(values.mean()) if values.size else float("nan")


def object_recall(belief: Belief, truth: GroundTruth, hidden: int = HIDDEN) -> dict[str, float]:
    """The hidden object's and the other objects' recall in ``belief`` (module docstring);
    the hidden object's are NaN when ``truth`` holds no voxel of it (it left the shelf)."""
    p = belief.p_occupied()
    mine = truth.objects == hidden
    others = truth.occupancy & ~mine
    top_object = top_label(truth.objects, top_occupied(truth.occupancy), -1)
    sem_hit = belief.sem_argmax() == truth.semantic
    hidden_cols = top_object == hidden
    other_cols = (top_object >= 0) & ~hidden_cols
    return {"hidden_occ_recall": _mean(p[mine] > 0.5), "hidden_occ_p": _mean(p[mine]),
            "hidden_sem_recall": _mean(sem_hit[hidden_cols]),
            "others_occ_recall": _mean(p[others] > 0.5),
            "others_sem_recall": _mean(sem_hit[other_cols])}


def parse_run(text: str) -> tuple[str, str, dict]:
    """``agent:config[:key=value,...]`` → (agent, config path, {dotted key: value}); the values
    are read as YAML. ValueError naming the text otherwise."""
    parts = text.split(":", 2)
    if len(parts) < 2 or not all(parts):
        raise ValueError(f"run {text!r} is not 'agent:episode_config.yaml[:key=value,...]'")
    agent, config, items = parts[0], parts[1], parts[2].split(",") if len(parts) == 3 else []
    settings = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ValueError(f"run {text!r}: setting {item!r} is not key=value")
        settings[key] = yaml.safe_load(value)
    return agent, config, settings


def with_settings(config, settings: dict):
    """``config`` with each dotted key of ``settings`` (``policy.max_moved_objects``) set;
    ValueError naming a key the config does not have."""
    for key, value in settings.items():
        *parents, name = key.split(".")
        chain = [config]
        for part in parents:
            chain.append(getattr(chain[-1], part, None))
        if not all(dataclasses.is_dataclass(c) for c in chain) or name not in {
                f.name for f in dataclasses.fields(chain[-1])}:
            raise ValueError(f"the episode config has no setting {key!r}")
        value = dataclasses.replace(chain[-1], **{name: value})
        for parent, part in zip(reversed(chain[:-1]), reversed(parents)):
            value = dataclasses.replace(parent, **{part: value})
        config = value
    return config


def run_config(run: str):
    """The (agent, EpisodeConfig) of a run (:func:`parse_run`), with kinematic view moves."""
    agent, path, settings = parse_run(run)
    config = with_settings(load_episode_config(path), settings)
    config.validate()
    config.planner = dataclasses.replace(config.planner, kinematic_views=True)
    return agent, config


def hidden_pixels_per_view(left: Path, hidden_class: str,
                           station: ShelfStation) -> np.ndarray | None:
    """[candidate views] pixels showing the hidden object in the scene file ``left`` (as an
    episode left it); None when its first object is no longer of ``hidden_class`` (the hidden
    object left the shelf, and the file leaves it out)."""
    scene = load_scene(left, check_geometry=False)
    if not scene.objects or scene.objects[HIDDEN].class_name != hidden_class:
        return None
    station.set_scene(scene)
    return station.object_visible_pixels()[:, HIDDEN]


def views_after_last_push(steps: list[dict]) -> list[int]:
    """The candidate views an episode record's ``steps`` took after its last executed push
    (all of them without one), the fallback views of aborted pushes included."""
    pushes = executed_pushes(steps)
    first = pushes[-1] + 1 if pushes else 0
    return [s["view"] for s in steps[first:] if "view" in s]


def scene_row(scene: Path, runs: list[str], seed: int = 0) -> dict:
    """Every run's hidden-object scores on ``scene``, episodes at ``seed``."""
    row = {"scene": scene.stem}
    hidden_class = load_scene(scene).objects[HIDDEN].class_name
    station = ShelfStation(config=StationConfig(label_mode="object"))
    for run in runs:
        agent, config = run_config(run)
        final = {}

        def observer(step, belief, truth, final=final):
            if step is None:
                final.update(object_recall(belief, truth))

        with tempfile.TemporaryDirectory(prefix="msdm_hidden_") as tmp:
            left = Path(tmp) / "left.yaml"
            record = run_episode(scene, agent, BUDGET, seed, config, save_scene_to=left,
                                 observer=observer)
            pixels = hidden_pixels_per_view(left, hidden_class, station)
        taken = views_after_last_push(record["steps"])
        final["hidden_visible_pixels"] = None if pixels is None else int(pixels.sum())
        final["hidden_pixels_taken"] = None if pixels is None else int(pixels[taken].sum())
        final["occ_iou"] = record["final"]["occ_iou"]
        final["pushes"] = len(executed_pushes(record["steps"]))
        row[run] = final
    return row


def summary(rows: list[dict], runs: list[str]) -> dict:
    """Each run's means and its paired differences to the first run on the hidden object."""
    out = {"scenes": len(rows)}
    reference = runs[0]
    for run in runs:
        scores = {m: np.array([r[run][m] for r in rows], dtype=float) for m in _METRICS}
        entry = {m: float(np.nanmean(v)) for m, v in scores.items()}
        entry["episodes_with_push"] = int(np.sum(scores["pushes"] > 0))
        entry["hidden_found"] = int(np.sum(scores["hidden_occ_recall"] >= 0.5))
        pixels = [r[run]["hidden_visible_pixels"] for r in rows]
        entry["hidden_in_view"] = sum(1 for n in pixels if n)
        entry["hidden_seen"] = sum(1 for r in rows if r[run]["hidden_pixels_taken"])
        entry["hidden_left_shelf"] = sum(1 for n in pixels if n is None)
        if run != reference:
            for m in ("hidden_occ_recall", "hidden_sem_recall", "occ_iou"):
                entry[f"{m}_minus_reference"] = paired_difference(
                    scene_means(rows, lambda r, m=m: r[run][m]),
                    scene_means(rows, lambda r, m=m: r[reference][m])).to_dict()
        out[run] = entry
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", required=True, help="a folder of handcrafted scene files")
    parser.add_argument("--runs", nargs="+", default=list(DEFAULT_RUNS),
                        help="agent:episode_config.yaml[:key=value,...] (dotted keys, "
                             "policy.max_moved_objects=0), the first the reference")
    parser.add_argument("--out", required=True, help="the JSON file to write")
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--seed", type=int, default=0, help="every episode's seed")
    args = parser.parse_args()
    scenes = sorted(Path(args.scenes).glob("*.yaml"))
    if not scenes:
        raise SystemExit(f"hidden_object: no *.yaml scenes in {args.scenes}")
    try:
        for run in args.runs:
            run_config(run)
    except (ValueError, MsdmError) as err:
        raise SystemExit(f"hidden_object: {err}") from None
    if args.workers > 1:
        with ProcessPoolExecutor(args.workers) as pool:
            rows = list(pool.map(scene_row, scenes, [args.runs] * len(scenes),
                                 [args.seed] * len(scenes)))
    else:
        rows = [scene_row(scene, args.runs, args.seed) for scene in scenes]
    out = {"scenes": args.scenes, "runs": args.runs, "seed": args.seed,
           "summary": summary(rows, args.runs), "rows": rows}
    write_json_atomic(args.out, out)
    for run in args.runs:
        entry = out["summary"][run]
        print(f"{run}: occupancy IoU {entry['occ_iou']:.4f}, episodes with a push "
              f"{entry['episodes_with_push']}, hidden object in view {entry['hidden_in_view']}, "
              f"seen {entry['hidden_seen']}, its voxels held {entry['hidden_occ_recall']:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
