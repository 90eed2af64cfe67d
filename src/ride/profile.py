"""Measured and generated road profiles: files, resampling and the International Roughness Index.

A :class:`Profile` is distance ``x`` (strictly increasing, m) and one or two elevation tracks
``z`` (shape ``(N,)`` or ``(2, N)``, left then right), both Quantities, every value finite.

**Files** (:func:`read`, :func:`write`; ``docs/time-domain.md`` shows both):

* CSV with a units header: the first line that is not a ``#`` comment names the columns with
  their units, ``x [m], left [mm], right [mm]`` (``name (unit)`` also works); the first column
  is the distance, the next one or two the elevations; every later row has as many numbers.
* ERD, the text format of UMTRI's Engineering Research Division that road profilers, ProVAL
  and RoadRuf exchange. The subset read: line 1 begins ``ERDFILEV2``; line 2 holds
  comma-separated numbers of which the 1st is the number of channels (tracks, 1 or 2), the 2nd
  the number of samples per channel and the 6th the sample interval (the 7th, when present
  and non-negative, the distance of the first sample; else 0); keyword lines follow, of which
  ``UNITSNAM`` (the channels' units, e.g. ``mm mm``), ``XUNITS`` (distance unit, e.g. ``m``),
  ``TITLE`` and ``LABELS``/``SHORTNAM`` (channel names) are used; a line ``END`` (or
  ``END HEADER``) ends the header; the data follow as text, one sample per line, the channels
  in columns. Binary ERD data (a ``.bin`` file beside the header) are not read.

**IRI** (:func:`iri`): ASTM E1926-08, after Sayers (1995): the golden quarter car (per unit
sprung mass ``k1 = kt/ms = 653 s^-2``, ``k2 = ks/ms = 63.3 s^-2``, ``c = cs/ms = 6 s^-1``,
``mu = mus/ms = 0.15``) at 80 km/h over the profile smoothed by a 250 mm moving average;
the IRI is the average rectified suspension slope ``|zs' - zus'| / V`` in m/km.

References: ASTM E1926-08, *Standard Practice for Computing International Roughness Index of
Roads from Longitudinal Profile Measurements*; Sayers, M. W., "On the calculation of
International Roughness Index from longitudinal road profile", Transportation Research
Record 1501 (1995) 1-12; Sayers, Gillespie and Queiroz, *The International Road Roughness
Experiment*, World Bank Technical Paper 45 (1986) and *Guidelines for Conducting and
Calibrating Road Roughness Measurements*, World Bank Technical Paper 46 (1986).
"""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import numpy as np

from ._io import write_atomic
from ._results import Result
from .errors import ParameterError, ProfileFileError, RideError, ShapeError, UnitsError
from .units import Q_, parse_quantity, to_si, ureg

__all__ = [
    "GOLDEN_CAR",
    "IRI_SPEED",
    "MAX_IRI_SPACING",
    "Profile",
    "ProfileFileError",
    "from_random",
    "iri",
    "read",
    "resample",
    "sample",
    "write",
]

#: ASTM E1926 / Sayers (1995): the golden car per unit sprung mass (kt/ms, ks/ms, cs/ms in SI,
#: mus/ms dimensionless): k1 = 653 s^-2, k2 = 63.3 s^-2, c = 6.0 s^-1, mu = 0.15.
GOLDEN_CAR = {"k1": 653.0, "k2": 63.3, "c": 6.0, "mu": 0.15}
#: The IRI's simulated speed, 80 km/h (m/s).
IRI_SPEED = 80.0 / 3.6
#: Base length of the moving average applied to the profile before the golden car (m).
IRI_BASE = 0.25
#: Length of profile whose average slope initialises the golden car (m): 0.5 s at 80 km/h.
IRI_INIT_LENGTH = 11.0
#: Coarsest sample interval :func:`iri` accepts (m): World Bank TP 46 puts profiles sampled
#: at up to 0.25 m in class 1 and up to 0.5 m in class 2; coarser samples miss the golden
#: car's wheel hop (about 10 Hz, 2.2 m at 80 km/h) and give no IRI the standard recognises.
MAX_IRI_SPACING = 0.5

