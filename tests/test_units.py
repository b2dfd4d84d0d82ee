import pytest

from lgmodels import units as u


def test_constants_match_definitions():
    assert u.inch == 0.0254
    assert u.lbf == pytest.approx(0.45359237 * 9.80665, rel=1e-12)
    assert u.psi == pytest.approx(6894.757, rel=1e-6)
    assert 10 * u.ft_s == pytest.approx(3.048)
    assert u.knot == pytest.approx(0.514444, rel=1e-6)


def test_to_si_converts_data_file_units():
    assert u.to_si(55, "bar") == 5.5e6
    assert u.to_si(550, "mm") == pytest.approx(0.55)
    assert u.to_si(2500, "rpm") == pytest.approx(261.799, rel=1e-5)
    assert u.to_si(85, "%") == pytest.approx(0.85)
    assert u.to_si(20, "degC") == 20.0   # a temperature difference in the data files


@pytest.mark.parametrize("unit", sorted(u.UNIT_FACTORS))
def test_pint_agrees_with_the_constants_for_every_data_file_spelling(unit):
    assert u.factor(unit) == pytest.approx(u.UNIT_FACTORS[unit], rel=1e-12)
    assert u.same_dimension(unit, u.SI_UNIT[unit])


@pytest.mark.parametrize("text,expected,si", [
    ("2500 N s/m", "N s/m", 2500.0), ("3 kN/m", "N/m", 3000.0),
    ("1 lbf/in", "N/m", u.lbf / u.inch), ("2 in^2", "m^2", 2 * u.inch**2),
    ("1 in^3", "m^3", u.inch**3), ("500 cm^3", "m^3", 5e-4), ("600 ft/min", "m/s", 3.048),
    ("2 t", "kg", 2000.0), ("3 l", "m^3", 3e-3), ("0.8", "1", 0.8), ("12 %", "1", 0.12),
])
def test_common_engineering_units_parse(text, expected, si):
    assert u.parse_quantity(text, expected) == pytest.approx(si, rel=1e-12)


def test_new_spellings_get_an_si_unit():
    assert u.SI_UNIT["kN/m"] == "N/m" and u.SI_UNIT["lbf/in"] == "N/m"
    assert u.SI_UNIT["ft/min"] == "m/s" and u.SI_UNIT["t"] == "kg"


def test_wrong_dimension_and_unknown_units_are_named():
    with pytest.raises(ValueError, match="'bar' is not a unit of m"):
        u.parse_quantity("3 bar", "m")
    with pytest.raises(ValueError, match="unknown unit 'blorp'"):
        u.parse_quantity("3 blorp", "m")
    with pytest.raises(ValueError, match="expected '<number> <unit>'"):
        u.parse_quantity("three m", "m")
    with pytest.raises(ValueError, match="unknown unit 'furlongz'"):
        u.to_si(1, "furlongz")


@pytest.mark.parametrize("expected", sorted({e for sec in __import__("lgmodels.spec").spec
                                             .SCHEMA.values() for e in sec.values() if e}))
def test_every_unit_a_message_suggests_parses(expected):
    assert u.parse_quantity(f"1 {expected}", expected) == 1.0
    with pytest.raises(ValueError) as info:
        u.parse_quantity("1 blorp", expected)
    suggested = info.value.args[0].split("e.g. '")[1].split("'")[0]
    assert u.same_dimension(suggested, expected)
