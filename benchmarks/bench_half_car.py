"""The half car on a road (issue 16): exact RMS by Gramians against the grid and scipy.

Run: python benchmarks/bench_half_car.py [N]   (N vehicles, default 10^4)

1. Half-car RMS body acceleration of N random vehicles x 3 speeds on a class C road, exact
   (``ride.half_car.rms``: modal cross-Gramians, no grid) against integrating the response PSD
   on the grid the library uses (400 points a decade over 0.05-400 Hz, trapezoids, chunked),
   timed on N/10 vehicles and scaled (the grid is linear in N). Agreement with a per-vehicle
   ``scipy.linalg.solve_continuous_lyapunov`` of each input and their cross-Gramian, plus the
   cross term ``c A^-1 e^{A tau} X_12 A^-T c^T`` (``scipy.linalg.expm``), on the first 500
   vehicles. Targets: >= 100x, <= 1e-8.
   The bound of any modal method: the batched ``numpy.linalg.eig`` of the N state matrices
   alone against the same grid (no target; the exact path cannot beat it).
2. Wk-weighted RMS sprung acceleration of N quarter cars at one speed, exact
   (``comfort.weighted_sprung_acceleration``: ``_lti.h2_weighted``, the car's positive-real
   part at the weighting's poles) against round 1's grid chain (``method="grid"``, the same
   function), each timed warm (best of consecutive calls, as the issue's 42 us a car was) and
   also interleaved with the other (each call after the other's, caches cold). Seat comfort of N
   vehicles (``comfort.seat_comfort``: Wk at the seat and We on the pitch of the 4-DOF model
   with the rear input delayed, one eigen-decomposition for both, the filters by their poles
   and residues) per vehicle against the grid chain per quarter car (the issue's comparison),
   and against the same two seat terms on the half car's own grid (``half_car._grid_variance``,
   Simpson on 400 points a decade over 1e-3-1e3 Hz, timed on N/100 vehicles and scaled). Target:
   >= 300x. Agreement: exact against the grids (their own error, ~1e-5) and, in tests, exact
   against quad (1e-6).
3. Peak memory (tracemalloc) of step 1's exact call against the output and the per-vehicle
   matrices (state matrix, eigenvectors and their inverse, the modal Gramian kernel: 4 complex
   n x n per vehicle). Target: <= 4x output + those matrices.
"""

from __future__ import annotations

import sys
import tracemalloc

import numpy as np
import scipy.linalg as sla
from _common import best, interleaved, result

import ride
from ride import Q_, _lti, comfort, models, road
from ride import half_car as hc
from ride.response import road_velocity_level

N = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
SPEEDS = np.array([15.0, 25.0, 35.0])


def vehicles(n, seed=0):
    rng = np.random.default_rng(seed)
    u = lambda lo, hi: rng.uniform(lo, hi, n)  # noqa: E731
    l = u(2.2, 3.2)

    def axle():
        return ride.Axle(
            wheel_rate=Q_(u(1.2e4, 4e4), "N/m"),
            unsprung_mass=Q_(u(25, 60), "kg"),
            tire_rate=Q_(u(1.5e5, 3e5), "N/m"),
            damping=Q_(u(800, 2500), "N*s/m"),
            tire_damping=Q_(u(0, 100), "N*s/m"),
        )

    return ride.Vehicle(
        sprung_mass=Q_(u(900, 1800), "kg"),
        wheelbase=Q_(l, "m"),
        lf=Q_(u(0.4, 0.6) * l, "m"),
        front=axle(),
        rear=axle(),
        pitch_radius_of_gyration=Q_(u(0.38, 0.5) * l, "m"),
    )


def grid_rms(v, V):
    """RMS of the body acceleration at the c.g. by integrating |H|^2 Gd(f/V)/V on 400 points a
    decade over 0.05-400 Hz (trapezoids): one chunked frequency response of the library
    (``models.gain``: one eigen-decomposition per vehicle, the grid in bounded chunks)."""
    model = models.half_car(v)
    f = np.geomspace(0.05, 400.0, int(np.ceil(np.log10(8000) * 400)) + 1)
    h = models.gain(model, model.output("acceleration", x=0.0), f, V)
    g = road.iso8608_psd(Q_(f / V[:, None], "1/m"), "C").magnitude / V[:, None]
    y = np.abs(h) ** 2 * g
    return np.sqrt(np.sum(0.5 * (y[..., 1:] + y[..., :-1]) * np.diff(f), axis=-1))


