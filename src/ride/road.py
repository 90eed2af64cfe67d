"""Chapter 6: road roughness spectra, spatial to temporal conversion and random road profiles.

All PSDs are **one-sided**. A spatial PSD ``G(n)`` is in m^2 per (cycle/m), i.e. ``m**3``; a
temporal one in m^2 per Hz.

**Spatial frequency.** ``n`` is a wavenumber in cycles per metre. pint treats ``cycle`` as
2 pi rad and the radian as 1, so ``Q_(0.1, "cycle/m").to("1/m")`` is 0.628. The guard
:func:`cycles_per_metre` therefore reads ``1/m`` (or ``1/ft``) as cycles per unit length and,
when the unit carries radians (``cycle/m``, ``rad/m``), divides pint's value by 2 pi, exactly as
:func:`ride.units.hertz` does for frequencies. So ``"0.1 / m"``, ``"0.1 cycle/m"`` and
``"0.6283 rad/m"`` are the same wavenumber.

Reference: Wiegand, SAWE Paper 3521 (2011), ch. 6, Eqs 6.1 and 6.2; ISO 8608:2016, Table 3 / F.1.
"""

from __future__ import annotations

import math

import numpy as np
import pint

from .errors import ParameterError, ShapeError, UnitsError
from .units import Q_, _carries_radians, broadcast_shape, hertz, parse_quantity, to_si

__all__ = [
    "ISO8608_CLASSES",
    "N0",
    "acceleration_psd",
    "coherence",
    "cycles_per_metre",
    "gillespie_g0",
    "gillespie_psd",
    "iso8608_psd",
    "iso8608_roughness",
    "random_profile",
    "random_profile_pair",
    "to_temporal",
]

_TWO_PI = 2.0 * math.pi
#: Reference wavenumber of ISO 8608, 0.1 cycle/m (as a plain number in cycles per metre).
N0 = 0.1
#: ISO 8608 classes: geometric mean Gd(n0) in 1e-6 m^3 (A = 16, each class x 4).
ISO8608_CLASSES = {c: 16.0 * 4.0**k for k, c in enumerate("ABCDEFGH")}
_VALUES = ("lower", "mean", "upper")
_RADIANS: dict = {}


def cycles_per_metre(value, name: str = "n"):
    """The wavenumber guard: a spatial frequency in cycles per metre as an SI float (array).

    ``1/m`` and ``1/ft`` are cycles per unit length; ``cycle/m`` and ``rad/m`` carry radians in
    pint and are divided by 2 pi. Values must be positive (a PSD of ``n^-w`` is infinite at 0).

    >>> cycles_per_metre(Q_(0.1, "1/m")), cycles_per_metre(Q_(0.1, "cycle/m"))
    (0.1, 0.1)
    >>> round(cycles_per_metre(Q_(2 * math.pi * 0.1, "rad/m")), 12)
    0.1
    """
    return _wavenumber(value, name, "1/m >0")


def _wavenumber(value, name, spec):
    if isinstance(value, str):
        try:
            value = parse_quantity(value)  # the one grammar: nothing evaluated (units.py)
        except UnitsError as exc:
            raise UnitsError(f"argument {name!r}: {exc}") from None
    x = to_si(value, spec, name)
    if isinstance(value, pint.Quantity):
        units = value._units
        rad = _RADIANS.get(units)
        if rad is None:
            rad = _RADIANS[units] = _carries_radians(units)
        if rad:
            x = x / _TWO_PI
    return x


def _shapes(func, **arrays):
    """The broadcast shape of the named arrays, or a ShapeError naming them."""
    return broadcast_shape(func, **{k: np.shape(a) for k, a in arrays.items()})


def _finite(psd, func):
    """``psd`` (computed under ``np.errstate`` from float64 arrays) as a float or an array, or a
    ParameterError naming ``n`` when a tiny wavenumber made it overflow."""
    if not np.all(np.isfinite(psd)):
        raise ParameterError(
            f"{func}(): argument 'n': the PSD overflows (n^-w is beyond the float range); "
            "expected wavenumbers well above 0"
        )
    return float(psd) if np.ndim(psd) == 0 else psd


