"""The HTML text of the leaderboard page: one file, its CSS and JavaScript inline, figures
linked relative to the page (figures/NAME), so the folder can be opened from disk or served as
it is. The same folder gives the same bytes (no dates, no absolute paths)."""

import html
import math
import os

from estbench_plot.configurations import parse_params
from estbench_plot.errors import RunFolderError
from estbench_plot.provenance import flatten

from .cells import CELL_COLUMNS, attach_figures, configuration_labels, figure_caption, group_cells
from .columns import describe, shown_columns
from .run_files import FIGURES, LEADERBOARD, PROVENANCE, TUNED_LEADERBOARD

_ASSETS = os.path.dirname(os.path.abspath(__file__))


def _asset(name):
    with open(os.path.join(_ASSETS, name), encoding="utf-8") as stream:
        return stream.read()


def _e(text):
    return html.escape(str(text), quote=True)


def _number(text):
    """(display text, sort value) of a cell: numbers to 4 significant digits, sorted by value;
    other text as it is. An empty cell sorts last either way."""
    try:
        value = float(text)
    except ValueError:
        return text, None
    if not math.isfinite(value):
        return text, None
    if value.is_integer() and abs(value) < 1e15 and "e" not in text.lower():
        return str(int(value)), text
    return f"{value:.4g}", text


def _column_is_numeric(table, name):
    values = [v for v in table.column(name) if v != ""]
    return bool(values) and all(_number(v)[1] is not None for v in values)


class Board:
    """One CSV table prepared for display: its columns, labels and which columns are numbers."""

    def __init__(self, table):
        self.table = table
        self.grouped = table.has(*CELL_COLUMNS)
        self.columns = shown_columns(table.header, self.grouped)
        try:
            self.labels = configuration_labels(table)
        except RunFolderError:  # a params text that is not name=value;...: show it as it is
            self.labels = {}
        self.numeric = {name for name, _ in self.columns
                        if name in table.header and _column_is_numeric(table, name)}

    def _configuration_cell(self, record):
        estimator, params = record.get("estimator", ""), record.get("params", "")
        label = self.labels.get((estimator, params), estimator)
        try:
            settings = [(name, text) for name, text, _ in parse_params(params)]
        except RunFolderError:
            settings = [("params", params)]
        full = f"{estimator} {params}".strip()
        if not settings:
            return (f'<td class="config" data-v="{_e(label)}" title="{_e(full)}">'
                    f'{_e(label)} <span class="none">(no parameters)</span></td>')
        items = "".join(f"<li><code>{_e(n)} = {_e(t)}</code></li>" for n, t in settings)
        return (f'<td class="config" data-v="{_e(label)}" title="{_e(full)}"><details>'
                f"<summary>{_e(label)}</summary><ul>{items}</ul></details></td>")

    def header_html(self):
        cells = []
        for name, primary in self.columns:
            text, description = describe(name)
            kind = "num" if name in self.numeric or name == "rank" else "text"
            extra = "" if primary else ' class="extra"'
            cells.append(f'<th scope="col" data-col="{_e(name)}" data-type="{kind}"{extra} '
                         f'title="{_e(description)}"><button type="button">{_e(text)}'
                         "</button></th>")
        return "<tr>" + "".join(cells) + "</tr>"

    def row_html(self, index):
        record = dict(zip(self.table.header, self.table.rows[index]))
        cells = []
        for name, primary in self.columns:
            extra = "" if primary else ' class="extra"'
            if name == "configuration":
                cell = self._configuration_cell(record)
                cells.append(cell if primary else cell.replace('class="config"',
                                                               'class="config extra"', 1))
                continue
            text = record.get(name, "")
            shown, value = _number(text)
            sort = "" if value is None else f' data-v="{_e(value)}"'
            if value is None and text:
                sort = f' data-v="{_e(text)}"'
            cells.append(f'<td{extra}{sort}>{_e(shown)}</td>')
        return "<tr>" + "".join(cells) + "</tr>"

    def table_html(self, rows, table_id, caption):
        body = "\n".join(self.row_html(i) for i in rows)
        return (f'<table class="board" id="{_e(table_id)}" data-source="{_e(self.table.name)}">'
                f"<caption>{_e(caption)}</caption>\n<thead>{self.header_html()}</thead>\n"
                f"<tbody>\n{body}\n</tbody></table>")


def _figure_html(name):
    path = f"{FIGURES}/{name}"
    return (f'<figure><a href="{_e(path)}"><img src="{_e(path)}" alt="{_e(name)}" '
            f'loading="lazy"></a><figcaption>{_e(figure_caption(name))}: '
            f"<code>{_e(name)}</code></figcaption></figure>")


def _figures_html(names):
    if not names:
        return ""
    return '<div class="figures">' + "".join(_figure_html(n) for n in names) + "</div>"


def _cell_tables(board, cell, prefix):
    parts = []
    for rows, kind, title in ((cell.causal, "causal", "Causal (online) configurations"),
                              (cell.non_causal, "non-causal",
                               "Non-causal (offline) configurations, ranked apart")):
        if rows:
            parts.append(board.table_html(rows, f"{prefix}{cell.anchor}-{kind}",
                                          f"{title} — {cell.title}"))
        else:
            parts.append(f'<p class="none">No {kind} configuration in this cell.</p>')
    return "\n".join(parts)