_LENGTH = ureg.get_dimensionality("m")
_HEADER = re.compile(r"^\s*(?P<name>[^\[\(]*?)\s*[\[\(]\s*(?P<unit>[^\]\)]*?)\s*[\]\)]\s*$")


# --------------------------------------------------------------------------------------------
# The profile
# --------------------------------------------------------------------------------------------


def _first_bad(mask):
    return int(np.flatnonzero(mask)[0])


@dataclasses.dataclass(frozen=True, eq=False, repr=False)
class Profile(Result):
    """A road profile: distance ``x`` and one or two elevation tracks ``z``.

    Parameters
    ----------
    x : Quantity [length], shape (N,)
        Distance along the road, strictly increasing, N >= 2.
    z : Quantity [length], shape (N,) or (2, N)
        Elevation of each track (left, right).
    tracks : tuple of str, optional
        Track names (default ``("z",)`` for one, ``("left", "right")`` for two).
    name : str
        A title (e.g. from the file).

    >>> p = Profile(Q_([0.0, 0.5, 1.0], "m"), Q_([0.0, 2.0, 1.0], "mm"))
    >>> p.ntracks, f"{p.length:~P}", f"{p.dx:~P}"
    (1, '1.0 m', '0.5 m')
    """

    x: object
    z: object
    tracks: tuple = ()
    name: str = ""

    def __post_init__(self):
        x = np.asarray(to_si(self.x, "m any", "x"), dtype=float)
        z = np.asarray(to_si(self.z, "m any", "z"), dtype=float)
        if x.ndim != 1 or x.size < 2:
            raise ShapeError(f"Profile: 'x' has shape {x.shape}; expected (N,) with N >= 2")
        if z.ndim not in (1, 2) or z.shape[-1] != x.size or (z.ndim == 2 and z.shape[0] > 2):
            raise ShapeError(
                f"Profile: 'z' has shape {z.shape}; expected ({x.size},) or (2, {x.size}) "
                "(one or two tracks of the distances 'x')"
            )
        if not np.isfinite(x).all():
            i = _first_bad(~np.isfinite(x))
            raise ParameterError(f"Profile: x[{i}] is {x[i]}; expected finite distances")
        step = np.diff(x)
        if not (step > 0).all():
            i = _first_bad(~(step > 0)) + 1
            raise ParameterError(
                f"Profile: x[{i}] = {x[i]:g} m does not increase from x[{i - 1}] = "
                f"{x[i - 1]:g} m; expected strictly increasing distances"
            )
        bad = ~np.isfinite(z)
        if bad.any():
            idx = np.argwhere(bad)[0]
            where = f"z[{idx[0]}, {idx[1]}]" if z.ndim == 2 else f"z[{idx[0]}]"
            raise ParameterError(
                f"Profile: {where} is {z[tuple(idx)]} at x = {x[idx[-1]]:g} m; expected finite "
                "elevations (fill or cut the gap first)"
            )
        n = 1 if z.ndim == 1 else z.shape[0]
        tracks = tuple(self.tracks) or (("z",) if n == 1 else ("left", "right")[:n])
        if len(tracks) != n:
            raise ShapeError(f"Profile: {len(tracks)} track names for {n} tracks")
        object.__setattr__(self, "x", Q_(x, "m"))
        object.__setattr__(self, "z", Q_(z, "m"))
        object.__setattr__(self, "tracks", tracks)

    @property
    def ntracks(self) -> int:
        """Number of tracks (1 or 2)."""
        return 1 if self.z.magnitude.ndim == 1 else self.z.magnitude.shape[0]

    @property
    def length(self):
        """``x[-1] - x[0]``."""
        x = self.x.magnitude
        return Q_(x[-1] - x[0], "m")

    @property
    def uniform(self) -> bool:
        """True when the samples are equally spaced (to 1e-6 of the spacing)."""
        step = np.diff(self.x.magnitude)
        return bool(np.ptp(step) <= 1e-6 * step.mean())

    @property
    def dx(self):
        """The sample interval of a uniform profile (mean spacing; see :attr:`uniform`)."""
        x = self.x.magnitude
        return Q_((x[-1] - x[0]) / (x.size - 1), "m")

    def track(self, i) -> np.ndarray:
        """SI elevations of track ``i`` (index or name)."""
        z = np.atleast_2d(self.z.magnitude)
        if isinstance(i, str):
            if i not in self.tracks:
                raise ParameterError(f"argument 'track': got {i!r}; the tracks are {self.tracks}")
            i = self.tracks.index(i)
        return z[i]

    def rows(self):
        x = self.x.magnitude
        return [
            ("name", self.name or "(untitled)", ""),
            ("tracks", ", ".join(self.tracks), ""),
            ("samples", x.size, ""),
            ("length", self.length, ""),
            ("dx", self.dx, "uniform" if self.uniform else "mean, not uniform"),
        ]

    def _title(self):
        return "Profile"