def _road_class(road_class, value):
    """Gd(n0) in m^3 of an ISO 8608 class letter (lower / mean / upper) or a Quantity."""
    if value not in _VALUES:
        raise ParameterError(f"argument 'value': got {value!r}; expected one of {_VALUES}")
    if isinstance(road_class, str):
        key = road_class.strip().upper()
        if key not in ISO8608_CLASSES:
            raise ParameterError(
                f"argument 'road_class': got {road_class!r}; expected an ISO 8608 class "
                "letter A-H or a Quantity Gd(n0) in m^3"
            )
        if (key, value) in (("A", "lower"), ("H", "upper")):
            raise ParameterError(
                f"argument 'value': ISO 8608 gives no {value} limit for class {key}"
            )
        factor = {"lower": 0.5, "mean": 1.0, "upper": 2.0}[value]
        return ISO8608_CLASSES[key] * factor * 1e-6
    return to_si(road_class, "m**3 >0", "road_class")


def iso8608_roughness(road_class, *, value="mean"):
    """Roughness ``Gd(n0)`` of an ISO 8608 class at ``n0 = 0.1 cycle/m``, in m^3.

    Geometric means 16, 64, 256, ..., 262144 x 1e-6 m^3 for classes A to H; the class limits
    are half and twice the mean (``value="lower"`` / ``"upper"``; none for A lower, H upper).

    >>> f"{iso8608_roughness('C').to('cm**3'):.0f~P}"
    '256 cm³'
    """
    return Q_(_road_class(road_class, value), "m**3")


def iso8608_psd(n, road_class, *, value="mean", w=2.0):
    """ISO 8608 displacement PSD ``Gd(n) = Gd(n0) (n / n0)^-w``, ``n0 = 0.1 cycle/m``.

    Parameters
    ----------
    n : Quantity [1/length]
        Wavenumber in cycles per unit length (see :func:`cycles_per_metre`).
    road_class : str or Quantity [length^3]
        Class letter ``"A"`` to ``"H"`` or ``Gd(n0)`` itself.
    value : {"lower", "mean", "upper"}
        Which value of the class (default the geometric mean).
    w : float
        Waviness, 2 for the standard's classification.

    Returns
    -------
    Quantity [m^3]: m^2 per (cycle/m), one-sided.

    >>> f"{iso8608_psd(Q_(0.1, '1/m'), 'A').to('cm**3'):.1f~P}"
    '16.0 cm³'
    >>> f"{iso8608_psd(Q_(1.0, '1/m'), 'B', value='upper').to('cm**3'):.2f~P}"
    '1.28 cm³'
    """
    g = _road_class(road_class, value)
    nn = cycles_per_metre(n)
    w = to_si(w, "1 >0", "w")
    _shapes("iso8608_psd", n=nn, road_class=g, w=w)
    with np.errstate(over="ignore", divide="ignore"):
        psd = g * (np.asarray(nn, dtype=np.float64) / N0) ** (-np.asarray(w, dtype=np.float64))
    return Q_(_finite(psd, "iso8608_psd"), "m**3")


