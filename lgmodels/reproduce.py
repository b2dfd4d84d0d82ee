"""Run the papers' notebooks with papermill, each into a staging folder swapped in on success.

Each notebook ``notebooks/<seed>_<topic>.ipynb`` runs with
``$LGMODELS_OUTPUT_DIR`` (and, while the notebooks still take one, its
``output_dir`` parameter) pointing at ``results/.<seed>.staging-<pid>/``, where
it writes ``reproduction.csv``, ``assumptions.csv`` and its figures; the
executed notebook and its HTML go there too, then ``manifest.json``
(parameters, code version, input hashes, library versions, time, and the hash
of every file). Only then is the staging folder swapped into
``results/<seed>/``: a failed or interrupted run leaves the previous
generation whole (a failed run's folder is kept in ``results/.failed/<seed>/``
for inspection; an interrupted one is removed). ``results/summary.csv`` and
``index.html`` are rewritten (:mod:`lgmodels.report`) only when every chosen
notebook succeeded.

Where the results go is an option of the command (``--results DIR``), never a
notebook parameter: ``-p output_dir ...`` is refused.

``jobs`` notebooks run at once (``--jobs N``; default :func:`default_jobs`), each
in its own kernel and staging folder, longest first (by the ``seconds`` of each
study's last manifest): the kernels' environments are their own (nothing here
changes ``os.environ``), so the files written do not depend on ``jobs`` or on
the order the notebooks finish in. After a failure no further notebook starts;
those already running finish. The notebooks' Dask sweeps share one local cluster
started for the run (its address in each kernel's ``$LGMODELS_DASK_SCHEDULER``;
none when that variable is already set): its workers import the library once for
every notebook.
"""

from __future__ import annotations

import ast
import datetime as _dt
import hashlib
import importlib.metadata
import json
import logging
import os
import platform
import shutil
import signal
import subprocess
import sys
import time
import threading
import uuid
from concurrent.futures import ThreadPoolExecutor, wait
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from lgmodels import paths
from lgmodels.report import MANIFEST, report, sha256, write_atomic

__all__ = ["reproduce", "run_study", "Study", "studies", "select", "parse_value",
           "notebook_parameters", "check_parameters", "code_version", "package_hash",
           "input_hashes", "library_versions", "build_manifest", "swap_in", "render_html",
           "ReproduceError", "UnknownParameterError", "Interrupted", "OUTPUT_PARAMETER",
           "KERNEL_LOG", "LIBRARIES", "default_jobs", "longest_first", "paper_modules"]

#: the notebooks' transitional parameter; the folder is the command's ``--results`` option
OUTPUT_PARAMETER = "output_dir"
#: the kernel process's stderr, kept with a failed run only
KERNEL_LOG = ".kernel-stderr.log"
#: library versions recorded in each manifest
LIBRARIES = ("numpy", "scipy", "pandas", "matplotlib", "pymunk", "papermill", "nbclient",
             "ipykernel", "dask", "distributed", "pint")


class ReproduceError(RuntimeError):
    """A notebook failed or was asked for something it does not take."""


class UnknownParameterError(ReproduceError, ValueError):
    """A papermill parameter that the notebook's parameters cell does not define."""


@dataclass(frozen=True)
class Study:
    """One paper's notebook.

    Attributes
    ----------
    seed : str, the paper's number (``"004"``); path : Path, its ``<seed>_*.ipynb`` notebook
    """

    seed: str
    path: Path

    def results(self, results: Path | None = None) -> Path:
        """Its folder under ``results`` (default :func:`lgmodels.paths.results_dir`).

        Parameters
        ----------
        results : Path, optional: the results folder
        """
        return (Path(results) if results is not None else paths.results_dir()) / self.seed


def studies(notebooks: Path | None = None) -> list[Study]:
    """Every ``<seed>_*.ipynb`` notebook, by seed.

    Parameters
    ----------
    notebooks : Path, optional: the folder (default :func:`lgmodels.paths.notebooks_dir`)
    """
    notebooks = notebooks if notebooks is not None else paths.notebooks_dir()
    found = sorted(p for p in notebooks.glob("[0-9][0-9][0-9]_*.ipynb"))
    return [Study(p.name[:3], p) for p in found]


def select(papers: list[str], available: list[Study]) -> list[Study]:
    """The studies named by seed (``004``) or notebook stem; all when ``papers`` is empty.

    Parameters
    ----------
    papers : list[str], seeds or notebook stems; available : list[Study], what there is
    """
    if not papers:
        return available
    chosen = []
    for name in papers:
        hit = [s for s in available if name in (s.seed, s.path.stem, s.path.name)]
        if not hit:
            known = ", ".join(s.seed for s in available)
            raise ReproduceError(f"unknown paper {name!r}; known: {known}")
        chosen.extend(hit)
    return chosen


