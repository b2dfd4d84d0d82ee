"""Benchmark: the linear two-mass drop against an established compiled engine, in one process.

The case of issue 10: sprung mass 2000 kg, unsprung 100 kg, strut 2e5 N/m and
2e4 N s/m, tyre 1e6 N/m, sink speed 3 m/s, simulated until after both peaks
(0.3 s; the tyre stays loaded and the strut in stroke, so every engine sees the same linear model).

- reference: scipy's DOP853 at rtol 1e-12 on the same component laws, with
  events at the two peaks (ground load at ``ż2 = 0``, stroke at ``ṡ = 0``);
- lgmodels: :class:`lgmodels.sim.DropTest` (compiled DOPRI5, peaks from its
  dense output), at the loosest rtol of :data:`RTOLS` that reaches the
  reference within 1e-6 on both peaks; the previous code (``--previous``, from
  git) in the same process at the same rtol;
- Exudyn (a C++ multibody engine) with its DOPRI5 at tolerance 1e-10 (the
  issue's case) and 1e-6, the same two masses, two coordinate spring-dampers and
  gravity loads. Exudyn is *not* a dependency of lgmodels: without it the script
  says so and compares with scipy's DOP853 instead.

Each timed call of lgmodels is ``run()`` of a test built once, its peaks and
end state; of Exudyn, ``SolveDynamic`` of a system assembled once (its solver
set-up included: Exudyn has no call without it) and the end state.

Prints medians of interleaved runs and their ratio. Run:
``python benchmarks/bench_peers.py``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from lgmodels.components import LinearStrut, Tyre
from lgmodels.sim import DropTest
from lgmodels.units import g0

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _previous import previous_package  # noqa: E402
from _timing import interleaved  # noqa: E402

#: main before the compiled report (compiled DOPRI5, the report from 4,001 samples in Python)
MAIN = "c138981"

M, MU, K, C, KT, V = 2000.0, 100.0, 2e5, 2e4, 1e6, 3.0
T_END = 0.3           # [s] after both peaks (0.08 s, 0.19 s); the tyre never unloads
STRUT = LinearStrut(K, C, stroke_max=1.0)
TYRE = Tyre.linear(KT)


def reference():
    """Peak ground load [N] and stroke [m] (event-located) and the end state."""
    def rhs(t, y):
        z1, v1, z2, v2 = y
        f_s = float(STRUT.force(z2 - z1, v2 - v1))
        f_t = float(TYRE.force(-z2))
        return [v1, f_s / M - g0, v2, (f_t - f_s) / MU - g0]

    peak_tyre = lambda t, y: y[3]           # noqa: E731  ż2 = 0: tyre deflection at its peak
    peak_stroke = lambda t, y: y[3] - y[1]  # noqa: E731  ṡ = 0
    peak_tyre.direction, peak_stroke.direction = 1.0, -1.0
    sol = solve_ivp(rhs, (0.0, T_END), [0.0, -V, 0.0, -V], method="DOP853", rtol=1e-12,
                    atol=1e-14, events=[peak_tyre, peak_stroke])
    z2_peak = sol.y_events[0][0][2]
    y_s = sol.y_events[1][0]
    return {"ground_load": float(TYRE.force(-z2_peak)), "stroke": y_s[2] - y_s[0],
            "end": sol.y[:, -1]}


def our_test(rtol, package=None):
    """The :class:`DropTest` of this case (``package``: the previous lgmodels), built once
    like Exudyn's system: a timed call runs it."""
    if package is None:
        cls, strut, tyre = DropTest, STRUT, TYRE
    else:
        cls = package.sim.drop.DropTest
        strut = package.components.LinearStrut(K, C, stroke_max=1.0)
        tyre = package.components.Tyre.linear(KT)
    return cls(strut, tyre, M, MU, V, duration=T_END, rtol=rtol, output_step=2e-4)


def ours(test):
    """Peaks and end state of a run of ``test`` (one timed call: run, peaks, end state)."""
    res = test.run()
    peaks = res.peaks
    end = getattr(res, "final_state", None)   # the previous code has no final_state
    end = end[:4] if end is not None else np.array(
        [res.z_sprung[-1], res.v_sprung[-1], res.z_unsprung[-1], res.v_unsprung[-1]])
    return {"ground_load": peaks["ground_load"].value, "stroke": peaks["stroke"].value,
            "end": end}