def gillespie_psd(n, G0, n0):
    """Gillespie's road PSD, ``Gz(n) = G0 [1 + (n0 / n)^2] / (2 pi n)^2`` (Eq 6.1).

    Parameters
    ----------
    n : Quantity [1/length]
        Wavenumber in cycles per unit length (the paper's Omega, cycle/ft).
    G0 : Quantity [length]
        Roughness magnitude. In feet the paper's range is ``1.25e-6 ft`` (smooth) to
        ``1.25e-5 ft`` (rough); the printed "1.25 x 10^5 to 1.25 x 10^6" has lost the minus
        signs (ERRATA 4). At high wavenumber Eq 6.1 is the ISO 8608 ``w = 2`` PSD with
        ``Gd(n0) = G0 / (2 pi n0_iso)^2`` (see :func:`gillespie_g0`): 1.25e-5 ft is
        9.65e-6 m^3, a class A road.
    n0 : Quantity [1/length]
        Cut-off wavenumber, 0.05 cycle/ft (asphalt) or 0.02 cycle/ft (concrete).

    Returns
    -------
    Quantity [m^3]: m^2 per (cycle/m), one-sided.

    >>> g = gillespie_psd(Q_(0.1, "1/ft"), Q_(1.25e-5, "ft"), Q_(0.05, "1/ft"))
    >>> f"{g.to('ft**3').magnitude:.4g}"
    '3.958e-05'
    """
    nn = cycles_per_metre(n)
    g0 = to_si(G0, "m >0", "G0")
    cut = _wavenumber(n0, "n0", "1/m >=0")
    _shapes("gillespie_psd", n=nn, G0=g0, n0=cut)
    nn = np.asarray(nn, dtype=np.float64)
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        psd = g0 * (1.0 + (cut / nn) ** 2) / (_TWO_PI * nn) ** 2
    return Q_(_finite(psd, "gillespie_psd"), "m**3")


def gillespie_g0(road_class, *, value="mean"):
    """Gillespie's ``G0`` (Eq 6.1) of the same high-wavenumber roughness as an ISO 8608 road.

    ``G0 = (2 pi n0)^2 Gd(n0)`` with ``n0 = 0.1 cycle/m``, so that ``G0 / (2 pi n)^2`` is
    ``Gd(n0) (n / n0)^-2``.

    >>> f"{gillespie_g0('A').to('ft').magnitude:.4g}"
    '2.072e-05'
    """
    return Q_((_TWO_PI * N0) ** 2 * _road_class(road_class, value), "m")


def to_temporal(n, psd, V):
    """Spatial PSD at speed ``V`` to temporal: ``f = V n`` and ``G(f) = G(n) / V``.

    The paper multiplies the PSD by ``V`` (ch. 6, "feet/sec x in^2/cycles/ft = in^2/Hz"); the
    variance ``integral G dn = integral G df`` fixes the division (ERRATA 4).

    Parameters
    ----------
    n : Quantity [1/length], shape N
        Wavenumbers (cycles per unit length).
    psd : Quantity [length^3], shape N
        One-sided spatial PSD at ``n``.
    V : Quantity [velocity], shape S
        Speed(s). Speeds lead and wavenumbers come last: results have shape ``S + N``.

    Returns
    -------
    (f, psd_f) : Quantity [Hz], Quantity [m^2/Hz]

    >>> f, g = to_temporal(Q_(0.1, "1/m"), Q_(16e-6, "m**3"), Q_(20, "m/s"))
    >>> f"{f:.1f~P}", f"{g.to('cm**2/Hz'):.2f~P}"
    ('2.0 Hz', '0.01 cm²/Hz')
    """
    nn = cycles_per_metre(n)
    g = to_si(psd, "m**3 >=0", "psd")
    v = to_si(V, "m/s >0", "V")
    if np.shape(nn) != np.shape(g) and np.ndim(g) and np.ndim(nn):
        raise ShapeError(
            f"to_temporal(): arguments 'n' and 'psd' have different shapes "
            f"{np.shape(nn)} and {np.shape(g)}"
        )
    if np.ndim(v):
        ex = (Ellipsis,) + (None,) * max(np.ndim(nn), np.ndim(g))
        v = np.asarray(v)[ex]
    return Q_(v * nn, "Hz"), Q_(g / v, "m**2/Hz")


