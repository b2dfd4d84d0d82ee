"""Compiled integration of systems with unilateral penalty stops (numba).

A penalty end stop (a strut's bump or top-out stop, ``k_stop (s - s_max)``)
makes a system stiff only while a stop is engaged: with the massless strut of
a landing gear leg, ``ṡ = (F - k_stop (s - s_max) - ...) / c`` has the
eigenvalue ``-k_stop / c`` (about ``-1.7e6`` 1/s for paper 003's nose strut)
inside the stop and a mild one outside it. :func:`solve_with_stops` integrates
such a system piecewise:

- outside every stop, the explicit Dormand-Prince 5(4) pair of
  :mod:`lgmodels.sim.integrate` (its tableau, error norm, starting step and PI
  control), on the right-hand side with every stop switched off (the caller's
  ``set_stops`` zeroes the stop stiffnesses), which is smooth across the stop
  positions;
- a phase where DOPRI5's steps are limited by stability rather than accuracy
  (Hairer's stiffness test, a stiff tyre slip at a low forward speed) goes on with
  Radau until the next stop event;
- the entry into a stop is an event, located on the step's dense output
  (bisection to machine precision), where the step is cut;
- while a stop is engaged, the L-stable three-stage Radau IIA method of order 5
  (Hairer and Wanner, *Solving ODEs II*, sec. IV.8), ported from scipy's
  ``Radau`` (its constants, simplified Newton iteration in the complex
  eigenbasis of the Runge-Kutta matrix, Jacobian reuse, embedded third-order
  error estimate and step-size prediction) with a finite-difference Jacobian
  and its own LU factorisation (real and complex), on the right-hand side with
  that stop switched on; its exit is the event back to DOPRI5.

Every accepted step's interpolant is stored in the format of
:func:`lgmodels.sim.integrate.dense_states` (Radau's cubic collocation
polynomial with a zero fourth coefficient; a step cut at an event has its
polynomial rescaled to the shorter step), so samples, peaks and event times
come from the solution on both kinds of step.

The lower (top-out) stop at ``s = lower`` is entered only below ``lower -
band`` and only by a step that ends there: a strut in the air relaxes towards
its top-out stop asymptotically, and the interpolant of a step over a kink (a
tyre touching down) ripples by the order of the local error; a band of the
stroke's absolute tolerance keeps both from switching the stiff method on and
off (the elastic force the band leaves out is at most ``k_stop band``, for at
most ``band`` of travel; the caller states its band).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate._ivp import radau as _radau

from lgmodels.sim.integrate import (_BETA, STATUS_MAX_STEPS, STATUS_NOT_FINITE, STATUS_OK,
                                    STATUS_STEP_TOO_SMALL, _dopri5_poly, _dopri5_work,
                                    _error_norm, _grow_store, _initial_step, _new_store,
                                    _poly_value, _store_step, dopri5_attempt,
                                    dopri5_controlled, jitable)

__all__ = ["solve_with_stops", "dopri5_attempt", "lu_factor", "lu_solve",
           "finite_difference_jacobian", "EVENT_SAMPLES"]

# -- Radau IIA (order 5): scipy's constants, one source ----------------------------------
_RC = np.asarray(_radau.C, dtype=np.float64)
_RE = np.asarray(_radau.E, dtype=np.float64)
_RT = np.asarray(_radau.T, dtype=np.float64)
_RTI = np.asarray(_radau.TI, dtype=np.float64)
_RP = np.asarray(_radau.P, dtype=np.float64)
_MU_REAL = float(_radau.MU_REAL)
_MU_COMPLEX = complex(_radau.MU_COMPLEX)
_NEWTON_MAXITER = int(_radau.NEWTON_MAXITER)
_R_MIN_FACTOR = float(_radau.MIN_FACTOR)
_R_MAX_FACTOR = float(_radau.MAX_FACTOR)
_EPS = float(np.finfo(float).eps)

#: points per step at which the stop conditions are tested on the step's interpolant (a
#: stop touched only between two of them in one step is missed: a graze shorter than an
#: eighth of a step)
EVENT_SAMPLES = 8
#: Hairer's DOPRI5 stiffness test: a step with ``h |λ|`` above 3.25 (near the edge of
#: the method's stability region) counts as stability-limited, and 15 such steps without
#: 6 unlimited ones in between switch the phase to Radau (his ``iasti == 15``)
_STIFF_H_LAMBDA, _STIFF_HITS = 3.25, 15
#: bisection iterations locating an event on the interpolant (the step fraction to 2^-60)
_BISECTIONS = 60


def lu_factor(a, piv):
    """LU factorisation with partial pivoting of the square matrix ``a``, in place.

    Parameters
    ----------
    a : array (n, n) [-]  real or complex; overwritten by L (unit diagonal, below) and U
    piv : int array (n,) [-]  written: the row swapped with row ``k`` at step ``k``
    """
    n = a.shape[0]
    for k in range(n):
        p = k
        big = abs(a[k, k])
        for i in range(k + 1, n):
            if abs(a[i, k]) > big:
                big = abs(a[i, k])
                p = i
        piv[k] = p
        if p != k:
            for j in range(n):
                tmp = a[k, j]
                a[k, j] = a[p, j]
                a[p, j] = tmp
        if a[k, k] != 0.0:
            for i in range(k + 1, n):
                a[i, k] = a[i, k] / a[k, k]
                for j in range(k + 1, n):
                    a[i, j] -= a[i, k] * a[k, j]


def lu_solve(a, piv, b):
    """Solve ``A x = b`` in place in ``b`` from :func:`lu_factor`'s ``a`` and ``piv``.

    Parameters
    ----------
    a : array (n, n) [-]  the factors; piv : int array (n,) [-]
    b : array (n,) [``A x``]  right-hand side, overwritten by ``x``
    """
    n = b.size
    for k in range(n):
        p = piv[k]
        if p != k:
            tmp = b[k]
            b[k] = b[p]
            b[p] = tmp
    for i in range(n):
        acc = b[i]
        for j in range(i):
            acc -= a[i, j] * b[j]
        b[i] = acc
    for i in range(n - 1, -1, -1):
        acc = b[i]
        for j in range(i + 1, n):
            acc -= a[i, j] * b[j]
        b[i] = acc / a[i, i]


def finite_difference_jacobian(rhs, t, y, f, p, q, rtol, atol, jac, y_work, f_work):
    """Forward-difference Jacobian ``∂f/∂y`` of ``rhs`` at ``(t, y)`` into ``jac``.

    Each column's increment is ``sqrt(eps) max(|y_j|, atol_j / rtol)`` in the direction
    away from zero, so a component inside a stop on its negative side (a top-out stop at
    zero) is perturbed further into it and the stiff stop term is in the Jacobian.

    Parameters
    ----------
    rhs : compiled ``rhs(t [s], y, p, q, dy)``; t : float [s]; y : array [``y``]
    f : array [``y``/s]  ``rhs`` at ``(t, y)``
    p : array [``rhs``]  passed through to ``rhs``; q : array [``rhs``]  likewise
    rtol : float [-]; atol : array [``y``]
    jac : array (n, n) [1/s] written
    y_work : array (n,) [``y``]  scratch; f_work : array (n,) [``y``/s]  scratch
    """
    n = y.size
    for j in range(n):
        step = math.sqrt(_EPS) * max(abs(y[j]), atol[j] / rtol)
        if y[j] < 0.0:
            step = -step
        for i in range(n):
            y_work[i] = y[i]
        y_work[j] = y[j] + step
        step = y_work[j] - y[j]      # the increment actually represented
        rhs(t, y_work, p, q, f_work)
        for i in range(n):
            jac[i, j] = (f_work[i] - f[i]) / step


def _rms(x_sum_sq, count):
    return math.sqrt(x_sum_sq / count)


def _radau_newton(rhs, t, y, h, Z, W, F, scale, tol, lu_r, piv_r, lu_c, piv_c, p, q,
                  tmp, b_r, b_c):
    """scipy's ``solve_collocation_system``: simplified Newton on the collocation system.

    ``Z`` holds the initial guess on entry (``y + Z[i]`` at ``t + C_i h``) and the solution
    on exit. Returns ``(converged, iterations, rate)`` (rate -1 when not measured).
    """
    n = y.size
    m_real = _MU_REAL / h
    m_complex = _MU_COMPLEX / h
    for r in range(3):
        for i in range(n):
            acc = 0.0
            for c in range(3):
                acc += _RTI[r, c] * Z[c, i]
            W[r, i] = acc
    dw_norm_old = -1.0
    rate = -1.0
    converged = False
    k = 0
    for k in range(_NEWTON_MAXITER):
        finite = True
        for r in range(3):
            for i in range(n):
                tmp[i] = y[i] + Z[r, i]
            rhs(t + _RC[r] * h, tmp, p, q, F[r])
            for i in range(n):
                if not math.isfinite(F[r, i]):
                    finite = False
        if not finite:
            break
        for i in range(n):
            b_r[i] = (_RTI[0, 0] * F[0, i] + _RTI[0, 1] * F[1, i] + _RTI[0, 2] * F[2, i]
                      - m_real * W[0, i])
            fc = ((_RTI[1, 0] + 1j * _RTI[2, 0]) * F[0, i] + (_RTI[1, 1] + 1j * _RTI[2, 1])
                  * F[1, i] + (_RTI[1, 2] + 1j * _RTI[2, 2]) * F[2, i])
            b_c[i] = fc - m_complex * (W[1, i] + 1j * W[2, i])
        lu_solve(lu_r, piv_r, b_r)
        lu_solve(lu_c, piv_c, b_c)
        total = 0.0
        for i in range(n):
            total += (b_r[i] / scale[i]) ** 2 + (b_c[i].real / scale[i]) ** 2 \
                + (b_c[i].imag / scale[i]) ** 2
        dw_norm = _rms(total, 3 * n)
        if dw_norm_old >= 0.0:
            rate = dw_norm / dw_norm_old
        if rate >= 0.0 and (rate >= 1.0 or
                            rate ** (_NEWTON_MAXITER - k) / (1.0 - rate) * dw_norm > tol):
            break
        for i in range(n):
            W[0, i] += b_r[i]
            W[1, i] += b_c[i].real
            W[2, i] += b_c[i].imag
        for r in range(3):
            for i in range(n):
                Z[r, i] = _RT[r, 0] * W[0, i] + _RT[r, 1] * W[1, i] + _RT[r, 2] * W[2, i]
        if dw_norm == 0.0 or (rate >= 0.0 and rate / (1.0 - rate) * dw_norm < tol):
            converged = True
            break
        dw_norm_old = dw_norm
    return converged, k + 1, rate


def _predict_factor(h_abs, h_abs_old, error_norm, error_norm_old):
    """scipy's ``predict_factor`` (Hairer and Wanner, sec. IV.8); ``-1`` stands for None."""
    if error_norm_old < 0.0 or h_abs_old < 0.0 or error_norm == 0.0:
        multiplier = 1.0
    else:
        multiplier = h_abs / h_abs_old * (error_norm_old / error_norm) ** 0.25
    if error_norm == 0.0:
        return math.inf
    return min(1.0, multiplier) * error_norm ** -0.25


