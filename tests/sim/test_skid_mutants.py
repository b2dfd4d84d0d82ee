"""Skid-gear kernel checks at hand values (issue 16): the soil contact, the dampers, the
hinges and the recorded energies of :mod:`lgmodels.sim._skid_jit`, each at a state off the
special points (both skids in contact, one sliding and one sticking; a damper at an angle on
two moving, turning bodies; a hinge past yield with hardening)."""

import math

import numpy as np
import pytest

from lgmodels.sim import _skid_jit as sj

DT = 1e-4


def _state(rows):
    """(n, 6) state: angle [rad], x, y [m], vx, vy [m/s], omega [rad/s]."""
    return np.array(rows, dtype=float)


def test_soil_contact_hand_values_sliding_and_sticking_skid():
    """k 2e6 N/m, c 3e3 N s/m, mu_s 0.6 below 0.05 m/s, mu_d 0.4, skid mass 20 kg, dt 1e-4 s.

    Left skid (row 2): 2 mm in, sinking at 0.5 m/s, sliding at +0.3 m/s:
    N = 2e6 * 0.002 + 3e3 * 0.5 = 5500 N, F = -0.4 * 5500 = -2200 N (below the cap
    20 * 0.3 / 1e-4 = 6e4 N). Right skid (row 0): 1 mm in, rising at 0.2 m/s, creeping at
    -0.01 m/s: N = 2000 - 600 = 1400 N, F = +min(0.6 * 1400, 20 * 0.01 / 1e-4) = +840 N.
    Soil damping work (N - k p) ṗ dt = 1500 * 0.5e-4 + (-600)(-0.2e-4) = 0.087 J, friction work
    -F v dt = 2200 * 0.3e-4 + 840 * 0.01e-4 = 0.06684 J, elastic energy k p^2 / 2 = 4 + 1 J."""
    state = _state([[0.0, 0.0, -0.001, -0.01, 0.2, 0.0],
                    [0.0, 0.0, 0.5, 9.0, 9.0, 0.0],          # the fuselage: not a skid
                    [0.0, 0.0, -0.002, 0.3, -0.5, 0.0]])
    forces = np.zeros((3, 3))
    out = np.zeros(sj.OUT_DAMPERS)
    soil = np.array([2e6, 3e3, 0.6, 0.4, 0.05, 20.0])
    w_soil, w_fric = sj._soil(state, forces, np.array([2, 0]), soil, DT, out)
    np.testing.assert_allclose(forces, [[840.0, 1400.0, 0.0], [0.0, 0.0, 0.0],
                                        [-2200.0, 5500.0, 0.0]], rtol=1e-12)
    np.testing.assert_allclose(out, [5500.0, 1400.0, -2200.0, 840.0, 5.0], rtol=1e-12)
    assert w_soil == pytest.approx(1500 * 0.5 * DT + 600 * 0.2 * DT, rel=1e-12)
    assert w_fric == pytest.approx(2200 * 0.3 * DT + 840 * 0.01 * DT, rel=1e-12)


def test_soil_out_of_contact_leaves_no_force():
    """Both skids 1 cm above the soil: no force, no work, no stored energy, the outputs zeroed."""
    state = _state([[0.0, 0.0, 0.01, 1.0, -1.0, 0.0], [0.0, 0.0, 0.01, 1.0, -1.0, 0.0]])
    forces = np.zeros((2, 3))
    out = np.full(sj.OUT_DAMPERS, 7.0)
    w = sj._soil(state, forces, np.array([0, 1]), np.array([2e6, 3e3, 0.6, 0.4, 0.05, 20.0]),
                 DT, out)
    assert w == (0.0, 0.0)
    assert np.all(forces == 0.0) and np.all(out == 0.0)


