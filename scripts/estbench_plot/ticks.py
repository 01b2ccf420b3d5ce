"""Log axes that show plain numbers at 1, 2 and 5 per decade, so that an axis spanning less
than a decade still has labelled ticks; powers of ten beyond 10⁴ or below 10⁻⁴ as 10^k."""

import math

from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter


def _label(value, _position):
    if value > 0:
        exponent = round(math.log10(value))
        if abs(exponent) >= 4 and math.isclose(value, 10.0 ** exponent, rel_tol=1e-9):
            return f"$10^{{{exponent}}}$"
    return f"{value:g}"


def readable_log_axis(axis, which):
    """`which`: "x" or "y" of an axis already set to log scale, with its data drawn."""
    low, high = sorted(axis.get_xlim() if which == "x" else axis.get_ylim())
    axis_part = axis.xaxis if which == "x" else axis.yaxis
    decades = (high / low) if low > 0 else 1e9
    subs = (1.0, 2.0, 5.0) if decades < 1e3 else (1.0,)
    axis_part.set_major_locator(LogLocator(base=10, subs=subs))
    axis_part.set_major_formatter(FuncFormatter(_label))
    axis_part.set_minor_formatter(NullFormatter())
