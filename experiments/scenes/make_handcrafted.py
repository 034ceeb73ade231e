"""Regenerates the handcrafted scene set: ``python experiments/scenes/make_handcrafted.py``.

Draws candidates from the templates of :mod:`msdm_drake.scene.handcrafted` (seeds 0, 1, ...)
and keeps the first 26 in which the hidden object shows zero pixels in every candidate view,
cycling through the templates so that each is represented. Writes
``experiments/scenes/handcrafted/hc_<nn>_<template>.yaml``.

A tuning set that the evaluation never sees (other seeds, another folder)::

    python experiments/scenes/make_handcrafted.py --first-seed 100000 --count 20 \
        --out data/handcrafted_tuning

**Occluders apart** (``docs/research/pushes.md``, "Occluders apart"). The templates stand their
occluders side by side, 4 mm apart, so that a push on one shoves its neighbours too. With
``--spread D`` every occluder that does not stand in line with the hidden object (its centre
more than 1 cm from the hidden object's in x) is moved D metres further from it along x, the
distractors left where they are; a candidate is kept when the moved scene is still valid and
the hidden object still unseen::

    python experiments/scenes/make_handcrafted.py --first-seed 400000 --count 20 \
        --templates wall,alcove --spread 0.03 --prefix hcs --out data/handcrafted_spaced
"""

import argparse
import dataclasses
from pathlib import Path

from msdm_drake.eval.scene_check import visible_pixels
from msdm_drake.scene.handcrafted import TEMPLATES, handcrafted_candidate
from msdm_drake.scene.scene_file import Scene, save_scene
from msdm_drake.scene.scene_geometry import find_geometry_problems
from msdm_drake.scene.station import ShelfStation

OUT = Path(__file__).with_name("handcrafted")
#: An occluder whose centre is this near the hidden object's in x stays where it is, m.
IN_LINE = 0.01


def spread_occluders(scene: Scene, occluders: int, spread: float) -> Scene:
    """``scene`` (object 0 hidden, objects 1..``occluders`` its occluders) with each occluder
    not in line with the hidden object moved ``spread`` metres further from it along x."""
    hidden_x = scene.objects[0].xyz[0]
    objects = list(scene.objects)
    for i in range(1, occluders + 1):
        x, y, z = objects[i].xyz
        dx = x - hidden_x
        if abs(dx) > IN_LINE:
            objects[i] = dataclasses.replace(objects[i],
                                             xyz=(x + spread * (1 if dx > 0 else -1), y, z))
    return Scene(tuple(objects), scene.name)


def candidate(seed: int, template: str, spread: float = 0.0) -> Scene | None:
    """The template's candidate of ``seed`` (hidden object first), its occluders spread by
    ``spread`` m; None when the draw or the spread scene is invalid."""
    drawn = handcrafted_candidate(seed, template)
    if drawn is None or spread == 0.0:
        return None if drawn is None else drawn[0]
    occluders = len(handcrafted_candidate(seed, template, distractors=0)[0].objects) - 1
    scene = spread_occluders(drawn[0], occluders, spread)
    return None if find_geometry_problems(scene) else scene


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=26)
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument("--max-seed", type=int, default=2000,
                        help="seeds tried: first-seed, ..., first-seed + max-seed - 1")
    parser.add_argument("--out", type=Path, default=OUT)
    parser.add_argument("--templates", default=",".join(TEMPLATES),
                        help=f"comma-separated, cycled through (default {','.join(TEMPLATES)})")
    parser.add_argument("--spread", type=float, default=0.0,
                        help="m each occluder not in line with the hidden object moves out")
    parser.add_argument("--prefix", default="hc", help="file names: PREFIX_<nn>_<template>.yaml")
    args = parser.parse_args()
    templates = args.templates.split(",")
    unknown = sorted(set(templates) - set(TEMPLATES))
    if unknown:
        raise SystemExit(f"make_handcrafted: unknown templates {unknown}; known: {TEMPLATES}")
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    for old in out.glob(f"{args.prefix}_*.yaml"):
        old.unlink()
    station = ShelfStation(label_mode="object")
    kept = 0
    for seed in range(args.first_seed, args.first_seed + args.max_seed):
        if kept == args.count:
            break
        template = templates[kept % len(templates)]
        scene = candidate(seed, template, args.spread)
        if scene is None or visible_pixels(scene, station)[0] > 0:
            continue
        name = f"{args.prefix}_{kept:02d}_{template}"
        save_scene(Scene(scene.objects, name), out / f"{name}.yaml")
        print(f"{name}: seed {seed}, {len(scene.objects)} objects, hidden "
              f"{scene.objects[0].class_name}")
        kept += 1
    if kept < args.count:
        raise SystemExit(f"only {kept} of {args.count} candidates passed")


if __name__ == "__main__":
    main()
