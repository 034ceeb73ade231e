"""Handcrafted scenes whose occluders stand apart (``experiments/pushes.md``, "Occluders apart").

    python experiments/scenes/make_spaced_handcrafted.py --out data/handcrafted_spaced

The templates of :mod:`msdm_drake.scene.handcrafted` stand their occluders side by side, 4 mm
apart, so that a push on one shoves its neighbours too. Here every occluder of a ``wall`` or
``alcove`` candidate (seeds ``--first-seed``, ...; their distractors kept) that does not stand
in line with the hidden object (its centre more than 1 cm from the hidden object's in x) is
moved ``--spread`` metres further from it along x. A candidate is kept when the moved scene is
still valid (no overlap, inside the workspace) and the hidden object still shows zero pixels in
every candidate view, as ``make_handcrafted.py`` requires. Writes
``OUT/hcs_<nn>_<template>.yaml``.
"""

import argparse
import dataclasses
from pathlib import Path

from msdm_drake.eval.scene_check import visible_pixels
from msdm_drake.scene.handcrafted import handcrafted_candidate
from msdm_drake.scene.scene_file import Scene, save_scene
from msdm_drake.scene.scene_geometry import find_geometry_problems
from msdm_drake.scene.station import ShelfStation, StationConfig

#: The templates whose occluders stand in a row across the shelf.
SPACED_TEMPLATES = ("wall", "alcove")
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


def spaced_candidate(seed: int, template: str, spread: float) -> Scene | None:
    """The spread candidate of ``seed``, or None when the draw or the spread scene is invalid."""
    bare = handcrafted_candidate(seed, template, distractors=0)
    full = handcrafted_candidate(seed, template)
    if bare is None or full is None:
        return None
    scene = spread_occluders(full[0], len(bare[0].objects) - 1, spread)
    return None if find_geometry_problems(scene) else scene


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--count", type=int, default=20)
    parser.add_argument("--first-seed", type=int, default=400000)
    parser.add_argument("--max-seed", type=int, default=4000,
                        help="seeds tried: first-seed, ..., first-seed + max-seed - 1")
    parser.add_argument("--spread", type=float, default=0.03,
                        help="m each occluder not in line with the hidden object moves out")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    for old in args.out.glob("hcs_*.yaml"):
        old.unlink()
    station = ShelfStation(config=StationConfig(label_mode="object"))
    kept = 0
    for seed in range(args.first_seed, args.first_seed + args.max_seed):
        if kept == args.count:
            break
        template = SPACED_TEMPLATES[kept % len(SPACED_TEMPLATES)]
        scene = spaced_candidate(seed, template, args.spread)
        if scene is None or visible_pixels(scene, station)[0] > 0:
            continue
        name = f"hcs_{kept:02d}_{template}"
        save_scene(Scene(scene.objects, name), args.out / f"{name}.yaml")
        print(f"{name}: seed {seed}, {len(scene.objects)} objects, hidden "
              f"{scene.objects[0].class_name}")
        kept += 1
    if kept < args.count:
        raise SystemExit(f"only {kept} of {args.count} candidates passed")


if __name__ == "__main__":
    main()
