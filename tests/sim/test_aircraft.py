import dataclasses
import math

import numpy as np
import pytest

from lgmodels.components import Lift, LinearStrut, SpinUp, Tyre, Wheel
from lgmodels.sim import integrate
from lgmodels.sim.aircraft import (AircraftGear, AircraftLanding, aircraft_rhs, fore_aft_spring,
                                   with_gear)
from lgmodels.sim.drop import DropTest
from lgmodels.sim.result import SimulationResult
from lgmodels.units import g0

# a 20 t aircraft: a main station of two gears 1 m aft of the c.g., a nose gear 9 m ahead
M_U, V0, VS = 150.0, 60.0, 2.5
WHEEL = Wheel(radius=0.4, inertia=6.0, mu_peak=0.8, shape=1.9, stiffness=10.0)
TYRE = Tyre.linear(2e6, count=2)


def main_gear(x=-1.0, frequency=15.0, count=2):
    k, c = fore_aft_spring(M_U, frequency, 0.05)
    strut = LinearStrut(stiffness=4e5, damping=6e4, stroke_max=0.4, preload=2e4)
    return AircraftGear(strut, TYRE, M_U, WHEEL, (x, -1.6), k, c, count=count,
                        free_radius=0.45)


def nose_gear():
    k, c = fore_aft_spring(50.0, 15.0, 0.05)
    strut = LinearStrut(stiffness=1.5e5, damping=2e4, stroke_max=0.35, preload=5e3)
    return AircraftGear(strut, Tyre.linear(1e6, count=2), 50.0, Wheel(0.3, 1.0), (9.0, -1.7),
                        k, c, free_radius=0.35)


def aircraft(**kw):
    base = dict(mass=20000.0, pitch_inertia=20000.0 * 5.0**2,
                gears=(("main", main_gear()), ("nose", nose_gear())), pitch=math.radians(5),
                forward_speed=V0, sink_speed=VS, lift=Lift(1.0), duration=2.0)
    return AircraftLanding(**{**base, **kw})


@pytest.fixture(scope="module")
def landing():
    return aircraft(lift_zero_aoa=math.radians(-12), deceleration=1.5).run()


def test_result_protocol_series_and_events(landing):
    assert isinstance(landing, SimulationResult)
    df = landing.to_dataframe()
    assert {"main_vertical_load_N", "nose_stroke_m", "pitch_rad", "lift_N"} <= set(df.columns)
    assert np.all(np.isfinite(df.to_numpy()))
    names = [e.name for e in landing.events]
    assert names[0] == "main touchdown" and "nose touchdown" in names
    assert landing.gears["main"].touchdown_time < landing.gears["nose"].touchdown_time


def test_energy_audit_closes_against_the_vertical_impact_energy(landing):
    audit = landing.audit
    # referred to the touchdown vertical kinetic energy, not to the forward one (50x larger)
    assert audit.reference == pytest.approx(0.5 * 20000.0 * VS**2)
    assert audit.rel_error < 1e-4
    for name, e in audit.dissipated.items():
        assert np.all(np.diff(e) >= -1e-6 * audit.reference), name


def test_main_gear_aft_of_the_cg_pitches_the_nose_down(landing):
    i = int(np.searchsorted(landing.time, landing.gears["nose"].touchdown_time))
    assert np.all(np.diff(landing.pitch[:i]) < 0.0)
    # the derotation sheds lift: the lift is linear in the angle of attack
    assert landing.lift[i] < 0.8 * landing.lift[0]


def test_locked_pitch_one_station_reproduces_the_drop_test():
    # airframe constrained (pitch locked), one station under the c.g., L = W: the two-mass
    # drop test with the same strut, tyre and masses
    gear = main_gear(x=0.0, count=1)
    one = aircraft(pitch_inertia=math.inf, gears=(("main", gear),), pitch=0.0, duration=0.8)
    res = one.run()
    drop = DropTest(gear.strut, gear.tyre, one.airframe_mass, M_U, VS, lift=Lift(1.0),
                    duration=0.8).run()
    assert res.peak("main", "vertical_load") == pytest.approx(drop.peak_ground_load, rel=1e-4)
    assert res.peak("main", "stroke") == pytest.approx(drop.max_stroke, rel=1e-4)
    assert np.max(np.abs(res.pitch)) == 0.0
    # the one-gear drop is rigid fore and aft: a stiff fore-aft mode (100 Hz) approaches it
    stiff = with_gear(one, "main", **dict(zip(("fore_aft_stiffness", "fore_aft_damping"),
                                              fore_aft_spring(M_U, 100.0, 0.05))))
    spin = dataclasses.replace(drop.test, spin_up=SpinUp(
        radius=WHEEL.radius, inertia=WHEEL.inertia, mu_peak=WHEEL.mu_peak, shape=WHEEL.shape,
        stiffness=WHEEL.stiffness, forward_speed=V0)).run()
    assert stiff.run().peak("main", "drag") == pytest.approx(spin.peaks["drag"].value, rel=5e-3)


def test_spin_up_impulse_matches_the_wheel_closed_form(landing):
    # I ω' = F_x R: the drag impulse up to full spin-up is I V / R^2 (V the axle's speed then)
    h = landing.gears["main"]
    spun = int(np.flatnonzero(h.wheel_speed * WHEEL.radius >= 0.999 * landing.vx)[0])
    impulse = np.trapezoid(h.drag[:spun + 1], h.time[:spun + 1])
    axle_speed = landing.vx[spun]
    assert impulse == pytest.approx(WHEEL.inertia * axle_speed / WHEEL.radius**2, rel=0.01)


