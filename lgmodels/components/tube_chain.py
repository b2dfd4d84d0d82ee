"""A cross tube of a skid gear as a chain of rigid segments joined by elasto-plastic hinges."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from lgmodels.components.tube import HingeLaw
from lgmodels.validation import require_positive

__all__ = ["TubeChain"]


@dataclass(frozen=True)
class TubeChain:
    """A tube as a polyline of nodes [m] joined by elasto-plastic hinges at interior nodes.

    Parameters
    ----------
    name : str
    nodes : (n, 2) array [m]  node positions at rest (front view: x lateral, y up)
    hinge : HingeLaw  the law of every interior node's hinge (the same along the tube)
    mass_per_length : float [kg/m]
    pins : tuple of int [-]  node indices pinned to the fuselage (moment-free)
    probes : dict of str to int [-]  hinges (node indices) whose moments are reported
    sliders : tuple of int [-]  node indices held vertically but free to slide along the tube
        (paper 001's forward clamps: no reaction along the tube axis)
    """

    name: str
    nodes: np.ndarray
    hinge: HingeLaw
    mass_per_length: float
    pins: tuple
    probes: dict
    sliders: tuple = field(default=())

    def __post_init__(self):
        require_positive("mass_per_length", self.mass_per_length, "kg/m")
        n = len(self.nodes)
        if n < 3:
            raise ValueError(f"nodes: {n} [-] given, a chain needs at least 3 (one hinge)")
        for what, idx in (("pins", self.pins), ("sliders", self.sliders),
                          ("probes", tuple(self.probes.values()))):
            bad = [i for i in idx if not 0 <= i < n]
            if bad:
                raise ValueError(f"{what} = {bad!r} [-]: node indices must be in 0..{n - 1}")
        bad = [k for k, i in self.probes.items() if not 0 < i < n - 1]
        if bad:
            raise ValueError(f"probes {bad!r}: a probe must be an interior node (a hinge)")

    @property
    def segment_lengths(self) -> np.ndarray:
        """Length of each segment [m]."""
        return np.hypot(*np.diff(np.asarray(self.nodes, float), axis=0).T)

    @property
    def mass(self) -> float:
        """Mass of the whole tube [kg]."""
        return float(self.mass_per_length * np.sum(self.segment_lengths))