def _as_profile(profile, name="profile") -> Profile:
    if not isinstance(profile, Profile):
        raise ParameterError(
            f"argument {name!r}: got {type(profile).__name__}; expected a ride.profile.Profile "
            "(ride.profile.read(path) or ride.profile.from_random(...))"
        )
    return profile


def from_random(length, dx, road_class, *, seed=None, track_width=None, value="mean", w=2.0):
    """A generated profile of an ISO 8608 class (:func:`ride.road.random_profile`).

    With ``track_width`` two correlated tracks from ``ride.road.random_profile_pair`` (the
    full-car module's generator; an error until it exists).

    >>> p = from_random(Q_(100, "m"), Q_(0.25, "m"), "C", seed=1)
    >>> p.ntracks, p.x.size
    (1, 400)
    """
    from . import road

    label = f"ISO 8608 class {road_class} (generated, seed {seed})"
    if track_width is None:
        x, z = road.random_profile(length, dx, road_class, seed=seed, value=value, w=w)
        return Profile(x, z, name=label)
    pair = getattr(road, "random_profile_pair", None)
    if pair is None:
        raise ParameterError(
            "argument 'track_width': two-track profiles need ride.road.random_profile_pair "
            "(the full-car release); leave track_width out for one track"
        )
    x, left, right = pair(length, dx, road_class, track_width, seed=seed)
    z = Q_(np.stack([left.to("m").magnitude, right.to("m").magnitude]), "m")
    return Profile(x, z, name=label)


def resample(profile, dx):
    """The profile linearly interpolated at a uniform spacing ``dx`` from ``x[0]``.

    Linear interpolation is what the simulations and the IRI assume between samples. Going
    coarser does not low-pass the profile first: wavelengths shorter than ``2 dx`` alias.

    >>> p = Profile(Q_([0.0, 1.0, 2.0], "m"), Q_([0.0, 1.0, 0.0], "m"))
    >>> resample(p, Q_(0.5, "m")).z.magnitude.tolist()
    [0.0, 0.5, 1.0, 0.5, 0.0]
    """
    p = _as_profile(profile)
    h = to_si(dx, "m >0", "dx")
    if np.ndim(h):
        raise ParameterError("argument 'dx': expected a scalar spacing")
    x = p.x.magnitude
    count = math.floor((x[-1] - x[0]) / h * (1 + 1e-12)) + 1
    if count < 2:
        raise ParameterError(
            f"argument 'dx': {h:g} m is longer than the profile ({x[-1] - x[0]:g} m)"
        )
    xn = x[0] + h * np.arange(count)
    z = np.atleast_2d(p.z.magnitude)
    zn = np.stack([np.interp(xn, x, zi) for zi in z])  # a loop over the (<= 2) tracks
    return Profile(Q_(xn, "m"), Q_(zn if p.ntracks == 2 else zn[0], "m"), p.tracks, p.name)


# --------------------------------------------------------------------------------------------
# Files
# --------------------------------------------------------------------------------------------


def _unit(text, where, source):
    try:
        q = parse_quantity(f"1 {text}") if text.strip() else None
    except Exception as exc:
        raise UnitsError(f"{source}: {where}: could not parse the unit {text!r} ({exc})") from None
    if q is None or q.dimensionality != _LENGTH:
        got = "no unit" if q is None else f"{text!r} ({q.dimensionality})"
        raise UnitsError(f"{source}: {where}: got {got}; expected a length unit such as m or mm")
    return q.to("m").magnitude