def parse_value(text: str):
    """A ``-p NAME VALUE`` value: a Python literal if it parses as one, else the string.

    Parameters
    ----------
    text : str, the value as typed
    """
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        return text


def notebook_parameters(study: Study) -> dict:
    """The names papermill finds in the notebook's parameters cell.

    Parameters
    ----------
    study : Study, the paper's notebook
    """
    import papermill as pm

    return dict(pm.inspect_notebook(str(study.path)))


def check_parameters(study: Study, params: dict) -> None:
    """Raise if ``params`` names a parameter the notebook does not take, or ``output_dir``.

    Parameters
    ----------
    study : Study, the paper's notebook; params : dict, ``{name: value}`` given with ``-p``
    """
    if OUTPUT_PARAMETER in params:
        raise UnknownParameterError(
            f"-p {OUTPUT_PARAMETER}: output locations are options of the command, not notebook "
            "parameters: use 'lgmodels reproduce --results DIR'")
    known = notebook_parameters(study)
    unknown = sorted(set(params) - set(known))
    if unknown:
        raise UnknownParameterError(
            f"{study.path.name}: unknown parameter(s) {', '.join(unknown)}; "
            f"it takes: {', '.join(sorted(set(known) - {OUTPUT_PARAMETER}))}")


# -- the manifest ---------------------------------------------------------------------------
def code_version() -> dict:
    """``{"commit": sha or "unknown", "dirty": bool}`` of the checkout."""
    def git(*args):
        return subprocess.run(["git", "-C", str(paths.ROOT), *args], capture_output=True,
                              text=True, timeout=20)
    try:
        head = git("rev-parse", "HEAD")
        status = git("status", "--porcelain", "--untracked-files=no")
    except (OSError, subprocess.SubprocessError):
        return {"commit": "unknown", "dirty": True}
    if head.returncode != 0:
        return {"commit": "unknown", "dirty": True}
    return {"commit": head.stdout.strip(), "dirty": bool(status.stdout.strip())}


def package_hash() -> str:
    """One hash over the lgmodels package's source files (names and contents)."""
    h = hashlib.sha256()
    pkg = Path(__file__).resolve().parent
    for f in sorted(pkg.rglob("*.py")):
        h.update(str(f.relative_to(pkg)).encode())
        h.update(f.read_bytes())
    return h.hexdigest()


def input_hashes(study: Study) -> dict:
    """The notebook, ``data/<seed>/*.csv`` and the package source, by sha256.

    Parameters
    ----------
    study : Study, the paper's notebook
    """
    out = {f"notebooks/{study.path.name}": sha256(study.path)}
    for csv in sorted((paths.data_dir() / study.seed).glob("*.csv")):
        out[f"data/{study.seed}/{csv.name}"] = sha256(csv)
    out["lgmodels (package source)"] = package_hash()
    return out


