import numpy as np
import pytest

from lgmodels.components.tube import HingeLaw, Material, Tube
from lgmodels.components.tube_chain import HingeSet, TubeChain
from lgmodels.laws.beam import hinge_return_map

NODES = np.array([(-1.0, 0.0), (-0.5, 0.5), (0.0, 0.5), (0.5, 0.5), (1.0, 0.0)])


def test_tube_chain_mass_and_checks():
    tube = Tube(0.065, 0.055, Material.al7075_t6())
    t = TubeChain("rear", NODES, tube.hinge(0.5), 2.0, (2,), {"D": 2})
    assert t.mass == pytest.approx(2.0 * (2 * np.hypot(0.5, 0.5) + 1.0))
    with pytest.raises(ValueError, match=r"pins = \[7\] \[-\]"):
        TubeChain("rear", NODES, tube.hinge(0.5), 2.0, (7,), {})
    with pytest.raises(ValueError, match="interior node"):
        TubeChain("rear", NODES, tube.hinge(0.5), 2.0, (2,), {"end": 0})
    with pytest.raises(ValueError, match=r"mass_per_length = 0.0 \[kg/m\]"):
        TubeChain("rear", NODES, tube.hinge(0.5), 0.0, (2,), {})


def test_hinge_set_equals_the_scalar_law_hinge_by_hinge_on_random_states():
    """The vectorised step is the law applied hinge by hinge, to the last bit."""
    rng = np.random.default_rng(7)
    law = HingeLaw(2e5, 1.5e3, 3e4)
    n_bodies = 9
    rows = [(i, i + 1, 0.0, law, 40.0) for i in range(n_bodies - 1)]
    hs = HingeSet.from_rows(rows).bind(n_bodies)
    tp, acc = np.zeros(len(rows)), np.zeros(len(rows))
    for _ in range(30):
        state = rng.normal(0.0, 0.02, (n_bodies, 6))
        torque = np.full(n_bodies, np.nan)
        e_pl, e_hd = hs.torques(state, torque, 1e-5)
        expected = np.zeros(n_bodies)
        w_pl = 0.0
        for j, (a, b, _, h, c) in enumerate(rows):
            theta = float(state[b, 0] - state[a, 0])
            m, tp[j], acc[j], dtp = hinge_return_map(theta, float(tp[j]), float(acc[j]),
                                                     h.stiffness, h.yield_moment, h.hardening)
            w_pl += m * dtp
            mt = m + c * float(state[b, 5] - state[a, 5])
            expected[a] += mt
            expected[b] -= mt
        np.testing.assert_array_equal(hs.theta_p, tp)
        np.testing.assert_array_equal(hs.accumulated, acc)
        np.testing.assert_allclose(torque, expected, rtol=1e-15, atol=0.0)
        assert e_pl == pytest.approx(w_pl, rel=1e-12, abs=1e-12)
        assert e_hd >= 0.0
    assert np.any(hs.accumulated > 0)            # the states went past yield
