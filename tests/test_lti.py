"""ride._lti against independent solvers (scipy.linalg, scipy.signal, quadrature)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import scipy.linalg as sla
import scipy.signal as ss
from scipy.integrate import quad

from ride import _lti
from ride.errors import ParameterError


def _random_stable(rng, n_sys, n, m):
    """Random damped second-order systems (positive definite M, C, K) as state spaces."""
    q = n // 2
    X = rng.normal(size=(n_sys, q, q))
    M = X @ np.swapaxes(X, -1, -2) + q * np.eye(q)
    Y = rng.normal(size=(n_sys, q, q))
    K = 10 * (Y @ np.swapaxes(Y, -1, -2) + q * np.eye(q))
    Z = rng.normal(size=(n_sys, q, q))
    C = 0.3 * (Z @ np.swapaxes(Z, -1, -2) + 0.5 * np.eye(q))
    F0 = rng.normal(size=(n_sys, q, m))
    F1 = 0.1 * rng.normal(size=(n_sys, q, m))
    return M, C, K, F0, F1


def test_second_order_matches_direct_solve():
    # H(s) = Sq.q(s) per input from (M s^2 + C s + K) q = (F0 + s F1) u, solved directly
    rng = np.random.default_rng(1)
    M, C, K, F0, F1 = _random_stable(rng, 50, 6, 2)
    A, B = _lti.second_order(M, C, K, F0, F1)
    Sq, Sv, Sa = rng.normal(size=(3, 50, 3))
    Su = rng.normal(size=(50, 2))
    c, d, e = _lti.second_order_output(M, C, K, F0, F1, Sq, Sv, Sa, Su)
    s = 1j * np.array([0.3, 2.0, 7.0])
    got = _lti.freqresp(A, B, c, d, s, e, combine=False)  # (50, 3, 2)
    Z = M[:, None] * s[None, :, None, None] ** 2 + C[:, None] * s[None, :, None, None] + K[:, None]
    q = np.linalg.solve(Z, F0[:, None] + s[None, :, None, None] * F1[:, None])  # (50, 3, q, m)
    want = np.einsum("bi,bsim->bsm", Sq + 0 * Sv, q)
    want = want + s[None, :, None] * np.einsum("bi,bsim->bsm", Sv, q)
    want = want + s[None, :, None] ** 2 * np.einsum("bi,bsim->bsm", Sa, q) + Su[:, None, :]
    np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12 * np.abs(want).max())


@pytest.mark.filterwarnings("ignore::scipy.signal.BadCoefficients")
def test_freqresp_matches_scipy_signal_and_delays():
    rng = np.random.default_rng(2)
    M, C, K, F0, _ = _random_stable(rng, 1, 4, 2)
    A, B = _lti.second_order(M[0], C[0], K[0], F0[0])
    c = rng.normal(size=4)
    w = np.linspace(0.1, 20, 40)
    tau = np.array([0.0, 0.37])
    got = _lti.freqresp(A, B, c, [0.0, 0.0], 1j * w, delays=tau)
    want = 0
    for i in range(2):
        _, h = ss.freqresp((A, B[:, i : i + 1], c[None, :], [[0.0]]), w)
        want = want + h * np.exp(-1j * w * tau[i])
    np.testing.assert_allclose(got, want, rtol=1e-9)


def test_lyapunov_and_cross_gramian_match_scipy():
    rng = np.random.default_rng(3)
    M, C, K, F0, _ = _random_stable(rng, 200, 8, 2)
    A, B = _lti.second_order(M, C, K, F0)
    X = _lti.lyapunov(A, B @ np.swapaxes(B, -1, -2))
    Xc = _lti.cross_gramian(A, B[..., :1], B[..., 1:])
    for k in range(200):  # the reference: one Bartels-Stewart solve per system
        ref = sla.solve_continuous_lyapunov(A[k], -B[k] @ B[k].T)
        np.testing.assert_allclose(X[k], ref, rtol=1e-8, atol=1e-10 * np.abs(ref).max())
        refc = sla.solve_sylvester(A[k], A[k].T, -B[k][:, :1] @ B[k][:, 1:].T)
        np.testing.assert_allclose(Xc[k], refc, rtol=1e-8, atol=1e-10 * np.abs(refc).max())


def test_unstable_gives_nan():
    assert np.isnan(_lti.lyapunov([[1.0]], [[1.0]])).all()
    assert np.isnan(_lti.white_velocity_variance([[0.5]], [[1.0]], [1.0], [-1.0], [0.0]))


def test_white_velocity_variance_with_delays_matches_quadrature():
    # y = sum_i H_i(s) e^{-s tau_i} u, |Y/V|^2 = |sum ...|^2 / w^2 integrated over w
    rng = np.random.default_rng(4)
    M, C, K, F0, _ = _random_stable(rng, 6, 4, 2)
    for k in range(6):
        A, B = _lti.second_order(M[k], C[k], K[k], F0[k])
        c = rng.normal(size=4)
        # choose d so that sum_i H_i(0) = 0 (finite variance) but each H_i(0) != 0
        H0 = -c @ np.linalg.solve(A, B)
        d = np.array([0.0, -(H0[0] + H0[1])])
        tau = np.array([0.0, 0.2 + k * 0.1])
        got = _lti.white_velocity_variance(A, B, c, d, tau)

        def integrand(w, A=A, B=B, c=c, d=d, tau=tau):
            h = _lti.freqresp(A, B, c, d, np.array([1j * w]), delays=tau)[0]
            return abs(h) ** 2 / w**2

        # int h^2 dt = (1/pi) int_0^inf |H(jw)/(jw)|^2 dw (Parseval)
        # the resonances split the range; above 1e6 rad/s |H|^2 -> sum d_i^2 (the cross terms
        # oscillate away), whose tail int_W^inf d^2 / w^2 = d^2 / W is added in closed form
        peaks = np.abs(np.linalg.eigvals(A))
        edges = np.unique(np.concatenate([[1e-9, 1e6], peaks * 0.9, peaks * 1.1, [30, 300, 1e4]]))
        ref = sum(quad(integrand, a, b, limit=800)[0] for a, b in itertools.pairwise(edges))
        ref = (ref + np.sum(d**2) / 1e6) / np.pi
        assert got == pytest.approx(ref, rel=1e-6)


def test_white_velocity_variance_infinite_cases():
    A, B = np.array([[-1.0]]), np.array([[1.0]])
    assert _lti.white_velocity_variance(A, B, [1.0], [0.0], [0.0]) == np.inf  # H(0) = 1
    assert _lti.white_velocity_variance(A, B, [1.0], [-1.0], [0.0], e=[1.0]) == np.inf


def test_h2_norm_matches_impulse_integral():
    rng = np.random.default_rng(5)
    M, C, K, F0, _ = _random_stable(rng, 1, 4, 1)
    A, B = _lti.second_order(M[0], C[0], K[0], F0[0])
    c = rng.normal(size=4)
    end = 40.0 / np.min(-np.linalg.eigvals(A).real)  # e^-80 of the slowest mode's energy left
    ref = quad(lambda t: float(c @ sla.expm(A * t) @ B[:, 0]) ** 2, 0, end, limit=2000)[0]
    assert float(_lti.h2_norm_squared(A, B, c)) == pytest.approx(ref, rel=1e-7)


def test_expm_matches_scipy():
    rng = np.random.default_rng(6)
    M = rng.normal(size=(100, 6, 6)) * rng.uniform(0.1, 30, size=(100, 1, 1))
    got = _lti.expm(M)
    for k in range(100):
        ref = sla.expm(M[k])
        np.testing.assert_allclose(got[k], ref, rtol=1e-9, atol=1e-11 * np.abs(ref).max())


@pytest.mark.parametrize("hold", ["zoh", "foh"])
def test_discretize_matches_lsim(hold):
    # lsim interpolates the input linearly (FOH): the FOH recursion must match it exactly;
    # ZOH is checked against scipy.signal.cont2discrete
    rng = np.random.default_rng(7)
    M, C, K, F0, _ = _random_stable(rng, 1, 4, 1)
    A, B = _lti.second_order(M[0], C[0], K[0], F0[0])
    dt = 0.01
    if hold == "zoh":
        Ad, Bd = _lti.discretize(A, B, dt, hold="zoh")
        ref = ss.cont2discrete((A, B, np.eye(4), np.zeros((4, 1))), dt, method="zoh")
        np.testing.assert_allclose(Ad, ref[0], rtol=1e-11, atol=1e-13)
        np.testing.assert_allclose(Bd, ref[1], rtol=1e-11, atol=1e-13)
        return
    Ad, B0, B1 = _lti.discretize(A, B, dt, hold="foh")
    t = np.arange(400) * dt
    u = np.sin(3 * t) + 0.3 * rng.normal(size=t.size)
    x = np.zeros(4)
    xs = [x]
    for k in range(t.size - 1):  # reference recursion, a test-only loop
        x = Ad @ x + B0[:, 0] * u[k] + B1[:, 0] * u[k + 1]
        xs.append(x)
    _, _, xref = ss.lsim((A, B, np.eye(4), np.zeros((4, 1))), u, t)
    np.testing.assert_allclose(np.array(xs), xref, atol=1e-9 * np.abs(xref).max())


def test_modes_match_eig_and_pair_overdamped():
    rng = np.random.default_rng(8)
    M, C, K, F0, _ = _random_stable(rng, 300, 6, 1)
    C[:20] *= 200  # some strongly over-damped systems
    A, _ = _lti.second_order(M, C, K, F0)
    m = _lti.modes(A, 3)
    for k in range(300):
        lam = np.linalg.eigvals(A[k])
        # the product over modes of (s^2 + 2 zeta wn s + wn^2) is the characteristic polynomial
        wn = 2 * np.pi * m.natural_frequency[k]
        zeta = m.damping_ratio[k]
        poly = np.array([1.0])
        for a, z in zip(wn, zeta):
            poly = np.polymul(poly, [1.0, 2 * z * a, a * a])
        np.testing.assert_allclose(np.sort_complex(np.roots(poly)), np.sort_complex(lam), rtol=1e-6)
    assert np.all(np.diff(m.natural_frequency, axis=-1) >= 0)


def test_tf2ss_and_cascade():
    A, B, c, d = _lti.tf2ss([2.0, 3.0, 1.0], [1.0, 4.0, 5.0])
    w = np.array([0.5, 3.0])
    _, h = ss.freqs([2.0, 3.0, 1.0], [1.0, 4.0, 5.0], w)
    got = _lti.freqresp(A, B, c, [float(d)], 1j * w)
    np.testing.assert_allclose(got, h, rtol=1e-12)
    A2, B2, c2, d2, _ = _lti.cascade([[-1.0]], [[1.0]], [1.0], [0.0], A, B, c, d)
    got2 = _lti.freqresp(A2, B2, c2, d2, 1j * w)
    np.testing.assert_allclose(got2, h / (1j * w + 1.0), rtol=1e-12)
    with pytest.raises(ParameterError):
        _lti.tf2ss([1.0, 2.0, 3.0], [1.0, 2.0])


def _random_poly(rng, n):
    """A stable real polynomial of degree n whose roots span four decades."""
    k = n // 2
    roots = list(-rng.uniform(0.05, 3, n - 2 * k) * 10 ** rng.uniform(-1, 3, n - 2 * k))
    for _ in range(k):
        wn, z = 10 ** rng.uniform(-0.5, 2.8), rng.uniform(0.05, 1)
        im = wn * np.sqrt(1 - z * z)
        roots += [complex(-z * wn, im), complex(-z * wn, -im)]
    return np.poly(roots).real * rng.uniform(0.1, 10)


def _random_rational(rng, top):
    """``(num, den)``: a strictly proper N / D of random order 1 to ``top - 1``."""
    n = int(rng.integers(1, top))
    den = _random_poly(rng, n)
    return rng.normal(size=int(rng.integers(1, n + 1))), den


def test_h2_rational_matches_the_modal_lyapunov_solution():
    """Astrom's Routh-table recursion against h2_norm_squared (modal Lyapunov) on random
    stable systems of order 1-12 whose poles span four decades (as a weighted quarter car's)."""
    from scipy import signal

    rng = np.random.default_rng(4)
    worst = 0.0
    for _ in range(300):
        num, den = _random_rational(rng, 13)
        A, B, C, _ = signal.tf2ss(num, den)
        want = _lti.h2_norm_squared(A, B, C[0])
        worst = max(worst, abs(float(_lti.h2_rational(num, den)) / want - 1))
    assert worst < 1e-9  # two exact methods: rounding of order-12 polynomials only
    batch = _lti.h2_rational(np.array([[1.0], [2.0]]), np.array([[1.0, 2.0], [1.0, 4.0]]))
    np.testing.assert_allclose(batch, [0.25, 0.5])
    assert np.isnan(_lti.h2_rational([1.0], [1.0, 0.0, 4.0]))  # undamped: not stable


@pytest.mark.parametrize("name", ["Wk", "We", "Wd", "Wc", "Wf", "Wj"])
def test_h2_weighted_matches_the_routh_table_of_the_cascade(name):
    """The positive-real part at the filter's poles (no cascade) against Astrom's recursion on
    the product polynomials N Wn / D Wd, for random stable N/D of order 1-8 and every ISO 2631-1
    weighting; batched, and along another axis."""
    from ride import comfort

    wn, wd = comfort.weighting_polynomials(name)
    kernel = _lti.weight_kernel(wn, wd)
    rng = np.random.default_rng(11)
    worst = 0.0
    for _ in range(120):
        num, den = _random_rational(rng, 9)
        want = float(_lti.h2_rational(np.polymul(num, wn), np.polymul(den, wd)))
        worst = max(worst, abs(float(_lti.h2_weighted(num, den, kernel)) / want - 1))
    assert worst < 1e-9
    dens = np.stack([_random_poly(rng, 4) for _ in range(5)])
    nums = rng.normal(size=(5, 3))
    batch = _lti.h2_weighted(nums.T, dens.T, kernel, axis=0)
    one = [float(_lti.h2_weighted(a, b, kernel)) for a, b in zip(nums, dens, strict=True)]
    np.testing.assert_allclose(batch, one, rtol=1e-13)


def test_h2_weighted_against_quadrature_and_its_stability_test():
    """Against quad of |N/D|^2 |W|^2, and NaN exactly where D has a root with Re >= 0 (the
    Hurwitz pivots), over random polynomials of degree 1-8 against numpy's roots."""
    kernel = _lti.weight_kernel([2.0, 0.0], [1.0, 3.0, 5.0])  # W = 2s / (s^2 + 3s + 5)
    num, den = [1.0, 2.0], [1.0, 1.5, 7.0, 2.0]

    def integrand(w):
        s = 1j * w
        return abs(np.polyval(num, s) / np.polyval(den, s) * kernel(s)) ** 2

    ref = 2 * quad(integrand, 0, np.inf, limit=500, epsabs=0, epsrel=1e-12)[0] / (2 * np.pi)
    assert float(_lti.h2_weighted(num, den, kernel)) == pytest.approx(ref, rel=1e-9)
    rng = np.random.default_rng(3)
    for n in range(1, 9):
        den = rng.normal(size=(400, n + 1))
        den[::2] = [_random_poly(rng, n) * rng.choice([-1.0, 1.0]) for _ in range(200)]
        got = _lti.h2_weighted(rng.normal(size=(400, n)), den, kernel)
        stable = np.array([np.all(np.roots(p).real < 0) for p in den])
        assert np.array_equal(np.isnan(got), ~stable)
        assert np.all(got[stable] > 0)


def test_weight_kernel_refuses_what_the_residue_sums_cannot_take():
    with pytest.raises(ParameterError, match="strictly proper"):
        _lti.weight_kernel([1.0, 0.0], [1.0, 1.0])
    with pytest.raises(ParameterError, match="distinct"):
        _lti.weight_kernel([1.0], [1.0, 2.0, 1.0])  # (s + 1)^2
    with pytest.raises(ParameterError, match="stable"):
        _lti.weight_kernel([1.0], [1.0, -1.0])
    k = _lti.weight_kernel([1.0, 0.0], [1.0, 3.0, 2.0])  # s / ((s + 1)(s + 2))
    np.testing.assert_allclose(np.sort(k.poles.real), [-2.0, -1.0])
    s = np.array([0.3 + 2j, -0.7j])
    back = np.sum(k.residues / (s[:, None] - k.poles), axis=-1)  # the partial fractions
    np.testing.assert_allclose(back, k(s), rtol=1e-13)


def test_weighted_white_velocity_variance_matches_the_cascade():
    """The filter's poles and residues in the modal sums against its states cascaded with the
    system (the exact route of round 2), with delays, steps (H_i(0) != 0) and a velocity
    feedthrough; and several outputs sharing one eigen-decomposition give the same numbers."""
    from ride import comfort

    rng = np.random.default_rng(8)
    M, C, K, F0, F1 = _random_stable(rng, 40, 4, 2)
    A, B = _lti.second_order(M, C, K, F0, F1)
    tau = np.broadcast_to([[0.0, 0.1], [0.0, 0.4], [0.3, 0.0]], (40, 3, 2))  # three "speeds"
    outs = []
    for name in ("Wk", "We"):
        wn, wd = comfort.weighting_polynomials(name)
        kernel = _lti.weight_kernel(wn, wd)
        Aw, Bw, cw, dw = comfort.weighting_state_space(name)
        c = rng.normal(size=(40, 4))
        d = rng.normal(size=(40, 2))
        e = rng.normal(size=(40, 2))
        Ac, Bc, cc, dc, ec = _lti.cascade(A, B, c, d, Aw, Bw, cw, dw, e)
        want = _lti.white_velocity_variance(Ac, Bc, cc, dc, tau, ec)
        got = _lti.white_velocity_variance(A, B, c, d, tau, e, weight=kernel)
        np.testing.assert_allclose(got, want, rtol=1e-8)
        outs.append(((c, d, e, kernel), got))
    both = _lti.white_velocity_variances(A, B, [o for o, _ in outs], tau)
    for x, (_, got) in zip(both, outs, strict=True):
        np.testing.assert_allclose(x, got, rtol=1e-13)
    with pytest.raises(ParameterError, match="W\\(0\\) = 0"):
        _lti.white_velocity_variance(A, B, c, d, tau, weight=_lti.weight_kernel([1.0], [1, 1]))


def test_h2_weighted_hands_cancelling_sums_to_the_routh_table(monkeypatch):
    """A system far faster than the filter (poles at 100-300 rad/s through Wf's 0.1-0.6 Hz):
    the residue terms cancel, the guard sends it to the cascade's Routh table, and the value
    is that table's; a slow system next to it keeps the residue route."""
    from ride import comfort

    kernel = _lti.weight_kernel(*comfort.weighting_polynomials("Wf"))
    fast = np.poly([-100.0, -150 + 200j, -150 - 200j, -300.0]).real
    slow = np.poly([-1.0, -0.5 + 2j, -0.5 - 2j, -3.0]).real
    num = np.array([[1.0, 2.0, 3.0], [1.0, 2.0, 3.0]])
    calls = []
    real = _lti._h2_cascade
    monkeypatch.setattr(_lti, "_h2_cascade", lambda *a: calls.append(int(np.sum(a[3]))) or real(*a))
    got = _lti.h2_weighted(num, np.stack([fast, slow]), kernel)
    assert calls == [1]  # only the fast one
    wn, wd = kernel.num, kernel.den
    want = [
        float(_lti.h2_rational(np.polymul(num[0], wn), np.polymul(p, wd))) for p in (fast, slow)
    ]
    np.testing.assert_allclose(got, want, rtol=1e-10)


def test_dense_variance_equals_the_modal_sums_where_both_hold():
    """The fallback for nearly coincident modes (Kronecker-solved Gramians, expm, the weighting
    cascaded from its poles and residues) against the modal sums on well-separated random
    systems: with delays, steps (H_i(0) != 0, sum 0) and, weighted, a velocity feedthrough."""
    from ride import comfort

    rng = np.random.default_rng(12)
    M, C, K, F0, F1 = _random_stable(rng, 12, 4, 2)
    A, B = _lti.second_order(M, C, K, F0, F1)
    c = rng.normal(size=(12, 4))
    H0 = -np.einsum("ka,kai->ki", c, np.linalg.solve(A, B))
    d = np.stack([np.zeros(12), -(H0[:, 0] + H0[:, 1])], axis=-1)  # sum_i H_i(0) = 0
    tau = np.broadcast_to([[0.0, 0.3], [0.2, 0.0]], (12, 2, 2))
    want = _lti.white_velocity_variance(A, B, c, d, tau)
    got = _lti._dense_variance(A, B, c, d, tau, None, None)
    np.testing.assert_allclose(got, want, rtol=1e-9)
    kernel = _lti.weight_kernel(*comfort.weighting_polynomials("Wk"))
    e = rng.normal(size=(12, 2))
    want = _lti.white_velocity_variance(A, B, c, d, tau, e, weight=kernel)
    got = _lti._dense_variance(A, B, c, d, tau, e, kernel)
    np.testing.assert_allclose(got, want, rtol=1e-9)


@pytest.mark.parametrize(
    ("gap", "rel"), [(0.0, 1e-10), (1e-9, 1e-10), (1e-6, 1e-10), (1e-3, 1e-8), (1e-2, 1e-10)]
)
def test_a_mode_on_a_weighting_pole(gap, rel):
    """A mode at (or next to) a pole of We: the modal sums alone lose ~1e-16 / gap^2 (at gap
    1e-6 they were 1e-3 off, at 0 they gave 0). Below _FILTER_SEPARATION (1e-4) the system is
    sent to the dense route; the variance equals the Routh table of the polynomials (which
    needs no roots) to 1e-10 there, and to the modal sums' own bound above it."""
    from ride import comfort

    wn, wd = comfort.weighting_polynomials("We")
    kernel = _lti.weight_kernel(wn, wd)
    q = kernel.poles[np.argmin(np.abs(np.abs(kernel.poles) - 2 * np.pi))]  # the 1 Hz pair
    lam = q * (1.0 + gap)
    w0, zeta = abs(lam), -lam.real / abs(lam)
    A = np.array([[0.0, 1.0], [-(w0**2), -2 * zeta * w0]])
    B, c, d = np.array([[0.0], [1.0]]), np.array([0.0, 1.0]), np.array([0.0])
    # the velocity through c (sI - A)^-1 B = s / D gives K = 1 / D: W / D
    got = float(_lti.white_velocity_variance(A, B, c, d, [0.0], weight=kernel))
    want = float(_lti.h2_rational(wn, np.polymul([1.0, 2 * zeta * w0, w0**2], wd)))
    assert got == pytest.approx(want, rel=rel)


@pytest.mark.parametrize(("excess", "rel"), [(0.0, 1e-10), (1e-12, 1e-10), (1e-6, 1e-9)])
def test_a_critically_damped_mode(excess, rel):
    """A double root (damping ratio 1 + excess): its two roots are ~sqrt(2 excess) apart, below
    _SEPARATION (1e-5) for the first two (the dense route, 1e-10 of the Routh table) and above
    it for the last (the modal sums, ~3e-16 / 8e-6 lost)."""
    zeta = 1.0 + excess
    A = np.array([[0.0, 1.0], [-36.0, -12.0 * zeta]])
    B, c, d = np.array([[0.0], [36.0]]), np.array([0.0, 1.0]), np.array([0.0])
    got = float(_lti.white_velocity_variance(A, B, c, d, [0.0]))
    want = float(_lti.h2_rational([36.0], [1.0, 12.0 * zeta, 36.0]))
    assert got == pytest.approx(want, rel=rel)


def test_unstable_systems_with_coinciding_modes_stay_nan():
    """The dense route is for stable systems only: an unstable one with a double mode (or a
    mode on a weighting pole) is NaN like any unstable one, never a variance."""
    from ride import comfort

    kernel = _lti.weight_kernel(*comfort.weighting_polynomials("Wk"))
    A = np.kron(np.eye(2), np.array([[0.0, 1.0], [-100.0, 2.0]]))  # two equal unstable DOFs
    B, c = np.array([[0.0], [100.0], [0.0], [100.0]]), np.array([-100.0, 2.0, -100.0, 2.0])
    d = -c @ np.linalg.solve(A, B)
    assert np.isnan(_lti.white_velocity_variance(A, B, c, d, [0.0]))
    assert np.isnan(_lti.white_velocity_variance(A, B, c, d, [0.0], weight=kernel))
    undamped = np.kron(np.eye(2), np.array([[0.0, 1.0], [-100.0, 0.0]]))
    assert np.isnan(_lti.white_velocity_variance(undamped, B, c, d, [0.0]))


def test_h2_weighted_broadcasts_num_and_den_of_different_batch_rank():
    """A 1-D numerator with a batch of denominators (and the reverse) is broadcast like numpy
    arrays, also where the cancellation guard sends some systems to the Routh table (the fast
    ones): the same as each pair alone."""
    from ride import comfort

    kernel = _lti.weight_kernel(*comfort.weighting_polynomials("Wk"))
    dens = np.stack([np.poly([-s, -2 * s + 3j * s, -2 * s - 3j * s]).real for s in (1, 3e3, 1e4)])
    one = [float(_lti.h2_weighted([1.0, 0.5, 2.0], p, kernel)) for p in dens]
    np.testing.assert_allclose(_lti.h2_weighted([1.0, 0.5, 2.0], dens, kernel), one, rtol=1e-12)
    nums = np.array([[1.0, 0.5, 2.0], [0.0, 1.0, 0.0]])
    both = _lti.h2_weighted(nums, dens[0], kernel)
    want = [float(_lti.h2_weighted(x, dens[0], kernel)) for x in nums]
    np.testing.assert_allclose(both, want, rtol=1e-12)
