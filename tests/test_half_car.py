"""ride.half_car against independent methods: per-frequency complex solves of the 4-DOF
equations written out here, scipy.integrate.quad, scipy.signal.lsim on a generated road,
scipy.linalg.eig, the ISO 2631-1 transfer functions, and the quarter-car limits."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import scipy.linalg as sla
from scipy import signal
from scipy.integrate import quad

import ride
from ride import Q_, _lti, bounce_pitch, comfort, models, response
from ride import half_car as hc
from ride import transmissibility as tr
from ride.errors import ParameterError
from strategies import random_quarter_cars, random_vehicles

N_RANDOM = 1000
JAG = ride.examples.load("jaguar-xk150s")
GD_C = 256e-6  # ISO 8608 class C, Gd(n0) in m^3
N0 = 0.1


def params(v, k=None):
    """Per-axle SI parameters of vehicle v (element k of an array-valued one)."""
    pick = (
        (lambda q: float(np.asarray(q.magnitude)[k]))
        if k is not None
        else (lambda q: float(q.magnitude))
    )
    f, r = v.front, v.rear
    return dict(
        Ms=pick(v.sprung_mass),
        J=pick(v.J.to("kg*m**2")),
        lf=pick(v.lf),
        lr=pick(v.lr),
        kf=2 * pick(f.wheel_rate),
        kr=2 * pick(r.wheel_rate),
        cf=2 * pick(f.damping),
        cr=2 * pick(r.damping),
        mf=2 * pick(f.unsprung_mass),
        mr=2 * pick(r.unsprung_mass),
        ktf=2 * pick(f.tire_rate),
        ktr=2 * pick(r.tire_rate),
        ctf=2 * pick(f.tire_damping),
        ctr=2 * pick(r.tire_damping),
    )


def direct(p, f, V):
    """(z, theta, zuf, zur) per unit front road input by one complex solve of the equations of
    motion written out by hand (z up, theta nose up); the rear road input is e^{-s l/V}."""
    s = 2j * np.pi * f
    rear = np.exp(-s * (p["lf"] + p["lr"]) / V)
    kf, kr = p["kf"] + s * p["cf"], p["kr"] + s * p["cr"]
    tf, tr_ = p["ktf"] + s * p["ctf"], p["ktr"] + s * p["ctr"]
    lf, lr = p["lf"], p["lr"]
    Z = np.array(
        [
            [p["Ms"] * s**2 + kf + kr, kf * lf - kr * lr, -kf, -kr],
            [kf * lf - kr * lr, p["J"] * s**2 + kf * lf**2 + kr * lr**2, -kf * lf, kr * lr],
            [-kf, -kf * lf, p["mf"] * s**2 + kf + tf, 0],
            [-kr, kr * lr, 0, p["mr"] * s**2 + kr + tr_],
        ]
    )
    q = np.linalg.solve(Z, np.array([0, 0, tf, tr_ * rear]))
    return q, s, rear


def want_outputs(p, f, V, x):
    (z, th, zuf, zur), s, rear = direct(p, f, V)
    return {
        "heave": z,
        "pitch": th,
        "acceleration": s**2 * (z + x * th),
        "pitch_acceleration": s**2 * th,
        "travel_front": z + p["lf"] * th - zuf,
        "travel_rear": z - p["lr"] * th - zur,
        "tire_load_front": p["ktf"] / 2 * (1 - zuf),
        "tire_load_rear": p["ktr"] / 2 * (rear - zur),
    }


UNITS = {
    "heave": "dimensionless",
    "pitch": "rad/m",
    "acceleration": "1/s**2",
    "pitch_acceleration": "rad/s**2/m",
    "travel_front": "dimensionless",
    "travel_rear": "dimensionless",
    "tire_load_front": "N/m",
    "tire_load_rear": "N/m",
}


# --- gains ---------------------------------------------------------------------------------------
def test_gain_quantities_match_the_direct_complex_solve():
    v = random_vehicles(40, seed=11)
    f_cpm = np.array([18.0, 66.0, 240.0, 660.0, 1500.0])  # 0.3 .. 25 Hz, given in cpm
    V = Q_([30.0, 100.0], "km/h")
    x = 0.35
    got = {name: hc.gain(Q_(f_cpm, "cpm"), v, V, name, x=Q_(x * 100, "cm")) for name in hc.OUTPUTS}
    worst = 0.0
    for k in range(40):  # the reference: one hand-written solve per vehicle, speed, frequency
        p = params(v, k)
        for iv, speed in enumerate(V.to("m/s").magnitude):
            for jf, freq in enumerate(f_cpm / 60.0):
                for name, w in want_outputs(p, freq, speed, x).items():
                    g = got[name][k, iv, jf].to(UNITS[name]).magnitude
                    worst = max(worst, abs(g - w) / abs(w))
    assert worst < 1e-9  # two exact solves of the same linear system: rounding only
    assert got["heave"].shape == (40, 2, 5)


# --- RMS against quadrature ----------------------------------------------------------------------
def _quad_variance(p, V, output, x=0.0, weighting=None):
    """int |W H|^2 Gd(f/V)/V df by quad over log-spaced pieces, H from the direct solve."""

    def integrand(freq):
        h = want_outputs(p, freq, V, x)[output]
        w2 = (
            1.0
            if weighting is None
            else abs(complex(comfort.iso2631_transfer(Q_(freq, "Hz"), weighting))) ** 2
        )
        return w2 * abs(h) ** 2 * GD_C * N0**2 * V / freq**2  # w = 2: Gd(n0) (n0/n)^2 / V

    edges = np.concatenate([[1e-7], np.geomspace(0.05, 1e4, 70)])
    total = sum(quad(integrand, a, b, limit=400)[0] for a, b in itertools.pairwise(edges))
    if output.startswith("tire_load") and weighting is None:
        # above 1e4 Hz the unsprung mass stands still and the tire load is kt/2 times the road:
        # |H|^2 -> (kt/2)^2, tail int_F^inf (kt/2)^2 Gd n0^2 V / f^2 df in closed form
        kt = p["ktf"] if output.endswith("front") else p["ktr"]
        total += (kt / 2) ** 2 * GD_C * N0**2 * V / edges[-1]
    return total


@pytest.mark.parametrize(
    ("output", "x", "weighting"),
    [
        ("acceleration", 0.3, None),
        ("acceleration", -0.8, "Wk"),
        ("pitch_acceleration", 0.0, None),
        ("pitch_acceleration", 0.0, "We"),
        ("pitch", 0.0, None),
        ("travel_front", 0.0, None),
        ("tire_load_rear", 0.0, None),
    ],
)
def test_rms_matches_quadrature(output, x, weighting):
    p = params(JAG)
    for V in (12.0, 31.0):
        ref = math.sqrt(_quad_variance(p, V, output, x, weighting))
        got = hc.rms(JAG, "C", Q_(V, "m/s"), output, x=Q_(x, "m"), weighting=weighting)
        # exact (Gramians) against adaptive quadrature of the directly solved gain
        assert got.magnitude == pytest.approx(ref, rel=1e-6)


def test_weighted_rms_matches_integration_with_the_iso_weighting():
    """The Wk state-space cascade against the trapezoidal route of comfort.weighted_rms with
    the ISO 2631-1 Table A.1 weighting, on the half car's acceleration PSD."""
    f = Q_(np.geomspace(0.01, 2000.0, 200_001), "Hz")
    psd = hc.response_psd(f, JAG, "C", Q_(80, "km/h"), "acceleration", x=Q_(0.5, "m"))
    ref = comfort.weighted_rms(f, psd, "Wk").magnitude
    got = hc.rms(JAG, "C", Q_(80, "km/h"), "acceleration", x=Q_(0.5, "m"), weighting="Wk")
    # 200k log-spaced trapezoids (step 6e-5 in ln f): error ~1e-8 of the integral; the
    # band edges (0.01, 2000 Hz) leave out < 1e-8 of a Wk-weighted acceleration
    assert got.magnitude == pytest.approx(ref, rel=1e-7)


