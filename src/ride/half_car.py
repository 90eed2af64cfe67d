"""Beyond the paper: the damped half car on a road (wheelbase filtering), its modes and seats.

The paper treats a vehicle on a random road as two independent quarter cars (ch. 6) and the
bounce-pitch body as undamped (ch. 8-9). Here the whole vehicle is the unit: the 4-DOF half car
of :func:`ride.models.half_car` (bounce ``z`` at the sprung c.g., pitch ``theta`` nose up, the
two axle hops; per-axle springs ``kf = 2 wheel_rate`` and dampers ``2 damping`` at ``lf`` ahead
of and ``lr`` behind the c.g., per-axle unsprung masses ``2 unsprung_mass`` on tires
``2 tire_rate``, ``2 tire_damping``), the rear wheels on the same track as the front ones,
``l / V`` later (wheelbase filtering: ``Zr,rear = Zr,front e^{-j w l / V}``).

* :func:`modes`: the damped modes (natural and damped frequency, damping ratio) and the body
  node of each mode;
* :func:`gain`: complex gains per unit road displacement at the front wheels;
* :func:`response_psd`: ``|H|^2 Gd(f / V) / V`` on an ISO 8608 road;
* :func:`rms`: exact on ``w = 2`` roads (the road velocity is white: modal cross-Gramians,
  :func:`ride._lti.white_velocity_variance`, no frequency grid), ISO 2631-1 weightings by
  their poles and residues in the same modal sums, so the weighted RMS is exact too;
  for another waviness ``w`` the response PSD is integrated on a bounded, chunked grid;
* :func:`wheel_lift_probability`: per axle, from the tire-load RMS;
* :func:`half_car_summary` and the figure data :func:`figure_gains`,
  :func:`figure_seat_comfort`.

A vehicle without dampers has undamped modes: its response to a random road is unbounded and
is not evaluated (a :class:`~ride.errors.ParameterError` that says so; the summary says so in
its note), as for the quarter cars of ch. 6.

Reference: the equations of motion are those of Gillespie, *Fundamentals of Vehicle Dynamics*,
SAE 1992, ch. 5 (the pitch-plane model), assembled in :mod:`ride.models`; ISO 8608:2016 roads;
ISO 2631-1:1997 weightings. docs/half-car.md derives the method.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import _lti, models
from . import road as _road
from ._results import Result, field
from .errors import ParameterError, ShapeError
from .units import Q_, g0, hertz, to_si
from .vehicle import Vehicle

__all__ = [
    "OUTPUTS",
    "HalfCarModes",
    "HalfCarSummary",
    "WheelLift",
    "figure_gains",
    "figure_seat_comfort",
    "gain",
    "half_car_summary",
    "report_section",
    "modes",
    "response_psd",
    "rms",
    "wheel_lift_probability",
]

_TWO_PI = 2.0 * math.pi
_G0 = g0.to("m/s**2").magnitude
#: The outputs of :func:`gain`, :func:`response_psd` and :func:`rms`.
OUTPUTS = (
    "heave",
    "pitch",
    "acceleration",
    "pitch_acceleration",
    "travel_front",
    "travel_rear",
    "tire_load_front",
    "tire_load_rear",
)
# integration grid for waviness w != 2: 400 points a decade (the library's grid), Simpson's
# rule in ln f over 1e-3 .. 1e3 Hz (every mode of a road vehicle and both ISO 2631-1 band
# limits lie well inside), in chunks of frequencies so memory stays bounded
_GRID_BAND = (1e-3, 1e3)
_PER_DECADE = 400
_CHUNK = 2_000_000  # complex numbers per chunk of (systems x speeds x frequencies)
_ORIGIN = Q_(0.0, "m")  # the sprung c.g.
_FIGURE_SPEED = Q_(100.0, "km/h")


# --- arguments -----------------------------------------------------------------------------------
def _vehicle(vehicle) -> Vehicle:
    if not isinstance(vehicle, Vehicle):
        raise ParameterError(
            f"argument 'vehicle': got {type(vehicle).__name__}; expected a ride.Vehicle "
            "(a QuarterCar has no pitch: use ride.response)"
        )
    return vehicle


def _position(vehicle, x, name="x"):
    """``x`` (SI, forward of the c.g.) checked against the body: the vehicle's own check when it
    has one (overhangs), else at most 1.5 wheelbases from the c.g."""
    xs = np.asarray(to_si(x, "m", name), dtype=float)
    check = getattr(vehicle, "check_position", None)
    if check is not None:
        check(Q_(xs, "m"), name=name)
    reach = models.MAX_SEAT_OFFSET * np.asarray(vehicle.wheelbase.magnitude)
    if not np.all(np.abs(xs) <= reach):
        raise ParameterError(
            f"argument '{name}': {float(np.max(np.abs(xs))):.4g} m from the c.g. is off the body "
            f"(more than {models.MAX_SEAT_OFFSET:g} wheelbases); expected a point on the "
            "vehicle, x forward of the sprung c.g."
        )
    return xs


def _speeds(V):
    v = np.asarray(to_si(V, "m/s >0", "V"), dtype=float)
    return v


def _seat_tuple(vehicle, seat):
    """``(x, (x, mass, rate, damping) or None)`` of a named seat of the vehicle."""
    seat_x = getattr(vehicle, "seat_x", None)
    if seat_x is None:
        raise ParameterError(
            f"argument 'seat': got {seat!r}; this Vehicle has no named seats (give x=)"
        )
    xs = _position(vehicle, seat_x(seat), name="x")
    obj = vehicle.seat(seat)
    if getattr(obj, "has_cushion", False):
        return xs, (xs, obj.mass.magnitude, obj.rate.magnitude, obj.damping.magnitude)
    return xs, None


def _output(model, output, xs):
    if output not in model.outputs:
        raise ParameterError(
            f"argument 'output': got {output!r}; expected one of {', '.join(model.outputs)}"
        )
    return model.output(output, x=xs) if output == "acceleration" else model.output(output)


#: the unit of each output itself, from the unit of its gain per metre of road input
_Y_UNITS = {"1": "m", "rad/m": "rad", "1/s**2": "m/s**2", "rad/s**2/m": "rad/s**2", "N/m": "N"}


def _y_unit(out) -> str:
    """The unit of the output itself (its gain's unit is per metre of road)."""
    return _Y_UNITS[out.unit]


# --- modes ---------------------------------------------------------------------------------------
_MODE_ITEMS = ("mode 1", "mode 2", "mode 3", "mode 4")


@dataclasses.dataclass(frozen=True, repr=False)
class HalfCarModes(Result):
    """Damped modes of the half car, ascending natural frequency (last axis, 4 modes).

    ``natural_frequency`` ``|lambda| / 2 pi``, ``damped_frequency`` ``Im(lambda) / 2 pi`` (0 for
    an over-damped mode), ``damping_ratio`` ``-Re(lambda) / |lambda|``; ``node``: the body
    point forward of the c.g. that moves least in the mode, ``x = -Re(z conj(theta)) /
    |theta|^2`` from the mode shape (``inf`` when the mode does not pitch); ``shape`` (hidden):
    the complex displacement shapes (columns: modes; rows: heave, pitch, hop front, hop rear).
    """

    natural_frequency: object = field("natural frequency", "frequency", items=_MODE_ITEMS)
    damped_frequency: object = field("damped frequency", "frequency", items=_MODE_ITEMS)
    damping_ratio: object = field("damping ratio", "ratio", items=_MODE_ITEMS)
    node: object = field("body node, forward of the c.g.", "length", items=_MODE_ITEMS)
    shape: object = field("mode shapes", hidden=True, default=None)

    def _title(self):
        return "Damped half-car modes (bounce, pitch, two axle hops)"


def modes(vehicle) -> HalfCarModes:
    """Damped modes of the 4-DOF half car with suspension and tire damping.

    The eigenvalues of the state matrix of :func:`ride.models.half_car` (one batched
    eigen-decomposition, :func:`ride._lti.modes`). Fields of shape ``vehicle.shape + (4,)``.

    >>> import ride
    >>> m = modes(ride.examples.load("jaguar-xk150s"))
    >>> m.natural_frequency.shape, bool(m.natural_frequency[0] < m.natural_frequency[2])
    ((4,), True)
    """
    m = models.modes(models.half_car(_vehicle(vehicle)))
    z, th = m.shape[..., 0, :], m.shape[..., 1, :]
    mag = np.abs(th) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        node = np.where(mag > 1e-24 * np.abs(z) ** 2, -(z * np.conj(th)).real / mag, np.inf)
    return HalfCarModes(
        natural_frequency=Q_(m.natural_frequency, "Hz"),
        damped_frequency=Q_(m.damped_frequency, "Hz"),
        damping_ratio=Q_(m.damping_ratio, "dimensionless"),
        node=Q_(node, "m"),
        shape=m.shape,
    )


# --- gains and spectra ---------------------------------------------------------------------------
def gain(f, vehicle, V, output, *, x=_ORIGIN):
    """Complex gain of a half-car output per unit road displacement at the front wheels.

    The rear wheels see the same road ``l / V`` later. Outputs (:data:`OUTPUTS`): "heave" (c.g.,
    m/m), "pitch" (rad/m, nose up), "acceleration" (vertical at ``x`` forward of the c.g.,
    (m/s^2)/m), "pitch_acceleration" ((rad/s^2)/m), "travel_front", "travel_rear" (``zs - zus``
    at the axle), "tire_load_front", "tire_load_rear" (tire-spring load per wheel, N/m).

    Parameters
    ----------
    f : Quantity [frequency]
    vehicle : Vehicle
    V : Quantity [speed] (> 0)
    output : str
    x : Quantity [length], the body point of "acceleration" (ignored by the other outputs)

    Returns
    -------
    Quantity (complex), shape ``vehicle.shape + V.shape + f.shape``

    >>> import ride
    >>> car = ride.examples.load("jaguar-xk150s")
    >>> h = gain(Q_([0.0, 1.0], "Hz"), car, Q_(100, "km/h"), "heave")
    >>> f"{abs(h[0].magnitude):.3f}", f"{h.units:~P}"
    ('1.000', '')
    """
    fs = np.asarray(hertz(f), dtype=float)
    v = _speeds(V)
    xs = _position(_vehicle(vehicle), x)
    model = models.half_car(vehicle)
    out = _output(model, output, xs)
    return Q_(models.gain(model, out, fs, v), out.unit)


def response_psd(f, vehicle, road_class, V, output, *, x=_ORIGIN, value="mean", w=2.0):
    """One-sided PSD of a half-car output on an ISO 8608 road: ``|H(f)|^2 Gd(f / V) / V``.

    Eq 6.8 of the paper with the half car's gain (:func:`gain`) and the road's temporal PSD
    (:func:`ride.road.iso8608_psd`, :func:`ride.road.to_temporal`). Shape
    ``vehicle.shape + V.shape + f.shape``; units the output's squared per Hz.

    >>> import ride
    >>> car = ride.examples.load("jaguar-xk150s")
    >>> g = response_psd(Q_(1.0, "Hz"), car, "C", Q_(20, "m/s"), "acceleration")
    >>> f"{g.units:~P}"
    'm²/Hz/s⁴'
    """
    fs = np.asarray(hertz(f), dtype=float)
    v = _speeds(V)
    xs = _position(_vehicle(vehicle), x)
    model = models.half_car(vehicle)
    out = _output(model, output, xs)
    h = models.gain(model, out, fs, v)
    gd = _road_temporal(fs, v, road_class, value, w)
    return Q_(np.abs(h) ** 2 * gd, f"({_y_unit(out)})**2/Hz")


def _road_temporal(fs, v, road_class, value, w):
    """``Gd(f / V) / V`` (m^2/Hz), shape V.shape + f.shape."""
    vv = v[..., None]
    n = Q_(fs / vv, "1/m")
    with np.errstate(divide="ignore"):
        return _road.iso8608_psd(n, road_class, value=value, w=w).to("m**3").magnitude / vv


# --- RMS -----------------------------------------------------------------------------------------
def _undamped(name):
    return ParameterError(
        f"argument 'vehicle': {name or 'the vehicle'} has an undamped mode (no suspension or "
        "tire damper acts on it, e.g. damping = 0 on both axles): its response to a random "
        "road is unbounded, so the RMS is not evaluated"
    )


def _white_variance(model, out, v, level, weighting):
    """Exact variance on a w = 2 road of velocity level ``level`` (shape V.shape); a weighting
    enters through its poles and residues (:func:`ride._lti.white_velocity_variance` with
    ``weight=``), not as cascaded states."""
    from . import comfort

    A, B, c, d, e = model.realise(out)
    weight = comfort._weight_kernel(weighting)
    energy = _lti.white_velocity_variance(A, B, c, d, model.delays(v, c), e, weight=weight)
    return 0.5 * level * energy


def _grid_variance(model, out, v, road_class, value, w, weighting):
    """Variance by Simpson's rule in ln f of ``|W H|^2 Gd(f/V)/V`` on 400 points a decade over
    :data:`_GRID_BAND`, in chunks of frequencies (bounded memory), with the power-law head and
    tail of the integrand beyond the band (``inf`` where the power law does not decay, e.g. an
    output that follows the road, ``H(0) != 0``, on a ``w >= 1`` road). A weighting multiplies
    by ``|W(j 2 pi f)|^2`` from its own rational function: cascaded as states, its tiny values
    at the band's ends came out of cancelling modal sums, whose noise made the head's power law
    look non-decaying (``inf``)."""
    A, B, c, d, e = model.realise(out)
    from . import comfort

    gain = comfort._weight_gain(weighting)
    lo, hi = _GRID_BAND
    count = 2 * math.ceil(math.log10(hi / lo) * _PER_DECADE / 2) + 1  # odd: Simpson
    lnf = np.linspace(math.log(lo), math.log(hi), count)
    h = lnf[1] - lnf[0]
    weights = np.ones(count)
    weights[1:-1:2], weights[2:-1:2] = 4.0, 2.0
    weights *= h / 3.0
    delays = model.delays(v, c)
    # the vehicles' (and body points') axes, then the speeds' (as the delays have them)
    batch = np.broadcast_shapes((*A.shape[:-2], *(1,) * np.ndim(v)), delays.shape[:-1])
    per = max(1, int(np.prod(batch, dtype=np.int64)) * A.shape[-1] * B.shape[-1])
    step = max(16, _CHUNK // per)
    total = np.zeros(batch)
    for j in range(0, count, step):  # chunks of the frequency grid: bounded memory
        fj = np.exp(lnf[j : j + step])
        hj = _lti.freqresp(A, B, c, d, 1j * _TWO_PI * fj, e, delays)
        y = np.abs(hj) ** 2 * _road_temporal(fj, v, road_class, value, w) * gain(fj)  # per Hz
        total = total + np.sum(y * fj * weights[j : j + step], axis=-1)
    # power-law head and tail beyond the band: y ~ f^q near an end; the integral from 0 (or to
    # infinity) is y f / (q + 1) (or y f / (-q - 1)), infinite where the power does not decay.
    # At the top the wheels' cross term oscillates in f (period V / l) and averages out: the
    # tail is that of the sum of the wheels' own spectra, a smooth power law.
    fe = np.exp(lnf[[0, 1, -2, -1]])
    he = _lti.freqresp(A, B, c, d, 1j * _TWO_PI * fe, e, delays, combine=False)
    ge = _road_temporal(fe, v, road_class, value, w) * gain(fe)
    y0, y1 = (np.abs(he[..., k, :].sum(axis=-1)) ** 2 * ge[..., k] for k in (0, 1))
    y2, y3 = ((np.abs(he[..., k, :]) ** 2).sum(axis=-1) * ge[..., k] for k in (2, 3))
    f0, f1, f2, f3 = fe
    with np.errstate(divide="ignore", invalid="ignore"):
        q_lo = np.log(y1 / y0) / np.log(f1 / f0)
        q_hi = np.log(y3 / y2) / np.log(f3 / f2)
        head = np.where(y0 > 0, np.where(q_lo > -1.0, y0 * f0 / (q_lo + 1.0), np.inf), 0.0)
        tail = np.where(y3 > 0, np.where(q_hi < -1.0, y3 * f3 / (-q_hi - 1.0), np.inf), 0.0)
    total = total + head + tail
    lam = np.linalg.eigvals(A)
    stable = np.max(lam.real, axis=-1) < -1e-12 * np.max(np.abs(lam), axis=-1)
    stable = np.reshape(stable, (*stable.shape, *(1,) * (len(batch) - stable.ndim)))
    return np.where(stable, total, np.nan)


def rms(
    vehicle,
    road_class,
    V,
    output,
    *,
    x=_ORIGIN,
    weighting=None,
    value="mean",
    w=2.0,
    seat=None,
):
    """RMS of a half-car output on an ISO 8608 road at speed ``V``.

    On the standard's ``w = 2`` road the road velocity is white with the one-sided PSD
    ``S_v = (2 pi n0)^2 Gd(n0) V`` (:func:`ride.response.road_velocity_level`), and the variance
    is ``S_v / 2 * int h(t)^2 dt`` with ``h`` the response to a velocity impulse at the front
    wheels plus the same impulse ``l / V`` later at the rear, evaluated exactly by modal
    cross-Gramians (:func:`ride._lti.white_velocity_variance`): no frequency grid. A weighting
    ("Wk" vertical, "We" rotational, any of :data:`ride.comfort.WEIGHTINGS`) enters the same
    modal sums through the ISO 2631-1 filter's poles and residues (``weight=``), so the
    weighted RMS is exact too. For another waviness
    ``w`` the response PSD is integrated (Simpson in ``ln f``, 400 points a decade,
    1e-3 to 1e3 Hz).

    Outputs that follow the road's long waves (heave, pitch, and any displacement with
    ``H(0) != 0``) have infinite RMS on a ``w >= 1`` road (``inf``); their accelerations do not.

    Parameters
    ----------
    vehicle : Vehicle (any shape)
    road_class : str ("A"-"H") or Quantity [length^3] ``Gd(n0)``
    V : Quantity [speed], any shape
    output : str, one of :data:`OUTPUTS`; "seat_acceleration" with ``seat=``
    x : Quantity [length], the body point of "acceleration" (forward of the c.g.)
    weighting : str or None
    value : {"lower", "mean", "upper"}; w : float, the road's waviness
    seat : str, optional
        A named seat of the vehicle (``Vehicle.seats``): with a cushion (mass, rate, damping)
        the model gets its 1-DOF seat and "seat_acceleration" is the seat mass's.

    Returns
    -------
    Quantity, shape ``vehicle.shape`` broadcast with ``x``'s, then ``V.shape`` (the output's
    unit): an array of body points is crossed with the speeds, never paired with them

    >>> import ride
    >>> car = ride.examples.load("jaguar-xk150s")
    >>> a = rms(car, "C", Q_(100, "km/h"), "acceleration", weighting="Wk")
    >>> f"{a:.3f~P}"
    '0.932 m/s²'
    """
    vehicle = _vehicle(vehicle)
    v = _speeds(V)
    w = float(to_si(w, "1 >0", "w"))
    cushion = None
    if seat is not None:
        xs, cushion = _seat_tuple(vehicle, seat)
    else:
        xs = _position(vehicle, x)
    model = models.half_car(vehicle, seat=cushion)
    if output == "seat_acceleration" and cushion is None:
        output = "acceleration"  # a seat without a cushion moves with the body at its x
    out = _output(model, output, xs)
    if w == 2.0:
        from .response import road_velocity_level

        level = road_velocity_level(road_class, Q_(v, "m/s"), value=value).magnitude
        var = _white_variance(model, out, v, level, weighting)
    else:
        _road._road_class(road_class, value)  # checks the class before the grid
        var = _grid_variance(model, out, v, road_class, value, w, weighting)
    if np.any(np.isnan(var)):
        raise _undamped(vehicle.name)
    return Q_(np.sqrt(var), _y_unit(out))


def _seat_terms(vehicle, road_class, V, xs, *, seat=None, value="mean"):
    """The Wk-weighted RMS vertical acceleration at the seat (``x = xs``, or the named
    ``seat``'s cushion mass) and the We-weighted RMS pitch acceleration on a w = 2 road, for
    :func:`ride.comfort.seat_comfort`: what two :func:`rms` calls give, with one model and one
    eigen-decomposition for both when the seat has no cushion."""
    vehicle = _vehicle(vehicle)
    v = _speeds(V)
    cushion = None if seat is None else _seat_tuple(vehicle, seat)[1]
    if cushion is not None:  # the seat mass's own model for the vertical term
        vertical = rms(vehicle, road_class, V, "seat_acceleration", weighting="Wk", value=value,
                       seat=seat)  # fmt: skip
        pitch = rms(vehicle, road_class, V, "pitch_acceleration", weighting="We", value=value)
        return vertical, pitch
    from . import comfort
    from .response import road_velocity_level

    model = models.half_car(vehicle)
    level = road_velocity_level(road_class, Q_(v, "m/s"), value=value).magnitude
    A, B = model.state_space()
    outs = []
    for name, w in (("acceleration", "Wk"), ("pitch_acceleration", "We")):
        c, d, e = model.output_map(_output(model, name, xs))
        outs.append((c, d, e, comfort._weight_kernel(w)))
    var = _lti.white_velocity_variances(A, B, outs, model.delays(v, *(o[0] for o in outs)))
    var = [0.5 * level * x for x in var]
    if any(np.any(np.isnan(x)) for x in var):
        raise _undamped(vehicle.name)
    return Q_(np.sqrt(var[0]), "m/s**2"), Q_(np.sqrt(var[1]), "rad/s**2")


# --- wheel lift -----------------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True, repr=False)
class WheelLift(Result):
    """Wheel-lift probability per axle: ``P = Phi(-F_static / sigma)`` of the Gaussian dynamic
    tire load (the tire *spring* load, as :func:`ride.response.wheel_lift_probability`)."""

    front: object = field("front wheel-lift probability", "probability")
    rear: object = field("rear wheel-lift probability", "probability")
    front_load_rms: object = field("front RMS dynamic tire load", "force", "per wheel")
    rear_load_rms: object = field("rear RMS dynamic tire load", "force", "per wheel")

    def _title(self):
        return "Wheel lift, half car"


def wheel_lift_probability(vehicle, road_class, V, *, value="mean", w=2.0) -> WheelLift:
    """Probability that a wheel of each axle lifts, from the half car's dynamic tire load.

    Static load per wheel: ``(Ms lr / (2 l) + mus_front) g0`` at the front and
    ``(Ms lf / (2 l) + mus_rear) g0`` at the rear; the dynamic load is Gaussian with the RMS of
    "tire_load_front" / "tire_load_rear" (:func:`rms`); ``P = Phi(-static / sigma)``.

    >>> import ride
    >>> p = wheel_lift_probability(ride.examples.load("jaguar-xk150s"), "E", Q_(30, "m/s"))
    >>> bool(0 < p.front.magnitude < 0.5)
    True
    """
    from scipy.special import ndtr

    vehicle = _vehicle(vehicle)
    load = {
        side: rms(vehicle, road_class, V, f"tire_load_{side}", value=value, w=w).to("N")
        for side in ("front", "rear")
    }
    Ms, l = vehicle.sprung_mass.magnitude, vehicle.wheelbase.magnitude
    lf = vehicle.lf.magnitude
    static = {
        "front": (Ms * (l - lf) / (2 * l) + vehicle.front.unsprung_mass.magnitude) * _G0,
        "rear": (Ms * lf / (2 * l) + vehicle.rear.unsprung_mass.magnitude) * _G0,
    }
    p = {}
    for side in ("front", "rear"):  # the two axles
        sigma = load[side].magnitude
        st = np.asarray(static[side])
        st = np.reshape(st, (*st.shape, *(1,) * (np.ndim(sigma) - st.ndim)))
        p[side] = Q_(ndtr(-st / sigma), "dimensionless")
    return WheelLift(p["front"], p["rear"], load["front"], load["rear"])


# --- summary and figure data ---------------------------------------------------------------------
_SPEEDS = Q_([50.0, 100.0, 130.0], "km/h")


def _seats(vehicle):
    """``[(name, x [m])]`` of the vehicle's named seats (none before vehicle files name them)."""
    out = []
    for seat in getattr(vehicle, "seats", ()) or ():
        out.append((seat.name, float(np.asarray(vehicle.seat_x(seat.name).to("m").magnitude))))
    return out


def _comfort_seat(vehicle):
    """The seat of the summary's comfort line: the driver's, else the first named seat, else
    ``None`` (the c.g.)."""
    names = [n for n, _ in _seats(vehicle)]
    if "driver" in names:
        return "driver"
    return names[0] if names else None


@dataclasses.dataclass(frozen=True, repr=False)
class HalfCarSummary(Result):
    """The half car on an ISO 8608 road at a few speeds, beside the paper's two quarter cars.

    Arrays over ``speeds``: ISO 2631-1 Wk-weighted RMS vertical acceleration at the c.g., over
    the front and rear axles and at each named seat (``seats[k]`` for ``seat_names[k]``); the
    We-weighted RMS pitch acceleration; the wheel-lift probability per axle; the front and rear
    quarter cars' Wk values (the paper's ch. 6 view); ``comfort``:
    :func:`ride.comfort.seat_comfort` at ``comfort_at`` (the driver's seat; the c.g. when the
    vehicle names no seats, and ``note`` says so). An undamped vehicle is not evaluated: the
    values are ``inf`` and ``note`` says why.
    """

    road_class: str = field("ISO 8608 road class")
    speeds: object = field("speeds", "speed")
    cg: object = field("Wk a_w at the c.g.", "comfort")
    front_axle: object = field("Wk a_w over the front axle", "comfort")
    quarter_front: object = field("Wk a_w, front quarter car (ch. 6)", "comfort")
    rear_axle: object = field("Wk a_w over the rear axle", "comfort")
    quarter_rear: object = field("Wk a_w, rear quarter car (ch. 6)", "comfort")
    pitch: object = field("We a_w of the pitch acceleration", "angular_acceleration")
    wheel_lift_front: object = field("P(wheel lift), front", "probability")
    wheel_lift_rear: object = field("P(wheel lift), rear", "probability")
    comfort: object = field("seat comfort", default=None)
    comfort_at: str = field("comfort at", default="the c.g.")
    seat_names: tuple = field("named seats", hidden=True, default=())
    seats: object = field("Wk a_w at the seats", hidden=True, default=None)
    note: str = field("note", default="")

    def _title(self):
        return f"The half car on an ISO 8608 class {self.road_class} road (beyond the paper)"

    def extra_rows(self):
        from ._results import row

        if self.seats is None:
            return []
        return [
            row(f"Wk a_w at the {name} seat", value, key=f"seat.{name}", kind="comfort")
            for name, value in zip(self.seat_names, self.seats, strict=True)
        ]


_DIFFERENCE = (
    "The half car couples the axles through the body's pitch inertia (dynamic index {di:.3g}; "
    "the paper's two independent quarter cars are exact only at 1) and feeds the rear wheels "
    "the front wheels' road l/V later (wheelbase filtering), so its accelerations over the "
    "axles differ from the quarter cars'."
)


def half_car_summary(vehicle, road_class="C", speeds=_SPEEDS, *, value="mean") -> HalfCarSummary:
    """The half car on an ISO 8608 road beside the paper's quarter cars (for the report).

    Exact Wk-weighted RMS accelerations (:func:`rms`) at the c.g., over each axle and at each
    named seat, the We-weighted pitch acceleration, the wheel-lift probability per axle
    (:func:`wheel_lift_probability`), the front and rear quarter cars'
    (:func:`ride.comfort.weighted_sprung_acceleration`) and the seat comfort
    (:func:`ride.comfort.seat_comfort`) at the driver's seat (the c.g. without named seats).
    One scalar vehicle; arrays over ``speeds``.

    >>> import ride
    >>> s = half_car_summary(ride.examples.load("jaguar-xk150s"), "C", Q_([100], "km/h"))
    >>> f"{s.front_axle[0]:.3f~P}", f"{s.quarter_front[0]:.3f~P}"
    ('1.755 m/s²', '1.312 m/s²')
    """
    from . import comfort

    vehicle = _vehicle(vehicle)
    if vehicle.shape != ():
        raise ParameterError("argument 'vehicle': half_car_summary takes one (scalar) vehicle")
    gd = _road._road_class(road_class, value)  # checks the class first
    label = road_class if isinstance(road_class, str) else f"Gd(n0) = {gd:.3g} m^3"
    v = np.atleast_1d(np.asarray(to_si(speeds, "m/s >0", "speeds"), dtype=float))
    if v.ndim != 1:
        raise ShapeError("argument 'speeds': expected a scalar or a 1-D array of speeds")
    V = Q_(v, "m/s")
    seats = _seats(vehicle)
    where = _comfort_seat(vehicle)
    note = _DIFFERENCE.format(di=float(vehicle.dynamic_index.magnitude))
    if where is None:
        note += " The vehicle names no seats, so comfort is at the c.g."
    acc = lambda x: rms(vehicle, road_class, V, "acceleration", x=x, weighting="Wk", value=value)  # noqa: E731
    bare = [np.all(np.asarray(a.damping.magnitude) == 0) for a in (vehicle.front, vehicle.rear)]
    if all(bare):  # as the quarter cars of ch. 6 and App. C: without dampers, not evaluated
        inf = Q_(np.full(v.shape, np.inf), "m/s**2")
        half = Q_(np.full(v.shape, 0.5), "dimensionless")
        return HalfCarSummary(
            str(label), V.to("km/h"), inf, inf, inf, inf, inf, Q_(inf.magnitude, "rad/s**2"),
            half, half, note="Not evaluated: the suspension is undamped (damping = 0 on both "
            "axles); only the tires' damping would hold the body's resonances, so the "
            "response to a random road is unbounded or nearly so.",
        )  # fmt: skip
    cg = acc(_ORIGIN)

    def quarter(q):
        if np.all(np.asarray(q.cs.magnitude) == 0):  # that axle alone has no damper
            return Q_(np.full(v.shape, np.inf), "m/s**2")
        return comfort.weighted_sprung_acceleration(q, road_class, V, value=value)

    lift = wheel_lift_probability(vehicle, road_class, V, value=value)
    kw = {"seat": where} if where else {"x": _ORIGIN}
    return HalfCarSummary(
        road_class=str(label),
        speeds=V.to("km/h"),
        cg=cg,
        front_axle=acc(vehicle.lf),
        quarter_front=quarter(vehicle.front_quarter()),
        rear_axle=acc(-vehicle.lr),
        quarter_rear=quarter(vehicle.rear_quarter()),
        pitch=rms(vehicle, road_class, V, "pitch_acceleration", weighting="We", value=value),
        wheel_lift_front=lift.front,
        wheel_lift_rear=lift.rear,
        comfort=comfort.seat_comfort(vehicle, road_class, V, value=value, **kw),
        comfort_at=f"the {where} seat" if where else "the c.g.",
        seat_names=tuple(n for n, _ in seats),
        seats=[acc(Q_(x, "m")) for _, x in seats],  # over the vehicle's few named seats
        note=note,
    )


def report_section(vehicle, options):
    """The report's half-car section (:data:`ride.reporting.SECTIONS`): the summary on an
    ISO 8608 class C road at the report's road speeds, and the damped modes."""
    speeds, where = options.road_speeds()
    summary = options.once(half_car_summary, vehicle, "C", speeds)
    text = f"Speeds: {where}. " + summary.note if summary.note else f"Speeds: {where}."
    return options.once(modes, vehicle), dataclasses.replace(summary, note=text)


def figure_gains(vehicle, V=_FIGURE_SPEED, *, x=None, f=None):
    """Figure data: the half car's gains at one speed, showing the wheelbase-filter notches.

    ``|heave| / Zr``, ``K |pitch| / Zr`` (the pitch as the vertical motion at the radius of
    gyration) and the seat's ``|z + x theta| / Zr`` (at ``x``, default the driver's seat or
    the c.g.), all dimensionless, per unit road displacement at the front wheels, over
    0.1-30 Hz. The heave of a car whose axles carry equal shares dips where the wheelbase
    holds an odd number of half waves (``f = (2k+1) V / (2 l)``), the pitch where it holds
    whole waves (``f = k V / l``).

    >>> import ride
    >>> d = figure_gains(ride.examples.load("jaguar-xk150s"))
    >>> d.y.shape, d.labels[0]
    ((3, 600), 'heave')
    """
    from .figures import FigureData

    vehicle = _vehicle(vehicle)
    if vehicle.shape != ():
        raise ParameterError("argument 'vehicle': figure_gains takes one (scalar) vehicle")
    fq = Q_(np.geomspace(0.1, 30.0, 600), "Hz") if f is None else f
    where = _comfort_seat(vehicle)
    if x is None:
        x = vehicle.seat_x(where) if where else Q_(0.0, "m")
    xs = _position(vehicle, x)
    K = float(vehicle.K.to("m").magnitude)
    heave = np.abs(gain(fq, vehicle, V, "heave").magnitude)
    pitch = np.abs(gain(fq, vehicle, V, "pitch").to("1/m").magnitude) * K
    s2 = (_TWO_PI * np.asarray(hertz(fq))) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        seat = np.abs(gain(fq, vehicle, V, "acceleration", x=Q_(xs, "m")).magnitude) / s2
    v = float(to_si(V, "m/s >0", "V"))
    l = float(vehicle.wheelbase.to("m").magnitude)
    label = f"seat at x = {float(xs):.2f} m" + (f" ({where})" if where and x is not None else "")
    return FigureData(
        "half-car gains",
        f"half-car gains at {v * 3.6:.0f} km/h (wheelbase filter: rear input l/V later)",
        fq,
        Q_(np.stack([heave, pitch, seat]), "dimensionless"),
        ("heave", "pitch x K", label),
        "frequency",
        "gain per unit road displacement",
        f"first wheelbase notches at V/(2l) = {v / (2 * l):.2f} Hz (heave) and V/l = "
        f"{v / l:.2f} Hz (pitch) for a car with equal axle shares",
    )


def figure_seat_comfort(vehicle, classes="ABCD", speeds=None, *, x=None, value="mean"):
    """Figure data: the ISO 2631-1 vibration total value at the seat against speed, one curve
    per ISO 8608 class (:func:`ride.comfort.seat_comfort`; the driver's seat, else ``x`` or the
    c.g.).

    >>> import ride
    >>> d = figure_seat_comfort(ride.examples.load("jaguar-xk150s"), "BC")
    >>> d.y.shape, f"{d.y.units:~P}"
    ((2, 29), 'm/s²')
    """
    from . import comfort
    from .figures import FigureData

    vehicle = _vehicle(vehicle)
    if vehicle.shape != ():
        raise ParameterError("argument 'vehicle': figure_seat_comfort takes one vehicle")
    V = Q_(np.linspace(20.0, 160.0, 29), "km/h") if speeds is None else speeds
    cls = tuple(classes)
    if not cls:
        raise ParameterError("argument 'classes': expected at least one ISO 8608 class")
    gd = Q_(np.array([[_road._road_class(c, value)] for c in cls]), "m**3")
    where = _comfort_seat(vehicle) if x is None else None
    kw = {"seat": where} if where else {"x": Q_(0.0, "m") if x is None else x}
    s = comfort.seat_comfort(vehicle, gd, V, value=value, **kw)
    at = f"the {where} seat" if where else f"x = {float(s.x.to('m').magnitude):.2f} m"
    return FigureData(
        "seat comfort",
        f"ISO 2631-1 vibration total value at {at} against speed",
        Q_(np.asarray(to_si(V, "m/s >0", "speeds")) * 3.6, "km/h"),
        s.total,
        tuple(f"class {c}" for c in cls),
        "speed",
        "vibration total value a_v",
        "Wk vertical and 0.40 m/rad x We pitch (ISO 2631-1 clause 8.2); Annex C: 0.315 "
        "not uncomfortable, 0.5-1 fairly, 0.8-1.6 uncomfortable",
    )