def exudyn_model(tol: float = 1e-10):
    """Build the Exudyn system once; returns a function that solves it and the end state."""
    import exudyn as exu
    from exudyn.itemInterface import (LoadCoordinate, MarkerNodeCoordinate, NodeGenericODE2,
                                      NodePointGround, ObjectConnectorCoordinateSpringDamper,
                                      ObjectMass1D)

    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    ground = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=mbs.AddNode(NodePointGround()),
                                                coordinate=0))
    markers = []
    for mass in (M, MU):
        node = mbs.AddNode(NodeGenericODE2(referenceCoordinates=[0.0], initialCoordinates=[0.0],
                                           initialCoordinates_t=[-V], numberOfODE2Coordinates=1))
        mbs.AddObject(ObjectMass1D(mass=mass, nodeNumber=node))
        markers.append(mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=node, coordinate=0)))
        mbs.AddLoad(LoadCoordinate(markerNumber=markers[-1], load=-mass * g0))
    sprung, unsprung = markers
    mbs.AddObject(ObjectConnectorCoordinateSpringDamper(markerNumbers=[unsprung, sprung],
                                                        stiffness=K, damping=C))
    mbs.AddObject(ObjectConnectorCoordinateSpringDamper(markerNumbers=[ground, unsprung],
                                                        stiffness=KT))
    mbs.Assemble()
    ss = exu.SimulationSettings()
    ss.timeIntegration.endTime = T_END
    ss.timeIntegration.numberOfSteps = 100
    ss.timeIntegration.automaticStepSize = True
    ss.timeIntegration.absoluteTolerance = tol
    ss.timeIntegration.relativeTolerance = tol
    ss.timeIntegration.verboseMode = 0
    ss.solution.file.write = False
    ss.show.computationTime = False
    ss.show.statistics = False

    def solve():
        mbs.SolveDynamic(ss, solverType=exu.DynamicSolverType.DOPRI5)
        q = mbs.systemData.GetODE2Coordinates()
        qt = mbs.systemData.GetODE2Coordinates_t()
        return np.array([q[0], qt[0], q[1], qt[1]])

    return solve


def dop853(rtol):
    """scipy's DOP853 on the same laws: the stand-in engine when Exudyn is missing."""
    def rhs(t, y):
        z1, v1, z2, v2 = y
        f_s = K * (z2 - z1) + C * (v2 - v1)
        f_t = KT * max(-z2, 0.0)
        return [v1, f_s / M - g0, v2, (f_t - f_s) / MU - g0]

    sol = solve_ivp(rhs, (0.0, T_END), [0.0, -V, 0.0, -V], method="DOP853", rtol=rtol,
                    atol=rtol * 1e-3)
    return sol.y[:, -1]


#: the loosest tolerance that meets the accuracy is used; Exudyn runs at the issue's 1e-10
#: and at a loose tolerance (its end state stays within 1e-11 of the reference at both)
RTOLS = (1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9)
EXUDYN_TOLS = (1e-10, 1e-6)


def within(result, ref) -> bool:
    """Both peaks within 1e-6 relative of the reference."""
    return all(abs(result[k] / ref[k] - 1.0) <= 1e-6 for k in ("ground_load", "stroke"))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--previous", default=MAIN,
                    help=f"git revision of the previous code (default {MAIN}: main "
                         "before the compiled report; f886261: before the compiled integrator)")
    ap.add_argument("--repeat", type=int, default=40)
    args = ap.parse_args()
    ref = reference()
    print(f"reference (DOP853, rtol 1e-12, events): peak ground load {ref['ground_load']:.9g} N, "
          f"peak stroke {ref['stroke']:.9g} m")
    rtol = next(r for r in RTOLS if within(ours(our_test(r)), ref))
    test = our_test(rtol)
    mine = ours(test)
    for key in ("ground_load", "stroke"):
        rel = abs(mine[key] / ref[key] - 1.0)
        print(f"lgmodels rtol {rtol:g}: {key} {mine[key]:.9g}, relative error {rel:.1e}"
              f" ({'within' if rel <= 1e-6 else 'OUTSIDE'} 1e-6)")
    print(f"end-state error [SI]: lgmodels {np.max(np.abs(mine['end'] - ref['end'])):.1e}")
    fns = {"lgmodels": lambda: ours(test)}
    if rtol != 1e-6:   # the default tolerance, with a margin on the accuracy, for comparison
        default = our_test(1e-6)
        errors = ours(default)
        print("lgmodels rtol 1e-6: relative errors " + ", ".join(
            f"{k} {abs(errors[k] / ref[k] - 1.0):.1e}" for k in ("ground_load", "stroke")))
        fns["lgmodels (rtol 1e-6)"] = lambda: ours(default)
    try:
        for tol in EXUDYN_TOLS:
            solve = exudyn_model(tol)
            label = f"Exudyn DOPRI5 (tol {tol:g})"
            print(f"end-state error [SI]: {label} {np.max(np.abs(solve() - ref['end'])):.1e}")
            fns[label] = solve
    except ImportError:
        print("Exudyn is not installed (pip install exudyn): comparing with scipy DOP853 instead")
        fns["scipy DOP853 (rtol 1e-10)"] = lambda: dop853(1e-10)
    previous = previous_package(args.previous)
    old_label = f"previous lgmodels ({args.previous})"
    if previous is not None:
        import importlib

        for sub in ("sim.drop", "components"):
            importlib.import_module(f"{previous.__name__}.{sub}")
        old_test = our_test(rtol, previous)
        old = ours(old_test)
        print("previous code, same rtol: relative errors " + ", ".join(
            f"{k} {abs(old[k] / ref[k] - 1.0):.1e}" for k in ("ground_load", "stroke")))
        fns[old_label] = lambda: ours(old_test)
    med = interleaved(fns, args.repeat)
    print("medians of interleaved calls (Exudyn's include its solver set-up in SolveDynamic; "
          "ours the initial stroke and the peaks; both systems built once):")
    for name, t in med.items():
        print(f"  {name:32s} {t * 1e3:7.3f} ms")
    for name in med:
        if not name.startswith("lgmodels") and name != old_label:
            print(f"lgmodels vs {name}: {med[name] / med['lgmodels']:.1f}x faster")
    if old_label in med:
        print(f"previous / lgmodels: {med[old_label] / med['lgmodels']:.1f}x")


if __name__ == "__main__":
    main()
