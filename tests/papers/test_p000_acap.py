import dataclasses
import math

import matplotlib.pyplot as plt
import numpy as np
import pytest

from lgmodels import units as u
from lgmodels.laws.rotation import quat_to_matrix
from lgmodels.papers import p000_acap as p


@pytest.fixture(scope="module")
def q():
    return p.quoted()


@pytest.fixture(scope="module")
def nominal(q):
    return p.record_values(p.Assumptions(), q)


@pytest.fixture(scope="module")
def test_run(q):
    return p.crash(p.calibrate_geometry(q), q).run()


def test_attitude_is_nose_up_and_left_down():
    rot = quat_to_matrix(p.attitude(math.radians(6.25), math.radians(3.5)))
    nose = rot @ np.array([1.0, 0.0, 0.0])
    left = rot @ np.array([0.0, 1.0, 0.0])
    assert nose[2] == pytest.approx(math.sin(math.radians(6.25)))
    assert left[2] < 0


def test_crush_force_energy_balance(q):
    a = p.Assumptions()
    f = p.crush_force(q, a)
    m = 7998 * u.lb
    work = 2 * f * (18 + a.oleo_stroke) * u.inch + 8000 * u.lbf * a.nose_crush_stroke * u.inch
    assert work == pytest.approx(0.8 * 0.5 * m * (38 * u.ft) ** 2)


def test_left_gear_touches_first_and_the_energy_closes(test_run):
    td = test_run.touchdown_times()
    assert td["left main"] < td["right main"]
    assert test_run.audit.rel_error < 1e-5


def test_nose_force_readings(q):
    assert p.nose_force(q, p.Assumptions()) == pytest.approx(8000 * u.lbf)
    assert p.nose_force(q, dataclasses.replace(p.Assumptions(), nose_force_reading="355000 N")) == 355000
    with pytest.raises(ValueError, match="nose_force_reading"):
        p.nose_force(q, dataclasses.replace(p.Assumptions(), nose_force_reading="lots"))


def test_every_assumption_has_a_reason_and_a_range_around_its_nominal():
    a = p.Assumptions()
    for f in dataclasses.fields(a):
        assert f.name in p.Assumptions.REASONS
        low, high, why = p.Assumptions.RANGES[f.name]
        assert why
        value = getattr(a, f.name)
        if isinstance(value, float) and f.name not in p.Assumptions.CALIBRATED:
            assert low <= value <= high, f.name
    assert set(p.Assumptions.CALIBRATED) <= set(p.Assumptions.RANGES)
    table = a.table()
    assert {"low", "high", "source", "calibrated"} <= set(table.columns)
    assert len(table) == len(dataclasses.fields(a))


def test_calibration_closes_on_the_test_times(q, nominal):
    # the two fitted parameters reproduce their targets; the fit is re-done per scenario
    assert nominal["t_nose"] == pytest.approx(q.si("text_values/t_nose_test"), abs=1e-7)
    assert nominal["t_fuse"] == pytest.approx(q.si("text_values/t_fuse_test"), abs=1e-7)
    other = p.record_values(dataclasses.replace(p.Assumptions(), main_length=40.0), q)
    assert other["t_fuse"] == pytest.approx(q.si("text_values/t_fuse_test"), abs=1e-7)
    assert other["nose_length"] != pytest.approx(nominal["nose_length"], rel=1e-3)


def test_the_papers_own_arithmetic(nominal):
    assert nominal["elements_three_types"] == 7096          # 3118 + 3283 + 695 is not 7346 ...
    assert nominal["elements_with_impact_surface"] == 7346  # ... until the 250 impact elements
    assert nominal["cos_pitch"] == pytest.approx(0.99406, abs=1e-5)
    # Table 1's Diff column is test minus predicted
    assert nominal["diff_right"] == pytest.approx(-0.004)
    assert nominal["diff_fuse"] == pytest.approx(0.0025)
    assert nominal["max_timing_error"] == pytest.approx(0.004)
    assert nominal["test_cg_x_si"] == pytest.approx(198 * u.inch)


def test_right_gear_time_follows_the_track(nominal):
    assert nominal["t_right_track_low"] < nominal["t_right"] < nominal["t_right_track_high"]


def test_lower_oleo_damping_slows_the_fuselage_less(q, nominal):
    # the decisive assumption of the velocity-drop rows (issue 14): the oleo stage's force
    # once the honeycomb has crushed out
    soft = p.record_values(dataclasses.replace(p.Assumptions(), oleo_damping=5e3), q)
    relieved = p.record_values(dataclasses.replace(p.Assumptions(), oleo_relief=1.0), q)
    assert soft["dv_troop"] < nominal["dv_troop"]
    assert relieved["dv_troop"] < 0.9 * nominal["dv_troop"]
    # the honeycomb is crushed out long before fuselage contact: stage 3 decides
    assert nominal["bottoming_left_main"] < 0.65 * q.si("text_values/t_fuse_test")
    # the null model: gears at exactly their crush force from contact on
    assert 0.0 < nominal["dv_cg_crush_only"] < nominal["dv_cg"]


def test_record_values_are_finite_numbers(nominal):
    for key, value in nominal.items():
        assert isinstance(value, float | int), key
        assert math.isfinite(value) or key.startswith("bottoming_"), key
    for g in p.GROUPS:
        assert f"dv_{g}" in nominal
    assert 0.0 < nominal["energy_share_at_contact"] < 1.0
    assert nominal["design_share"] == pytest.approx(0.888, abs=0.005)


def test_plot_helpers_draw_every_figure(q, test_run):
    for fig, n_axes in ((p.plot_fig8(test_run), 2), (p.plot_velocities(test_run, q), 12),
                        (p.plot_fig20(test_run, q), 2)):
        assert len(fig.axes) == n_axes
        plt.close(fig)


def test_every_row_has_its_model_value_and_its_paper_value(q, nominal):
    for row, ref, kind in p.ROWS:
        assert row in nominal, row
        assert math.isfinite(q.si(ref)), ref
        assert kind in ("predicted", "calibrated", "derived", "assumed")
    for row, ends in p.ROW_RANGES.items():
        assert all(e in nominal for e in ends), row


def test_range_scenarios_move_one_assumption_each():
    base = p.Assumptions()
    scenarios = p.range_scenarios(base)
    names = {name for name, _, _ in scenarios}
    assert "oleo_damping" in names and not names & set(p.Assumptions.CALIBRATED)
    for name, end, a in scenarios:
        changed = [f.name for f in dataclasses.fields(a) if getattr(a, f.name) != getattr(base, f.name)]
        assert changed == [name]
        assert getattr(a, name) == p.Assumptions.RANGES[name][0 if end == "low" else 1]
