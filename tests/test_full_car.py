"""ride.full_car and models.full_car against independent methods: the 7-DOF equations of motion
written out entry by entry here, scipy.linalg.eig, direct complex solves, adaptive quadrature,
an exactly solvable coherence, the half car, and the closed-form roll frequency."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import scipy.linalg as sla
from scipy.integrate import quad

import ride
from ride import Q_, _lti, models, road
from ride import full_car as fc
from ride.errors import ParameterError

N_RANDOM = 300
KEYS = ("Ms J Jx lf lr tf tr ksf ksr csf csr muf mur ktf ktr ctf ctr karf karr").split()


def random_si(n, seed=0, *, cs=(800, 3000), ct=(0, 150)):
    """n full cars as SI parameter arrays (the ranges of road cars)."""
    rng = np.random.default_rng(seed)
    u = lambda lo, hi: rng.uniform(lo, hi, n)  # noqa: E731
    l = u(2.0, 3.4)
    lf = u(0.35, 0.65) * l
    Ms = u(700, 2500)
    return dict(
        Ms=Ms,
        J=Ms * (u(0.35, 0.55) * l) ** 2,
        Jx=Ms * u(0.45, 0.65) ** 2,
        lf=lf,
        lr=l - lf,
        tf=u(1.2, 1.8),
        tr=u(1.2, 1.8),
        ksf=u(1.2e4, 5e4),
        ksr=u(1.2e4, 5e4),
        csf=u(*cs),
        csr=u(*cs),
        muf=u(20, 70),
        mur=u(20, 70),
        ktf=u(1.5e5, 3.5e5),
        ktr=u(1.5e5, 3.5e5),
        ctf=u(*ct),
        ctr=u(*ct),
        karf=u(0, 3e4),
        karr=u(0, 2e4),
    )


def model(p):
    return models.full_car_si(*(p[k] for k in KEYS))


def take(p, i):
    return {k: float(np.asarray(v)[i]) for k, v in p.items()}


def hand_matrices(p):
    """M, C, K, F0, F1 of one car, every entry written out from the free-body diagrams."""
    lf, lr, tf, tr = p["lf"], p["lr"], p["tf"], p["tr"]
    xs = [lf, lf, -lr, -lr]
    ys = [tf / 2, -tf / 2, tr / 2, -tr / 2]
    ks = [p["ksf"], p["ksf"], p["ksr"], p["ksr"]]
    cs = [p["csf"], p["csf"], p["csr"], p["csr"]]
    kt = [p["ktf"], p["ktf"], p["ktr"], p["ktr"]]
    ct = [p["ctf"], p["ctf"], p["ctr"], p["ctr"]]
    kar = [p["karf"], p["karr"]]
    t = [tf, tr]
    M = np.diag([p["Ms"], p["J"], p["Jx"], p["muf"], p["muf"], p["mur"], p["mur"]])

    def suspension(k):
        S = np.zeros((7, 7))
        S[0, 0] = sum(k)
        S[0, 1] = S[1, 0] = sum(k[i] * xs[i] for i in range(4))
        S[0, 2] = S[2, 0] = sum(k[i] * ys[i] for i in range(4))
        S[1, 1] = sum(k[i] * xs[i] ** 2 for i in range(4))
        S[1, 2] = S[2, 1] = sum(k[i] * xs[i] * ys[i] for i in range(4))
        S[2, 2] = sum(k[i] * ys[i] ** 2 for i in range(4))
        for i in range(4):
            S[0, 3 + i] = S[3 + i, 0] = -k[i]
            S[1, 3 + i] = S[3 + i, 1] = -k[i] * xs[i]
            S[2, 3 + i] = S[3 + i, 2] = -k[i] * ys[i]
            S[3 + i, 3 + i] = k[i]
        return S

    K = suspension(ks)
    C = suspension(cs)
    for i in range(4):
        K[3 + i, 3 + i] += kt[i]
        C[3 + i, 3 + i] += ct[i]
    for j in range(2):  # bar on t phi - zu_left + zu_right
        L, R = 3 + 2 * j, 4 + 2 * j
        K[2, 2] += kar[j] * t[j] ** 2
        K[2, L] = K[L, 2] = K[2, L] - kar[j] * t[j]
        K[2, R] = K[R, 2] = K[2, R] + kar[j] * t[j]
        K[L, L] += kar[j]
        K[R, R] += kar[j]
        K[L, R] = K[R, L] = -kar[j]
    F0 = np.zeros((7, 4))
    F1 = np.zeros((7, 4))
    for i in range(4):
        F0[3 + i, i] = kt[i]
        F1[3 + i, i] = ct[i]
    return M, C, K, F0, F1


def direct_q(p, f, u):
    """Complex amplitudes of q per frequency for wheel inputs u (4, F): a solve per frequency."""
    M, C, K, F0, F1 = hand_matrices(p)
    out = []
    for k, fk in enumerate(np.atleast_1d(f)):
        s = 2j * np.pi * fk
        out.append(np.linalg.solve(s * s * M + s * C + K, (F0 + s * F1) @ u[:, k]))
    return np.array(out).T  # (7, F)


# --- the model -----------------------------------------------------------------------------------
def test_matrices_are_the_hand_written_ones():
    p = random_si(50, seed=3)
    mo = model(p)
    for i in range(50):
        for name, hand in zip(("M", "C", "K", "F0", "F1"), hand_matrices(take(p, i)), strict=True):
            # assembly vs explicit sums of the same products: rounding only
            np.testing.assert_allclose(getattr(mo, name)[i], hand, rtol=1e-12, atol=1e-9)


def test_modes_match_scipy_eig_of_the_14_state_matrix():
    p = random_si(N_RANDOM, seed=1)
    m = models.modes(model(p))
    for i in range(N_RANDOM):
        M, C, K, _, _ = hand_matrices(take(p, i))
        Minv = np.linalg.inv(M)
        A = np.block([[np.zeros((7, 7)), np.eye(7)], [-Minv @ K, -Minv @ C]])
        lam = sla.eig(A, right=False)
        lam = lam[lam.imag >= 0]  # one root per pair (all oscillatory in these ranges)
        assert lam.size == 7
        wn = np.sort(np.abs(lam))
        zeta = -lam.real / np.abs(lam)
        zeta = zeta[np.argsort(np.abs(lam))]
        # eigenvalues of a 14x14 matrix with entries up to ~1e4: 1e-8 relative
        np.testing.assert_allclose(m.natural_frequency[i] * 2 * np.pi, wn, rtol=1e-8)
        np.testing.assert_allclose(m.damping_ratio[i], zeta, rtol=1e-8, atol=1e-10)


def test_identical_tracks_equal_the_half_car_and_do_not_roll():
    p = random_si(40, seed=5)
    mo = model(p)
    half = models.half_car(half_vehicle(p))
    f = np.geomspace(0.2, 40, 60)
    V = np.array([10.0, 25.0])
    pairs = [
        ("acceleration", "acceleration", {"x": 0.4}),
        ("pitch_acceleration", "pitch_acceleration", {}),
        ("travel_front_left", "travel_front", {}),
        ("travel_rear_right", "travel_rear", {}),
        ("tire_load_front_right", "tire_load_front", {}),
        ("tire_load_rear_left", "tire_load_rear", {}),
    ]
    for full_name, half_name, kw in pairs:
        g_full = models.gain(mo, full_name, f, V, **kw)
        g_half = models.gain(half, half_name, f, V, **kw)
        scale = np.max(np.abs(g_half), axis=-1, keepdims=True)
        # the same per-axle totals in both models: rounding of two eigen-solutions
        assert np.max(np.abs(g_full - g_half) / scale) < 1e-9, full_name
        v_full = models.white_road_variance(mo, full_name, V, 1.0, **kw)
        v_half = models.white_road_variance(half, half_name, V, 1.0, **kw)
        np.testing.assert_allclose(v_full, v_half, rtol=1e-9)
    roll = np.abs(models.gain(mo, "roll", f, V))
    pitch = np.abs(models.gain(mo, "pitch", f, V))
    assert np.max(roll / np.max(pitch, axis=-1, keepdims=True)) < 1e-12  # rounding only


def half_vehicle(p):
    """The ride.Vehicle of the half car with the same per-wheel data (no roll fields)."""
    axle = lambda a: ride.Axle(  # noqa: E731
        wheel_rate=Q_(p[f"ks{a}"], "N/m"),
        unsprung_mass=Q_(p[f"mu{a}"], "kg"),
        tire_rate=Q_(p[f"kt{a}"], "N/m"),
        damping=Q_(p[f"cs{a}"], "N*s/m"),
        tire_damping=Q_(p[f"ct{a}"], "N*s/m"),
    )
    return ride.Vehicle(
        sprung_mass=Q_(p["Ms"], "kg"),
        wheelbase=Q_(p["lf"] + p["lr"], "m"),
        lf=Q_(p["lf"], "m"),
        front=axle("f"),
        rear=axle("r"),
        pitch_inertia=Q_(p["J"], "kg*m**2"),
    )


def test_gain_per_wheel_matches_direct_solves():
    p = random_si(6, seed=7)
    mo = model(p)
    f = np.geomspace(0.3, 30, 25)
    V = 20.0
    for name, kw in (
        ("roll", {}),
        ("acceleration", {"x": 0.5, "y": 0.3}),
        ("travel_front_right", {}),
        ("tire_load_rear_left", {}),
    ):
        out = mo.output(name, **kw)
        A, B, c, d, e = mo.realise(out)
        H = _lti.freqresp(A, B, c, d, 2j * np.pi * f, e, mo.delays(V), combine=False)
        for i in range(6):
            pi = take(p, i)
            l = pi["lf"] + pi["lr"]
            for j in range(4):  # one wheel at a time, with its delay
                u = np.zeros((4, f.size), dtype=complex)
                u[j] = np.exp(-2j * np.pi * f * (l / V if j >= 2 else 0.0))
                q = direct_q(pi, f, u)
                s = 2j * np.pi * f
                if name == "roll":
                    y = q[2]
                elif name == "acceleration":
                    y = s * s * (q[0] + 0.5 * q[1] + 0.3 * q[2])
                elif name == "travel_front_right":
                    y = q[0] + pi["lf"] * q[1] - pi["tf"] / 2 * q[2] - q[4]
                else:
                    y = pi["ktr"] * (u[2] - q[5])
                # two linear solvers on conditioned 7x7 systems: 1e-9 of the peak
                scale = np.max(np.abs(y)) + 1e-300
                assert np.max(np.abs(H[i, :, j] - y)) < 1e-9 * scale, (name, i, j)


def test_stiff_tires_give_the_closed_form_roll_frequency():
    p = random_si(100, seed=11)
    p["ktf"] = p["ktr"] = np.full(100, 1e12)  # rigid tires
    m = models.modes(model(p))
    kphi_f = fc.axle_roll_stiffness.core(p["ksf"], p["tf"], p["karf"])
    kphi_r = fc.axle_roll_stiffness.core(p["ksr"], p["tr"], p["karr"])
    closed = fc.roll_frequency_closed.core(p["Jx"], kphi_f, kphi_r)
    # roll is decoupled (left-right symmetry); with rigid tires it is one DOF, whose |lambda|
    # is sqrt(K/J) whatever the damping; the tires' compliance K_phi / (kt t^2/2) ~ 1e-7
    rel = np.min(np.abs(m.natural_frequency / closed[:, None] - 1.0), axis=-1)
    assert np.max(rel) < 1e-6


# --- the two-track integral ----------------------------------------------------------------------
def _cascade_all(A, B, c, d, e, secs):
    for sec in secs:
        A, B, c, d, e = _lti.cascade(A, B, c, d, *sec, e=e)
    return A, B, c, d, e


def butterworth_coherence_exact(mo, out, v, n1, weighting=None):
    """Exact variance (velocity level 1) with gamma(n) = 1 / (1 + (n / n1)^8), one speed:
    sigma^2 = 1/2 (V_S + V_S,LP) + 1/2 V_D,HP, the Butterworth low/high-pass cascaded."""
    sys_s, sys_a = (fc._realise(mo, o, weighting) for o in fc._parts(out))
    tau = mo.delays(np.array(v))
    wc = 2 * math.pi * n1 * v
    z = (math.sin(math.pi / 8), math.cos(math.pi / 8))
    lp = [_lti.tf2ss([wc * wc], [1.0, 2 * zi * wc, wc * wc]) for zi in z]
    lp = [(Aw, Bw * wc * wc, cw / (wc * wc), dw) for Aw, Bw, cw, dw in lp]  # as _butterworth_hp
    hp = fc._butterworth_hp(n1 * v)
    vs = fc._energy(*sys_s, tau, fc._SIGNS_S)
    vsl = fc._energy(*_cascade_all(*sys_s, lp), tau, fc._SIGNS_S)
    vdh = fc._energy(*_cascade_all(*sys_a, hp), tau, fc._SIGNS_D)
    return 0.5 * (0.5 * (vs + vsl) + 0.5 * vdh)


@pytest.mark.parametrize(
    "name,kw,weighting",
    [
        ("acceleration", {"x": 0.5, "y": 0.4}, None),
        ("roll", {}, None),
        ("roll_acceleration", {}, None),
        ("pitch_acceleration", {}, None),
        ("travel_front_left", {}, None),
        ("tire_load_rear_right", {}, None),
        ("acceleration", {"x": -0.4, "y": -0.35}, "Wk"),
        ("roll_acceleration", {}, "We"),
        ("pitch_acceleration", {}, "We"),
    ],
)
def test_grid_against_an_exactly_solvable_coherence(name, kw, weighting):
    """The grid integrates (1 - gamma - W) X; with a rational gamma the whole variance is exact
    through cascaded filters, so this measures the grid's error: 1e-9 is required (with the
    ISO 2631-1 weightings too: the grid multiplies by |W|^2, the exact parts cascade it)."""
    p = random_si(40, seed=13)
    mo = model(p)
    out = mo.output(name, **kw)
    for v, n1 in ((8.0, 0.05), (25.0, 0.1), (40.0, 0.4)):

        def gamma(n, dd, n1=n1):
            return 1 / (1 + (n / n1) ** 8) + 0 * dd

        grid = fc._isotropic_variance(mo, out, np.array([v]), 1.0, weighting, gamma=gamma)
        exact = butterworth_coherence_exact(mo, out, v, n1, weighting)
        np.testing.assert_allclose(grid[..., 0], exact, rtol=1e-9)


def test_isotropic_variance_against_adaptive_quadrature():
    """Independent route: sigma^2 = int G [(1+gamma)/2 |H_S|^2 + (1-gamma)/2 |H_D|^2] df by
    scipy quad of direct solves. Without tire damping both integrands decay like f^-6 (roll)
    and f^-4 (pitch acceleration), so the cut at 2 kHz leaves < 1e-9 of the total."""
    p = random_si(2, seed=17, ct=(0, 0))
    V = 20.0
    for i in range(2):
        pi = take(p, i)
        l = pi["lf"] + pi["lr"]
        d = 0.5 * (pi["tf"] + pi["tr"])

        def integrand(f, which, pi=pi, l=l, d=d):
            s = 2j * np.pi * f
            delay = np.exp(-s * l / V)
            uS = np.array([[1.0], [1.0], [delay], [delay]])
            uD = np.array([[1.0], [-1.0], [delay], [-delay]])
            qS, qD = direct_q(pi, [f], uS)[:, 0], direct_q(pi, [f], uD)[:, 0]
            if which == "roll":
                hS, hD = qS[2], qD[2]
            else:  # pitch acceleration
                hS, hD = s * s * qS[1], s * s * qD[1]
            gam = road.coherence_si(f / V, d)
            G = 1.0 / (2 * np.pi * f) ** 2  # velocity level 1
            return G * (0.5 * (1 + gam) * abs(hS) ** 2 + 0.5 * (1 - gam) * abs(hD) ** 2)

        mo = model(take(p, i))
        for which in ("roll", "pitch_acceleration"):
            out = mo.output(which)
            grid = float(fc._variance(mo, out, np.array(V), 1.0, "isotropic", None))
            edges = np.concatenate([[0.0], np.geomspace(1e-4, 2e3, 40)])
            total = sum(
                quad(integrand, a, b, args=(which,), limit=200, epsabs=0, epsrel=1e-11)[0]
                for a, b in itertools.pairwise(edges)
            )
            # quad's own tolerance and the cut at 2 kHz: 1e-7 relative
            assert grid == pytest.approx(total, rel=1e-7), which


def test_coherence_one_and_zero_are_exact_limits():
    p = random_si(20, seed=19)
    mo = model(p)
    V = np.array([15.0, 30.0])
    half = models.half_car(half_vehicle(p))
    for name, hname in (("acceleration", "acceleration"), ("travel_rear_left", "travel_rear")):
        one = fc._variance(mo, mo.output(name), V, 2.0, "constant", 1.0)
        np.testing.assert_allclose(one, models.white_road_variance(half, hname, V, 2.0), rtol=1e-9)
    # incoherent tracks: the mean of the in- and anti-phase variances; roll infinite (the long
    # waves of two independent w = 2 tracks differ without bound)
    zero = fc._variance(mo, mo.output("roll"), V, 1.0, "constant", 0.0)
    assert np.all(np.isinf(zero))
    iso = fc._variance(mo, mo.output("roll"), V, 1.0, "isotropic", None)
    assert np.all(np.isfinite(iso)) and np.all(iso > 0)


def test_isotropic_bounds_of_symmetric_and_antisymmetric_outputs():
    """A mirror-symmetric output (c.g. acceleration) sees only H_S: S = G (1 + gamma)/2 |H_S|^2,
    so 1/2 V(gamma=1) <= V_iso <= V(gamma=1); an antisymmetric one (roll acceleration) only
    H_D: V_iso <= V(gamma=0) = 1/2 V_D, with the upper bounds approached at low speed."""
    p = random_si(30, seed=23)
    mo = model(p)
    V = np.array([10.0, 30.0])
    out = mo.output("acceleration", x=0.3)
    one = fc._variance(mo, out, V, 1.0, "constant", 1.0)
    iso = fc._variance(mo, out, V, 1.0, "isotropic", None)
    assert np.all(iso <= one * (1 + 1e-9)) and np.all(iso >= 0.5 * one * (1 - 1e-9))
    out = mo.output("roll_acceleration")
    zero = fc._variance(mo, out, V, 1.0, "constant", 0.0)
    iso = fc._variance(mo, out, V, 1.0, "isotropic", None)
    assert np.all(iso <= zero * (1 + 1e-9)) and np.all(iso > 0)
    assert np.all(fc._variance(mo, out, V, 1.0, "constant", 1.0) == 0.0)  # no roll


def test_undamped_vehicle_is_not_evaluated():
    p = random_si(3, seed=29, cs=(0, 0), ct=(0, 0))
    mo = model(p)
    with pytest.raises(ParameterError, match="not evaluated"):
        fc._variance(mo, mo.output("roll"), np.array(20.0), 1.0, "isotropic", None)


# --- coherence and two-track profiles ------------------------------------------------------------
@pytest.mark.parametrize("w", [1.5, 2.0, 3.0])
def test_coherence_is_the_isotropic_integral(w):
    """gamma = int S(sqrt(n^2 + m^2)) cos(2 pi m d) dm / int S dm, S ~ kappa^-(w+1) (quad)."""
    for n, d in ((0.02, 1.5), (0.1, 1.5), (0.3, 1.2), (1.0, 1.8)):

        def S(m, n=n):
            return (n * n + m * m) ** (-(w + 1) / 2)

        num = quad(S, 0, np.inf, weight="cos", wvar=2 * np.pi * d)[0]
        den = quad(S, 0, np.inf)[0]
        # QAWF (Fourier integral) error ~1e-9 of the normalising integral: abs 1e-8
        assert road.coherence(Q_(n, "1/m"), Q_(d, "m"), w=w) == pytest.approx(
            num / den, rel=1e-8, abs=1e-8
        )


def test_coherence_limits_and_units():
    assert road.coherence(Q_(1e-9, "1/m"), Q_(1.5, "m")) == pytest.approx(1.0, abs=1e-12)
    assert road.coherence(Q_(100, "1/m"), Q_(1.5, "m")) == 0.0
    a = road.coherence(Q_([0.1, 0.2], "1/m"), Q_(150, "cm"))
    b = road.coherence(Q_([0.1, 0.2], "cycle/m"), Q_(1.5, "m"))
    np.testing.assert_allclose(a, b, rtol=1e-15)
    with pytest.raises(ride.UnitsError):
        road.coherence(Q_(0.1, "1/m"), 1.5)
    with pytest.raises(ParameterError, match="track_width"):
        road.coherence(Q_(0.1, "1/m"), Q_(-1.5, "m"))


def test_profile_pair_spectra_and_coherence():
    """Welch estimates over K segments: the PSD ratio has relative sd ~ 1/sqrt(K) per bin and
    the squared-coherence estimate sd sqrt(2) (1 - g^2) |g| / sqrt(K) (Bendat & Piersol,
    *Random Data*, 4th ed., Eq 9.82) with bias ~ (1 - g^2)^2 / K; band averages of 20 bins
    and 5 sigma."""
    from scipy import signal

    L, dx, d = 20000.0, 0.25, 1.5
    _, left, right = road.random_profile_pair(Q_(L, "m"), Q_(dx, "m"), "C", Q_(d, "m"), seed=42)
    zl, zr = left.magnitude, right.magnitude
    nper = 2048
    K = 2 * (zl.size // nper) - 1  # 50 % overlap (Hann): ~K independent-ish segments
    n, Pl = signal.welch(zl, fs=1 / dx, nperseg=nper)
    _, Pr = signal.welch(zr, fs=1 / dx, nperseg=nper)
    _, C = signal.coherence(zl, zr, fs=1 / dx, nperseg=nper)
    band = (n > 0.02) & (n < 0.5)
    target = road.iso8608_psd(Q_(n[band], "1/m"), "C").magnitude
    g = road.coherence_si(n[band], d)
    for P in (Pl, Pr):
        ratio = P[band] / target
        means = ratio[: ratio.size // 20 * 20].reshape(-1, 20).mean(axis=1)
        assert np.all(np.abs(means - 1) < 5 / np.sqrt(20 * K) + 0.02)  # + Hann leakage on n^-2
    sd = np.sqrt(2) * (1 - g**2) * np.abs(g) / np.sqrt(K) + (1 - g**2) ** 2 / K
    err = C[band] - g**2
    m = err.size // 20 * 20
    band_err = err[:m].reshape(-1, 20).mean(axis=1)
    band_sd = (
        sd[:m].reshape(-1, 20).mean(axis=1) / np.sqrt(20)
        + (1 - g[:m] ** 2).reshape(-1, 20).mean(axis=1) ** 2 / K
    )
    assert np.all(np.abs(band_err) < 5 * band_sd + 1e-3)


def test_profile_pair_is_seeded_and_left_is_random_profile():
    a = road.random_profile_pair(Q_(100, "m"), Q_(0.1, "m"), "B", Q_(1.4, "m"), seed=1)
    b = road.random_profile_pair(Q_(100, "m"), Q_(0.1, "m"), "B", Q_(1.4, "m"), seed=1)
    np.testing.assert_array_equal(a[2].magnitude, b[2].magnitude)
    single = road.random_profile(Q_(100, "m"), Q_(0.1, "m"), "B", seed=1)[1]
    np.testing.assert_allclose(a[1].magnitude, single.magnitude, rtol=0, atol=1e-15)
    assert not np.allclose(a[1].magnitude, a[2].magnitude)
    with pytest.raises(ParameterError, match="track_width"):
        road.random_profile_pair(Q_(100, "m"), Q_(0.1, "m"), "B", Q_(0, "m"), seed=1)


def test_coherence_argument_errors():
    for bad in (1.5, -0.1, "anisotropic", "x"):
        with pytest.raises(ParameterError, match="coherence"):
            fc._coherence_arg(bad)
    assert fc._coherence_arg("isotropic") == ("isotropic", None)
    assert fc._coherence_arg(0.5) == ("constant", 0.5)


# --- on ride.Vehicle -----------------------------------------------------------------------------
def jaguar():
    return ride.examples.load("jaguar-xk150s")


def test_vehicle_identical_tracks_equal_the_half_car():
    car = jaguar()
    V = Q_([10.0, 25.0, 40.0], "m/s")
    f = Q_(np.geomspace(0.3, 30, 40), "Hz")
    for full_name, half_name in (
        ("acceleration", "acceleration"),
        ("pitch_acceleration", "pitch_acceleration"),
        ("travel_front_left", "travel_front"),
        ("tire_load_rear_right", "tire_load_rear"),
    ):
        r_full = fc.rms(car, "C", V, full_name, x=Q_(0.4, "m"), coherence=1.0).magnitude
        level = (2 * np.pi * 0.1) ** 2 * 256e-6 * V.magnitude
        kw = {"x": 0.4} if half_name == "acceleration" else {}
        var_half = models.white_road_variance(
            models.half_car(car), half_name, V.magnitude, level, **kw
        )
        np.testing.assert_allclose(r_full, np.sqrt(var_half), rtol=1e-9)  # two exact routes
        g_full = fc.gain(f, car, V, full_name, x=Q_(0.4, "m"), coherence=1.0).magnitude
        g_half = np.abs(
            models.gain(models.half_car(car), half_name, f.magnitude, V.magnitude, **kw)
        )
        np.testing.assert_allclose(g_full, g_half, rtol=1e-9)
    assert np.max(fc.gain(f, car, V, "roll", coherence=1.0).magnitude) < 1e-12
    assert np.all(fc.rms(car, "C", V, "roll", coherence=1.0).magnitude == 0.0)


def test_vehicle_roll_frequency_closed_form_with_stiff_tires():
    car = jaguar()
    stiff = car.replace(
        front=car.front.replace(tire_rate=Q_(1e12, "N/m")),
        rear=car.rear.replace(tire_rate=Q_(1e12, "N/m")),
    )
    exact = fc.roll_frequency(stiff).magnitude
    closed = fc.roll_frequency(stiff, method="closed").magnitude
    kf = car.front.roll_stiffness.magnitude  # the vehicle's own (ks/2 + k_ar) t^2
    kr = car.rear.roll_stiffness.magnitude
    by_hand = np.sqrt((kf + kr) / car.J_roll.magnitude) / (2 * np.pi)
    assert closed == pytest.approx(by_hand, rel=1e-6)  # tires in series at 1e12 N/m: 1e-7
    assert exact == pytest.approx(by_hand, rel=1e-6)
    # method="body" (Olley's G4): the same closed form on rigid tires, for the real car
    body = fc.roll_frequency(car, method="body").magnitude
    assert body == pytest.approx(by_hand, rel=1e-12)
    # with the real tires the unsprung masses and tire compliance move it by under 1 %
    assert fc.roll_frequency(car).magnitude == pytest.approx(
        fc.roll_frequency(car, method="closed").magnitude, rel=0.01
    )


def test_vehicle_modes_name_one_roll_mode():
    m = fc.modes(jaguar())
    assert m.kind[int(m.roll_mode)] == "roll"
    r = fc.roll_mode(jaguar())  # the report's ch. 8-9 row
    assert r.natural_frequency == m.natural_frequency[int(m.roll_mode)]
    assert r.damping_ratio == m.damping_ratio[int(m.roll_mode)]
    assert sorted(m.kind) == sorted(
        ["heave", "pitch", "roll", "hop_front", "tramp_front", "hop_rear", "tramp_rear"]
    )
    assert np.all(np.diff(m.natural_frequency.magnitude) >= 0)


def test_vehicle_arrays_broadcast_without_loops():
    car = jaguar()
    bars = car.replace(front=car.front.replace(anti_roll_rate=Q_([0.0, 1e4, 3e4], "N/m")))
    V = Q_([15.0, 30.0], "m/s")
    r = fc.rms(bars, "C", V, "roll_acceleration")
    assert r.shape == (3, 2)
    for i, k in enumerate((0.0, 1e4, 3e4)):
        one = car.replace(front=car.front.replace(anti_roll_rate=Q_(k, "N/m")))
        np.testing.assert_allclose(
            r.magnitude[i], fc.rms(one, "C", V, "roll_acceleration").magnitude, rtol=1e-12
        )
    f = fc.roll_frequency(bars).magnitude
    assert f.shape == (3,) and np.all(np.diff(f) > 0)  # stiffer bar, higher roll frequency
    assert fc.modes(bars).kind.shape == (3, 7)


def test_vehicle_without_roll_data_or_dampers():
    plain = jaguar().replace(roll_inertia=None, roll_radius_of_gyration=None)  # no roll inertia
    for call in (
        lambda: fc.modes(plain),
        lambda: fc.rms(plain, "C", Q_(20, "m/s"), "roll"),
        lambda: fc.roll_frequency(plain, method="closed"),
    ):
        with pytest.raises(ParameterError, match=r"no roll data.*roll_inertia"):
            call()
    car = jaguar()
    undamped = car.replace(
        front=car.front.replace(damping=Q_(0, "N*s/m"), tire_damping=Q_(0, "N*s/m")),
        rear=car.rear.replace(damping=Q_(0, "N*s/m"), tire_damping=Q_(0, "N*s/m")),
    )
    with pytest.raises(ParameterError, match=r"undamped mode.*not evaluated"):
        fc.rms(undamped, "C", Q_(20, "m/s"), "roll_acceleration")
    assert fc.roll_frequency(undamped).magnitude > 0  # modes still are


def test_vehicle_bad_roll_data_names_the_key():
    car = jaguar()
    d = car.to_dict()
    for key, value in (
        ("track", "3.5 m"),
        ("track", "0 m"),
        ("track", "-1.4 m"),
        ("anti_roll_rate", "-100 N/m"),
    ):
        bad = {**d, "front": {**d["front"], key: value}}
        with pytest.raises(ride.VehicleFileError, match=f"front.*{key}"):
            ride.Vehicle.from_dict(bad)
        with pytest.raises(ride.RideError, match=key):
            car.front.replace(**{key: Q_(value)})
    bad = {**d, "roll_inertia": "400 kg*m"}
    bad.pop("roll_radius_of_gyration", None)
    with pytest.raises(ride.VehicleFileError, match="roll_inertia"):
        ride.Vehicle.from_dict(bad)
    with pytest.raises(ride.RideError, match="roll_inertia"):
        car.replace(roll_inertia=Q_(400, "kg*m"))


def test_bad_arguments():
    car = jaguar()
    V = Q_(20, "m/s")
    with pytest.raises(ParameterError, match="output"):
        fc.rms(car, "C", V, "lateral_acceleration")
    with pytest.raises(ParameterError, match="coherence"):
        fc.rms(car, "C", V, "roll", coherence=2.0)
    with pytest.raises(ParameterError, match="'y'"):
        fc.gain(Q_([1.0], "Hz"), car, V, "acceleration", y=Q_(5, "m"))
    with pytest.raises(ParameterError, match="weighting"):
        fc.rms(car, "C", V, "roll", weighting="We")
    with pytest.raises(ParameterError, match="vehicle"):
        fc.modes(car.front_quarter())
    with pytest.raises(ride.UnitsError):
        fc.rms(car, "C", 20, "roll")


# --- report section and figure data --------------------------------------------------------------
def _section(report):
    return next(s for s in report.sections if s.title == "Roll and the full car")


def test_report_section_roll_and_the_full_car():
    rep = ride.report(jaguar())
    sec = _section(rep)
    text = rep.to_text()
    assert "Roll and the full car" in text and "roll frequency (full car, damped 7-DOF)" in text
    road = fc.full_car_road(jaguar(), "C", Q_([50.0, 80.0, 110.0], "km/h"))
    assert road.roll_frequency.magnitude == pytest.approx(fc.roll_frequency(jaguar()).magnitude)
    np.testing.assert_allclose(
        road.roll_acceleration_rms.magnitude,
        fc.rms(jaguar(), "C", Q_([50.0, 80.0, 110.0], "km/h"), "roll_acceleration").magnitude,
    )
    assert len(sec.tables) == 2
    no_roll = jaguar().replace(roll_inertia=None, roll_radius_of_gyration=None)
    report = ride.report(no_roll)
    plain = _section(report)
    assert "no roll data" in report.to_text()
    assert plain.tables
    zero = Q_(0.0, "N*s/m")
    car = jaguar()
    undamped = car.replace(
        front=car.front.replace(damping=zero, tire_damping=zero),
        rear=car.rear.replace(damping=zero, tire_damping=zero),
    )
    r = fc.full_car_road(undamped)
    assert r.roll_rms is None and "not evaluated" in r.note and "undamped" in r.note


def test_figure_data_is_the_analysis():
    car = jaguar()
    d = fc.figure_coherence(car)
    d_mean = 0.5 * (car.front.track + car.rear.track)
    np.testing.assert_array_equal(d.y.magnitude[0], road.coherence(d.x, d_mean))
    g = fc.figure_roll_gain(car)
    np.testing.assert_array_equal(
        g.y.magnitude, fc.gain(g.x, car, Q_([50.0, 80.0, 110.0], "km/h"), "roll").magnitude
    )


def test_weighted_rms_against_the_weighting_curve_on_a_dense_grid():
    """Independent of the state-space weighting: the isotropic response PSD times
    |iso2631_weighting|^2 by the trapezoid rule on 2e5 log-spaced points (1e-3 to 1e3 Hz);
    both integrands fall like f^-4 or faster beyond 100 Hz, so the grid and its cut leave
    ~1e-9 (observed 4e-10)."""
    car = jaguar()
    V = Q_([50.0, 110.0], "km/h")
    f = np.geomspace(1e-3, 1e3, 200_001)
    for out, w, kw in (
        ("roll_acceleration", "We", {}),
        ("acceleration", "Wk", {"x": car.seat_x("driver"), "y": car.seat("driver").lateral}),
    ):
        W = np.abs(ride.comfort.iso2631_weighting(Q_(f, "Hz"), w))
        psd = fc.response_psd(Q_(f, "Hz"), car, "C", V, out, **kw).magnitude
        num = np.sqrt(np.trapezoid(psd * W**2, f, axis=-1))
        r = fc.rms(car, "C", V, out, weighting=w, **kw).magnitude
        np.testing.assert_allclose(r, num, rtol=1e-8)


def test_seat_comfort_of_the_full_car_on_one_two_track_road():
    car = jaguar()
    V = Q_([50.0, 100.0], "km/h")
    s = ride.comfort.seat_comfort(car, "C", V, seat="driver", model="full")
    x, y = car.seat_x("driver"), car.seat("driver").lateral
    vert = fc.rms(car, "C", V, "acceleration", x=x, y=y, weighting="Wk")
    pitch = fc.rms(car, "C", V, "pitch_acceleration", weighting="We")
    roll = fc.rms(car, "C", V, "roll_acceleration", weighting="We")
    np.testing.assert_allclose(s.vertical.magnitude, vert.magnitude, rtol=1e-14)
    np.testing.assert_allclose(s.pitch.magnitude, pitch.magnitude, rtol=1e-14)
    np.testing.assert_allclose(s.roll.magnitude, roll.magnitude, rtol=1e-14)
    # ISO 2631-1 clause 8.2 (Table 1): 1.0 vertical, 0.40 m/rad pitch, 0.63 m/rad roll
    want = np.sqrt(vert.magnitude**2 + (0.40 * pitch.magnitude) ** 2 + (0.63 * roll.magnitude) ** 2)
    np.testing.assert_allclose(s.total.magnitude, want, rtol=1e-14)
    # the half-car default: vertical and pitch on identical tracks, higher than on two tracks
    half = ride.comfort.seat_comfort(car, "C", V, seat="driver")
    assert np.all(half.vertical.magnitude > s.vertical.magnitude)
    with pytest.raises(ParameterError, match="model"):
        ride.comfort.seat_comfort(car, "C", V, model="quarter")
    with pytest.raises(ParameterError, match="roll data"):
        ride.comfort.seat_comfort(
            car.replace(roll_inertia=None, roll_radius_of_gyration=None), "C", V, model="full"
        )


def test_weighted_rms_does_not_depend_on_the_butterworth_split(monkeypatch):
    """The split frequency f_c only moves work between the exact and the grid parts; with
    the ISO 2631-1 weightings cascaded each part must still add up to the same variance
    (a defect found by the sweeps' direct-call test: the mirror parts shared one filter)."""
    car = jaguar()
    V = Q_([60.0, 120.0], "km/h")
    ref = fc.rms(car, "D", V, "roll_acceleration", weighting="We").magnitude
    for ratio in (16.0, 64.0, 128.0):
        monkeypatch.setattr(fc, "_BUTTER_RATIO", ratio)
        got = fc.rms(car, "D", V, "roll_acceleration", weighting="We").magnitude
        np.testing.assert_allclose(got, ref, rtol=1e-9)
        one = fc.rms(car, "D", V[1:], "roll_acceleration", weighting="We").magnitude
        np.testing.assert_allclose(one, ref[1:], rtol=1e-9)


@pytest.mark.parametrize("weighting", [None, "We", "Wk"])
def test_filters_by_poles_and_residues_equal_the_cascaded_filters(monkeypatch, weighting):
    """The exact parts take the weighting and the Butterworth high-pass by their poles and
    residues on one decomposition of the 14-state model; the fallback (a weighting whose poles
    meet the Butterworth's) cascades them as states. Forced onto the fallback, every output of
    random array-valued cars agrees with the kernel route to 1e-9."""
    rng = np.random.default_rng(21)
    car = jaguar()
    cars = car.replace(
        **{
            "front.wheel_rate": car.front.wheel_rate * rng.uniform(0.7, 1.4, 6),
            "rear.damping": car.rear.damping * rng.uniform(0.6, 1.5, 6),
        }
    )
    V = Q_([40.0, 110.0], "km/h")
    outputs = ["roll_acceleration", "acceleration", "pitch_acceleration"]
    if weighting is None:
        outputs += ["roll", "travel_front_left", "tire_load_rear_right"]
    kernel = {o: fc.rms(cars, "C", V, o, weighting=weighting).magnitude for o in outputs}

    def refuse(weighting, fc_=None):
        if fc_ is not None:
            raise ride.errors.ParameterError("weight_kernel: the filter's poles must be distinct")
        return real(weighting)

    real = fc._kernel
    monkeypatch.setattr(fc, "_kernel", refuse)
    for o in outputs:
        cascaded = fc.rms(cars, "C", V, o, weighting=weighting).magnitude
        np.testing.assert_allclose(cascaded, kernel[o], rtol=1e-9, err_msg=o)


def test_body_points_are_crossed_with_the_speeds():
    """Arrays of x (or y) and of speeds give shape points + V, each value the scalar call's
    (they were paired when of equal length, a raw shape error otherwise), for the isotropic,
    a constant and a weighted case; points that do not broadcast with an array-valued vehicle
    are a ShapeError naming the argument."""
    car = jaguar()
    xs, Vs = [0.0, 0.5, 1.0], [10.0, 25.0]
    for kw in ({}, {"coherence": 0.5}, {"weighting": "Wk"}):
        got = fc.rms(car, "C", Q_(Vs, "m/s"), "acceleration", x=Q_(xs, "m"), **kw).magnitude
        assert got.shape == (3, 2)
        one = fc.rms(car, "C", Q_(Vs[1], "m/s"), "acceleration", x=Q_(xs[2], "m"), **kw)
        assert got[2, 1] == pytest.approx(float(one.magnitude), rel=1e-12)
    got = fc.rms(car, "C", Q_(Vs, "m/s"), "acceleration", y=Q_([0.0, 0.5, -0.5], "m"))
    assert got.shape == (3, 2)
    cars = car.replace(**{"front.damping": car.front.damping * np.array([0.8, 1.0, 1.2, 1.4])})
    for kw in ({"x": Q_(xs, "m")}, {"y": Q_([0.0, 0.5, -0.5], "m")}):
        with pytest.raises(ride.errors.ShapeError, match=f"argument '{next(iter(kw))}'"):
            fc.rms(cars, "C", Q_(Vs, "m/s"), "acceleration", **kw)