def test_grid_route_for_other_waviness_matches_quadrature_and_the_exact_w2():
    p = params(JAG)
    V = 25.0
    w = 2.5

    def integrand(freq):
        h = want_outputs(p, freq, V, 0.0)["acceleration"]
        n = freq / V
        return abs(h) ** 2 * GD_C * (n / N0) ** (-w) / V

    edges = np.concatenate([[1e-7], np.geomspace(0.05, 1e4, 70)])
    ref = math.sqrt(sum(quad(integrand, a, b, limit=400)[0] for a, b in itertools.pairwise(edges)))
    got = hc.rms(JAG, "C", Q_(V, "m/s"), "acceleration", w=w).magnitude
    # Simpson on 400 points a decade; the wheelbase term cos(2 pi f l / V) is under-resolved
    # above ~200 Hz where the acceleration PSD is 1e-6 of its peak: 1e-5 covers it
    assert got == pytest.approx(ref, rel=1e-5)
    # the same grid at w = 2 against the exact route
    near = hc.rms(JAG, "C", Q_(V, "m/s"), "tire_load_front", w=2.0 + 1e-12).magnitude
    exact = hc.rms(JAG, "C", Q_(V, "m/s"), "tire_load_front").magnitude
    assert near == pytest.approx(exact, rel=1e-5)
    # heave follows the road: infinite for w >= 1, finite below
    assert np.isinf(hc.rms(JAG, "C", Q_(V, "m/s"), "heave", w=1.5).magnitude)
    assert np.isfinite(hc.rms(JAG, "C", Q_(V, "m/s"), "heave", w=0.8).magnitude)


