"""The reproduction record: one row per number a paper states that a study addresses.

Columns and rules are those of DESIGN.md: the paper's value is read from
``data/``, the model's value is computed in the run, the tolerance is fixed
before the comparison (it is part of the row's definition, not of its result),
and each row says whether it is a prediction, a calibration target, arithmetic
on the paper's own values, or an input the paper does not give.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

KINDS = ("predicted", "calibrated", "derived", "assumed")
CHECKS = ("within", "at most", "at least")
STATUSES = ("reproduced", "depends", "differs", "not reproducible")
COLUMNS = ["item", "quantity", "unit", "paper", "model", "model_low", "model_high", "rel_error",
           "tolerance", "tolerance_reason", "check", "kind", "status", "deciding_assumption",
           "null_model", "discriminating", "duplicate_of", "note", "row_id"]

__all__ = ["KINDS", "CHECKS", "STATUSES", "COLUMNS", "Criterion", "ReproductionRecord"]


@dataclass(frozen=True)
class Criterion:
    """How a row is judged, fixed before the model runs.

    ``within``: ``|model - paper| <= tolerance * |paper|`` (``absolute``:
    ``<= tolerance``); ``at most``/``at least``: a bound from the paper's text,
    ``model <= paper (1 + tolerance)`` or ``model >= paper (1 - tolerance)``.

    Attributes
    ----------
    tolerance : float [-] relative, or in the row's SI unit when ``absolute``
    reason : str, where the tolerance comes from
    check : str, ``"within"``, ``"at most"`` or ``"at least"``
    absolute : bool, the tolerance is absolute (in the row's unit), not relative
    """

    tolerance: float
    reason: str
    check: str = "within"
    absolute: bool = False

    def __post_init__(self):
        if self.check not in CHECKS:
            raise ValueError(f"check = {self.check!r} must be one of {CHECKS}")
        if not (self.tolerance >= 0 and math.isfinite(self.tolerance)):
            raise ValueError(f"tolerance = {self.tolerance!r} [-] must be finite and >= 0")

    def passes(self, paper: float, model: float) -> bool:
        """Whether ``model`` meets this criterion against ``paper``.

        Parameters
        ----------
        paper, model : float [``unit``] the paper's and our value, in the row's SI unit
        """
        if self.check == "within":
            allowed = self.tolerance if self.absolute else self.tolerance * abs(paper)
            return abs(model - paper) <= allowed
        if self.check == "at most":
            return model <= paper + (self.tolerance if self.absolute
                                     else self.tolerance * abs(paper))
        return model >= paper - (self.tolerance if self.absolute else self.tolerance * abs(paper))

    def margin(self, paper: float, model: float) -> float:
        """Signed distance of ``model`` to this criterion's limit [unit of the row].

        Parameters
        ----------
        paper, model : float [``unit``] the paper's and our value, in the row's SI unit

        Positive when the criterion passes, negative when it fails, zero on the limit:
        the quantity whose sign change locates where a verdict flips.
        """
        allowed = self.tolerance if self.absolute else self.tolerance * abs(paper)
        if self.check == "within":
            return allowed - abs(model - paper)
        if self.check == "at most":
            return paper + allowed - model
        return model - (paper - allowed)


class ReproductionRecord:
    """Rows of a study's reproduction record, in the order they were added.

    Parameters
    ----------
    seed : str, the paper's number (``"004"``)
    """

    def __init__(self, seed: str):
        self.seed = seed
        self.rows: list[dict] = []
        #: the criterion of each row, by ``row_id`` (to judge the row in other scenarios)
        self.criteria: dict[str, Criterion] = {}

    def add(self, item: str, quantity: str, unit: str, paper: float, model: float | None,
            criterion: Criterion, kind: str, note: str = "", *, row_id: str | None = None,
            null_model: float | None = None, null_note: str = "",
            duplicate_of: str = "") -> dict:
        """Compare ``model`` with ``paper`` under ``criterion`` and append the row.

        ``model = None`` records the item as ``not reproducible`` (``note`` says why).
        A non-finite ``model`` is an error, never a silent row.

        Parameters
        ----------
        item, quantity, unit : str  where the paper gives it, what it is, its SI unit
        paper : float [``unit``] the paper's value (read from ``data/``)
        model : float [``unit``] or None: our value at the nominal assumptions
        criterion : Criterion  fixed before the comparison
        kind : str  one of :data:`KINDS`
        note : str  what the reader needs to know about the row
        row_id : str  stable identifier of the row (default: from item and quantity);
            the robust record matches rows across assumption scenarios by it
        null_model : float [``unit``], optional: a naive estimate (scaling law, calibration point);
            when it meets the tolerance too, the row is flagged not discriminating
        null_note : str  what the naive estimate is (appended to the note)
        duplicate_of : str  ``row_id`` of an earlier row that compares the same model value;
            such a row is shown but not counted again
        """
        if kind not in KINDS:
            raise ValueError(f"kind = {kind!r} must be one of {KINDS}")
        row_id = row_id or _slug(f"{item} {quantity}")
        if row_id in self.criteria:
            raise ValueError(f"row_id = {row_id!r} is already in record {self.seed}")
        if duplicate_of and duplicate_of not in self.criteria:
            raise ValueError(f"{row_id}: duplicate_of = {duplicate_of!r} names no earlier row")
        paper = float(paper)
        if model is None:
            if not note:
                raise ValueError(f"{item}: a not-reproducible row needs a note saying why")
            status, rel = "not reproducible", math.nan
        else:
            model = float(model)
            if not math.isfinite(model):
                raise ValueError(f"{item} ({quantity}): model value {model!r} is not finite")
            rel = (model - paper) / abs(paper) if paper != 0 else math.nan
            status = "reproduced" if criterion.passes(paper, model) else "differs"
        discriminating = math.nan
        if null_model is not None:
            null_model = float(null_model)
            if not math.isfinite(null_model):
                raise ValueError(f"{row_id}: null_model {null_model!r} is not finite")
            discriminating = not criterion.passes(paper, null_model)
            if null_note:
                note = f"{note}; naive estimate: {null_note}" if note else f"naive estimate: {null_note}"
        value = model if model is not None else math.nan
        row = {"item": item, "quantity": quantity, "unit": unit, "paper": paper,
               "model": value, "model_low": value, "model_high": value, "rel_error": rel,
               "tolerance": criterion.tolerance, "tolerance_reason": criterion.reason,
               "check": criterion.check + (" (absolute)" if criterion.absolute else ""),
               "kind": kind, "status": status, "deciding_assumption": "",
               "null_model": null_model if null_model is not None else math.nan,
               "discriminating": discriminating, "duplicate_of": duplicate_of,
               "note": note, "row_id": row_id}
        self.rows.append(row)
        self.criteria[row_id] = criterion
        return row

    def row(self, row_id: str) -> dict:
        """The row with ``row_id``.

        Parameters
        ----------
        row_id : str, the row's ``row_id``
        """
        for r in self.rows:
            if r["row_id"] == row_id:
                return r
        raise KeyError(f"record {self.seed} has no row {row_id!r}")

    def model_values(self) -> dict:
        """``{row_id: model}`` of every row with a model value (what a scenario run returns)."""
        return {r["row_id"]: r["model"] for r in self.rows if math.isfinite(r["model"])}

    def to_dataframe(self):
        """The record as a pandas DataFrame with the DESIGN.md columns."""
        import pandas as pd

        return pd.DataFrame(self.rows, columns=COLUMNS)

    def write_csv(self, path) -> None:
        """Write the record to ``path`` (CSV).

        Parameters
        ----------
        path : Path or str, the CSV file
        """
        self.to_dataframe().to_csv(path, index=False)

    def counts(self) -> dict:
        """Rows per status and per kind, each model quantity once (duplicates not counted).

        ``not discriminating`` counts the reproduced rows whose naive estimate meets the
        tolerance too (they are also in ``reproduced``); ``duplicates`` the rows left out.
        """
        counted = [r for r in self.rows if not r["duplicate_of"]]
        out = {s: sum(r["status"] == s for r in counted) for s in STATUSES}
        out["not discriminating"] = sum(r["status"] == "reproduced" and r["discriminating"] is False
                                        for r in counted)
        for k in KINDS:
            out[k] = sum(r["kind"] == k for r in counted)
        out["rows"] = len(counted)
        out["duplicates"] = len(self.rows) - len(counted)
        return out


def _slug(text: str) -> str:
    """A short identifier from ``text`` (lower case, words joined by ``_``)."""
    words = "".join(c.lower() if c.isalnum() else " " for c in text).split()
    return "_".join(words)
