"""The trailing-arm geometry's checks and kinematics, each built inside its test (a
module-level geometry is built before mutation testing switches a mutant on)."""

import math

import pytest

from lgmodels.components.trailing_arm import TrailingArmGeometry

#: paper 002's lever (notebook 002): 0.55 m, -45 deg, pin at 0.37 m, top (-0.1, 0.6) m
ARGS = dict(lever_length=0.55, lever_angle=math.radians(-45), strut_lever_point=0.37,
            strut_top=(-0.1, 0.6), wheel_radius=0.36)


def geo(**kw):
    return TrailingArmGeometry(**{**ARGS, **kw})


def test_axle_pin_and_motion_ratio_by_hand():
    """At phi = -30 deg: axle (0.55 cos, 0.55 sin), pin (0.37 cos, 0.37 sin); the motion
    ratio at that angle (not at touchdown) from a central difference of the strut length."""
    g, phi, h = geo(), math.radians(-30), 1e-6
    assert g.axle(phi) == pytest.approx((0.55 * math.cos(phi), 0.55 * math.sin(phi)),
                                        rel=1e-15)
    assert g.strut_pin(phi) == pytest.approx((0.37 * math.cos(phi), 0.37 * math.sin(phi)),
                                             rel=1e-15)
    ds = -(g.strut_length(phi + h) - g.strut_length(phi - h))
    dy = 0.55 * (math.sin(phi + h) - math.sin(phi - h))
    assert g.motion_ratio(phi) == pytest.approx(ds / dy, rel=1e-7)
    assert g.motion_ratio(phi) != pytest.approx(g.motion_ratio(), rel=1e-3)


@pytest.mark.parametrize("kw,match", [
    ({"lever_angle": -math.pi / 2}, r"^lever_angle = -1.57\d* \[rad\]"),
    ({"lever_angle": math.pi / 2}, r"^lever_angle = 1.57\d* \[rad\]"),
    ({"lever_angle": -2.0}, r"^lever_angle = -2.0 \[rad\]"),
    ({"lever_angle": 2.0}, r"^lever_angle = 2.0 \[rad\]"),
    ({"strut_lever_point": 0.0}, r"^strut_lever_point = 0.0 \[m\]"),
    ({"strut_lever_point": 0.6}, r"^strut_lever_point = 0.6 \[m\]"),
    ({"wheel_radius": 0.0}, r"^wheel_radius = 0.0 \[m\] must be > 0"),
    ({"wheel_radius": 1.15}, r"^wheel_radius = 1.15 \[m\] does not fit the linkage"),
    ({"strut_top": (0.37 * math.cos(-0.5) + 5e-4, 0.37 * math.sin(-0.5)), "lever_angle": -0.5},
     r"^strut_top and the strut's lever pin coincide: the strut has no length"),
])
def test_bad_geometry_is_named(kw, match):
    with pytest.raises(ValueError, match=match):
        geo(**kw)


def test_a_strut_through_the_pivot_cannot_hold_the_lever():
    """Upper pin on the lever's own line, beyond the pin: the strut length does not change
    with the lever angle to first order (dl/dphi = 0)."""
    phi = -0.5
    top = (1.0 * math.cos(phi), 1.0 * math.sin(phi))
    with pytest.raises(ValueError, match=r"^the strut line passes through the lever pivot: "
                                         r"the strut cannot resist lever rotation"):
        geo(lever_angle=phi, strut_top=top)


def test_geometry_accepts_the_ends_of_its_ranges():
    """Valid: a lever nearly horizontal or steep (inside +-90 deg), the strut pin at the
    axle, a strut 2 mm long, a wheel just inside the linkage's height (L + |top_y|)."""
    assert geo(lever_angle=-1.5).lever_angle == -1.5
    assert geo(lever_angle=1.2).lever_angle == 1.2
    assert geo(lever_angle=math.radians(-10), strut_top=(-0.1, 0.6)).lever_angle < 0
    assert geo(strut_lever_point=0.55).strut_lever_point == 0.55
    phi = -0.5
    short = geo(lever_angle=phi, strut_top=(0.37 * math.cos(phi) - 2e-3 * math.sin(phi),
                                            0.37 * math.sin(phi) + 2e-3 * math.cos(phi)))
    assert short.strut_length(phi) == pytest.approx(2e-3, rel=1e-9)
    assert geo(wheel_radius=1.149).wheel_radius == 1.149


def test_scalar_strut_kinematics_equal_the_array_forms_at_random_angles():
    """The reference's float kinematics are strut_length and dl_dphi, not a copy that can drift."""
    import numpy as np

    g = geo()
    kinematics = g.scalar_strut_kinematics()
    for phi in np.random.default_rng(3).uniform(-1.2, 0.6, 50):
        length, dl = kinematics(float(phi))
        assert length == pytest.approx(float(g.strut_length(phi)), rel=1e-14)
        assert dl == pytest.approx(float(g.dl_dphi(phi)), rel=1e-12, abs=1e-15)
