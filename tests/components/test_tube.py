"""Cross tubes: section moments by hand, the hinge from the bilinear law.

Tolerances ``rel=1e-12``: hand values of the same arithmetic in another order.
"""

import math
import re

import pytest

from lgmodels.components.tube import Material, Tube

D, DI = 0.065, 0.055


@pytest.fixture(scope="module")
def tube():
    return Tube(D, DI, Material.al7075_t6())


def test_section_moments_hand_values(tube):
    # hollow circle (Roark, Table A.1): A = π (D² - d²)/4, I = π (D⁴ - d⁴)/64, Z = I/(D/2);
    # fully plastic Mp = σ (D³ - d³)/6 (two half-annuli at ±σ about the centroid)
    area, inertia, z = tube.section
    assert area == pytest.approx(math.pi * (D**2 - DI**2) / 4, rel=1e-12)
    assert inertia == pytest.approx(math.pi * (D**4 - DI**4) / 64, rel=1e-12)
    assert tube.first_yield_moment == pytest.approx(
        503e6 * math.pi * (D**4 - DI**4) / (32 * D), rel=1e-12)
    assert tube.plastic_moment == pytest.approx(503e6 * (D**3 - DI**3) / 6, rel=1e-12)


def test_tube_hinge_from_the_bilinear_law(tube):
    b = tube.bilinear()
    h1, h2 = tube.hinge(0.1), tube.hinge(0.2)
    assert h1.stiffness == pytest.approx(b["secant_stiffness"] / 0.1, rel=1e-12)
    assert h1.stiffness == pytest.approx(2 * h2.stiffness, rel=1e-12)
    assert h1.yield_moment == b["yield_moment"] == h2.yield_moment
    # the return map's tangent after yield is k H / (k + H) (elastic and hardening springs in
    # series); it must equal the bilinear law's plastic slope over the hinge length
    k, hh = h1.stiffness, h1.hardening
    assert k * hh / (k + hh) == pytest.approx(b["plastic_slope"] / 0.1, rel=1e-12)
    # the yield point (outer fibre 3 % past σ0.2, the core still elastic) lies between first
    # yield σ0.2 Z and the fully plastic moment: 6.6 < 8.1 < 9.1 kN m for this tube
    assert tube.first_yield_moment < h1.yield_moment < tube.plastic_moment


def test_hinge_length_must_be_positive(tube):
    with pytest.raises(ValueError, match=r"length = 0.0 \[m\]"):
        tube.hinge(0.0)


@pytest.mark.parametrize("kw,match", [
    ({"outer_diameter": 0.05, "inner_diameter": 0.06}, r"inner_diameter = 0.06 \[m\] must be below"),
    ({"outer_diameter": 0.05, "inner_diameter": 0.05}, r"inner_diameter = 0.05 \[m\] must be below"),
    ({"outer_diameter": 0.0, "inner_diameter": 0.01}, r"outer_diameter = 0.0 \[m\]"),
    ({"outer_diameter": 0.05, "inner_diameter": 0.0}, r"inner_diameter = 0.0 \[m\]"),
])
def test_bad_tubes(kw, match):
    with pytest.raises(ValueError, match=match):
        Tube(material=Material.al7075_t6(), **kw)


def test_material_values_and_errors():
    m = Material.al7075_t6()
    assert (m.modulus, m.sigma_02, m.ultimate, m.exponent, m.density) == (
        71.7e9, 503e6, 572e6, 16.0, 2810.0)
    with pytest.raises(ValueError, match=r"sigma_02 = 600000000.0 \[Pa\] must be below ultimate"):
        Material(71.7e9, 600e6, 572e6, 16.0, 2810.0)
    with pytest.raises(ValueError, match=r"sigma_02 = 572000000.0 \[Pa\] must be below ultimate"):
        Material(71.7e9, 572e6, 572e6, 16.0, 2810.0)
    with pytest.raises(ValueError, match=r"density = 0.0 \[kg/m\^3\]"):
        Material(71.7e9, 503e6, 572e6, 16.0, 0.0)


@pytest.mark.parametrize("field,unit", [("modulus", "Pa"), ("sigma_02", "Pa"),
                                        ("ultimate", "Pa"), ("exponent", "-"),
                                        ("density", "kg/m^3")])
def test_material_names_a_non_positive_input(field, unit):
    kw = dict(modulus=71.7e9, sigma_02=503e6, ultimate=572e6, exponent=16.0, density=2810.0)
    with pytest.raises(ValueError, match=rf"^{field} = 0.0 \[{re.escape(unit)}\] must be > 0$"):
        Material(**{**kw, field: 0.0})
