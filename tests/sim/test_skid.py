import dataclasses

import numpy as np
import pytest

from lgmodels.components.tube import Material, Tube
from lgmodels.papers import p001_skid as p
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


@pytest.mark.slow
def test_skid_drop_energy_audit_and_friction_trend():
    a = p.Assumptions()
    high = p.gear(a, mu=0.4, duration=0.25).run()
    low = p.gear(a, mu=0.1, duration=0.25).run()
    assert high.audit.rel_error < 1e-2 and low.audit.rel_error < 1e-2
    assert high.audit.final()["dissipated_plastic_J"] > 0
    assert low.max_cg_displacement > high.max_cg_displacement
    assert {"time_s", "cg_displacement_m", "moment_A_N_m"} <= set(high.to_dataframe().columns)


def test_bad_skid_inputs():
    g = p.gear(duration=0.01)
    with pytest.raises(ValueError, match=r"mu_dynamic = 0.5 \[-\] exceeds mu_static"):
        dataclasses.replace(g, mu_static=0.3, mu_dynamic=0.5)
    with pytest.raises(ValueError, match=r"mu_static = -0.1 \[-\]"):
        dataclasses.replace(g, mu_static=-0.1)
    with pytest.raises(ValueError, match="dt = 0.001"):
        dataclasses.replace(g, dt=1e-3).run()
