"""The previous code, importable beside this one in the same process.

``previous_package(rev)`` extracts ``lgmodels/`` and ``data/`` at git revision
``rev`` into a temporary folder, the package as ``lgmodels_previous`` (its
``lgmodels`` imports rewritten) reading that revision's data, so a benchmark
or a comparison times and checks both codes in one process on the same case
(today's data files may use units the previous code does not read).
"""

from __future__ import annotations

import importlib
import io
import re
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

__all__ = ["PREVIOUS", "previous_package"]

#: main before the compiled integrator (LSODA on float closures)
PREVIOUS = "f886261"
ROOT = Path(__file__).resolve().parents[1]
NAME = "lgmodels_previous"


def previous_package(rev: str = PREVIOUS):
    """The package ``lgmodels_previous`` (lgmodels at ``rev``), or None without git/the commit."""
    if NAME in sys.modules:
        return sys.modules[NAME]
    try:
        tar = subprocess.run(["git", "archive", rev, "lgmodels", "data"], cwd=ROOT,
                             capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    folder = Path(tempfile.mkdtemp(prefix="lgmodels_previous_"))
    with tarfile.open(fileobj=io.BytesIO(tar)) as archive:
        archive.extractall(folder, filter="data")
    (folder / "lgmodels").rename(folder / NAME)
    pattern = re.compile(r"\blgmodels(?=[.\s])")
    for path in (folder / NAME).rglob("*.py"):
        text = path.read_text()
        path.write_text(pattern.sub(NAME, text))
    paths = folder / NAME / "paths.py"   # the previous code reads its own revision's data/
    paths.write_text(paths.read_text().replace("Path(__file__).resolve().parents[1]",
                                               f"Path({str(folder)!r})"))
    sys.path.insert(0, str(folder))
    return importlib.import_module(NAME)
