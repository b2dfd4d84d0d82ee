"""Benchmark: paper 001's skid-gear drop, 0.5 s simulated in pymunk (the paper: 235 CPU s).

Prints the median wall time of ``repeat`` runs, the time per step and the
energy audit. Target (issue 10): <= 1 s. Run: ``make bench``.
"""

from __future__ import annotations

import statistics
import sys
import time

from lgmodels.papers import p001_skid as p001


def main(repeat: int = 3) -> None:
    gear = p001.gear(duration=0.5)
    times, cpu = [], []
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        res = gear.run()
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    wall, cpu = statistics.median(times), statistics.median(cpu)
    steps = round(gear.duration / gear.dt)
    # on a shared machine the CPU time is the steadier figure
    print(f"skid drop, 0.5 s simulated at dt {gear.dt:.0e} s: {wall:.3f} s wall, {cpu:.3f} s CPU, "
          f"median of {repeat} ({cpu / steps * 1e6:.1f} us CPU per step; energy audit "
          f"{res.audit.rel_error:.1e}; max c.g. travel {res.max_cg_displacement:.6f} m)")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
