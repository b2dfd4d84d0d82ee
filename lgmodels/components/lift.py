"""Lift on the sprung mass of a drop test or landing, as a fraction of a weight."""

from __future__ import annotations

from dataclasses import dataclass

from lgmodels.laws.lift import decelerating_lift_factor, dumped_lift_fraction
from lgmodels.validation import require_in_range, require_non_negative, require_positive

__all__ = ["Lift", "lift_fraction_scalar"]


def lift_fraction_scalar(t, ratio, dump_ratio, dump_delay, dump_time, dumped,
                         touchdown_speed, deceleration):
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
    touchdown_speed : float [m/s]  forward speed at touchdown (0.0: the lift does not fall
                              with the speed)
    deceleration : float [m/s^2]   constant deceleration of the landing run
    """
    base = dumped_lift_fraction(t, ratio, dump_ratio, dump_delay, dump_time) if dumped \
        else ratio
    if touchdown_speed > 0.0:
        return base * decelerating_lift_factor(t, touchdown_speed, deceleration)
    return base


@dataclass(frozen=True)
class Lift:
    """Lift as a fraction of a supported weight, optionally dumped after touchdown.

    ``ratio`` holds until ``dump_delay`` after touchdown, then falls linearly
    to ``dump_ratio`` over ``dump_time`` (:func:`lgmodels.laws.lift.dumped_lift_fraction`;
    ``dump_ratio = None``: no lift dumping). With a ``touchdown_speed`` the
    aircraft also decelerates on the runway at ``deceleration`` and the lift
    falls with the square of its speed (:func:`lgmodels.laws.lift.decelerating_lift_factor`;
    ``touchdown_speed = None``, the default: the speed is not modelled).

    Parameters
    ----------
    ratio : float [-]               ``L/W`` at touchdown
    dump_ratio : float or None [-]  ``L/W`` after the ground spoilers deploy
    dump_delay : float [s]          delay of the spoiler deployment after touchdown
    dump_time : float [s]           duration of the lift decay
    touchdown_speed : float or None [m/s]  forward speed at touchdown
    deceleration : float [m/s^2]    constant deceleration of the landing run
    """

    ratio: float = 0.0
    dump_ratio: float | None = None
    dump_delay: float = 0.0
    dump_time: float = 0.5
    touchdown_speed: float | None = None
    deceleration: float = 0.0

    def __post_init__(self):
        require_in_range("ratio", self.ratio, "-", 0.0, 1.5)
        if self.dump_ratio is not None:
            require_in_range("dump_ratio", self.dump_ratio, "-", 0.0, 1.5)
        require_non_negative("dump_delay", self.dump_delay, "s")
        require_positive("dump_time", self.dump_time, "s")
        if self.touchdown_speed is not None:
            require_positive("touchdown_speed", self.touchdown_speed, "m/s")
        require_non_negative("deceleration", self.deceleration, "m/s^2")

    def fraction(self, t):
        """``L/W`` [-] at time ``t`` after touchdown.

        t : float or array [s]
        """
        if self.dump_ratio is None:
            base = self.ratio + 0.0 * t
        else:
            base = dumped_lift_fraction(t, self.ratio, self.dump_ratio, self.dump_delay,
                                        self.dump_time)
        if self.touchdown_speed is None:
            return base
        return base * decelerating_lift_factor(t, self.touchdown_speed, self.deceleration)

    def scalar_fraction(self):
        """A float-only ``t [s] -> L/W [-]`` for an integrator's right-hand side (same law)."""
        q = self.kernel_params()
        return lambda t: lift_fraction_scalar(t, *q)

    def kernel_params(self) -> tuple:
        """Parameters of :func:`lift_fraction_scalar` (floats)."""
        dumped = self.dump_ratio is not None
        return (float(self.ratio), float(self.dump_ratio) if dumped else 0.0,
                float(self.dump_delay), float(self.dump_time), 1.0 if dumped else 0.0,
                float(self.touchdown_speed or 0.0), float(self.deceleration))