# --- RMS against a time-domain simulation --------------------------------------------------------
def test_rms_matches_lsim_on_a_generated_road_with_the_delayed_rear_input():
    car = JAG
    V = 20.0
    l = car.wheelbase.to("m").magnitude
    k = round(l / 0.04)
    dx = l / k  # the rear input is the front one exactly k samples later
    _, z = ride.road.random_profile(Q_(4000.0, "m"), Q_(dx, "m"), "C", seed=7)
    z = z.to("m").magnitude
    model = models.half_car(car)
    out = model.output("acceleration", x=0.0)
    A, B, c, d, e = model.realise(out)
    assert not np.any(e)
    front = np.concatenate([z, z])  # two periods of the periodic profile: the second is steady
    rear = np.roll(front, k)
    t = np.arange(front.size) * dx / V
    sys = signal.StateSpace(A, B, c[None, :], d[None, :])
    _, y, _ = signal.lsim(sys, np.stack([front, rear], axis=-1), t, interp=True)
    sim = np.sqrt(np.mean(y[z.size :] ** 2))
    exact = hc.rms(car, "C", Q_(V, "m/s"), "acceleration").magnitude
    # The profile's periodogram is the ISO PSD exactly at n_k = k/L (random phases only), so
    # the steady periodic response has the variance sum_k |H(f_k)|^2 Gd(n_k)/L: a Riemann sum
    # of the exact integral with df = V/L = 5 mHz (the body resonance is ~0.5 Hz wide: < 0.5 %)
    # cut at the profile's Nyquist f = V/(2 dx) = 250 Hz, plus lsim's linear interpolation
    # error: 3 % covers these, while a wrong delay or sign of the rear input changes the RMS by
    # 10-30 % at this speed
    assert sim == pytest.approx(exact, rel=0.03)
    swapped = signal.lsim(sys, np.stack([rear, front], axis=-1), t, interp=True)[1]
    assert abs(np.sqrt(np.mean(swapped[z.size :] ** 2)) / exact - 1) > 0.05


# --- modes ---------------------------------------------------------------------------------------
def test_modes_match_scipy_eig_over_random_vehicles():
    v = random_vehicles(N_RANDOM, seed=12)
    m = hc.modes(v)
    assert m.natural_frequency.shape == (N_RANDOM, 4)
    A, _ = models.half_car(v).state_space()
    checked = 0
    for k in range(N_RANDOM):
        lam, vec = sla.eig(A[k])
        up = lam.imag > 0
        if up.sum() != 4:  # every mode oscillatory (the rule for these ranges)
            continue
        checked += 1
        lam, vec = lam[up], vec[:, up]
        order = np.argsort(np.abs(lam))
        lam, vec = lam[order], vec[:, order]
        np.testing.assert_allclose(
            m.natural_frequency[k].to("Hz").magnitude, np.abs(lam) / (2 * np.pi), rtol=1e-8
        )
        np.testing.assert_allclose(
            m.damped_frequency[k].to("Hz").magnitude, lam.imag / (2 * np.pi), rtol=1e-8
        )
        np.testing.assert_allclose(
            m.damping_ratio[k].magnitude, -lam.real / np.abs(lam), rtol=1e-7, atol=1e-10
        )
        z, th = vec[0], vec[1]
        node = -(z * np.conj(th)).real / np.abs(th) ** 2
        np.testing.assert_allclose(m.node[k].to("m").magnitude, node, rtol=1e-6, atol=1e-9)
    assert checked > 0.9 * N_RANDOM


def test_undamped_rigid_tire_body_modes_are_the_closed_form_bounce_pitch():
    """bounce_pitch's closed form (the paper's springs-only 2x2) against the body model."""
    for name in ("jaguar-xk150s", "fiesta-s"):
        v = ride.examples.load(name)
        undamped = v.replace(
            front=v.front.replace(damping=Q_(0.0, "N*s/m")),
            rear=v.rear.replace(damping=Q_(0.0, "N*s/m")),
        )
        m = models.modes(models.half_car_body(undamped))
        closed = bounce_pitch.principal_modes(v)
        np.testing.assert_allclose(
            m.natural_frequency, closed.frequencies.to("Hz").magnitude, rtol=1e-10
        )
        z, th = m.shape[0], m.shape[1]
        np.testing.assert_allclose(
            -(z / th).real, closed.nodes.to("m").magnitude, rtol=1e-9, atol=1e-12
        )


