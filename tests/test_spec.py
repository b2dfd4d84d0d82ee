
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lgmodels import cli
from lgmodels.spec import SpecError, parse, quantity, run_spec
from lgmodels.paths import data_dir
from tests.toy_spec import LINEAR

EXAMPLES = sorted((data_dir() / "examples").glob("*.toml"))


def test_quantities_with_units():
    assert quantity("strut", "stroke_max", "18 in") == pytest.approx(0.4572)
    assert quantity("strut", "p0", "170 bar") == 170e5
    assert quantity("strut", "stroke_max", 0.5) == 0.5
    with pytest.raises(SpecError, match=r"\[strut\] stroke_max = '3 bar': 'bar' is not a unit of m"):
        quantity("strut", "stroke_max", "3 bar")
    with pytest.raises(SpecError, match="unknown unit 'blorp'"):
        quantity("strut", "stroke_max", "3 blorp")
    assert quantity("strut", "damping", "2500 N s/m") == 2500.0   # the unit it asks for
    assert quantity("strut", "damping", "5 N*s/mm") == pytest.approx(5000.0, rel=1e-12)
    assert quantity("strut", "stiffness", "1 lbf/in") == pytest.approx(175.1268, rel=1e-6)
    with pytest.raises(SpecError, match="expected a number in m"):
        quantity("strut", "stroke_max", True)


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_examples_run_and_close_their_energy(path):
    name, res = run_spec(path)
    assert res.audit.rel_error < 1e-3 and not res.bottomed and name


@pytest.mark.parametrize("change,match", [
    (("stiffness = \"100 N/mm\"", ""), r"\[strut\] stiffness is missing \(expected N/m\)"),
    (("type = \"linear\"", "type = \"spring\""), "type = 'spring'"),
    (("duration", "durations"), "unknown key"),
    (("[tyre]", "[tire]"), "unknown section"),
    (("mass_sprung = \"800 kg\"", "mass_sprung = \"-800 kg\""), r"mass_sprung = -800.0 \[kg\]"),
    (("sink_speed = \"2 m/s\"", ""), "exactly one of sink_speed"),
])
def test_bad_specs_name_the_key(change, match):
    with pytest.raises(SpecError, match=match):
        parse(LINEAR.replace(*change))


@settings(max_examples=150, deadline=None)
@given(st.text(max_size=300))
def test_any_text_gives_a_spec_or_a_spec_error(text):
    try:
        parse(text)
    except SpecError:
        pass


@settings(max_examples=100, deadline=None)
@given(st.sampled_from(["mass_sprung", "stroke_max", "stiffness", "sink_speed", "count"]),
       st.one_of(st.text(max_size=12), st.integers(), st.floats(), st.booleans(),
                 st.lists(st.integers(), max_size=2)))
def test_malformed_values_give_spec_errors(key, value):
    import tomllib  # noqa: F401 - the spec is TOML; values are injected as TOML literals

    literal = repr(value) if not isinstance(value, bool) else str(value).lower()
    if isinstance(value, str):
        literal = '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, float) and value != value:
        literal = "nan"
    elif isinstance(value, float) and abs(value) == float("inf"):
        literal = "inf" if value > 0 else "-inf"
    lines = [l for l in LINEAR.splitlines() if not l.startswith(key + " ")]
    section = {"mass_sprung": "[drop]", "sink_speed": "[drop]", "stroke_max": "[strut]",
               "stiffness": "[strut]", "count": "[tyre]"}[key]
    text = "\n".join(lines).replace(section, f"{section}\n{key} = {literal}")
    try:
        parse(text)
    except SpecError:
        pass


EQUIVALENT = (data_dir() / "examples" / "p004_main_gear_mlw.toml").read_text()


