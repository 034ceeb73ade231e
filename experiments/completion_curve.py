"""Map completion (share of confident voxels) view by view, naive vs v_o vs plain, for the
confidence thresholds 0.8 / 0.9 / 0.95: the figures behind ``belief.CONFIDENT_P``.

    python experiments/completion_curve.py --data data/maps_test --scenes 10 \
        --out experiments/completion_curve.json
"""

import argparse
import json
from pathlib import Path

from msdm_drake.eval.completion_eval import completion_curve


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", required=True)
    parser.add_argument("--views", type=int, default=10)
    parser.add_argument("--scenes", type=int)
    parser.add_argument("--completion", default="models/completion.pt")
    parser.add_argument("--plain", default="models/completion_plain.pt")
    parser.add_argument("--out")
    args = parser.parse_args()
    models = {"naive": None, "v_o": args.completion, "plain": args.plain}
    text = json.dumps(completion_curve(args.data, models, views=args.views, scenes=args.scenes),
                      indent=1)
    print(text)
    if args.out:
        Path(args.out).write_text(text + "\n")


if __name__ == "__main__":
    main()
