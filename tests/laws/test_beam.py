"""Tube bending laws: section hand values, the Ramberg-Osgood inverse, the bilinear fit
and the hinge's return map in both directions.

Tolerances: ``rel=1e-12`` for hand values of the same arithmetic; the stress
inverse is solved to ``xtol = 1e-3`` Pa, so strains round-trip to 1e-6 relative
and stresses are compared to 1e-3 Pa absolute.
"""

import math

import numpy as np
import pytest

from lgmodels.laws import beam

E, S02, N, SU = 71.7e9, 503e6, 16.0, 572e6


def test_section_and_plastic_moment_hand_calculation():
    area, inertia, z = beam.tube_section(0.08, 0.068)
    assert area == pytest.approx(math.pi / 4 * (0.08**2 - 0.068**2), rel=1e-12)
    assert z == pytest.approx(inertia / 0.04, rel=1e-12)
    assert beam.plastic_moment(0.08, 0.068, 500e6) == pytest.approx(500e6 * (0.08**3 - 0.068**3) / 6, rel=1e-12)


def test_ramberg_osgood_round_trip_and_offset():
    assert beam.ramberg_osgood_strain(S02, E, S02, N) == pytest.approx(S02 / E + 0.002, rel=1e-12)
    for eps in (0.001, 0.008, -0.02):
        sig = beam.ramberg_osgood_stress(eps, E, S02, N, SU)
        assert beam.ramberg_osgood_strain(sig, E, S02, N) == pytest.approx(eps, rel=1e-6)


def test_ramberg_osgood_stress_ends():
    assert beam.ramberg_osgood_stress(0.0, E, S02, N, SU) == 0.0
    # a strain far past the ultimate's saturates at the ultimate stress, in both directions
    assert beam.ramberg_osgood_stress(1.0, E, S02, N, SU) == SU
    assert beam.ramberg_osgood_stress(-1.0, E, S02, N, SU) == -SU
    # a tiny strain is elastic: σ = E ε = 0.0717 Pa at ε = 1e-12 (within xtol = 1e-3 Pa)
    assert beam.ramberg_osgood_stress(1e-12, E, S02, N, SU) == pytest.approx(E * 1e-12,
                                                                              abs=1e-3)


def test_moment_curvature_is_elastic_then_bounded_by_the_plastic_moment():
    _, inertia, _ = beam.tube_section(0.065, 0.055)
    small = 1e-3
    assert beam.moment_curvature(small, 0.065, 0.055, E, S02, N, SU) == pytest.approx(
        E * inertia * small, rel=1e-3)
    big = beam.moment_curvature(2.0, 0.065, 0.055, E, S02, N, SU)
    assert beam.plastic_moment(0.065, 0.055, S02) < big < beam.plastic_moment(0.065, 0.055, SU)


def test_bilinear_fit_yield_point_is_three_percent_above_proof_stress():
    fit = beam.bilinear_fit(0.065, 0.055, E, S02, N, SU)
    eps_y = beam.ramberg_osgood_strain(1.03 * S02, E, S02, N)
    assert fit["yield_curvature"] == pytest.approx(eps_y / 0.0325, rel=1e-12)
    assert 0 < fit["plastic_slope"] < fit["secant_stiffness"] < fit["EI"]
    # E I with I = π (D^4 - d^4)/64 written out (a hollow circle, Roark, Table A.1)
    assert fit["EI"] == pytest.approx(E * math.pi * (0.065**4 - 0.055**4) / 64, rel=1e-12)
    assert fit["secant_stiffness"] == pytest.approx(
        fit["yield_moment"] / fit["yield_curvature"], rel=1e-12)


def test_bilinear_plastic_branch_follows_the_moment_curvature_curve():
    # over the fitted range (outer-fibre strain up to 2 %) the line through the yield point
    # stays within 2.5 % of the integrated curve: its own misfit is 2.0 % at the ends, a
    # slope fitted elsewhere (a wrong range, a shifted abscissa) is off by 10 % or more
    fit = beam.bilinear_fit(0.065, 0.055, E, S02, N, SU)
    ky, my = fit["yield_curvature"], fit["yield_moment"]
    for k in np.linspace(ky, 0.02 / 0.0325, 5)[1:]:
        curve = beam.moment_curvature(k, 0.065, 0.055, E, S02, N, SU)
        line = my + fit["plastic_slope"] * (k - ky)
        assert line == pytest.approx(curve, rel=0.025)


