"""The reproduce pipeline: staging, swap on success, manifests, refused parameters, interrupts."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import nbformat
import pytest

from lgmodels import cli, paths, reproduce as rp
from lgmodels.report import folder_problems, sha256

RECORD = ("item,quantity,unit,paper,model,rel_error,tolerance,tolerance_reason,check,kind,"
          "status,note\\nT1,q,m,1.0,{model},0,0.1,r,within,predicted,reproduced,\\n")


def toy_notebook(path: Path) -> Path:
    """A notebook that writes a record (model = x) and a marker, sleeps ``wait`` s, fails if
    ``fail``; it keeps the transitional ``output_dir`` parameter and prints it."""
    nb = nbformat.v4.new_notebook()
    params = nbformat.v4.new_code_cell("x = 1.0\nwait = 0.0\nfail = False\n"
                                       "output_dir = '../results/123'")
    params.metadata["tags"] = ["parameters"]
    nb.cells = [params, nbformat.v4.new_code_cell(
        "import os, pathlib, time\nout = pathlib.Path(os.environ['LGMODELS_OUTPUT_DIR'])\n"
        f"(out / 'reproduction.csv').write_text('{RECORD}'.format(model=x))\n"
        "(out / 'assumptions.csv').write_text(f'assumption,value\\\\nx,{x}\\\\n')\n"
        "(out / 'started').write_text('')"),
        nbformat.v4.new_code_cell("time.sleep(wait)\nif fail:\n    raise RuntimeError('boom')"),
        nbformat.v4.new_code_cell("print(output_dir)")]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nbformat.write(nb, path)
    return path


@pytest.fixture
def toy(tmp_path):
    return rp.Study("123", toy_notebook(tmp_path / "123_toy.ipynb"))


def snapshot(folder: Path) -> dict:
    return {p.name: sha256(p) for p in sorted(folder.iterdir())}


def test_parse_value():
    assert rp.parse_value("0.9") == 0.9
    assert rp.parse_value("'x'") == "x"
    assert rp.parse_value("../out") == "../out"


def test_studies_and_selection():
    found = rp.studies()
    assert "004" in [s.seed for s in found]
    assert rp.select(["004"], found)[0].seed == "004"
    with pytest.raises(rp.ReproduceError, match="unknown paper '999'"):
        rp.select(["999"], found)


def test_unknown_parameter_is_named():
    study = rp.select(["004"], rp.studies())[0]
    with pytest.raises(ValueError, match="unknown parameter.*bogus"):
        rp.check_parameters(study, {"bogus": 1})


def test_cli_reports_unknown_parameter_without_running(capsys):
    assert cli.main(["reproduce", "004", "-p", "bogus", "1"]) == 1
    assert "bogus" in capsys.readouterr().err


def test_output_dir_parameter_is_refused_with_the_option_to_use(capsys, tmp_path):
    assert cli.main(["reproduce", "004", "-p", "output_dir", str(tmp_path / "x"),
                     "--results", str(tmp_path / "r")]) == 1
    err = capsys.readouterr().err
    assert "-p output_dir" in err and "--results DIR" in err
    assert not (tmp_path / "x").exists() and not (tmp_path / "r").exists()


def test_run_is_staged_swapped_in_and_carries_a_manifest(toy, tmp_path, capsys):
    results = tmp_path / "results"
    executed = rp.run_study(toy, {"x": 2.0}, results, log=lambda *a: None)
    folder = results / "123"
    assert executed == folder / "123_toy.ipynb"
    assert sorted(p.name for p in results.iterdir()) == ["123"]      # no staging left
    manifest = json.loads((folder / "manifest.json").read_text())
    assert manifest["parameters"] == {"x": 2.0}
    assert set(manifest["code"]) == {"commit", "dirty"}
    assert "notebooks/123_toy.ipynb" in manifest["inputs"]
    assert "lgmodels (package source)" in manifest["inputs"]
    assert manifest["libraries"]["pint"] and manifest["time"]
    assert folder_problems(folder) == []
    assert {oct(p.stat().st_mode & 0o777) for p in folder.iterdir()} == {"0o644"}
    # the transitional output_dir parameter was pointed at the staging folder too
    out = [o for c in nbformat.read(executed, 4).cells if c.cell_type == "code"
           for o in c.get("outputs", []) if o.get("name") == "stdout"]
    assert ".123.staging-" in out[-1]["text"]
    assert "cells" in capsys.readouterr().err                         # per-cell progress


def test_failed_run_leaves_the_previous_generation_whole(toy, tmp_path):
    results = tmp_path / "results"
    rp.run_study(toy, {"x": 2.0}, results, log=lambda *a: None)
    before = snapshot(results / "123")
    with pytest.raises(rp.ReproduceError, match=r"123_toy.ipynb failed in cell .*boom.*left"):
        rp.run_study(toy, {"x": 3.0, "fail": True}, results, log=lambda *a: None)
    assert snapshot(results / "123") == before
    assert (results / ".failed" / "123" / "123_toy.ipynb").exists()
    assert folder_problems(results / "123") == []
    # the kernel's own log, kept with the failed run, has no TCP-without-encryption warning
    log = (results / ".failed" / "123" / rp.KERNEL_LOG).read_text()
    assert "without encryption" not in log


def test_kernel_uses_ipc_so_no_tcp_warning(tmp_path):
    km = rp._ipc_kernel_manager([], tmp_path / "log")()
    assert km.transport == "ipc" and os.path.isabs(km.ip)


# a process started from a pytest-xdist worker inherits SIGINT ignored (execnet ignores it), and
# Python then installs no KeyboardInterrupt handler: the drivers restore Ctrl-C's own
DRIVER = """
import signal, sys
from pathlib import Path
from lgmodels import cli, reproduce as rp
signal.signal(signal.SIGINT, signal.default_int_handler)
rp.studies = lambda notebooks=None: [rp.Study('123', Path(sys.argv[1]))]
sys.exit(cli.main(['reproduce', '123', '-p', 'x', '5.0', '-p', 'wait', '60.0',
                   '--results', sys.argv[2]]))
