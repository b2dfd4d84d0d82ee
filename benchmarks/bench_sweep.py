"""Benchmark: UAV landings (paper 003), one run and the 1,000-run sweep.

One landing with its nose responses (median), then a seeded Latin hypercube
of 1,000 designs over bounds (19) in one process (total, slowest run), then
the same design through the Dask sweep tool with 1 and 2 workers. With
``--old PATH`` the single-process part runs for the previous code too, in
turn, and the ratios are printed. Run: ``make bench``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time


def measure(runs: int = 1000) -> dict:
    """Median single landing [s], the 1,000-run sweep total [s] and its slowest run [s]."""
    from lgmodels.papers import p003_uav as p003
    from lgmodels.papers.quoted import QuotedValues
    from lgmodels.sweep import latin_hypercube

    p003.nose_response(20e3, 600.0, 10.0)
    one = []
    for _ in range(20):
        t0 = time.perf_counter()
        p003.nose_response(20e3, 600.0, 10.0)
        one.append(time.perf_counter() - t0)
    design = latin_hypercube(p003.eq19_bounds(QuotedValues.load("003")), runs, seed=2026)
    each = []
    for row in design[list(p003.VARIABLES)].itertuples(index=False):
        t0 = time.perf_counter()
        try:
            p003.nose_response(*row)
        except RuntimeError:
            pass
        each.append(time.perf_counter() - t0)
    return {"one": statistics.median(one), "sweep": sum(each), "slowest": max(each)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old", help="checkout of the previous lgmodels to compare with")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--rounds", type=int, default=1)
    ap.add_argument("--no-dask", action="store_true")
    args = ap.parse_args()
    if args.child:
        print(json.dumps(measure()))
        return
    trees = {"this": os.getcwd()} | ({"old": args.old} if args.old else {})
    res = {name: [] for name in trees}
    for _ in range(args.rounds):
        for name, tree in trees.items():
            env = {**os.environ, "PYTHONPATH": tree}
            out = subprocess.run([sys.executable, __file__, "--child"], env=env, check=True,
                                 capture_output=True, text=True, cwd=tree).stdout
            res[name].append(json.loads(out.strip().splitlines()[-1]))
    med = {name: {k: statistics.median(r[k] for r in rs) for k in rs[0]}
           for name, rs in res.items()}
    for name, m in med.items():
        print(f"{name:5s} one landing: {m['one'] * 1e3:.2f} ms; 1,000 landings, one process: "
              f"{m['sweep']:.2f} s, slowest run {m['slowest'] * 1e3:.1f} ms")
    if "old" in med:
        print(f"ratio old/this: one landing {med['old']['one'] / med['this']['one']:.2f}x, "
              f"1,000 landings {med['old']['sweep'] / med['this']['sweep']:.2f}x, slowest run "
              f"{med['old']['slowest'] / med['this']['slowest']:.2f}x")
    if not args.no_dask:
        dask_sweep()


def dask_sweep() -> None:
    from lgmodels.papers import p003_uav as p003
    from lgmodels.papers.quoted import QuotedValues
    from lgmodels.sweep import latin_hypercube, run_sweep

    design = latin_hypercube(p003.eq19_bounds(QuotedValues.load("003")), 1000, seed=2026)
    times = {}
    for workers in (1, 2):
        res = run_sweep(p003.nose_response, design, n_workers=workers, progress=False)
        times[workers] = res.wall_time
        print(f"{len(design)} landings through the Dask sweep, {workers} worker(s): "
              f"{res.wall_time:.1f} s ({len(design) / res.wall_time:.0f} runs/s), "
              f"failed {len(res.failed)}")
    print(f"speed-up 1 -> 2 workers: {times[1] / times[2]:.2f}x")


if __name__ == "__main__":
    main()
