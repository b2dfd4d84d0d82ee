"""Command line: ``lgmodels reproduce [PAPER ...] [-p NAME VALUE ...] [--results DIR] [--jobs N]``,
``lgmodels report [--results DIR] [--readme]``, ``lgmodels drop SPEC.toml [--out DIR]``,
``lgmodels warm-up`` (compiles numba's cached kernels; ``make env`` runs it).

Exit codes of ``lgmodels drop``: 0 the drop ran and nothing bottomed; 1 the strut
or a tyre bottomed; 2 a bad spec or output folder (nothing simulated, nothing
written); 3 an internal error (one line on stderr). ``reproduce`` and ``report``
exit 0 on success and 1 on a failed notebook or an unusable results folder;
any command exits 130 after Ctrl-C (one line, its kernel shut down).
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
import tempfile
from pathlib import Path

__all__ = ["main", "build_parser", "version_text", "check_output_folder", "OutputError", "warm_up",
           "EXIT_OK", "EXIT_BOTTOMED", "EXIT_BAD_INPUT", "EXIT_INTERNAL", "EXIT_INTERRUPTED"]

EXIT_OK, EXIT_BOTTOMED, EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_INTERRUPTED = 0, 1, 2, 3, 130


def version_text() -> str:
    """``lgmodels <version> (git <commit>[, dirty])``."""
    from lgmodels import __version__
    from lgmodels.reproduce import code_version

    code = code_version()
    dirty = ", uncommitted changes" if code["dirty"] else ""
    return f"lgmodels {__version__} (git {code['commit'][:12]}{dirty})"


class _Version(argparse.Action):
    """``--version`` computed only when asked (it runs git)."""

    def __init__(self, option_strings, dest=argparse.SUPPRESS, default=argparse.SUPPRESS,
                 help="print the version and git commit, then exit"):
        super().__init__(option_strings, dest, nargs=0, default=default, help=help)

    def __call__(self, parser, namespace, values, option_string=None):
        print(version_text())
        parser.exit()


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="lgmodels", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action=_Version)
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("reproduce", help="run the papers' notebooks into results/")
    rep.add_argument("papers", nargs="*", help="seeds (004) or notebook names; default all")
    rep.add_argument("-p", "--parameter", nargs=2, action="append", default=[],
                     metavar=("NAME", "VALUE"), help="papermill parameter (repeatable)")
    rep.add_argument("--results", type=Path, default=None,
                     help="results folder (default: the checkout's results/, or $LGMODELS_RESULTS)")
    rep.add_argument("-j", "--jobs", type=int, default=None,
                     help="notebooks run at once, longest first (default: one per core, at "
                          "most 2)")
    rpt = sub.add_parser("report", help="write results/summary.csv and index.html from results/")
    rpt.add_argument("--results", type=Path, default=None, help="results folder (as reproduce)")
    rpt.add_argument("--readme", action="store_true",
                     help="also rewrite README.md's findings between its record markers")
    sub.add_parser("warm-up", help="compile numba's cached kernels (make env runs this once)")
    drop = sub.add_parser("drop", help="drop test of a gear described in a TOML file")
    drop.add_argument("spec", help="TOML specification (see data/examples/)")
    drop.add_argument("--out", type=Path, default=None,
                      help="folder for the CSV and figure (default: results/drops)")
    return parser


class OutputError(OSError):
    """An output folder that cannot be used."""


def check_output_folder(folder: Path) -> Path:
    """Create ``folder`` if needed and prove it writable, before anything runs.

    Parameters
    ----------
    folder : Path, the ``--out`` folder

    Raises
    ------
    OutputError  naming the folder and why (a file, under a file, not writable)
    """
    if folder.exists() and not folder.is_dir():
        raise OutputError(f"--out {folder}: is a file, not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as exc:
        raise OutputError(f"--out {folder}: cannot be created or written "
                          f"({exc.strerror or exc})") from None
    return folder


def _bottomed(res) -> list[str]:
    """What bottomed: the strut on its bump stop, a tyre on its rim (``max_deflection``)."""
    hit = ["strut"] if res.bottomed else []
    if any(e.name == "tyre bottoming" for e in res.events):
        hit.append("tyre")
    return hit


def _write_outputs(res, name: str, folder: Path, stem: str) -> list[Path]:
    """The time series CSV and the figure, both or neither (temporary files renamed last)."""
    from lgmodels.plotting import save

    targets = [folder / f"{stem}_timeseries.csv", folder / f"{stem}.png"]
    temps = []
    try:
        for target in targets:
            fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{target.name}.", suffix=target.suffix)
            os.close(fd)
            temps.append(Path(tmp))
        res.to_dataframe().to_csv(temps[0], index=False)
        # a '$' in a name is text, not matplotlib mathtext
        save(res.plot(label=name.replace("$", r"\$")), temps[1])
        for tmp, target in zip(temps, targets):
            tmp.chmod(0o644)
            os.replace(tmp, target)
    finally:
        for tmp in temps:
            tmp.unlink(missing_ok=True)
    return targets


def _drop(spec_path: str, out: Path | None) -> int:
    from lgmodels.paths import results_dir
    from lgmodels.spec import SpecError, load

    try:
        spec = load(spec_path)
        folder = check_output_folder(out if out is not None else results_dir() / "drops")
        res = spec.run()
    except (SpecError, OutputError) as exc:
        print(f"lgmodels drop: {spec_path}: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    hit = _bottomed(res)
    print(f"{spec.name}\n{res.report()}")
    print(f"  bottomed (strut or tyre): {' and '.join(hit) if hit else 'no'}\n")
    for event in res.events:
        print(f"  {event}")
    print(f"\n{res.audit}\n")
    csv, png = _write_outputs(res, spec.name, folder, Path(spec_path).stem)
    print(f"wrote {csv} and {png}")
    return EXIT_BOTTOMED if hit else EXIT_OK


def warm_up(log=print) -> int:
    """Compile (or load) every cached numba kernel once, so no test or notebook pays the compile.

    Runs a drop test of each example spec (``data/examples/``: the drop's DOPRI5,
    right-hand side, series and peak windows), one paper-003 landing (its compiled
    right-hand side under LSODA), paper 000's calibration and crash runs (the
    rigid-crash RK4), and papers 001's, 002's and 004's nominal records (the skid's
    hinge, soil and damper kernel; the trailing arm's step loop; the planar aircraft). numba writes the machine
    code into the ``__pycache__`` folders of the checkout. Returns 0 (also without
    numba: nothing to compile).

    Parameters
    ----------
    log : callable, prints one line
    """
    import time

    from lgmodels.sim.integrate import AVAILABLE

    if not AVAILABLE:
        log("warm-up: numba is not importable; the simulations use their Python paths")
        return EXIT_OK
    from lgmodels import units as u
    from lgmodels.papers import p000_acap, p001_skid, p002_transport, p003_uav, p004_parsifal
    from lgmodels.paths import data_dir
    from lgmodels.spec import load

    t0 = time.perf_counter()
    for spec in sorted((data_dir() / "examples").glob("*.toml")):
        load(spec).run()
    p003_uav.landing(40e3, 1.5e3, 8 * u.deg).run()
    p000_acap.simulate()
    for paper in (p001_skid, p002_transport, p004_parsifal):
        paper.build_record()
    log(f"warm-up: numba's kernels compiled or loaded from its cache in "
        f"{time.perf_counter() - t0:.1f} s")
    return EXIT_OK


def _reproduce(args) -> int:
    from lgmodels.reproduce import parse_value, reproduce

    params = {name: parse_value(value) for name, value in args.parameter}
    return reproduce(args.papers, params, results=args.results, jobs=args.jobs)


def _report(args) -> int:
    from lgmodels.report import report

    return report(results=args.results, readme=args.readme)


def main(argv: list[str] | None = None) -> int:
    """The ``lgmodels`` command; returns its exit code (``EXIT_*``).

    Parameters
    ----------
    argv : list[str], optional: the arguments (default ``sys.argv[1:]``)
    """
    args = build_parser().parse_args(argv)
    command = {"reproduce": _reproduce, "report": _report,
               "drop": lambda a: _drop(a.spec, a.out), "warm-up": lambda a: warm_up()}[args.command]
    try:
        return command(args)
    except KeyboardInterrupt:
        # the stopped kernels' clients leave asyncio tasks whose exceptions nobody retrieves;
        # asyncio logs each as a traceback when it is collected, up to the interpreter's exit
        # (seen under load): expected after an interrupt, and the promise is one line
        logging.getLogger("asyncio").disabled = True
        print(f"lgmodels {args.command}: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as exc:  # noqa: BLE001 - the promise is one line, not a traceback
        print(f"lgmodels {args.command}: internal error: {type(exc).__name__}: {exc}",
              file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
