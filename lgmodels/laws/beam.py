"""Tube bending laws: section properties, elasto-plastic moment-curvature, bilinear hinges."""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

__all__ = ["tube_section", "plastic_moment", "ramberg_osgood_strain", "ramberg_osgood_stress",
           "ramberg_osgood_stresses", "moment_curvature", "bilinear_fit", "hinge_return_map"]


def tube_section(outer_diameter, inner_diameter):
    """Area [m^2], second moment [m^4] and elastic section modulus [m^3] of a tube.

    Parameters
    ----------
    outer_diameter, inner_diameter : float [m]
    """
    do, di = outer_diameter, inner_diameter
    area = math.pi / 4 * (do**2 - di**2)
    inertia = math.pi / 64 * (do**4 - di**4)
    return area, inertia, inertia / (do / 2)


def plastic_moment(outer_diameter, inner_diameter, yield_stress):
    """Fully plastic moment of a tube, ``Mp = σy (D^3 - d^3) / 6`` [N m].

    Parameters
    ----------
    outer_diameter, inner_diameter : float [m]
    yield_stress : float [Pa]
    """
    return yield_stress * (outer_diameter**3 - inner_diameter**3) / 6.0


def ramberg_osgood_strain(stress, modulus, sigma_02, exponent):
    """Strain of ``ε = σ/E + 0.002 (σ/σ0.2)^n`` (Ramberg-Osgood, 0.2 % offset) [-].

    Parameters
    ----------
    stress : float or array [Pa]
    modulus : float [Pa]; sigma_02 : float [Pa]  0.2 % proof stress; exponent : float [-]
    """
    return stress / modulus + 0.002 * np.sign(stress) * np.abs(stress / sigma_02) ** exponent


def ramberg_osgood_stress(strain, modulus, sigma_02, exponent, ultimate):
    """Inverse of :func:`ramberg_osgood_strain`, capped at the ultimate stress [Pa].

    Parameters
    ----------
    strain : float [-]
    modulus : float [Pa]; sigma_02 : float [Pa]  0.2 % proof stress; exponent : float [-]
    ultimate : float [Pa]
    """
    strain = float(strain)
    if strain == 0.0:
        return 0.0
    s = math.copysign(1.0, strain)
    e = abs(strain)
    if ramberg_osgood_strain(ultimate, modulus, sigma_02, exponent) <= e:
        return s * ultimate
    return s * brentq(lambda sig: ramberg_osgood_strain(sig, modulus, sigma_02, exponent) - e,
                      0.0, ultimate, xtol=1e-3)


def ramberg_osgood_stresses(strain, modulus, sigma_02, exponent, ultimate):
    """:func:`ramberg_osgood_stress` on an array of strains at once [Pa].

    The same root of :func:`ramberg_osgood_strain` (capped at the ultimate
    stress), found by Newton's method from ``σ = E |ε|``: the strain is convex
    and increasing in the stress for ``σ > 0``, so the iterates fall
    monotonically onto the root from above and never leave ``[0, σu]``.

    Parameters
    ----------
    strain : array [-]; modulus : float [Pa]; sigma_02 : float [Pa]; exponent : float [-]
    ultimate : float [Pa]

    Returns
    -------
    array [Pa]  same shape as ``strain``
    """
    strain = np.asarray(strain, dtype=float)
    e = np.abs(strain)
    capped = ramberg_osgood_strain(ultimate, modulus, sigma_02, exponent) <= e
    sig = np.minimum(modulus * e, ultimate)
    for _ in range(60):
        ratio = (sig / sigma_02) ** exponent
        gap = sig / modulus + 0.002 * ratio - e
        slope = 1.0 / modulus + 0.002 * exponent * ratio / np.maximum(sig, 1e-300)
        step = gap / slope
        sig = sig - step
        if np.all(np.abs(step) <= 1e-9 * sigma_02):
            break
    sig = np.where(capped, ultimate, np.maximum(sig, 0.0))
    return np.copysign(sig, strain) * (strain != 0.0)