def scipy_rms(v, V, count):
    """Per vehicle: solve_continuous_lyapunov for X_11, X_22, X_12 and the cross term."""
    model = models.half_car(v)
    A, B = model.state_space()
    c, _, _ = _lti.second_order_output(
        model.M, model.C, model.K, model.F0, model.F1, *_parts(model.output("acceleration"))
    )
    level = road_velocity_level("C", Q_(V, "m/s")).magnitude
    lag = model.lag[..., 1]
    out = np.empty((count, V.size))
    for k in range(count):  # the reference: one solve per vehicle
        Ak = A[k]
        cg = c[k] @ np.linalg.inv(Ak)  # h_i = c A^-1 e^{At} B_i (H_i(0) = 0 for an acceleration)
        b1, b2 = B[k][:, :1], B[k][:, 1:]
        X11 = sla.solve_continuous_lyapunov(Ak, -b1 @ b1.T)
        X22 = sla.solve_continuous_lyapunov(Ak, -b2 @ b2.T)
        X12 = sla.solve_continuous_lyapunov(Ak, -b1 @ b2.T)
        own = cg @ (X11 + X22) @ cg
        for i, speed in enumerate(V):
            cross = cg @ sla.expm(Ak * lag[k] / speed) @ X12 @ cg
            out[k, i] = np.sqrt(0.5 * level[i] * (own + 2.0 * cross))
    return out


def seat_grid(v, speed, x):
    """The seat-comfort terms (Wk vertical at x, We pitch) by the half car's grid path
    (``half_car._grid_variance``: Simpson in ln f, 400 points a decade, 1e-3-1e3 Hz)."""
    model = models.half_car(v)
    V = np.atleast_1d(speed.to("m/s").magnitude)
    out = []
    for name, w, kw in (("acceleration", "Wk", {"x": x.to("m").magnitude}),
                        ("pitch_acceleration", "We", {})):  # fmt: skip
        o = model.output(name, **kw)
        var = hc._grid_variance(model, o, V, "C", "mean", 2.0, w)
        out.append(np.sqrt(var[..., 0]))
    return out


def _parts(o):
    return o.Sq, o.Sv, o.Sa, o.Su


def quarter_cars(n, seed=1):
    rng = np.random.default_rng(seed)
    u = lambda lo, hi: rng.uniform(lo, hi, (n, 1))  # noqa: E731
    return ride.QuarterCar(
        ms=Q_(u(200, 500), "kg"),
        mus=Q_(u(25, 60), "kg"),
        ks=Q_(u(1.2e4, 4e4), "N/m"),
        kt=Q_(u(1.5e5, 3e5), "N/m"),
        cs=Q_(u(800, 2500), "N*s/m"),
        ct=Q_(u(0, 100), "N*s/m"),
    )


