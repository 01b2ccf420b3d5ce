"""Reading the files of a run folder that the page shows. Only leaderboard.csv is required;
every column beyond the few the page groups by is shown as it is, so a newer runner's extra
columns (or another tool's CSV beside it) need no change here."""

import csv
import json
import os

from .errors import PageError

LEADERBOARD = "leaderboard.csv"
TUNED_LEADERBOARD = "tuned_leaderboard.csv"  # written by the tuning step, when it ran
PROVENANCE = "provenance.json"
FIGURES = "figures"


class CsvTable:
    """A CSV file as text cells: `header` (names, stripped) and `rows` (lists of str, one per
    data line, each as long as the header); `lines[i]` is the file line of rows[i]."""

    def __init__(self, name, header, rows, lines):
        self.name = name
        self.header = header
        self.rows = rows
        self.lines = lines

    def has(self, *columns):
        return all(column in self.header for column in columns)

    def column(self, name):
        index = self.header.index(name)
        return [row[index] for row in self.rows]

    def records(self):
        return [dict(zip(self.header, row)) for row in self.rows]


def read_csv_table(directory, name, required=()):
    """DIR/name as a CsvTable. PageError when it is missing, empty, lacks a `required` column,
    repeats a column or has a line whose cell count differs from the header's."""
    path = os.path.join(directory, name)
    if not os.path.isfile(path):
        raise PageError(f"{path}: missing; expected the run's {name} (what `estbench run` or "
                        "`estbench leaderboard` writes)")
    with open(path, newline="", encoding="utf-8") as stream:
        reader = csv.reader(stream)
        try:
            header = [cell.strip() for cell in next(reader)]
        except StopIteration:
            raise PageError(f"{path}: empty file; expected a header line") from None
        except csv.Error as error:
            raise PageError(f"{path}:1: not CSV ({error})") from None
        missing = [column for column in required if column not in header]
        if missing:
            raise PageError(f"{path}:1: header lacks column(s) {', '.join(missing)}; expected "
                            f"at least {','.join(required)}")
        repeated = sorted({column for column in header if header.count(column) > 1})
        if repeated:
            raise PageError(f"{path}:1: column(s) {', '.join(repeated)} appear twice")
        rows, lines = [], []
        try:
            for record in reader:
                if not record or (len(record) == 1 and not record[0].strip()):
                    continue  # a blank line
                if len(record) != len(header):
                    raise PageError(f"{path}:{reader.line_num}: {len(record)} cells, but the "
                                    f"header has {len(header)}")
                rows.append([cell.strip() for cell in record])
                lines.append(reader.line_num)
        except csv.Error as error:
            raise PageError(f"{path}:{reader.line_num}: not CSV ({error})") from None
    return CsvTable(name, header, rows, lines)


def csv_files(directory):
    """The CSV files directly in DIR, by name: the page links each one."""
    return sorted(name for name in os.listdir(directory)
                  if name.endswith(".csv") and os.path.isfile(os.path.join(directory, name)))


def read_provenance(directory, warnings):
    """provenance.json as a dict, or None (with a warning) when it is missing or not a JSON
    object: the page is still written, without that section."""
    path = os.path.join(directory, PROVENANCE)
    if not os.path.isfile(path):
        warnings.append(f"{path}: missing; the page has no provenance section")
        return None
    try:
        with open(path, encoding="utf-8") as stream:
            value = json.load(stream)
    except (OSError, ValueError) as error:
        warnings.append(f"{path}: not readable as JSON ({error}); the page has no provenance "
                        "section")
        return None
    if not isinstance(value, dict):
        warnings.append(f"{path}: expected a JSON object; the page has no provenance section")
        return None
    return value


def figure_files(directory):
    """The PNG and SVG files in DIR/figures, by name (none when there is no such folder)."""
    folder = os.path.join(directory, FIGURES)
    if not os.path.isdir(folder):
        return []
    return sorted(name for name in os.listdir(folder)
                  if name.lower().endswith((".png", ".svg")))