def moment_curvature(curvature, outer_diameter, inner_diameter, modulus, sigma_02, exponent,
                     ultimate, rings: int = 24, points: int = 48):
    """Bending moment [N m] of a tube at ``curvature`` [1/m] by integrating the stress-strain curve.

    Plane sections, strain ``ε = κ y``; the stress from the Ramberg-Osgood
    curve is integrated over the annulus (``rings`` radial x ``points``
    circumferential Gauss-Legendre / midpoint cells). This is the moment that
    Cozzone's method approximates from the same curve (paper 001, ref. 8).
    ``curvature`` may be an array: one moment per curvature (every cell of
    every curvature is solved in one vectorised call).

    Parameters
    ----------
    curvature : float or array [1/m]
    outer_diameter, inner_diameter : float [m]
    modulus : float [Pa]; sigma_02 : float [Pa]  0.2 % proof stress; exponent : float [-]
    ultimate : float [Pa]
    rings, points : int [-]  integration cells across and around the wall
    """
    ro, ri = outer_diameter / 2, inner_diameter / 2
    r_nodes, r_w = np.polynomial.legendre.leggauss(rings)
    r = 0.5 * (ro - ri) * r_nodes + 0.5 * (ro + ri)
    wr = 0.5 * (ro - ri) * r_w
    phi = (np.arange(points) + 0.5) * 2 * math.pi / points
    y = r[:, None] * np.sin(phi)[None, :]                     # (rings, points)
    kap = np.atleast_1d(np.asarray(curvature, dtype=float))
    sig = ramberg_osgood_stresses(kap[:, None, None] * y[None], modulus, sigma_02, exponent,
                                  ultimate)
    # ring by ring, as the cell weights r_k w_k (2 pi / points) say
    m = np.sum(np.sum(sig * y[None], axis=2) * (r * wr)[None, :], axis=1) * (2 * math.pi / points)
    return float(m[0]) if np.ndim(curvature) == 0 else m


def bilinear_fit(outer_diameter, inner_diameter, modulus, sigma_02, exponent, ultimate,
                 yield_factor: float = 1.03, strain_range: float = 0.02):
    """Bilinear moment-curvature law identified the paper-001 way.

    The yield point is where the outer-fibre stress is ``yield_factor`` (3 %)
    above the 0.2 % yield strength; the plastic branch is the least-squares line
    through it fitted to :func:`moment_curvature` up to an outer-fibre strain of
    ``strain_range``.

    Parameters
    ----------
    outer_diameter, inner_diameter : float [m]
    modulus : float [Pa]; sigma_02 : float [Pa]  0.2 % proof stress; exponent : float [-]
    ultimate : float [Pa]
    yield_factor : float [-]  outer-fibre stress at the yield point over ``sigma_02``
    strain_range : float [-]  outer-fibre strain up to which the plastic branch is fitted

    Returns
    -------
    dict  ``EI`` [N m^2], ``yield_moment`` [N m], ``yield_curvature`` [1/m],
          ``plastic_slope`` [N m^2] (dM/dκ after yield)
    """
    _, inertia, _ = tube_section(outer_diameter, inner_diameter)
    ei = modulus * inertia
    c = outer_diameter / 2
    sig_y = yield_factor * sigma_02
    kappa_y = ramberg_osgood_strain(sig_y, modulus, sigma_02, exponent) / c
    m_y = moment_curvature(kappa_y, outer_diameter, inner_diameter, modulus, sigma_02,
                           exponent, ultimate)
    kappas = np.linspace(kappa_y, strain_range / c, 12)[1:]
    moms = moment_curvature(kappas, outer_diameter, inner_diameter, modulus, sigma_02,
                            exponent, ultimate)
    dk = kappas - kappa_y
    slope = float(np.sum(dk * (moms - m_y)) / np.sum(dk * dk))
    return {"EI": ei, "yield_moment": m_y, "yield_curvature": kappa_y,
            "secant_stiffness": m_y / kappa_y, "plastic_slope": slope}


def hinge_return_map(theta, theta_p, accumulated, k_elastic, m_yield, hardening):
    """Moment of elasto-plastic hinges with linear isotropic hardening (return mapping).

    Trial ``M = k (θ - θp)``; if ``|M| > My + H ᾱ`` the plastic rotation grows
    by ``Δθp = sign(M) (|M| - My - H ᾱ) / (k + H)`` so the moment returns to
    the (hardened) yield surface, ``H`` the plastic hardening modulus (Simo and
    Hughes, *Computational Inelasticity*, 1998, Box 1.4, the 1D return map).
    Unloading is elastic, so no energy is created on rebound. This is the
    bilinear cross-tube law of paper 001 (sec. 2) in incremental form.

    Vectorised: every argument is a float or an array of one shape (one entry
    per hinge), so a whole tube chain is updated in one call.

    Parameters
    ----------
    theta : float or array [rad]        hinge rotation from rest
    theta_p : float or array [rad]      plastic rotation before the step
    accumulated : float or array [rad]  accumulated plastic rotation ``ᾱ`` before the step
    k_elastic : float or array [N m/rad]; m_yield : float or array [N m]
    hardening : float or array [N m/rad]

    Returns
    -------
    (moment [N m], theta_p [rad], accumulated [rad], plastic_increment [rad])
    """
    m_trial = k_elastic * (theta - theta_p)
    excess = np.abs(m_trial) - (m_yield + hardening * accumulated)
    d = np.maximum(excess, 0.0) / (k_elastic + hardening)
    # copysign: the increment has the sign of the trial moment (d = 0 when elastic)
    increment = np.copysign(d, m_trial)
    theta_p = theta_p + increment
    return k_elastic * (theta - theta_p), theta_p, accumulated + d, increment
