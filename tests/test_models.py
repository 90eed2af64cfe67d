"""ride.models against independent methods: direct complex solves of the equations of motion
written out here, scipy.linalg.eig, quadrature, and the quarter-car closed forms."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import scipy.linalg as sla
from scipy.integrate import quad

import ride
from ride import Q_, models, response
from ride import transmissibility as tr
from ride.errors import ParameterError
from ride.response import road_velocity_level
from strategies import random_quarter_cars, random_vehicles

N_RANDOM = 1000


def si(v):
    f, r = v.front, v.rear
    lf = v.lf.magnitude
    lr = v.wheelbase.magnitude - lf
    Ms = v.sprung_mass.magnitude
    J = Ms * v.pitch_radius_of_gyration.magnitude**2
    g = lambda a, k: getattr(a, k).magnitude  # noqa: E731
    return dict(
        Ms=Ms,
        J=J,
        lf=lf,
        lr=lr,
        kf=2 * g(f, "wheel_rate"),
        kr=2 * g(r, "wheel_rate"),
        cf=2 * g(f, "damping"),
        cr=2 * g(r, "damping"),
        mf=2 * g(f, "unsprung_mass"),
        mr=2 * g(r, "unsprung_mass"),
        ktf=2 * g(f, "tire_rate"),
        ktr=2 * g(r, "tire_rate"),
        ctf=2 * g(f, "tire_damping"),
        ctr=2 * g(r, "tire_damping"),
    )


def direct_half_car(p, f, V, x=0.0):
    """Per-frequency complex solve of the 4-DOF equations of motion written out by hand:
    returns (z, theta, zuf, zur) per unit front road input, with the rear input e^{-s l/V}."""
    s = 2j * np.pi * f
    rear = np.exp(-s * (p["lf"] + p["lr"]) / V)
    kf, kr = p["kf"] + s * p["cf"], p["kr"] + s * p["cr"]  # complex suspension stiffness
    tf, tr_ = p["ktf"] + s * p["ctf"], p["ktr"] + s * p["ctr"]
    lf, lr = p["lf"], p["lr"]
    Z = np.zeros((4, 4), complex)
    # Ms z'' = -kf (z + lf th - zuf) - kr (z - lr th - zur)
    Z[0] = [p["Ms"] * s**2 + kf + kr, kf * lf - kr * lr, -kf, -kr]
    # J th'' = -lf kf (z + lf th - zuf) + lr kr (z - lr th - zur)
    Z[1] = [kf * lf - kr * lr, p["J"] * s**2 + kf * lf**2 + kr * lr**2, -kf * lf, kr * lr]
    # mf zuf'' = kf (z + lf th - zuf) - tf (zuf - zr_f)
    Z[2] = [-kf, -kf * lf, p["mf"] * s**2 + kf + tf, 0]
    Z[3] = [-kr, kr * lr, 0, p["mr"] * s**2 + kr + tr_]
    rhs = np.array([0, 0, tf, tr_ * rear])
    return np.linalg.solve(Z, rhs), s, rear


def test_half_car_gains_match_direct_solve():
    v = random_vehicles(60, seed=1)
    model = models.half_car(v)
    f = np.array([0.3, 1.1, 4.0, 11.0, 25.0])
    V = np.array([8.0, 27.0])
    x = 0.4
    outs = {
        name: models.gain(model, name, f, V, **({"x": x} if name == "acceleration" else {}))
        for name in [
            "heave",
            "pitch",
            "acceleration",
            "pitch_acceleration",
            "travel_front",
            "travel_rear",
            "tire_load_front",
            "tire_load_rear",
        ]
    }
    P = si(v)
    worst = 0.0
    for k in range(60):  # the reference: one hand-written solve per vehicle, speed, frequency
        p = {key: val[k] for key, val in P.items()}
        for iv, speed in enumerate(V):
            for jf, freq in enumerate(f):
                (z, th, zuf, zur), s, rear = direct_half_car(p, freq, speed)
                want = {
                    "heave": z,
                    "pitch": th,
                    "acceleration": s**2 * (z + x * th),
                    "pitch_acceleration": s**2 * th,
                    "travel_front": z + p["lf"] * th - zuf,
                    "travel_rear": z - p["lr"] * th - zur,
                    "tire_load_front": p["ktf"] / 2 * (1 - zuf),
                    "tire_load_rear": p["ktr"] / 2 * (rear - zur),
                }
                for name, w in want.items():
                    got = outs[name][k, iv, jf]
                    worst = max(worst, abs(got - w) / max(abs(w), 1e-300))
    assert worst < 1e-9


def test_half_car_modes_match_scipy_eig():
    v = random_vehicles(N_RANDOM, seed=2)
    model = models.half_car(v)
    m = models.modes(model)
    A, _ = model.state_space()
    for k in range(N_RANDOM):
        lam = sla.eig(A[k], right=False)
        up = lam[lam.imag > 0]
        if up.size == 4:  # every mode oscillatory (the ranges make that the rule)
            want = np.sort(np.abs(up)) / (2 * np.pi)
            np.testing.assert_allclose(m.natural_frequency[k], want, rtol=1e-8)
            zeta = -up.real / np.abs(up)
            np.testing.assert_allclose(
                np.sort(m.damping_ratio[k]), np.sort(zeta), rtol=1e-8, atol=1e-12
            )


def test_quarter_car_model_equals_the_closed_forms():
    car = random_quarter_cars(200, seed=3)
    model = models.quarter_car_of(car)
    f = np.geomspace(0.1, 50, 30)
    for name, fn in [
        ("sprung", tr.road_to_sprung),
        ("unsprung", tr.road_to_unsprung),
        ("travel", tr.road_to_suspension_travel),
    ]:
        got = models.gain(model, name, f, np.array([10.0]))[:, 0]
        want = fn(Q_(f, "Hz"), car).magnitude
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12)
    V = np.array([10.0, 30.0])
    level = road_velocity_level("C", Q_(V, "m/s")).magnitude
    for name, fn in [
        ("sprung_acceleration", response.sprung_acceleration_rms),
        ("travel", response.suspension_travel_rms),
    ]:
        got = np.sqrt(models.white_road_variance(model, name, V, level))
        want = fn(car, "C", Q_(V, "m/s")).magnitude
        np.testing.assert_allclose(got, want, rtol=1e-9)
    zero_ct = car.replace(ct=Q_(np.zeros(200), "N*s/m"))
    got = np.sqrt(models.white_road_variance(models.quarter_car_of(zero_ct), "tire_load", V, level))
    want = response.dynamic_tire_load_rms(zero_ct, "C", Q_(V, "m/s")).magnitude
    np.testing.assert_allclose(got, want, rtol=1e-9)


@pytest.mark.parametrize(
    "output", ["acceleration", "pitch", "travel_rear", "tire_load_front", "pitch_acceleration"]
)
def test_half_car_variance_matches_quadrature(output):
    v = ride.examples.load("jaguar-xk150s")
    model = models.half_car(v)
    n0, Gd = 0.1, ride.road.iso8608_psd(Q_(0.1, "1/m"), "C").magnitude
    for V in (12.0, 31.0):

        def integrand(freq, V=V):
            g = models.gain(model, output, np.array([freq]), np.array([V]))[0, 0]
            return abs(g) ** 2 * Gd * n0**2 * V / freq**2  # temporal road PSD Gd(n0) n0^2 V/f^2

        edges = np.concatenate([[1e-7], np.geomspace(0.05, 1e3, 28)])
        ref = sum(quad(integrand, a, b, limit=600)[0] for a, b in itertools.pairwise(edges))
        # above 1 kHz only the direct road terms d_i remain (a tire load follows the road):
        # |H|^2 -> sum d_i^2 on average, tail int_F^inf d^2 Gd n0^2 V / f^2 df in closed form
        d = model.realise(model.output(output))[3]
        ref += np.sum(d**2) * Gd * n0**2 * V / edges[-1]
        level = road_velocity_level("C", Q_(V, "m/s")).magnitude
        got = float(models.white_road_variance(model, output, np.array([V]), level)[0])
        assert got == pytest.approx(ref, rel=1e-6)


def test_heave_is_infinite_on_a_w2_road():
    model = models.half_car(ride.examples.load("jaguar-xk150s"))
    assert models.white_road_variance(model, "heave", np.array([20.0]), 1.0)[0] == np.inf


def test_dynamic_index_one_gives_the_two_quarter_cars():
    # DI = 1 (J = Ms lf lr): the body is two point masses at the axles, so the acceleration over
    # each axle is that axle's quarter car alone, whatever the delay
    v = ride.examples.load("fiesta-s")
    lf, lr = v.lf, v.lr
    v1 = v.replace(pitch_inertia=None, pitch_radius_of_gyration=np.sqrt(lf * lr))
    assert float(v1.dynamic_index) == pytest.approx(1.0)
    model = models.half_car(v1)
    f = np.geomspace(0.2, 30, 25)
    V = np.array([7.0, 40.0])
    for x, quarter, delay in (
        (lf.m_as("m"), v1.front_quarter(), 0.0),
        (-lr.m_as("m"), v1.rear_quarter(), 1.0),
    ):
        got = models.gain(model, "acceleration", f, V, x=x)
        h = tr.road_to_sprung(Q_(f, "Hz"), quarter).magnitude
        s = 2j * np.pi * f
        want = s**2 * h * np.exp(-s * delay * v1.wheelbase.m_as("m") / V[:, None])
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9 * np.abs(want).max())


def test_symmetric_car_at_infinite_speed_does_not_pitch():
    # front and rear identical and the c.g. midway: with no delay both wheels move together
    v = ride.examples.load("fiesta-s")
    half = v.wheelbase / 2
    sym = v.replace(lf=half, rear=v.front, loading=())  # its cases are for the real car
    g = models.gain(models.half_car(sym), "pitch", np.geomspace(0.2, 30, 20), np.array([1e12]))
    assert np.max(np.abs(g)) < 1e-9


def test_seat_position_off_the_body_is_refused():
    model = models.half_car(ride.examples.load("fiesta-s"))
    with pytest.raises(ParameterError, match="argument 'x'"):
        model.output("acceleration", x=10.0)
    with pytest.raises(ParameterError, match="output"):
        model.output("roll")


def test_half_car_broadcasts_over_two_axes():
    v = ride.examples.load("jaguar-xk150s")
    grid = v.replace(
        sprung_mass=v.sprung_mass * np.array([0.9, 1.0, 1.1])[:, None],
        lf=v.lf * np.array([0.95, 1.0])[None, :],
    )
    model = models.half_car(grid)
    assert model.shape == (3, 2)
    var = models.white_road_variance(model, "acceleration", np.array([10.0, 20.0]), 1.0)
    assert var.shape == (3, 2, 2)
    one = models.white_road_variance(
        models.half_car(v.replace(sprung_mass=v.sprung_mass * 1.1, lf=v.lf * 0.95)),
        "acceleration",
        np.array([10.0, 20.0]),
        1.0,
    )
    np.testing.assert_allclose(var[2, 0], one, rtol=1e-12)