def acceleration_psd(f, psd_displacement):
    """Road (or any) acceleration PSD from a displacement PSD, ``G_a(f) = (2 pi f)^4 G_z(f)``.

    The PSD form of Eq 6.2 (each sine's acceleration amplitude is ``(2 pi f)^2`` times its
    displacement amplitude). ``f`` and the PSD broadcast together.

    >>> f"{acceleration_psd(Q_(1.0, 'Hz'), Q_(1e-4, 'm**2/Hz')):.4f~P}"
    '0.1559 m²/s³'
    """
    hz = hertz(f, "f")
    g = to_si(psd_displacement, "m**2/Hz >=0", "psd_displacement")
    _shapes("acceleration_psd", f=hz, psd_displacement=g)
    w2 = (_TWO_PI * np.asarray(hz)) ** 2
    return Q_(w2 * w2 * g, "m**2/s**3")


#: Most samples random_profile makes (x, z and the spectrum: about 40 bytes a sample).
MAX_PROFILE_SAMPLES = 10**7


def _generator(seed) -> np.random.Generator:
    """A ``numpy.random.Generator`` from ``seed`` (None, a non-negative int or sequence of
    them, a SeedSequence or a Generator); anything else is a ParameterError naming it."""
    if isinstance(seed, np.random.Generator):
        return seed
    if isinstance(seed, (bool, np.bool_)):  # True is 1 to numpy: a flag is not a seed
        raise ParameterError(
            f"argument 'seed': got {seed!r}; expected None, a non-negative integer (or a "
            "sequence of them) or a numpy.random.Generator"
        )
    try:
        return np.random.default_rng(seed)
    except (TypeError, ValueError) as exc:
        raise ParameterError(
            f"argument 'seed': got {seed!r}; expected None, a non-negative integer (or a "
            f"sequence of them) or a numpy.random.Generator ({exc})"
        ) from None


