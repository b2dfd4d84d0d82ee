import dataclasses
import math

import numpy as np
import pytest

from lgmodels.components import LinearStrut, Tyre
from lgmodels.sim.result import SimulationResult
from lgmodels.components.trailing_arm import TrailingArmGeometry
from lgmodels.sim.trailing_arm import TrailingArmGear

GEO = TrailingArmGeometry(0.55, math.radians(-45), 0.37, (-0.1, 0.6), 0.36)


def gear(**kw):
    base = dict(geometry=GEO, strut=LinearStrut(4.3e5, 2.2e5, stroke_max=0.15, preload=1.4e4,
                                                stop_stiffness=1e7, stop_damping=1e5),
                tyre=Tyre.linear(9e5), mass=2338.0, lever_mass=30.0, wheel_mass=60.0,
                sink_speed=2.13, duration=0.4)
    return TrailingArmGear(**{**base, **kw})


def test_geometry_derivative_and_motion_ratio():
    phi = GEO.lever_angle
    h = 1e-7
    num = (GEO.strut_length(phi + h) - GEO.strut_length(phi - h)) / (2 * h)
    assert GEO.dl_dphi(phi) == pytest.approx(num, rel=1e-6)
    # ds/dy by finite differences of stroke over axle height
    dy = GEO.lever_length * (math.sin(phi + h) - math.sin(phi - h))
    ds = -(GEO.strut_length(phi + h) - GEO.strut_length(phi - h))
    assert GEO.motion_ratio() == pytest.approx(ds / dy, rel=1e-6)


def test_pymunk_matches_the_scipy_reference_at_the_default_step():
    g = gear()
    pm, ref = g.run_pymunk(), g.run_reference()
    assert pm.peak_wheel_force == pytest.approx(ref.peak_wheel_force, rel=5e-3)
    assert pm.max_stroke == pytest.approx(ref.max_stroke, rel=5e-3)
    assert pm.audit.rel_error < 5e-3
    assert ref.audit.rel_error < 1e-5
    # the whole time history, not only the peak
    assert np.max(np.abs(pm.wheel_force - ref.wheel_force)) < 0.01 * ref.peak_wheel_force


def test_forty_parallel_elements_equal_one():
    one = gear().run_pymunk()
    forty = gear(elements=40).run_pymunk()
    np.testing.assert_allclose(forty.wheel_force, one.wheel_force, rtol=1e-9, atol=1e-6)


def test_results_table_events_and_plot():
    r = gear().run_reference()
    df = r.to_dataframe()
    assert {"time_s", "wheel_force_N", "stroke_m", "mass_acceleration_m_s2"} <= set(df.columns)
    assert [e.name for e in r.events][0] == "touchdown"
    assert len(r.plot().axes) == 4
    assert isinstance(r, SimulationResult)
    p = r.peaks
    # refined between samples: at least the grid maximum, and within a step of it
    assert p["wheel_force"].value >= r.peak_wheel_force
    assert p["wheel_force"].value == pytest.approx(r.peak_wheel_force, rel=1e-4)
    assert abs(p["stroke"].time - r.time[np.argmax(r.stroke)]) <= r.gear.dt
    assert p["stroke"].unit == "m"


def test_bad_inputs_are_named():
    with pytest.raises(ValueError, match=r"dt = 0.01 \[s\] is too large"):
        gear(dt=1e-2).run_pymunk()
    with pytest.raises(ValueError, match="coincide"):
        TrailingArmGeometry(0.55, -0.5, 0.3, (0.3 * math.cos(-0.5), 0.3 * math.sin(-0.5)), 0.36)
    with pytest.raises(ValueError, match="not reached before the lever"):
        gear(strut=LinearStrut(4.3e5, 2.2e5, stroke_max=0.5))
    with pytest.raises(ValueError, match=r"lever_length = 0.0 \[m\]"):
        dataclasses.replace(GEO, lever_length=0.0)
    with pytest.raises(ValueError, match="elements"):
        gear(elements=0)


def test_an_oleo_strut_in_the_linkage_matches_the_reference():
    from lgmodels.components import GasSpring, OleoStrut, Orifice

    gas = GasSpring(p0=50e5, v0=0.004, area=2.8e-3, n=1.3)
    strut = OleoStrut.simple(gas, Orifice(3e-5), stroke_max=0.15, stop_stiffness=1e7,
                             stop_damping=1e5)
    g = gear(strut=strut)
    pm, ref = g.run_pymunk(), g.run_reference()
    assert pm.peak_wheel_force == pytest.approx(ref.peak_wheel_force, rel=5e-3)
    assert pm.max_stroke == pytest.approx(ref.max_stroke, rel=5e-3)
    assert pm.audit.rel_error < 5e-3
