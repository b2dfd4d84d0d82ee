"""Hydraulic damping laws against textbook hand values.

Hand values are written out here from the textbook form, never by calling
the law under test. Tolerances: ``rel=1e-12`` where the hand value is the same
arithmetic in another order (rounding only, 1e-16 per operation).
"""

import math

import pytest

from lgmodels.laws.hydraulics import (annular_shear_damping, nozzle_velocity,
                                      orifice_pressure_drop, poiseuille_damping,
                                      poiseuille_pressure_drop, pressure_drop_coefficient)

RHO = 850.0                     # [kg/m^3] hydraulic oil


def orifice_flow(dp, cd, area, rho):
    """Textbook orifice equation ``Q = Cd A sqrt(2 ΔP / ρ)`` (White, *Fluid Mechanics*,
    sec. 6.12, the orifice meter; Currey, *Aircraft Landing Gear Design*, ch. 5)."""
    return cd * area * math.sqrt(2.0 * dp / rho)


def test_discharge_coefficient_becomes_k_s():
    # k_s = 1/Cd^2 at a non-special Cd (Cd = 0.62, a sharp-edged orifice): 2.6015
    assert pressure_drop_coefficient(0.62) == pytest.approx(1 / 0.3844, rel=1e-12)


def test_orifice_drop_inverts_the_orifice_equation():
    # 4 MPa across a 1.5 cm^2 sharp-edged orifice passes Q; the law must give 4 MPa back.
    # Handing the law Cd where it expects k_s = 1/Cd^2 gives Cd^3 = 0.24 of this: caught.
    cd, area, dp = 0.62, 1.5e-4, 4.0e6
    q = orifice_flow(dp, cd, area, RHO)
    k_s = pressure_drop_coefficient(cd)
    assert orifice_pressure_drop(q, area, RHO, k_s) == pytest.approx(dp, rel=1e-12)
    assert orifice_pressure_drop(-q, area, RHO, k_s) == pytest.approx(-dp, rel=1e-12)
    assert orifice_pressure_drop(q, area, RHO, cd) == pytest.approx(dp * cd**3, rel=1e-12)


def test_orifice_drop_hand_calculation():
    # Q = 0.01 m^3/s through 1 cm^2, oil 850 kg/m^3, Cd 0.7: ½ 850 (1/0.49) (100 m/s)^2
    assert orifice_pressure_drop(0.01, 1e-4, 850.0, 1 / 0.49) == pytest.approx(
        0.5 * 850 / 0.49 * 1e4, rel=1e-12)


def test_orifice_drop_is_odd_in_flow():
    k = 2.0
    assert orifice_pressure_drop(-0.02, 1e-4, 850.0, k) == -orifice_pressure_drop(0.02, 1e-4,
                                                                                  850.0, k)
    assert orifice_pressure_drop(0.0, 1e-4, 850.0, k) == 0.0


def test_poiseuille_inverts_hagen_poiseuille_flow():
    # Hagen-Poiseuille, Q = π d^4 Δp / (128 μ l) (White, eq. 6.12): a 2 mm, 15 mm long
    # nozzle of oil at 0.04 Pa s under 0.3 MPa; the law must return the 0.3 MPa
    d, l, mu, dp = 2e-3, 15e-3, 0.04, 3e5
    q = math.pi * d**4 * dp / (128 * mu * l)
    assert poiseuille_pressure_drop(q, mu, l, d) == pytest.approx(dp, rel=1e-12)
    assert poiseuille_pressure_drop(-q, mu, l, d) == pytest.approx(-dp, rel=1e-12)


def test_nozzle_velocity_is_continuity():
    # n nozzles of area π d^2/4 carry the piston's π D^2/4 v (paper 002, eq. 10)
    big_d, d, n, v = 0.05, 0.004, 3, 0.2
    u = (math.pi * big_d**2 / 4 * v) / (n * math.pi * d**2 / 4)
    assert nozzle_velocity(v, big_d, d, n) == pytest.approx(u, rel=1e-12)


def test_poiseuille_damping_is_force_over_speed():
    # piston speed v -> nozzle flow Q = (π d^2/4) u (continuity) -> Δp (Hagen-Poiseuille,
    # written out) -> force Δp π D^2/4 on the piston; c = force / v
    mu, l, d, big_d, n, v = 0.04, 15e-3, 2e-3, 0.05, 3, 0.1
    u = big_d**2 * v / (n * d**2)
    dp = 128 * mu * l * (math.pi * d**2 / 4 * u) / (math.pi * d**4)
    assert poiseuille_damping(mu, l, d, big_d, n) == pytest.approx(
        dp * math.pi * big_d**2 / 4 / v, rel=1e-12)


def test_annular_shear_damping_is_couette_shear():
    # Couette flow in a thin gap: τ = μ v / e on the wetted area 2 π r l (White, sec. 1.9)
    r, l, mu, e, v = 0.03, 0.08, 0.04, 5e-5, 0.3
    force = mu * v / e * 2 * math.pi * r * l
    assert annular_shear_damping(r, l, mu, e) == pytest.approx(force / v, rel=1e-12)
