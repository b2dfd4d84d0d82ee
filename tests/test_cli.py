"""``lgmodels drop`` and the command line: exit codes, output folders, atomic outputs, messages."""

import os
from pathlib import Path

import pytest

from lgmodels import cli
from lgmodels.paths import data_dir
from tests.toy_spec import LINEAR


def spec(tmp_path, text=LINEAR, name="g.toml") -> str:
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def outputs(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir()) if folder.exists() else []


def test_ok_drop_exits_0_and_writes_both_files_mode_644(tmp_path, capsys):
    out = tmp_path / "out"
    assert cli.main(["drop", spec(tmp_path), "--out", str(out)]) == cli.EXIT_OK
    assert outputs(out) == ["g.png", "g_timeseries.csv"]
    assert {oct(p.stat().st_mode & 0o777) for p in out.iterdir()} == {"0o644"}
    text = capsys.readouterr().out
    assert "reaction factor N" in text and "bottomed (strut or tyre): no" in text


def test_bottomed_strut_exits_1(tmp_path, capsys):
    soft = LINEAR.replace('stroke_max = "400 mm"', 'stroke_max = "20 mm"')
    assert cli.main(["drop", spec(tmp_path, soft), "--out", str(tmp_path / "o")]) == 1
    assert "bottomed (strut or tyre): strut" in capsys.readouterr().out


def test_tyre_past_its_max_deflection_counts_as_bottomed(tmp_path, capsys):
    tyre = LINEAR.replace('stiffness = "1000 N/mm"', 'stiffness = "1000 N/mm"\nmax_deflection = "2 mm"')
    assert cli.main(["drop", spec(tmp_path, tyre), "--out", str(tmp_path / "o")]) == 1
    assert "bottomed (strut or tyre): tyre" in capsys.readouterr().out


def test_bad_spec_exits_2_with_one_line_and_writes_nothing(tmp_path, capsys):
    bad = LINEAR.replace('"400 mm"', '"400 kg"')
    out = tmp_path / "o"
    assert cli.main(["drop", spec(tmp_path, bad), "--out", str(out)]) == cli.EXIT_BAD_INPUT
    err = capsys.readouterr().err
    assert "[strut] stroke_max" in err and err.count("\n") == 1 and "Traceback" not in err
    assert outputs(out) == []


def _file(t: Path) -> Path:
    (t / "file").write_text("x")
    return t / "file"


@pytest.mark.parametrize("make_out,match", [
    (_file, "is a file"),
    (lambda t: _file(t) / "sub", "cannot be created"),
])
def test_unusable_out_folder_exits_2_before_the_run(tmp_path, capsys, monkeypatch, make_out,
                                                    match):
    from lgmodels.spec import DropSpec

    ran = []
    monkeypatch.setattr(DropSpec, "run", lambda self: ran.append(1))
    out = make_out(tmp_path)
    assert cli.main(["drop", spec(tmp_path), "--out", str(out)]) == cli.EXIT_BAD_INPUT
    err = capsys.readouterr().err
    assert match in err and "--out" in err and "Traceback" not in err
    assert ran == []


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_read_only_out_folder_exits_2(tmp_path, capsys):
    ro = tmp_path / "ro"
    ro.mkdir(mode=0o500)
    assert cli.main(["drop", spec(tmp_path), "--out", str(ro / "x")]) == cli.EXIT_BAD_INPUT


def test_figure_that_cannot_be_saved_leaves_nothing_and_exits_3(tmp_path, capsys, monkeypatch):
    import lgmodels.plotting

    def broken(fig, path):
        raise RuntimeError("disk full")
    monkeypatch.setattr(lgmodels.plotting, "save", broken)
    out = tmp_path / "o"
    assert cli.main(["drop", spec(tmp_path), "--out", str(out)]) == cli.EXIT_INTERNAL
    captured = capsys.readouterr()
    assert "reaction factor N" in captured.out          # the report is printed first
    assert captured.err.strip() == "lgmodels drop: internal error: RuntimeError: disk full"
    assert outputs(out) == []                           # no CSV without its figure


def test_a_dollar_in_the_name_is_text_not_mathtext(tmp_path):
    text = LINEAR.replace('name = "toy gear"', 'name = "gear $1 of $x"')
    assert cli.main(["drop", spec(tmp_path, text), "--out", str(tmp_path / "o")]) == 0
    assert outputs(tmp_path / "o") == ["g.png", "g_timeseries.csv"]


def test_internal_error_is_one_line(tmp_path, capsys, monkeypatch):
    from lgmodels.spec import DropSpec

    def boom(self):
        raise RuntimeError("drop test integration failed near t = 0.1 s")
    monkeypatch.setattr(DropSpec, "run", boom)
    assert cli.main(["drop", spec(tmp_path), "--out", str(tmp_path)]) == cli.EXIT_INTERNAL
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "internal error: RuntimeError" in err


def test_interrupt_is_one_line_exit_130(tmp_path, capsys, monkeypatch):
    from lgmodels.spec import DropSpec

    def interrupted(self):
        raise KeyboardInterrupt
    monkeypatch.setattr(DropSpec, "run", interrupted)
    assert cli.main(["drop", spec(tmp_path), "--out", str(tmp_path)]) == 130
    assert capsys.readouterr().err == "lgmodels drop: interrupted\n"


def test_equivalent_mass_example_runs(tmp_path, capsys):
    path = data_dir() / "examples" / "p004_main_gear_mlw.toml"
    assert cli.main(["drop", str(path), "--out", str(tmp_path)]) == 0
    assert "PARSIFAL main gear" in capsys.readouterr().out


def test_version(capsys):
    with pytest.raises(SystemExit) as info:
        cli.main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.startswith("lgmodels 0.1.0 (git ")


def test_warm_up_runs_every_compiled_path_once(capsys):
    # make env and make test call it: it must succeed and say what it did
    assert cli.main(["warm-up"]) == cli.EXIT_OK
    assert "warm-up: numba's kernels compiled or loaded" in capsys.readouterr().out


def test_warm_up_without_numba_says_so(monkeypatch, capsys):
    from lgmodels.sim import integrate

    monkeypatch.setattr(integrate, "AVAILABLE", False)
    assert cli.main(["warm-up"]) == cli.EXIT_OK
    assert "numba is not importable" in capsys.readouterr().out
