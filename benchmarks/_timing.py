"""Interleaved timing shared by the benchmarks: every function in turn, medians.

Running the compared functions in turn (A B A B ...) keeps their ratio meaningful
when a shared machine's speed drifts during the run.
"""

from __future__ import annotations

import statistics
import time

__all__ = ["interleaved"]


def interleaved(fns: dict, repeat: int, clock=time.perf_counter) -> dict:
    """Median time [s] of each function, called in turn ``repeat`` times.

    Parameters
    ----------
    fns : dict  name -> callable without arguments
    repeat : int [-]  calls of each
    clock : callable  ``time.perf_counter`` (wall) or ``time.process_time`` (CPU)
    """
    times = {name: [] for name in fns}
    for _ in range(repeat):
        for name, fn in fns.items():
            t0 = clock()
            fn()
            times[name].append(clock() - t0)
    return {name: statistics.median(ts) for name, ts in times.items()}