"""


# Ctrl-C at a terminal signals the whole process group: the shared Dask cluster's workers too
@pytest.mark.parametrize("sig, group", [(signal.SIGINT, True), (signal.SIGTERM, False)],
                         ids=["SIGINT to the group (Ctrl-C)", "SIGTERM"])
def test_interrupt_prints_one_line_stops_its_kernel_and_keeps_the_old_results(
        toy, tmp_path, sig, group):
    results = tmp_path / "results"
    rp.run_study(toy, {"x": 2.0}, results, log=lambda *a: None)
    before = snapshot(results / "123")
    # the kernels' sockets in a folder of this test's own (tests on other workers make theirs)
    sockets = tmp_path / "tmp"
    sockets.mkdir()
    proc = subprocess.Popen([sys.executable, "-c", DRIVER, str(toy.path), str(results)],
                            stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONPATH": str(paths.ROOT),
                                 "TMPDIR": str(sockets)}, start_new_session=group)
    deadline = time.monotonic() + 60
    while not list(results.glob(".123.staging-*/started")) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert list(results.glob(".123.staging-*/started")), "the notebook never started"
    staging = next(results.glob(".123.staging-*"))
    assert list(sockets.glob("lgmodels-kernel-*"))                    # the kernel's, live
    if group:
        os.killpg(proc.pid, sig)
    else:
        proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    lines = [l for l in err.replace("\r", "\n").splitlines() if l.strip() and "cells" not in l]
    assert proc.returncode == 130 and lines == ["lgmodels reproduce: interrupted"]
    assert snapshot(results / "123") == before and not staging.exists()
    assert not list(sockets.glob("lgmodels-kernel-*"))                # sockets removed
    assert not (results / "summary.csv").exists()                     # no summary rebuilt


# ---- notebooks at once (--jobs) -----------------------------------------------------------
def two_toys(tmp_path) -> list:
    (tmp_path / "nb").mkdir()
    return [rp.Study(seed, toy_notebook(tmp_path / "nb" / f"{seed}_toy.ipynb"))
            for seed in ("123", "124")]


def test_jobs_run_at_once_each_in_its_own_folder(tmp_path, monkeypatch):
    # two notebooks that each wait until the other has started: they finish only if they
    # ran at the same time; each wrote into its own staging folder (its own environment)
    toys = two_toys(tmp_path)
    monkeypatch.setattr(rp, "studies", lambda notebooks=None: toys)
    results = tmp_path / "results"
    # the second cell waits up to 60 s for the other notebook's marker
    for study, other in zip(toys, reversed(toys)):
        nb = nbformat.read(study.path, 4)
        nb.cells[2].source = (
            f"deadline = time.time() + 60\n"
            f"while not list(pathlib.Path({str(results)!r}).glob('.{other.seed}.staging-*/started'))"
            f" and not (pathlib.Path({str(results)!r}) / {other.seed!r}).exists():\n"
            f"    assert time.time() < deadline, 'the other notebook never ran alongside'\n"
            f"    time.sleep(0.05)\n" + nb.cells[2].source)
        nbformat.write(nb, study.path)
    before = dict(os.environ)
    assert rp.reproduce([], {"x": 4.0}, results, log=lambda *a: None, jobs=2) in (0, 1)
    assert dict(os.environ) == before                                  # left alone
    for study in toys:
        folder = results / study.seed
        assert folder_problems(folder) == []
        manifest = json.loads((folder / "manifest.json").read_text())
        assert manifest["seed"] == study.seed and manifest["parameters"] == {"x": 4.0}
        assert "4.0" in (folder / "reproduction.csv").read_text()
    assert not list(results.glob(".*staging*"))


def test_longest_first_reads_the_last_manifests(tmp_path):
    toys = two_toys(tmp_path) + [rp.Study("125", tmp_path / "nb" / "125_new.ipynb")]
    for study, seconds in zip(toys, (3.0, 40.0)):
        study.results(tmp_path).mkdir(parents=True)
        (study.results(tmp_path) / "manifest.json").write_text(json.dumps({"seconds": seconds}))
    # no manifest (a new paper) runs first: nothing says it is short
    assert [s.seed for s in rp.longest_first(toys, tmp_path)] == ["125", "124", "123"]


def test_a_failure_among_jobs_keeps_every_previous_generation_and_no_summary(
        tmp_path, monkeypatch, capsys):
    toys = two_toys(tmp_path)
    monkeypatch.setattr(rp, "studies", lambda notebooks=None: toys)
    results = tmp_path / "results"
    assert rp.reproduce([], {"x": 2.0}, results, log=lambda *a: None, jobs=2) == 0
    before = {s.seed: snapshot(results / s.seed) for s in toys}
    (results / "summary.csv").unlink()
    assert rp.reproduce([], {"x": 3.0, "fail": True}, results, log=lambda *a: None,
                        jobs=2) == 1
    assert "failed in cell" in capsys.readouterr().err
    assert not (results / "summary.csv").exists()
    assert not list(results.glob(".*staging*"))
    for s in toys:      # failed or never started: its previous generation whole
        assert snapshot(results / s.seed) == before[s.seed]
        assert folder_problems(results / s.seed) == []
    assert list((results / ".failed").iterdir())          # the failed run kept for inspection


def test_jobs_must_be_positive(capsys):
    assert cli.main(["reproduce", "004", "--jobs", "0"]) == 1
    assert "--jobs 0" in capsys.readouterr().err


DRIVER_JOBS = """
import signal, sys
from pathlib import Path
from lgmodels import cli, reproduce as rp
signal.signal(signal.SIGINT, signal.default_int_handler)
rp.studies = lambda notebooks=None: [rp.Study(Path(p).name[:3], Path(p)) for p in sys.argv[1:3]]
sys.exit(cli.main(['reproduce', '-p', 'wait', '60.0', '--jobs', '2', '--results', sys.argv[3]]))
"""


def test_interrupt_with_jobs_stops_every_kernel_and_removes_every_staging(tmp_path):
    toys = two_toys(tmp_path)
    results = tmp_path / "results"
    # the kernels' sockets in a folder of this test's own (tests on other workers make theirs)
    sockets = tmp_path / "tmp"
    sockets.mkdir()
    proc = subprocess.Popen([sys.executable, "-c", DRIVER_JOBS, *(str(s.path) for s in toys),
                             str(results)], stderr=subprocess.PIPE, stdout=subprocess.PIPE,
                            text=True, env={**os.environ, "PYTHONPATH": str(paths.ROOT),
                                 "TMPDIR": str(sockets)})
    deadline = time.monotonic() + 90
    while len(list(results.glob(".*.staging-*/started"))) < 2 and time.monotonic() < deadline:
        time.sleep(0.1)
    assert len(list(results.glob(".*.staging-*/started"))) == 2, "the notebooks never ran"
    assert len({p.name[:25] for p in sockets.glob("lgmodels-kernel-*")}) == 2   # two kernels
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    lines = [l for l in err.replace("\r", "\n").splitlines() if l.strip() and "cells" not in l]
    assert proc.returncode == 130 and lines == ["lgmodels reproduce: interrupted"]
    assert not list(results.glob(".*staging*")) and not (results / "123").exists()
    assert not list(sockets.glob("lgmodels-kernel-*"))
