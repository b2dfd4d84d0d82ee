"""Test-data processing utilities: zero-phase Butterworth filtering and velocity by integration.

Paper 000's processing of its crash-test accelerations: a third-order
Butterworth low-pass at 60 Hz run forward and backward (no phase shift), and
vertical velocity obtained by integrating acceleration.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import cumulative_trapezoid
from scipy.signal import butter, sosfiltfilt

from lgmodels.validation import require_positive

__all__ = ["butterworth_filtfilt", "velocity_from_acceleration"]


def butterworth_filtfilt(signal, sample_rate: float, cutoff: float = 60.0, order: int = 3):
    """Zero-phase Butterworth low-pass of ``signal`` sampled at ``sample_rate`` [Hz].

    Parameters
    ----------
    signal : array [``signal``] samples in any unit (the result keeps it); sample_rate : float [Hz]
    cutoff : float [Hz] (default 60, paper 000); order : int [-] filter order of each pass (default 3)

    Raises
    ------
    ValueError  if the cutoff is not below the Nyquist frequency
    """
    require_positive("sample_rate", sample_rate, "Hz")
    require_positive("cutoff", cutoff, "Hz")
    if cutoff >= sample_rate / 2:
        raise ValueError(f"cutoff = {cutoff!r} [Hz] must be below the Nyquist frequency "
                         f"{sample_rate / 2!r} [Hz]")
    sos = butter(order, cutoff, btype="low", fs=sample_rate, output="sos")
    return sosfiltfilt(sos, np.asarray(signal, dtype=float))


def velocity_from_acceleration(time, acceleration, v0: float = 0.0):
    """Velocity [m/s] by trapezoidal integration of ``acceleration`` [m/s^2] from ``v0``.

    Parameters
    ----------
    time : array [s]; acceleration : array [m/s^2]; v0 : float [m/s] velocity at ``time[0]``
    """
    return v0 + cumulative_trapezoid(acceleration, time, initial=0.0)
