"""One look for every figure: fonts legible at ~800 px width, a fixed colour per estimator,
and byte-stable PNG files."""

import math

import matplotlib
import matplotlib.pyplot as plt
from matplotlib.font_manager import FontProperties
from matplotlib.textpath import TextToPath

from .configurations import KNOWN_ESTIMATOR_ORDER, estimator_sort_key

# The paper's estimators keep their colours in every run; others take the rest in id order.
_PINNED_COLORS = {
    "finite_difference": "#7f7f7f",  # grey
    "kalman": "#1f77b4",             # blue
    "foaw_endfit": "#ff7f0e",        # orange
    "foaw_bestfit": "#2ca02c",       # green
}
_OTHER_COLORS = ("#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22",
                 "#393b79", "#ad494a", "#637939", "#7b4173")
TRUTH_COLOR = "black"
LINESTYLES = ("-", "--", ":", "-.")
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "<", ">", "h")

FIGURE_WIDTH_IN = 8.0   # shown at ~800 px: 100 px per inch, so 10 pt text is ~14 px tall
SAVE_DPI = 150          # 1200 px wide files, sharp when scaled down


def apply_style():
    """Fixed settings, independent of the user's matplotlibrc, so output bytes are stable."""
    matplotlib.rcdefaults()
    plt.rcParams.update({
        "font.family": "DejaVu Sans",
        "font.size": 10,
        "axes.titlesize": 11,
        "axes.labelsize": 10,
        "xtick.labelsize": 9,
        "ytick.labelsize": 9,
        "legend.fontsize": 9,
        "figure.titlesize": 12,
        "axes.grid": True,
        "grid.alpha": 0.35,
        "grid.linewidth": 0.6,
        "lines.linewidth": 1.3,
        "axes.spines.top": False,
        "axes.spines.right": False,
        "figure.dpi": 100,
        "savefig.dpi": SAVE_DPI,
        "svg.hashsalt": "estbench",
        "path.simplify": True,
    })


def estimator_colors(estimators):
    estimators = set(estimators)
    colors = {}
    others = [e for e in sorted(estimators, key=estimator_sort_key) if e not in _PINNED_COLORS]
    for estimator in estimators:
        if estimator in _PINNED_COLORS:
            colors[estimator] = _PINNED_COLORS[estimator]
    for i, estimator in enumerate(others):
        colors[estimator] = _OTHER_COLORS[i % len(_OTHER_COLORS)]
    return colors


class ConfigStyles:
    """Colour by estimator; line style and marker by the configuration's place among that
    estimator's configurations. Built once per run so every figure agrees."""

    def __init__(self, configs):
        self.colors = estimator_colors(estimator for estimator, _ in configs)
        self._rank = {}
        seen = {}
        for config in configs:  # already in the fixed configuration order
            estimator = config[0]
            self._rank[config] = seen.get(estimator, 0)
            seen[estimator] = self._rank[config] + 1

    def color(self, config):
        return self.colors[config[0]]

    def linestyle(self, config):
        return LINESTYLES[self._rank.get(config, 0) % len(LINESTYLES)]

    def marker(self, config):
        return MARKERS[self._rank.get(config, 0) % len(MARKERS)]


def _text_width_in(text, fontsize):
    width_pt, _, _ = TextToPath().get_text_width_height_descent(
        text, FontProperties(family="DejaVu Sans", size=fontsize), ismath=False)
    return width_pt / 72


def legend_columns(labels, fontsize=9, width_in=FIGURE_WIDTH_IN - 0.3, most=4):
    """The most legend columns (up to `most`) whose measured widths fit across the figure.
    matplotlib fills legend columns top to bottom; each column is as wide as its widest label
    plus the handle (2 em), the pad (0.8 em) and the gap to the next column (2 em)."""
    widths = [_text_width_in(label, fontsize) for label in labels]
    em_in = fontsize / 72
    for ncol in range(min(most, len(labels)), 1, -1):
        per_column = math.ceil(len(labels) / ncol)
        columns = [widths[i:i + per_column] for i in range(0, len(widths), per_column)]
        total = sum(max(c) + 2.8 * em_in for c in columns) + 2.0 * em_in * (len(columns) - 1)
        if total <= width_in:
            return ncol
    return 1


def save_figure(figure, path):
    """PNG without the Software/date metadata, so the same data gives the same bytes."""
    figure.savefig(path, format="png", metadata={"Software": None})
    plt.close(figure)


__all__ = ["apply_style", "estimator_colors", "ConfigStyles", "legend_columns", "save_figure",
           "TRUTH_COLOR",
           "FIGURE_WIDTH_IN", "KNOWN_ESTIMATOR_ORDER"]
