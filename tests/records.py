"""Episode records with the wall-clock timings taken out, for the "same seed, same record"
checks (docs/design.md: records agree "timings aside")."""

import json


def untimed_steps(steps: list[dict]) -> list[dict]:
    """Copies of the steps without ``decision_s`` and the decision's stage ``timings``."""
    steps = json.loads(json.dumps(steps))
    for step in steps:
        del step["decision_s"], step["decision"]["timings"]
    return steps


def untimed(record: dict) -> dict:
    """A copy of an episode record without its timings (steps as above, ``final.wall_s``)."""
    record = json.loads(json.dumps(record))
    record["steps"] = untimed_steps(record["steps"])
    del record["final"]["wall_s"]
    return record
