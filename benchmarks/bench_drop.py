"""Benchmark: one two-stage drop test, and 1,000 drops at different sink speeds.

Paper 004's main gear (Table 3 gas spring, orifice 944 mm^2, equivalent mass of
the MLW 3.05 m/s drop), 0.8 s simulated at rtol 1e-6, the touchdown report
included (its peaks are re-resolved from the solution). Prints medians; with
``--old PATH`` (a checkout of the previous code) it times that code in a
subprocess in turn with this one and prints the ratio. Run: ``make bench``
(or ``python benchmarks/bench_drop.py [--old PATH]``).
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np
import pandas as pd

ORIFICE = 9.44e-4      # the notebook's calibrated main orifice area [m^2]
MASS_E = 22296.0       # equivalent drop mass of the MLW 3.05 m/s drop [kg]


def timed(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return times


def measure(sweep: bool = True) -> dict:
    """Median of one drop with its report [s] and the 1,000-drop sweep [s], in this process."""
    from lgmodels.papers import p004_parsifal as p004
    from lgmodels.sim import DropTest

    gear = p004.Gear.build()
    test = DropTest(gear.strut(ORIFICE), gear.tyre, MASS_E - gear.mass_unsprung,
                    gear.mass_unsprung, 3.05, duration=0.8, rtol=1e-6)
    test.run().report()  # warm-up
    out = {"one": statistics.median(timed(lambda: test.run().report(), 30))}
    if sweep:
        speeds = np.linspace(1.0, 3.7, 1000)
        (out["sweep"],) = timed(lambda: test.sweep_sink_speed(speeds), 1)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old", help="checkout of the previous lgmodels to compare with")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--no-dask", action="store_true", help="skip the Dask sweep")
    args = ap.parse_args()
    if args.child:
        print(json.dumps(measure()))
        return
    trees = {"this": os.getcwd()} | ({"old": args.old} if args.old else {})
    runs = {name: [] for name in trees}
    for _ in range(args.rounds):          # interleaved: this, old, this, old ...
        for name, tree in trees.items():
            env = {**os.environ, "PYTHONPATH": tree}
            out = subprocess.run([sys.executable, __file__, "--child"], env=env, check=True,
                                 capture_output=True, text=True, cwd=tree).stdout
            runs[name].append(json.loads(out.strip().splitlines()[-1]))
    med = {name: {k: statistics.median(r[k] for r in rs) for k in rs[0]}
           for name, rs in runs.items()}
    for name, m in med.items():
        print(f"{name:5s} one drop + report (0.8 s, rtol 1e-6, LSODA): {m['one'] * 1e3:.2f} ms; "
              f"1,000 drops (1.0-3.7 m/s), one process: {m['sweep']:.2f} s")
    if "old" in med:
        print(f"ratio old/this: one drop {med['old']['one'] / med['this']['one']:.2f}x, "
              f"1,000 drops {med['old']['sweep'] / med['this']['sweep']:.2f}x")
    if not args.no_dask:
        dask_sweep()


def dask_sweep() -> None:
    from lgmodels.papers import p004_parsifal as p004
    from lgmodels.sim import DropTest
    from lgmodels.sweep import run_sweep

    gear = p004.Gear.build()
    test = DropTest(gear.strut(ORIFICE), gear.tyre, MASS_E - gear.mass_unsprung,
                    gear.mass_unsprung, 3.05, duration=0.8, rtol=1e-6)
    speeds = np.linspace(1.0, 3.7, 1000)
    design = pd.DataFrame({"run": np.arange(len(speeds)), "sink_speed": speeds})
    res = run_sweep(functools.partial(drop_report, test), design, n_workers=2, progress=False,
                    batch_size=100)
    print(f"1,000 drops through the Dask sweep, 2 workers: {res.wall_time:.2f} s "
          f"({1000 / res.wall_time:.0f} drops/s, cluster start included), failed {len(res.failed)}")


def drop_report(test, sink_speed):
    """One drop's touchdown report (the sweep's model function)."""
    return dataclasses.replace(test, sink_speed=float(sink_speed)).run().report().as_dict()


if __name__ == "__main__":
    main()
