"""Held-out map-completion figures (issue targets): naive vs v_o vs plain after N views.

    python experiments/evaluate_completion.py --data data/maps_test --views 5 \
        --out experiments/model_evals/completion_eval.json

With ``--curve``: the map completion (share of confident voxels) view by view for the
confidence thresholds 0.8 / 0.9 / 0.95, and the share of the objects' voxels called
confidently free, the figures behind ``belief.CONFIDENT_BELIEF``:

    python experiments/evaluate_completion.py --curve --data data/maps_test --views 10 \
        --scenes 10 --out experiments/model_evals/completion_curve.json

(generate the held-out set first: ``msdm generate maps --scenes 40 --seed 500000
--out data/maps_test``; training used seeds 0-399). A second, larger held-out set:
``msdm generate maps --scenes 160 --seed 700000 --out data/maps_test2``, then ``--data
data/maps_test2 --out experiments/model_evals/completion_eval_test2.json``. The curve on
scenes of the handcrafted templates: ``msdm generate maps --scenes 60 --seed 3500000 --kinds handcrafted
--out data/maps_test_hc``, then ``--curve --data data/maps_test_hc --views 10 --out
experiments/model_evals/completion_curve_hc.json``. The candidate v_o trained on pushed scenes too
(``models/completion_pushed.pt``) against the shipped v_o on the same 160 scenes, in the
second slot (its figures under ``plain``): ``--data data/maps_test2 --plain
models/completion_pushed.pt --out experiments/model_evals/completion_eval_test2_v_o_pushed.json``.
"""

import argparse
import json

from msdm_drake.eval.completion_eval import completion_curve, evaluate_completion
from msdm_drake.errors import MsdmError
from msdm_drake.eval.results import write_json_atomic


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", required=True)
    parser.add_argument("--views", type=int, default=5)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--curve", action="store_true", help="completion view by view")
    parser.add_argument("--scenes", type=int, help="with --curve: the first N scenes")
    parser.add_argument("--completion", default="models/completion.pt")
    parser.add_argument("--plain", default="models/completion_plain.pt",
                        help="the second model; '' for none")
    parser.add_argument("--out")
    args = parser.parse_args()
    models = {"naive": None}
    for name, path in (("v_o", args.completion), ("plain", args.plain)):
        if path:
            models[name] = path
    try:
        if args.curve:
            result = completion_curve(args.data, models, views=args.views, scenes=args.scenes)
        else:
            result = evaluate_completion(args.data, models, views=args.views,
                                         repeats=args.repeats)
    except MsdmError as e:
        parser.exit(2, f"evaluate_completion: error: {e}\n")
    print(json.dumps(result, indent=2))
    if args.out:
        write_json_atomic(args.out, result)


if __name__ == "__main__":
    main()