def _stop_state(v, lower, upper, band, side):
    """The stop a component at ``v`` [its unit] should be in: ``+1`` above ``upper``, ``-1``
    below ``lower`` (entered below ``lower - band``, left at ``lower``), else 0; ``side``
    is the stop it is in now (0: none)."""
    if side > 0:
        return 1 if v > upper else 0
    if side < 0:
        return -1 if v < lower else 0
    if v > upper:
        return 1
    if v < lower - band:
        return -1
    return 0


def _first_switch(y0, h, Q, rows, lower, upper, band, side):
    """Earliest step fraction ``x`` in (0, 1] at which a stop condition changes, and which.

    The conditions are tested at :data:`EVENT_SAMPLES` points of the interpolant (the
    lower stop's entry only in a step that ends in it), the first change bisected to
    machine precision; returns ``(x, k, new_side)`` with the
    ``x`` on the changed side (``k = -1``: no change in the step).
    """
    best_x, best_k, best_side = 2.0, -1, 0
    for k in range(rows.size):
        r = rows[k]
        x_prev = 0.0
        end = _stop_state(_poly_value(y0, h, Q, 1.0, r), lower[k], upper[k], band[k], side[k])
        for j in range(1, EVENT_SAMPLES + 1):
            x = j / EVENT_SAMPLES
            if x >= best_x:
                break
            new = _stop_state(_poly_value(y0, h, Q, x, r), lower[k], upper[k], band[k], side[k])
            if new == -1 and side[k] == 0 and end != -1:
                # a dip of the interpolant that the step's end is out of again (an
                # interpolation ripple of the order of the local error at a kink, a tyre
                # touching down): the lower stop is entered only by a step that ends in it
                new = side[k]
            if new != side[k]:
                a, b = x_prev, x
                for _ in range(_BISECTIONS):
                    mid = 0.5 * (a + b)
                    if mid <= a or mid >= b:
                        break
                    if _stop_state(_poly_value(y0, h, Q, mid, r), lower[k], upper[k], band[k],
                                   side[k]) != side[k]:
                        b = mid
                    else:
                        a = mid
                new = _stop_state(_poly_value(y0, h, Q, b, r), lower[k], upper[k], band[k],
                                  side[k])
                if b < best_x and new != side[k]:
                    best_x, best_k, best_side = b, k, new
                break
            x_prev = x
    return best_x, best_k, best_side


