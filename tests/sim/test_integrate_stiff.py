import math

import numpy as np
import pytest

from lgmodels.sim import integrate
from lgmodels.sim import integrate_stiff as stiff

pytestmark = pytest.mark.skipif(not integrate.AVAILABLE, reason="numba is not importable")
RNG = np.random.default_rng(7)


def test_lu_factor_and_solve_equal_numpy_for_real_and_complex_matrices():
    for dtype in (np.float64, np.complex128):
        for n in (1, 4, 13):
            a = RNG.normal(size=(n, n)).astype(dtype)
            if dtype is np.complex128:
                a = a + 1j * RNG.normal(size=(n, n))
            b = RNG.normal(size=n).astype(dtype)
            lu, piv = a.copy(), np.empty(n, dtype=np.int64)
            stiff.lu_factor(lu, piv)
            x = b.copy()
            stiff.lu_solve(lu, piv, x)
            np.testing.assert_allclose(x, np.linalg.solve(a, b), rtol=1e-10, atol=1e-12)


# -- a strut pushed by F0 cos(w t) into its bump and top-out stops: a closed form --------
# c s' = F0 cos(w t) - k (max(s - s_max, 0) - max(-s, 0)); free, s moves by (F0/(c w)) sin;
# inside a stop p' = b cos(w t) - a p (p = s - s_max or s), a = k/c, b = F0/c, solved by
# p = P(t) + (p(t0) - P(t0)) exp(-a (t - t0)) with P = b (a cos w t + w sin w t)/(a^2 + w^2)
from tests.sim._forced_stop import AMPLITUDE, BAND, C_STRUT, K_STOP, S_MAX, W, F0  # noqa: E402,F401


def closed_form(t):
    a, b = K_STOP / C_STRUT, F0 / C_STRUT

    def quasi(tt):
        return b * (a * np.cos(W * tt) + W * np.sin(W * tt)) / (a**2 + W**2)

    t1 = math.asin(S_MAX / AMPLITUDE) / W                        # bump stop entry
    t2 = (math.pi / 2 + math.atan(W / a)) / W                    # exit: P = 0
    t3 = (math.pi - math.asin(math.sin(W * t2) - (S_MAX + BAND) / AMPLITUDE)) / W   # top-out
    t4 = (3 * math.pi / 2 + math.atan(W / a)) / W                # its exit
    t5 = (2 * math.pi + math.asin(math.sin(W * t4) + S_MAX / AMPLITUDE)) / W        # bump again
    s = np.empty_like(t)
    free1, bump1, free2 = t <= t1, (t > t1) & (t <= t2), (t > t2) & (t <= t3)
    top, free3, bump2 = (t > t3) & (t <= t4), (t > t4) & (t <= t5), t > t5
    s[free1] = AMPLITUDE * np.sin(W * t[free1])
    s[bump1] = S_MAX + quasi(t[bump1]) - quasi(t1) * np.exp(-a * (t[bump1] - t1))
    s[free2] = S_MAX + AMPLITUDE * (np.sin(W * t[free2]) - math.sin(W * t2))
    s[top] = quasi(t[top]) + (-BAND - quasi(t3)) * np.exp(-a * (t[top] - t3))
    s[free3] = AMPLITUDE * (np.sin(W * t[free3]) - math.sin(W * t4))
    s[bump2] = S_MAX + quasi(t[bump2]) - quasi(t5) * np.exp(-a * (t[bump2] - t5))
    return s, (t1, t2, t3, t4, t5)


@pytest.fixture(scope="module")
def forced_stop():
    # the solver specialised for this problem is compiled once and cached (tests/sim/_forced_stop.py):
    # compiled inside a fixture it cost about 25 s of CPU on every run
    from tests.sim._forced_stop import solve

    return solve


def test_stops_as_events_follow_the_closed_form_through_both_stops(forced_stop):
    t = np.linspace(0.0, 1.0, 2001)
    y, t_steps, y_steps, q_steps, status, nfev, stiff_steps, switches = forced_stop(t, 1e-10)
    assert status == integrate.STATUS_OK
    assert switches == 5 and stiff_steps > 0      # bump in, out, top-out in, out, bump in
    ref, events = closed_form(t)
    np.testing.assert_allclose(y[:, 0], ref, rtol=0, atol=1e-8)
    # the steps end at the events: an entry (the stroke crossing its stop at ~0.5 m/s) to
    # the bisection's precision; an exit, where the stroke inside the stop moves at only
    # ~6e-6 m/s, to the state's tolerance over that speed
    for te, tol in zip(events, (1e-9, 1e-6, 1e-9, 1e-6, 1e-9)):
        assert np.min(np.abs(t_steps - te)) < tol
    # the dense output between the samples is the same solution
    fine = np.linspace(0.0, 1.0, 20_001)
    np.testing.assert_allclose(integrate.dense_states(t_steps, y_steps, q_steps, fine)[:, 0],
                               closed_form(fine)[0], rtol=0, atol=1e-8)


def test_stop_solution_converges_with_the_tolerance(forced_stop):
    t = np.linspace(0.0, 1.0, 201)
    ref = closed_form(t)[0]
    errors = [np.max(np.abs(forced_stop(t, rtol)[0][:, 0] - ref)) for rtol in (1e-5, 1e-7, 1e-9)]
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 1e-8


def test_the_stop_phases_run_radau_and_the_free_ones_dopri5(forced_stop):
    t = np.linspace(0.0, 1.0, 201)
    _, t_steps, _, q_steps, _, _, stiff_steps, _ = forced_stop(t, 1e-8)
    radau = np.all(q_steps[:, :, 3] == 0.0, axis=1)   # Radau's cubic: no fourth coefficient
    assert radau.sum() == stiff_steps
    _, (t1, t2, t3, t4, t5) = closed_form(t)
    mid = 0.5 * (t_steps[:-1] + t_steps[1:])
    inside = ((mid > t1) & (mid < t2)) | ((mid > t3) & (mid < t4)) | (mid > t5)
    # away from the events' own uncertainty (1e-6 s at an exit, see above)
    clear = np.min(np.abs(mid[:, None] - np.array([t1, t2, t3, t4, t5])[None, :]), axis=1) > 1e-6
    assert clear.sum() > 0.8 * clear.size     # the steps right at an event are short
    np.testing.assert_array_equal(radau[clear], inside[clear])
