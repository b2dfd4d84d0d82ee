import math

import numpy as np
import pytest

from lgmodels.laws import beam

E, S02, N, SU = 71.7e9, 503e6, 16.0, 572e6


def test_section_and_plastic_moment_hand_calculation():
    area, inertia, z = beam.tube_section(0.08, 0.068)
    assert area == pytest.approx(math.pi / 4 * (0.08**2 - 0.068**2))
    assert z == pytest.approx(inertia / 0.04)
    assert beam.plastic_moment(0.08, 0.068, 500e6) == pytest.approx(500e6 * (0.08**3 - 0.068**3) / 6)


def test_ramberg_osgood_round_trip_and_offset():
    assert beam.ramberg_osgood_strain(S02, E, S02, N) == pytest.approx(S02 / E + 0.002)
    for eps in (0.001, 0.008, -0.02):
        sig = beam.ramberg_osgood_stress(eps, E, S02, N, SU)
        assert beam.ramberg_osgood_strain(sig, E, S02, N) == pytest.approx(eps, rel=1e-6)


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
    assert fit["yield_curvature"] == pytest.approx(eps_y / 0.0325)
    assert 0 < fit["plastic_slope"] < fit["secant_stiffness"] < fit["EI"]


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
    assert theta_p > 0 and m == pytest.approx(-k * theta_p)
    assert work > 0
    # the peak moment followed the hardened yield line
    m_peak, *_ = beam.hinge_return_map(0.05, 0.0, 0.0, k, my, h)
    assert m_peak == pytest.approx(my + h * (0.05 - my / k) * k / (k + h), rel=1e-9)


def test_hinge_return_map_vectorised_equals_the_scalar_calls():
    rng = np.random.default_rng(3)
    k, my, h = 1e5, 1e3, 2e4
    theta, tp, acc = rng.normal(0, 0.03, 40), rng.normal(0, 0.01, 40), rng.uniform(0, 0.02, 40)
    vec = beam.hinge_return_map(theta, tp, acc, k, my, h)
    for i in range(40):
        one = beam.hinge_return_map(float(theta[i]), float(tp[i]), float(acc[i]), k, my, h)
        assert [float(v) for v in one] == [float(v[i]) for v in vec]
    assert np.any(vec[3] != 0.0) and np.any(vec[3] == 0.0)    # both branches were taken
