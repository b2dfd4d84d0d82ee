"""Every float right-hand-side law equals its component's array law (<= 1e-12 relative).

The integrators call ``scalar_*`` closures (constants bound once, branches by
``if``); the result series and the reference use the vectorised laws. These
tests hold the two to one source of truth on random states, including the end
stops, both flow directions, both gas stages and a metering pin.
"""

import math

import numpy as np
import pytest

from lgmodels.components import (GasSpring, GearLeg, Lift, LinearStrut, OleoStrut, Orifice,
                                 SpinUp, Tyre, TwoStageGasSpring, Wheel)

RTOL = 1e-12
RNG = np.random.default_rng(20261214)


def assert_equal_laws(got, ref):
    got, ref = np.asarray(got, float), np.asarray(ref, float)
    scale = np.maximum(np.abs(ref), 1e-12 * np.max(np.abs(ref)) + 1e-300)
    assert np.max(np.abs(got - ref) / scale) <= RTOL


def two_stage():
    return TwoStageGasSpring(p_low0=20e5, v_low0=0.02, p_high0=60e5, v_high0=0.01, area=0.02)


STRUTS = {
    "oleo one stage": OleoStrut.simple(GasSpring(p0=20e5, v0=0.012, area=0.01),
                                       Orifice(2e-4), stroke_max=0.4),
    "oleo two stage, recoil, friction": OleoStrut(
        gas=two_stage(), area_inner=0.02, area_recoil=0.004, main_orifice=Orifice(5e-4, 3e-4),
        recoil_orifice=Orifice(1e-4, 2e-5), stroke_max=0.9, seal_friction=2e3),
    "oleo metering pin": OleoStrut.simple(
        GasSpring(p0=20e5, v0=0.012, area=0.01),
        Orifice(2e-4, pin_stroke=(0.0, 0.2, 0.4), pin_factor=(1.0, 0.6, 0.3)), stroke_max=0.4),
    "linear": LinearStrut(2e5, 2e4, stroke_max=0.3, preload=1e3),
}


@pytest.mark.parametrize("name", sorted(STRUTS))
def test_strut_float_law_equals_array_law(name):
    strut = STRUTS[name]
    fast = strut.scalar_force_and_dissipation()
    s = RNG.uniform(-0.02, strut.stroke_max + 0.02, 3000)
    rate = RNG.uniform(-5.0, 5.0, 3000)
    force, power = strut.force_and_dissipation(s, rate)
    got = np.array([fast(float(a), float(b)) for a, b in zip(s, rate)])
    # both end stops and both flow directions are in the sample
    assert (s < 0).any() and (s > strut.stroke_max).any() and (rate < 0).any()
    assert_equal_laws(got[:, 0], force)
    assert_equal_laws(got[:, 1], power)


@pytest.mark.parametrize("gas", [GasSpring(p0=20e5, v0=0.012, area=0.01), two_stage()],
                         ids=["one stage", "two stage"])
def test_gas_float_pressure_equals_array_law(gas):
    s = RNG.uniform(0.0, 0.95 * gas.max_stroke, 2000)
    fast = gas.scalar_pressure()
    assert_equal_laws([fast(float(x)) for x in s], gas.pressure(s))


def test_tyre_and_lift_float_laws_equal_array_laws():
    tyre = Tyre(rated_load=6e4, rated_deflection=0.06, exponent=1.2, count=2)
    d = RNG.uniform(-0.05, 0.2, 1000)
    fast = tyre.scalar_force()
    assert_equal_laws([fast(float(x)) for x in d], tyre.force(d))
    from lgmodels.components.tyre import tyre_energy_at, tyre_energy_scalar

    q = tyre.kernel_params()
    assert_equal_laws([tyre_energy_scalar(float(x), *q) for x in d], tyre.energy(d))
    assert_equal_laws([tyre_energy_at(fast(float(x)), float(x), tyre.exponent) for x in d],
                      tyre.energy(d))
    t = RNG.uniform(0.0, 2.0, 1000)
    for lift in (Lift(0.8), Lift(1.0, 0.2, 0.1, 0.3)):
        fast = lift.scalar_fraction()
        assert_equal_laws([fast(float(x)) for x in t], lift.fraction(t))


