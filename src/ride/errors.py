"""The library's exceptions.

Every error ``ride`` raises on bad input is a :class:`RideError`, and also a subclass of the
built-in exception a Python user would expect (``TypeError`` for a wrong kind of thing,
``ValueError`` for a wrong value), so ``except ValueError`` keeps working.
"""

from __future__ import annotations

__all__ = [
    "OutputError",
    "ParameterError",
    "ProfileFileError",
    "RideError",
    "ShapeError",
    "UnitsError",
    "VehicleFileError",
]


class RideError(Exception):
    """Base class of every error raised by ``ride``."""


class UnitsError(RideError, TypeError):
    """A quantity has the wrong dimension, or a plain number was given where a unit is due."""


class ParameterError(RideError, ValueError):
    """A value is outside its physical range (NaN, infinite, zero or negative, empty...)."""


class ShapeError(RideError, ValueError):
    """Array-valued arguments whose shapes do not broadcast together."""


class VehicleFileError(RideError, ValueError):
    """A vehicle file or mapping is malformed: unknown, missing or duplicated key, bad value."""


class ProfileFileError(RideError, ValueError):
    """A profile file is malformed: header, units, a row, or the values in it."""


class OutputError(RideError, OSError):
    """A file cannot be written where it was asked for: an empty name, a directory, device or
    FIFO at the path, a file with other hard links, the input file itself, a missing
    directory, a full disk. The message names the path given (never a temporary file)."""