def test_dynamic_index_one_gives_the_quarter_car_comfort_at_the_axles():
    v = ride.examples.load("fiesta-s")
    v1 = v.replace(pitch_inertia=None, pitch_radius_of_gyration=np.sqrt(v.lf * v.lr))
    V = Q_([40.0, 120.0], "km/h")
    for x, quarter in ((v1.lf, v1.front_quarter()), (-v1.lr, v1.rear_quarter())):
        half = hc.rms(v1, "C", V, "acceleration", x=x, weighting="Wk")
        alone = comfort.weighted_sprung_acceleration(quarter, "C", V)
        np.testing.assert_allclose(half.magnitude, alone.magnitude, rtol=1e-8)
        plain = hc.rms(v1, "C", V, "acceleration", x=x)
        np.testing.assert_allclose(
            plain.magnitude, response.sprung_acceleration_rms(quarter, "C", V).magnitude, rtol=1e-8
        )
    lift = hc.wheel_lift_probability(v1, "E", V)
    for p, quarter in ((lift.front, v1.front_quarter()), (lift.rear, v1.rear_quarter())):
        q0 = quarter.replace(ct=Q_(0.0, "N*s/m"))  # the quarter-car closed form needs ct = 0
        # the tire *spring* load is the same with or without ct only in the model; compare the
        # half car with ct = 0 too
        v0 = v1.replace(
            front=v1.front.replace(tire_damping=Q_(0.0, "N*s/m")),
            rear=v1.rear.replace(tire_damping=Q_(0.0, "N*s/m")),
        )
        p0 = getattr(hc.wheel_lift_probability(v0, "E", V), "front" if p is lift.front else "rear")
        np.testing.assert_allclose(
            p0.magnitude, response.wheel_lift_probability(q0, "E", V).magnitude, rtol=1e-8
        )


def test_symmetric_car_at_very_high_speed_does_not_pitch():
    # without tire damping: with it the body acceleration tends to a constant at high
    # frequency (road velocity -> ct -> unsprung -> cs -> body), and on the ideal w = 2 road,
    # rough at every wavelength, the waves shorter than the wheelbase keep pitching the car
    # however fast it goes (the pitch variance tends to a constant, not to 0)
    v = ride.examples.load("fiesta-s")
    rigid = v.front.replace(tire_damping=Q_(0.0, "N*s/m"))
    sym = v.replace(lf=v.wheelbase / 2, front=rigid, rear=rigid, loading=())
    fast = Q_(1e9, "m/s")
    pitch = hc.rms(sym, "C", fast, "pitch_acceleration").magnitude
    heave = hc.rms(sym, "C", fast, "acceleration").magnitude
    assert pitch < 1e-6 * heave
    slow = Q_(20.0, "m/s")
    assert (
        hc.rms(sym, "C", slow, "pitch_acceleration").magnitude
        > 0.1 * hc.rms(sym, "C", slow, "acceleration").magnitude
    )


def test_wheelbase_filter_notches_the_heave_of_a_symmetric_car():
    """A symmetric car's pitch gain vanishes where the wheelbase holds whole road waves, its
    heave where it holds an odd number of half waves (f = (2k+1) V / (2 l))."""
    v = ride.examples.load("fiesta-s")
    sym = v.replace(lf=v.wheelbase / 2, rear=v.front, loading=())
    V = 25.0
    l = sym.wheelbase.to("m").magnitude
    f = Q_(np.array([V / (2 * l), V / l]), "Hz")
    heave = hc.gain(f, sym, Q_(V, "m/s"), "heave").magnitude
    pitch = hc.gain(f, sym, Q_(V, "m/s"), "pitch").magnitude
    assert abs(heave[0]) < 1e-12 and abs(pitch[1]) < 1e-12
    assert abs(heave[1]) > 0.1 and abs(pitch[0]) > 0.01


# --- comfort -------------------------------------------------------------------------------------
def test_weighted_sprung_acceleration_of_a_vehicle_is_the_half_car():
    V = Q_([50.0, 100.0], "km/h")
    a = comfort.weighted_sprung_acceleration(JAG, "C", V)
    b = hc.rms(JAG, "C", V, "acceleration", weighting="Wk")
    np.testing.assert_allclose(a.magnitude, b.magnitude, rtol=1e-14)
    avg = comfort.weighted_sprung_acceleration(JAG.average_quarter(), "C", V)
    assert not np.allclose(a.magnitude, avg.magnitude, rtol=1e-3)  # no silent averaging