def _grouped_board_html(board, groups, prefix, with_figures):
    parts = []
    for group in groups:
        parts.append(f'<section class="group"><h3>{_e(group.title)}</h3>')
        for cell in group.cells:
            parts.append(f'<section class="cell" id="{_e(prefix + cell.anchor)}">'
                         f"<h4>{_e(cell.title)}</h4>")
            parts.append(_cell_tables(board, cell, prefix))
            if with_figures:
                parts.append(_figures_html(cell.figures))
            parts.append("</section>")
        if with_figures:  # the error-against-rate figure sums up the group's cells
            parts.append(_figures_html(group.figures))
        parts.append("</section>")
    return "\n".join(parts)


def _cell_index_html(groups, prefix):
    rows = []
    for group in groups:
        links = " ".join(f'<a href="#{_e(prefix + c.anchor)}">{_e(c.rate)} Hz</a>'
                         for c in group.cells)
        rows.append(f"<tr><th scope=\"row\">{_e(group.title)}</th><td>{links}</td></tr>")
    return '<table class="index"><tbody>' + "".join(rows) + "</tbody></table>"


def _provenance_html(provenance):
    if provenance is None:
        return '<p class="none">This run folder has no readable provenance.json.</p>'
    scalars, tables = flatten(provenance)
    items = "".join(f"<tr><th scope=\"row\">{_e(k)}</th><td><code>{_e(v)}</code></td></tr>"
                    for k, v in scalars)
    parts = [f'<p>From <a href="{PROVENANCE}">{PROVENANCE}</a>:</p>',
             f'<table class="plain"><tbody>{items}</tbody></table>']
    for key, records in tables:
        columns = []
        for record in records:
            columns += [c for c in record if c not in columns]
        head = "".join(f"<th scope=\"col\">{_e(c)}</th>" for c in columns)
        body = "".join("<tr>" + "".join(f"<td><code>{_e(r.get(c, ''))}</code></td>"
                                        for c in columns) + "</tr>" for r in records)
        parts.append(f'<table class="plain"><caption>{_e(key)}</caption><thead><tr>{head}'
                     f"</tr></thead><tbody>{body}</tbody></table>")
    return "\n".join(parts)


def _summary(provenance, board):
    facts = []
    if board.grouped:
        cells = {tuple(row[board.table.header.index(c)] for c in CELL_COLUMNS)
                 for row in board.table.rows}
        facts.append(f"{len(cells)} cells (scenario × rate × sensor)")
    if board.labels:
        facts.append(f"{len(board.labels)} configurations")
    if isinstance(provenance, dict):
        for key, text in (("git_commit", "commit"), ("date_utc", "run on"),
                          ("command_line", "command")):
            if isinstance(provenance.get(key), (str, int, float)):
                facts.append(f"{text} <code>{_e(provenance[key])}</code>")
        runs = provenance.get("runs")
        if isinstance(runs, dict) and runs:
            facts.append("runs: " + ", ".join(f"{_e(k)} {_e(v)}" for k, v in runs.items()))
    return " · ".join(facts)


def page_html(name, leaderboard, tuned, provenance, figures, csv_names, has_report):
    """The whole page. `leaderboard`, `tuned` (or None): CsvTables; `figures`: file names in
    figures/; `csv_names`: the CSV files to link."""
    board = Board(leaderboard)
    groups = group_cells(leaderboard) if board.grouped else []
    other_figures = attach_figures(groups, figures) if groups else list(figures)
    links = [f'<a href="{_e(n)}">{_e(n)}</a>' for n in csv_names]
    if has_report:
        links.append('<a href="report.md">report.md</a>')
    if provenance is not None:
        links.append(f'<a href="{PROVENANCE}">{PROVENANCE}</a>')

    body = [f"<header><h1>estbench leaderboard: {_e(name)}</h1>",
            f'<p class="summary">{_summary(provenance, board)}</p>',
            f'<p class="links">Data: {" · ".join(links)}</p></header>',
            '<p class="help">Click a column header to sort by it (again to reverse). Hover a '
            "configuration for its full parameters, or click it to list them. Causal (online) "
            "and non-causal (offline) configurations are ranked and shown apart. CPU columns "
            "(ns) are measured on the run's host and compare only within this run.</p>",
            '<p class="controls"><label><input type="checkbox" id="every-column"> every column '
            f"of {_e(LEADERBOARD)}</label></p>",
            "<main>", '<section id="leaderboard"><h2>Leaderboard</h2>']
    if groups:
        body += [_cell_index_html(groups, ""), _grouped_board_html(board, groups, "", True)]
    else:
        body.append(board.table_html(range(len(leaderboard.rows)), "board-all", LEADERBOARD))
    body.append("</section>")

    if tuned is not None:
        tuned_board = Board(tuned)
        body.append(f'<section id="tuned"><h2>Tuned leaderboard ({_e(TUNED_LEADERBOARD)})</h2>')
        if tuned_board.grouped and tuned.rows:
            tuned_groups = group_cells(tuned)
            body += [_cell_index_html(tuned_groups, "tuned-"),
                     _grouped_board_html(tuned_board, tuned_groups, "tuned-", False)]
        else:
            body.append(tuned_board.table_html(range(len(tuned.rows)), "tuned-all",
                                               TUNED_LEADERBOARD))
        body.append("</section>")

    if other_figures:
        body += ['<section id="figures"><h2>Other figures</h2>', _figures_html(other_figures),
                 "</section>"]
    body += ['<section id="provenance"><h2>Provenance</h2>', _provenance_html(provenance),
             "</section>", "</main>"]
    return ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
            f"<title>estbench leaderboard: {_e(name)}</title>\n"
            f"<style>\n{_asset('page.css')}</style>\n</head>\n<body>\n"
            + "\n".join(body)
            + f"\n<script>\n{_asset('page.js')}</script>\n</body>\n</html>\n")
