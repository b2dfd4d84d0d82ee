"""Benchmark: paper 000's rigid-fuselage crash to fuselage contact, and one record evaluation.

Median wall times in one process: the calibrated test run (~0.0975 s
simulated, dt 1e-4 s, RK4), the same case on the previous integrator (the
numpy right-hand side of ``lgmodels/sim/rigid_crash.py`` at ``PREVIOUS``, read
from git) as a ratio, and :func:`lgmodels.papers.p000_acap.build_record` (the nose
calibration run, the test run that also fits the keel, and the design drop). Run:
``make bench`` (or ``PYTHONPATH=. python benchmarks/bench_crash.py``).
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
import types
from pathlib import Path

from lgmodels.papers import p000_acap as p000

__all__ = ["main", "previous_integrator"]

PREVIOUS = "2c94d3e"          # the last commit with lgmodels/sim/rigid_crash.py
ROOT = Path(__file__).resolve().parents[1]


def timed(fn, repeat: int) -> list[float]:
    """Wall times [s] of ``repeat`` calls of ``fn``."""
    out = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return out


def previous_integrator():
    """The previous rigid-crash module from git, or None when git or the commit is missing."""
    try:
        src = subprocess.run(["git", "show", f"{PREVIOUS}:lgmodels/sim/rigid_crash.py"], cwd=ROOT,
                             capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    mod = types.ModuleType("rigid_crash_previous")
    sys.modules[mod.__name__] = mod           # dataclasses look their module up there
    exec(compile(src, "rigid_crash_previous", "exec"), mod.__dict__)
    return mod


def as_previous(mod, crash):
    """The same case built from the previous module's classes."""
    gears = []
    for g in crash.gears:
        law = g.law
        if hasattr(law, "crush_stroke"):
            old = mod.TwoStageCrashGear(law.stiffness, law.damping, law.oleo_stroke, law.pin_force,
                                        law.crush_force, law.crush_stroke, law.bottom_stiffness)
        else:
            old = mod.ConstantCrush(law.force, law.stroke, law.bottom_stiffness)
        gears.append(mod.GearSpring(g.name, g.attach, g.axis, g.length, old))
    return mod.RigidCrash(crash.mass, crash.inertia, tuple(gears), crash.lower_surface,
                          crash.points, crash.attitude, crash.velocity, crash.omega, crash.height,
                          crash.duration, crash.dt, crash.gravity)


def main() -> None:
    q = p000.quoted()
    crash = p000.crash(p000.calibrate_geometry(q), q)
    res = crash.run()
    now = timed(crash.run, 7)
    print(f"ACAP crash to fuselage contact ({res.fuselage_contact:.4f} s simulated, dt "
          f"{crash.dt:.0e} s, RK4): median {statistics.median(now) * 1e3:.1f} ms wall")
    mod = previous_integrator()
    if mod is not None:
        old_case = as_previous(mod, crash)
        old = timed(old_case.run, 7)
        print(f"  previous integrator ({PREVIOUS}): median {statistics.median(old) * 1e3:.1f} ms; "
              f"ratio previous/now {statistics.median(old) / statistics.median(now):.1f}")
    rec = timed(lambda: p000.build_record(p000.Assumptions(), q=q), 5)
    print(f"build_record (nose calibration, the test run that fits the keel, design drop): median "
          f"{statistics.median(rec) * 1e3:.0f} ms wall")


if __name__ == "__main__":
    main()
