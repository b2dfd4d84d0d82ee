
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lgmodels import cli
from lgmodels.spec import SpecError, parse, quantity, run_spec
from lgmodels.paths import data_dir

EXAMPLES = sorted((data_dir() / "examples").glob("*.toml"))
LINEAR = """
[drop]
mass_sprung = "800 kg"
mass_unsprung = "80 kg"
sink_speed = "2 m/s"
duration = "0.3 s"
[strut]
type = "linear"
stroke_max = "400 mm"
stiffness = "100 N/mm"
damping = "5 N*s/mm"
[tyre]
stiffness = "1000 N/mm"
"""


def test_quantities_with_units():
    assert quantity("strut", "stroke_max", "18 in") == pytest.approx(0.4572)
    assert quantity("strut", "p0", "170 bar") == 170e5
    assert quantity("strut", "stroke_max", 0.5) == 0.5
    with pytest.raises(SpecError, match=r"\[strut\] stroke_max = '3 bar': 'bar' is not a unit of m"):
        quantity("strut", "stroke_max", "3 bar")
    with pytest.raises(SpecError, match="unknown unit 'parsec'"):
        quantity("strut", "stroke_max", "3 parsec")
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


def test_cli_drop_writes_outputs_and_fails_cleanly(tmp_path, capsys):
    spec = tmp_path / "g.toml"
    spec.write_text(LINEAR)
    assert cli.main(["drop", str(spec), "--out", str(tmp_path)]) == 0
    assert (tmp_path / "g_timeseries.csv").exists() and (tmp_path / "g.png").exists()
    assert "reaction factor N" in capsys.readouterr().out
    bad = tmp_path / "b.toml"
    bad.write_text(LINEAR.replace("\"400 mm\"", "\"400 kg\""))
    assert cli.main(["drop", str(bad)]) == 2
    assert "stroke_max" in capsys.readouterr().err