@pytest.mark.parametrize("text,change,match", [
    # the equivalent-mass style (paper 004's example): every bad value names its key
    (EQUIVALENT, ('aircraft_mass = "43700 kg"', "aircraft_mass = -43700"),
     r"\[drop\] aircraft_mass = -43700.0 \[kg\] must be in"),
    (EQUIVALENT, ("lift_ratio = 1.0", "lift_ratio = 5"), r"\[drop\] lift_ratio = 5.0"),
    (EQUIVALENT, ("lift_ratio = 1.0", "lift_ratio = 1.2"), r"\[drop\] lift_ratio = 1.2"),
    (EQUIVALENT, ("lift_ratio = 1.0", "lift_ratio = -1"), r"\[drop\] lift_ratio = -1.0"),
    (EQUIVALENT, ('aircraft_mass = "43700 kg"', "aircraft_mass = 0"), r"\[drop\] aircraft_mass"),
    (EQUIVALENT, ('aircraft_mass = "43700 kg"', "aircraft_mass = 1e-6"), r"\[drop\] aircraft_mass"),
    (EQUIVALENT, ('aircraft_mass = "43700 kg"', "aircraft_mass = 1e30"), r"\[drop\] aircraft_mass"),
    (EQUIVALENT, ('aircraft_mass = "43700 kg"', "aircraft_mass = 500"),
     "aircraft_mass = 500.0 \\[kg\\] must exceed mass_unsprung"),
    (EQUIVALENT, ('mass_unsprung = "1068 kg"', "mass_unsprung = 0"), r"\[drop\] mass_unsprung"),
    (EQUIVALENT, ('sink_speed = "10 ft/s"', "sink_speed = -3"), r"\[drop\] sink_speed = -3.0"),
    (EQUIVALENT, ('sink_speed = "10 ft/s"', "sink_speed = 0"), r"\[drop\] sink_speed = 0.0"),
    (EQUIVALENT, ('sink_speed = "10 ft/s"', "sink_speed = 1e6"), r"\[drop\] sink_speed"),
    (EQUIVALENT, ('sink_speed = "10 ft/s"', 'drop_height = "-0.5 m"'),
     r"\[drop\] drop_height = -0.5 \[m\]"),
    (EQUIVALENT, ('sink_speed = "10 ft/s"', 'drop_height = "0 m"'), r"\[drop\] drop_height"),
    # an orifice larger than the piston, internal field names replaced by the spec's keys
    (EQUIVALENT, ('orifice_area = "944 mm^2"', 'orifice_area = "1 m^2"'),
     r"\[strut\] orifice_area = 1.0 \[m\^2\] must be smaller than area"),
    (EQUIVALENT, ('orifice_area = "944 mm^2"', "orifice_area = 0"),
     r"\[strut\] orifice_area = 0.0 \[m\^2\] must be > 0"),
    (EQUIVALENT, ('recoil_orifice_recoil = "15 mm^2"', "recoil_orifice_recoil = -1"),
     r"\[strut\] recoil_orifice_recoil = -1.0"),
    (EQUIVALENT, ("exponent = 1.2", "exponent = 9"), r"\[tyre\] exponent = 9.0"),
    (EQUIVALENT, ('p_high0 = "110 bar"', 'p_high0 = "50 bar"'), r"\[strut\] p_high0 = "),
    (LINEAR, ('duration = "0.3 s"', 'duration = "1e5 s"'), r"\[drop\] duration = 100000.0 \[s\]"),
    (LINEAR, ('sink_speed = "2 m/s"', 'sink_speed = "2 m/s"\nlift_dump_ratio = 3'),
     r"\[drop\] lift_dump_ratio = 3.0"),
    (LINEAR, ('mass_sprung = "800 kg"', 'mass_sprung = "800 kg"\naircraft_mass = "900 kg"'),
     "mass_sprung: not used with aircraft_mass"),
])
def test_bad_values_of_either_style_name_the_spec_key(text, change, match):
    assert change[0] in text
    with pytest.raises(SpecError, match=match) as info:
        parse(text.replace(*change))
    for internal in ("area_compression", "area_recoil", "area_inner", "output_step",
                     " ratio =", "dump_ratio ="):
        assert internal not in str(info.value).replace("lift_dump_ratio", "")


def test_no_self_consistent_equivalent_mass_names_the_keys():
    spec = parse(EQUIVALENT.replace('stroke_max = "550 mm"', 'stroke_max = "1 mm"'))
    with pytest.raises(SpecError, match=r"\[drop\] aircraft_mass.*\[strut\] stroke_max"):
        spec.run()


def test_both_styles_give_a_validated_spec_before_any_simulation():
    eq, lin = parse(EQUIVALENT), parse(LINEAR)
    assert eq.test is None and eq.equivalent["aircraft_mass"] == 43700.0
    assert lin.test is not None and lin.test.mass_sprung == 800.0
    assert parse(LINEAR.replace('sink_speed = "2 m/s"', 'drop_height = "0.2039 m"')
                 ).test.sink_speed == pytest.approx(2.0, rel=1e-3)


