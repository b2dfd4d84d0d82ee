"""Pieces shared by the simulation results: the result protocol, peaks, events, the energy audit.

Every simulation returns an object satisfying :class:`SimulationResult`
(python-control's ``TimeResponseData`` is the model): its time series as a
DataFrame with unit-suffixed columns, named peaks, events, an energy audit and
a figure. Peak and event code lives here, once.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

__all__ = ["Event", "Peak", "EnergyAudit", "SimulationResult", "peak_of"]


@dataclass(frozen=True)
class Peak:
    """The largest value of a series: ``value`` [``unit``] at ``time`` [s]."""

    name: str
    value: float
    time: float
    unit: str

    def __str__(self) -> str:
        return f"{self.name:<22s} {self.value:12.5g} {self.unit:<6s} at t = {self.time:.4f} s"


def peak_of(name: str, time, series, unit: str, *, absolute: bool = False,
            refine: bool = True) -> Peak:
    """The peak of ``series`` over ``time`` [s], refined between samples.

    The grid maximum is refined by the parabola through it and its two
    neighbours (exact for a smooth maximum to third order in the step), so the
    peak time is not quantised to the output step. A series with a jump at its
    maximum (a force that steps on at contact) is not smooth there: the parabola
    would overshoot the step, so pass ``refine=False`` for it.

    Parameters
    ----------
    name : str  what the peak is; time : array [s]; series : array [unit]
    unit : str  unit of ``series``
    absolute : bool  peak of ``|series|`` instead of ``series``
    refine : bool  refine between samples (smooth maxima only)
    """
    t = np.asarray(time, dtype=float)
    y = np.abs(np.asarray(series, dtype=float)) if absolute else np.asarray(series, dtype=float)
    if t.shape != y.shape or t.size == 0:
        raise ValueError(f"peak_of({name!r}): time and series must be equal, non-empty arrays")
    i = int(np.argmax(y))
    if refine and 0 < i < y.size - 1:
        t0, t1, t2 = t[i - 1:i + 2]
        y0, y1, y2 = y[i - 1:i + 2]
        denom = (t0 - t1) * (t0 - t2) * (t1 - t2)
        if denom != 0.0:
            a = (t2 * (y1 - y0) + t1 * (y0 - y2) + t0 * (y2 - y1)) / denom
            b = (t2**2 * (y0 - y1) + t1**2 * (y2 - y0) + t0**2 * (y1 - y2)) / denom
            if a < 0.0:
                tv = -b / (2.0 * a)
                if t0 <= tv <= t2:
                    c = y1 - a * t1**2 - b * t1
                    return Peak(name, float(max(y1, a * tv**2 + b * tv + c)), float(tv), unit)
    return Peak(name, float(y[i]), float(t[i]), unit)


@runtime_checkable
class SimulationResult(Protocol):
    """What every simulation returns."""

    time: np.ndarray

    @property
    def peaks(self) -> dict:
        """Named :class:`Peak` values of the run."""

    @property
    def events(self) -> list:
        """:class:`Event` list in time order (touchdown, bottoming, ...)."""

    @property
    def audit(self) -> "EnergyAudit":
        """The run's :class:`EnergyAudit`."""

    def to_dataframe(self):
        """Time series as a DataFrame with unit-suffixed columns (``stroke_m``, ``force_N``)."""

    def plot(self, *args, **kwargs):
        """A matplotlib figure of the run."""


@dataclass(frozen=True)
class Event:
    """Something that happened in a run: ``name`` at ``time`` [s] with a ``value`` in ``unit``."""

    name: str
    time: float
    value: float
    unit: str
    note: str = ""

    def __str__(self) -> str:
        extra = f" ({self.note})" if self.note else ""
        return f"{self.name:<16s} t = {self.time:8.4f} s   {self.value:12.5g} {self.unit}{extra}"


@dataclass(frozen=True)
class EnergyAudit:
    """Energy balance of a run; every term is a time series [J].

    ``input = kinetic0 + work_gravity + work_external`` must equal
    ``kinetic + stored + dissipated`` at every instant; ``residual`` is their
    difference and ``rel_error`` its largest magnitude over the largest input.
    """

    time: np.ndarray
    kinetic: np.ndarray
    work_gravity: np.ndarray
    work_external: np.ndarray
    stored: dict
    dissipated: dict

    @property
    def energy_in(self) -> np.ndarray:
        """Energy put in up to each instant [J]."""
        return self.kinetic[0] + self.work_gravity + self.work_external

    @property
    def residual(self) -> np.ndarray:
        """``energy_in - (kinetic + stored + dissipated)`` [J]."""
        held = self.kinetic + sum(self.stored.values()) + sum(self.dissipated.values())
        return self.energy_in - held

    @property
    def reference(self) -> float:
        """Largest energy put in during the run [J] (the scale of ``rel_error``)."""
        return float(np.max(np.abs(self.energy_in)))

    @property
    def rel_error(self) -> float:
        """Largest ``|residual|`` over :attr:`reference` [-]."""
        return float(np.max(np.abs(self.residual)) / self.reference)

    def final(self) -> dict:
        """Each term at the end of the run [J]."""
        out = {"kinetic_J": float(self.kinetic[-1]),
               "input_J": float(self.energy_in[-1])}
        out.update({f"stored_{k}_J": float(v[-1]) for k, v in self.stored.items()})
        out.update({f"dissipated_{k}_J": float(v[-1]) for k, v in self.dissipated.items()})
        out["residual_J"] = float(self.residual[-1])
        return out

    def __str__(self) -> str:
        rows = [f"  {k:<26s} {v:14.1f} J" for k, v in self.final().items()]
        return "\n".join(["energy audit (end of run)"] + rows
                         + [f"  {'max |residual| / input':<26s} {self.rel_error:14.2e}"])
