"""Where the study's files are: the repository root, ``data/`` and ``results/``.

One home for locations, so that the library, the pipeline and the notebooks agree.
``$LGMODELS_DATA`` points the quoted values elsewhere; ``$LGMODELS_OUTPUT_DIR``
is where a notebook run writes (``lgmodels reproduce`` sets it to a staging folder).
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["ROOT", "data_dir", "results_dir", "output_dir", "notebooks_dir"]

#: the checkout (the study is installed editable and reads ``data/`` from here)
ROOT = Path(__file__).resolve().parents[1]
DATA_ENV = "LGMODELS_DATA"
RESULTS_ENV = "LGMODELS_RESULTS"
OUTPUT_ENV = "LGMODELS_OUTPUT_DIR"


def data_dir() -> Path:
    """The quoted values: ``$LGMODELS_DATA`` or ``<root>/data``."""
    env = os.environ.get(DATA_ENV)
    return Path(env) if env else ROOT / "data"


def results_dir() -> Path:
    """The results folder: ``$LGMODELS_RESULTS`` or ``<root>/results``."""
    env = os.environ.get(RESULTS_ENV)
    return Path(env) if env else ROOT / "results"


def notebooks_dir() -> Path:
    """The study's notebooks: ``<root>/notebooks``."""
    return ROOT / "notebooks"


def output_dir(seed: str) -> Path:
    """Where paper ``seed``'s notebook writes: ``$LGMODELS_OUTPUT_DIR`` or ``results/<seed>``.

    The folder is created if it does not exist.

    Parameters
    ----------
    seed : str, the paper's number, e.g. ``"004"``
    """
    env = os.environ.get(OUTPUT_ENV)
    path = Path(env) if env else results_dir() / seed
    path.mkdir(parents=True, exist_ok=True)
    return path
