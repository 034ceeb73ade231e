"""Regenerates the handcrafted scene set: ``python experiments/scenes/make_handcrafted.py``.

Draws candidates from the templates of :mod:`msdm_drake.scene.handcrafted` (seeds 0, 1, ...)
and keeps the first 26 in which the hidden object shows zero pixels in every candidate view,
cycling through the templates so that each is represented. Writes
``experiments/scenes/handcrafted/hc_<nn>_<template>.yaml``.

A tuning set that the evaluation never sees (other seeds, another folder)::

    python experiments/scenes/make_handcrafted.py --first-seed 100000 --count 20 \
        --out data/handcrafted_tuning
"""

import argparse
from pathlib import Path

from msdm_drake.eval.scene_check import visible_pixels
from msdm_drake.scene.handcrafted import TEMPLATES, handcrafted_candidate
from msdm_drake.scene.scene_file import Scene, save_scene
from msdm_drake.scene.station import ShelfStation, StationConfig

OUT = Path(__file__).with_name("handcrafted")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=26)
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument("--max-seed", type=int, default=2000,
                        help="seeds tried: first-seed, ..., first-seed + max-seed - 1")
    parser.add_argument("--out", type=Path, default=OUT)
    args = parser.parse_args()
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    for old in out.glob("hc_*.yaml"):
        old.unlink()
    station = ShelfStation(config=StationConfig(label_mode="object"))
    kept = 0
    for seed in range(args.first_seed, args.first_seed + args.max_seed):
        if kept == args.count:
            break
        template = TEMPLATES[kept % len(TEMPLATES)]
        candidate = handcrafted_candidate(seed, template)
        if candidate is None:
            continue
        scene, hidden = candidate
        if visible_pixels(scene, station)[hidden] > 0:
            continue
        name = f"hc_{kept:02d}_{template}"
        save_scene(Scene(scene.objects, name), out / f"{name}.yaml")
        print(f"{name}: seed {seed}, {len(scene.objects)} objects, hidden "
              f"{scene.objects[hidden].class_name}")
        kept += 1
    if kept < args.count:
        raise SystemExit(f"only {kept} of {args.count} candidates passed")


if __name__ == "__main__":
    main()
