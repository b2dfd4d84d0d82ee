import numpy as np
import pytest

from lgmodels.components.tube import Material, Tube
from lgmodels.sim.cantilever import cantilever, cantilever_reference


def test_cantilever_chain_matches_the_static_reference_past_yield_and_on_unloading():
    tube = Tube(0.065, 0.055, Material.al7075_t6())
    hinge = tube.hinge(0.1)
    loads = [0.5 * hinge.yield_moment, 1.3 * hinge.yield_moment, 0.0]
    pm = cantilever(hinge, 1.0, 10, tube.material.density * tube.section[0], loads, hold=0.8)
    ref = cantilever_reference(hinge, 1.0, 10, loads)
    assert pm["tip"][0] == pytest.approx(ref["tip"][0], rel=5e-3)      # elastic
    assert pm["tip"][1] == pytest.approx(ref["tip"][1], rel=3e-2)      # past yield (arms rotate)
    # residual after unloading and plastic rotation: the finite loading rate overshoots a little
    assert pm["tip"][2] == pytest.approx(ref["tip"][2], rel=5e-2)
    assert np.abs(pm["plastic"]).sum() == pytest.approx(ref["plastic"].sum(), rel=5e-2)


def test_static_reference_is_linear_below_yield():
    tube = Tube(0.065, 0.055, Material.al7075_t6())
    hinge = tube.hinge(0.1)
    small = [0.1 * hinge.yield_moment, 0.2 * hinge.yield_moment]
    ref = cantilever_reference(hinge, 1.0, 10, small)
    assert ref["tip"][1] == pytest.approx(2 * ref["tip"][0], rel=1e-12)
    assert not ref["plastic"].any()
