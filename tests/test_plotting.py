"""The tornado chart draws each row's one-at-a-time range about its nominal value."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from lgmodels.plotting import plot_tornado  # noqa: E402
from tests.test_robust import judged  # noqa: E402


def test_tornado_bars_span_low_to_high_about_the_nominal():
    robust = judged()
    fig = plot_tornado(robust, ["near", "far", "near"])
    visible = [ax for ax in fig.axes if ax.get_visible()]
    assert len(visible) == 3
    bars = visible[0].patches[:4]          # high side then low side, one bar per assumption
    table = robust.tornado("near").head(6).iloc[::-1]
    nominal = robust.record.row("near")["model"]
    highs = [b.get_x() + b.get_width() for b in bars[:2]]
    lows = [b.get_x() + b.get_width() for b in bars[2:4]]
    assert highs == pytest.approx(list(table["model_at_high"]))
    assert lows == pytest.approx(list(table["model_at_low"]))
    assert all(b.get_x() == pytest.approx(nominal) for b in bars)
    plt.close(fig)


def test_tornado_needs_rows():
    with pytest.raises(ValueError, match="no rows"):
        plot_tornado(judged(), [])


def test_show_saves_the_figure_once_and_closes_it(tmp_path):
    """Outside a notebook show() writes the PNG and leaves no figure open (nothing drawn again)."""
    from lgmodels.plotting import show

    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    show(fig, tmp_path / "f.png")
    assert (tmp_path / "f.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not plt.fignum_exists(fig.number)
