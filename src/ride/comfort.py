"""Appendix C and ISO 2631-1: what people feel of vibration.

* The frequency weightings of ISO 2631-1:1997 (Annex A) as the standard defines them, analog
  filters evaluated in the frequency domain: band limiting (a second-order high pass at f1 and
  low pass at f2, both Butterworth, Q = 1/sqrt 2), the acceleration-velocity transition
  (f3, f4, Q4) and the upward step (f5, Q5, f6, Q6). :func:`iso2631_weighting` returns
  ``|H(j 2 pi f)|``; :func:`iso2631_transfer` the complex value.
* :func:`weighted_rms`: ``a_w = sqrt(integral W(f)^2 G(f) df)`` from a one-sided acceleration
  PSD ``G`` in (m/s^2)^2/Hz.
* :func:`comfort_reaction`: the likely reactions of ISO 2631-1 Annex C (C.2.3) to a weighted
  RMS acceleration, as a str Enum in the standard's words.
* :data:`LIMITS`: the physiological limits of the paper's App. C as structured data.

Reference: Wiegand, SAWE Paper 3521 (2011), App. C; ISO 2631-1:1997, Annex A (Tables A.1-A.2),
Tables 3 and 4 (weighting factors) and Annex C.
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import math

import numpy as np

from ._results import Result, field
from .errors import ParameterError, ShapeError, UnitsError
from .units import Q_, hertz, to_si

__all__ = [
    "LIMITS",
    "SPRUNG_BAND",
    "ComfortSummary",
    "SEAT_FACTORS",
    "SeatComfort",
    "comfort_summary",
    "weighted_sprung_acceleration",
    "REACTION_BANDS",
    "WEIGHTINGS",
    "Reaction",
    "VibrationLimit",
    "WeightingParameters",
    "comfort_reaction",
    "iso2631_transfer",
    "iso2631_weighting",
    "limits_at",
    "seat_comfort",
    "weighted_rms",
    "weighting_polynomials",
    # comfort in time (issue 13)
    "CREST_FACTOR_LIMIT",
    "MTVV_RATIO_LIMIT",
    "MTVV_TAU",
    "VDV_RATIO_LIMIT",
    "TimeEvaluation",
    "crest_factor",
    "evaluate",
    "mtvv",
    "running_rms",
    "vdv",
    "weight",
    "weighted_rms_time",
    "weighting_filter",
    "weighting_state_space",
]

_TWO_PI = 2.0 * math.pi
_INF = math.inf
_BUTTERWORTH = 1.0 / math.sqrt(2.0)


@dataclasses.dataclass(frozen=True)
class WeightingParameters:
    """ISO 2631-1 Table A.2 parameters of one weighting (Hz; ``inf`` drops a term).

    ``f1``/``f2``: band-limiting high and low pass (Q1 = Q2 = 1/sqrt 2); ``f3``, ``f4``,
    ``Q4``: acceleration-velocity transition; ``f5``, ``Q5``, ``f6``, ``Q6``: upward step
    (``f5 = None`` for none).
    """

    name: str
    use: str
    f1: float
    f2: float
    f3: float = _INF
    f4: float = _INF
    Q4: float | None = None
    f5: float | None = None
    Q5: float | None = None
    f6: float | None = None
    Q6: float | None = None


#: The six weightings of ISO 2631-1:1997 (Table A.2).
WEIGHTINGS = {
    p.name: p
    for p in (
        WeightingParameters(
            "Wk",
            "z-axis, seat surface (vertical, health and comfort)",
            0.4,
            100.0,
            12.5,
            12.5,
            0.63,
            2.37,
            0.91,
            3.35,
            0.91,
        ),
        WeightingParameters(
            "Wd", "x- and y-axis, seat surface (horizontal)", 0.4, 100.0, 2.0, 2.0, 0.63
        ),
        WeightingParameters(
            "Wf",
            "motion sickness (vertical)",
            0.08,
            0.63,
            _INF,
            0.25,
            0.86,
            0.0625,
            0.80,
            0.1,
            0.80,
        ),
        WeightingParameters("Wc", "x-axis, seat back", 0.4, 100.0, 8.0, 8.0, 0.63),
        WeightingParameters("We", "rotational, seat surface", 0.4, 100.0, 1.0, 1.0, 0.63),
        WeightingParameters(
            "Wj",
            "x-axis, under the head of a recumbent person",
            0.4,
            100.0,
            _INF,
            _INF,
            None,
            3.75,
            0.91,
            5.32,
            0.91,
        ),
    )
}


def _params(weighting) -> WeightingParameters:
    if isinstance(weighting, WeightingParameters):
        return weighting
    try:
        return WEIGHTINGS[weighting]
    except (KeyError, TypeError):
        raise ParameterError(
            f"argument 'weighting': got {weighting!r}; expected one of {sorted(WEIGHTINGS)}"
        ) from None


def _sections(par: WeightingParameters):
    """The factors of ISO 2631-1 Table A.1 as rational sections ``(num, den)`` in descending
    powers of ``p = j w`` (rad/s), each proper and of order <= 2: high pass, low pass,
    acceleration-velocity transition, upward step. Written once: :func:`iso2631_transfer`
    evaluates them and :func:`weighting_state_space` realises them."""
    w1, w2 = _TWO_PI * par.f1, _TWO_PI * par.f2
    out = [
        ((1.0, 0.0, 0.0), (1.0, w1 / _BUTTERWORTH, w1 * w1)),  # high pass p^2 / (...)
        ((w2 * w2,), (1.0, w2 / _BUTTERWORTH, w2 * w2)),  # low pass
    ]
    if math.isfinite(par.f4):  # acceleration-velocity transition (1 + p/w3) w4^2 / (...)
        w4 = _TWO_PI * par.f4
        num = (w4 * w4,)
        if math.isfinite(par.f3):
            w3 = _TWO_PI * par.f3
            num = (w4 * w4 / w3, w4 * w4)
        out.append((num, (1.0, w4 / par.Q4, w4 * w4)))
    if par.f5 is not None:  # upward step: (w5/w6)^2 at low, 1 at high frequency
        w5, w6 = _TWO_PI * par.f5, _TWO_PI * par.f6
        out.append(((1.0, w5 / par.Q5, w5 * w5), (1.0, w6 / par.Q6, w6 * w6)))
    return out


#: Above this frequency (Hz) the weighting is evaluated in powers of 1/p (see _transfer).
_HIGH = 1e3


def _transfer(f, par: WeightingParameters):
    """Complex H(p), p = j 2 pi f, of ISO 2631-1 Table A.1: the product of its sections, each
    written in powers of p so that f = 0 is regular (every weighting is 0 there). Above
    :data:`_HIGH` each section is evaluated in powers of ``t = 1/p`` (numerator and
    denominator divided by the denominator's highest power of p), so that ``p^2`` cannot
    overflow: at 1e200 Hz the weighting is its high-frequency limit (0 to double precision),
    not inf/inf = NaN."""
    f = np.asarray(f, dtype=float)
    high = f > _HIGH
    with np.errstate(divide="ignore"):
        # 1/p where high, divided in this order so 2 pi f cannot overflow near the float maximum
        t = np.where(high, (-1j / _TWO_PI) / np.where(high, f, 1.0), 0.0)
    p = 1j * _TWO_PI * np.where(high, 0.0, f)
    h = np.ones(f.shape, dtype=complex)
    for num, den in _sections(par):  # over the filter's few factors, not data
        low = np.polyval(num, p) / np.polyval(den, p)
        order = len(den) - len(num)  # num(p)/den(p) = t^order num~(t) / den~(t)
        top = t**order * np.polyval(num[::-1], t) / np.polyval(den[::-1], t)
        h = h * np.where(high, top, low)
    return h if h.ndim else h[()]


def weighting_state_space(weighting="Wk"):
    """State-space realisation ``(A, B, c, d)`` of an ISO 2631-1 weighting filter (SI, rad/s).

    The sections of Table A.1 (the same ones :func:`iso2631_transfer` evaluates), each a
    controllable canonical realisation (:func:`ride._lti.tf2ss`), in series
    (:func:`ride._lti.cascade`): 8 states for Wk, 6 for We. Cascaded with a vehicle model it
    gives the weighted RMS on a ``w = 2`` road exactly, without a frequency grid.

    Returns
    -------
    A : array (n, n); B : array (n, 1); c : array (n,); d : array (1,)

    >>> A, B, c, d = weighting_state_space("Wk")
    >>> A.shape, float(d[0])
    ((8, 8), 0.0)
    """
    from . import _lti

    A = B = c = d = None
    for num, den in _sections(_params(weighting)):  # over the filter's factors
        Aw, Bw, cw, dw = _lti.tf2ss(num, den)
        if A is None:
            A, B, c, d = Aw, Bw, cw, np.atleast_1d(dw)
        else:
            A, B, c, d, _ = _lti.cascade(A, B, c, d, Aw, Bw, cw, dw)
    return A, B, c, d


def iso2631_transfer(f, weighting="Wk"):
    """Complex frequency response ``H(j 2 pi f)`` of an ISO 2631-1 weighting filter.

    ``H = Hh Hl Ht Hs`` (ISO 2631-1:1997 Table A.1): high pass
    ``1 / (1 + sqrt2 w1/p + (w1/p)^2)``, low pass ``1 / (1 + sqrt2 p/w2 + (p/w2)^2)``,
    transition ``(1 + p/w3) / (1 + p/(Q4 w4) + (p/w4)^2)`` and upward step
    ``(1 + p/(Q5 w5) + (p/w5)^2) / (1 + p/(Q6 w6) + (p/w6)^2) (w5/w6)^2``, with ``p = j w``.

    >>> complex(iso2631_transfer(Q_(0.0, 'Hz')))
    0j
    """
    return _transfer(hertz(f), _params(weighting))


def iso2631_weighting(f, weighting="Wk"):
    """Weighting factor ``|H(j 2 pi f)|`` of ISO 2631-1 (dimensionless, numpy array or float).

    Parameters
    ----------
    f : Quantity [frequency]
        Frequency (Hz, cpm; rad/s and rpm are divided by 2 pi by :func:`ride.units.hertz`).
    weighting : {"Wk", "Wd", "Wf", "Wc", "We", "Wj"} or WeightingParameters
        Wk: vertical at the seat; Wd: horizontal at the seat; Wf: motion sickness; Wc: seat
        back; We: rotational; Wj: head of a recumbent person.

    >>> f"{iso2631_weighting(Q_(6.3, 'Hz'), 'Wk'):.3f}", f"{iso2631_weighting('1 Hz', 'Wd'):.3f}"
    ('1.054', '1.011')
    """
    out = np.abs(iso2631_transfer(f, weighting))
    return float(out) if np.ndim(out) == 0 else out


def weighted_rms(f, psd, weighting="Wk"):
    """Frequency-weighted RMS acceleration ``a_w = sqrt(integral W(f)^2 G(f) df)``.

    Parameters
    ----------
    f : Quantity [frequency], increasing along its last axis
        Frequencies of the PSD samples: 1-D, or one grid per spectrum (shape of ``psd``).
    psd : Quantity [(acceleration)^2 / frequency]
        One-sided acceleration PSD, e.g. in (m/s^2)^2/Hz or g^2/Hz; its last axis runs along
        ``f`` (leading axes are independent spectra, e.g. speeds).
    weighting : str or None
        ISO 2631-1 weighting (default "Wk"); ``None`` gives the unweighted RMS.

    Returns
    -------
    Quantity [m/s^2]
        Integrated with the trapezoidal rule on the given samples.

    >>> f = Q_(np.linspace(0.0, 100.0, 100001), "Hz")
    >>> white = Q_(np.full(f.shape, 0.01), "m**2/s**4/Hz")
    >>> f"{weighted_rms(f, white, None):.4f~P}"
    '1.0000 m/s²'
    """
    fs = np.atleast_1d(hertz(f))
    g = np.atleast_1d(to_si(psd, "m**2/s**3 >=0", "psd"))
    if fs.shape[-1] < 2:
        raise ShapeError("argument 'f': expected at least 2 frequencies")
    if np.any(np.diff(fs, axis=-1) <= 0):
        raise ParameterError("argument 'f': frequencies must be strictly increasing")
    try:
        shape = np.broadcast_shapes(fs.shape, g.shape)
    except ValueError:
        shape = None
    if shape is None or shape[-1] != fs.shape[-1]:
        raise ShapeError(
            f"arguments 'f' and 'psd': shapes {fs.shape} and {g.shape} do not match along "
            "the last (frequency) axis"
        )
    w2 = 1.0 if weighting is None else np.abs(_transfer(fs, _params(weighting))) ** 2
    integrand = w2 * g
    df = np.diff(fs, axis=-1)
    mean_square = np.sum(0.5 * (integrand[..., 1:] + integrand[..., :-1]) * df, axis=-1)
    return Q_(np.sqrt(mean_square), "m/s**2")


# --------------------------------------------------------------------------------------------
# Comfort reactions (ISO 2631-1 Annex C.2.3)
# --------------------------------------------------------------------------------------------


class Reaction(enum.StrEnum):
    """Likely reaction to a weighted RMS acceleration, in the words of ISO 2631-1 Annex C."""

    NOT_UNCOMFORTABLE = "not uncomfortable"
    A_LITTLE_UNCOMFORTABLE = "a little uncomfortable"
    FAIRLY_UNCOMFORTABLE = "fairly uncomfortable"
    UNCOMFORTABLE = "uncomfortable"
    VERY_UNCOMFORTABLE = "very uncomfortable"
    EXTREMELY_UNCOMFORTABLE = "extremely uncomfortable"

    def __str__(self) -> str:
        return self.value


#: Annex C bands as printed (m/s^2, lower, upper); they overlap.
REACTION_BANDS = (
    (Reaction.NOT_UNCOMFORTABLE, 0.0, 0.315),
    (Reaction.A_LITTLE_UNCOMFORTABLE, 0.315, 0.63),
    (Reaction.FAIRLY_UNCOMFORTABLE, 0.5, 1.0),
    (Reaction.UNCOMFORTABLE, 0.8, 1.6),
    (Reaction.VERY_UNCOMFORTABLE, 1.25, 2.5),
    (Reaction.EXTREMELY_UNCOMFORTABLE, 2.0, _INF),
)
_ORDER = np.array([b[0] for b in REACTION_BANDS], dtype=object)
_LOWER = np.array([b[1] for b in REACTION_BANDS[1:]])  # 0.315, 0.5, 0.8, 1.25, 2.0
_UPPER = np.array([b[2] for b in REACTION_BANDS[:-1]])  # 0.315, 0.63, 1.0, 1.6, 2.5


def comfort_reaction(a_w, *, rule="severe"):
    """Likely comfort reaction to a weighted RMS acceleration (ISO 2631-1 Annex C).

    The standard's bands overlap (less than 0.315 m/s^2 not uncomfortable; 0.315-0.63 a little;
    0.5-1 fairly; 0.8-1.6 uncomfortable; 1.25-2.5 very; greater than 2 extremely
    uncomfortable). ``rule`` picks one band for a value in an overlap:

    * ``"severe"`` (default): the most severe band that contains it, i.e. a band starts at its
      printed lower limit: 0.315 <= a < 0.5 a little, 0.5 <= a < 0.8 fairly, 0.8 <= a < 1.25
      uncomfortable, 1.25 <= a <= 2 very, a > 2 extremely (the standard's "greater than 2").
    * ``"mild"``: the least severe band that contains it, i.e. a band runs to its printed upper
      limit: a < 0.315 not, <= 0.63 a little, <= 1 fairly, <= 1.6 uncomfortable, <= 2.5 very,
      above 2.5 extremely.

    Parameters
    ----------
    a_w : Quantity [acceleration]
        Weighted RMS acceleration (scalar or array).

    Returns
    -------
    Reaction, or a numpy object array of Reaction of the shape of ``a_w``.

    >>> str(comfort_reaction(Q_(0.6, 'm/s**2'))), str(comfort_reaction('0.6 m/s**2', rule='mild'))
    ('fairly uncomfortable', 'a little uncomfortable')
    """
    a = to_si(a_w, "m/s**2 >=0", "a_w")
    if rule == "severe":
        idx = np.searchsorted(_LOWER, a, side="right")
        # the "very" band includes 2.0 itself: extremely is strictly greater than 2
        idx = np.where(np.asarray(a) == _LOWER[-1], len(_LOWER) - 1, idx)
    elif rule == "mild":
        idx = np.searchsorted(_UPPER, a, side="left")
        # "less than 0.315" is not uncomfortable; 0.315 itself is a little uncomfortable
        idx = np.where(np.asarray(a) == _UPPER[0], 1, idx)
    else:
        raise ParameterError(f"argument 'rule': got {rule!r}; expected 'severe' or 'mild'")
    out = _ORDER[idx]
    return out if np.ndim(out) else out.item() if isinstance(out, np.ndarray) else out


# --------------------------------------------------------------------------------------------
# The limits of App. C as data
# --------------------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class VibrationLimit:
    """One physiological limit or sensitive band of App. C."""

    name: str
    f_low: object  #: Quantity [Hz]
    f_high: object  #: Quantity [Hz]
    effect: str
    level: object = None  #: Quantity, e.g. an RMS acceleration, or None
    exposure: object = None  #: Quantity [time] or None
    source: str = ""

    def contains(self, f) -> np.ndarray | bool:
        """True where the frequency ``f`` lies in the band (inclusive)."""
        fs = hertz(f)
        lo, hi = hertz(self.f_low, "f_low"), hertz(self.f_high, "f_high")
        out = (fs >= lo) & (fs <= hi)
        return bool(out) if np.ndim(out) == 0 else out


def _hz(x):
    return Q_(float(x), "Hz")


#: App. C's limits and sensitive bands (the figures it borrows, SAE J6a Fig 20 and Gillespie's
#: longitudinal tolerance plot, are not in the text and are not reproduced).
LIMITS = (
    VibrationLimit(
        "fatigue-decreased proficiency, 4-8 Hz",
        _hz(4.0),
        _hz(8.0),
        "fatigue; ISO TC 108 recommended limiting 0.1 g RMS at 4-8 cps to 1.5 h",
        level=Q_(0.1, "standard_gravity"),
        exposure=Q_(1.5, "hour"),
        source="App. C, Reference [2] pp. 22-23 (footnote 110)",
    ),
    VibrationLimit(
        "fatigue-decreased proficiency, 1 Hz",
        _hz(1.0),
        _hz(1.0),
        "fatigue; the 0.1 g RMS limit rises to 4.0 h at 1.0 cps",
        level=Q_(0.1, "standard_gravity"),
        exposure=Q_(4.0, "hour"),
        source="App. C, Reference [2] pp. 22-23 (footnote 110)",
    ),
    VibrationLimit(
        "motion sickness",
        _hz(0.1),
        _hz(0.8),
        "motion sickness (the cited sources give 0.5-0.83, 0.1-0.5 and 0.5-0.75 cps)",
        source="App. C, footnote 109: References [14] p. 2, [2] p. 22, [1] p. 5",
    ),
    VibrationLimit(
        "whole-body longitudinal, head and neck",
        _hz(18.0),
        _hz(20.0),
        "fore-aft whipping of head and neck, especially uncomfortable",
        source="App. C, Reference [14] p. 2 (footnote 107)",
    ),
    VibrationLimit(
        "hand-arm (secondary Raynaud's syndrome)",
        _hz(20.0),
        _hz(200.0),
        "circulatory disorder, nerve and joint damage of hands and arms (steering)",
        source="App. C",
    ),
    VibrationLimit(
        "infrasound, visual recognition",
        _hz(2.0),
        _hz(15.0),
        "visual recognition times increase above 105 dB; tracking error increases at 96 dB",
        level=Q_(105.0, "dimensionless"),
        source="App. C, New Scientist 53-787 p. 584 (16 March 1972); level in dB",
    ),
    VibrationLimit(
        "human hearing",
        _hz(20.0),
        _hz(20000.0),
        "acoustic perception of ride; below 25 cps (infrasound) generated in cars",
        source="App. C",
    ),
)


def limits_at(f) -> list[VibrationLimit]:
    """The App. C limits whose band contains the (scalar) frequency ``f``.

    >>> [lim.name for lim in limits_at(Q_(19, 'Hz'))]
    ['whole-body longitudinal, head and neck']
    """
    fs = hertz(f)
    if np.ndim(fs):
        raise ParameterError("argument 'f': limits_at takes one frequency")
    return [lim for lim in LIMITS if lim.contains(Q_(fs, "Hz"))]


# --------------------------------------------------------------------------------------------
# Chapter 6 tie-in: weighted sprung acceleration of a car on an ISO 8608 road
# --------------------------------------------------------------------------------------------

#: Frequency band integrated for the weighted sprung acceleration (Hz): the band limits of
#: the whole-body weightings are 0.4 and 100 Hz (ISO 2631-1 covers 0.5-80 Hz for comfort);
#: the band taken here is wider so that the filters' skirts are included.
SPRUNG_BAND = (0.05, 400.0)
_ORIGIN = Q_(0.0, "m")  # the sprung c.g.
_PER_DECADE = 400


def _quarter(car):
    """A QuarterCar from a QuarterCar or a Vehicle (its average quarter car)."""
    from ._results import quarter_cars
    from .vehicle import QuarterCar, Vehicle

    if not isinstance(car, (QuarterCar, Vehicle)):
        raise ParameterError(
            f"argument 'car': got {type(car).__name__}; expected a QuarterCar or a Vehicle"
        )
    return next(iter(quarter_cars(car, "average").values()))


def weighted_sprung_acceleration(
    car, road_class, V, weighting="Wk", *, value="mean", x=_ORIGIN, method="exact"
):
    """Frequency-weighted RMS sprung acceleration of a car on an ISO 8608 (w = 2) road.

    A :class:`~ride.QuarterCar` is the 2-DOF quarter car; a :class:`~ride.Vehicle` is the
    damped half car (:mod:`ride.half_car`, the rear wheels ``l / V`` behind the front ones), its
    body's vertical acceleration at ``x`` forward of the c.g. (default the c.g.).

    ``method="exact"`` (default): the variance on the white road velocity
    ``S_v = (2 pi n0)^2 Gd(n0) V`` through the ISO 2631-1 filter, exactly: a quarter car's
    rational response at the filter's poles (:func:`ride._lti.h2_weighted`), the half car's
    modal sums with the filter's poles and residues
    (:func:`ride._lti.white_velocity_variance`); no frequency grid. ``method="grid"``
    (quarter car only) is the ch. 6 chain on a grid, as
    round 1 computed it: the road's spatial PSD ``Gd(n)`` (:func:`ride.road.iso8608_psd`) at
    speed V becomes ``Gd(n)/V`` at ``f = V n`` (:func:`ride.road.to_temporal`), the road
    acceleration PSD ``(2 pi f)^4 Gz(f)`` goes through ``|Zs/Zr|^2``
    (:func:`ride.transmissibility.road_to_sprung`) and :func:`weighted_rms` integrates with
    the weighting over 0.05-400 Hz (log grid, 400 points a decade, trapezoids): within about
    2e-4 of the exact value.

    Parameters
    ----------
    car : QuarterCar or Vehicle
        Must be damped (``cs > 0``): the undamped response PSD has non-integrable peaks.
    road_class : str or Quantity [length^3]
        ISO 8608 class letter "A"-"H" or ``Gd(n0)``.
    V : Quantity [speed], scalar or 1-D
        Speed(s).
    weighting : str or None
        ISO 2631-1 weighting (default "Wk", vertical at the seat); ``None``: unweighted.
    value : {"lower", "mean", "upper"}
        Which roughness of the class.
    x : Quantity [length]
        Body point of a Vehicle, forward of the sprung c.g.
    method : {"exact", "grid"}

    Returns
    -------
    Quantity [m/s^2], shape ``car.shape + V.shape``

    >>> import ride
    >>> car = ride.examples.load("jaguar-xk150s")
    >>> a = weighted_sprung_acceleration(car.front_quarter(), "B", Q_(80, "km/h"))
    >>> f"{a:.3f~P}", str(comfort_reaction(a))
    ('0.587 m/s²', 'fairly uncomfortable')
    >>> f"{weighted_sprung_acceleration(car, 'B', Q_(80, 'km/h')):.3f~P}"   # the half car
    '0.427 m/s²'
    """
    from .vehicle import QuarterCar, Vehicle

    if not isinstance(car, (QuarterCar, Vehicle)):
        raise ParameterError(
            f"argument 'car': got {type(car).__name__}; expected a QuarterCar or a Vehicle"
        )
    if weighting is not None:
        _params(weighting)
    if method not in ("exact", "grid"):
        raise ParameterError(f"argument 'method': got {method!r}; expected 'exact' or 'grid'")
    v = np.atleast_1d(to_si(V, "m/s >0", "V"))
    if v.ndim != 1:
        raise ShapeError("argument 'V': expected a scalar or a 1-D array of speeds")
    scalar = np.ndim(to_si(V, "m/s >0", "V")) == 0
    if isinstance(car, Vehicle):
        if method == "grid":
            raise ParameterError(
                "argument 'method': 'grid' is the quarter-car chain; a Vehicle is evaluated "
                "exactly through the half car"
            )
        from . import half_car

        out = half_car.rms(
            car, road_class, Q_(v, "m/s"), "acceleration", x=x, weighting=weighting, value=value
        )
        return out[..., 0] if scalar else out
    if np.any(np.asarray(car.cs.magnitude) <= 0):
        raise ParameterError(
            "argument 'car': the suspension is undamped (cs = 0); its sprung response PSD has "
            "a non-integrable resonance peak"
        )
    if method == "exact":
        out = _quarter_weighted_exact(car, road_class, v, weighting, value)
    else:
        out = _quarter_weighted_grid(car, road_class, v, weighting, value)
    return out[..., 0] if scalar else out


def weighting_polynomials(weighting="Wk"):
    """``(num, den)``: the ISO 2631-1 weighting as one rational function of ``p`` (descending
    coefficients, rad/s), the product of the Table A.1 sections of :func:`iso2631_transfer`.

    >>> num, den = weighting_polynomials("Wk")
    >>> len(num), len(den)
    (6, 9)
    """
    num, den = np.ones(1), np.ones(1)
    for n, d in _sections(_params(weighting)):  # over the filter's factors
        num, den = np.polymul(num, n), np.polymul(den, d)
    return num, den


def _quarter_weighted_exact(car, road_class, v, weighting, value):
    """Exact weighted RMS sprung acceleration of a quarter car, no grid and no eigenvalues.

    The sprung acceleration per road *velocity* is ``s B T / D`` (Eqs 6.3/6.4 by Cramer's rule,
    :mod:`ride.transmissibility`: ``B = cs s + ks``, ``T = ct s + kt``, ``D`` the quartic). Its
    squared H2 norm through the weighting (:func:`weighting_polynomials`) is
    :func:`ride._lti.h2_weighted`: the car's positive-real part at the weighting's poles (a 4 x 4
    Hurwitz system per car); unweighted, the Routh-table recursion
    (:func:`ride._lti.h2_rational`). The variance is ``S_v / 2`` times that (``S_v`` the white
    road-velocity level)."""
    from . import _lti
    from . import transmissibility as tr
    from .response import road_velocity_level

    fields = tr._fields(car)
    shape = np.broadcast_shapes(*(np.shape(x) for x in fields))
    stack = lambda cs: np.stack([np.broadcast_to(c, shape) for c in cs])  # noqa: E731
    num = stack((*tr._numerator("sprung", *fields)[::-1], 0.0))  # s B T, descending, first
    den = stack(tr._denominator(*fields)[::-1])
    if weighting is None:
        energy = _lti.h2_rational(num, den, axis=0)
    else:
        energy = _lti.h2_weighted(num, den, _weight_kernel(weighting), axis=0)
    level = road_velocity_level(road_class, Q_(v, "m/s"), value=value).magnitude
    energy = np.reshape(energy, (*energy.shape, *(1,) * np.ndim(level)))
    return Q_(np.sqrt(0.5 * level * energy), "m/s**2")


def _weight_kernel(weighting):
    """The weighting's poles and residues (:class:`ride._lti.WeightKernel`, once per
    weighting) for :func:`ride._lti.h2_weighted` and
    :func:`ride._lti.white_velocity_variance`; ``None`` for no weighting."""
    return None if weighting is None else _kernel_of(_params(weighting))


@functools.cache
def _kernel_of(par: WeightingParameters):
    from . import _lti

    return _lti.weight_kernel(*weighting_polynomials(par.name))


def _weight_gain(weighting):
    """``f -> |W(j 2 pi f)|^2`` (f in Hz, floats) of an ISO 2631-1 weighting, from the Table
    A.1 sections (:func:`iso2631_transfer`); 1 for no weighting."""
    if weighting is None:
        return lambda f: 1.0
    par = _params(weighting)
    return lambda f: np.abs(_transfer(f, par)) ** 2


def _quarter_weighted_grid(car, road_class, v, weighting, value):
    """The round-1 grid chain (trapezoids on 400 points a decade over :data:`SPRUNG_BAND`)."""
    from . import road, transmissibility

    lo, hi = SPRUNG_BAND
    decades = math.log10(hi / lo) + math.log10(v.max() / v.min())
    count = math.ceil(decades * _PER_DECADE) + 1
    n = Q_(np.geomspace(lo / v.max(), hi / v.min(), count), "1/m")
    f, psd_f = road.to_temporal(n, road.iso8608_psd(n, road_class, value=value), Q_(v, "m/s"))
    psd_a = road.acceleration_psd(f, psd_f)
    gain = np.abs(transmissibility.road_to_sprung(f, car).magnitude) ** 2
    return weighted_rms(f, Q_(gain * psd_a.to("m**2/s**3").magnitude, "m**2/s**3"), weighting)


_DEFAULT_SPEEDS = Q_(np.array([40.0, 60.0, 80.0, 100.0, 120.0]), "km/h")


_GRID = ("classes", "speeds")  # the axes of a [class, speed] table


@dataclasses.dataclass(frozen=True, repr=False)
class ComfortSummary(Result):
    """Weighted RMS sprung acceleration and the comfort reaction, per road class and speed.

    ``a_w[i, j]`` and ``reaction[i, j]`` are for ``classes[i]`` at ``speeds[j]``. For a car
    without suspension dampers (``cs = 0``) the RMS acceleration is not evaluated: ``a_w`` is
    ``inf`` (the undamped resonance makes the response PSD non-integrable), ``reaction`` holds
    ``None`` and ``note`` says why.
    """

    classes: tuple = field("ISO 8608 classes")
    speeds: object = field("speeds", "speed")
    a_w: object = field("weighted RMS sprung acceleration", "comfort", grid=_GRID, unless="note")
    reaction: object = field("comfort reaction", grid=_GRID, unless="note")
    weighting: str = field("weighting", default="Wk")
    rule: str = field("band rule", default="severe")
    note: str = field("why not evaluated", hidden=True, default="")

    def _title(self):
        return f"Ride comfort, ISO 2631-1 {self.weighting} on ISO 8608 roads (App. C, ch. 6)"


def comfort_summary(
    car, classes="ABCD", speeds=_DEFAULT_SPEEDS, *, weighting="Wk", value="mean", rule="severe"
) -> ComfortSummary:
    """Weighted RMS sprung acceleration and comfort reaction on ISO 8608 classes at speeds.

    :func:`weighted_sprung_acceleration` at a unit roughness, scaled by ``sqrt(Gd(n0))`` of
    each class (the chain is linear in the road PSD), and :func:`comfort_reaction` of each
    value. Defaults: classes A-D, 40-120 km/h, Wk, the classes' geometric-mean roughness,
    the "severe" band rule. The acceleration is the sprung mass's (the body over the wheel);
    seat and occupant dynamics are not modelled. This is the paper's quarter-car view: a
    Vehicle is taken as its averaged quarter car (``Vehicle.average_quarter()``);
    :func:`seat_comfort` and :func:`ride.half_car.rms` evaluate the whole vehicle.

    >>> import ride
    >>> s = comfort_summary(ride.examples.load("jaguar-xk150s"), "AB", Q_([50, 100], "km/h"))
    >>> s.a_w.shape, str(s.reaction[0, 0])
    ((2, 2), 'not uncomfortable')
    """
    quarter = _quarter(car)
    if np.ndim(quarter.ms.magnitude):
        raise ParameterError(
            "comfort_summary: give one car (array-valued fields: use weighted_sprung_acceleration)"
        )
    letters = tuple(classes)
    if not letters:
        raise ParameterError("argument 'classes': expected at least one ISO 8608 class letter")
    v = np.atleast_1d(to_si(speeds, "m/s >0", "speeds"))
    # The response is linear in the road PSD, so a_w scales with sqrt(Gd(n0)): one chain at a
    # unit roughness, scaled to every class (no loop over classes or speeds).
    from .road import iso8608_roughness

    unit = Q_(1e-6, "m**3")
    rough = np.array([iso8608_roughness(c, value=value).to("m**3").magnitude for c in letters])
    if quarter.cs.magnitude <= 0:  # checked after every argument, so those are still errors
        if weighting is not None:
            _params(weighting)  # a bogus weighting or rule is an error here too
        comfort_reaction(Q_(0.0, "m/s**2"), rule=rule)
        return ComfortSummary(
            classes=letters,
            speeds=Q_(v, "m/s"),
            a_w=Q_(np.full((len(letters), v.size), np.inf), "m/s**2"),
            reaction=np.full((len(letters), v.size), None, dtype=object),
            weighting=str(weighting),
            rule=rule,
            note="the suspension is undamped (cs = 0): the sprung response PSD has a "
            "non-integrable resonance peak, the RMS acceleration is infinite",
        )
    a_unit = weighted_sprung_acceleration(quarter, unit, Q_(v, "m/s"), weighting)
    a = np.sqrt(rough / 1e-6)[:, None] * a_unit.to("m/s**2").magnitude[None, :]
    return ComfortSummary(
        classes=letters,
        speeds=Q_(v, "m/s"),
        a_w=Q_(a, "m/s**2"),
        reaction=comfort_reaction(Q_(a, "m/s**2"), rule=rule),
        weighting=str(weighting),
        rule=rule,
    )


# ============================================================================================
# Comfort in time (issue 13): the weightings as digital filters, running RMS, MTVV, VDV
# ============================================================================================
#
# ISO 2631-1:1997 clause 6: the basic evaluation is the weighted RMS (6.1, Eq 1); when the
# crest factor (6.2.1) exceeds 9, or for occasional shocks, the additional methods apply:
# the running RMS with integration time tau = 1 s and its maximum, the maximum transient
# vibration value MTVV (6.3.1, Eqs 2 and 3), and the fourth-power vibration dose value VDV
# (6.3.2, Eq 4). By 6.3.3, the additional value is to be reported beside the basic one when
# MTVV / a_w > 1.5 (Eq 5) or VDV / (a_w T^(1/4)) > 1.75 (Eq 6).

#: Crest factor above which ISO 2631-1 (6.2.1) says the basic (RMS) method may underestimate.
CREST_FACTOR_LIMIT = 9.0
#: Integration time of the running RMS for the MTVV, 1 s (ISO 2631-1 6.3.1).
MTVV_TAU = Q_(1.0, "s")
#: ISO 2631-1 6.3.3 Eq 5: MTVV / a_w above which the running-RMS value is reported too.
MTVV_RATIO_LIMIT = 1.5
#: ISO 2631-1 6.3.3 Eq 6: VDV / (a_w T^(1/4)) above which the VDV is reported too.
VDV_RATIO_LIMIT = 1.75


def _analog_zpk(par: WeightingParameters):
    """Zeros, poles and gain in ``s`` of the Table A.1 filter, from its rational sections
    (:func:`_sections`, the one description of the filter that :func:`_transfer` and
    :func:`weighting_state_space` use too)."""
    zeros, poles, gain = [], [], 1.0
    for num, den in _sections(par):  # over the filter's few factors, not data
        zeros += list(np.roots(num))  # np.roots gives the zeros at 0 of trailing zero terms
        poles += list(np.roots(den))
        gain *= num[0] / den[0]
    return np.array(zeros, dtype=complex), np.array(poles, dtype=complex), gain


def weighting_filter(weighting="Wk", fs=None):
    """The ISO 2631-1 weighting as a digital filter: second-order sections at rate ``fs``.

    The bilinear transform ``s = 2 fs (z - 1) / (z + 1)`` of the analog filter of Table A.1
    (:func:`iso2631_transfer`), without pre-warping: the digital response at ``f`` is exactly
    the analog one at ``(fs / pi) tan(pi f / fs)``, so it is within 1 % of the analog
    magnitude up to about ``fs / 20`` for Wk (``docs/time-domain.md`` tabulates it); sample at
    1 kHz or more for the whole 0.5-80 Hz band.

    Parameters
    ----------
    weighting : str or WeightingParameters
    fs : Quantity [frequency]
        Sample rate, above twice the filter's upper band limit ``f2``.

    Returns
    -------
    sos : numpy array (sections, 6), for ``scipy.signal.sosfilt``.

    >>> weighting_filter("Wk", Q_(1000, "Hz")).shape
    (4, 6)
    """
    from scipy import signal

    par = _params(weighting)
    rate = hertz(fs, "fs")
    if np.ndim(rate) or not rate > 2.0 * par.f2:
        raise ParameterError(
            f"argument 'fs': got {rate} Hz; expected one sample rate above twice the "
            f"{par.name} band limit f2 = {par.f2:g} Hz"
        )
    z, p, k = _analog_zpk(par)
    zd, pd, kd = signal.bilinear_zpk(z, p, k, rate)
    return signal.zpk2sos(zd, pd, kd)


_ACCEL_UNITS = ("m/s**2", "rad/s**2")


def _history(a, t, name="a"):
    """SI samples ``(..., N)``, their unit, and the sample interval of a uniform ``t``."""
    try:
        x, unit = np.asarray(to_si(a, "m/s**2", name), dtype=float), _ACCEL_UNITS[0]
    except UnitsError:
        try:
            x, unit = np.asarray(to_si(a, "rad/s**2", name), dtype=float), _ACCEL_UNITS[1]
        except UnitsError:
            raise UnitsError(
                f"argument {name!r}: expected an acceleration history (m/s^2, or rad/s^2 for "
                "the rotational weighting We)"
            ) from None
    ts = np.asarray(to_si(t, "s", "t"), dtype=float)
    if ts.ndim != 1 or x.ndim < 1 or ts.size != x.shape[-1] or ts.size < 2:
        raise ShapeError(
            f"arguments {name!r} and 't': shapes {x.shape} and {ts.shape}; expected the times "
            f"(N,), N >= 2, of the last axis of {name!r}"
        )
    step = np.diff(ts)
    dt = float((ts[-1] - ts[0]) / (ts.size - 1))
    if not (step > 0).all() or np.ptp(step) > 1e-6 * dt:
        raise ParameterError("argument 't': expected equally spaced, increasing times")
    return x, unit, dt


def _weighted(x, dt, weighting):
    if weighting is None:
        return x
    from scipy.signal import sosfilt

    return sosfilt(weighting_filter(weighting, Q_(1.0 / dt, "Hz")), x, axis=-1)


def weight(a, t, *, weighting="Wk"):
    """The frequency-weighted history: ``a`` through :func:`weighting_filter` (at rest at
    ``t[0]``). ``weighting=None`` returns ``a`` unchanged (in SI)."""
    x, unit, dt = _history(a, t)
    return Q_(_weighted(x, dt, weighting), unit)


def weighted_rms_time(a, t, *, weighting="Wk"):
    """Weighted RMS of a history, ``a_w = [(1/T) sum a_w(t)^2 dt]^(1/2)`` (ISO 2631-1 Eq 1),
    ``T = N dt``.

    >>> import numpy as np
    >>> t = Q_(np.arange(1000) * 1e-3, "s")
    >>> a = Q_(np.sin(2 * np.pi * 5 * t.magnitude), "m/s**2")
    >>> f"{weighted_rms_time(a, t, weighting=None):.4f~P}"
    '0.7071 m/s²'
    """
    x, unit, dt = _history(a, t)
    return Q_(np.sqrt(np.mean(_weighted(x, dt, weighting) ** 2, axis=-1)), unit)


def running_rms(a, t, *, weighting="Wk", tau=MTVV_TAU):
    """Running RMS with linear integration over ``tau`` (ISO 2631-1 6.3.1, Eq 2), at each
    sample from ``t[0] + tau`` on (windows inside the record): shape (..., N - M + 1) for
    ``M = round(tau / dt)`` samples a window."""
    x, unit, dt = _history(a, t)
    window = to_si(tau, "s >0", "tau")
    M = round(window / dt)
    if M < 1 or M > x.shape[-1]:
        raise ParameterError(
            f"argument 'tau': {window:g} s; the record is {x.shape[-1] * dt:g} s long at "
            f"{dt:g} s a sample (expected dt <= tau <= the record)"
        )
    sq = _weighted(x, dt, weighting) ** 2
    c = np.concatenate([np.zeros((*sq.shape[:-1], 1)), np.cumsum(sq, axis=-1)], axis=-1)
    return Q_(np.sqrt(np.maximum(c[..., M:] - c[..., :-M], 0.0) / M), unit)


def mtvv(a, t, *, weighting="Wk", tau=MTVV_TAU):
    """Maximum transient vibration value: the largest running RMS (ISO 2631-1 Eq 3),
    ``tau = 1 s`` by default.

    >>> import numpy as np
    >>> t = Q_(np.arange(4000) * 1e-3, "s")
    >>> a = Q_(np.where(t.magnitude < 2, 0.1, 1.0) * np.sin(2 * np.pi * 4 * t.magnitude), "m/s**2")
    >>> f"{mtvv(a, t, weighting=None):.4f~P}"
    '0.7071 m/s²'
    """
    r = running_rms(a, t, weighting=weighting, tau=tau)
    return Q_(np.max(r.magnitude, axis=-1), r.units)


def vdv(a, t, *, weighting="Wk"):
    """Vibration dose value ``VDV = [sum a_w(t)^4 dt]^(1/4)`` (ISO 2631-1 6.3.2, Eq 4), in
    m/s^1.75 (rad/s^1.75 for We).

    >>> import numpy as np
    >>> t = Q_(np.arange(8000) * 1e-3, "s")          # 8 s of a 1 m/s^2 sine
    >>> a = Q_(np.sin(2 * np.pi * 2 * t.magnitude), "m/s**2")
    >>> v = vdv(a, t, weighting=None)                # (3 T / 8)^(1/4) = 3^(1/4)
    >>> f"{v.magnitude:.4f}", f"{v.units:~C}"
    ('1.3161', 'm/s**1.75')
    """
    x, unit, dt = _history(a, t)
    dose = np.sum(_weighted(x, dt, weighting) ** 4, axis=-1) * dt
    return Q_(dose**0.25, "m/s**1.75" if unit == _ACCEL_UNITS[0] else "rad/s**1.75")


def crest_factor(a, t, *, weighting="Wk"):
    """Crest factor: peak of the weighted history over its RMS (ISO 2631-1 6.2.1); a plain
    number. Above 9 the standard asks for the additional methods (:func:`evaluate`).

    >>> import numpy as np
    >>> t = Q_(np.arange(1000) * 1e-3, "s")
    >>> round(crest_factor(Q_(np.sin(2 * np.pi * 5 * t.magnitude), "m/s**2"), t, weighting=None), 6)
    1.414214
    """
    x, _, dt = _history(a, t)
    w = _weighted(x, dt, weighting)
    rms = np.sqrt(np.mean(w**2, axis=-1))
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.max(np.abs(w), axis=-1) / rms
    return float(out) if np.ndim(out) == 0 else out


@dataclasses.dataclass(frozen=True, repr=False)
class TimeEvaluation(Result):
    """ISO 2631-1 evaluation of one history: the basic and the additional values and whether
    the standard asks for the additional ones to be reported (6.2.1, 6.3.3)."""

    weighting: str = dataclasses.field(metadata={"label": "weighting"})
    duration: object = dataclasses.field(metadata={"label": "duration T"})
    rms: object = dataclasses.field(metadata={"label": "weighted RMS a_w"})
    peak: object = dataclasses.field(metadata={"label": "weighted peak"})
    crest_factor: float = dataclasses.field(metadata={"label": "crest factor"})
    mtvv: object = dataclasses.field(metadata={"label": "MTVV (1 s)"})
    vdv: object = dataclasses.field(metadata={"label": "VDV"})
    mtvv_ratio: float = dataclasses.field(metadata={"label": "MTVV / a_w (limit 1.5)"})
    vdv_ratio: float = dataclasses.field(metadata={"label": "VDV / (a_w T^1/4) (limit 1.75)"})
    report_additional: bool = dataclasses.field(metadata={"label": "report MTVV and VDV"})
    reason: str = dataclasses.field(default="", metadata={"label": "why"})

    def _title(self):
        return f"ISO 2631-1 time-domain evaluation ({self.weighting})"


def evaluate(a, t, *, weighting="Wk", tau=MTVV_TAU) -> TimeEvaluation:
    """Weighted RMS, peak, crest factor, MTVV and VDV of one history, and the standard's rule:
    the additional values are to be reported when the crest factor exceeds 9 (6.2.1) or
    ``MTVV / a_w > 1.5`` or ``VDV / (a_w T^(1/4)) > 1.75`` (6.3.3, Eqs 5 and 6).

    >>> import numpy as np
    >>> t = Q_(np.arange(10000) * 1e-3, "s")
    >>> ev = evaluate(Q_(np.sin(2 * np.pi * 4 * t.magnitude), "m/s**2"), t)
    >>> ev.report_additional, round(ev.crest_factor, 2)   # sqrt 2 and the filter's start
    (False, 1.46)
    """
    x, unit, dt = _history(a, t)
    if x.ndim != 1:
        raise ShapeError("argument 'a': evaluate takes one history (N,)")
    w = _weighted(x, dt, weighting)
    T = x.size * dt
    rms = float(np.sqrt(np.mean(w**2)))
    peak = float(np.max(np.abs(w)))
    wq = Q_(w, unit)
    ts = Q_(np.arange(x.size) * dt, "s")
    top = float(mtvv(wq, ts, weighting=None, tau=tau).magnitude)
    dose = float(vdv(wq, ts, weighting=None).magnitude)
    with np.errstate(divide="ignore", invalid="ignore"):
        crest, r_mtvv, r_vdv = peak / rms, top / rms, dose / (rms * T**0.25)
    reasons = [
        text
        for hit, text in (
            (crest > CREST_FACTOR_LIMIT, f"crest factor {crest:.3g} > 9 (6.2.1)"),
            (r_mtvv > MTVV_RATIO_LIMIT, f"MTVV/a_w = {r_mtvv:.3g} > 1.5 (6.3.3 Eq 5)"),
            (r_vdv > VDV_RATIO_LIMIT, f"VDV/(a_w T^1/4) = {r_vdv:.3g} > 1.75 (6.3.3 Eq 6)"),
        )
        if hit
    ]
    dose_unit = "m/s**1.75" if unit == _ACCEL_UNITS[0] else "rad/s**1.75"
    return TimeEvaluation(
        weighting=str(weighting),
        duration=Q_(T, "s"),
        rms=Q_(rms, unit),
        peak=Q_(peak, unit),
        crest_factor=crest,
        mtvv=Q_(top, unit),
        vdv=Q_(dose, dose_unit),
        mtvv_ratio=r_mtvv,
        vdv_ratio=r_vdv,
        report_additional=bool(reasons),
        reason="; ".join(reasons) or "basic method (RMS) sufficient",
    )


# --------------------------------------------------------------------------------------------
# Comfort at a seat of the whole vehicle (ISO 2631-1 clause 8.2)
# --------------------------------------------------------------------------------------------

#: ISO 2631-1:1997 clause 8.2 (comfort) and Table 1: the multiplying factors ``k`` of the
#: weighted RMS values at the seat surface in the vibration total value: translational z 1.0
#: (weighting Wk); rotational (weighting We) 0.63 m/rad about the longitudinal axis (roll),
#: 0.40 m/rad about the lateral axis (pitch), 0.20 m/rad about the vertical axis (yaw).
SEAT_FACTORS = {"vertical": 1.0, "roll": 0.63, "pitch": 0.40, "yaw": 0.20}


@dataclasses.dataclass(frozen=True, repr=False)
class SeatComfort(Result):
    """Comfort at a seat: ISO 2631-1 weighted RMS values, the vibration total value and the
    likely reaction (Annex C). Shape ``vehicle.shape + V.shape`` for each value.

    ``roll`` is ``None`` for a vehicle without roll data (the half car has no roll); the total
    value then has the vertical and pitch terms only.
    """

    vertical: object = field("vertical a_w (Wk)", "comfort")
    pitch: object = field("pitch acceleration a_w (We)", "angular_acceleration")
    total: object = field("vibration total value a_v (clause 8.2)", "comfort")
    reaction: object = field("likely reaction (Annex C)")
    x: object = field("seat, forward of the c.g.", "length")
    seat: object = field("seat", default=None)
    roll: object = field("roll acceleration a_w (We)", "angular_acceleration", default=None)
    note: str = field("note", default="")

    def _title(self):
        where = f"the {self.seat} seat" if self.seat else "a body point"
        return f"Seat comfort at {where} (ISO 2631-1 clause 8.2, Annex C)"


def _seat_comfort_full(vehicle, road_class, V, xs, seat, y, value, rule):
    """:func:`seat_comfort` with ``model="full"``: every term from the full car on one
    two-track road (isotropic coherence), the vertical one at the seat's ``(x, y)``."""
    from . import full_car

    if not getattr(vehicle, "has_roll_data", False):
        raise ParameterError(
            "argument 'model': 'full' needs the vehicle's roll data (front and rear track, "
            "roll inertia); use model='half'"
        )
    if seat is not None:
        obj = vehicle.seat(seat)
        if getattr(obj, "has_cushion", False):
            raise ParameterError(
                f"argument 'model': seat {seat!r} has a cushion model, which the full car does "
                "not carry; use model='half'"
            )
        y = obj.lateral
    kw = dict(value=value)
    vertical = full_car.rms(
        vehicle, road_class, V, "acceleration", x=Q_(xs, "m"), y=y, weighting="Wk", **kw
    )
    pitch = full_car.rms(vehicle, road_class, V, "pitch_acceleration", weighting="We", **kw)
    roll = full_car.rms(vehicle, road_class, V, "roll_acceleration", weighting="We", **kw)
    note = (
        "the full car on a two-track road (isotropic left/right coherence), the vertical "
        f"term at y = {float(np.max(to_si(y, 'm', 'y'))):.3g} m (positive left)"
    )
    return _seat_result(vertical, pitch, roll, xs, seat, rule, note)