def main():
    v = vehicles(N)
    V = SPEEDS
    exact_fn = lambda: hc.rms(v, "C", Q_(V, "m/s"), "acceleration")  # noqa: E731
    small = vehicles(N // 10)
    t_exact, t_grid = interleaved([exact_fn, lambda: grid_rms(small, V)], repeat=2, warmup=0)
    t_grid *= 10  # the grid on N/10 vehicles, scaled (linear in N)
    exact = exact_fn().magnitude
    grid = grid_rms(small, V)
    ref_count = min(500, N)
    ref = scipy_rms(v, V, ref_count)
    agree = float(np.max(np.abs(exact[:ref_count] / ref - 1)))
    grid_err = float(np.max(np.abs(grid / hc.rms(small, "C", Q_(V, "m/s"), "acceleration").m - 1)))
    print(f"half car, {N} vehicles x 3 speeds: exact {t_exact * 1e3:.0f} ms, grid (scaled from "
          f"{N // 10}) {t_grid * 1e3:.0f} ms; exact vs scipy Lyapunov {agree:.1e}; grid vs exact "
          f"{grid_err:.1e}")  # fmt: skip
    result("half_car.rms exact (10^4 x 3)", "grid, 400/decade", t_grid / t_exact, ">=", 100, "x")
    A = models.half_car(v).state_space()[0]
    t_eig = best(lambda: np.linalg.eig(A), repeat=3)
    print(f"batched eig of the {N} 8x8 state matrices alone: {t_eig * 1e3:.0f} ms "
          f"({t_eig / N * 1e6:.1f} us a vehicle)")  # fmt: skip
    result("any modal method (eig alone)", "grid, 400/decade", t_grid / t_eig, None, None, "x")
    result("half_car.rms exact", "scipy solve_continuous_lyapunov", agree, "<=", 1e-8, "rel")

    q = quarter_cars(N)
    speed = Q_(25.0, "m/s")
    qs = quarter_cars(N // 10)
    exact_q = lambda: comfort.weighted_sprung_acceleration(q, "C", speed)  # noqa: E731
    grid_q = lambda: comfort.weighted_sprung_acceleration(qs, "C", speed, method="grid")  # noqa: E731
    t_qx_cold, t_qg_cold = interleaved([exact_q, grid_q], repeat=3)
    t_qx, t_qg = best(exact_q, repeat=20), best(grid_q, repeat=3)
    t_qg, t_qg_cold = 10 * t_qg, 10 * t_qg_cold  # the grid on N/10 cars, scaled (linear in N)
    a_x = comfort.weighted_sprung_acceleration(qs, "C", speed).magnitude
    a_g = grid_q().magnitude
    q_err = float(np.max(np.abs(a_g / a_x - 1)))
    print(f"Wk quarter cars, {N}: exact {t_qx * 1e3:.2f} ms warm ({t_qx / N * 1e6:.2f} us a car), "
          f"{t_qx_cold * 1e3:.2f} ms interleaved; grid (scaled) {t_qg * 1e3:.0f} ms "
          f"({t_qg / N * 1e6:.1f} us a car); grid vs exact {q_err:.1e}")  # fmt: skip
    result("weighted_sprung_acceleration exact", "grid chain (warm)", t_qg / t_qx, ">=", 300, "x")
    result("weighted_sprung_acceleration exact, interleaved", "grid chain (cold caches)",
           t_qg_cold / t_qx_cold, None, None, "x")  # fmt: skip

    x_seat = Q_(0.2, "m")
    t_seat = best(lambda: comfort.seat_comfort(v, "C", speed, x=x_seat), repeat=3)
    small = vehicles(N // 100)  # the seat grid costs ~20 ms a vehicle: N/100, scaled
    t_seat_grid = 100 * best(lambda: seat_grid(small, speed, x_seat), repeat=1)
    s_x = comfort.seat_comfort(small, "C", speed, x=x_seat)
    s_g = seat_grid(small, speed, x_seat)
    seat_err = max(
        float(np.max(np.abs(g / e.magnitude - 1))) for g, e in zip(s_g, (s_x.vertical, s_x.pitch))
    )
    per_grid = t_seat_grid / N * 1e6
    print(f"seat comfort of {N} vehicles: {t_seat * 1e3:.0f} ms ({t_seat / N * 1e6:.1f} us a "
          f"vehicle); the same two terms on the half car's grid (scaled) "
          f"{t_seat_grid * 1e3:.0f} ms ({per_grid:.0f} us a vehicle); grid vs exact "
          f"{seat_err:.1e}")  # fmt: skip
    result("seat_comfort per vehicle", "grid chain per quarter car", t_qg / t_seat, ">=", 300, "x")
    result("seat_comfort per vehicle", "the half car's grid, same terms", t_seat_grid / t_seat,
           None, None, "x")  # fmt: skip

    tracemalloc.start()
    out = exact_fn()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    n = 8  # states of the half car
    matrices = N * 4 * n * n * 16  # A, eigenvectors, their inverse, the Gramian kernel
    bound = 4 * out.magnitude.nbytes + matrices
    print(f"peak {peak / 1e6:.1f} MB; output {out.magnitude.nbytes / 1e6:.2f} MB, per-vehicle "
          f"matrices {matrices / 1e6:.1f} MB, bound {bound / 1e6:.1f} MB")  # fmt: skip
    result("half_car.rms peak memory", "4 x output + matrices", peak / bound, "<=", 1.0, "x")


if __name__ == "__main__":
    main()
