"""The one error type the plotting code raises for bad or missing input data."""


class RunFolderError(Exception):
    """A run folder lacks a file, column or value the figures need, or holds a malformed one.

    The message names the file (and line and column where there is one) and what was expected.
    """
