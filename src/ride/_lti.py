"""The linear-systems toolkit every coupled model uses (private; no physics in it).

Everything here works on float64 numpy arrays with a leading batch shape ``...`` (one system per
vehicle, design or loading case) and the matrix axes last; nothing loops in Python over the batch,
frequencies or speeds. Units are the caller's business (SI magnitudes throughout the library).

The pieces:

- :func:`second_order`, :func:`second_order_output`: ``M q'' + C q' + K q = F0 u + F1 u'`` as a
  first-order state space whose input is the road *displacement* ``u`` only;
- :func:`eig`, :func:`modes`: batched eigen-solutions and damped modes;
- :func:`expm`: batched matrix exponential (Higham 2005);
- :func:`lyapunov`, :func:`cross_gramian`, :func:`h2_norm_squared`, :func:`h2_rational`,
  :func:`white_velocity_variance`, :func:`white_velocity_variances`: exact variances without a
  frequency grid; :func:`weight_kernel` and :func:`h2_weighted`: the same through a fixed
  filter (an ISO 2631-1 weighting) by its poles and residues, without cascading its states;
- :func:`freqresp`: frequency responses with input delays, chunked so memory stays bounded;
- :func:`tf2ss`, :func:`cascade`: rational filters (the ISO 2631-1 weightings) in series;
- :func:`discretize`: exact discretisation for sampled inputs (time domain).

References: Higham, N. J., "The scaling and squaring method for the matrix exponential
revisited", SIAM J. Matrix Anal. Appl. 26(4), 2005; Gantmacher, F. R., *The Theory of
Matrices*, vol. 2, Chelsea 1959, ch. XV (the Routh-Hurwitz criterion; Hurwitz minors);
Antoulas, A. C., *Approximation of Large-Scale Dynamical Systems*, SIAM 2005, ch. 4 (Gramians,
H2 norm); Franklin, Powell and Workman, *Digital Control of Dynamic Systems*, 3rd ed., 1998,
sec. 6.3 (zero- and first-order hold equivalents).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .errors import ParameterError

__all__ = [
    "Modes",
    "WeightKernel",
    "cascade",
    "cross_gramian",
    "discretize",
    "eig",
    "expm",
    "freqresp",
    "h2_norm_squared",
    "h2_rational",
    "h2_weighted",
    "lyapunov",
    "modes",
    "residues",
    "second_order",
    "second_order_output",
    "tf2ss",
    "weight_kernel",
    "white_velocity_variance",
    "white_velocity_variances",
]

_TWO_PI = 2.0 * np.pi
# frequency-response temporaries: at most this many complex numbers per chunk (~64 MB)
_CHUNK = 4_000_000
# Gramian variances: at most this many systems per block (the modal temporaries, a few complex
# n x n matrices per system, stay a few MB)
_BLOCK = 1024


def _mT(X):
    return np.swapaxes(X, -1, -2)


# --- second-order systems ----------------------------------------------------------------------
def _mass_inverse(M):
    """``M^-1`` (batched): the reciprocal diagonal when ``M`` is diagonal (every lumped-mass
    model here), else a batched inverse."""
    if not np.any(M * (1.0 - np.eye(M.shape[-1]))):  # no off-diagonal mass
        Minv = np.zeros_like(M)
        np.einsum("...ii->...i", Minv)[...] = 1.0 / np.einsum("...ii->...i", M)
        return Minv
    return np.linalg.inv(M)


def second_order(M, C, K, F0, F1=None):
    """State space of ``M q'' + C q' + K q = F0 u + F1 u'``.

    The state is ``x = [q, q' - M^-1 F1 u]``, so the input is the displacement ``u`` alone (a
    tire damper ``F1`` does not make the road *velocity* an input):
    ``x' = A x + B u`` with ``A = [[0, I], [-M^-1 K, -M^-1 C]]`` and
    ``B = [[M^-1 F1], [M^-1 (F0 - C M^-1 F1)]]``.

    Parameters
    ----------
    M, C, K : array (..., n, n)
    F0, F1 : array (..., n, m)

    Returns
    -------
    A : array (..., 2n, 2n)
    B : array (..., 2n, m)

    Examples
    --------
    >>> A, B = second_order([[2.0]], [[0.0]], [[8.0]], [[8.0]])
    >>> A.tolist(), B.tolist()
    ([[0.0, 1.0], [-4.0, -0.0]], [[0.0], [4.0]])
    """
    M, C, K, F0 = (np.asarray(a, dtype=float) for a in (M, C, K, F0))
    F1 = np.zeros_like(F0) if F1 is None else np.asarray(F1, dtype=float)
    n = M.shape[-1]
    Minv = _mass_inverse(M)
    G1 = Minv @ F1
    shape = np.broadcast_shapes(M.shape[:-2], C.shape[:-2], K.shape[:-2], F0.shape[:-2])
    A = np.zeros((*shape, 2 * n, 2 * n))
    A[..., :n, n:] = np.eye(n)
    A[..., n:, :n] = -Minv @ K
    A[..., n:, n:] = -Minv @ C
    m = F0.shape[-1]
    B = np.zeros((*np.broadcast_shapes(shape, F1.shape[:-2]), 2 * n, m))
    B[..., :n, :] = G1
    B[..., n:, :] = Minv @ (F0 - C @ G1)
    return A, B


def second_order_output(M, C, K, F0, F1, Sq, Sv, Sa, Su):
    """An output ``y = Sq.q + Sv.q' + Sa.q'' + Su.u`` on the state of :func:`second_order`.

    Returns ``(c, d, e)`` with ``y = c.x + d.u + e.u'``; ``e`` is nonzero only when the output
    sees the input velocity directly (an acceleration of a mass that a tire damper drives).

    Parameters
    ----------
    M, C, K, F0, F1 : as :func:`second_order` (``F1`` may be None)
    Sq, Sv, Sa : array (..., n)
    Su : array (..., m)

    Returns
    -------
    c : array (..., 2n); d, e : array (..., m)

    Examples
    --------
    >>> c, d, e = second_order_output([[2.0]], [[0.0]], [[8.0]], [[8.0]], None,
    ...                               [0.0], [0.0], [1.0], [0.0])   # the acceleration
    >>> c.tolist(), d.tolist(), e.tolist()
    ([-4.0, -0.0], [4.0], [0.0])
    """
    M, C, K, F0 = (np.asarray(a, dtype=float) for a in (M, C, K, F0))
    F1 = np.zeros_like(F0) if F1 is None else np.asarray(F1, dtype=float)
    Sq, Sv, Sa, Su = (np.asarray(a, dtype=float) for a in (Sq, Sv, Sa, Su))
    Minv = _mass_inverse(M)
    G1 = Minv @ F1
    # q'' = M^-1 (-K q - C q' + F0 u + F1 u'),  q' = x2 + G1 u
    acc_q = -Minv @ K
    acc_v = -Minv @ C
    acc_u = Minv @ (F0 - C @ G1)
    cq = Sq + np.einsum("...i,...ij->...j", Sa, acc_q)
    cv = Sv + np.einsum("...i,...ij->...j", Sa, acc_v)
    c = np.concatenate(np.broadcast_arrays(cq, cv), axis=-1)
    d = Su + np.einsum("...i,...ij->...j", Sv, G1) + np.einsum("...i,...ij->...j", Sa, acc_u)
    e = np.einsum("...i,...ij->...j", Sa, G1)
    return c, d, e


# --- eigen-solutions ---------------------------------------------------------------------------
def eig(A):
    """Batched eigen-decomposition ``A = V diag(lam) V^-1`` (complex).

    Examples
    --------
    >>> lam, V = eig([[0.0, 1.0], [-4.0, 0.0]])
    >>> sorted(lam.imag.round(12).tolist())
    [-2.0, 2.0]
    """
    A = np.asarray(A, dtype=float)
    if not np.all(np.isfinite(A)):
        raise ParameterError("the state matrix is not finite (a parameter is 0, inf or NaN)")
    lam, V = np.linalg.eig(A)
    return lam.astype(complex), V.astype(complex)


def residues(A, B, c, *, modal=None):
    """Poles and residues of ``c (sI - A)^-1 B``: ``lam`` (..., n) and ``r`` (..., n, m) with
    ``c (sI - A)^-1 B_i = sum_p r_pi / (s - lam_p)`` (one eigen-decomposition, :func:`eig`, or
    the caller's ``modal`` ``(lam, V)`` of it).

    Examples
    --------
    >>> lam, r = residues([[-2.0]], [[3.0]], [1.0])
    >>> lam.real.tolist(), r.real.tolist()
    ([-2.0], [[3.0]])
    """
    lam, V = eig(A) if modal is None else modal
    bh = np.linalg.solve(V, np.asarray(B, dtype=float))  # V^-1 B (batch broadcast)
    ch = np.einsum("...i,...ip->...p", np.asarray(c, dtype=float), V)
    return lam, ch[..., :, None] * bh


@dataclasses.dataclass(frozen=True)
class Modes:
    """Damped modes of a second-order system, ascending natural frequency (last axis).

    ``natural_frequency`` ``|lambda| / 2 pi`` [Hz], ``damped_frequency`` ``Im(lambda) / 2 pi``
    [Hz] (0 for an over-damped mode), ``damping_ratio`` ``-Re(lambda) / |lambda|`` (over-damped
    pair: ``-(l1 + l2) / (2 sqrt(l1 l2))``); ``eigenvalue`` the root with ``Im >= 0`` (the slower
    root of an over-damped pair); ``shape`` (..., n, n): column k is the displacement shape of
    mode k (the eigenvector of that root, largest component 1).
    """

    natural_frequency: np.ndarray
    damped_frequency: np.ndarray
    damping_ratio: np.ndarray
    eigenvalue: np.ndarray
    shape: np.ndarray


def modes(A, ndof):
    """Damped modes of the state matrix ``A`` (..., 2 ndof, 2 ndof) of :func:`second_order`.

    One mode per conjugate pair of eigenvalues; real eigenvalues (over-damped modes) pair up by
    ascending magnitude (the two smallest together, as for a quarter car's quartic).

    Examples
    --------
    >>> m = modes([[0.0, 1.0], [-4.0, -0.4]], 1)
    >>> print(m.natural_frequency.round(6) * 2 * np.pi, m.damping_ratio.round(6))
    [2.] [0.1]
    """
    A = np.asarray(A, dtype=float)
    lam, V = eig(A)
    n2 = A.shape[-1]
    if n2 != 2 * ndof:
        raise ParameterError(f"modes: a state of {n2} needs ndof = {n2 // 2}, got {ndof}")
    scale = np.max(np.abs(lam), axis=-1, keepdims=True)
    scale = np.where(scale > 0, scale, 1.0)
    real = np.abs(lam.imag) <= 1e-9 * scale
    # order: oscillatory roots with Im > 0 first (one per pair), then real roots by magnitude;
    # the Im < 0 partners last (dropped)
    key = np.where(real, 1.0, np.where(lam.imag > 0, 0.0, 2.0))
    order = np.lexsort((np.abs(lam), key), axis=-1)
    lam = np.take_along_axis(lam, order, axis=-1)
    V = np.take_along_axis(V, order[..., None, :], axis=-1)
    key = np.take_along_axis(key, order, axis=-1)
    n_osc = np.sum(key == 0.0, axis=-1, keepdims=True)
    # slot k < n_osc: oscillatory mode k; slot n_osc + j: the real pair (2j, 2j+1) after them
    k = np.arange(ndof)
    first = np.where(k < n_osc, k, n_osc + 2 * (k - n_osc))
    second = np.where(k < n_osc, k, first + 1)
    first = np.minimum(first, n2 - 1)
    second = np.minimum(second, n2 - 1)
    l1 = np.take_along_axis(lam, first, axis=-1)
    l2 = np.take_along_axis(lam, second, axis=-1)
    osc = k < n_osc
    wn = np.where(osc, np.abs(l1), np.sqrt(np.abs(l1.real * l2.real)))
    with np.errstate(invalid="ignore", divide="ignore"):
        zeta = np.where(osc, -l1.real / np.abs(l1), -(l1.real + l2.real) / (2.0 * wn))
    zeta = np.where(wn > 0, zeta, 1.0)
    wd = np.where(osc, np.abs(l1.imag), 0.0)
    vec = np.take_along_axis(V, first[..., None, :], axis=-1)[..., :ndof, :]
    big = np.take_along_axis(vec, np.argmax(np.abs(vec), axis=-2)[..., None, :], axis=-2)
    vec = vec / np.where(big == 0, 1.0, big)
    # ascending natural frequency
    o = np.argsort(wn, axis=-1, kind="stable")
    take = lambda x: np.take_along_axis(x, o, axis=-1)  # noqa: E731
    return Modes(
        natural_frequency=take(wn) / _TWO_PI,
        damped_frequency=take(wd) / _TWO_PI,
        damping_ratio=np.maximum(take(zeta), 0.0),
        eigenvalue=take(l1),
        shape=np.take_along_axis(vec, o[..., None, :], axis=-1),
    )


# --- matrix exponential ------------------------------------------------------------------------
# [13/13] Pade coefficients and the largest 1-norm for which the approximant is accurate to
# double precision (Higham 2005, Table 2.3 and Eq 2.2)
_PADE13 = (
    64764752532480000.0,
    32382376266240000.0,
    7771770303897600.0,
    1187353796428800.0,
    129060195264000.0,
    10559470521600.0,
    670442572800.0,
    33522128640.0,
    1323241920.0,
    40840800.0,
    960960.0,
    16380.0,
    182.0,
    1.0,
)
_THETA13 = 5.371920351148152


def expm(M):
    """Matrix exponential of stacked square matrices ``M`` (..., n, n), numpy only.

    Scaling and squaring with the [13/13] Pade approximant (Higham 2005): each matrix is scaled
    by its own ``2^-s`` so that its 1-norm is at most ``theta_13``, the approximant is one
    batched solve, and the result is squared ``s`` times (a loop over squarings, at most a few
    dozen, never over matrices). Keeps ``import scipy`` out of the report path.
    ``scipy.linalg.expm`` uses the later Al-Mohy & Higham (2009) variant, which avoids the
    overscaling of the 2005 choice of ``s`` for highly non-normal matrices (e.g.
    ``[[1, 1e10], [0, -1]]``: 2e-7 relative error here, none there); the damped vehicle models
    (eigenvector condition ~10) lose nothing (within 3e-12 of scipy for ``A t`` to ``t = 300 s``).

    Examples
    --------
    >>> float(expm([[np.log(2.0)]])[0, 0])
    2.0
    """
    M = np.asarray(M, dtype=float)
    norm = np.max(np.sum(np.abs(M), axis=-2), axis=-1)
    if not np.all(np.isfinite(norm)):
        raise ParameterError("the state matrix is not finite (a parameter is 0, inf or NaN)")
    with np.errstate(divide="ignore"):
        s = np.ceil(np.log2(norm / _THETA13))
    s = np.where(norm > _THETA13, s, 0.0).astype(np.int64)
    X = M * np.ldexp(1.0, -s)[..., None, None]
    b = _PADE13
    eye = np.eye(M.shape[-1])
    X2 = X @ X
    X4 = X2 @ X2
    X6 = X4 @ X2
    U = X @ (
        X6 @ (b[13] * X6 + b[11] * X4 + b[9] * X2) + b[7] * X6 + b[5] * X4 + b[3] * X2 + b[1] * eye
    )
    V = X6 @ (b[12] * X6 + b[10] * X4 + b[8] * X2) + b[6] * X6 + b[4] * X4 + b[2] * X2 + b[0] * eye
    R = np.linalg.solve(V - U, V + U)
    for k in range(int(np.max(s, initial=0))):
        R = np.where((s > k)[..., None, None], R @ R, R)
    return R


# --- Gramians and variances --------------------------------------------------------------------
def _stable(lam):
    """Whether every eigenvalue lies in the open left half-plane (to 1e-12 of the largest)."""
    scale = np.max(np.abs(lam), axis=-1)
    return np.max(lam.real, axis=-1) < -1e-12 * scale


def cross_gramian(A, B1, B2):
    """``X`` with ``A X + X A^T + B1 B2^T = 0``: ``X = int_0^inf e^{At} B1 B2^T e^{A^T t} dt``.

    Batched, through the eigen-decomposition ``A = V L V^-1`` (the "diagonalise A once per
    vehicle" route): ``X = V Y V^H``, ``Y_pq = -(V^-1 B1 B2^T V^-H)_pq / (l_p + conj(l_q))``
    (Antoulas 2005, sec. 6.1). Needs a stable, diagonalisable ``A``; NaN where unstable.

    Examples
    --------
    >>> A = np.array([[-1.0, 0.0], [0.0, -2.0]])
    >>> cross_gramian(A, [[1.0], [1.0]], [[1.0], [1.0]]).round(6).tolist()
    [[0.5, 0.333333], [0.333333, 0.25]]
    """
    A = np.asarray(A, dtype=float)
    lam, V = eig(A)
    W = np.linalg.inv(V)
    b1 = W @ np.asarray(B1, dtype=float)
    b2 = W @ np.asarray(B2, dtype=float)
    Q = b1 @ np.conj(_mT(b2))
    Y = -Q / (lam[..., :, None] + np.conj(lam[..., None, :]))
    X = (V @ Y @ np.conj(_mT(V))).real
    return np.where(_stable(lam)[..., None, None], X, np.nan)


def lyapunov(A, Q):
    """``X`` with ``A X + X A^T + Q = 0`` (batched; see :func:`cross_gramian`).

    Examples
    --------
    >>> float(lyapunov([[-2.0]], [[1.0]])[0, 0])
    0.25
    """
    A = np.asarray(A, dtype=float)
    lam, V = eig(A)
    W = np.linalg.inv(V)
    Qh = W @ np.asarray(Q, dtype=float) @ np.conj(_mT(W))
    Y = -Qh / (lam[..., :, None] + np.conj(lam[..., None, :]))
    X = (V @ Y @ np.conj(_mT(V))).real
    return np.where(_stable(lam)[..., None, None], X, np.nan)


def h2_norm_squared(A, B, c):
    """``||c (sI - A)^-1 B||_2^2 = int_0^inf |c e^{At} B|^2 dt`` (sum over the inputs).

    Examples
    --------
    >>> float(h2_norm_squared([[-2.0]], [[1.0]], [1.0]))   # 1/(s+2): 1/4
    0.25
    """
    B = np.asarray(B, dtype=float)
    c = np.asarray(c, dtype=float)
    X = lyapunov(A, B @ _mT(B))
    return np.einsum("...i,...ij,...j->...", c, X, c)


def h2_rational(num, den, *, axis=-1):
    """``(1/2 pi) int |N(jw) / D(jw)|^2 dw`` of a stable, strictly proper rational function,
    batched over the coefficient arrays, without roots or eigenvalues.

    The Routh-table recursion of Astrom (*Introduction to Stochastic Control Theory*, Academic
    Press 1970, ch. 5, the integrals ``I_n``): with ``D_k = a_0 s^k + a_1 s^{k-1} + ...`` and
    ``N_k = b_1 s^{k-1} + ...``, ``alpha_k = a_0 / a_1``, ``beta_k = b_1 / a_1``, the integral is
    ``sum_k beta_k^2 / (2 alpha_k)``; ``D_{k-1}`` keeps the even-indexed coefficients of
    ``D_k`` shifted and removes ``alpha_k`` times the next one from the odd-indexed ones, and
    ``N_{k-1}`` removes ``beta_k`` times them likewise. ``O(n^2)`` array operations for any
    batch, so a weighted quarter car (order 12) costs a fraction of a microsecond per car.
    Frequencies are scaled by ``w0 = (a_n / a_0)^(1/n)`` first (the geometric mean of the root
    magnitudes) so the coefficients stay in range. NaN where ``D`` is not stable (a nonpositive
    ``alpha_k``: the Routh test).

    Parameters
    ----------
    num : array (..., <= n): descending coefficients of ``N`` (degree < n)
    den : array (..., n + 1): descending coefficients of ``D``
    axis : int: the coefficient axis of both (default the last)

    Examples
    --------
    >>> float(h2_rational([1.0], [1.0, 2.0]))   # 1/(s+2): 1/4
    0.25
    >>> round(float(h2_rational([1.0], [1.0, 4.0, 6.0, 4.0, 1.0])), 12)   # 1/(s+1)^4: 5/32
    0.15625
    """
    den = np.moveaxis(np.asarray(den, dtype=float), axis, -1)
    num = np.moveaxis(np.asarray(num, dtype=float), axis, -1)
    n = den.shape[-1] - 1
    if num.shape[-1] > n:
        raise ParameterError("h2_rational: the rational function must be strictly proper")
    shape = np.broadcast_shapes(den.shape[:-1], num.shape[:-1])
    # coefficients first (each row one power, contiguous over the batch), two zero rows after
    a = np.zeros((n + 3, *shape))
    a[: n + 1] = np.moveaxis(np.broadcast_to(den, (*shape, n + 1)), -1, 0)
    b = np.zeros((n + 2, *shape))
    b[n - num.shape[-1] : n] = np.moveaxis(np.broadcast_to(num, (*shape, num.shape[-1])), -1, 0)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        w0 = np.abs(a[n] / a[0]) ** (1.0 / n)
        w0 = np.where(np.isfinite(w0) & (w0 > 0), w0, 1.0)
        # D(w0 x) / a_0 w0^n and N(w0 x) / a_0 w0^n: monic, constant term of size 1
        scale = np.empty((n + 1, *shape))
        scale[0] = 1.0 / a[0]
        inv = 1.0 / w0
        for i in range(1, n + 1):  # w0^-i / a_0, over the order
            scale[i] = scale[i - 1] * inv
        a[: n + 1] *= scale
        b[:n] *= scale[1:]
        total = np.zeros(shape)
        stable = np.ones(shape, dtype=bool)
        for k in range(n, 0, -1):  # the Routh table: over the order, not the data
            alpha = a[0] / a[1]
            beta = b[0] / a[1]
            stable &= alpha > 0
            total += beta * beta / (2.0 * alpha)
            # in place on views: D_{k-1}[i] = D_k[i+1] (- alpha D_k[i+2] for odd i), N likewise;
            # the even rows that are subtracted are not changed in this step
            a, b = a[1:], b[1:]
            a[1:k:2] -= alpha * a[2 : k + 1 : 2]
            b[1 : k - 1 : 2] -= beta * a[2:k:2]
        # w = w0 x: N(jw) / D(jw) = N~(jx) / D~(jx), dw = w0 dx
        out = total * w0
    return np.where(stable, out, np.nan)


@dataclasses.dataclass(frozen=True)
class WeightKernel:
    """A fixed, stable, strictly proper filter ``W = num / den`` with distinct poles, as the
    exact variances need it: ``poles`` ``q_m`` and ``residues`` ``rho_m`` (``W(s) = sum_m
    rho_m / (s - q_m)``); for :func:`h2_weighted` the ``points`` ``-q_m`` (one of each
    conjugate pair) and ``weights`` ``2 rho_m W(-q_m)`` (doubled for a pair). Made by
    :func:`weight_kernel`."""

    num: np.ndarray
    den: np.ndarray
    poles: np.ndarray
    residues: np.ndarray
    points: np.ndarray
    weights: np.ndarray

    def __call__(self, s):
        """``W(s)`` at complex ``s`` (any shape)."""
        return np.polyval(self.num, s) / np.polyval(self.den, s)

    def state_space(self, *, per_s=False):
        """``(A, B, c, d)``: ``W`` realised from its poles and residues, for cascading: a real
        pole ``q`` as ``x' = q x + u``, ``y = rho x``; a pair ``sigma +- j omega`` as the block
        ``[[sigma, omega], [-omega, sigma]]``, input ``[1, 0]``, output ``2 [Re rho, Im rho]``
        (well scaled, unlike the companion form of the product polynomial). ``per_s``:
        ``W(s) / s`` instead (residues ``rho / q``; needs ``W(0) = 0``)."""
        blocks, cs = [], []
        residues = self.residues / self.poles if per_s else self.residues
        for q, rho in zip(self.poles, residues, strict=True):  # over the filter's poles
            if q.imag == 0.0:
                blocks.append(np.array([[q.real]]))
                cs.append([rho.real])
            elif q.imag > 0.0:
                blocks.append(np.array([[q.real, q.imag], [-q.imag, q.real]]))
                cs.append([2.0 * rho.real, 2.0 * rho.imag])
        n = sum(b.shape[0] for b in blocks)
        A = np.zeros((n, n))
        B = np.zeros((n, 1))
        i = 0
        for blk in blocks:
            A[i : i + blk.shape[0], i : i + blk.shape[0]] = blk
            B[i, 0] = 1.0
            i += blk.shape[0]
        return A, B, np.concatenate(cs), np.float64(0.0)


def weight_kernel(num, den):
    """The :class:`WeightKernel` of the filter ``W = num / den`` (descending coefficients).

    Its poles must be distinct (each section of an ISO 2631-1 weighting has its own) and in
    the left half-plane, and ``W`` strictly proper; otherwise a ParameterError.

    >>> k = weight_kernel([1.0], [1.0, 1.0])      # 1/(s+1): one real pole
    >>> k.points.real.tolist(), k.weights.real.tolist()
    ([1.0], [1.0])
    """
    num = np.trim_zeros(np.atleast_1d(np.asarray(num, dtype=float)), "f")
    den = np.trim_zeros(np.atleast_1d(np.asarray(den, dtype=float)), "f")
    if num.size >= den.size:
        raise ParameterError("weight_kernel: the filter must be strictly proper")
    q = np.roots(den)
    gap = np.abs(q[:, None] - q[None, :])[~np.eye(q.size, dtype=bool)]
    if q.size > 1 and np.min(gap) <= 1e-6 * np.max(np.abs(q)):
        raise ParameterError("weight_kernel: the filter's poles must be distinct")
    if np.any(q.real >= 0):
        raise ParameterError("weight_kernel: the filter must be stable")
    real = np.abs(q.imag) <= 1e-12 * np.abs(q)
    q = np.where(real, q.real, q)
    rho = np.polyval(num, q) / np.polyval(np.polyder(den), q)
    kappa = 2.0 * rho * np.polyval(num, -q) / np.polyval(den, -q)
    keep = (q.imag > 0) | real  # one of each pair: the other gives the conjugate term
    return WeightKernel(
        num=num,
        den=den,
        poles=q,
        residues=rho,
        points=-q[keep],
        weights=np.where(real[keep], 1.0, 2.0) * kappa[keep],
    )


def h2_weighted(num, den, kernel, *, axis=-1):
    """``(1/2 pi) int |N(jw) / D(jw)|^2 |W(jw)|^2 dw`` of a stable, strictly proper ``N / D``
    through the fixed filter ``W`` of ``kernel`` (:func:`weight_kernel`), batched, without the
    roots of ``D`` and without a Routh table of the cascade.

    With ``H = N / D``, split ``H(s) H(-s) = Z(s) + Z(-s)`` with ``Z = N_Z / D`` (the
    positive-real part: ``N_Z(s) D(-s) + N_Z(-s) D(s) = N(s) N(-s)``, ``n`` linear equations in
    the coefficients of ``N_Z`` whose matrix is the Hurwitz matrix of ``D``, solved without
    pivoting: its pivots are nonzero when ``D`` is stable). By symmetry the integral is twice
    ``(1/2 pi j) int Z(s) W(s) W(-s) ds`` along the imaginary axis; ``Z W`` has its poles in the
    left half-plane and ``W(-s)`` at ``-q_m``, so closing the path to the right gives
    ``sum_m 2 rho_m W(-q_m) Z(-q_m)`` (``rho_m`` the residues of ``W``): the cost is the
    ``n x n`` system and ``Z`` at the filter's few poles, not an ``(n + order of W)``-order
    Routh table. NaN where ``D`` is not stable (the Routh test of ``D``).

    Parameters
    ----------
    num : array: coefficients of ``N``, descending along ``axis`` (degree < n)
    den : array: coefficients of ``D``, descending along ``axis`` (degree n)
    kernel : WeightKernel

    Examples
    --------
    >>> k = weight_kernel([1.0], [1.0, 1.0])              # W = 1/(s+1)
    >>> float(h2_weighted([1.0], [1.0, 1.0], k))          # 1/(s+1)^2: 1/4
    0.25
    >>> round(float(h2_rational([1.0], [1.0, 3.0, 3.0, 1.0])), 12)   # 1/(s+1)^3: 3/16
    0.1875
    """
    den = np.moveaxis(np.asarray(den, dtype=float), axis, 0)
    num = np.moveaxis(np.asarray(num, dtype=float), axis, 0)
    n, m = den.shape[0] - 1, num.shape[0]
    if m > n:
        raise ParameterError("h2_weighted: the rational function must be strictly proper")
    shape = np.broadcast_shapes(den.shape[1:], num.shape[1:])
    d = [np.broadcast_to(den[n - i], shape) for i in range(n + 1)]  # ascending d_i
    b = [num[m - 1 - i] for i in range(m)]  # ascending b_i (b_i = 0 for i >= m)
    # the equations, one per power s^{2k}: sum_i M[k, i] z_i = r_k with M[k, i] = (-1)^i d_{2k-i}
    # (N_Z(s) D(-s) + N_Z(-s) D(s) over 2) and r_k that coefficient of N(s) N(-s) / 2; only the
    # structural nonzeros are kept (M is banded: i in [2k - n, 2k])
    M = {}
    for k in range(n):  # over the order, not the data
        for i in range(max(0, 2 * k - n), min(n, 2 * k + 1)):
            M[k, i] = -d[2 * k - i] if i % 2 else d[2 * k - i]
    r = [np.zeros(shape) for _ in range(n)]
    for i in range(m):  # i <= j, i + j even: (-1)^j b_i b_j, counted twice when i < j
        for j in range(i, m, 2):
            coef = (0.5 if i == j else 1.0) * (-1.0) ** j
            r[(i + j) // 2] = r[(i + j) // 2] + coef * (b[i] * b[j])
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for p in range(n - 1):  # Gaussian elimination without pivoting, on the nonzeros only
            cols = [q for q in range(p + 1, n) if (p, q) in M]
            for k in [k for k in range(p + 1, n) if (k, p) in M]:
                f = M.pop((k, p)) / M[p, p]
                for q in cols:
                    M[k, q] = M[k, q] - f * M[p, q] if (k, q) in M else -f * M[p, q]
                r[k] = r[k] - f * r[p]
        z = np.empty((n, *shape))
        for p in range(n - 1, -1, -1):  # back substitution
            acc = r[p]
            for q in range(p + 1, n):
                if (p, q) in M:
                    acc = acc - M[p, q] * z[q]
            np.divide(acc, M[p, p], out=z[p, ...])
        # D is stable iff its Hurwitz minors are positive; the leading minors of M are d_0 times
        # those of the reversed D, so the pivots M[k, k] (-1)^k / d_0 and d_n / d_0 are all > 0
        stable = d[0] != 0
        for k in range(1, n):
            stable &= (-1) ** k * M[k, k] * d[0] > 0
        stable &= d[n] * d[0] > 0
        x = kernel.points
        powers = x[:, None] ** np.arange(n + 1)  # x_m^i, ascending
        vz = kernel.weights[:, None] * powers[:, :n]  # w_m x_m^i
        vd = powers[:, ::-1]  # descending, as den is
        real = lambda v: np.ascontiguousarray(v.real)  # noqa: E731 (BLAS wants contiguous)
        imag = lambda v: np.ascontiguousarray(v.imag)  # noqa: E731
        Z = z.reshape(n, -1)
        Dm = _coefficients_first(den, shape).reshape(n + 1, -1)
        wr, wi = real(vz) @ Z, imag(vz) @ Z  # w_m N_Z(x_m): (points, batch)
        dr, di = real(vd) @ Dm, imag(vd) @ Dm  # D(x_m)
        # Re(w N_Z / D) = Re(w N_Z conj(D)) / |D|^2, in place
        wr *= dr
        wi *= di
        wr += wi
        dr *= dr
        di *= di
        dr += di
        wr /= dr
        total = np.sum(wr, axis=0)
        # the terms cancel when Z is nearly a polynomial over the filter's band (the system far
        # faster than the filter): there the Routh table of the cascade takes over
        lost = np.sum(np.abs(wr), axis=0) > _CANCEL * np.abs(total)
        total = total.reshape(shape)
        lost = lost.reshape(shape) & stable
    if np.any(lost):  # the few such systems, by the cascade's Routh table
        total[lost] = _h2_cascade(num, den, kernel, lost, shape)
    return np.where(stable, total, np.nan)


#: h2_weighted's terms may cancel to this factor (their rounding, ~1e-13, times it) before the Routh
#: table of the cascade is used instead
_CANCEL = 1e3


def _h2_cascade(num, den, kernel, mask, shape):
    """:func:`h2_rational` of ``N Wn / D Wd`` for the systems where ``mask`` (coefficients
    first, descending)."""
    pick = lambda x: _coefficients_first(x, shape)[:, mask]  # noqa: E731
    return h2_rational(_times(pick(num), kernel.num), _times(pick(den), kernel.den), axis=0)


def _coefficients_first(x, shape):
    """Coefficients ``x`` (k, *batch) broadcast to (k, *shape), the batch axes aligned on the
    right (as numpy aligns them) after the leading coefficient axis."""
    lead = (1,) * (len(shape) - (x.ndim - 1))
    return np.broadcast_to(np.reshape(x, (x.shape[0], *lead, *x.shape[1:])), (x.shape[0], *shape))


def _times(p, q):
    """The polynomials ``p`` (coefficients first, (len, k)) times the fixed ``q``, both
    descending: one product with the convolution matrix of ``q``."""
    T = np.zeros((len(p) + len(q) - 1, len(p)))
    for j, qj in enumerate(q):  # over q's few coefficients
        T[j : j + len(p)] += qj * np.eye(len(p))
    return T @ p


def white_velocity_variance(A, B, c, d, delays, e=None, *, weight=None):
    """Exact ``int h(t)^2 dt`` for an output driven by one white road velocity at every input.

    Input ``i`` sees the road displacement ``u_i(t) = u(t - tau_i)``; the road velocity ``u'`` is
    white. With ``H_i(s) = c (sI - A)^-1 B_i + d_i`` the response to the displacement,
    the response to the velocity is ``H_i(s)/s = G_i(s) + H_i(0)/s`` with the stable, strictly
    proper ``G_i(s) = c A^-1 (sI - A)^-1 B_i`` (because ``(sI - A)^-1 + A^-1 = s (sI - A)^-1
    A^-1``). So ``h(t) = sum_i [g_i(t - tau_i) + H_i(0) step(t - tau_i)]`` and

    - ``int g_i(t - tau_i) g_j(t - tau_j) dt = c_g e^{A (tau_j - tau_i)} X_ij c_g^T`` for
      ``tau_j >= tau_i``, ``X_ij`` the cross-Gramian of ``B_i``, ``B_j`` (no frequency grid);
    - the steps have finite energy only if ``sum_i H_i(0) = 0`` (else ``inf``: the output
      follows the road's unbounded long waves); then they contribute
      ``-sum_kl H_k(0) H_l(0) max(tau_k, tau_l)`` and, with the ``g_i``,
      ``2 sum_ik H_k(0) int_{max(0, tau_k - tau_i)}^inf g_i``.

    The variance on a road of one-sided velocity PSD ``S_v`` is ``S_v / 2`` times the result.
    All sums are evaluated in the modal basis of ``A`` (one eigen-decomposition per system).

    With ``weight`` (a :class:`WeightKernel`, e.g. an ISO 2631-1 weighting, ``W(0) = 0``) the
    output is filtered by ``W`` first, without cascading its states: with
    ``K_i(s) = G_i(s) + H_i(0)/s + e_i`` (the response to the road velocity),
    ``int (W k_i)(t + D) (W k_j)(t) dt`` (``D = tau_j - tau_i >= 0``: input ``j`` arrives ``D``
    later) is the sum of the residues
    of ``W(s) K_i(s) W(-s) K_j(-s) e^{sD}`` in the left half-plane: at the modes ``lambda_p``,
    ``a_pi W(lambda_p) W(-lambda_p) K_j(-lambda_p) e^{lambda_p D}``, and at the filter's poles
    ``q_m``, ``rho_m K_i(q_m) W(-q_m) K_j(-q_m) e^{q_m D}`` (``W(0) = 0`` removes the pole of
    the steps at 0, so every such output is finite). The eigen-problem is the model's
    (``n`` states), not the cascade's (``n`` + the filter's order).

    Parameters
    ----------
    A : array (..., n, n), stable
    B : array (..., n, m)
    c : array (..., n); d : array (..., m)
    delays : array (..., [extra axes], m): ``tau_i`` in s; the extra axes (e.g. speeds) after the
        batch shape of ``A`` are kept in the result
    e : array (..., m), optional: feedthrough of the input velocity (nonzero gives ``inf``
        unweighted)
    weight : WeightKernel, optional: the output filtered by it (see above)

    Returns
    -------
    array: batch shape + the extra axes of ``delays``; ``inf`` where infinite, NaN where ``A``
    is unstable.

    Examples
    --------
    >>> # x' = -x + u, y = x: H = 1/(s+1), H(0) = 1 alone -> infinite; y = x - u: H(0) = 0
    >>> white_velocity_variance([[-1.0]], [[1.0]], [1.0], [0.0], [0.0]).tolist()
    inf
    >>> float(white_velocity_variance([[-1.0]], [[1.0]], [1.0], [-1.0], [0.0]))  # -1/(s+1)
    0.5
    """
    return white_velocity_variances(A, B, [(c, d, e, weight)], delays)[0]


def white_velocity_variances(A, B, outputs, delays, *, modal=None):
    """:func:`white_velocity_variance` of several outputs of one system: ``outputs`` a sequence
    of ``(c, d, e, weight)`` or ``(c, d, e, weight, gains)`` (``e``, ``weight`` may be None;
    ``gains`` (m,) multiply the inputs, i.e. the columns of ``B`` and of ``d``, ``e``); one
    eigen-decomposition of ``A`` serves them all, or ``modal`` ``(lam, V)`` of :func:`eig`
    given by a caller that needs it too. Returns a list, one array per output.

    >>> A, B = [[-1.0]], [[1.0]]
    >>> [float(x) for x in white_velocity_variances(A, B, [([1.0], [-1.0], None, None)] * 2, [0.0])]
    [0.5, 0.5]
    """
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float)
    outs = []
    for c, d, e, w, *g in outputs:
        g = np.asarray(g[0], dtype=float) if g else 1.0
        e = None if e is None else np.asarray(e, dtype=float) * g
        outs.append((np.asarray(c, dtype=float), np.asarray(d, dtype=float) * g, e, w, g))
    tau = np.asarray(delays, dtype=float)
    batch = np.broadcast_shapes(
        A.shape[:-2],
        B.shape[:-2],
        *(c.shape[:-1] for c, *_ in outs),
        *(d.shape[:-1] for _, d, *_ in outs),
    )
    count = int(np.prod(batch, dtype=np.int64))
    n, m = A.shape[-1], B.shape[-1]
    if tau.ndim - 1 < len(batch):
        tau = np.broadcast_to(tau, (*batch, tau.shape[-1]))
    extra = tau.shape[len(batch) : -1]
    flat = lambda x, tail: np.broadcast_to(x, (*batch, *tail)).reshape(count, *tail)  # noqa: E731
    Af, Bf = flat(A, (n, n)), flat(B, (n, m))
    if modal is not None:
        lam_f, V_f = flat(modal[0], (n,)), flat(modal[1], (n, n))
    tf = np.broadcast_to(tau, (*batch, *extra, m)).reshape(count, *extra, m)
    flats = [
        (flat(c, (n,)), flat(d, (m,)), None if e is None else flat(e, (m,)), w, g)
        for c, d, e, w, g in outs
    ]
    result = np.empty((len(outs), count, *extra))
    for j in range(0, count, _BLOCK):  # blocks of systems: the modal temporaries stay bounded
        s = slice(j, j + _BLOCK)
        lam, V = eig(Af[s]) if modal is None else (lam_f[s], V_f[s])  # once for every output
        bh = np.linalg.solve(V, Bf[s])
        # modes (or a mode and a filter pole) that nearly coincide: the modal sums lose
        # ~1e-16 / separation^2; those few systems are solved without the modes
        close = _close_poles(lam) & _stable(lam)  # unstable ones stay NaN
        try:  # A^-1 B; a singular A (a free mode, unstable: NaN below) keeps the modal sums
            static = np.linalg.solve(Af[s], Bf[s])
        except np.linalg.LinAlgError:
            static = None
        for i, (c, d, e, w, g) in enumerate(flats):  # over the outputs
            r = np.einsum("...i,...ip->...p", c[s], V)[..., :, None] * (bh * g)
            # H_i(0) = d_i - c A^-1 B_i by a solve: the modal sum of the r / lam loses it to
            # rounding when a mode is very slow (a false inf for a heavily damped car)
            H0 = None if static is None else d[s] - np.einsum("...a,...ai->...i", c[s], static) * g
            out = _white_variance(lam, r, d[s], tf[s], None if e is None else e[s], w, H0)
            near = close if w is None else close | (_close_poles(lam, w.poles) & _stable(lam))
            if np.any(near):
                k = np.flatnonzero(near) + j
                out[near] = _dense_variance(
                    Af[k], Bf[k] * g, c[k], d[k], tf[k], None if e is None else e[k], w
                )
            result[i, s] = out
    return list(result.reshape(len(outs), *batch, *extra))


#: Relative separation of two modes below which the modal sums give way to
#: :func:`_dense_variance`, and of a mode and a filter pole. The modal sums lose ~3e-16 /
#: separation^2 (~1e-14 / separation^2 next to Wf's clustered poles); the dense route loses up
#: to ~1e-6 on badly scaled systems (modes spread 1000:1, or a fast system through Wf), so it
#: takes over only where it is the better of the two: both lose at most ~3e-6 at the thresholds
_SEPARATION = 1e-5
_FILTER_SEPARATION = 1e-4


def _close_poles(lam, poles=None):
    """Systems (batch) with two modes closer than :data:`_SEPARATION` relative to their size (a
    near-critical mode, a double root), or with ``poles``: a mode within
    :data:`_FILTER_SEPARATION` of one of them."""
    if poles is None:
        gap = np.abs(lam[..., :, None] - lam[..., None, :])
        # the diagonal (a mode and itself) always counts: more than n means a close pair
        count = np.sum(gap <= _SEPARATION * np.abs(lam)[..., :, None], axis=(-1, -2))
        near = count > lam.shape[-1]
    else:
        gap = np.abs(lam[..., :, None] - poles)
        near = np.any(gap < _FILTER_SEPARATION * np.abs(poles), axis=(-1, -2))
    return near & np.all(np.isfinite(lam), axis=-1)


def _gramians(A, B):
    """The cross-Gramians ``A X_ij + X_ij A^T + B_i B_j^T = 0`` of the stable systems (k, n, n)
    by the Kronecker solve (no eigen-decomposition): (k, n, n, m, m)."""
    k, n, m = A.shape[0], A.shape[-1], B.shape[-1]
    eye = np.eye(n)
    L = np.einsum("ab,kcd->kacbd", eye, A) + np.einsum("kac,bd->kabcd", A, eye)
    L = L.reshape(k, n * n, n * n)  # (A X + X A^T) in row-major vec(X)
    rhs = -np.einsum("kai,kbj->kabij", B, B).reshape(k, n * n, m * m)
    return np.linalg.solve(L, rhs).reshape(k, n, n, m, m)


def _delayed_sum(c, A, X, tau):
    """``sum_ij int h_i(t - tau_i) h_j(t - tau_j) dt`` with ``h_i = c e^{At} B_i`` from the
    cross-Gramians ``X`` of :func:`_gramians`: ``c e^{A D} X_ij c^T`` for the pair with
    ``D = tau_j - tau_i >= 0`` (else ``X_ji``), ``e^{A D}`` by :func:`expm`; the exponentials
    are returned too, per ordered pair."""
    k, n, m = X.shape[0], X.shape[1], X.shape[-1]
    extra = tau.shape[1:-1]
    one = (k, *(1,) * len(extra))
    cx, Ax = np.reshape(c, (*one, n)), np.reshape(A, (*one, n, n))
    Xx = np.reshape(X, (*one, n, n, m, m))
    total, exps = 0.0, {}
    for i in range(m):  # over the pairs of inputs, not the data
        for j in range(m):
            dt = tau[..., j] - tau[..., i]
            exps[i, j] = E = expm(Ax * np.abs(dt)[..., None, None])
            late = np.einsum("...a,...ab,...bc,...c->...", cx, E, Xx[..., i, j], cx)
            early = np.einsum("...a,...ab,...bc,...c->...", cx, E, Xx[..., j, i], cx)
            total = total + np.where(dt >= 0, late, early)
    return total, exps


def _dense_variance(A, B, c, d, tau, e, weight):
    """:func:`white_velocity_variance` of the stable systems (k, n, n) without an
    eigen-decomposition, for the few whose modes nearly coincide: cross-Gramians by the
    Kronecker solve and ``e^{A D}`` by :func:`expm` (:func:`_gramians`, :func:`_delayed_sum`).
    Weighted, the response to the road velocity is ``W(s)/s H(s)``: the model driven by the
    white velocity as if it were the displacement, through ``W(s)/s`` (stable and strictly
    proper, as ``W(0) = 0``; :meth:`WeightKernel.state_space` with ``per_s``), so no step and
    no ``A^-1`` enter. Unweighted, the steps of the docstring with
    ``int_D^inf g_i = -c_g A^-1 e^{A D} B_i`` (``c_g = c A^-1``)."""
    if weight is not None:
        Aw, Bw, cw, dw = weight.state_space(per_s=True)
        A, B, c, _, _ = cascade(A, B, c, d, Aw, Bw, cw, dw, e)  # d, e: 0 (W/s strictly proper)
        total, _ = _delayed_sum(c, A, _gramians(A, B), tau)
        return np.maximum(total, 0.0)
    k, n, m = A.shape[0], A.shape[-1], B.shape[-1]
    eye = np.eye(n)
    X = _gramians(A, B)  # X[..., i, j]: inputs i, j
    cg = np.linalg.solve(np.swapaxes(A, -1, -2), c[..., None])[..., 0]  # c A^-1
    H0 = d - np.einsum("ka,kai->ki", cg, B)
    extra = tau.shape[1:-1]
    cx = np.reshape(cg, (k, *(1,) * len(extra), n))
    Ax = np.reshape(A, (k, *(1,) * len(extra), n, n))
    total, exps = _delayed_sum(cg, A, X, tau)
    tails = {}
    for i in range(m):  # int_{max(0, tau_j - tau_i)}^inf g_i, for the step of input j
        for j in range(m):
            Ed = np.where((tau[..., j] >= tau[..., i])[..., None, None], exps[i, j], eye)
            Bi = np.reshape(B[..., i], (k, *(1,) * len(extra), n, 1))
            Ab = np.linalg.solve(Ax, Ed @ Bi)[..., 0]  # A^-1 e^{A D} B_i
            tails[i, j] = -np.einsum("...a,...a->...", cx, Ab)
    # H_i(0) is a difference of terms of size |d_i| + |c_g| |B_i|: zero to rounding of those
    size = np.linalg.norm(cg, axis=-1)[..., None] * np.linalg.norm(B, axis=-2)
    scale = np.max(np.abs(d) + size, axis=-1) + 1e-300
    closed = np.reshape(np.abs(np.sum(H0, axis=-1)) <= 1e-9 * scale, (k, *(1,) * len(extra)))
    H0x = np.reshape(H0, (k, *(1,) * len(extra), m))
    step = -np.einsum(
        "...k,...l,...kl->...", H0x, H0x, np.maximum(tau[..., :, None], tau[..., None, :])
    )
    cross = sum(2.0 * H0x[..., j] * tails[i, j] for i in range(m) for j in range(m))
    total = np.where(closed, total + step + cross, np.inf)
    if e is not None:
        fed = np.reshape(np.any(np.asarray(e) != 0.0, axis=-1), (k, *(1,) * len(extra)))
        total = np.where(fed, np.inf, total)
    return np.maximum(total, 0.0)


def _white_variance(lam, r, d, tau, e, weight, H0=None):
    """:func:`white_velocity_variance` of one output from the poles ``lam`` (..., n) and
    residues ``r`` (..., n, m) of ``c (sI - A)^-1 B``; ``tau`` (..., [extra], m); ``H0`` the
    static gains ``H_i(0)`` when the caller solved for them (more accurate than the modal sum
    when a mode is very slow)."""
    with np.errstate(divide="ignore", invalid="ignore"):  # a free mode (0): NaN below
        a = r / lam[..., :, None]  # modal coefficients of g_i: (..., n, m)
    if H0 is None:
        H0 = d - np.sum(a, axis=-2).real  # H_i(0) = d_i - c A^-1 B_i
    with np.errstate(divide="ignore", invalid="ignore"):  # undamped modes: NaN below
        P = -1.0 / (lam[..., :, None] + np.conj(lam[..., None, :]))  # (..., n, n)
    with np.errstate(invalid="ignore"):
        Q = P @ np.conj(a)  # (..., n, m): sum_q P_pq conj(a_qj)
    stable_modes = _stable(lam)
    if weight is not None:  # the filter's poles join the modes (see above)
        if weight.num[-1] != 0.0:
            raise ParameterError("white_velocity_variance: the weighting must have W(0) = 0")
        e0 = 0.0 if e is None else np.asarray(e, dtype=float)[..., None, :]
        with np.errstate(divide="ignore", invalid="ignore"):
            # K_j(-lambda_p) = sum_q a_qj / (-lambda_p - lambda_q) - H_j(0)/lambda_p + e_j (the
            # conjugate set: the modes are closed under conjugation, so conj(lambda_q) is as good)
            Kl = Q - H0[..., None, :] / lam[..., :, None] + e0
            qm = weight.poles
            Rq = 1.0 / (qm[:, None] - lam[..., None, :])  # (..., M, n): 1/(q_m - lambda_q)
            Rn = -1.0 / (qm[:, None] + lam[..., None, :])  # 1/(-q_m - lambda_q)
            Kq = Rq @ a + H0[..., None, :] / qm[:, None] + e0  # K_i(q_m): (..., M, m)
            Kn = Rn @ a - H0[..., None, :] / qm[:, None] + e0  # K_j(-q_m)
        WW = weight(lam) * weight(-lam)  # W(lambda_p) W(-lambda_p)
        a = np.concatenate([WW[..., None] * a, weight.residues[:, None] * Kq], axis=-2)
        Q = np.concatenate([Kl, weight(-qm)[:, None] * Kn], axis=-2)
        lam = np.concatenate([lam, np.broadcast_to(qm, (*lam.shape[:-1], qm.size))], axis=-1)
    batch = lam.shape[:-1]
    extra = tau.ndim - 1 - len(batch)
    if extra < 0:
        tau = np.broadcast_to(tau, (*batch, tau.shape[-1]))
        extra = 0
    # expand the per-system arrays over the extra axes of tau
    lam_x = np.reshape(lam, (*batch, *(1,) * extra, lam.shape[-1]))
    a_x = np.reshape(a, (*batch, *(1,) * extra, *a.shape[-2:]))
    Q_x = np.reshape(Q, (*batch, *(1,) * extra, *Q.shape[-2:]))
    H0_x = np.reshape(H0, (*batch, *(1,) * extra, H0.shape[-1]))
    m = a.shape[-1]
    dot = lambda i, j, E: np.sum(a_x[..., i] * E * Q_x[..., j], axis=-1)  # noqa: E731
    # the pair (i, j) and (j, i): sum_p a_p,early e^{l_p |tau_j - tau_i|} Q_p,late, twice; the
    # exponentials once per unordered pair (e^0 = 1 on the diagonal)
    gg = sum(np.sum(a_x[..., i] * Q_x[..., i], axis=-1).real for i in range(m))
    pairs = [(i, j) for i in range(m) for j in range(i + 1, m)]
    exps = {}
    for i, j in pairs:  # over the few pairs of inputs, not the data
        late = tau[..., j] >= tau[..., i]
        E = np.exp(lam_x * np.abs(tau[..., j] - tau[..., i])[..., None])
        exps[i, j] = (late, E)
        gg = gg + 2.0 * np.where(late, dot(i, j, E), dot(j, i, E)).real
    stable = np.reshape(stable_modes, (*batch, *(1,) * extra))
    if weight is not None:  # the steps and the feedthrough are in K_i: always finite
        return np.where(stable, np.maximum(gg, 0.0), np.nan)
    # steps: finite only if sum_i H_i(0) = 0
    # H_i(0) is a difference of terms of size |d_i| + sum_p |a_pi|: zero to rounding of those
    scale = np.max(np.abs(d) + np.sum(np.abs(a), axis=-2), axis=-1) + 1e-300
    closed = np.abs(np.sum(H0, axis=-1)) <= 1e-9 * scale
    closed_x = np.reshape(closed, (*batch, *(1,) * extra))
    total = gg
    if np.any(np.abs(H0) > 1e-12 * scale[..., None]):  # steps that are not rounding alone
        step = -np.einsum(
            "...k,...l,...kl->...", H0_x, H0_x, np.maximum(tau[..., :, None], tau[..., None, :])
        )
        # int_{max(0, tau_k - tau_i)}^inf g_i = -sum_p a_pi e^{l_p D} / l_p,
        # D = max(0, tau_k - tau_i): e^{l D} is the pair's exponential where tau_k >= tau_i
        g = a_x / lam_x[..., :, None]  # (..., n, m)
        cross = 0.0
        for i in range(m):  # over the inputs: the g_i
            for k in range(m):  # and the steps H_k(0)
                if i == k:
                    Ed = 1.0
                else:
                    late, E = exps[min(i, k), max(i, k)]
                    later = late if k > i else ~late  # tau_k >= tau_i
                    Ed = np.where((later | (tau[..., k] == tau[..., i]))[..., None], E, 1.0)
                tail = -np.sum(g[..., i] * Ed, axis=-1).real
                cross = cross + 2.0 * H0_x[..., k] * tail
        total = total + np.where(closed_x, step + cross, 0.0)
    total = np.where(closed_x, total, np.inf)
    if e is not None:
        fed = np.reshape(np.any(np.asarray(e) != 0.0, axis=-1), (*batch, *(1,) * extra))
        total = np.where(fed, np.inf, total)
    return np.where(stable, np.maximum(total, 0.0), np.nan)


# --- frequency response ------------------------------------------------------------------------
def freqresp(A, B, c, d, s, e=None, delays=None, *, combine=True):
    """``H(s) = sum_i [c (sI - A)^-1 B_i + d_i + s e_i] exp(-s tau_i)`` at complex ``s``.

    Modal evaluation ``c V diag(1 / (s - lam)) V^-1 B``: one eigen-decomposition per system,
    then ``O(n m)`` per frequency; the frequency axis is processed in chunks so the temporary
    (systems x chunk x states) stays under ~64 MB whatever the grid.

    Parameters
    ----------
    A, B, c, d, e : as :func:`white_velocity_variance`
    s : complex array of shape ``S``
    delays : array (..., [extra axes E], m), optional: input delays ``tau_i`` in s
    combine : bool
        False returns each input's response, shape ... + E + S + (m,).

    Returns
    -------
    complex array, shape batch + E + S

    Examples
    --------
    >>> h = freqresp([[-1.0]], [[1.0]], [1.0], [0.0], np.array([0.0, 1j]))
    >>> h.round(6).tolist()
    [(1+0j), (0.5-0.5j)]
    """
    A = np.asarray(A, dtype=float)
    lam, r = residues(A, B, c)  # (..., n), (..., n, m)
    batch, (n, m) = r.shape[:-2], r.shape[-2:]  # c's batch may be larger than A's
    lam = np.broadcast_to(lam, (*batch, n))
    tau = None if delays is None else np.asarray(delays, dtype=float)
    extra = () if tau is None else tau.shape[len(batch) : -1] if tau.ndim > len(batch) else ()
    one = (1,) * len(extra)
    lam_x = np.reshape(lam, (*batch, *one, 1, n, 1))
    r_x = np.reshape(r, (*batch, *one, 1, n, m))
    d_x = np.broadcast_to(np.asarray(d, dtype=float), (*batch, m)).reshape(*batch, *one, 1, m)
    e_x = None
    if e is not None:
        e_x = np.broadcast_to(np.asarray(e, dtype=float), (*batch, m)).reshape(*batch, *one, 1, m)
    if tau is not None:
        tau = np.broadcast_to(tau, (*batch, *extra, m))[..., None, :]  # (..., E, 1, m)
    s = np.asarray(s, dtype=complex)
    flat = s.reshape(-1)
    F = flat.size
    out = np.empty((*batch, *extra, F, m), dtype=complex)
    per = max(1, int(np.prod((*batch, *extra), dtype=np.int64)) * n * m)
    step = max(1, _CHUNK // per)
    for j in range(0, F, step):  # chunks of the frequency axis: bounded memory, not a data loop
        sj = flat[j : j + step]
        h = np.sum(r_x / (sj[:, None, None] - lam_x), axis=-2) + d_x  # (..., 1s, Fc, m)
        if e_x is not None:
            h = h + sj[:, None] * e_x
        if tau is not None:
            h = h * np.exp(-sj[:, None] * tau)
        out[..., j : j + step, :] = h
    out = np.reshape(out, (*batch, *extra, *s.shape, m))
    return out.sum(axis=-1) if combine else out


# --- rational filters and cascades -------------------------------------------------------------
def tf2ss(num, den):
    """Controllable canonical realisation ``(A, B, c, d)`` of ``num(s) / den(s)``.

    Coefficients in descending powers of ``s``, ``len(num) <= len(den)`` (proper).

    Examples
    --------
    >>> A, B, c, d = tf2ss([1.0], [1.0, 2.0])   # 1 / (s + 2)
    >>> A.tolist(), B.tolist(), c.tolist(), float(d)
    ([[-2.0]], [[1.0]], [1.0], 0.0)
    """
    num = np.atleast_1d(np.asarray(num, dtype=float))
    den = np.atleast_1d(np.asarray(den, dtype=float))
    if num.size > den.size or den[0] == 0.0:
        raise ParameterError("tf2ss: the transfer function must be proper with den[0] != 0")
    num, den = num / den[0], den / den[0]
    n = den.size - 1
    num = np.concatenate([np.zeros(den.size - num.size), num])
    d = num[0]
    A = np.zeros((n, n))
    A[0, :] = -den[1:]
    A[1:, :-1] = np.eye(n - 1)
    B = np.zeros((n, 1))
    B[0, 0] = 1.0
    c = num[1:] - d * den[1:]
    return A, B, c, np.float64(d)


def cascade(A, B, c, d, Aw, Bw, cw, dw, e=None):
    """The output ``y = c x + d u (+ e u')`` passed through the filter ``(Aw, Bw, cw, dw)``.

    State ``[x, xw]``: ``xw' = Aw xw + Bw y``, ``yw = cw xw + dw y``. A velocity feedthrough
    ``e`` enters the filter exactly through the state ``xw - Bw e u`` (its derivative no longer
    sees ``u'``): it adds ``Aw Bw e`` to the filter's input matrix and ``cw Bw e`` to the
    feedthrough, and only ``dw e`` stays a velocity feedthrough (0 for a strictly proper
    filter such as the ISO 2631-1 weightings).

    Returns ``(A2, B2, c2, d2, e2)``.

    Examples
    --------
    >>> A2, B2, c2, d2, e2 = cascade([[-1.0]], [[1.0]], [1.0], [0.0], *tf2ss([1.0], [1.0, 2.0]))
    >>> A2.tolist(), c2.tolist()
    ([[-1.0, 0.0], [1.0, -2.0]], [0.0, 1.0])
    """
    A, B, c, d = (np.asarray(x, dtype=float) for x in (A, B, c, d))
    Aw, Bw, cw = (np.asarray(x, dtype=float) for x in (Aw, Bw, cw))
    dw = float(np.reshape(dw, -1)[0])
    n, nw = A.shape[-1], Aw.shape[-1]
    batch = np.broadcast_shapes(A.shape[:-2], B.shape[:-2], c.shape[:-1], d.shape[:-1])
    m = B.shape[-1]
    A2 = np.zeros((*batch, n + nw, n + nw))
    A2[..., :n, :n] = A
    A2[..., n:, :n] = Bw[:, :1] * c[..., None, :]
    A2[..., n:, n:] = Aw
    B2 = np.zeros((*batch, n + nw, m))
    B2[..., :n, :] = B
    B2[..., n:, :] = Bw[:, :1] * d[..., None, :]
    cb = batch[: len(batch)] if c.ndim > 1 else ()
    c2 = np.concatenate(
        [np.broadcast_to(dw * c, (*cb, n)), np.broadcast_to(cw, (*cb, nw))], axis=-1
    )
    d2 = dw * d
    e2 = None
    if e is not None:
        e = np.asarray(e, dtype=float)
        bw = Bw[:, 0]
        B2[..., n:, :] += (Aw @ bw)[:, None] * e[..., None, :]
        d2 = d2 + float(cw @ bw) * e
        e2 = dw * e
    return A2, B2, c2, d2, e2


# --- discretisation ----------------------------------------------------------------------------
def discretize(A, B, dt, hold="foh"):
    """Exact discretisation of ``x' = A x + B u`` for samples of ``u`` every ``dt``.

    ``hold="zoh"``: ``u`` constant over a step: ``x[k+1] = Ad x[k] + Bd u[k]``, returns
    ``(Ad, Bd)``. ``hold="foh"``: ``u`` linear between samples (a profile interpolated linearly):
    ``x[k+1] = Ad x[k] + B0 u[k] + B1 u[k+1]``, returns ``(Ad, B0, B1)``. Both from one matrix
    exponential of the augmented matrix (Franklin, Powell & Workman 1998, sec. 6.3.2):
    ``expm([[A, B, 0], [0, 0, I], [0, 0, 0]] dt) = [[Ad, G1, G2], [0, I, I], [0, 0, I]]``
    with ``B0 = G1 - G2 / dt ... `` (see the code).

    Examples
    --------
    >>> Ad, Bd = discretize([[-1.0]], [[1.0]], 0.5, hold="zoh")
    >>> round(float(Ad[0, 0]), 6), round(float(Bd[0, 0]), 6)
    (0.606531, 0.393469)
    """
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float)
    n, m = A.shape[-1], B.shape[-1]
    batch = np.broadcast_shapes(A.shape[:-2], B.shape[:-2])
    if hold == "zoh":
        Z = np.zeros((*batch, n + m, n + m))
        Z[..., :n, :n] = A
        Z[..., :n, n:] = B
        E = expm(Z * dt)
        return E[..., :n, :n], E[..., :n, n:]
    if hold != "foh":
        raise ParameterError(f"argument 'hold': got {hold!r}; expected 'zoh' or 'foh'")
    Z = np.zeros((*batch, n + 2 * m, n + 2 * m))
    Z[..., :n, :n] = A * dt
    Z[..., :n, n : n + m] = B * dt
    Z[..., n : n + m, n + m :] = np.eye(m)
    E = expm(Z)
    Ad = E[..., :n, :n]
    G1 = E[..., :n, n : n + m]  # int_0^dt e^{A s} ds B / dt * dt
    G2 = E[..., :n, n + m :]
    # u(t) = u_k + (u_{k+1} - u_k) t/dt: x_{k+1} = Ad x_k + G1 u_k + G2 (u_{k+1} - u_k)
    return Ad, G1 - G2, G2
