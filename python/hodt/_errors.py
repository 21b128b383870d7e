# SPDX-License-Identifier: GPL-3.0-or-later
"""The exceptions of hodt (raised by the compiled part too)."""


class InputError(ValueError):
    """Bad input: the message names the offending indices (and file and line when known).

    Attributes: file (str or None), line (int or None, 1-based)."""

    def __init__(self, message, file=None, line=None):
        super().__init__(message)
        self.file = file
        self.line = line


class NoTriangulationError(RuntimeError):
    """No order-k triangulation of the domain exists.

    Attribute: lowest_order, the lowest order that has one (None when not searched)."""

    def __init__(self, message, lowest_order=None):
        super().__init__(message)
        self.lowest_order = lowest_order


class CancelledError(RuntimeError):
    """The progress callback returned False: the run was stopped."""
