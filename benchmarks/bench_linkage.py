"""Benchmark: paper 002's trailing-arm gear, pymunk at the default step vs the scipy reference.

Prints the CPU and wall time per simulated second of the pymunk model (median of
``--repeat`` runs of the 0.6 s adjustment drop), the scipy reference's, and their
ratio. Target (issue 10): pymunk <= 0.04 s per simulated second.

With ``--old REV`` (a git revision, e.g. ``main``) it also loads that revision's
``lgmodels/sim/trailing_arm.py`` into this process (on this tree's helpers), runs
the same gear on it interleaved with this code (this, old, this, old ...), and
prints the ratio of the medians and the largest relative difference between the
two codes' time histories. Run: ``make bench`` (or
``python benchmarks/bench_linkage.py [--old REV] [--repeat N]``).
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib.util
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

from lgmodels.papers import p002_transport as p002

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from _timing import interleaved  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
MODULE = "lgmodels/sim/trailing_arm.py"
SERIES = ("y", "vy", "phi", "omega", "wheel_force", "strut_force", "stroke")


def median_time(fn, repeat=5, clock=time.perf_counter):
    """Median of ``repeat`` calls of ``fn`` [s] on ``clock`` (wall by default)."""
    times = []
    for _ in range(repeat):
        t0 = clock()
        fn()
        times.append(clock() - t0)
    return statistics.median(times)


def old_module(rev: str):
    """``lgmodels.sim.trailing_arm`` as it was at the git revision ``rev``, as a separate module."""
    source = subprocess.run(["git", "show", f"{rev}:{MODULE}"], cwd=ROOT, check=True,
                            capture_output=True, text=True).stdout
    path = pathlib.Path(tempfile.mkdtemp()) / "trailing_arm_old.py"
    path.write_text(source)
    spec = importlib.util.spec_from_file_location("trailing_arm_old", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module                 # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def largest_difference(a, b) -> float:
    """Largest difference between two results' time histories, relative to each series' peak [-]."""
    return max(float(np.max(np.abs(getattr(a, f) - getattr(b, f))) / np.max(np.abs(getattr(a, f))))
               for f in SERIES)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old", metavar="REV", help="git revision of the previous code to compare")
    ap.add_argument("--repeat", type=int, default=5, help="runs of each code (median)")
    args = ap.parse_args()
    gear = p002.gear(430000.0, 2.22e5, 2278.0, 2.13)
    steps = round(gear.duration / gear.dt)
    fns = {"this": gear.run_pymunk}
    if args.old:
        old = old_module(args.old)
        old_gear = old.TrailingArmGear(**{f.name: getattr(gear, f.name)
                                          for f in dataclasses.fields(gear)})
        fns["old"] = old_gear.run_pymunk
        print(f"this code vs {args.old}: time histories within "
              f"{largest_difference(old_gear.run_pymunk(), gear.run_pymunk()):.1e} relative")
    # on a shared machine the CPU time is the steadier figure
    cpu = {name: t / gear.duration
           for name, t in interleaved(fns, args.repeat, clock=time.process_time).items()}
    t_pm = median_time(gear.run_pymunk, args.repeat) / gear.duration
    t_ref = median_time(gear.run_reference, args.repeat) / gear.duration
    print(f"trailing-arm drop, dt = {gear.dt:.0e} s: pymunk {cpu['this']:.4f} s CPU "
          f"({cpu['this'] * gear.duration / steps * 1e6:.1f} us per step), {t_pm:.4f} s wall "
          f"per simulated second; scipy reference {t_ref:.4f} s wall per simulated second, "
          f"ratio pymunk/scipy {t_pm / t_ref:.2f}")
    if "old" in cpu:
        print(f"{args.old}: {cpu['old']:.4f} s CPU per simulated second; "
              f"ratio old/this {cpu['old'] / cpu['this']:.2f}x (medians of {args.repeat} "
              "interleaved runs)")


if __name__ == "__main__":
    main()
