"""Benchmark: UAV landings (paper 003), one run and the 1,000-run sweep.

One landing with its nose responses (median), then a seeded Latin hypercube
of 1,000 designs over bounds (19) in one process (total, slowest run), for
this code and the previous one (``lgmodels`` at ``benchmarks/_previous.PREVIOUS``
from git, imported beside it) in the same process, with the ratios and the
largest relative difference of the nose responses; then (``--dask``) the same
design through the Dask sweep tool with 1 and 2 workers. Run: ``make bench``.
"""

from __future__ import annotations

import argparse
import importlib
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _previous import PREVIOUS, previous_package  # noqa: E402


def measure(package: str, runs: int = 1000) -> dict:
    """Median single landing [s], the sweep total [s], its slowest run [s] and its responses."""
    p003 = importlib.import_module(f"{package}.papers.p003_uav")
    quoted = importlib.import_module(f"{package}.papers.quoted")
    sweep = importlib.import_module(f"{package}.sweep")
    p003.nose_response(20e3, 600.0, 10.0)
    one = []
    for _ in range(20):
        t0 = time.perf_counter()
        p003.nose_response(20e3, 600.0, 10.0)
        one.append(time.perf_counter() - t0)
    design = sweep.latin_hypercube(p003.eq19_bounds(quoted.QuotedValues.load("003")), runs,
                                   seed=2026)
    each, responses = [], []
    for row in design[list(p003.VARIABLES)].itertuples(index=False):
        t0 = time.perf_counter()
        try:
            responses.append(p003.nose_response(*row)["peak_axial_load_N"])
        except RuntimeError:
            responses.append(float("nan"))
        each.append(time.perf_counter() - t0)
    return {"one": statistics.median(one), "sweep": sum(each), "slowest": max(each),
            "responses": responses}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--dask", action="store_true", help="also run the Dask sweeps")
    args = ap.parse_args()
    packages = {"this": "lgmodels"}
    if previous_package() is not None:
        packages["previous"] = "lgmodels_previous"
    med = {name: measure(pkg, args.runs) for name, pkg in packages.items()}
    for name, m in med.items():
        print(f"{name:8s} one landing: {m['one'] * 1e3:.2f} ms; {args.runs} landings, one "
              f"process: {m['sweep']:.2f} s, slowest run {m['slowest'] * 1e3:.1f} ms")
    if "previous" in med:
        a, b = med["this"], med["previous"]
        diff = max(abs(x / y - 1.0) for x, y in zip(a["responses"], b["responses"])
                   if x == x and y == y)
        print(f"ratio previous ({PREVIOUS})/this: one landing {b['one'] / a['one']:.1f}x, "
              f"{args.runs} landings {b['sweep'] / a['sweep']:.1f}x, slowest run "
              f"{b['slowest'] / a['slowest']:.1f}x; largest relative difference of the peak "
              f"nose axial loads {diff:.1e}")
    if args.dask:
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