def test_damper_hand_values_and_power_balance():
    """One damper (800 N s/m) between a segment (angle 1.2 rad at (1.0, 0.3), its point
    (0.1, 0.05) local) and the fuselage (angle 0.1 rad at (0.2, 1.0), its point (0.5, -0.2)
    local), both moving and turning: the world points R(angle) p + x, the point speeds
    v + ω × r, the extension rate (v_b - v_a) · u along u = (b - a) / |b - a|, the force c v_r
    on the segment at a and minus it on the fuselage at b. The pair is equal and opposite, and
    the power it takes from the two bodies (F · v + τ ω each) is exactly the damper's c v_r^2."""
    fus, seg = (0.1, 0.2, 1.0, 0.05, -1.0, 0.3), (1.2, 1.0, 0.3, 0.2, -0.1, 0.5)
    state = _state([fus, seg])
    forces = np.zeros((2, 3))
    out = np.zeros(sj.OUT_DAMPERS + 1)
    dampers = np.array([[0.1, 0.05, 0.5, -0.2, 800.0]])
    e = sj._dampers(state, forces, 0, np.array([1]), dampers, DT, out)

    def point(body, lx, ly):
        a, x, y, vx, vy, w = body
        rx, ry = math.cos(a) * lx - math.sin(a) * ly, math.sin(a) * lx + math.cos(a) * ly
        return np.array([x + rx, y + ry]), np.array([vx - w * ry, vy + w * rx]), (rx, ry)

    pa, va, (rax, ray) = point(seg, 0.1, 0.05)
    pb, vb, (rbx, rby) = point(fus, 0.5, -0.2)
    u = (pb - pa) / np.linalg.norm(pb - pa)
    vr = float(np.dot(vb - va, u))
    f = 800.0 * vr
    assert abs(vr) > 0.1
    assert out[sj.OUT_DAMPERS] == pytest.approx(f, rel=1e-12)
    assert e == pytest.approx(800.0 * vr * vr * DT, rel=1e-12)
    gx, gy = u * f
    np.testing.assert_allclose(forces[1], [gx, gy, rax * gy - ray * gx], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(forces[0], [-gx, -gy, rbx * (-gy) - rby * (-gx)],
                               rtol=1e-12, atol=1e-12)
    power = sum(forces[r, 0] * state[r, 3] + forces[r, 1] * state[r, 4]
                + forces[r, 2] * state[r, 5] for r in range(2))
    assert power == pytest.approx(-e / DT, rel=1e-12)


def test_step_forces_clears_every_body_and_accumulates_the_work():
    """step_forces starts every body's force from zero (a body no law acts on keeps none: row 4,
    a tube segment held only by a damped hinge, gets a torque only) and adds each law's work of
    the step to the running totals, which start non-zero here."""
    state = _state([[0.1, 0.2, 1.0, 0.05, -1.0, 0.3], [1.2, 1.0, 0.3, 0.2, -0.1, 0.5],
                    [0.0, -0.5, -0.002, 0.3, -0.5, 0.0], [0.0, 0.5, -0.001, -0.01, 0.2, 0.0],
                    [0.3, 0.0, 0.5, 0.1, 0.1, -2.0]])
    hinge_rows = np.array([[1, 4]])
    law = np.array([[0.0, 1e4, 300.0, 1e3, 5.0]])
    soil = np.array([2e6, 3e3, 0.6, 0.4, 0.05, 20.0])
    dampers = np.array([[0.1, 0.05, 0.5, -0.2, 800.0]])
    skid_rows, damper_rows = np.array([2, 3]), np.array([1])
    forces = np.full((5, 3), 9.0)
    out = np.zeros(sj.OUT_DAMPERS + 1)
    work0 = np.array([1.0, 2.0, 3.0, 4.0, 5.0])
    work = work0.copy()
    tp, acc, moment = np.zeros(1), np.zeros(1), np.zeros(1)
    sj.step_forces(state, forces, hinge_rows, law, tp, acc, moment, skid_rows, soil, 0,
                   damper_rows, dampers, DT, out, work)
    # the same laws one by one on fresh arrays
    f2 = np.zeros((5, 3))
    w_pl, w_hd = sj._hinges(state, f2, hinge_rows, law, np.zeros(1), np.zeros(1), np.zeros(1),
                            DT)
    w_soil, w_fric = sj._soil(state, f2, skid_rows, soil, DT, np.zeros(6))
    w_damp = sj._dampers(state, f2, 0, damper_rows, dampers, DT, np.zeros(6))
    np.testing.assert_allclose(forces, f2, rtol=1e-12, atol=1e-12)
    assert forces[4, 0] == 0.0 and forces[4, 1] == 0.0 and forces[4, 2] != 0.0
    assert w_hd > 0.0
    np.testing.assert_allclose(work - work0, [w_pl, w_hd, w_damp, w_soil, w_fric], rtol=1e-9,
                               atol=1e-15)


def test_hinge_hand_values_elastic_and_past_yield():
    """Two hinges on three bodies, k 1e4 N m/rad, My 300 N m, H 1e3 N m/rad, c 5 N m s/rad.

    Hinge 0 (bodies 0 -> 1), θ0 = 0.01: θ = 0.03 - 0.01 = 0.02, elastic: M = 200 N m.
    Hinge 1 (bodies 1 -> 2), θ0 = 0, θp 0.005 and ᾱ 0.005 before the step: θ = 0.08 - 0.03
    = 0.05, trial 1e4 * 0.045 = 450 N m above My + H ᾱ = 305, so Δθp = 145 / 1.1e4 and
    M = 450 - 1e4 Δθp (back on the hardened yield surface 305 + 1e3 Δθp).
    Damping moments c (ω_b - ω_a); +M on body a, -M on body b; plastic work M Δθp,
    damping work c (Δω)^2 dt."""
    law = np.array([[0.01, 1e4, 300.0, 1e3, 5.0], [0.0, 1e4, 300.0, 1e3, 5.0]])
    rows = np.array([[0, 1], [1, 2]])
    state = _state([[0.0, 0, 0, 0, 0, 1.0], [0.03, 0, 0, 0, 0, 3.0], [0.08, 0, 0, 0, 0, 2.0]])
    forces = np.full((3, 3), 9.0)
    theta_p = np.array([0.0, 0.005])
    acc = np.array([0.0, 0.005])
    moment = np.zeros(2)
    w_pl, w_hd = sj._hinges(state, forces, rows, law, theta_p, acc, moment, DT)
    d = 145.0 / 1.1e4
    m1 = 450.0 - 1e4 * d
    np.testing.assert_allclose(moment, [200.0, m1], rtol=1e-12)
    np.testing.assert_allclose(theta_p, [0.0, 0.005 + d], rtol=1e-12)
    np.testing.assert_allclose(acc, [0.0, 0.005 + d], rtol=1e-12)
    md0, md1 = 5.0 * (3.0 - 1.0), 5.0 * (2.0 - 3.0)
    np.testing.assert_allclose(forces[:, 2], [200.0 + md0, -(200.0 + md0) + m1 + md1,
                                              -(m1 + md1)], rtol=1e-12)
    assert np.all(forces[:, :2] == 9.0)            # the hinges set torques only
    assert w_pl == pytest.approx(m1 * d, rel=1e-12)
    assert w_hd == pytest.approx((md0 * 2.0 + md1 * -1.0) * DT, rel=1e-12)


def test_store_sample_hand_values():
    """One sample of the record: the c.g. rows from the fuselage, the skids' depth and forces,
    per-probe moments, plastic rotation summed per tube, and the audit: kinetic
    Σ m v^2/2 + I ω^2/2, potential Σ m g (y - y_ref), hinge elastic Σ M^2 / (2 k), the soil's
    elastic energy and the works (dampers and hinge damping summed)."""
    state = _state([[0.0, 0.4, 1.2, 0.5, -2.0, 0.1], [0.2, 0.1, -0.003, 1.0, -0.5, 2.0],
                    [0.0, -0.1, 0.01, 0.0, 0.3, -1.0]])
    out = np.array([5500.0, 3100.0, -2200.0, 900.0, 4.0, -37.0, 12.0])   # both skids loaded
    work = np.array([1.5, 0.25, 3.0, 0.75, 2.0])
    moment, stiffness = np.array([200.0, -300.0, 50.0]), np.array([1e4, 2e4, 5e3])
    acc = np.array([0.01, 0.02, 0.04])
    mass, inertia = np.array([500.0, 20.0, 20.0]), np.array([80.0, 1.0, 1.0])
    y_ref = np.array([1.3, 0.0, 0.0])
    m = 3
    cg, pen, normal, fric = np.zeros((m, 3)), np.zeros((m, 2)), np.zeros((m, 2)), np.zeros((m, 2))
    damper, moments, plastic = np.zeros((m, 2)), np.zeros((2, m)), np.full((m, 2), 5.0)
    audit = np.zeros((m, 8))
    sj.store_sample(1, state, 0, np.array([1, 2]), out, work, moment, stiffness, acc,
                    np.array([2, 0]), np.array([1, 1, 0]), mass, inertia, y_ref, 9.81, cg,
                    pen, normal, fric, damper, moments, plastic, audit)
    np.testing.assert_allclose(cg[1], [0.4, 1.2, -2.0])
    np.testing.assert_allclose(pen[1], [0.003, -0.01])
    np.testing.assert_allclose(normal[1], [5500.0, 3100.0])
    np.testing.assert_allclose(fric[1], [-2200.0, 900.0])
    np.testing.assert_allclose(damper[1], [-37.0, 12.0])
    np.testing.assert_allclose(moments[:, 1], [50.0, 200.0])
    np.testing.assert_allclose(plastic[1], [0.04, 0.03])
    kin = (0.5 * 500 * (0.25 + 4.0) + 0.5 * 80 * 0.01 + 0.5 * 20 * (1.0 + 0.25) + 0.5 * 4.0
           + 0.5 * 20 * 0.09 + 0.5 * 1.0)
    pot = 500 * 9.81 * (1.2 - 1.3) + 20 * 9.81 * (-0.003) + 20 * 9.81 * 0.01
    e_el = 200.0 ** 2 / 2e4 + 300.0 ** 2 / 4e4 + 50.0 ** 2 / 1e4
    np.testing.assert_allclose(audit[1], [kin, pot, e_el, 4.0, 1.5, 3.25, 0.75, 2.0],
                               rtol=1e-12)
    assert np.all(audit[[0, 2]] == 0.0) and np.all(cg[[0, 2]] == 0.0)


def test_dampers_attach_where_the_gear_puts_them():
    """The scene handed to the kernel puts each damper's ends on the rear tube's node and on
    the fuselage point the gear names, for a gear rolled 0.05 rad at the start (no symmetry
    between the two ends): the packed segment-local and fuselage-local points, mapped to the
    world with each body's start angle and position, land on those points (to 1e-12 m)."""
    import dataclasses

    from lgmodels.papers import p001_skid as p
    from lgmodels.sim import skid as sk

    gear = dataclasses.replace(p.gear(duration=0.01), roll=0.05)
    scene = sk._build(gear)
    ints, floats, _ = scene.kernel_arrays(gear.soil, gear.skid_mass, gear.dt)
    d = len(gear.dampers)
    assert d == 2
    packed = floats[-5 * d:].reshape(d, 5)
    state = scene.batch.read()
    place = sk._placement(gear)
    tubes = {t.name: t for t in gear.tubes}

    def world(row, lx, ly):
        a, x, y = state[row, 0], state[row, 1], state[row, 2]
        return (math.cos(a) * lx - math.sin(a) * ly + x, math.sin(a) * lx + math.cos(a) * ly + y)

    for i, (tname, node, fpoint, cd) in enumerate(gear.dampers):
        px, py, qx, qy, c = packed[i]
        np.testing.assert_allclose(world(ints[-d + i], px, py), place(tubes[tname].nodes[node]),
                                   atol=1e-12)
        np.testing.assert_allclose(world(scene.fus_row, qx, qy), place(fpoint), atol=1e-12)
        assert c == cd


def test_record_is_sampled_at_the_record_step():
    """The record's grid is the asked record_step (every round(record_step / dt) steps), and
    every step when record_step is dt itself."""
    import dataclasses

    from lgmodels.papers import p001_skid as p

    gear = p.gear(duration=0.004)
    every = round(gear.record_step / gear.dt)
    assert every >= 2
    r = gear.run()
    np.testing.assert_allclose(np.diff(r.time), gear.record_step, rtol=1e-9)
    assert len(r.time) == round(0.004 / gear.record_step) + 1
    each = dataclasses.replace(gear, record_step=gear.dt, duration=20 * gear.dt).run()
    np.testing.assert_allclose(np.diff(each.time), gear.dt, rtol=1e-9)
    assert len(each.time) == 21


def test_a_gear_without_probes_runs_and_hands_the_kernel_integer_indices(monkeypatch):
    """A gear with no probed hinge (every tube's ``probes`` empty) runs and reports no
    moments. The sample kernel indexes the hinges' moments with the probes' hinge numbers and
    numba types it by its arguments: an empty list made into an array without an int dtype
    is float64, which the compiled kernel rejects (a TypingError at ``moment[probe_hinges[i]]``,
    measured). On the Python path (NUMBA_DISABLE_JIT) the loop would not run, so the kernel's
    documented contract is checked directly: every index array it is handed is integer."""
    import dataclasses

    from lgmodels.papers import p001_skid as p
    from lgmodels.sim import _skid_jit

    gear = p.gear(duration=0.004)
    gear = dataclasses.replace(gear, tubes=tuple(dataclasses.replace(t, probes={})
                                                 for t in gear.tubes))
    store = _skid_jit.store_kernel
    seen = []

    def checked(r, state, fus_row, skid_rows, out, work, moment, stiffness, accumulated,
                probe_hinges, hinge_tube, *rest):
        seen.append((skid_rows.dtype, probe_hinges.dtype, hinge_tube.dtype))
        return store(r, state, fus_row, skid_rows, out, work, moment, stiffness, accumulated,
                     probe_hinges, hinge_tube, *rest)

    monkeypatch.setattr(_skid_jit, "store_kernel", checked)
    r = gear.run()
    assert r.moments == {} and len(r.time) == round(0.004 / gear.record_step) + 1
    assert seen and all(np.issubdtype(d, np.integer) for row in seen for d in row)


def test_two_dampers_on_one_loaded_segment_add_to_its_loads_and_the_fuselage_carries_their_sum():
    """Damper loads accumulate: on a segment that already carries hinge and soil loads, two
    dampers add to them, and the fuselage (which carries nothing else) takes the sum of their
    reactions; their dissipated energies add (each damper alone as the reference)."""
    state = _state([[0.05, 0.1, 1.0, 0.2, -0.5, 0.3],          # fuselage
                    [0.3, 0.4, 0.2, -0.1, -1.5, 0.8]])         # a tube segment
    dampers = np.array([[0.02, 0.01, 0.3, -0.1, 800.0], [-0.03, 0.02, -0.2, -0.15, 1500.0]])
    rows = np.array([1, 1])
    loaded = np.array([[0.0, 0.0, 0.0], [12.0, -7.0, 0.5]])   # the segment's loads so far

    def run(which, forces):
        forces = forces.copy()
        out = np.zeros(sj.OUT_DAMPERS + len(which))
        energy = sj._dampers(state, forces, 0, rows[which], dampers[which], DT, out)
        return forces, energy, out[sj.OUT_DAMPERS:]

    both, e_both, f_both = run([0, 1], loaded)
    one, e_one, f_one = run([0], np.zeros((2, 3)))
    two, e_two, f_two = run([1], np.zeros((2, 3)))
    assert abs(f_one[0]) > 1.0 and abs(f_two[0]) > 1.0          # both dampers work
    np.testing.assert_allclose(f_both, [f_one[0], f_two[0]], rtol=1e-14)
    np.testing.assert_allclose(both[1], loaded[1] + one[1] + two[1], rtol=1e-13)
    np.testing.assert_allclose(both[0], one[0] + two[0], rtol=1e-13)
    assert e_both == pytest.approx(e_one + e_two, rel=1e-13)