def test_quarter_car_exact_weighted_rms_matches_the_grid_chain():
    rng = np.random.default_rng(5)
    n = 50
    car = ride.QuarterCar(
        ms=Q_(rng.uniform(150, 700, n), "kg"),
        mus=Q_(rng.uniform(20, 80, n), "kg"),
        ks=Q_(rng.uniform(1e4, 6e4, n), "N/m"),
        kt=Q_(rng.uniform(1.5e5, 4e5, n), "N/m"),
        cs=Q_(rng.uniform(500, 3000, n), "N*s/m"),
        ct=Q_(rng.uniform(0, 200, n), "N*s/m"),
    )
    V = Q_([40.0, 100.0], "km/h")
    exact = comfort.weighted_sprung_acceleration(car, "C", V).magnitude
    grid = comfort.weighted_sprung_acceleration(car, "C", V, method="grid").magnitude
    # the grid chain: trapezoids on 400 points a decade over 0.05-400 Hz (error ~1e-5)
    np.testing.assert_allclose(grid, exact, rtol=1e-4)


def test_seat_comfort_is_the_iso_total_value_of_the_half_car():
    V = Q_([60.0, 110.0], "km/h")
    x = Q_(0.25, "m")
    s = comfort.seat_comfort(JAG, "C", V, x=x)
    vert = hc.rms(JAG, "C", V, "acceleration", x=x, weighting="Wk")
    pitch = hc.rms(JAG, "C", V, "pitch_acceleration", weighting="We")
    np.testing.assert_allclose(s.vertical.magnitude, vert.magnitude, rtol=1e-14)
    np.testing.assert_allclose(s.pitch.to("rad/s**2").magnitude, pitch.magnitude, rtol=1e-14)
    # ISO 2631-1 clause 8.2: k = 1.0 vertical, 0.40 m/rad about the lateral axis, 0.63 m/rad
    # about the longitudinal one: the roll term from the full car (the Jaguar has roll data)
    roll = ride.full_car.rms(JAG, "C", V, "roll_acceleration", weighting="We")
    np.testing.assert_allclose(s.roll.to("rad/s**2").magnitude, roll.magnitude, rtol=1e-14)
    # the terms come from two road models, and the result says so
    assert "both tracks alike" in s.note and "isotropic two-track road" in s.note
    want = np.sqrt(vert.magnitude**2 + (0.40 * pitch.magnitude) ** 2 + (0.63 * roll.magnitude) ** 2)
    np.testing.assert_allclose(s.total.to("m/s**2").magnitude, want, rtol=1e-14)
    assert [str(r) for r in s.reaction] == [
        str(comfort.comfort_reaction(Q_(a, "m/s**2"))) for a in want
    ]
    no_roll = comfort.seat_comfort(
        JAG.replace(roll_inertia=None, roll_radius_of_gyration=None), "C", V, x=x
    )
    assert no_roll.roll is None and "roll" in no_roll.note
    want = np.sqrt(vert.magnitude**2 + (0.40 * pitch.magnitude) ** 2)
    np.testing.assert_allclose(no_roll.total.to("m/s**2").magnitude, want, rtol=1e-14)


def test_hatchback_of_the_issue_body_data():
    """Issue 16's hatchback gives only its body (1230 kg sprung of 1400 kg, l = 2.64 m,
    lf = 1.03 m, K = 1.20 m, DI 0.87): its axle data (rates, dampers, unsprung masses, tires)
    are not in the issue, so its RMS values (1.492 / 2.063 / 1.197 m/s^2) cannot be checked
    without inventing them; the dynamic index it quotes can."""
    K, lf, l = 1.20, 1.03, 2.64
    assert K**2 / (lf * (l - lf)) == pytest.approx(0.87, abs=0.005)
    assert (1400 - 1230) / 4 == pytest.approx(42.5)  # unsprung mass per wheel if all equal


# --- bad input -----------------------------------------------------------------------------------
def test_seat_off_the_body_is_a_parameter_error_naming_x():
    with pytest.raises(ParameterError, match=r"\bx\b"):
        hc.rms(JAG, "C", Q_(20, "m/s"), "acceleration", x=Q_(20, "m"))
    with pytest.raises(ParameterError, match=r"\bx\b"):
        comfort.seat_comfort(JAG, "C", Q_(20, "m/s"), x=Q_(-1.6, "m") * 4)
    with pytest.raises(ParameterError, match=r"\bx\b"):
        hc.gain(Q_(1.0, "Hz"), JAG, Q_(20, "m/s"), "acceleration", x=Q_(np.nan, "m"))


