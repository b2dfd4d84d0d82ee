"""Cross tubes of skid gears: material, section and the bilinear elasto-plastic hinge law."""

from __future__ import annotations

from dataclasses import dataclass

from lgmodels.laws.beam import bilinear_fit, plastic_moment, tube_section
from lgmodels.validation import require_positive

__all__ = ["Material", "Tube", "HingeLaw"]


@dataclass(frozen=True)
class Material:
    """An aluminium alloy.

    Parameters
    ----------
    modulus : float [Pa]  Young's modulus ``E``
    sigma_02 : float [Pa]  0.2 % yield strength
    ultimate : float [Pa]  ultimate strength
    exponent : float [-]  Ramberg-Osgood ``n``
    density : float [kg/m^3]
    """

    modulus: float
    sigma_02: float
    ultimate: float
    exponent: float
    density: float

    def __post_init__(self):
        for name, unit in (("modulus", "Pa"), ("sigma_02", "Pa"), ("ultimate", "Pa"),
                           ("exponent", "-"), ("density", "kg/m^3")):
            require_positive(name, getattr(self, name), unit)
        if self.sigma_02 >= self.ultimate:
            raise ValueError(f"sigma_02 = {self.sigma_02!r} [Pa] must be below ultimate = "
                             f"{self.ultimate!r} [Pa]")

    @classmethod
    def al7075_t6(cls) -> "Material":
        """7075-T6 (MMPDS typical: E 71.7 GPa, Fty 503 MPa, Ftu 572 MPa, n = 16)."""
        return cls(71.7e9, 503e6, 572e6, 16.0, 2810.0)


@dataclass(frozen=True)
class Tube:
    """A circular tube of one material.

    Parameters
    ----------
    outer_diameter : float [m]; inner_diameter : float [m]; material : Material
    """

    outer_diameter: float
    inner_diameter: float
    material: Material

    def __post_init__(self):
        require_positive("outer_diameter", self.outer_diameter, "m")
        require_positive("inner_diameter", self.inner_diameter, "m")
        if self.inner_diameter >= self.outer_diameter:
            raise ValueError(f"inner_diameter = {self.inner_diameter!r} [m] must be below "
                             f"outer_diameter = {self.outer_diameter!r} [m]")

    @property
    def section(self):
        """Area [m^2], second moment [m^4], elastic section modulus [m^3]."""
        return tube_section(self.outer_diameter, self.inner_diameter)

    @property
    def first_yield_moment(self) -> float:
        """Moment at 0.2 % yield in the outer fibre, ``σ0.2 Z`` [N m]."""
        return self.material.sigma_02 * self.section[2]

    @property
    def plastic_moment(self) -> float:
        """Fully plastic moment ``σ0.2 (D^3 - d^3)/6`` [N m]."""
        return plastic_moment(self.outer_diameter, self.inner_diameter, self.material.sigma_02)

    def bilinear(self) -> dict:
        """Bilinear moment-curvature law (yield 3 % above σ0.2 in the outer fibre)."""
        m = self.material
        return bilinear_fit(self.outer_diameter, self.inner_diameter, m.modulus, m.sigma_02,
                            m.exponent, m.ultimate)

    def hinge(self, length: float) -> "HingeLaw":
        """The hinge that stands for ``length`` [m] of this tube: ``k = (M/κ)/ℓ``, ``My``, ``H``."""
        require_positive("length", length, "m")
        b = self.bilinear()
        k = b["secant_stiffness"] / length
        k_p = b["plastic_slope"] / length
        hardening = k * k_p / (k - k_p)        # plastic modulus of the return map
        return HingeLaw(k, b["yield_moment"], hardening)


@dataclass(frozen=True)
class HingeLaw:
    """Rotational elasto-plastic hinge (the law of :func:`lgmodels.laws.beam.hinge_return_map`).

    Parameters
    ----------
    stiffness : float [N m/rad]; yield_moment : float [N m]
    hardening : float [N m/rad]  plastic hardening modulus
    """

    stiffness: float
    yield_moment: float
    hardening: float