def test_leg_float_forces_equal_array_forces():
    leg = GearLeg(LinearStrut(5e4, 2e3, stroke_max=0.15), Tyre.linear(2e5), Wheel(0.12, 0.01),
                  attach=(0.5, -0.3), length=0.35, angle=math.radians(12))
    n = 3000
    # states around ground contact: the c.g. height puts the tyre from 5 cm up to 5 cm down
    theta = RNG.uniform(-0.2, 0.2, n)
    stroke = RNG.uniform(-0.01, 0.17, n)
    _, rz, _, _ = leg.axle(theta, stroke)
    z = 0.12 - rz + RNG.uniform(-0.05, 0.05, n)
    vx, q, omega = RNG.uniform(-1.0, 40.0, n), RNG.uniform(-2, 2, n), RNG.uniform(0, 300, n)
    ref = leg.forces(z, theta, vx, q, stroke, omega)
    fast = leg.scalar_forces()
    got = np.array([fast(*map(float, a)) for a in zip(z, theta, vx, q, stroke, omega)])
    assert (ref.tyre_force > 0).mean() > 0.3
    for k, name in enumerate(ref._fields):
        assert_equal_laws(got[:, k], getattr(ref, name))


def test_one_wheel_serves_spin_up_and_legs():
    su = SpinUp(inertia=2.0, radius=0.3, forward_speed=60.0)
    wheel = Wheel(radius=0.3, inertia=2.0)
    omega = np.linspace(0.0, 250.0, 50)
    assert isinstance(su, Wheel)
    np.testing.assert_array_equal(su.mu(omega), wheel.friction(wheel.slip(60.0, omega)))
    assert su.mu(0.0) == pytest.approx(0.8 * math.sin(1.9 * math.atan(10.0)))
    assert su.mu(200.0) == 0.0
    with pytest.raises(ValueError, match=r"forward_speed = 0.0 \[m/s\]"):
        SpinUp(inertia=2.0, radius=0.3, forward_speed=0.0)
    with pytest.raises(ValueError, match=r"inertia = -1.0 \[kg m\^2\]"):
        Wheel(radius=0.3, inertia=-1.0)


def test_every_strut_satisfies_the_protocol():
    from lgmodels.components import Strut

    for strut in STRUTS.values():
        assert isinstance(strut, Strut)


KERNEL_STRUTS = sorted(k for k, s in STRUTS.items() if s.has_kernel())


@pytest.mark.parametrize("name", KERNEL_STRUTS)
def test_strut_kernel_breakdown_and_energy_equal_array_laws(name):
    from lgmodels.components.strut import strut_energy_scalar, strut_forces_scalar

    strut = STRUTS[name]
    q = strut.kernel_params()
    s = RNG.uniform(-0.02, strut.stroke_max + 0.02, 2000)
    rate = RNG.uniform(-5.0, 5.0, 2000)
    got = np.array([strut_forces_scalar(float(a), float(b), q) for a, b in zip(s, rate)])
    ref = strut.forces(s, rate)
    _, power = strut.force_and_dissipation(s, rate)
    for k, series in enumerate([ref.total, power, ref.spring, ref.damping, ref.p_low,
                                ref.p_high]):
        assert_equal_laws(got[:, k], series + 0.0 * s)
    energy = [strut_energy_scalar(float(a), q) for a in s]
    assert (s > strut.stroke_max).any() and (s < 0).any()
    assert_equal_laws(energy, strut.stored_energy(s))


@pytest.mark.parametrize("gas", [GasSpring(p0=20e5, v0=0.012, area=0.01), two_stage()],
                         ids=["one stage", "two stage"])
def test_gas_kernel_pressures_and_energy_equal_array_laws(gas):
    from lgmodels.components.gas_spring import gas_energy_scalar, gas_pressures_scalar

    q = gas.kernel_params()
    s = RNG.uniform(0.0, 0.95 * gas.max_stroke, 2000)
    got = np.array([gas_pressures_scalar(float(x), *q) for x in s])
    p_low, p_high = gas.pressures(s)
    assert_equal_laws(got[:, 0], p_low)
    assert_equal_laws(got[:, 1], p_high)
    assert_equal_laws([gas_energy_scalar(float(x), *q) for x in s], gas.energy(s))


def test_metering_pin_has_no_kernel_parameters():
    strut = STRUTS["oleo metering pin"]
    assert not strut.has_kernel()
    with pytest.raises(ValueError, match=r"main_orifice has a metering pin.*\[m\]"):
        strut.kernel_params()
