"""The README's findings are the record's: the block between the record markers must be what
``lgmodels report --readme`` generates from the current ``results/``.

Meant to run after ``make reproduce``: ``make test`` runs it then, with ``LGMODELS_RECORD_CHECK=1``,
and missing results fail it. Without that variable it skips (in the unit-test step the results
folder may hold an older generation than the one the README was written from).
"""

import os

import pytest

from lgmodels import paths
from lgmodels.report import ReportError, readme_block, readme_findings

REQUIRED = os.environ.get("LGMODELS_RECORD_CHECK") == "1"


@pytest.mark.skipif(not REQUIRED, reason="runs after make reproduce (LGMODELS_RECORD_CHECK=1)")
def test_readme_findings_match_the_record():
    results = paths.results_dir()
    try:
        expected = readme_findings(results)
    except ReportError as exc:
        pytest.fail(f"no record to check the README against ({exc}): run make reproduce")
    block = readme_block((paths.ROOT / "README.md").read_text(encoding="utf-8"))
    assert block == expected, ("README findings differ from the record: run "
                               "'lgmodels report --readme' and commit README.md")
