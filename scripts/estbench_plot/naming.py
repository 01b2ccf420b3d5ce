"""File names of figures: scenario and sensor names made safe for any file system."""

from .run_folder import format_rate


def slug(text):
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in text) or "_"


def figure_name(kind, scenario, sensor, rate_hz=None, suffix=""):
    rate = f"_{format_rate(rate_hz)}hz" if rate_hz is not None else ""
    return f"{kind}_{slug(scenario)}{rate}_{slug(sensor)}{suffix}.png"
