"""Beyond the paper: roll and the 7-DOF full car on two-track roads; Olley's G4.

The paper defers roll ("analogous to pitch"). Here the body heaves, pitches and rolls on four
wheels (:func:`ride.models.full_car`: per-wheel springs, dampers and tires, an anti-roll bar per
axle), and each side of the car runs in its own wheel track: the left and right tracks of an
ISO 8608 road have the same PSD ``G`` and the coherence ``gamma(n)`` of the isotropic surface
(:func:`ride.road.coherence`, Dodds & Robson 1973); the rear wheels see their track ``l / V``
after the front ones.

* :func:`modes`: the damped modes (natural and damped frequency, damping ratio), each named by
  its dominant motion (``kind``), the roll mode identified (``roll_mode``);
* :func:`roll_frequency`: the roll mode's natural frequency (exact), or the closed form
  :func:`roll_frequency_closed` from the axle roll stiffnesses :func:`axle_roll_stiffness` in
  series with the tires' :func:`tire_roll_stiffness`;
* :func:`gain`: the amplitude gain ``sqrt(S_y / G)`` of an output on a two-track road;
* :func:`response_psd`, :func:`rms`: the output PSD and RMS on an ISO 8608 road
  (``w = 2``) with the left/right coherence, by the method below.

**Two-track PSD.** With ``H_L = H_fl + H_rl e^{-s l/V}`` and ``H_R`` likewise the responses to
the left and right tracks, ``S_y = G [ |H_L|^2 + |H_R|^2 + 2 gamma Re(H_L conj H_R) ]``
``= G [ (1 + gamma)/2 |H_S|^2 + (1 - gamma)/2 |H_D|^2 ]`` with ``H_S = H_L + H_R`` (both tracks
alike: the half car) and ``H_D = H_L - H_R`` (opposite tracks: roll and warp).

**Method (rms).** ``gamma`` is not rational, so part of the integral needs a grid, but the
grid must not carry the slowly decaying tails (a velocity-white road, wheelbase delays). So,
with ``X = G (|H_S|^2 - |H_D|^2)`` and ``W(f) = 1 / (1 + (f_c / f)^8)`` a 4th-order Butterworth
high-pass:

``sigma^2 = V_S - 1/2 int W X df - 1/2 int (1 - gamma - W) X df``

``V_S`` (both tracks alike) and ``int W X = V_S,W - V_D,W`` are exact (modal cross-Gramians with
the input delays, :func:`ride._lti.white_velocity_variance`; ``V_D`` drives the right wheels
with the opposite sign): with an ISO 2631-1 weighting, the weighting and the Butterworth
filter enter the modal sums of the 14-state model by their poles and residues; without one,
the Butterworth filter (proper, not strictly proper: no pole-residue form) is cascaded as
states. Only
``(1 - gamma - W) X`` is integrated numerically: it vanishes at long waves like
``a^2 ln(1/a)`` (``a = 2 pi n d``) and at short waves faster than ``(f_c / f)^8`` and
``e^{-a}``, so a bounded grid ``a`` in ``[1e-9, 40]`` suffices: Gauss-Legendre panels (8 nodes)
uniform in ``ln n + 4 l n`` (0.05 in ``ln n``, four panels per wheelbase-interference period),
common to all vehicles and speeds, evaluated in chunks. With ``gamma = 1`` the method returns
the half car to rounding; its grid error, checked against an exactly solvable coherence and
against adaptive quadrature, is below 1e-9 of the variance (tests/test_full_car.py) for modes
damped by 2 % or more (the panels resolve peaks that wide; an independent review measured
1e-3 at 1 % and a large error at 0.005 %). A constant coherence needs no grid
(``(1 + c)/2 V_S + (1 - c)/2 V_D``). An ISO 2631-1 weighting multiplies the grid's integrand as
``|W|^2``.

Conventions: roll ``phi`` positive right side down (ISO 8855's sense, x forward, y left, z up);
a body point at ``(x, y)`` (x forward of the c.g., y left of the centre line) moves
``z + x theta + y phi``. Roll is about the longitudinal axis through the sprung c.g. (the
springs act vertically at the wheels; no roll centres, no lateral motion: lateral
acceleration is not modelled). The coherence uses the mean track ``(tf + tr) / 2`` as the
distance between the two wheel tracks (the rear wheels run in the front wheels' tracks).

A vehicle without dampers has undamped modes: its response to a random road is unbounded and
is not evaluated (a :class:`~ride.errors.ParameterError` that says so).

References: Gillespie, *Fundamentals of Vehicle Dynamics*, SAE 1992, ch. 5 and 7 (ride models,
roll stiffness); Dodds & Robson, J. Sound Vib. 31(2), 1973; ISO 8608:2016; Olley's rules as in
ch. 13 of the paper.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import _lti, models
from . import road as _road
from ._results import Result, field
from .errors import ParameterError
from .units import Q_, hertz, quantity, to_si
from .vehicle import Vehicle

__all__ = [
    "OUTPUTS",
    "FullCarModes",
    "RollMode",
    "FullCarRoad",
    "axle_roll_stiffness",
    "figure_coherence",
    "figure_roll_gain",
    "full_car_road",
    "gain",
    "modes",
    "response_psd",
    "rms",
    "roll_frequency",
    "roll_frequency_closed",
    "roll_mode",
    "tire_roll_stiffness",
]

_TWO_PI = 2.0 * math.pi
_ZERO_M = Q_(0.0, "m")
#: The outputs of :func:`gain`, :func:`response_psd` and :func:`rms`.
OUTPUTS = (
    "heave",
    "pitch",
    "roll",
    "acceleration",
    "pitch_acceleration",
    "roll_acceleration",
    *(f"travel_{w[0]}" for w in models.WHEELS),
    *(f"tire_load_{w[0]}" for w in models.WHEELS),
)
#: unit of each output itself (its gain is per metre of road)
_UNITS = {
    "heave": "m",
    "pitch": "rad",
    "roll": "rad",
    "acceleration": "m/s**2",
    "pitch_acceleration": "rad/s**2",
    "roll_acceleration": "rad/s**2",
    **{f"travel_{w[0]}": "m" for w in models.WHEELS},
    **{f"tire_load_{w[0]}": "N" for w in models.WHEELS},
}
_SIGNS_S = np.ones(4)  # both tracks alike
_SIGNS_D = np.array([1.0, -1.0, 1.0, -1.0])  # right track opposite
# the grid of the coherence integral (see the module docstring)
_A_LO, _A_HI = 1e-9, 40.0  # a = 2 pi n d: 1 - gamma < 1e-16, gamma < 1e-16
_H_LOG = 0.05  # panel width in ln n where the modes are (resolves peaks of damping >= 0.02)
_H_COARSE = 1.0  # panel width in ln n below them: the integrand is smooth powers and logs there
_BELOW_MODES = 0.2  # the coarse panels end at 0.2 x the lowest modal frequency / top speed
_PANELS_PER_PERIOD = 4  # panels per wheelbase-interference period 1/l in n
_GL = np.polynomial.legendre.leggauss(8)
_BUTTER_RATIO = 32.0  # f_c = lowest top frequency / 32: (f_c/f)^8 < 1e-12 at the grid's top
_CHUNK = 2_000_000  # complex numbers per chunk of (systems x speeds x nodes x inputs)


# --- arguments -----------------------------------------------------------------------------------
def _vehicle(vehicle) -> Vehicle:
    if not isinstance(vehicle, Vehicle):
        raise ParameterError(
            f"argument 'vehicle': got {type(vehicle).__name__}; expected a ride.Vehicle"
        )
    return vehicle


def _model(vehicle):
    """The full car of ``vehicle``; no roll data is a ParameterError saying what is missing."""
    return models.full_car(_vehicle(vehicle))


def _output(model, output, x, y):
    if output not in OUTPUTS:
        raise ParameterError(
            f"argument 'output': got {output!r}; expected one of {', '.join(OUTPUTS)}"
        )
    xs = np.asarray(to_si(x, "m", "x"), dtype=float)
    ys = np.asarray(to_si(y, "m", "y"), dtype=float)
    if output == "acceleration":
        return model.output(output, x=xs, y=ys)
    return model.output(output)


def _undamped(name):
    return ParameterError(
        f"argument 'vehicle': {name or 'the vehicle'} has an undamped mode (no suspension or "
        "tire damper acts on it, e.g. damping = 0 on both axles): its response to a random "
        "road is unbounded, so it is not evaluated"
    )


def _coherence_arg(coherence):
    """``("constant", c)`` for a number in [0, 1], ``("isotropic", None)`` for the model."""
    if isinstance(coherence, str):
        if coherence.strip().lower() in ("isotropic", "dodds-robson"):
            return "isotropic", None
        raise ParameterError(
            f"argument 'coherence': got {coherence!r}; expected 'isotropic' (Dodds & Robson) "
            "or a number in [0, 1]"
        )
    try:
        c = float(to_si(coherence, "1", "coherence"))
    except Exception:
        raise ParameterError(
            f"argument 'coherence': got {coherence!r}; expected 'isotropic' or a number in [0, 1]"
        ) from None
    if not 0.0 <= c <= 1.0:
        raise ParameterError(f"argument 'coherence': got {c}; expected a number in [0, 1]")
    return "constant", c


def _mean_track(model):
    g = model.geometry
    return 0.5 * (g["track_front"] + g["track_rear"])


# --- closed forms --------------------------------------------------------------------------------
@quantity(result="N*m/rad", wheel_rate="N/m >0", track="m >0", anti_roll_rate="N/m >=0")
def axle_roll_stiffness(wheel_rate, track, anti_roll_rate):
    """Roll stiffness of an axle's springs and anti-roll bar, ``(ks / 2 + k_ar) t^2`` per rad.

    The body rolled by ``phi`` moves the wheels ``+-(t/2) phi``: the two springs give
    ``2 ks (t/2)^2 phi``; the bar, ``k_ar`` of force at each wheel per unit of left-minus-right
    travel ``t phi``, gives ``k_ar t phi`` at each wheel on the arm ``t/2``: ``k_ar t^2 phi``
    (DESIGN.md's convention; Gillespie 1992, ch. 7). Rigid tires; per-wheel ``wheel_rate``.

    >>> f"{axle_roll_stiffness(Q_(20, 'kN/m'), Q_(1.5, 'm'), Q_(10, 'kN/m')):.0f~P}"
    '45000 m·N/rad'
    """
    return (0.5 * wheel_rate + anti_roll_rate) * track**2


@quantity(result="N*m/rad", tire_rate="N/m >0", track="m >0")
def tire_roll_stiffness(tire_rate, track):
    """Roll stiffness of an axle's two tires, ``kt t^2 / 2`` per rad (per-wheel ``tire_rate``).

    >>> f"{tire_roll_stiffness(Q_(200, 'kN/m'), Q_(1.5, 'm')):.0f~P}"
    '225000 m·N/rad'
    """
    return 0.5 * tire_rate * track**2


@quantity(result="Hz", roll_inertia="kg*m**2 >0", front="N*m/rad >0", rear="N*m/rad >0")
def roll_frequency_closed(roll_inertia, front, rear):
    """Body roll frequency on two axle roll stiffnesses, ``sqrt((K_f + K_r) / Jx) / 2 pi``.

    The roll analogue of Eq 2.1a: the sprung body alone, rolling about its longitudinal axis on
    the axles' roll stiffnesses in parallel (each axle's suspension in series with its tires
    when ``front``/``rear`` are series rates); the unsprung masses and the dampers ignored.
    For a left-right symmetric car roll decouples from heave and pitch, so with rigid tires
    this is the full car's roll frequency exactly (tests/test_full_car.py).

    >>> f"{roll_frequency_closed(Q_(400, 'kg*m**2'), Q_(25, 'kN*m'), Q_(20, 'kN*m')):.4f~P}"
    '1.6881 Hz'
    """
    return np.sqrt((front + rear) / roll_inertia) / _TWO_PI


def _closed_si(vehicle, tires=True):
    Jx, tf, tr, karf, karr = models.roll_data_si(_vehicle(vehicle))
    k = []
    for axle, t, kar in (("front", tf, karf), ("rear", tr, karr)):
        a = getattr(vehicle, axle)
        ks = axle_roll_stiffness.core(a.wheel_rate.magnitude, t, kar)
        if tires:
            kt = tire_roll_stiffness.core(a.tire_rate.magnitude, t)
            ks = ks * kt / (ks + kt)
        k.append(ks)
    return Jx, k[0], k[1]


def roll_frequency(vehicle, *, method="exact"):
    """Roll frequency of a vehicle with roll data [Hz].

    ``method="exact"``: the natural frequency of the roll mode of the damped 7-DOF full car
    (:func:`modes`, ``roll_mode``). ``method="closed"``: :func:`roll_frequency_closed` on each
    axle's :func:`axle_roll_stiffness` in series with its :func:`tire_roll_stiffness`
    (undamped, unsprung masses ignored: the roll analogue of the paper's ride frequency with
    the tires in series, Eq 2.4). ``method="body"``: the same on rigid tires, the body on its
    springs and bars alone (the model of the paper's bounce and pitch frequencies, ch. 8-9;
    Olley's G4 uses it); the full car's roll mode tends to it as the tires stiffen.

    >>> import ride
    >>> car = ride.examples.load("jaguar-xk150s")
    >>> f"{roll_frequency(car):.3f~P}", f"{roll_frequency(car, method='closed'):.3f~P}"
    ('1.645 Hz', '1.638 Hz')
    """
    if method in ("closed", "body"):
        Jx, kf, kr = _closed_si(vehicle, tires=method == "closed")
        return Q_(roll_frequency_closed.core(Jx, kf, kr), "Hz")
    if method != "exact":
        raise ParameterError(
            f"argument 'method': got {method!r}; expected 'exact', 'closed' or 'body'"
        )
    m = modes(vehicle)
    idx = m.roll_mode[..., None]
    return Q_(np.take_along_axis(m.natural_frequency.magnitude, idx, axis=-1)[..., 0], "Hz")


# --- modes ---------------------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True, repr=False)
class FullCarModes(Result):
    """Damped modes of the full car, ascending natural frequency (last axis, 7 modes).

    ``natural_frequency`` ``|lambda| / 2 pi``, ``damped_frequency`` ``Im(lambda) / 2 pi``,
    ``damping_ratio`` ``-Re(lambda) / |lambda|``; ``kind``: the dominant motion of each mode by
    its share of modal kinetic energy (``"heave"``, ``"pitch"``, ``"roll"``, ``"hop_front"`` /
    ``"tramp_front"`` for the front wheels in / out of phase, ``"hop_rear"``,
    ``"tramp_rear"``); ``roll_mode``: the index of the mode with the largest roll share (one
    per vehicle); ``shape`` (hidden): complex displacement shapes (rows: the 7 DOFs).
    """

    natural_frequency: object = field("natural frequency", "frequency")
    damped_frequency: object = field("damped frequency", "frequency")
    damping_ratio: object = field("damping ratio", "ratio")
    kind: object = field("dominant motion")
    roll_mode: object = field("roll mode (index)", hidden=True, default=None)
    shape: object = field("mode shapes", hidden=True, default=None)

    def _title(self):
        return "Damped full-car modes (heave, pitch, roll, four wheel hops)"


_KINDS = np.array(["heave", "pitch", "roll", "front", "rear"])


def modes(vehicle) -> FullCarModes:
    """Damped modes of the 7-DOF full car (one batched eigen-decomposition).

    Fields of shape ``vehicle.shape + (7,)`` (``roll_mode``: ``vehicle.shape``).

    >>> import ride
    >>> m = modes(ride.examples.load("jaguar-xk150s"))
    >>> m.kind[m.roll_mode], m.natural_frequency.shape
    ('roll', (7,))
    """
    mo = _model(vehicle)
    m = models.modes(mo)
    v = m.shape  # (..., 7 dofs, 7 modes)
    mass = np.diagonal(mo.M, axis1=-2, axis2=-1)[..., :, None]  # (..., 7, 1)
    e = mass * np.abs(v) ** 2
    e = e / np.sum(e, axis=-2, keepdims=True)
    groups = np.stack(
        [
            e[..., 0, :],
            e[..., 1, :],
            e[..., 2, :],
            e[..., 3, :] + e[..., 4, :],
            e[..., 5, :] + e[..., 6, :],
        ],
        axis=-2,
    )
    dom = np.argmax(groups, axis=-2)
    kind = _KINDS[dom].astype(object)
    for axle, (i, j) in (("front", (3, 4)), ("rear", (5, 6))):
        same = np.abs(v[..., i, :] + v[..., j, :]) >= np.abs(v[..., i, :] - v[..., j, :])
        kind = np.where(
            dom == (3 if axle == "front" else 4),
            np.where(same, f"hop_{axle}", f"tramp_{axle}"),
            kind,
        )
    kind = kind.astype(str)
    roll_mode = np.argmax(e[..., 2, :], axis=-1)
    kind = np.array(kind)
    return FullCarModes(
        natural_frequency=Q_(m.natural_frequency, "Hz"),
        damped_frequency=Q_(m.damped_frequency, "Hz"),
        damping_ratio=Q_(m.damping_ratio, "dimensionless"),
        kind=kind if kind.ndim > 1 else tuple(kind.tolist()),
        roll_mode=roll_mode,
        shape=v,
    )


# --- gains and spectra ---------------------------------------------------------------------------
def _sum_difference(mo, out, f, V):
    """``(H_S, H_D)``: the responses to identical and to opposite tracks per unit road
    displacement, each from its mirror part of the output (:func:`_parts`), so neither is a
    cancellation; batch + V.shape + f.shape."""
    s = 1j * _TWO_PI * np.asarray(f, dtype=float)
    H = []
    for part, signs in zip(_parts(out), (_SIGNS_S, _SIGNS_D), strict=True):
        A, B, c, d, e = mo.realise(part)
        H.append(_lti.freqresp(A, B * signs, c, d * signs, s, e * signs if e is not None else e,
                               mo.delays(V)))  # fmt: skip
    return H[0], H[1]


def _power_gain(HS, HD, gam):
    """``(1 + gamma)/2 |H_S|^2 + (1 - gamma)/2 |H_D|^2`` (the module docstring's ``S_y / G``)."""
    return 0.5 * (1.0 + gam) * np.abs(HS) ** 2 + 0.5 * (1.0 - gam) * np.abs(HD) ** 2


def _gamma(kind, c, mo, f, V):
    if kind == "constant":
        return c
    d = _mean_track(mo)
    n = np.asarray(f, dtype=float) / V[..., None]  # V.shape + f.shape (f 1-D)
    d = np.reshape(d, (*np.shape(d), *(1,) * n.ndim))
    return _road.coherence_si(n, d)


def gain(f, vehicle, V, output, *, x=_ZERO_M, y=_ZERO_M, coherence="isotropic"):
    """Amplitude gain ``sqrt(S_y / G)`` of a full-car output on a two-track road.

    ``G`` is the PSD of each track, ``S_y`` the output's (module docstring):
    ``|gain|^2 = |H_L|^2 + |H_R|^2 + 2 gamma Re(H_L conj H_R)``. With ``coherence=1`` the
    tracks are identical and the gain is the magnitude of the half car's
    (:func:`ride.half_car.gain`), roll 0; with the isotropic coherence roll appears at long
    wavelengths of the order of the track. Real, >= 0; shape vehicle.shape + V.shape + f.shape.

    Parameters
    ----------
    f : Quantity [frequency], 1-D
    vehicle : Vehicle with roll data (tracks, roll inertia)
    V : Quantity [velocity] (> 0)
    output : str, one of :data:`OUTPUTS`
    x, y : Quantity [length]: the body point of "acceleration" (forward of the c.g., left)
    coherence : "isotropic" (:func:`ride.road.coherence`) or a number in [0, 1]

    >>> import ride
    >>> car = ride.examples.load("jaguar-xk150s")
    >>> g = gain(Q_([1.0, 2.0], "Hz"), car, Q_(20, "m/s"), "roll")
    >>> g.units, bool(g.magnitude[0] > 0)
    (<Unit('radian / meter')>, True)
    """
    mo = _model(vehicle)
    out = _output(mo, output, x, y)
    ff = np.atleast_1d(np.asarray(hertz(f, "f"), dtype=float))
    if ff.ndim != 1:
        raise ParameterError("argument 'f': expected a 1-D array of frequencies")
    v = np.asarray(to_si(V, "m/s >0", "V"), dtype=float)
    kind, c = _coherence_arg(coherence)
    HS, HD = _sum_difference(mo, out, ff, v)
    g = np.sqrt(_power_gain(HS, HD, _gamma(kind, c, mo, ff, v)))
    g = g.reshape(*g.shape[:-1], *np.shape(np.asarray(hertz(f, "f"))))
    return Q_(g, f"{_UNITS[output]}/m")


def response_psd(
    f,
    vehicle,
    road_class,
    V,
    output,
    *,
    x=_ZERO_M,
    y=_ZERO_M,
    value="mean",
    coherence="isotropic",
):
    """One-sided PSD of a full-car output on an ISO 8608 road (``w = 2``) with two tracks.

    ``S_y(f) = |gain|^2 G(f)``, ``G(f) = Gd(f / V) / V`` the temporal PSD of each track.
    Shape vehicle.shape + V.shape + f.shape.

    >>> import ride
    >>> car = ride.examples.load("jaguar-xk150s")
    >>> psd = response_psd(Q_([1.0], "Hz"), car, "C", Q_(20, "m/s"), "roll_acceleration")
    >>> f"{psd.units:~P}"
    'rad²/Hz/s⁴'
    """
    ff = np.asarray(hertz(f, "f"), dtype=float)
    if np.any(ff <= 0.0):
        raise ParameterError(
            "argument 'f': got 0 Hz; expected frequencies > 0 (the road PSD is infinite at 0)"
        )
    g = gain(f, vehicle, V, output, x=x, y=y, coherence=coherence).magnitude
    v = np.asarray(to_si(V, "m/s >0", "V"), dtype=float)
    gd0 = _road.iso8608_roughness(road_class, value=value).magnitude
    vv = np.reshape(v, (*v.shape, *(1,) * ff.ndim))
    with np.errstate(divide="ignore"):
        G = gd0 * (ff / vv / _road.N0) ** -2.0 / vv
    return Q_(g**2 * G, f"({_UNITS[output]})**2/Hz")


# --- rms -----------------------------------------------------------------------------------------
def _butterworth_sections(fc):
    """A 4th-order Butterworth high-pass at ``fc`` [Hz] as two sections ``(num, den)``:
    ``s^2 / (s^2 + 2 zeta wc s + wc^2)`` with ``zeta = sin(pi/8), cos(pi/8)``, so
    ``|W|^2 = 1 / (1 + (fc/f)^8)``."""
    wc = _TWO_PI * fc
    return [
        ([1.0, 0.0, 0.0], [1.0, 2.0 * z * wc, wc * wc])
        for z in (math.sin(math.pi / 8), math.cos(math.pi / 8))
    ]


def _butterworth_hp(fc):
    """:func:`_butterworth_sections` as state space, to be cascaded."""
    wc = _TWO_PI * fc
    out = []
    for num, den in _butterworth_sections(fc):
        Aw, Bw, cw, dw = _lti.tf2ss(num, den)
        # the same filter with its state scaled by wc^2: the canonical form's output row is
        # ~wc^2 and cancels in H(0) = 0; scaled, the modal sums keep 1e-13 of it, not 1e-9
        out.append((Aw, Bw * wc * wc, cw / (wc * wc), dw))
    return out


def _energy(A, B, c, d, e, tau, signs):
    """``int h^2`` with the inputs multiplied by ``signs`` (exact; batch + speeds)."""
    return _lti.white_velocity_variance(A, B * signs, c, d * signs, tau, e * signs)


def _grid(n_lo, n_hi, l_max, n_modes):
    """Gauss-Legendre nodes and weights (in n) of the coherence integral on ``[n_lo, n_hi]``:
    8-node panels of unit width in ``u = ln n / h(n) + 4 l n``, where ``h`` goes from
    ``_H_COARSE`` well below the lowest mode (wavenumber ``n_modes``) to ``_H_LOG`` above."""

    def u(n):
        fine = (1.0 / _H_LOG - 1.0 / _H_COARSE) * np.log1p(n / n_modes)
        return np.log(n) / _H_COARSE + fine + _PANELS_PER_PERIOD * l_max * n

    n_tab = np.geomspace(n_lo, n_hi, 20001)
    u_tab = u(n_tab)
    edges_u = np.linspace(u_tab[0], u_tab[-1], int(np.ceil(u_tab[-1] - u_tab[0])) + 1)
    edges = np.exp(np.interp(edges_u, u_tab, np.log(n_tab)))
    edges[0], edges[-1] = n_lo, n_hi
    x, w = _GL
    lo, hi = edges[:-1, None], edges[1:, None]
    nodes = 0.5 * (hi - lo) * x + 0.5 * (hi + lo)
    weights = 0.5 * (hi - lo) * w
    return nodes.ravel(), weights.ravel()


# left-right mirror: roll and the left/right wheels swap (q), the left/right inputs swap (u)
_MIRROR_Q = np.zeros((7, 7))
for _i, _j, _sgn in ((0, 0, 1), (1, 1, 1), (2, 2, -1), (3, 4, 1), (4, 3, 1), (5, 6, 1), (6, 5, 1)):
    _MIRROR_Q[_i, _j] = _sgn
_MIRROR_U = np.eye(4)[[1, 0, 3, 2]]


def _parts(out):
    """The output's mirror-symmetric and antisymmetric parts ``(y_s, y_a)``, ``y = y_s + y_a``.

    The car is left-right symmetric, so identical tracks excite only ``y_s`` and opposite
    tracks only ``y_a``: ``H_S(y) = H_S(y_s)``, ``H_D(y) = H_D(y_a)`` exactly (roll has
    ``y_s = 0``, so its in-phase variance is 0, not rounding left over from a cancellation)."""
    sym = dict(
        Sq=0.5 * (out.Sq + out.Sq @ _MIRROR_Q),
        Sv=0.5 * (out.Sv + out.Sv @ _MIRROR_Q),
        Sa=0.5 * (out.Sa + out.Sa @ _MIRROR_Q),
        Su=0.5 * (out.Su + out.Su @ _MIRROR_U),
    )
    anti = {k: getattr(out, k) - v for k, v in sym.items()}
    return dataclasses.replace(out, **sym), dataclasses.replace(out, **anti)


def _weighting_ss(weighting):
    """The ISO 2631-1 weighting as state space (:func:`ride.comfort.weighting_state_space`)."""
    from . import comfort

    return comfort.weighting_state_space(weighting)


def _realise(mo, out, weighting):
    """``(A, B, c, d, e)`` of ``out`` with the ISO 2631-1 weighting cascaded, ``e`` an array."""
    A, B, c, d, e = mo.realise(out)
    if weighting is not None:
        A, B, c, d, e = _lti.cascade(A, B, c, d, *_weighting_ss(weighting), e=e)
    e = np.zeros_like(d) if e is None else e
    if np.any(e != 0.0):  # no full-car output feeds the road velocity through (kept honest)
        raise ParameterError(
            "the two-track integral needs an output without road-velocity feedthrough"
        )
    return A, B, c, d, e


def _kernel(weighting, fc=None):
    """The filter of an exact part as a :class:`ride._lti.WeightKernel`: the ISO 2631-1
    weighting (``None``: none) times, with ``fc``, the 4th-order Butterworth high-pass of
    :func:`_butterworth_hp`; ``None`` when there is neither."""
    from . import comfort

    if fc is None:
        return comfort._weight_kernel(weighting)
    num, den = comfort.weighting_polynomials(weighting) if weighting else (np.ones(1), np.ones(1))
    for n, d in _butterworth_sections(fc):  # the two sections
        num, den = np.polymul(num, n), np.polymul(den, d)
    return _lti.weight_kernel(num, den)


def _exact_parts(mo, out, tau, weighting, fc, modal):
    """``int h^2`` of the in-phase part (both tracks alike) through the weighting, and of the
    in-phase and the opposite-phase parts through the weighting and the Butterworth high-pass
    at ``fc``: with a weighting, one decomposition of the model for the three (the filters by
    their poles and residues, :func:`ride._lti.white_velocity_variances`). Without one (the
    Butterworth alone is proper, not strictly proper: no pole-residue form), or with a
    weighting whose poles meet the Butterworth's, the filters are cascaded as states."""
    A, B = mo.state_space()
    sym, anti = (_output_map(mo, part) for part in _parts(out))
    try:
        kw, kwb = _kernel(weighting), _kernel(weighting, fc)
    except ParameterError:
        sys_s, sys_a = (_realise(mo, part, weighting) for part in _parts(out))
        butter = _butterworth_hp(fc)
        both = [_cascade_all(sys_s, butter), _cascade_all(sys_a, butter)]
        return (
            _energy(*sys_s, tau, _SIGNS_S),
            _energy(*both[0], tau, _SIGNS_S),
            _energy(*both[1], tau, _SIGNS_D),
        )
    outs = [(*sym, kw, _SIGNS_S), (*sym, kwb, _SIGNS_S), (*anti, kwb, _SIGNS_D)]
    return _lti.white_velocity_variances(A, B, outs, tau, modal=modal)


def _cascade_all(sys, sections):
    for sec in sections:  # the filter's two sections
        sys = _lti.cascade(*sys[:4], *sec, e=sys[4])
    return sys


def _output_map(mo, out):
    """``(c, d, e)`` of ``out``; the two-track integral needs ``e = 0`` (checked)."""
    c, d, e = mo.output_map(out)
    e = np.zeros_like(d) if e is None else e
    if np.any(e != 0.0):  # no full-car output feeds the road velocity through (kept honest)
        raise ParameterError(
            "the two-track integral needs an output without road-velocity feedthrough"
        )
    return c, d, e


def _isotropic_variance(mo, out, v, level, weighting=None, gamma=None, modal=None):
    """The variance of ``out`` on a road with the isotropic coherence (module docstring),
    batch + V; ``gamma(n, d)`` replaces the coherence (tests: an exactly solvable one);
    ``modal`` the model's eigen-decomposition when the caller has it.

    The exact parts are the mirror parts of :func:`_parts` through the weighting (and the
    Butterworth high-pass), by :func:`_exact_parts`; the grid uses the unweighted output and
    multiplies by ``|W(j 2 pi f)|^2``."""
    A = mo.state_space()[0]
    modal = _lti.eig(A) if modal is None else modal
    tau = mo.delays(v, *(_output_map(mo, part)[0] for part in _parts(out)))
    dm = _mean_track(mo)
    l = mo.geometry["wheelbase"]
    n_lo = _A_LO / (_TWO_PI * np.max(dm))
    n_hi = _A_HI / (_TWO_PI * np.min(dm))
    fc = n_hi * np.min(v) / _BUTTER_RATIO
    var_s, wx_s, wx_a = _exact_parts(mo, out, tau, weighting, fc, modal)
    wx = wx_s - wx_a
    # the modal form once per vehicle (as _lti.freqresp): H_i(s) = sum_p r_pi / (s - lam_p) + d_i
    A, B, c, d, _ = _realise(mo, out, None)
    from . import comfort

    gain = comfort._weight_gain(weighting)
    lam, r = _lti.residues(A, B, c, modal=modal)
    n_modes = _BELOW_MODES * np.min(np.abs(lam)) / _TWO_PI / np.max(v)
    nodes, weights = _grid(n_lo, n_hi, float(np.max(l)), max(n_modes, 2.0 * n_lo))
    batch, nv = r.shape[:-2], v.ndim  # the outputs' batch (body points) may exceed the model's
    lam = np.broadcast_to(lam, (*batch, lam.shape[-1]))
    lam_x = np.reshape(lam, (*batch, *(1,) * nv, 1, lam.shape[-1]))
    r_x = np.reshape(r, (*batch, *(1,) * nv, *r.shape[-2:]))
    d_x = np.reshape(np.broadcast_to(d, (*batch, 4)), (*batch, *(1,) * nv, 1, 4))
    tau_x = tau[..., None, :]  # batch + V + (1, 4)
    # the coherence depends on the track only: evaluated once per distinct track width
    tracks, which = np.unique(np.ravel(dm), return_inverse=True)
    which = np.reshape(which, np.shape(dm))
    total = np.zeros((*batch, *v.shape))
    per = max(1, int(np.prod((*batch, *v.shape), dtype=np.int64)) * A.shape[-1])
    step = max(16, _CHUNK // per)
    for j in range(0, nodes.size, step):  # chunks of the grid: bounded memory, not a data loop
        n = nodes[j : j + step]
        f = v[..., None] * n  # V.shape + (F,)
        s = 1j * _TWO_PI * f
        H = (1.0 / (s[..., None] - lam_x)) @ r_x + d_x  # batch + V + (F, 4)
        H = H * np.exp(-s[..., None] * tau_x)  # batch + V + (F, 4); e = 0 (checked)
        HL, HR = H[..., 0] + H[..., 2], H[..., 1] + H[..., 3]
        table = (_road.coherence_si if gamma is None else gamma)(n, tracks[:, None])  # (T, F)
        gam = np.reshape(table[which], (*np.shape(dm), *(1,) * nv, n.size))
        W = 1.0 / (1.0 + (fc / f) ** 8)
        X = 4.0 * (HL * np.conj(HR)).real / (_TWO_PI * f) ** 2  # |H_S|^2 - |H_D|^2, velocity
        X = X * gain(f)
        total = total + np.sum((1.0 - gam - W) * X * (v[..., None] * weights[j : j + step]), -1)
    # variances per unit velocity level: (level / 2) int h^2 and level int |H/(2 pi f)|^2 df
    return np.where(
        np.isfinite(var_s), 0.5 * level * var_s - 0.25 * level * wx - 0.5 * level * total, var_s
    )


def _variance(mo, out, v, level, kind, c, weighting=None, name=""):
    """Variance of ``out`` of model ``mo`` at speeds ``v`` on a road of velocity level
    ``level`` (batch + V.shape), coherence ``(kind, c)`` as :func:`_coherence_arg`."""
    if weighting is not None:
        _weighting_ss(weighting)  # an unknown weighting is refused before any work
    A, B = mo.state_space()
    modal = _lti.eig(A)  # once: the stability test, the exact parts and the grid's modal form
    if not np.all(_lti._stable(modal[0])):
        raise _undamped(name)
    if kind == "constant":
        sym, anti = (_output_map(mo, part) for part in _parts(out))
        kw = _kernel(weighting)
        outs = [(*sym, kw, _SIGNS_S), (*anti, kw, _SIGNS_D)]
        tau = mo.delays(v, sym[0], anti[0])
        var_s, var_d = _lti.white_velocity_variances(A, B, outs, tau, modal=modal)
        var = 0.5 * level * var_s
        if c < 1.0:
            var = 0.5 * (1.0 + c) * var + 0.5 * (1.0 - c) * 0.5 * level * var_d
        return var
    return _isotropic_variance(mo, out, v, level, weighting, modal=modal)


def rms(
    vehicle,
    road_class,
    V,
    output,
    *,
    x=_ZERO_M,
    y=_ZERO_M,
    weighting=None,
    value="mean",
    coherence="isotropic",
):
    """RMS of a full-car output on an ISO 8608 road (``w = 2``) with two coherent tracks.

    Exact for a constant coherence; for the isotropic one the method of the module docstring
    (exact parts plus a bounded grid for the part that the coherence weights; grid error below
    1e-9 of the variance for modes damped by 2 % or more, larger for lighter damping). ``inf``
    for outputs that follow the road's long waves (heave, pitch). ``weighting``: an ISO 2631-1
    weighting (``"Wk"``, ``"We"``, ...) of an acceleration output: by its poles and residues in
    the exact parts, ``|W(j 2 pi f)|^2`` on the grid.
    Shape vehicle.shape broadcast with x's and y's, then V.shape (points are crossed with the
    speeds, never paired with them).

    >>> import ride
    >>> car = ride.examples.load("jaguar-xk150s")
    >>> r = rms(car, "C", Q_([20.0, 30.0], "m/s"), "roll_acceleration")
    >>> r.units, r.shape
    (<Unit('radian / second ** 2')>, (2,))
    """
    if weighting is not None and not output.endswith("acceleration"):
        raise ParameterError(
            f"argument 'weighting': {weighting!r} weights accelerations; got output {output!r}"
        )
    mo = _model(vehicle)
    out = _output(mo, output, x, y)
    v = np.asarray(to_si(V, "m/s >0", "V"), dtype=float)
    kind, c = _coherence_arg(coherence)
    gd0 = _road.iso8608_roughness(road_class, value=value).magnitude
    level = (_TWO_PI * _road.N0) ** 2 * gd0 * v  # one-sided road-velocity PSD, m^2/s per Hz
    var = _variance(mo, out, v, level, kind, c, weighting, getattr(vehicle, "name", ""))
    unit = _UNITS[output]
    return Q_(np.sqrt(np.maximum(var, 0.0)), unit)


# --- figures and the report ----------------------------------------------------------------------
def figure_roll_gain(vehicle, *, speeds=None, f=None):
    """Roll gain (rad per m of road, amplitude ``sqrt(S_roll / G)``) on an isotropic two-track
    road versus frequency at three speeds (the data of ``ride plot NAME roll-gain``).

    >>> import ride
    >>> d = figure_roll_gain(ride.examples.load("jaguar-xk150s"))
    >>> d.labels, d.y.shape
    (('50 km/h', '80 km/h', '110 km/h'), (3, 600))
    """
    from .figures import FigureData

    v = Q_([50.0, 80.0, 110.0], "km/h") if speeds is None else speeds
    ff = Q_(np.geomspace(0.2, 30.0, 600), "Hz") if f is None else f
    g = gain(ff, vehicle, v.to("m/s"), "roll")
    return FigureData(
        "roll gain",
        "roll per unit track roughness on a two-track road (isotropic coherence)",
        ff,
        g,
        tuple(f"{x:g} {v.units:~P}" for x in np.atleast_1d(v.magnitude)),
        "frequency",
        "roll gain",
        "sqrt(S_roll / G): left and right tracks of the same ISO 8608 PSD with the "
        "Dodds & Robson coherence over the mean track; the rear wheels l / V later",
    )


def figure_coherence(vehicle=None, *, track_width=None, n=None):
    """Left/right coherence of an isotropic road versus wavenumber for the vehicle's mean
    track (or ``track_width``): ``gamma`` and the magnitude-squared ``gamma^2``.

    >>> d = figure_coherence(track_width=Q_(1.5, "m"))
    >>> d.labels
    ('coherence gamma (Dodds & Robson)', 'squared coherence gamma^2')
    """
    from .figures import FigureData

    if track_width is None:
        if vehicle is None:
            raise ParameterError("give 'vehicle' (with tracks) or 'track_width'")
        track_width = Q_(float(np.mean(_mean_track(_model(vehicle)))), "m")
    nn = Q_(np.geomspace(0.005, 2.0, 400), "1/m") if n is None else n
    g = _road.coherence(nn, track_width)
    return FigureData(
        "coherence",
        f"coherence of the left and right wheel tracks, {track_width:.3g~P} apart",
        nn,
        Q_(np.stack([g, g**2]), ""),
        ("coherence gamma (Dodds & Robson)", "squared coherence gamma^2"),
        "wavenumber",
        "coherence",
        "isotropic road surface (Dodds & Robson 1973), w = 2: gamma = a K1(a), a = 2 pi n d",
    )


@dataclasses.dataclass(frozen=True, repr=False)
class FullCarRoad(Result):
    """Roll and the full car on a two-track ISO 8608 road (the report's section).

    RMS values on the road ``road_class`` at ``speed`` with the isotropic left/right
    coherence; the seat is the vehicle's first named seat (or the c.g.), and
    ``seat_acceleration_half`` is the half car's value there (both tracks alike), the
    difference being what the half car misses.
    """

    road_class: str = field("road (ISO 8608 class)")
    speed: object = field("speed V", "speed")
    roll_frequency: object = field("roll frequency (full car, damped 7-DOF)", "frequency")
    roll_frequency_closed: object = field(
        "roll frequency, body on the axle roll stiffnesses and tires", "frequency"
    )
    roll_stiffness_front: object = field(
        "front roll stiffness (ks/2 + k_ar) t^2, per rad", "moment"
    )
    roll_stiffness_rear: object = field("rear roll stiffness (ks/2 + k_ar) t^2, per rad", "moment")
    roll_rms: object = field("RMS roll angle", "angle", default=None)
    roll_acceleration_rms: object = field(
        "RMS roll acceleration", "angular_acceleration", default=None
    )
    seat: str = field("seat", default="")
    seat_acceleration_rms: object = field(
        "RMS vertical acceleration at the seat, two tracks", "acceleration", default=None
    )
    seat_acceleration_half: object = field(
        "the same, half car (identical tracks)", "acceleration", default=None
    )
    note: str = field("note", default="")

    def _title(self):
        return "Roll and the full car on a two-track road"


def full_car_road(vehicle, road_class="C", V=None) -> FullCarRoad:
    """The roll frequencies, axle roll stiffnesses and the RMS roll, roll acceleration and seat
    acceleration of a vehicle with roll data on a two-track road (isotropic coherence).

    A vehicle without dampers gets the frequencies and a note saying why the road responses
    are not evaluated.

    >>> import ride
    >>> r = full_car_road(ride.examples.load("jaguar-xk150s"))
    >>> r.seat, r.roll_acceleration_rms.shape
    ('driver', (3,))
    """
    v = Q_([50.0, 80.0, 110.0], "km/h") if V is None else V
    _, kf, kr = _closed_si(vehicle, tires=False)
    f, r = vehicle.front, vehicle.rear
    kw = dict(
        road_class=str(road_class),
        speed=v,
        roll_frequency=roll_frequency(vehicle),
        roll_frequency_closed=roll_frequency(vehicle, method="closed"),
        roll_stiffness_front=Q_(kf, "N*m"),
        roll_stiffness_rear=Q_(kr, "N*m"),
    )
    if vehicle.seats:
        seat = vehicle.seats[0]
        x, y = vehicle.seat_x(seat.name), seat.lateral
        kw["seat"] = seat.name
    else:
        x, y = _ZERO_M, _ZERO_M
        kw["seat"] = "c.g. (the vehicle has no named seats)"
    words = (
        f"class {road_class}, left and right tracks with the isotropic coherence (Dodds & "
        f"Robson) over the mean track {float(np.mean(0.5 * (f.track + r.track).magnitude)):.3g} m"
    )
    try:
        kw["roll_rms"] = rms(vehicle, road_class, v, "roll").to("deg")
        kw["roll_acceleration_rms"] = rms(vehicle, road_class, v, "roll_acceleration")
        kw["seat_acceleration_rms"] = rms(vehicle, road_class, v, "acceleration", x=x, y=y)
        mo = models.half_car(vehicle)
        vv = v.to("m/s").magnitude
        level = (_TWO_PI * _road.N0) ** 2 * _road.iso8608_roughness(road_class).magnitude * vv
        var = models.white_road_variance(mo, "acceleration", vv, level, x=to_si(x, "m", "x"))
        kw["seat_acceleration_half"] = Q_(np.sqrt(var), "m/s**2")
        kw["note"] = f"RMS values on a {words}; the half car sees one track under both sides"
    except ParameterError as exc:
        if "undamped" not in str(exc):
            raise
        kw["note"] = f"road responses not evaluated: {str(exc).removeprefix('argument ')}"
    return FullCarRoad(**kw)


def report_section(vehicle, options):
    """The report's "Roll and the full car" section: the modes and the road responses, or a
    note that the vehicle has no roll data."""
    if not getattr(vehicle, "has_roll_data", False):
        return FullCarNoRoll()
    speeds, words = options.road_speeds()
    m = options.once(modes, vehicle)
    road = full_car_road(vehicle, "C", speeds)
    road = dataclasses.replace(road, note=f"{road.note} (speeds: {words})")
    return m, road


@dataclasses.dataclass(frozen=True, repr=False)
class FullCarNoRoll(Result):
    """The section of a vehicle without roll data."""

    note: str = field(
        "note",
        default="not evaluated: the vehicle has no roll data (front and rear track and the roll "
        "inertia or radius of gyration; anti-roll bars optional)",
    )

    def _title(self):
        return "Roll and the full car"


@dataclasses.dataclass(frozen=True, repr=False)
class RollMode(Result):
    """The roll mode beside the bounce and pitch modes (ch. 8-9 of the report)."""

    natural_frequency: object = field("roll frequency (full car, damped 7-DOF)", "frequency")
    damping_ratio: object = field("roll mode damping ratio", "ratio")
    closed_form: object = field(
        "roll frequency, body on the axle roll stiffnesses and tires", "frequency"
    )
    body: object = field(
        "roll frequency, body on springs and bars (rigid tires; Olley G4)", "frequency"
    )

    def _title(self):
        return "The roll mode (full car)"


def roll_mode(vehicle) -> RollMode:
    """The roll mode of a vehicle with roll data: natural frequency and damping ratio of the
    full car's roll mode (:func:`modes`) and the closed form (:func:`roll_frequency`).

    >>> import ride
    >>> r = roll_mode(ride.examples.load("jaguar-xk150s"))
    >>> f"{r.natural_frequency:.3f~P}", round(float(r.damping_ratio), 3)
    ('1.645 Hz', 0.175)
    """
    m = modes(vehicle)
    i = m.roll_mode[..., None]
    pick = lambda q: np.take_along_axis(q.magnitude, i, axis=-1)[..., 0]  # noqa: E731
    return RollMode(
        natural_frequency=Q_(pick(m.natural_frequency), "Hz"),
        damping_ratio=Q_(pick(m.damping_ratio), "dimensionless"),
        closed_form=roll_frequency(vehicle, method="closed"),
        body=roll_frequency(vehicle, method="body"),
    )