def test_undamped_vehicle_is_not_evaluated_and_says_why():
    zero = Q_(0.0, "N*s/m")
    bare = JAG.replace(
        front=JAG.front.replace(damping=zero, tire_damping=zero),
        rear=JAG.rear.replace(damping=zero, tire_damping=zero),
    )
    for call in (
        lambda: hc.rms(bare, "C", Q_(20, "m/s"), "acceleration"),
        lambda: hc.rms(bare, "C", Q_(20, "m/s"), "acceleration", w=2.5),
        lambda: comfort.seat_comfort(bare, "C", Q_(20, "m/s")),
        lambda: comfort.weighted_sprung_acceleration(bare, "C", Q_(20, "m/s")),
    ):
        with pytest.raises(ParameterError, match=r"undamped.*not evaluated"):
            call()


def test_other_bad_input():
    with pytest.raises(ParameterError, match="output"):
        hc.rms(JAG, "C", Q_(20, "m/s"), "roll")
    with pytest.raises(ParameterError, match="vehicle"):
        hc.modes(JAG.front_quarter())
    with pytest.raises(ParameterError, match="road_class"):
        hc.rms(JAG, "Z", Q_(20, "m/s"), "pitch")
    with pytest.raises(ParameterError, match="weighting"):
        hc.rms(JAG, "C", Q_(20, "m/s"), "pitch", weighting="Wq")
    with pytest.raises(ride.UnitsError):
        hc.rms(JAG, "C", 20.0, "pitch")
    with pytest.raises(ParameterError, match="method"):
        comfort.weighted_sprung_acceleration(JAG, "C", Q_(20, "m/s"), method="grid")


def test_shapes_broadcast_over_vehicles_and_speeds():
    v = JAG.replace(sprung_mass=JAG.sprung_mass * np.array([0.9, 1.0, 1.1]))
    V = Q_(np.array([[30.0], [60.0]]) * np.ones((1, 4)), "km/h")
    a = hc.rms(v, "C", V, "acceleration", weighting="Wk")
    assert a.shape == (3, 2, 4)
    one = hc.rms(
        v.replace(sprung_mass=JAG.sprung_mass * 1.1),
        "C",
        Q_(60.0, "km/h"),
        "acceleration",
        weighting="Wk",
    )
    assert a[2, 1, 3].magnitude == pytest.approx(one.magnitude, rel=1e-12)
    assert hc.response_psd(Q_([1.0, 2.0, 3.0], "Hz"), v, "C", V, "pitch").shape == (3, 2, 4, 3)


def test_quarter_car_closed_forms_match_the_general_model():
    """response.py's closed-form RMS values (table integral I4) against models + _lti."""
    rng = np.random.default_rng(9)
    n = 300
    car = ride.QuarterCar(
        ms=Q_(rng.uniform(100, 1000, n), "kg"),
        mus=Q_(rng.uniform(10, 150, n), "kg"),
        ks=Q_(rng.uniform(5e3, 1.5e5, n), "N/m"),
        kt=Q_(rng.uniform(5e4, 1e6, n), "N/m"),
        cs=Q_(rng.uniform(100, 1e4, n), "N*s/m"),
        ct=Q_(np.zeros(n), "N*s/m"),
    )
    model = models.quarter_car_of(car)
    V = np.array([5.0, 20.0, 45.0])
    level = response.road_velocity_level("D", Q_(V, "m/s")).magnitude
    for name, fn in (
        ("sprung_acceleration", response.sprung_acceleration_rms),
        ("travel", response.suspension_travel_rms),
        ("tire_load", response.dynamic_tire_load_rms),
    ):
        got = np.sqrt(models.white_road_variance(model, name, V, level))
        np.testing.assert_allclose(got, fn(car, "D", Q_(V, "m/s")).magnitude, rtol=1e-9)
    H = tr.road_to_sprung(Q_([1.0], "Hz"), car).magnitude[..., 0]
    G = models.gain(model, "sprung", np.array([1.0]), np.array([10.0]))[..., 0, 0]
    np.testing.assert_allclose(G, H, rtol=1e-10)


