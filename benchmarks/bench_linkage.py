"""Benchmark: paper 002's trailing-arm gear, pymunk at the default step vs the scipy reference.

Prints the wall time per simulated second of each and their ratio (median of
``repeat`` runs of the 0.6 s adjustment drop). Target (issue 10): pymunk
<= 0.04 s per simulated second. Run: ``make bench``.
"""

from __future__ import annotations

import statistics
import sys
import time

from lgmodels.papers import p002_transport as p002


def median_time(fn, repeat=5, clock=time.perf_counter):
    """Median of ``repeat`` calls of ``fn`` [s] on ``clock`` (wall by default)."""
    times = []
    for _ in range(repeat):
        t0 = clock()
        fn()
        times.append(clock() - t0)
    return statistics.median(times)


def main(repeat: int = 5) -> None:
    gear = p002.gear(430000.0, 2.22e5, 2278.0, 2.13)
    # on a shared machine the CPU time is the steadier figure
    t_pm = median_time(gear.run_pymunk, repeat) / gear.duration
    c_pm = median_time(gear.run_pymunk, repeat, time.process_time) / gear.duration
    t_ref = median_time(gear.run_reference, repeat) / gear.duration
    steps = round(gear.duration / gear.dt)
    print(f"trailing-arm drop, dt = {gear.dt:.0e} s: pymunk {t_pm:.4f} s wall, {c_pm:.4f} s CPU "
          f"per simulated second ({c_pm * gear.duration / steps * 1e6:.1f} us CPU per step), "
          f"scipy reference {t_ref:.4f} s wall per simulated second, ratio {t_pm / t_ref:.2f}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
