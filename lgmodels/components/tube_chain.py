"""A cross tube of a skid gear as a chain of rigid segments joined by elasto-plastic hinges,
and the state of such hinges during a simulation (:class:`HingeSet`)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from lgmodels.components.tube import HingeLaw
from lgmodels.laws.beam import hinge_return_map
from lgmodels.validation import require_positive

__all__ = ["TubeChain", "HingeSet"]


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


@dataclass
class HingeSet:
    """State of a set of elasto-plastic hinges, one array entry per hinge (mutable).

    Hinge ``j`` joins the bodies in rows ``row_a[j]`` and ``row_b[j]`` of the
    state arrays; its rotation is ``θ = φ_b - φ_a - θ0`` [rad]. ``stiffness``
    [N m/rad], ``yield_moment`` [N m], ``hardening`` [N m/rad], ``damping``
    [N m s/rad]; ``theta_p``, ``accumulated`` [rad] and ``moment`` [N m, the
    elasto-plastic part] are the state.
    """

    row_a: np.ndarray
    row_b: np.ndarray
    theta0: np.ndarray
    stiffness: np.ndarray
    yield_moment: np.ndarray
    hardening: np.ndarray
    damping: np.ndarray
    theta_p: np.ndarray = field(init=False)
    accumulated: np.ndarray = field(init=False)
    moment: np.ndarray = field(init=False)

    def __post_init__(self):
        self.theta_p = np.zeros(len(self.row_a))
        self.accumulated = np.zeros(len(self.row_a))
        self.moment = np.zeros(len(self.row_a))

    @classmethod
    def from_rows(cls, rows: list) -> "HingeSet":
        """From ``(row_a, row_b, theta0 [rad], law: HingeLaw, damping [N m s/rad])`` tuples."""
        ra, rb, th, laws, c = zip(*rows)
        return cls(np.array(ra), np.array(rb), np.array(th, float),
                   np.array([h.stiffness for h in laws]), np.array([h.yield_moment for h in laws]),
                   np.array([h.hardening for h in laws]), np.array(c, float))

    def torques(self, angle: np.ndarray, omega: np.ndarray, torque: np.ndarray,
                dt: float) -> tuple[float, float]:
        """One step: update the plastic state and add each hinge's torque pair into ``torque``.

        ``angle`` [rad] and ``omega`` [rad/s] are indexed by row. Returns the
        step's plastic work [J] and hinge-damping work [J].
        """
        theta = angle[self.row_b] - angle[self.row_a] - self.theta0
        m_el, self.theta_p, self.accumulated, dtp = hinge_return_map(
            theta, self.theta_p, self.accumulated, self.stiffness, self.yield_moment,
            self.hardening)
        self.moment = m_el
        rate = omega[self.row_b] - omega[self.row_a]
        m_d = self.damping * rate
        m = m_el + m_d
        # b before a: a body is b of one hinge, then a of the next (the order of the
        # rounding is the chain's, hinge by hinge)
        torque[self.row_b] -= m
        torque[self.row_a] += m
        return float(m_el @ dtp), float(m_d @ rate) * dt

    def elastic_energy(self) -> float:
        """``Σ ½ k (θ - θp)²`` [J] at the last step (from the moments: ``M²/(2k)``)."""
        return float(np.sum(0.5 * self.moment * self.moment / self.stiffness))