def solve_with_stops(rhs, set_stops, y0, t_out, p, q, rows, lower, upper, band, rtol, atol,
                     max_step, max_steps):
    """Integrate ``y' = rhs(t, y)`` from ``t_out[0]`` to ``t_out[-1]`` [s] with penalty stops.

    Component ``rows[k]`` of the state has a stop below ``lower[k]`` and above
    ``upper[k]``; ``set_stops(q, sides, q_mode)`` writes into ``q_mode`` the parameters
    ``rhs`` runs on with stop ``k`` engaged where ``sides[k] != 0`` and switched off
    elsewhere. Outside every stop the run is DOPRI5, inside one Radau IIA (see the module).

    Parameters
    ----------
    rhs : callable, compiled ``rhs(t [s], y, p, q, dy)`` writing ``dy/dt`` into ``dy``
    set_stops : callable, compiled ``set_stops(q, sides, q_mode)``
    y0 : array [``rhs``]   state at ``t_out[0]``, in the SI units ``rhs`` integrates
    t_out : array [s]      increasing output times
    p, q : arrays [``rhs``]  parameters of ``rhs``, in the SI units it reads
    rows : int array [-]   state components with stops
    lower : array [``y0``]  lower stop positions, in the unit of each stopped row
    upper : array [``y0``]  upper stop positions
    band : array [``y0``]  the lower stops' entry band
    rtol : float [-]; atol : array [``y0``]  tolerances (scipy's error norm)
    max_step : float [s]; max_steps : int [-]  largest step, step budget (both methods)

    Returns
    -------
    (y_out, t_steps, y_steps, q_steps, status, nfev, stiff_steps, switches)
        as :func:`lgmodels.sim.integrate.dopri5`, plus the number of Radau steps and of
        stop events.
    """
    n = y0.size
    ns = rows.size
    n_out = t_out.size
    y_out = np.empty((n_out, n))
    store_t, store_y, store_q = _new_store(n)
    y, K, y_new, tmp, err = _dopri5_work(y0)
    f_work = np.empty(n)
    Q = np.zeros((n, 4))
    # Radau work arrays
    jac = np.empty((n, n))
    lu_r = np.empty((n, n))
    lu_c = np.empty((n, n), dtype=np.complex128)
    piv_r = np.empty(n, dtype=np.int64)
    piv_c = np.empty(n, dtype=np.int64)
    Z = np.zeros((3, n))
    W = np.empty((3, n))
    F = np.empty((3, n))
    b_r = np.empty(n)
    b_c = np.empty(n, dtype=np.complex128)
    scale = np.empty(n)
    newton_tol = max(10.0 * _EPS / rtol, min(0.03, math.sqrt(rtol)))

    side = np.zeros(ns, dtype=np.int64)
    for k in range(ns):
        side[k] = _stop_state(y[rows[k]], lower[k], upper[k], band[k], 0)
    q_mode = q.copy()
    set_stops(q, side, q_mode)
    t = t_out[0]
    t_end = t_out[-1]
    y_out[0] = y
    j_out = 1
    m = 0
    store_t[0] = t
    status = STATUS_OK
    nfev = 0
    stiff_steps = 0
    switches = 0
    expo = 0.2 - _BETA * 0.75
    new_phase = True
    stiff = False
    recompute_jac = False
    stiff_hits = 0
    non_stiff = 0
    n_iter = 0
    rate = -1.0
    h = 0.0
    err_old = 1e-4
    # Radau state (scipy's Radau attributes; -1 stands for None)
    h_abs_old = -1.0
    error_norm_old = -1.0
    current_jac = False
    lu_valid = False
    have_poly = False
    while t < t_end:
        if new_phase:
            rhs(t, y, p, q_mode, K[0])
            nfev += 1
            stiff = False
            for k in range(ns):
                if side[k] != 0:
                    stiff = True
            h = _initial_step(rhs, t, y, K[0], p, q_mode, rtol, atol,
                              min(max_step, t_end - t))
            nfev += 1
            err_old = 1e-4
            stiff_hits = 0
            non_stiff = 0
            h_abs_old = -1.0
            error_norm_old = -1.0
            lu_valid = False
            have_poly = False
            if stiff:
                finite_difference_jacobian(rhs, t, y, K[0], p, q_mode, rtol, atol, jac, tmp,
                                           f_work)
                nfev += n
                current_jac = True
            new_phase = False
        if m >= max_steps:
            status = STATUS_MAX_STEPS
            break
        min_step = 10.0 * np.spacing(t)
        if h < min_step:
            status = STATUS_STEP_TOO_SMALL
            break
        h_next = h
        if not stiff:
            if t + h > t_end:
                h = t_end - t
            h, h_next, err_old, tries = dopri5_controlled(rhs, t, y, h, p, q_mode, K, tmp, y_new,
                                                          err, rtol, atol, expo, err_old,
                                                          min_step)
            nfev += 6 * tries
            if h < min_step:
                status = STATUS_STEP_TOO_SMALL
                break
            _dopri5_poly(K, Q)
            # Hairer's stiffness detection (DOPRI5): h |λ| from the last two stages
            num = 0.0
            den = 0.0
            for i in range(n):
                num += (K[6, i] - K[5, i]) ** 2
                den += (y_new[i] - tmp[i]) ** 2
            if den > 0.0 and h * math.sqrt(num / den) > _STIFF_H_LAMBDA:
                non_stiff = 0
                stiff_hits += 1
            else:
                non_stiff += 1
                if non_stiff == 6:
                    stiff_hits = 0
        else:
            # scipy's Radau._step_impl
            h_abs = h
            h_abs_entry = h
            if h_abs > max_step:
                h_abs = max_step
                h_abs_old = -1.0
                error_norm_old = -1.0
            rejected = False
            accepted = False
            n_iter = 0
            rate = -1.0
            error_norm = 0.0
            safety = 0.9
            while not accepted:
                if h_abs < min_step:
                    break
                h = h_abs
                if t + h > t_end:
                    h = t_end - t
                h_abs = h
                if have_poly:   # predictor: the previous step's polynomial, extrapolated
                    hp = store_t[m] - store_t[m - 1]
                    for r in range(3):
                        x = (t + _RC[r] * h - store_t[m - 1]) / hp
                        for i in range(n):
                            Z[r, i] = _poly_value(store_y[m - 1], hp, store_q[m - 1], x, i) - y[i]
                else:
                    Z[:, :] = 0.0
                for i in range(n):
                    scale[i] = atol[i] + abs(y[i]) * rtol
                converged = False
                while not converged:
                    if not lu_valid:
                        for i in range(n):
                            for j in range(n):
                                lu_r[i, j] = -jac[i, j]
                                lu_c[i, j] = -jac[i, j]
                            lu_r[i, i] += _MU_REAL / h
                            lu_c[i, i] += _MU_COMPLEX / h
                        lu_factor(lu_r, piv_r)
                        lu_factor(lu_c, piv_c)
                        lu_valid = True
                    converged, n_iter, rate = _radau_newton(
                        rhs, t, y, h, Z, W, F, scale, newton_tol, lu_r, piv_r, lu_c, piv_c, p,
                        q_mode, tmp, b_r, b_c)
                    nfev += 3 * n_iter
                    if not converged:
                        if current_jac:
                            break
                        finite_difference_jacobian(rhs, t, y, K[0], p, q_mode, rtol, atol, jac,
                                                   tmp, f_work)
                        nfev += n
                        current_jac = True
                        lu_valid = False
                        if have_poly:   # restart from the same predictor
                            hp = store_t[m] - store_t[m - 1]
                            for r in range(3):
                                x = (t + _RC[r] * h - store_t[m - 1]) / hp
                                for i in range(n):
                                    Z[r, i] = _poly_value(store_y[m - 1], hp, store_q[m - 1],
                                                          x, i) - y[i]
                        else:
                            Z[:, :] = 0.0
                if not converged:
                    h_abs *= 0.5
                    lu_valid = False
                    continue
                for i in range(n):
                    y_new[i] = y[i] + Z[2, i]
                    b_r[i] = K[0, i] + (Z[0, i] * _RE[0] + Z[1, i] * _RE[1]
                                        + Z[2, i] * _RE[2]) / h
                for i in range(n):
                    err[i] = b_r[i]
                lu_solve(lu_r, piv_r, err)
                error_norm = _error_norm(err, y, y_new, rtol, atol)
                safety = 0.9 * (2 * _NEWTON_MAXITER + 1) / (2 * _NEWTON_MAXITER + n_iter)
                if rejected and error_norm > 1.0:
                    for i in range(n):
                        tmp[i] = y[i] + err[i]
                    rhs(t, tmp, p, q_mode, f_work)
                    nfev += 1
                    for i in range(n):
                        err[i] = f_work[i] + (b_r[i] - K[0, i])
                    lu_solve(lu_r, piv_r, err)
                    error_norm = _error_norm(err, y, y_new, rtol, atol)
                if not math.isfinite(error_norm):
                    error_norm = 1e10
                if error_norm > 1.0:
                    factor = _predict_factor(h_abs, h_abs_old, error_norm, error_norm_old)
                    h_abs *= max(_R_MIN_FACTOR, safety * factor)
                    lu_valid = False
                    rejected = True
                else:
                    accepted = True
            if not accepted:
                status = STATUS_STEP_TOO_SMALL
                break
            recompute_jac = n_iter > 2 and rate > 1e-3
            factor = _predict_factor(h_abs, h_abs_old, error_norm, error_norm_old)
            factor = min(_R_MAX_FACTOR, safety * factor)
            if not recompute_jac and factor < 1.2:
                factor = 1.0
            else:
                lu_valid = False
            h_abs_old = h_abs_entry
            error_norm_old = error_norm
            h_next = h_abs * factor
            h = h_abs
            # the collocation polynomial y_old + Z^T P [x, x^2, x^3], in the stored form
            for i in range(n):
                for j in range(3):
                    Q[i, j] = (Z[0, i] * _RP[0, j] + Z[1, i] * _RP[1, j]
                               + Z[2, i] * _RP[2, j]) / h
                Q[i, 3] = 0.0
            stiff_steps += 1
        # stop events inside the step: cut the step there
        x_cut, k_ev, new_side = _first_switch(y, h, Q, rows, lower, upper, band, side)
        if k_ev < 0:
            x_cut = 1.0
        if m == store_y.shape[0]:
            store_t, store_y, store_q = _grow_store(store_t, store_y, store_q, m)
        _store_step(store_t, store_y, store_q, m, t, y, h, Q, x_cut)
        t_next = store_t[m + 1]
        if k_ev < 0 and t + h >= t_end:
            t_next = t_end
            store_t[m + 1] = t_end
        h_cut = t_next - t
        while j_out < n_out and t_out[j_out] <= t_next:
            x = (t_out[j_out] - t) / h_cut
            for i in range(n):
                y_out[j_out, i] = _poly_value(store_y[m], h_cut, store_q[m], x, i)
            j_out += 1
        m += 1
        if k_ev >= 0:
            for i in range(n):
                y[i] = _poly_value(store_y[m - 1], h_cut, store_q[m - 1], 1.0, i)
            side[k_ev] = new_side
            set_stops(q, side, q_mode)
            switches += 1
            new_phase = True
        else:
            for i in range(n):
                y[i] = y_new[i]
            if not stiff:
                for i in range(n):
                    K[0, i] = K[6, i]
                if stiff_hits >= _STIFF_HITS:   # stability-limited: Radau until the next event
                    stiff = True
                    stiff_hits = 0
                    finite_difference_jacobian(rhs, t_next, y, K[0], p, q_mode, rtol, atol, jac,
                                               tmp, f_work)
                    nfev += n
                    current_jac = True
                    lu_valid = False
                    have_poly = False
                    h_abs_old = -1.0
                    error_norm_old = -1.0
            else:
                rhs(t_next, y, p, q_mode, K[0])
                nfev += 1
                if recompute_jac:
                    finite_difference_jacobian(rhs, t_next, y, K[0], p, q_mode, rtol, atol,
                                               jac, tmp, f_work)
                    nfev += n
                    current_jac = True
                else:
                    current_jac = False
                have_poly = True
            h = min(h_next, max_step)
        t = t_next
        for i in range(n):
            if not math.isfinite(y[i]):
                status = STATUS_NOT_FINITE
        if status != STATUS_OK:
            break
    while j_out < n_out and status == STATUS_OK:   # t_end reached by round-off
        y_out[j_out] = y
        j_out += 1
    return (y_out, store_t[: m + 1], store_y[:m], store_q[:m], status, nfev, stiff_steps,
            switches)


for _fn in (lu_factor, lu_solve, finite_difference_jacobian, _rms, _radau_newton,
            _predict_factor, _stop_state, _first_switch, solve_with_stops):
    jitable(_fn)
