"""Reading the run folder's CSV files, with errors that name the file, line and column."""

import csv
import math
import os

from .errors import RunFolderError


class Table:
    """A CSV file read into columns. Text columns hold str; numeric columns hold float (NaN for
    an empty cell). `lines[i]` is the file line number of row i, for error messages."""

    def __init__(self, path, header, columns, lines):
        self.path = path
        self.header = header
        self.columns = columns
        self.lines = lines

    def __len__(self):
        return len(self.lines)

    def has(self, name):
        return name in self.columns

    def rows(self):
        """Each row as a dict of column name to value."""
        names = self.header
        for i in range(len(self.lines)):
            yield {name: self.columns[name][i] for name in names}


def _parse_number(text, path, line, column):
    text = text.strip()
    if text == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        raise RunFolderError(
            f"{path}:{line}: column '{column}': '{text}' is not a number "
            "(expected a decimal number, or an empty cell where the value does not apply)"
        ) from None


def read_header(path, what=""):
    """The header of a CSV file, column names stripped."""
    if not os.path.isfile(path):
        raise RunFolderError(f"{path}: missing; expected {what or 'this file'}")
    with open(path, newline="", encoding="utf-8") as stream:
        try:
            return [name.strip() for name in next(csv.reader(stream))]
        except StopIteration:
            raise RunFolderError(f"{path}: empty file; expected a header line") from None


def read_table(path, required, numeric=(), what="", integer=()):
    """Reads `path`. `required`: columns that must be in the header; `numeric`: columns parsed
    as numbers wherever present (required or not); `integer`: numeric columns whose values must
    be whole numbers. `what` says what the file is, for the missing-file message."""
    if not os.path.isfile(path):
        raise RunFolderError(f"{path}: missing; expected {what or 'this file'}")
    with open(path, newline="", encoding="utf-8") as stream:
        reader = csv.reader(stream)
        try:
            header = next(reader)
        except StopIteration:
            raise RunFolderError(f"{path}: empty file; expected a header line") from None
        header = [name.strip() for name in header]
        missing = [name for name in required if name not in header]
        if missing:
            raise RunFolderError(
                f"{path}:1: header lacks column(s) {', '.join(missing)}; "
                f"expected at least: {','.join(required)}"
            )
        duplicated = sorted({name for name in header if header.count(name) > 1})
        if duplicated:
            raise RunFolderError(f"{path}:1: column(s) {', '.join(duplicated)} appear twice")
        numeric = set(numeric) | set(integer)
        columns = {name: [] for name in header}
        lines = []
        for record in reader:
            line = reader.line_num
            if not record or (len(record) == 1 and record[0].strip() == ""):
                continue  # a blank line, e.g. at the end of the file
            if record[0].startswith("#end"):
                break  # the end record of a per-run file (docs/running-a-matrix.md), checked by estbench
            if len(record) != len(header):
                raise RunFolderError(
                    f"{path}:{line}: {len(record)} cells, but the header has {len(header)}"
                )
            for name, cell in zip(header, record):
                if name in numeric:
                    value = _parse_number(cell, path, line, name)
                    if name in integer and not (math.isfinite(value) and value == int(value)):
                        raise RunFolderError(
                            f"{path}:{line}: column '{name}': '{cell}' is not a whole number"
                        )
                    columns[name].append(value)
                else:
                    columns[name].append(cell)
            lines.append(line)
    return Table(path, header, columns, lines)
