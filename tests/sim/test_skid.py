import dataclasses

import numpy as np
import pytest

from lgmodels.papers import p001_skid as p
from lgmodels.sim.result import SimulationResult


@pytest.mark.slow
def test_skid_drop_energy_audit_and_friction_trend():
    a = p.Assumptions()
    high = p.gear(a, mu=0.4, duration=0.25).run()
    low = p.gear(a, mu=0.1, duration=0.25).run()
    assert high.audit.rel_error < 1e-2 and low.audit.rel_error < 1e-2
    assert high.audit.final()["dissipated_plastic_J"] > 0
    assert low.max_cg_displacement > high.max_cg_displacement
    assert {"time_s", "cg_displacement_m", "moment_F9_N_m"} <= set(high.to_dataframe().columns)
    names = [e.name for e in high.events]
    assert "yield of the rear tube" in names and "yield of the forward tube" in names
    # the energy the plastic hinges took is what the audit calls plastic
    assert high.plastic["rear"][-1] > 0


def test_skid_result_protocol_peaks_and_events():
    r = p.gear(duration=0.06).run()
    assert isinstance(r, SimulationResult)
    assert r.audit.rel_error < 1e-2
    peaks = r.peaks
    assert peaks["cg_displacement"].value >= r.max_cg_displacement
    assert peaks["cg_displacement"].value == pytest.approx(r.max_cg_displacement, rel=1e-3)
    centre = f"F{len(r.gear.tubes[0].nodes) // 2}"          # every hinge is a probe
    assert peaks[f"moment_{centre}"].value == pytest.approx(r.max_moment(centre), rel=1e-2)
    assert 0.0 < peaks["load_factor"].time <= r.time[-1]
    ev = r.events
    assert ev[0].name == "touchdown" and ev[0].value == r.gear.sink_speed
    assert [e.time for e in ev] == sorted(e.time for e in ev)
    # the load factor is the ground reaction over the whole drop weight
    w = (r.gear.fuselage_mass + r.gear.gear_mass) * r.gear.gravity
    np.testing.assert_allclose(r.load_factor, r.normal.sum(axis=1) / w)
    assert len(r.plot().axes) == 3


def test_bad_skid_inputs():
    g = p.gear(duration=0.01)
    with pytest.raises(ValueError, match=r"mu_dynamic = 0.5 \[-\] exceeds mu_static"):
        dataclasses.replace(g, mu_static=0.3, mu_dynamic=0.5)
    with pytest.raises(ValueError, match=r"mu_static = -0.1 \[-\]"):
        dataclasses.replace(g, mu_static=-0.1)
    with pytest.raises(ValueError, match="dt = 0.001"):
        dataclasses.replace(g, dt=1e-3).run()


def test_stop_after_rebound_ends_the_run_after_the_travel_peak():
    full = p.gear(duration=0.2, dt=4e-5, inertia_scale=400.0).run()
    short = dataclasses.replace(full.gear, stop_after_rebound=0.01).run()
    up = np.nonzero(full.cg_vy[1:] > 0)[0][0] + 1            # first sample moving up
    assert short.time[-1] == pytest.approx(full.time[up] + 0.01, abs=full.gear.record_step)
    n = len(short.time)
    # the same run up to where it stopped: identical samples
    np.testing.assert_array_equal(short.cg_y, full.cg_y[:n])
    np.testing.assert_array_equal(short.moments["R9"], full.moments["R9"][:n])
    assert short.max_cg_displacement == full.max_cg_displacement
    with pytest.raises(ValueError, match="stop_after_rebound"):
        dataclasses.replace(full.gear, stop_after_rebound=-1.0)


def test_penetration_is_the_skid_depth_that_the_soil_law_sees():
    # without soil damping the recorded normal force is k p at every recorded sample
    g = dataclasses.replace(p.gear(duration=0.03), soil_damping=0.0)
    r = g.run()
    assert r.penetration.shape == r.normal.shape and np.max(r.penetration) > 1e-4
    inside = r.penetration > 0.0
    np.testing.assert_allclose(r.normal[inside], g.soil_stiffness * r.penetration[inside],
                               rtol=1e-12)
    assert np.all(r.normal[~inside] == 0.0)


def test_the_compiled_steps_between_samples_are_the_python_loops_steps(monkeypatch):
    """Between two samples the steps run compiled with pymunk's C calls
    (``_skid_jit.advance``); the Python loop steps the same drop to the last bit."""
    from lgmodels.sim import _skid_jit

    g = p.gear(duration=0.02, dt=4e-5, inertia_scale=400.0)
    fast = g.run()
    monkeypatch.setattr(_skid_jit, "advance_kernel", None)
    slow = g.run()
    for name in ("cg_y", "cg_vy", "normal", "friction", "damper_force", "clamp_force",
                 "penetration", "_audit"):
        np.testing.assert_array_equal(getattr(fast, name), getattr(slow, name), err_msg=name)
    for k in slow.moments:
        np.testing.assert_array_equal(fast.moments[k], slow.moments[k])
    assert np.max(fast.normal) > 0.0


def test_the_clamps_carry_more_than_the_fuselage_weight_at_the_impact():
    """Newton on the fuselage: while the skids decelerate it, the only forces on it besides its
    weight are the clamp (pin) loads and the dampers', so at the peak deceleration the clamp
    loads' sum exceeds its weight minus the dampers' (a lower bound a clamp record scaled by dt^2
    or lost to NaN cannot meet), and stays below the drop's peak ground load (the tubes' masses
    are 1 % of the drop's)."""
    r = p.gear(duration=0.06).run()
    g = r.gear
    clamps = np.sum(np.abs(r.clamp_force), axis=1)
    assert np.all(np.isfinite(clamps))
    weight = g.fuselage_mass * g.gravity
    dampers = np.max(np.sum(np.abs(r.damper_force), axis=1)) if r.damper_force.size else 0.0
    assert np.max(clamps) > weight - dampers
    ground = np.max(np.sum(r.normal, axis=1))
    assert np.max(clamps) < 2.0 * ground