def test_fore_aft_compliance_lowers_the_spin_up_drag():
    soft = with_gear(aircraft(), "main", **dict(zip(("fore_aft_stiffness", "fore_aft_damping"),
                                                    fore_aft_spring(M_U, 8.0, 0.05))))
    stiff = with_gear(aircraft(), "main", **dict(zip(("fore_aft_stiffness", "fore_aft_damping"),
                                                     fore_aft_spring(M_U, 60.0, 0.05))))
    assert soft.run().peak("main", "drag") < stiff.run().peak("main", "drag")


def test_fore_aft_spring_is_the_one_dof_mode():
    k, c = fore_aft_spring(100.0, 10.0, 0.1)
    assert math.sqrt(k / 100.0) / (2 * math.pi) == pytest.approx(10.0)
    assert c / (2 * math.sqrt(k * 100.0)) == pytest.approx(0.1)
    with pytest.raises(ValueError, match=r"frequency = 0.0 \[Hz\]"):
        fore_aft_spring(100.0, 0.0, 0.1)


@pytest.mark.skipif(not integrate.AVAILABLE, reason="numba not importable")
def test_compiled_rhs_equals_the_python_rhs_on_random_states():
    from lgmodels.sim import _aircraft_jit as jit

    land = aircraft(lift_zero_aoa=math.radians(-12), deceleration=1.5)
    p, q = land.kernel_params()
    rng = np.random.default_rng(3)
    y0 = land.initial_state()
    for _ in range(20):
        y = y0 + rng.normal(0.0, 0.05, y0.size) * (np.abs(y0) + 0.1)
        dy = np.empty(y.size)
        aircraft_rhs(0.3, y, p, q, dy)
        np.testing.assert_allclose(jit.rhs(0.3, y, p, q), dy, rtol=1e-12, atol=1e-9)


def test_bad_input_is_reported():
    with pytest.raises(ValueError, match="below the ground"):
        aircraft(pitch=math.radians(-5)).run()
    with pytest.raises(ValueError, match=r"pitch_inertia = 0.0 \[kg m\^2\]"):
        aircraft(pitch_inertia=0.0)
    with pytest.raises(ValueError, match=r"count = 0 \[-\]"):
        main_gear(count=0)
    with pytest.raises(ValueError, match="exceed the unsprung masses"):
        aircraft(mass=300.0)


def test_lsoda_fallback_integrates_the_same_equations(monkeypatch):
    # without numba the same float right-hand side runs under LSODA
    gear = main_gear(x=0.0, count=1)
    one = aircraft(pitch_inertia=math.inf, gears=(("main", gear),), pitch=0.0, duration=0.3)
    compiled = one.run()
    monkeypatch.setattr(integrate, "AVAILABLE", False)
    monkeypatch.setattr(integrate, "_warned", True)
    fallback = one.run()
    assert fallback.nfev == 0 and compiled.nfev > 0
    assert fallback.peak("main", "vertical_load") == pytest.approx(
        compiled.peak("main", "vertical_load"), rel=2e-3)
    assert fallback.audit.rel_error < 1e-3


def test_fore_aft_force_acts_at_the_compressed_axle():
    # one main station, pitch free: at a compressed state with the strut at rest relative to
    # the airframe (no rate) and the axle deflected aft, the pitch acceleration is the hand
    # moment of the strut force at x and of the fore-aft force at the axle, the stroke above
    # the full-extension point P (arm |z_P| - s, not |z_P|)
    gear = main_gear()
    land = aircraft(gears=(("main", gear),))
    p, q = land.kernel_params()
    y = land.initial_state()
    s, e, th = 0.25, -0.004, land.pitch
    vz = y[4]
    # body rows: x, z, th, vx, vz, q; gear rows: s, z_u, v_zu, e, v_xu, omega
    y[5] = 0.0
    y[6], y[8], y[9], y[10] = s, vz, e, y[3]
    dy = np.empty(y.size)
    aircraft_rhs(0.0, y, p, q, dy)
    x_p, z_p = gear.axle
    dx = x_p * math.cos(th) - z_p * math.sin(th)
    dz = x_p * math.sin(th) + z_p * math.cos(th) + s
    f_s = gear.count * float(gear.strut.spring_force(s))
    f_e = gear.count * gear.fore_aft_stiffness * e
    assert dz == pytest.approx(z_p * math.cos(th) + x_p * math.sin(th) + 0.25)
    assert dy[5] == pytest.approx((dx * f_s - dz * f_e) / land.pitch_inertia, rel=1e-9)
    # the fore-aft part alone differs from the full-extension arm by s f_e / I
    assert abs(s * f_e / land.pitch_inertia) > 1e-6 * abs(dy[5])


def test_free_flight_stroke_holds_the_unsprung_mass_under_the_shared_acceleration():
    # in free fall under lift L every mass accelerates at (L/m - g), so one strut pulls
    # m_u (g - L/m) - m_u g = -L m_u / m on its unsprung mass: checked on the strut's own force
    # law at the solved stroke (the solve is the drop test's, reused)
    one = aircraft(lift=Lift(0.8))
    for (_, g), s0 in zip(one.gears, one.initial_strokes()):
        want = -0.8 * one.weight * g.mass_unsprung / one.mass
        assert float(g.strut.force(s0, 0.0)) == pytest.approx(want, rel=1e-9)
        assert s0 < 0.0                       # the gas/preload is held by the top-out stop
    gear = main_gear()
    assert gear.free_flight_stroke(one.mass, Lift(0.8), one.weight) == DropTest(
        gear.strut, gear.tyre, one.mass - M_U, M_U, 0.0, lift=Lift(0.8),
        lift_weight=one.weight).initial_stroke()