def _roll_term(vehicle, road_class, V, *, value):
    """The hook for roll: the We-weighted RMS roll acceleration (rad/s^2) from the full car,
    or ``None`` when the vehicle has no roll data. A rigid body's roll acceleration is the same
    at every seat, so the seat's position does not enter."""
    if not getattr(vehicle, "has_roll_data", False):  # both tracks and a roll inertia
        return None
    try:
        from . import full_car
    except ImportError:  # the full car (issue 12) is not in this build yet
        return None
    return full_car.rms(vehicle, road_class, V, "roll_acceleration", weighting="We", value=value)


def seat_comfort(
    vehicle,
    road_class,
    V,
    *,
    x=_ORIGIN,
    seat=None,
    value="mean",
    rule="severe",
    model="half",
    y=_ORIGIN,
):
    """Comfort at a seat of the whole vehicle on an ISO 8608 road (ISO 2631-1 clause 8.2).

    * ``vertical``: Wk-weighted RMS vertical acceleration at the seat, exact through the half
      car (:func:`ride.half_car.rms`: the body's acceleration at ``x`` forward of the c.g., or
      the seat mass's when the named seat has a cushion);
    * ``pitch``: We-weighted RMS pitch acceleration (rad/s^2);
    * ``total``: the vibration total value ``a_v = sqrt(sum k_i^2 a_wi^2)`` with the seat-surface
      factors of :data:`SEAT_FACTORS` (vertical 1.0, pitch 0.40 m/rad; roll 0.63 m/rad when the
      vehicle has roll data, from :mod:`ride.full_car`);
    * ``reaction``: :func:`comfort_reaction` of the total value (Annex C; ``rule`` as there).

    Parameters
    ----------
    vehicle : Vehicle
    road_class : str or Quantity [length^3]
    V : Quantity [speed], any shape
    x : Quantity [length]
        Seat position forward of the sprung c.g. (default the c.g.); ignored with ``seat``.
    seat : str, optional
        A named seat of the vehicle (``Vehicle.seats``; its position and cushion).
    value : {"lower", "mean", "upper"}
    rule : {"severe", "mild"}
    model : {"half", "full"}
        ``"half"`` (default): vertical and pitch from the half car (both tracks alike), the roll
        term from the full car's two-track road when the vehicle has roll data. ``"full"``: all
        three from the full car (:func:`ride.full_car.rms`) on the same two-track road with the
        isotropic left/right coherence, the vertical term at the seat's ``(x, y)``; needs roll
        data and a seat without a cushion model.
    y : Quantity [length]
        Seat position left of the centre line for ``model="full"`` (default 0; a named seat
        gives its own ``lateral``).

    >>> import ride
    >>> s = seat_comfort(ride.examples.load("jaguar-xk150s"), "C", Q_(100, "km/h"), x=Q_(0.2, "m"))
    >>> f"{s.vertical:.3f~P}", f"{s.total:.3f~P}", str(s.reaction)
    ('0.931 m/s²', '0.969 m/s²', 'uncomfortable')
    """
    from . import half_car

    if seat is not None:
        xs = half_car._seat_tuple(vehicle, seat)[0]
    else:
        xs = half_car._position(half_car._vehicle(vehicle), x)
    comfort_reaction(Q_(0.0, "m/s**2"), rule=rule)  # a bad rule is an error before the work
    if model == "full":
        return _seat_comfort_full(vehicle, road_class, V, xs, seat, y, value, rule)
    if model != "half":
        raise ParameterError(f"argument 'model': got {model!r}; expected 'half' or 'full'")
    vertical, pitch = half_car._seat_terms(vehicle, road_class, V, xs, seat=seat, value=value)
    roll = _roll_term(vehicle, road_class, V, value=value)
    note = (
        "vertical and pitch from the half car (both tracks alike), roll from the full car on "
        "the isotropic two-track road; model='full' takes all three from the full car"
        if roll is not None
        else "vertical and pitch terms only (the roll term needs roll data and ride.full_car)"
    )
    return _seat_result(vertical, pitch, roll, xs, seat, rule, note)


def _seat_result(vertical, pitch, roll, xs, seat, rule, note):
    """The vibration total value ``a_v = sqrt(sum k_i^2 a_wi^2)`` (ISO 2631-1 clause 8.2, the
    seat-surface factors of :data:`SEAT_FACTORS`; ``roll`` None leaves its term out) and the
    Annex C reaction, as a :class:`SeatComfort`: written once for both models."""
    k = SEAT_FACTORS
    square = (k["vertical"] * vertical.to("m/s**2").magnitude) ** 2
    square = square + (k["pitch"] * pitch.to("rad/s**2").magnitude) ** 2
    if roll is not None:
        square = square + (k["roll"] * roll.to("rad/s**2").magnitude) ** 2
    total = Q_(np.sqrt(square), "m/s**2")
    reaction = comfort_reaction(total, rule=rule)
    if np.ndim(reaction):  # plain words in an array (the Enum members' reprs are long)
        reaction = np.array([str(r) for r in reaction.ravel()], dtype=object).reshape(
            reaction.shape
        )
    return SeatComfort(
        vertical=vertical,
        pitch=pitch,
        total=total,
        reaction=reaction,
        x=Q_(xs, "m"),
        seat=seat,
        roll=roll,
        note=note,
    )