def _numbers(lines, ncol, source, first_line):
    """The data rows as a float array (rows, ncol); an error names the first bad line."""
    rows = []
    for k, line in enumerate(lines):
        text = line.strip()
        if not text or text.startswith("#"):
            continue
        fields = [f for f in re.split(r"[,\s]+", text) if f]
        if len(fields) != ncol:
            raise ProfileFileError(
                f"{source}: line {first_line + k}: {len(fields)} values; expected {ncol} "
                "(one per column of the header)"
            )
        try:
            rows.append([float(f) for f in fields])
        except ValueError:
            raise ProfileFileError(
                f"{source}: line {first_line + k}: {text[:60]!r} is not all numbers"
            ) from None
    if len(rows) < 2:
        raise ProfileFileError(f"{source}: {len(rows)} data rows; expected at least 2")
    data = np.array(rows)
    bad = ~np.isfinite(data)
    if bad.any():
        r, c = np.argwhere(bad)[0]
        raise ProfileFileError(
            f"{source}: data row {r + 1}, column {c + 1}: {data[r, c]}; expected finite values "
            "(a profile with gaps must be filled or cut first)"
        )
    return data


def _checked(x, z, tracks, name, source):
    """A Profile, with its validation errors naming the file."""
    try:
        return Profile(Q_(x, "m"), Q_(z, "m"), tracks, name)
    except RideError as exc:
        raise ProfileFileError(f"{source}: {str(exc).replace('Profile: ', '')}") from None


def _read_csv(text, source):
    lines = text.splitlines()
    start = next((i for i, ln in enumerate(lines) if ln.strip() and not ln.startswith("#")), None)
    if start is None:
        raise ProfileFileError(f"{source}: no header line; expected e.g. 'x [m], z [mm]'")
    names, scales = [], []
    for j, cell in enumerate(lines[start].split(",")):
        m = _HEADER.match(cell)
        if not m:
            raise UnitsError(
                f"{source}: line {start + 1}, column {j + 1} {cell.strip()!r}: no unit; "
                "expected 'name [unit]', e.g. 'x [m]' or 'left [mm]'"
            )
        names.append(m["name"] or f"column {j + 1}")
        scales.append(_unit(m["unit"], f"column {j + 1} {m['name']!r}", source))
    if len(names) not in (2, 3):
        raise ProfileFileError(
            f"{source}: {len(names)} columns; expected distance and one or two elevation tracks"
        )
    data = _numbers(lines[start + 1 :], len(names), source, start + 2) * np.array(scales)
    z = data[:, 1:].T
    title = next((ln.lstrip("#").strip() for ln in lines[:start] if ln.startswith("#")), "")
    return _checked(data[:, 0], z[0] if z.shape[0] == 1 else z, tuple(names[1:]), title, source)


def _read_erd(text, source):
    lines = text.splitlines()
    try:
        head = [float(v) for v in lines[1].replace(",", " ").split()]
        nchan, nsamp, dx = int(head[0]), int(head[1]), head[5]
    except (IndexError, ValueError):
        raise ProfileFileError(
            f"{source}: line 2 of an ERD file: expected NCHAN, NSAMP, ..., DX (comma-separated)"
        ) from None
    x0 = head[6] if len(head) > 6 and head[6] >= 0 else 0.0
    if nchan not in (1, 2):
        raise ProfileFileError(f"{source}: {nchan} channels; expected 1 or 2 profile tracks")
    if not (dx > 0 and math.isfinite(dx)):
        raise ProfileFileError(f"{source}: line 2: sample interval {dx}; expected > 0")
    keys, end = {}, None
    for i in range(2, len(lines)):
        key, rest = lines[i][:8].strip().upper(), lines[i][8:].strip()
        if key.startswith("END"):
            end = i
            break
        keys[key] = rest
    if end is None:
        raise ProfileFileError(f"{source}: no END line closing the ERD header")
    if "UNITSNAM" not in keys or "XUNITS" not in keys:
        missing = " and ".join(k for k in ("UNITSNAM", "XUNITS") if k not in keys)
        raise UnitsError(f"{source}: the ERD header has no {missing} line; units are required")
    units = keys["UNITSNAM"].split()
    if len(units) != nchan:
        raise UnitsError(f"{source}: UNITSNAM gives {len(units)} units for {nchan} channels")
    scales = [_unit(u, f"UNITSNAM channel {j + 1}", source) for j, u in enumerate(units)]
    xscale = _unit(keys["XUNITS"], "XUNITS", source)
    names = (keys.get("SHORTNAM") or keys.get("LABELS") or "").split()
    if len(names) != nchan:
        names = ["z"] if nchan == 1 else ["left", "right"]
    body = lines[end + 1 :]
    if not any(ln.strip() for ln in body):
        raise ProfileFileError(f"{source}: no data after END (binary ERD data are not read)")
    data = _numbers(body, nchan, source, end + 2) * np.array(scales)
    if data.shape[0] != nsamp:
        raise ProfileFileError(
            f"{source}: {data.shape[0]} data rows; the header (line 2) says {nsamp}"
        )
    x = (x0 + dx * np.arange(nsamp)) * xscale
    z = data.T
    return _checked(x, z[0] if nchan == 1 else z, tuple(names), keys.get("TITLE", ""), source)