def library_versions() -> dict:
    out = {"python": platform.python_version()}
    for name in LIBRARIES:
        try:
            out[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def build_manifest(study: Study, params: dict, folder: Path, started: str,
                   seconds: float) -> dict:
    """What made ``folder``: parameters, code, inputs, libraries, time, and every file's hash.

    Parameters
    ----------
    study : Study, the paper's notebook; params : dict, the ``-p`` parameters
    folder : Path, the executed study's folder; started : str, ISO start time
    seconds : float [s] run time
    """
    files = {p.name: sha256(p) for p in sorted(folder.iterdir())
             if p.is_file() and p.name != MANIFEST}
    return {"seed": study.seed, "run_id": uuid.uuid4().hex, "time": started,
            "seconds": round(seconds, 2), "parameters": params, "code": code_version(),
            "inputs": input_hashes(study), "libraries": library_versions(), "files": files}


# -- running --------------------------------------------------------------------------------
def _ipc_kernel_manager(started: list, stderr_log: Path, env: dict | None = None):
    """A kernel manager on IPC sockets in a private temporary folder: no TCP ports, hence no
    ipykernel "running over TCP without encryption" warning. The kernel process's own
    stderr (its log, and the tracebacks of a kernel stopped mid-cell) goes to
    ``stderr_log``, not the console; the cells' output is in the notebook as always.
    ``env`` is added to the kernel's environment (this process's own is left alone, so
    that notebooks running at once each see their own folders). Each instance is
    appended to ``started`` so that an interrupted run can stop its kernel
    (:func:`_stop_kernels`)."""
    import tempfile

    from jupyter_client import AsyncKernelManager
    from traitlets import default

    class IPCKernelManager(AsyncKernelManager):
        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            started.append(self)

        async def _async_launch_kernel(self, kernel_cmd, **kw):
            with open(stderr_log, "ab") as log:
                kw["stderr"] = log
                kw["env"] = {**(kw.get("env") or os.environ), **(env or {})}
                await super()._async_launch_kernel(kernel_cmd, **kw)

        @default("transport")
        def _transport_default(self):
            return "ipc"

        @default("ip")
        def _ip_default(self):
            return os.path.join(tempfile.gettempdir(), f"lgmodels-kernel-{uuid.uuid4().hex[:8]}")

    return IPCKernelManager


def _stop_kernels(started: list) -> None:
    """Kill each kernel's process group (its Dask workers too) and remove its connection and
    socket files. An interrupt unwinds papermill's event loop before its own clean-up runs,
    so this is done here, synchronously."""
    while started:
        km = started.pop()
        proc = getattr(getattr(km, "provisioner", None), "process", None)
        if proc is not None and proc.poll() is None:
            try:
                # the kernel leads its own session; SIGKILL, because a kernel stopped
                # mid-cell by SIGTERM prints its own tracebacks and it holds nothing to save
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait(timeout=5)
            except (ProcessLookupError, PermissionError, subprocess.TimeoutExpired):
                pass
        for cleanup in (km.cleanup_connection_file, km.cleanup_ipc_files):
            try:
                cleanup()
            except OSError:
                pass


def _progress(seed: str, slot: int = 0) -> dict:
    """papermill's per-cell progress bar (a bar on a terminal, a line every 10 s in a log);
    ``slot``: its line on a terminal when notebooks run at once."""
    tty = sys.stderr.isatty()
    bar = {"desc": f"[{seed}] cells", "unit": "cell", "file": sys.stderr, "leave": False,
           "mininterval": 0.5 if tty else 10.0, "ascii": not tty}
    if tty and slot:
        bar["position"] = slot      # its own line (a log gets plain lines: no cursor moves)
    return bar


class Interrupted(KeyboardInterrupt):
    """SIGTERM, turned into the same clean stop as Ctrl-C."""


@contextmanager
def _terminate_as_interrupt():
    """While running, SIGTERM unwinds like Ctrl-C so the kernel is shut down and staging removed."""
    def handler(signum, frame):
        raise Interrupted(f"signal {signum}")
    try:
        previous = signal.signal(signal.SIGTERM, handler)
    except ValueError:  # not the main thread: leave signals alone
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def swap_in(staging: Path, target: Path) -> None:
    """Replace ``target`` by ``staging`` (two renames on one file system; the old one removed).

    Parameters
    ----------
    staging : Path, the new folder; target : Path, the folder it replaces
    """
    old = target.with_name(f".{target.name}.old-{os.getpid()}")
    if target.exists():
        os.replace(target, old)
    os.replace(staging, target)
    shutil.rmtree(old, ignore_errors=True)


def _keep_failed(staging: Path, results: Path, seed: str) -> Path:
    failed = results / ".failed" / seed
    shutil.rmtree(failed, ignore_errors=True)
    failed.parent.mkdir(parents=True, exist_ok=True)
    os.replace(staging, failed)
    return failed


def run_study(study: Study, params: dict, results: Path | None = None, log=print,
              position: str = "", slot: int = 0, kernels: list | None = None,
              progress: bool = True, scheduler: str | None = None) -> Path:
    """Execute one notebook through a staging folder into ``results/<seed>/``.

    Returns the executed notebook's path in ``results/<seed>/``.

    Parameters
    ----------
    study : Study, the paper's notebook; params : dict, ``-p`` parameters
    results : Path, optional: the results folder
    log : callable, prints a progress line; position : str, ``"[2/5]"`` shown in it
    slot : int [-] line of its progress bar on a terminal (notebooks running at once)
    kernels : list, optional: its kernel manager is appended here (to stop it from outside)
    progress : bool, show papermill's per-cell progress bar
    scheduler : str, optional: a Dask scheduler's address for the notebook's sweeps (given to
        its kernel as ``$LGMODELS_DASK_SCHEDULER``; default: the kernel inherits this process's)

    Raises
    ------
    ReproduceError     if a cell fails (``results/<seed>/`` is left as it was)
    KeyboardInterrupt  on Ctrl-C or SIGTERM (the kernel is shut down, staging removed)
    """
    import papermill as pm
    from papermill.exceptions import PapermillExecutionError

    results = Path(results) if results is not None else paths.results_dir()
    check_parameters(study, params)
    results.mkdir(parents=True, exist_ok=True)
    staging = results / f".{study.seed}.staging-{os.getpid()}"
    shutil.rmtree(staging, ignore_errors=True)
    staging.mkdir()
    run_params = dict(params)
    if OUTPUT_PARAMETER in notebook_parameters(study):
        run_params[OUTPUT_PARAMETER] = str(staging)
    out = staging / study.path.name
    started = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
    t0 = time.perf_counter()
    log(f"{position}[{study.seed}] running {study.path.name} ...")
    env = {paths.OUTPUT_ENV: str(staging), paths.RESULTS_ENV: str(results.resolve())}
    if scheduler:
        from lgmodels.sweep import SCHEDULER_ENV

        env[SCHEDULER_ENV] = scheduler
    kernels = [] if kernels is None else kernels
    try:
        pm.execute_notebook(str(study.path), str(out), parameters=run_params,
                            cwd=str(study.path.parent),
                            progress_bar=_progress(study.seed, slot) if progress else False,
                            kernel_name="python3", log_output=False,
                            kernel_manager_class=_ipc_kernel_manager(
                                kernels, staging / KERNEL_LOG, env))
    except PapermillExecutionError as exc:
        _stop_kernels(kernels)
        failed = _keep_failed(staging, results, study.seed)
        raise ReproduceError(
            f"{study.path.name} failed in cell {exc.cell_index} (execution count "
            f"{exc.exec_count}): {exc.ename}: {exc.evalue}; results/{study.seed} left as it "
            f"was; the failed run is in {failed}") from None
    except BaseException:
        _stop_kernels(kernels)
        shutil.rmtree(staging, ignore_errors=True)
        raise
    try:
        seconds = time.perf_counter() - t0
        (staging / KERNEL_LOG).unlink(missing_ok=True)
        render_html(out)
        for f in staging.iterdir():
            f.chmod(0o644)
        manifest = build_manifest(study, params, staging, started, seconds)
        write_atomic(staging / MANIFEST, json.dumps(manifest, indent=1, sort_keys=True))
        swap_in(staging, study.results(results))
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    log(f"[{study.seed}] done in {seconds:.1f} s")
    return study.results(results) / study.path.name


def render_html(notebook: Path) -> Path:
    """The executed notebook as a standalone HTML page beside it (mode 644).

    Parameters
    ----------
    notebook : Path, the executed ``.ipynb``
    """
    import nbformat
    from nbconvert import HTMLExporter

    body, _ = HTMLExporter().from_notebook_node(nbformat.read(str(notebook), as_version=4))
    return write_atomic(notebook.with_suffix(".html"), body)


def _close_thread_loop() -> None:
    """Close the event loop papermill's client opened in this worker thread (it would leak
    its sockets when the thread ends; the next run in the thread opens a new one)."""
    import asyncio

    try:
        loop = asyncio.get_event_loop_policy().get_event_loop()
    except RuntimeError:
        return
    if not loop.is_running() and not loop.is_closed():
        loop.close()


def default_jobs() -> int:
    """Notebooks run at once by default: one per core this process may use, at most 2.

    Measured on the README's 2-core machine ("Run times"), under load from other
    work: two notebooks with 2 jobs took 0.87 (0.67-0.91) of their wall time with 1,
    and never longer; a notebook is one kernel process, so more jobs than cores only
    interleave the same work (not measured).
    """
    try:
        cores = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        cores = os.cpu_count() or 1
    return max(1, min(2, cores))


def longest_first(chosen: list[Study], results: Path) -> list[Study]:
    """``chosen`` by the run time of each one's last manifest, longest first (stable).

    A study without a readable manifest counts as the longest (it runs first:
    nothing says it is short).

    Parameters
    ----------
    chosen : list[Study], the studies to run; results : Path, the results folder
    """
    def seconds(study: Study) -> float:
        try:
            return float(json.loads((study.results(results) / MANIFEST).read_text())["seconds"])
        except (OSError, ValueError, KeyError, TypeError):
            return float("inf")
    return sorted(chosen, key=seconds, reverse=True)


def paper_modules(chosen: list[Study]) -> tuple:
    """The ``lgmodels.papers`` modules of ``chosen`` (``p<seed>_*``), for the workers to import.

    Parameters
    ----------
    chosen : list of Study, the notebooks to run
    """
    import pkgutil

    import lgmodels.papers

    names = [m.name for m in pkgutil.iter_modules(lgmodels.papers.__path__)]
    return tuple(f"lgmodels.papers.{n}" for s in chosen for n in names if n.startswith(f"p{s.seed}_"))


@contextmanager
def _sweep_scheduler(chosen: list[Study], log):
    """The Dask scheduler the notebooks' sweeps share: ``$LGMODELS_DASK_SCHEDULER`` if set
    (yields None: the kernels inherit it), else one local cluster for the whole run
    (:func:`lgmodels.sweep.shared_cluster`, one worker per core, at most 2)."""
    from lgmodels.sweep import SCHEDULER_ENV, shared_cluster

    if os.environ.get(SCHEDULER_ENV):
        yield None
        return
    t0 = time.perf_counter()
    with shared_cluster(default_jobs(), modules=paper_modules(chosen)) as address:
        log(f"sweeps: one local Dask cluster for every notebook ({address}, started in "
            f"{time.perf_counter() - t0:.1f} s)")
        yield address


def _run_all(chosen: list[Study], params: dict, results: Path, log, jobs: int,
             scheduler: str | None = None) -> None:
    """Run ``chosen`` with up to ``jobs`` at once; the first failure stops new starts.

    Raises the first :class:`ReproduceError` once the running notebooks finished; on
    Ctrl-C/SIGTERM stops every running kernel, waits for each run to remove its
    staging folder, and re-raises.
    """
    order = longest_first(chosen, results) if jobs > 1 else chosen
    n = len(order)
    if jobs <= 1:
        for i, study in enumerate(order, 1):
            run_study(study, params, results, log, position=f"({i}/{n}) ", scheduler=scheduler)
        return
    kernels: dict[str, list] = {s.seed: [] for s in order}
    # per-cell bars of notebooks running at once share a terminal by lines; in a log they
    # would interleave cursor moves, so a log gets the per-notebook lines only
    tty = sys.stderr.isatty()
    failed = threading.Event()
    slots = list(range(jobs))
    lock = threading.Lock()

    def one(i: int, study: Study) -> Path | None:
        if failed.is_set():
            return None                        # a failure elsewhere: do not start
        with lock:
            slot = slots.pop(0)
        try:
            return run_study(study, params, results, log, position=f"({i}/{n}) ", slot=slot,
                             kernels=kernels[study.seed], progress=tty, scheduler=scheduler)
        except BaseException:
            failed.set()
            raise
        finally:
            _close_thread_loop()
            with lock:
                slots.append(slot)
                slots.sort()

    pool = ThreadPoolExecutor(max_workers=jobs, thread_name_prefix="lgmodels-reproduce")
    futures = [pool.submit(one, i, study) for i, study in enumerate(order, 1)]
    try:
        wait(futures)          # a failed run has set ``failed``: the queued ones return at once
    except BaseException:
        failed.set()
        # the runs whose kernels are stopped here log "Kernel died ...": expected, not news
        quiet = logging.getLogger("papermill")
        was = quiet.disabled
        quiet.disabled = True
        try:
            for started in kernels.values():  # each run then removes its own staging
                _stop_kernels(started)
            wait(futures)
        finally:
            quiet.disabled = was
        raise
    finally:
        pool.shutdown(wait=True)
    for f in futures:                          # the first failure in start order
        if f.exception() is not None:
            raise f.exception()


def reproduce(papers: list[str], params: dict, results: Path | None = None, log=print,
              jobs: int | None = None) -> int:
    """Run the chosen notebooks, then write the summary; returns a process exit code.

    Parameters
    ----------
    papers : list[str], seeds or notebook stems (all when empty)
    params : dict, ``-p`` parameters for every notebook
    results : Path, optional: the results folder; log : callable, prints progress
    jobs : int [-], optional: notebooks run at once (default :func:`default_jobs`)

    Raises
    ------
    KeyboardInterrupt  on Ctrl-C or SIGTERM, after the running notebook's kernel stopped
    """
    results = Path(results) if results is not None else paths.results_dir()
    with _terminate_as_interrupt():
        try:
            chosen = select(papers, studies())
            if not chosen:
                raise ReproduceError(f"no notebooks found in {paths.notebooks_dir()}")
            jobs = default_jobs() if jobs is None else int(jobs)
            if jobs < 1:
                raise ReproduceError(f"--jobs {jobs}: must be at least 1")
            for study in chosen:
                check_parameters(study, params)
            with _sweep_scheduler(chosen, log) as scheduler:
                _run_all(chosen, params, results, log, min(jobs, len(chosen)), scheduler)
        except ReproduceError as exc:
            print(f"lgmodels reproduce: {exc}", file=sys.stderr)
            return 1
    return report(results, log=log, command="reproduce")
