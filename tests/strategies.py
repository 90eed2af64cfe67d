"""hypothesis strategies for physically plausible quarter cars and vehicles.

Ranges cover road cars from a city car to a heavy saloon (per wheel for the quarter car, as the
paper's App. A and ``ride.vehicle`` say):

=========================  ======================  =====================================
quantity                   range (SI)              note
=========================  ======================  =====================================
ms, sprung mass per wheel  100 .. 1000 kg
mus, unsprung per wheel    10 .. 150 kg            mus/ms from 0.01 to 1.5
ks, wheel rate             5e3 .. 1.5e5 N/m        ride frequencies ~0.4 .. 6 Hz
kt, tire rate              5e4 .. 1e6 N/m
cs, damper                 0 .. 1e4 N*s/m          zeta from 0 to beyond critical
ct, tire damping           0 .. 500 N*s/m
Ms, sprung mass            400 .. 3000 kg
wheelbase                  1.8 .. 4.0 m
lf / wheelbase             0.3 .. 0.7
K / wheelbase              0.3 .. 0.6              dynamic index ~0.4 .. 1.7
=========================  ======================  =====================================

``quarter_car_batches`` and ``vehicle_batches`` draw a whole batch of cars as array-valued
fields, so one hypothesis example checks tens of cars through the vectorised code paths: CI
covers thousands of cars with a few dozen examples (profiles in ``conftest.py``).

``make_special`` is not a strategy: it makes one file-system object of each kind in
``FILE_KINDS`` (regular file, FIFO, directory, socket, links to them, a dangling link, a link
loop, a hard link) for the tests of reading and writing files; only in a temporary directory.
"""

from __future__ import annotations

import os
import socket

import numpy as np
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import ride
from ride import Q_

RANGES = {
    "ms": (100.0, 1000.0, "kg"),
    "mus": (10.0, 150.0, "kg"),
    "ks": (5e3, 1.5e5, "N/m"),
    "kt": (5e4, 1e6, "N/m"),
    "cs": (0.0, 1e4, "N*s/m"),
    "ct": (0.0, 500.0, "N*s/m"),
}
AXLE_FIELDS = {
    "wheel_rate": "ks",
    "unsprung_mass": "mus",
    "tire_rate": "kt",
    "damping": "cs",
    "tire_damping": "ct",
}


def _floats(lo, hi):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


def _array(n, lo, hi):
    return hnp.arrays(np.float64, n, elements=_floats(lo, hi))


@st.composite
def quarter_cars(draw, *, damped=None):
    """One scalar QuarterCar. ``damped=True``: cs > 0; ``False``: cs = ct = 0."""
    kw = {k: Q_(draw(_floats(lo, hi)), u) for k, (lo, hi, u) in RANGES.items()}
    if damped is False:
        kw["cs"] = kw["ct"] = Q_(0.0, "N*s/m")
    elif damped:
        kw["cs"] = Q_(draw(_floats(50.0, 1e4)), "N*s/m")
    return ride.QuarterCar(**kw)


@st.composite
def quarter_car_batches(draw, *, min_size=16, max_size=128, damped=None):
    """A QuarterCar whose fields are arrays of one shape ``(n,)``: n cars at once."""
    n = draw(st.integers(min_size, max_size))
    kw = {k: Q_(draw(_array(n, lo, hi)), u) for k, (lo, hi, u) in RANGES.items()}
    if damped is False:
        kw["cs"] = kw["ct"] = Q_(np.zeros(n), "N*s/m")
    elif damped:
        kw["cs"] = Q_(draw(_array(n, 50.0, 1e4)), "N*s/m")
    return ride.QuarterCar(**kw)


#: Ordinary dampers (zeta roughly 0.05 .. 1): for whole-vehicle analyses such as the report.
DAMPED = {"cs": (300.0, 3000.0, "N*s/m"), "ct": (0.0, 200.0, "N*s/m")}


def _axle(draw, n, damped=False):
    shape = () if n is None else n
    kw = {}
    for field, key in AXLE_FIELDS.items():
        lo, hi, u = (DAMPED if damped and key in DAMPED else RANGES)[key]
        mag = draw(_floats(lo, hi)) if n is None else draw(_array(shape, lo, hi))
        kw[field] = Q_(mag, u)
    return ride.Axle(**kw)


def _vehicle(draw, n, damped=False):
    def value(lo, hi):
        return draw(_floats(lo, hi)) if n is None else draw(_array(n, lo, hi))

    Ms = value(400.0, 3000.0)
    l = value(1.8, 4.0)
    lf = value(0.3, 0.7) * l
    K = value(0.3, 0.6) * l
    inertia = draw(st.sampled_from(["J", "K"]))
    form = (
        {"pitch_inertia": Q_(Ms * K**2, "kg*m**2")}
        if inertia == "J"
        else {"pitch_radius_of_gyration": Q_(K, "m")}
    )
    return ride.Vehicle(
        sprung_mass=Q_(Ms, "kg"),
        wheelbase=Q_(l, "m"),
        lf=Q_(lf, "m"),
        front=_axle(draw, n, damped),
        rear=_axle(draw, n, damped),
        **form,
    )


