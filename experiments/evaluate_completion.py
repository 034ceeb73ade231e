"""Held-out map-completion figures (issue targets): naive vs v_o vs plain after N views.

    python experiments/evaluate_completion.py --data data/maps_test --views 5 \
        --out experiments/completion_eval.json

(generate the held-out set first: ``msdm generate maps --scenes 40 --seed 500000
--out data/maps_test``; training used seeds 0-399).
"""

import argparse
import json
from pathlib import Path

from msdm_drake.eval.completion_eval import evaluate_completion


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", required=True)
    parser.add_argument("--views", type=int, default=5)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--completion", default="models/completion.pt")
    parser.add_argument("--plain", default="models/completion_plain.pt")
    parser.add_argument("--out")
    args = parser.parse_args()
    models = {"naive": None}
    for name, path in (("v_o", args.completion), ("plain", args.plain)):
        if Path(path).exists():
            models[name] = path
    result = evaluate_completion(args.data, models, views=args.views, repeats=args.repeats)
    text = json.dumps(result, indent=2)
    print(text)
    if args.out:
        Path(args.out).write_text(text + "\n")


if __name__ == "__main__":
    main()