# --- summary, report and figures -----------------------------------------------------------------
def test_summary_is_built_from_the_analysis_functions_and_names_the_seats():
    fiesta = ride.examples.load("fiesta-s")
    V = Q_([60.0, 120.0], "km/h")
    s = hc.half_car_summary(fiesta, "D", V)
    ax = lambda x: hc.rms(fiesta, "D", V, "acceleration", x=x, weighting="Wk").magnitude  # noqa: E731
    np.testing.assert_allclose(s.front_axle.magnitude, ax(fiesta.lf), rtol=1e-14)
    np.testing.assert_allclose(s.rear_axle.magnitude, ax(-fiesta.lr), rtol=1e-14)
    np.testing.assert_allclose(s.cg.magnitude, ax(Q_(0.0, "m")), rtol=1e-14)
    q = comfort.weighted_sprung_acceleration(fiesta.rear_quarter(), "D", V).magnitude
    np.testing.assert_allclose(s.quarter_rear.magnitude, q, rtol=1e-14)
    assert s.seat_names == tuple(seat.name for seat in fiesta.seats)
    np.testing.assert_allclose(s.seats[0].magnitude, ax(fiesta.seat_x("driver")), rtol=1e-14)
    assert s.comfort_at == "the driver seat" and s.comfort.seat == "driver"
    assert "dynamic index" in s.note
    keys = [r.key for r in s.rows()]
    assert "front_axle" in keys and "seat.driver" in keys
    seatless = JAG.replace(seats=())  # no named seats: comfort at the c.g., said so
    jag = hc.half_car_summary(seatless, "C", V)
    assert jag.comfort_at == "the c.g." and "no seats" in jag.note


def test_summary_of_a_car_without_dampers_is_not_evaluated():
    zero = Q_(0.0, "N*s/m")
    bare = JAG.replace(front=JAG.front.replace(damping=zero), rear=JAG.rear.replace(damping=zero))
    s = hc.half_car_summary(bare)
    assert np.all(np.isinf(s.cg.magnitude)) and "Not evaluated" in s.note
    assert s.comfort is None


def test_report_has_the_half_car_section_after_chapter_6():
    r = ride.report(ride.examples.load("fiesta-s"))
    keys = [sec.key for sec in r.sections] if hasattr(r.sections[0], "key") else None
    text = r.to_text()
    assert "The half car on a road" in text
    assert text.index("The half car on a road") > text.index("Road vibration")
    assert "Wk a_w over the front axle" in text and "driver seat" in text
    assert keys is None or keys.index("half_car") == keys.index("ch6") + 1


def test_figure_data_show_the_wheelbase_notches_and_comfort_rising_with_roughness():
    v = ride.examples.load("fiesta-s")
    sym = v.replace(lf=v.wheelbase / 2, rear=v.front, loading=(), seats=())
    V = Q_(25.0, "m/s")
    l = sym.wheelbase.to("m").magnitude
    notch = Q_([25.0 / (2 * l) * k for k in (0.9, 1.0, 1.1)], "Hz")
    d = hc.figure_gains(sym, V, f=notch)
    assert d.labels[0] == "heave" and d.y.shape == (3, 3)
    assert d.y.magnitude[0, 1] < 1e-9 < d.y.magnitude[0, 0]  # heave notch at V / (2 l)
    c = hc.figure_seat_comfort(v, "BCD", Q_([40.0, 80.0], "km/h"))
    np.testing.assert_allclose(c.y.magnitude[1] / c.y.magnitude[0], 2.0, rtol=1e-12)  # sqrt(4)
    assert "driver" in c.title


def test_quarter_car_weighted_polynomial_route_matches_the_state_space_cascade():
    car = random_quarter_cars(400, seed=8)
    V = Q_([8.0, 30.0], "m/s")
    model = models.quarter_car_of(car)
    level = response.road_velocity_level("C", V).magnitude
    for weighting in ("Wk", "We", None):
        poly = comfort.weighted_sprung_acceleration(car, "C", V, weighting).magnitude
        A, B, c, d, e = model.realise(model.output("sprung_acceleration"))
        if weighting is not None:
            A, B, c, d, e = _lti.cascade(A, B, c, d, *comfort.weighting_state_space(weighting), e)
        energy = _lti.white_velocity_variance(A, B, c, d, model.delays(V.magnitude), e)
        # Routh-table H2 norm of the rational function against modal cross-Gramians
        np.testing.assert_allclose(poly, np.sqrt(0.5 * level * energy), rtol=1e-8)


def test_blocked_gramian_variance_equals_the_single_block(monkeypatch):
    v = random_vehicles(2100, seed=13)  # more than one block of _lti._BLOCK systems
    V = Q_(np.array([[10.0], [30.0]]), "m/s")
    blocked = hc.rms(v, "C", V, "pitch_acceleration", weighting="We").magnitude
    monkeypatch.setattr(_lti, "_BLOCK", 10**9)
    whole = hc.rms(v, "C", V, "pitch_acceleration", weighting="We").magnitude
    assert blocked.shape == (2100, 2, 1)
    np.testing.assert_allclose(blocked, whole, rtol=1e-13)  # the same arithmetic per system


