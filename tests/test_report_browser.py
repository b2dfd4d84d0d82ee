"""The report in a real browser: headless Chromium opens results/index.html from disk.

Set ``LGMODELS_REPORT`` to a report to check (``make test`` points it at the one
built from the notebooks' results); without it a small report is built here.
Skipped, with the reason printed, when no Chromium can be found.
"""

import os
import re
import shutil
import subprocess
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd
import pytest

from lgmodels import report as rpt

BROWSER = next((shutil.which(b) for b in ("chromium", "chromium-browser", "google-chrome")
                if shutil.which(b)), None)
FLAGS = ["--headless", "--window-size=1600,1200", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--allow-file-access-from-files", "--virtual-time-budget=3000"]


def small_report(folder: Path) -> Path:
    seed = folder / "123"
    seed.mkdir(parents=True)
    pd.DataFrame([{"item": "Table 1", "quantity": "q", "unit": "m", "paper": 1.0, "model": 1.01,
                   "rel_error": 0.01, "tolerance": 0.1, "tolerance_reason": "r",
                   "check": "within", "kind": "predicted", "status": "reproduced", "note": ""},
                  {"item": "Fig. 2", "quantity": "p", "unit": "N", "paper": 2.0, "model": 3.0,
                   "rel_error": 0.5, "tolerance": 0.1, "tolerance_reason": "r",
                   "check": "within", "kind": "calibrated", "status": "differs", "note": ""}]
                 ).to_csv(seed / "reproduction.csv", index=False)
    # a multi-panel figure as the notebooks save them (1100 px wide)
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    for ax in axes.ravel():
        ax.plot([0, 1], [0, 1])
    fig.savefig(seed / "fig5_7_adjustment_drop.png", dpi=110)
    plt.close(fig)
    return rpt.write_summary(folder)[1]


def run_browser(*args, user_dir):
    return subprocess.run([BROWSER, *FLAGS, f"--user-data-dir={user_dir}", *args],
                          capture_output=True, text=True, timeout=120)


@pytest.mark.skipif(BROWSER is None, reason="no Chromium found (make test installs Debian's "
                                            "chromium when it can)")
def test_report_renders_with_every_image_and_table(tmp_path):
    page = Path(os.environ.get("LGMODELS_REPORT") or small_report(tmp_path / "results"))
    summary = pd.read_csv(page.parent / "summary.csv", dtype={"seed": str})
    dom = run_browser("--dump-dom", page.resolve().as_uri(), user_dir=tmp_path / "profile")
    assert dom.returncode == 0, dom.stderr[-2000:]
    body = re.search(r"<body([^>]*)>", dom.stdout).group(1)
    data = dict(re.findall(r'data-([a-z-]+)="([^"]*)"', body))
    assert data.get("checked") == "yes", body
    assert int(data["images"]) > 0 and data["broken-images"] == "0"
    assert data["errors"] == "0"
    rows = dict(item.split(":") for item in data["rows"].split(","))
    for seed, n in summary.groupby("seed").size().items():
        assert int(rows[f"record-{seed}"]) == n
    # the columns that make a row's verdict readable are on the page
    columns = data["columns"].split("|")
    for col in ("paper", "model", "model_low", "model_high", "tolerance", "check",
                "tolerance_reason", "status", "deciding_assumption", "range"):
        assert col in columns, columns
    # figures are legible: shown at their own width up to the page's (not shrunk to 560 px)
    for pair in data["figure-widths"].split(","):
        shown, natural = (int(v) for v in pair.split("/"))
        assert shown >= min(natural, 1100) - 2, data["figure-widths"]
    shot = page.parent / "report_screenshot.png"
    run_browser(f"--screenshot={shot}", "--window-size=1600,2400", page.resolve().as_uri(),
                user_dir=tmp_path / "profile2")
    assert shot.exists() and shot.stat().st_size > 10_000