def test_hinge_return_map_unloads_elastically_and_dissipates():
    k, my, h = 1e5, 1e3, 2e4
    theta_p = acc = work = 0.0
    path = np.concatenate([np.linspace(0, 0.05, 50), np.linspace(0.05, 0.0, 50)])
    prev = 0.0
    for th in path:
        m, theta_p, acc, dtp = beam.hinge_return_map(th, theta_p, acc, k, my, h)
        work += m * (th - prev)
        prev = th
    # back at zero rotation: the moment is -k theta_p and the work done is positive (dissipated)
    assert theta_p > 0 and m == pytest.approx(-k * theta_p, rel=1e-12)
    assert work > 0
    # the peak moment followed the hardened yield line
    m_peak, *_ = beam.hinge_return_map(0.05, 0.0, 0.0, k, my, h)
    assert m_peak == pytest.approx(my + h * (0.05 - my / k) * k / (k + h), rel=1e-12)


def test_hinge_return_map_step_hand_values():
    # return mapping with linear hardening (Simo & Hughes, *Computational Inelasticity*,
    # box 1.4): trial M = k (θ - θp); excess f = |M| - (My + H ᾱ); Δγ = f / (k + H)
    k, my, h = 1e5, 1e3, 2e4
    # elastic step from a plastic state: θp = 0.004 is subtracted, nothing accumulates
    m, tp, acc, inc = beam.hinge_return_map(0.01, 0.004, 0.004, k, my, h)
    assert (m, tp, acc, inc) == (pytest.approx(600.0, rel=1e-12), 0.004, 0.004, 0.0)
    # reversed loading yields in the negative direction: θ = -0.02, trial -2000 N m
    m, tp, acc, inc = beam.hinge_return_map(-0.02, 0.0, 0.0, k, my, h)
    dg = (2000.0 - 1000.0) / (k + h)
    assert tp == pytest.approx(-dg, rel=1e-12) and inc == pytest.approx(-dg, rel=1e-12)
    assert acc == pytest.approx(dg, rel=1e-12)
    assert m == pytest.approx(-(my + h * dg), rel=1e-12)
    # a small excess (0.5 N m) is returned too, not ignored (rel 1e-9: 1000.5 - 1000 loses
    # three digits to cancellation)
    m, tp, acc, inc = beam.hinge_return_map((my + 0.5) / k, 0.0, 0.0, k, my, h)
    assert inc == pytest.approx(0.5 / (k + h), rel=1e-9) and m < my + 0.5
    # a yield moment below 1 N m: a trial of 0.9 N m still yields forward
    m, tp, acc, inc = beam.hinge_return_map(0.9 / k, 0.0, 0.0, k, 0.5, h)
    assert inc == pytest.approx(0.4 / (k + h), rel=1e-9) and tp > 0


def test_hinge_return_map_vectorised_equals_the_scalar_calls():
    rng = np.random.default_rng(3)
    k, my, h = 1e5, 1e3, 2e4
    theta, tp, acc = rng.normal(0, 0.03, 40), rng.normal(0, 0.01, 40), rng.uniform(0, 0.02, 40)
    vec = beam.hinge_return_map(theta, tp, acc, k, my, h)
    for i in range(40):
        one = beam.hinge_return_map(float(theta[i]), float(tp[i]), float(acc[i]), k, my, h)
        assert [float(v) for v in one] == [float(v[i]) for v in vec]
    assert np.any(vec[3] != 0.0) and np.any(vec[3] == 0.0)    # both branches were taken


def test_vectorised_ramberg_osgood_inverse_equals_the_scalar_root():
    rng = np.random.default_rng(7)
    eps = np.concatenate([rng.uniform(-0.05, 0.05, 200), [0.0, 1e-9, -0.3, 0.3]])
    vec = beam.ramberg_osgood_stresses(eps, E, S02, N, SU)
    ref = np.array([beam.ramberg_osgood_stress(e, E, S02, N, SU) for e in eps])
    # brentq's xtol is 1e-3 Pa: the two roots agree to that
    np.testing.assert_allclose(vec, ref, rtol=0, atol=2e-3)
    assert vec[-1] == SU and vec[-2] == -SU and vec[200] == 0.0


def test_moment_curvature_array_equals_one_call_per_curvature():
    kap = np.array([0.0, 0.05, 0.4, 1.5])
    many = beam.moment_curvature(kap, 0.065, 0.055, E, S02, N, SU)
    one = [beam.moment_curvature(k, 0.065, 0.055, E, S02, N, SU) for k in kap]
    assert isinstance(one[1], float)
    np.testing.assert_allclose(many, one, rtol=1e-14, atol=0)