def _format(path, fmt):
    if fmt is not None:
        if fmt not in ("csv", "erd"):
            raise ParameterError(f"argument 'format': got {fmt!r}; expected 'csv' or 'erd'")
        return fmt
    suffix = Path(path).suffix.lower()
    return "erd" if suffix == ".erd" else "csv"


#: Largest profile file read (256 MB: about 10^7 samples of two tracks as text).
MAX_FILE_BYTES = 1 << 28


def read(path, *, format=None) -> Profile:
    """Read a profile file: CSV with a units header or ERD text (see the module docstring).

    ``format`` ("csv" or "erd") overrides the guess from the extension and the first line.
    """
    from ._io import read_limited

    path = Path(path)
    source = str(path)
    if not path.is_file():
        raise ProfileFileError(f"{source}: not a regular file")
    data = read_limited(path, limit=MAX_FILE_BYTES, error=ProfileFileError, what="profile file")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise ProfileFileError(f"{source}: not a text file (UTF-8 expected)") from None
    fmt = _format(path, format)
    if format is None and text.lstrip().upper().startswith("ERDFILE"):
        fmt = "erd"
    return _read_erd(text, source) if fmt == "erd" else _read_csv(text, source)


def sample() -> Profile:
    """The bundled sample profile (``ride/data/profiles/sample.csv``): GENERATED, not measured
    (ISO 8608 class B, 300 m at 0.1 m, :func:`ride.road.random_profile` seed 13), for examples.

    >>> p = sample()
    >>> p.name.startswith("GENERATED"), f"{iri(p):.2f~P}"
    (True, '4.39 m/km')
    """
    from importlib import resources

    with resources.as_file(resources.files("ride") / "data" / "profiles" / "sample.csv") as f:
        return read(f)


def write(profile, path, *, format=None, unit="mm") -> None:
    """Write a profile as CSV (units header) or ERD text, whole or not at all.

    ERD needs a uniform profile. ``unit`` is the elevation unit written (distances in m).
    """
    p = _as_profile(profile)
    scale = _unit(unit, "argument 'unit'", "write()")
    fmt = _format(path, format)
    x = p.x.magnitude
    z = np.atleast_2d(p.z.magnitude) / scale
    if fmt == "csv":
        head = ", ".join(["x [m]", *(f"{t} [{unit}]" for t in p.tracks)])
        lines = [f"# {p.name}"] if p.name else []
        lines.append(head)
        cols = np.column_stack([x, *z])
        lines += [", ".join(repr(float(v)) for v in r) for r in cols]
    else:
        if not p.uniform:
            raise ParameterError(
                "argument 'profile': ERD needs a uniform spacing; resample(profile, dx) first"
            )
        dx = float(p.dx.magnitude)
        lines = [
            "ERDFILEV2.00",
            f"{p.ntracks}, {x.size}, 1, 1, 0, {dx!r}, {float(x[0])!r},",
            f"TITLE   {p.name}",
            "SHORTNAM" + "".join(f"{t:<16}" for t in p.tracks),
            "UNITSNAM" + "".join(f"{unit:<16}" for _ in p.tracks),
            "XUNITS  m",
            "END",
        ]
        lines += [" ".join(repr(float(v)) for v in r) for r in z.T]
    write_atomic(path, "\n".join(lines) + "\n")


