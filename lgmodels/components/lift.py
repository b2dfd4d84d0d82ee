"""Lift on the sprung mass of a drop test or landing, as a fraction of a weight."""

from __future__ import annotations

from dataclasses import dataclass

from lgmodels.laws.lift import dumped_lift_fraction
from lgmodels.validation import require_in_range, require_non_negative, require_positive

__all__ = ["Lift", "lift_fraction_scalar"]


def lift_fraction_scalar(t, ratio, dump_ratio, dump_delay, dump_time, dumped):
    """``L/W`` [-] at ``t`` on floats (:meth:`Lift.fraction`).

    Plain float code shared by the Python and compiled right-hand sides; the
    arguments after ``t`` are :meth:`Lift.kernel_params`.

    Parameters
    ----------
    t : float [s]             time after touchdown
    ratio : float [-]         ``L/W`` at touchdown
    dump_ratio : float [-]    ``L/W`` after the ground spoilers deploy
    dump_delay : float [s]    delay of the spoiler deployment after touchdown
    dump_time : float [s]     duration of the lift decay
    dumped : float [-]        1.0 if the lift is dumped, 0.0 for a constant ``ratio``
    """
    if dumped:
        return dumped_lift_fraction(t, ratio, dump_ratio, dump_delay, dump_time)
    return ratio


@dataclass(frozen=True)
class Lift:
    """Lift as a fraction of a supported weight, optionally dumped after touchdown.

    ``ratio`` holds until ``dump_delay`` after touchdown, then falls linearly
    to ``dump_ratio`` over ``dump_time`` (:func:`lgmodels.laws.lift.dumped_lift_fraction`;
    ``dump_ratio = None``: no lift dumping).

    Parameters
    ----------
    ratio : float [-]               ``L/W`` at touchdown
    dump_ratio : float or None [-]  ``L/W`` after the ground spoilers deploy
    dump_delay : float [s]          delay of the spoiler deployment after touchdown
    dump_time : float [s]           duration of the lift decay
    """

    ratio: float = 0.0
    dump_ratio: float | None = None
    dump_delay: float = 0.0
    dump_time: float = 0.5

    def __post_init__(self):
        require_in_range("ratio", self.ratio, "-", 0.0, 1.5)
        if self.dump_ratio is not None:
            require_in_range("dump_ratio", self.dump_ratio, "-", 0.0, 1.5)
        require_non_negative("dump_delay", self.dump_delay, "s")
        require_positive("dump_time", self.dump_time, "s")

    def fraction(self, t):
        """``L/W`` [-] at time ``t`` after touchdown.

        t : float or array [s]
        """
        if self.dump_ratio is None:
            return self.ratio + 0.0 * t
        return dumped_lift_fraction(t, self.ratio, self.dump_ratio, self.dump_delay,
                                    self.dump_time)

    def scalar_fraction(self):
        """A float-only ``t [s] -> L/W [-]`` for an integrator's right-hand side (same law)."""
        q = self.kernel_params()
        return lambda t: lift_fraction_scalar(t, *q)

    def kernel_params(self) -> tuple:
        """Parameters of :func:`lift_fraction_scalar` (floats)."""
        dumped = self.dump_ratio is not None
        return (float(self.ratio), float(self.dump_ratio) if dumped else 0.0,
                float(self.dump_delay), float(self.dump_time), 1.0 if dumped else 0.0)
