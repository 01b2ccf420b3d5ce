"""Which kept configurations a time plot shows. A dozen lines on one axis are unreadable, so
when a cell keeps more than MAX_SHOWN configurations and no --config option chooses, each
estimator is shown at its most precise configuration in that cell (lowest velocity RMSE in
leaderboard.csv). --config ESTIMATOR[:NAME=VALUE[;NAME=VALUE]] chooses explicitly."""

import math

from .configurations import parse_params, sort_configs
from .errors import RunFolderError

MAX_SHOWN = 6


def parse_config_spec(text):
    """'kalman:q=0.01' -> ('kalman', [('q', '0.01', 0.01)]); 'kalman' -> ('kalman', [])."""
    estimator, _, settings = text.partition(":")
    estimator = estimator.strip()
    if not estimator:
        raise RunFolderError(f"--config '{text}': expected ESTIMATOR or "
                             "ESTIMATOR:NAME=VALUE[;NAME=VALUE]")
    try:
        return estimator, parse_params(settings)
    except RunFolderError:
        raise RunFolderError(f"--config '{text}': expected ESTIMATOR or "
                             "ESTIMATOR:NAME=VALUE[;NAME=VALUE]") from None


def _matches(config, spec):
    estimator, settings = spec
    if config[0] != estimator:
        return False
    params = {name: (text, value) for name, text, value in parse_params(config[1])}
    for name, text, value in settings:
        if name not in params:
            return False
        have_text, have_value = params[name]
        same = (have_value == value) if math.isfinite(value) and math.isfinite(have_value) \
            else have_text == text
        if not same:
            return False
    return True


def _most_precise(run, cell_key, configs):
    """Per estimator, the configuration with the lowest leaderboard velocity RMSE mean."""
    def rmse(config):
        row = run.leaderboard_rows.get((config, cell_key))
        value = row["vel_rmse_mean"] if row else math.nan
        return value if math.isfinite(value) else math.inf

    best = {}
    for config in sort_configs(configs):
        if config[0] not in best or rmse(config) < rmse(best[config[0]]):
            best[config[0]] = config
    return sort_configs(best.values())


def choose_configs(run, cell, specs):
    """Narrows `cell.files` and sets `cell.selection_note` (a sentence for the caption, or "")."""
    kept = sort_configs(cell.files)
    cell_key = (cell.scenario, cell.rate_hz, cell.sensor)
    if specs:
        chosen = []
        for text in specs:
            spec = parse_config_spec(text)
            found = [c for c in kept if _matches(c, spec)]
            if not found:
                listing = "; ".join(f"{e}:{p}" if p else e for e, p in kept)
                raise RunFolderError(f"--config '{text}': no kept configuration matches in "
                                     f"{cell.describe()} (kept: {listing})")
            chosen += [c for c in found if c not in chosen]
        cell.selection_note = ""
    elif len(kept) > MAX_SHOWN:
        chosen = _most_precise(run, cell_key, kept)
        cell.selection_note = (f"Of the {len(kept)} kept configurations, each estimator at its "
                               "most precise one here (lowest velocity RMSE); --config shows "
                               "others. ")
    else:
        chosen = kept
        cell.selection_note = ""
    cell.files = {config: cell.files[config] for config in sort_configs(chosen)}
