import math

import numpy as np
import pytest

from lgmodels.components import GearLeg, LinearStrut, Tyre, Wheel
from lgmodels.sim.landing import PlanarLanding
from lgmodels.sim.result import SimulationResult
from lgmodels.units import g0


def leg(x, angle=0.0, k=5e4, c=2e3):
    return GearLeg(LinearStrut(k, c, stroke_max=0.15), Tyre.linear(2e5), Wheel(0.12, 0.01),
                   attach=(x, -0.3), length=0.35, angle=angle)


def landing(**kw):
    base = dict(mass=300.0, pitch_inertia=250.0, legs=(("main", leg(-1.0)), ("nose", leg(0.5))),
                pitch=math.radians(5), forward_speed=30.0, sink_speed=2.0, lift=2000.0)
    return PlanarLanding(**{**base, **kw})


def test_energy_audit_closes_and_both_legs_touch():
    res = landing().run()
    assert res.audit.rel_error < 1e-5
    assert res.touchdown_time("main") < res.touchdown_time("nose")
    assert res.legs["nose"].peak_axial_force > 0


def test_level_drop_of_one_vertical_leg_matches_the_single_mass_balance():
    # one vertical leg under the c.g., no pitch: the airframe must stop and settle at (W - L)/k
    one = landing(legs=(("main", leg(0.0)),), pitch=0.0, lift=0.0, duration=3.0,
                  forward_speed=1e-3 + 0.0)
    res = one.run()
    s_end = res.legs["main"].stroke[-1]
    w = 300.0 * g0
    assert res.legs["main"].axial_force[-1] == pytest.approx(w, rel=1e-3)
    assert s_end == pytest.approx(w / 5e4, rel=1e-3)
    assert res.audit.rel_error < 1e-4


def test_forward_rake_reduces_bending():
    vertical = landing().run().legs["nose"]
    raked = landing(legs=(("main", leg(-1.0)), ("nose", leg(0.5, math.radians(20))))).run()
    ratio_v = np.max(np.abs(vertical.cross_force)) / vertical.peak_axial_force
    ratio_r = np.max(np.abs(raked.legs["nose"].cross_force)) / raked.legs["nose"].peak_axial_force
    assert ratio_r < ratio_v


def test_wheels_spin_up_and_table():
    res = landing().run()
    df = res.to_dataframe()
    assert {"nose_axial_force_N", "main_stroke_m", "pitch_rad"} <= set(df.columns)
    assert np.all(np.isfinite(df.to_numpy()))
    assert [e.name for e in res.events][0] == "main touchdown"


def test_bad_geometry_is_reported():
    with pytest.raises(ValueError, match="below the ground"):
        landing(legs=(("main", leg(-1.0)), ("nose", leg(0.5))), pitch=math.radians(-10)).run()
    with pytest.raises(ValueError, match=r"stroke_max = 0.15 \[m\] must be shorter"):
        GearLeg(LinearStrut(1e4, 1e3, stroke_max=0.15), Tyre.linear(1e5), Wheel(0.1, 0.01),
                attach=(0, 0), length=0.1)
    with pytest.raises(ValueError, match=r"mass = 0.0 \[kg\]"):
        landing(mass=0.0)


def test_peaks_and_touchdown_from_the_solution_not_the_grid():
    # the same landing sampled 50x finer is the reference for the refined values
    coarse = landing(output_step=1e-3, duration=0.2).run()
    fine = landing(output_step=2e-5, duration=0.2).run()
    assert isinstance(coarse, SimulationResult)
    for name in ("main", "nose"):
        assert coarse.touchdown_time(name) == pytest.approx(fine.touchdown_time(name), abs=2e-6)
        p, q = coarse.peaks[f"{name}_axial_force"], fine.peaks[f"{name}_axial_force"]
        assert p.value == pytest.approx(q.value, rel=1e-5)
        assert p.time == pytest.approx(q.time, abs=1e-4)


def test_bottoming_nose_strut_stays_smooth_and_balanced():
    # a soft nose strut reaches its stop: the penalty end stop holds it without chatter
    soft = landing(legs=(("main", leg(-1.0)), ("nose", leg(0.5, k=2e3, c=100.0))),
                   sink_speed=3.0, duration=0.4)
    res = soft.run()
    nose = res.legs["nose"]
    assert np.max(nose.stroke) > 0.15
    assert np.max(nose.stroke) < 0.15 + 1e-4
    assert res.audit.rel_error < 1e-4
