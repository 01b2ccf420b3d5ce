"""The one error type of the page code: a run folder lacks what the page needs."""


class PageError(Exception):
    """The message names the file (and line where there is one) and what was expected."""