# --------------------------------------------------------------------------------------------
# IRI
# --------------------------------------------------------------------------------------------


def golden_car():
    """The golden car as a :func:`ride.models.quarter_car` (per unit sprung mass, SI)."""
    from .models import quarter_car

    g = GOLDEN_CAR
    return quarter_car(1.0, g["mu"], g["k2"], g["k1"], g["c"], 0.0)


def _iri_kernel(z, dx):
    """IRI (m/m) of each row of ``z`` (tracks, N) sampled every ``dx`` (m)."""
    from . import _lti
    from ._discrete import run

    k = max(1, round(IRI_BASE / dx))  # E1926: moving average over k samples, base k dx
    n_init = max(1, round(IRI_INIT_LENGTH / dx))  # samples in the first 11 m
    if z.shape[-1] - k < 1 or n_init >= z.shape[-1]:
        raise ParameterError(
            f"argument 'profile': {(z.shape[-1] - 1) * dx:g} m long; the IRI needs more than "
            f"{IRI_INIT_LENGTH:g} m (its initialisation) plus the {IRI_BASE * 1000:g} mm average"
        )
    # slope of the smoothed profile over each interval: (P[i+k] - P[i]) / (k dx)
    slope = (z[..., k:] - z[..., :-k]) / (k * dx)
    init = (z[..., n_init] - z[..., 0]) / (n_init * dx)  # average slope of the first 11 m
    A, B = golden_car().state_space()
    Ad, Bd = _lti.discretize(A, B, dx / IRI_SPEED, hold="zoh")
    # slope input (constant on each interval) drives the states' x-derivatives: the positions
    # become zs'/V, zus'/V; the standard starts them at the initial slope, velocities at 0.
    x0 = np.zeros((*z.shape[:-1], 4))
    x0[..., 0] = x0[..., 1] = init
    u = np.concatenate([slope, np.zeros((*slope.shape[:-1], 1))], axis=-1)[..., None]
    rs = run(Ad, Bd, None, u, x0, np.array([[1.0, -1.0, 0.0, 0.0]]))[..., 1:, 0]  # per interval
    return np.mean(np.abs(rs), axis=-1)


def iri(profile):
    """International Roughness Index of each track (ASTM E1926-08), in m/km.

    The golden car (:data:`GOLDEN_CAR`) runs at 80 km/h over the profile smoothed by a 250 mm
    moving average (``k = max(1, round(0.25 m / dx))`` samples, E1926 and Sayers 1995);
    its states start at rest on the average slope of the first 11 m (0.5 s): ``Z1 = Z3 =
    (Y(11 m) - Y(0)) / 11 m``, ``Z2 = Z4 = 0``; each interval's slope drives the exact
    zero-order-hold state transition (the standard's matrices ``ST = e^{A dt}`` and
    ``PR = A^-1 (ST - I) B``, dt = dx / V); the IRI is the mean of ``|Z1 - Z3|`` over the
    intervals times 1000. Tracks are computed together, one filter over the two.

    The profile must be uniform (:func:`resample` first) with ``dx <= 0.5 m``
    (:data:`MAX_IRI_SPACING`) and longer than 11 m.

    Returns
    -------
    Quantity [m/km]: scalar for one track, shape (2,) for two.

    >>> import numpy as np
    >>> x = Q_(np.arange(0, 200, 0.25), "m")
    >>> f"{iri(Profile(x, 0.02 * x)):.3f~P}"   # a uniform 2 % grade
    '0.000 m/km'
    """
    p = _as_profile(profile)
    if not p.uniform:
        raise ParameterError(
            "argument 'profile': the IRI needs equally spaced samples; resample(profile, dx) first"
        )
    dx = float(p.dx.magnitude)
    if dx > MAX_IRI_SPACING:
        raise ParameterError(
            f"argument 'profile': sample interval {dx:g} m is coarser than the "
            f"{MAX_IRI_SPACING:g} m the IRI can resolve (World Bank TP 46 class 2; the golden "
            "car's wheel hop is a 2.2 m wave at 80 km/h)"
        )
    z = np.atleast_2d(p.z.magnitude)
    out = _iri_kernel(z, dx) * 1000.0
    return Q_(out[0] if p.ntracks == 1 else out, "m/km")