@st.composite
def vehicles(draw, *, damped=False):
    """One scalar Vehicle (either inertia form); ``damped=True``: ordinary dampers."""
    return _vehicle(draw, None, damped)


@st.composite
def vehicle_batches(draw, *, min_size=16, max_size=128):
    """A Vehicle whose fields are arrays of shape ``(n,)``."""
    return _vehicle(draw, draw(st.integers(min_size, max_size)))


def element(car, i):
    """The ``i``-th car of a batch, as a scalar QuarterCar or Vehicle."""
    if isinstance(car, ride.QuarterCar):
        return ride.QuarterCar(
            **{k: Q_(getattr(car, k).magnitude[i], getattr(car, k).units) for k in RANGES}
        )

    def pick(q):
        return Q_(np.broadcast_to(q.magnitude, car.shape)[i], q.units)

    def axle(a):
        return ride.Axle(**{k: pick(getattr(a, k)) for k in AXLE_FIELDS})

    form = (
        {"pitch_inertia": pick(car.pitch_inertia)}
        if car.pitch_inertia is not None
        else {"pitch_radius_of_gyration": pick(car.pitch_radius_of_gyration)}
    )
    return ride.Vehicle(
        sprung_mass=pick(car.sprung_mass),
        wheelbase=pick(car.wheelbase),
        lf=pick(car.lf),
        front=axle(car.front),
        rear=axle(car.rear),
        **form,
    )


def random_quarter_cars(n, seed):
    """n damped quarter cars (array-valued fields, numpy-seeded) over the ranges above: for
    tests of the quarter-car paths against independent ones over many cars."""
    rng = np.random.default_rng(seed)
    return ride.QuarterCar(
        ms=Q_(rng.uniform(100, 1000, n), "kg"),
        mus=Q_(rng.uniform(10, 150, n), "kg"),
        ks=Q_(rng.uniform(5e3, 1.5e5, n), "N/m"),
        kt=Q_(rng.uniform(5e4, 1e6, n), "N/m"),
        cs=Q_(rng.uniform(100, 1e4, n), "N*s/m"),
        ct=Q_(rng.uniform(0, 500, n), "N*s/m"),
    )


def random_vehicles(n, seed=0):
    """n damped vehicles (array-valued fields, numpy-seeded, not hypothesis) over the ranges
    above, with ordinary dampers: for tests against independent solvers over many vehicles."""
    rng = np.random.default_rng(seed)
    u = lambda lo, hi: rng.uniform(lo, hi, n)  # noqa: E731
    l = u(1.8, 4.0)

    def axle():
        return ride.Axle(
            wheel_rate=Q_(u(5e3, 1.5e5), "N/m"),
            unsprung_mass=Q_(u(10, 150), "kg"),
            tire_rate=Q_(u(5e4, 1e6), "N/m"),
            damping=Q_(u(300, 3000), "N*s/m"),
            tire_damping=Q_(u(0, 200), "N*s/m"),
        )

    return ride.Vehicle(
        sprung_mass=Q_(u(400, 3000), "kg"),
        wheelbase=Q_(l, "m"),
        lf=Q_(u(0.3, 0.7) * l, "m"),
        front=axle(),
        rear=axle(),
        pitch_radius_of_gyration=Q_(u(0.3, 0.6) * l, "m"),
    )


#: The kinds of file-system object :func:`make_special` makes, one spelling for every test.
FILE_KINDS = (
    "regular",
    "fifo",
    "directory",
    "socket",
    "symlink-to-regular",
    "symlink-to-fifo",
    "symlink-to-directory",
    "dangling-symlink",
    "symlink-loop",
    "hard-link",
)


def make_special(kind, path, content="old"):
    """Make a file-system object of ``kind`` (one of :data:`FILE_KINDS`) at ``path``, which
    must be in a temporary directory (never a real device or system file); returns a closer
    to call when done (it closes the socket; a no-op for the other kinds).

    ``content`` is the text of the regular file itself, or behind the link to a regular file
    or the hard link. A link's target is ``path`` + ``.real`` beside it, named relatively; a
    hard link's other name is that same ``.real`` file.
    """
    real = path.with_name(path.name + ".real")
    if kind == "regular":
        path.write_text(content)
    elif kind == "fifo":
        os.mkfifo(path)
    elif kind == "directory":
        path.mkdir()
    elif kind == "socket":
        sock = socket.socket(socket.AF_UNIX)
        try:
            sock.bind(str(path))
        except BaseException:
            sock.close()
            raise
        return sock.close
    elif kind == "symlink-to-regular":
        real.write_text(content)
        path.symlink_to(real.name)
    elif kind == "symlink-to-fifo":
        os.mkfifo(real)
        path.symlink_to(real.name)
    elif kind == "symlink-to-directory":
        real.mkdir()
        path.symlink_to(real.name)
    elif kind == "dangling-symlink":
        path.symlink_to(real.name)
    elif kind == "symlink-loop":
        path.symlink_to(path.name)
    elif kind == "hard-link":
        real.write_text(content)
        os.link(real, path)
    else:
        raise ValueError(f"unknown file kind {kind!r}; expected one of {FILE_KINDS}")
    return lambda: None
