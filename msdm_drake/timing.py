"""Timing a function for the benchmarks: the median wall time of repeated calls."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable


def median_time(fn: Callable[[], object], repeats: int, sync: Callable[[], None] = lambda: None
                ) -> float:
    """Median wall seconds of ``repeats`` calls of ``fn`` after one untimed warm-up call;
    ``sync`` (e.g. ``torch.cuda.synchronize``) runs after each call, inside its time."""
    fn()
    sync()
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        fn()
        sync()
        times.append(time.perf_counter() - started)
    return statistics.median(times)
