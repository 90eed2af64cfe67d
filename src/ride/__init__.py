"""ride: automotive ride and vertical dynamics, the closed forms of SAWE Paper 3521.

Wiegand, B. P., *Mass Properties and Automotive Vertical Dynamics*, SAWE Paper 3521 (2011),
made exact where the paper approximates and corrected where it errs (``docs/errata.md``).

>>> import ride
>>> car = ride.examples.load("jaguar-xk150s")
>>> f"{ride.quarter_car.bounce_frequency(car.front_quarter().ms, car.front_quarter().ks):.4f~P}"
'1.1209 Hz'
"""

from __future__ import annotations

import importlib

from .errors import (
    OutputError,
    ParameterError,
    ProfileFileError,
    RideError,
    ShapeError,
    UnitsError,
    VehicleFileError,
)
from .units import Q_, cpm, g0, ureg
from .vehicle import Axle, QuarterCar, Vehicle

__version__ = "0.2.0"

# Chapter modules load on first attribute access, so `import ride` stays fast (no scipy).
_MODULES = {
    "examples",
    "quarter_car",
    "damping",
    "shock",
    "contact",
    "road",
    "transmissibility",
    "response",
    "models",
    "half_car",
    "full_car",
    "gyro",
    "bounce_pitch",
    "spring_center",
    "conjugate",
    "olley",
    "flat_ride",
    "wheel_step",
    "comfort",
    "display",
    "figures",
    "profile",
    "simulate",
    "reporting",
    "sweeps",
    "envelope",
    "design",
    "plot",
    "cli",
    "units",
    "vehicle",
    "errors",
}

__all__ = [
    "ureg",
    "Q_",
    "cpm",
    "g0",
    "QuarterCar",
    "Axle",
    "Vehicle",
    "report",
    "sweep",
    "optimize",
    "RideError",
    "UnitsError",
    "ParameterError",
    "ShapeError",
    "VehicleFileError",
    "ProfileFileError",
    "OutputError",
    *sorted(_MODULES),
]


def report(vehicle, **options):
    """The whole analysis of a vehicle, chapter by chapter (see :mod:`ride.reporting`)."""
    from .reporting import report as _report

    return _report(vehicle, **options)


def sweep(*args, **kwargs):
    """A labelled parameter sweep (see :mod:`ride.sweeps`)."""
    from .sweeps import sweep as _sweep

    return _sweep(*args, **kwargs)


def optimize(
    vehicle,
    vary,
    objective,
    *,
    constraints=None,
    road_class="C",
    speed="100 km/h",
    loading=None,
    **options,
):
    """The constrained design search over the operating envelope (see :func:`ride.design.optimize`,
    which documents every argument and ``options``)."""
    from .design import optimize as _optimize

    return _optimize(
        vehicle,
        vary,
        objective,
        constraints=constraints,
        road_class=road_class,
        speed=speed,
        loading=loading,
        **options,
    )


def __getattr__(name):
    if name in _MODULES:
        module = importlib.import_module(f".{name}", __name__)
        globals()[name] = module
        return module
    raise AttributeError(f"module 'ride' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | _MODULES)