@pytest.mark.parametrize(
    ("output", "weighting"), [("pitch_acceleration", "We"), ("acceleration", "Wk")]
)
def test_weighted_rms_off_w2_is_finite_and_continuous_at_w2(output, weighting):
    """The grid path (w != 2) of a weighted output: finite for every vehicle, and at
    w = 2 + 1e-7 equal to the exact w = 2 value over 40 random vehicles, to 1e-5: the grid's
    own error (Simpson on 400 points a decade; 3e-6 on the lightest-damped of these vehicles,
    the change of w moves the RMS by ~1e-7). The cascaded-state grid gave inf for We pitch on
    every w != 2 road."""
    v = random_vehicles(40, seed=9)
    V = Q_(25.0, "m/s")
    exact = hc.rms(v, "C", V, output, weighting=weighting).magnitude
    near = hc.rms(v, "C", V, output, weighting=weighting, w=2.0 + 1e-7).magnitude
    np.testing.assert_allclose(near, exact, rtol=1e-5)
    far = hc.rms(v, "C", V, output, weighting=weighting, w=2.5).magnitude
    assert np.all(np.isfinite(far)) and np.all(far > 0)


def test_a_heavily_damped_car_is_not_a_false_inf():
    """Dampers of 1e6 N s/m give an overdamped mode at ~0.003 Hz: the static gains H_i(0)
    are solved for (the modal sum of r / lambda lost them to rounding, and the closed-steps
    test then said inf). The travel's RMS is finite and equals a dense log-trapezoid of its
    response PSD over 1e-7-1e4 Hz (400 001 points; the PSD decays at both ends) to 1e-9."""
    v = JAG.replace(**{"front.damping": Q_(1e6, "N*s/m"), "rear.damping": Q_(1e6, "N*s/m")})
    V = Q_(10.0, "m/s")
    exact = hc.rms(v, "C", V, "travel_front").to("m").magnitude
    f = np.geomspace(1e-7, 1e4, 400_001)
    y = hc.response_psd(Q_(f, "Hz"), v, "C", V, "travel_front").to("m**2/Hz").magnitude * f
    dense = np.sqrt(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(np.log(f))))
    assert np.isfinite(exact) and exact == pytest.approx(dense, rel=1e-9)


def test_grid_path_takes_vehicle_arrays_and_speed_arrays():
    """w != 2 with an array-valued vehicle and several speeds: shape vehicle + V, each value
    the scalar call's (the grid's batch had lost the speeds' axis: a raw shape mismatch)."""
    damping = [800.0, 1000.0, 1200.0, 1400.0]
    v = JAG.replace(**{"front.damping": Q_(damping, "N*s/m")})
    V = Q_([10.0, 20.0, 30.0], "m/s")
    for output, weighting in (("acceleration", None), ("pitch_acceleration", "We")):
        got = hc.rms(v, "C", V, output, weighting=weighting, w=2.5).magnitude
        assert got.shape == (4, 3)
        for i, cd in enumerate(damping):
            one = JAG.replace(**{"front.damping": Q_(cd, "N*s/m")})
            want = hc.rms(one, "C", V, output, weighting=weighting, w=2.5).magnitude
            np.testing.assert_allclose(got[i], want, rtol=1e-12)


@pytest.mark.parametrize("w", [2.0, 2.5])
def test_body_points_are_crossed_with_the_speeds(w):
    """An array of body points x and an array of speeds give shape x + V, each value the
    scalar call's (they were paired when of equal length, a raw shape error otherwise), for
    rms on both paths and for seat comfort; points that do not broadcast with an array-valued
    vehicle are a ShapeError naming x."""
    xs, Vs = [0.0, 0.5, 1.0], [10.0, 25.0]
    got = hc.rms(JAG, "C", Q_(Vs, "m/s"), "acceleration", x=Q_(xs, "m"), w=w).magnitude
    assert got.shape == (3, 2)
    for i, x in enumerate(xs):
        for j, V in enumerate(Vs):
            one = hc.rms(JAG, "C", Q_(V, "m/s"), "acceleration", x=Q_(x, "m"), w=w).magnitude
            assert got[i, j] == pytest.approx(float(one), rel=1e-12)
    if w == 2.0:
        s = comfort.seat_comfort(JAG, "C", Q_(Vs, "m/s"), x=Q_(xs, "m"))
        assert s.total.shape == (3, 2)
        one = comfort.seat_comfort(JAG, "C", Q_(Vs[1], "m/s"), x=Q_(xs[2], "m"))
        assert s.total[2, 1].magnitude == pytest.approx(one.total.magnitude, rel=1e-12)
    cars = JAG.replace(**{"front.damping": Q_([800.0, 1000.0, 1200.0, 1400.0], "N*s/m")})
    with pytest.raises(ride.errors.ShapeError, match="argument 'x'"):
        hc.rms(cars, "C", Q_(Vs, "m/s"), "acceleration", x=Q_(xs, "m"), w=w)