def random_profile(length, dx, road_class, *, seed=None, value="mean", w=2.0):
    """A random road profile with the ISO 8608 PSD of a class, by inverse FFT.

    Sum of cosines at ``n_k = k / L`` (``k = 1 .. N/2 - 1``, ``L = N dx``) with amplitudes
    ``sqrt(2 Gd(n_k) / L)`` and phases uniform on [0, 2 pi) from ``numpy.random.default_rng``
    (ISO 8608 Annex F's method), evaluated by one inverse real FFT: O(N log N). The profile is
    periodic over ``L``; its mean is zero, its variance the sum ``sum_k Gd(n_k) / L`` (the
    rectangle rule at the ``n_k``; for ``w = 2`` and a long profile that is about
    ``pi^2 / 6 = 1.64`` times the integral of the PSD from ``1/L``, because the lowest bins
    dominate), and its periodogram equals the target PSD exactly at every ``n_k``.

    Parameters
    ----------
    length : Quantity [length]
        Profile length (rounded to a whole number of steps, at least 8).
    dx : Quantity [length]
        Sample spacing.
    road_class : str or Quantity [length^3]
        ISO 8608 class letter or ``Gd(n0)``.
    seed : int, numpy.random.Generator or None
        Same seed, same profile.
    value, w : see :func:`iso8608_psd`.

    Returns
    -------
    (x, elevation) : Quantity [m], Quantity [m], each of shape (N,)

    >>> x, z = random_profile(Q_(100, "m"), Q_(0.1, "m"), "C", seed=1)
    >>> x.shape, f"{x[-1]:.1f~P}"
    ((1000,), '99.9 m')
    """
    L = to_si(length, "m >0", "length")
    h = to_si(dx, "m >0", "dx")
    if np.ndim(L) or np.ndim(h):
        raise ParameterError("arguments 'length' and 'dx': expected scalars")
    ratio = L / h
    if not ratio <= MAX_PROFILE_SAMPLES:  # also catches L / h = inf (1e300 m at 1e-10 m)
        raise ParameterError(
            f"arguments 'length' and 'dx': length / dx = {ratio:.3g} samples; at most "
            f"{MAX_PROFILE_SAMPLES:.0e} (about {MAX_PROFILE_SAMPLES * 40 / 1e9:.1f} GB of "
            "work arrays): use a larger dx or a shorter length"
        )
    count = round(ratio)
    if count < 8:
        raise ParameterError(
            f"arguments 'length' and 'dx': {count} samples; expected at least 8 (dx << length)"
        )
    g0 = _road_class(road_class, value)
    w = to_si(w, "1 >0", "w")
    if np.ndim(w) or np.ndim(g0):
        raise ParameterError("arguments 'w' and 'road_class': expected scalars")
    rng = _generator(seed)
    span = count * h
    k = np.arange(1, (count + 1) // 2)  # below Nyquist
    nk = k / span
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        amp = np.sqrt(2.0 * g0 * (nk / N0) ** (-w) / span)
    if not np.all(np.isfinite(amp)):  # the spectrum iso8608_psd refuses: NaN after the FFT
        raise ParameterError(
            f"random_profile(): arguments 'w' and 'length': the PSD overflows at the lowest "
            f"wavenumber 1/L = {nk[0]:.3g} cycle/m with w = {w:g} (n^-w beyond the float "
            "range); expected a smaller w or a shorter profile"
        )
    phase = rng.uniform(0.0, _TWO_PI, k.size)
    spec = np.zeros(count // 2 + 1, dtype=np.complex128)
    spec[1 : k.size + 1] = 0.5 * count * amp * np.exp(1j * phase)
    z = np.fft.irfft(spec, n=count)
    return Q_(np.arange(count) * h, "m"), Q_(z, "m")


# --- two tracks ----------------------------------------------------------------------------------
def coherence_si(n, d, w=2.0):
    """:func:`coherence` on SI floats: ``n`` in cycles/m, track width ``d`` in m (broadcast)."""
    from scipy.special import gamma, k1, kv  # scipy only when two tracks are asked for

    nu = 0.5 * np.asarray(w, dtype=float)
    a = _TWO_PI * np.asarray(n, dtype=float) * np.asarray(d, dtype=float)
    with np.errstate(invalid="ignore", over="ignore", under="ignore"):
        if np.ndim(nu) == 0 and nu == 1.0:  # w = 2: a K_1(a) (K_1 is ~100x faster than K_nu)
            g = a * k1(a)
        else:
            g = 2.0 * (0.5 * a) ** nu * kv(nu, a) / gamma(nu)
    # a = 0: the limit 1 (kv is inf there); a large: kv underflows to 0 (the limit)
    return np.where(a > 0.0, np.nan_to_num(g, nan=0.0, posinf=0.0), 1.0)


def coherence(n, track_width, *, w=2.0):
    """Coherence of the left and right wheel tracks of an isotropic road (Dodds & Robson 1973).

    The isotropic surface model: the road is a homogeneous, isotropic two-dimensional random
    field whose profile along any line has the ISO 8608 PSD ``Gd(n) ~ n^-w`` (Dodds, C. J. and
    Robson, J. D., "The description of road surface roughness", J. Sound Vib. 31(2), 1973,
    175-183). Its two-dimensional spectrum is then ``S(kappa) ~ kappa^-(w+1)``, and the
    cross-spectral density of two parallel tracks ``d`` apart divided by the PSD of one is

    ``gamma(n) = 2 (a / 2)^nu K_nu(a) / Gamma(nu)``,  ``a = 2 pi n d``,  ``nu = w / 2``

    (the ratio of ``int S(sqrt(n^2 + m^2)) cos(2 pi m d) dm`` to the same integral without the
    cosine, by DLMF 10.32.11); for ``w = 2``, ``gamma = a K_1(a)``. It is real (the surface is
    isotropic, so the tracks are in phase on average), 1 at long waves and falls to 0.5 at
    ``a = 1.257``, i.e. at a wavelength of five track widths. This is the *coherence function* of
    Dodds & Robson (the cross spectrum over the PSD); the magnitude-squared coherence that
    ``scipy.signal.coherence`` estimates is its square. Why this model: it is the classic, it
    follows from the one assumption of isotropy and the class PSD with no fitted constants, and
    it holds for any ``w``. Fits to measurements do better on real roads: Kropac and Mucka
    ("Model of coherence function of road unevenness in parallel tracks for vehicle
    simulation") fitted 11 models to 3492 records and found the Ammon-Bormann model and a
    rational function better than the isotropic one; Bogsjo (2007) fitted another. Those need
    their constants per road type, so they are not the default here.

    Parameters
    ----------
    n : Quantity [1/length]
        Wavenumber, cycles per unit length (:func:`cycles_per_metre`).
    track_width : Quantity [length]
        Lateral distance between the two wheel tracks, ``> 0``.
    w : float
        Waviness of the road PSD (2 for ISO 8608's classes), ``> 0``.

    Returns
    -------
    float or array (dimensionless), in [0, 1], broadcast shape of ``n`` and ``track_width``.

    >>> round(coherence(Q_(0.1, "1/m"), Q_(1.5, "m")), 4)
    0.6264
    >>> round(coherence(Q_(1.0, "1/m"), Q_(1.5, "m")), 6)
    0.000322
    """
    nn = cycles_per_metre(n)
    d = to_si(track_width, "m >0", "track_width")
    w = to_si(w, "1 >0", "w")
    _shapes("coherence", n=nn, track_width=d, w=w)
    g = coherence_si(nn, d, w)
    return float(g) if np.ndim(g) == 0 else g


def random_profile_pair(length, dx, road_class, track_width, *, seed=None, value="mean", w=2.0):
    """Left and right wheel tracks of a random ISO 8608 road with the isotropic coherence.

    The left track is :func:`random_profile`'s (the same seed gives the same left track); the
    right one mixes the left spectrum ``A_k`` with an independent one ``B_k`` of the same
    amplitudes, per wavenumber: ``R_k = gamma_k A_k + sqrt(1 - gamma_k^2) B_k`` with
    ``gamma_k`` = :func:`coherence` at ``n_k``. So both tracks have the class PSD in
    expectation (the left one exactly at every ``n_k``), their cross-spectrum is
    ``gamma Gd`` and their magnitude-squared coherence ``gamma^2``. Two inverse real FFTs:
    O(N log N).

    Parameters
    ----------
    length, dx, road_class, seed, value, w : see :func:`random_profile`
    track_width : Quantity [length]
        Distance between the two wheel tracks, ``> 0`` (a vehicle's mean track).

    Returns
    -------
    (x, left, right) : Quantity [m], each of shape (N,)

    >>> x, left, right = random_profile_pair(Q_(200, "m"), Q_(0.05, "m"), "C", Q_(1.5, "m"),
    ...                                      seed=3)
    >>> left.shape == right.shape == (4000,)
    True
    >>> bool(np.allclose(left.magnitude, random_profile(Q_(200, "m"), Q_(0.05, "m"), "C",
    ...                                                  seed=3)[1].magnitude))
    True
    """
    values = {
        "length": to_si(length, "m >0", "length"),
        "dx": to_si(dx, "m >0", "dx"),
        "track_width": to_si(track_width, "m >0", "track_width"),
    }
    d = values["track_width"]
    arrays = [k for k, v in values.items() if np.ndim(v)]
    if arrays:
        raise ParameterError(f"argument(s) {', '.join(map(repr, arrays))}: expected scalars")
    rng = _generator(seed)
    x, left = random_profile(length, dx, road_class, seed=rng, value=value, w=w)
    count = x.magnitude.size
    span = count * (x.magnitude[1] - x.magnitude[0])
    # the left spectrum back from its samples (exact: irfft/rfft are inverse on these bins)
    A = np.fft.rfft(left.magnitude)
    _, other = random_profile(length, dx, road_class, seed=rng, value=value, w=w)
    B = np.fft.rfft(other.magnitude)
    nk = np.arange(A.size) / span
    g = coherence_si(nk, d, to_si(w, "1 >0", "w"))
    right = np.fft.irfft(g * A + np.sqrt(np.maximum(1.0 - g * g, 0.0)) * B, n=count)
    return x, left, Q_(right, "m")
