"""Loader for the values each paper quotes, kept as CSV with units in ``data/<seed>/``."""

from __future__ import annotations

from dataclasses import dataclass, field

import pandas as pd

from lgmodels.paths import data_dir
from lgmodels.units import SI_UNIT, to_si

__all__ = ["REQUIRED", "load_table", "QuotedValues"]

REQUIRED = ("key", "item", "quantity", "value", "unit")


def load_table(seed: str, name: str) -> pd.DataFrame:
    """One CSV of ``data/<seed>/`` with a ``si_value`` and ``si_unit`` column added.

    Parameters
    ----------
    seed : str, the paper's number (``"004"``); name : str, the file's stem (``"table1"``)

    Raises
    ------
    FileNotFoundError  if the file is missing
    ValueError         if a required column is missing or a unit is unknown
    """
    path = data_dir() / seed / f"{name}.csv"
    df = pd.read_csv(path, dtype={"unit": str, "key": str, "item": str})
    missing = [c for c in REQUIRED if c not in df.columns]
    if missing:
        raise ValueError(f"{path}: missing columns {missing} (need {REQUIRED})")
    df["si_value"] = [to_si(v, u) for v, u in zip(df["value"], df["unit"])]
    df["si_unit"] = [SI_UNIT[u] for u in df["unit"]]
    return df


@dataclass(frozen=True)
class QuotedValues:
    """All quoted values of one paper, looked up by ``table/key``.

    Attributes
    ----------
    seed : str, the paper's number (``"004"``)
    frame : DataFrame, every row of ``data/<seed>/*.csv`` with ``table``, ``si_value``,
        ``si_unit`` columns added
    """

    seed: str
    frame: pd.DataFrame
    #: ``table/key`` -> row as a dict, built once: a look-up is a dictionary access, not a
    #: pandas filter (a model evaluated in a sweep or an optimiser asks thousands of times)
    _rows: dict = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        rows: dict[str, dict] = {}
        duplicated: set[str] = set()
        for row in self.frame.to_dict("records"):
            ref = f"{row['table']}/{row['key']}"
            if ref in rows:
                duplicated.add(ref)
            rows[ref] = row
        for ref in duplicated:       # an ambiguous reference must still fail on use
            rows[ref] = None
        object.__setattr__(self, "_rows", rows)

    @classmethod
    def load(cls, seed: str) -> "QuotedValues":
        """Read every CSV of ``data/<seed>/``.

        Parameters
        ----------
        seed : str, the paper's number (``"004"``)
        """
        frames = []
        for path in sorted((data_dir() / seed).glob("*.csv")):
            df = load_table(seed, path.stem)
            df.insert(0, "table", path.stem)
            frames.append(df)
        if not frames:
            raise FileNotFoundError(f"no CSV files in {data_dir() / seed}")
        return cls(seed, pd.concat(frames, ignore_index=True))

    def _row(self, ref: str) -> dict:
        row = self._rows.get(ref)
        if row is None:
            raise KeyError(f"paper {self.seed}: no unique quoted value {ref!r}")
        return row

    def si(self, ref: str) -> float:
        """The value of ``table/key`` in SI.

        Parameters
        ----------
        ref : str, ``table/key``, e.g. ``"table1/stroke"``
        """
        return float(self._row(ref)["si_value"])

    def item(self, ref: str) -> str:
        """Where the paper gives ``table/key`` (``Table 3, row 2``...).

        Parameters
        ----------
        ref : str, ``table/key``, e.g. ``"table1/stroke"``
        """
        return str(self._row(ref)["item"])

    def quantity(self, ref: str) -> str:
        """What ``table/key`` is.

        Parameters
        ----------
        ref : str, ``table/key``, e.g. ``"table1/stroke"``
        """
        return str(self._row(ref)["quantity"])
