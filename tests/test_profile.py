"""ride.profile: the Profile, its files, resampling and the IRI (ASTM E1926)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import expm

import ride
import ride.profile as rp
from ride import Q_, models
from ride.errors import ParameterError, RideError, ShapeError, UnitsError

V = rp.IRI_SPEED


def _profile(x, z, **kw):
    return rp.Profile(Q_(np.asarray(x, float), "m"), Q_(np.asarray(z, float), "m"), **kw)


# --- the Profile -------------------------------------------------------------------------------
def test_profile_stores_si_and_tracks():
    p = rp.Profile(Q_([0.0, 1.0, 2.0], "ft"), Q_([[1.0, 2.0, 3.0], [0.0, 0.0, 1.0]], "mm"))
    assert p.ntracks == 2 and p.tracks == ("left", "right")
    np.testing.assert_allclose(p.x.magnitude, [0.0, 0.3048, 0.6096])
    np.testing.assert_allclose(p.track("right"), [0.0, 0.0, 1e-3])
    assert "Profile" in repr(p)


@pytest.mark.parametrize(
    ("x", "z", "err", "words"),
    [
        ([0.0, 1.0, 1.0, 2.0], [0, 0, 0, 0], ParameterError, "x[2] = 1 m does not increase"),
        ([0.0, 2.0, 1.0], [0, 0, 0], ParameterError, "x[2]"),
        ([0.0, 1.0, 2.0], [0.0, np.nan, 0.0], ParameterError, "z[1] is nan at x = 1 m"),
        ([0.0, 1.0, 2.0], [0.0, 0.0], ShapeError, "expected (3,)"),
        ([0.0], [0.0], ShapeError, "N >= 2"),
    ],
)
def test_profile_bad_input_names_the_sample(x, z, err, words):
    with pytest.raises(err, match=None) as info:
        _profile(x, z)
    assert words in str(info.value)


def test_profile_needs_lengths():
    with pytest.raises(UnitsError, match="'x'"):
        rp.Profile(np.arange(3.0), Q_(np.zeros(3), "m"))


def test_resample_linear_and_bounds():
    p = _profile([0.0, 1.0, 3.0], [0.0, 1.0, 3.0])
    r = rp.resample(p, Q_(0.5, "m"))
    np.testing.assert_allclose(r.x.magnitude, np.arange(0, 3.01, 0.5))
    np.testing.assert_allclose(r.z.magnitude, np.arange(0, 3.01, 0.5))
    assert r.uniform and not p.uniform
    with pytest.raises(ParameterError, match="longer than the profile"):
        rp.resample(p, Q_(5, "m"))


def test_from_random_matches_road_generator():
    p = rp.from_random(Q_(50, "m"), Q_(0.1, "m"), "B", seed=3)
    _, z = ride.road.random_profile(Q_(50, "m"), Q_(0.1, "m"), "B", seed=3)
    np.testing.assert_array_equal(p.z.magnitude, z.magnitude)
    assert "generated" in p.name


def test_from_random_two_tracks_when_pair_exists():
    if not hasattr(ride.road, "random_profile_pair"):
        with pytest.raises(ParameterError, match="random_profile_pair"):
            rp.from_random(Q_(50, "m"), Q_(0.1, "m"), "B", seed=3, track_width=Q_(1.5, "m"))
        return
    p = rp.from_random(Q_(50, "m"), Q_(0.1, "m"), "B", seed=3, track_width=Q_(1.5, "m"))
    assert p.ntracks == 2


# --- files -------------------------------------------------------------------------------------
def test_csv_round_trip(tmp_path):
    p = rp.from_random(Q_(20, "m"), Q_(0.05, "m"), "C", seed=2)
    path = tmp_path / "p.csv"
    rp.write(p, path)
    text = path.read_text()
    assert "x [m], z [mm]" in text
    q = rp.read(path)
    np.testing.assert_allclose(q.z.magnitude, p.z.magnitude, rtol=1e-15, atol=1e-18)
    np.testing.assert_allclose(q.x.magnitude, p.x.magnitude)


def test_csv_two_tracks_units_and_comments(tmp_path):
    path = tmp_path / "p.csv"
    path.write_text("# a comment\nstation (ft), L [in], R [in]\n0, 1, 2\n1, 1, 2\n2, 0, 2\n")
    p = rp.read(path)
    assert p.tracks == ("L", "R")
    np.testing.assert_allclose(p.x.magnitude, [0, 0.3048, 0.6096])
    np.testing.assert_allclose(p.z.magnitude[1], [0.0508] * 3)


def test_erd_round_trip_and_a_profiler_header(tmp_path):
    p = rp.Profile(
        Q_(np.arange(0, 30, 0.25), "m"),
        Q_(np.stack([np.sin(np.arange(120)), np.cos(np.arange(120))]), "mm"),
        name="test section",
    )
    path = tmp_path / "p.erd"
    rp.write(p, path)
    q = rp.read(path)
    np.testing.assert_allclose(q.z.magnitude, p.z.magnitude, rtol=1e-14)
    assert q.name == "test section" and q.tracks == ("left", "right")
    # the layout of a profiler's export (LTPP style), distances from 0
    lines = ["ERDFILEV2.00", "      1,      4,     -1,      1,      5,       0.0250,     -1,"]
    lines += ["TITLE   LTPP section", "UNITSNAMmm", "XUNITS  m", "DATE    11/Apr/1997", "", "END"]
    lines += ["0.5", "0.7", "0.1", "-0.2"]
    path2 = tmp_path / "ltpp.txt"
    path2.write_text("\n".join(lines) + "\n")
    r = rp.read(path2)  # sniffed from the first line
    np.testing.assert_allclose(r.x.magnitude, [0, 0.025, 0.05, 0.075])
    np.testing.assert_allclose(r.z.magnitude, [5e-4, 7e-4, 1e-4, -2e-4])


@pytest.mark.parametrize(
    ("text", "err", "words"),
    [
        ("x, z [mm]\n0, 1\n1, 2\n", UnitsError, "column 1 'x': no unit"),
        ("x [m], z [s]\n0, 1\n1, 2\n", UnitsError, "expected a length unit"),
        ("x [m], z [mm]\n0, 1\n1, 2, 3\n", ride.profile.ProfileFileError, "line 3: 3 values"),
        ("x [m], z [mm]\n0, 1\n1, abc\n", ride.profile.ProfileFileError, "line 3"),
        ("x [m], z [mm]\n0, 1\n1, nan\n2, 0\n", ride.profile.ProfileFileError, "data row 2"),
        ("x [m], z [mm]\n0, 1\n2, 2\n1, 0\n", ride.profile.ProfileFileError, "x[2] = 1 m"),
        ("x [m], z [mm]\n0, 1\n", ride.profile.ProfileFileError, "1 data rows"),
        (
            "x [m], a [mm], b [mm], c [mm]\n0,1,1,1\n1,1,1,1\n",
            ride.profile.ProfileFileError,
            "4 columns",
        ),
    ],
)
def test_csv_bad_files(tmp_path, text, err, words):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(err) as info:
        rp.read(path)
    assert words in str(info.value) and str(path) in str(info.value)
    assert isinstance(info.value, RideError)


def test_profile_file_error_is_the_one_in_ride_errors():
    # Defined once in ride.errors with the other errors; ride.profile and ride re-export it.
    assert rp.ProfileFileError is ride.errors.ProfileFileError is ride.ProfileFileError
    assert issubclass(rp.ProfileFileError, RideError)
    assert issubclass(rp.ProfileFileError, ValueError)
    assert "ProfileFileError" in ride.errors.__all__ and "ProfileFileError" in ride.__all__


def test_erd_bad_files(tmp_path):
    head = ["ERDFILEV2.00", "1, 3, 1, 1, 0, 0.25, 0,", "XUNITS  m"]
    path = tmp_path / "bad.erd"
    path.write_text("\n".join([*head, "END", "1", "2", "3"]) + "\n")
    with pytest.raises(UnitsError, match="no UNITSNAM"):
        rp.read(path)
    path.write_text("\n".join([*head, "UNITSNAMmm", "END", "1", "2"]) + "\n")
    with pytest.raises(rp.ProfileFileError, match="says 3"):
        rp.read(path)
    path.write_text("\n".join([*head, "UNITSNAMmm", "END"]) + "\n")
    with pytest.raises(rp.ProfileFileError, match="binary ERD"):
        rp.read(path)
    path.write_text("ERDFILEV2.00\nfoo\nEND\n")
    with pytest.raises(rp.ProfileFileError, match="line 2"):
        rp.read(path)


def test_read_refuses_non_files(tmp_path):
    with pytest.raises(rp.ProfileFileError, match="not a regular file"):
        rp.read(tmp_path)
    (tmp_path / "bin.csv").write_bytes(b"\xff\xfe\x00\x81")
    with pytest.raises(rp.ProfileFileError, match="not a text file"):
        rp.read(tmp_path / "bin.csv")


def test_write_erd_needs_uniform(tmp_path):
    with pytest.raises(ParameterError, match="uniform"):
        rp.write(_profile([0, 1, 3], [0, 0, 0]), tmp_path / "p.erd")
    assert not (tmp_path / "p.erd").exists()


# --- IRI ---------------------------------------------------------------------------------------
def _sine(lam, A=1e-3, L=3000.0, dx=0.025, phase=0.0):
    x = np.arange(0.0, L + dx / 2, dx)
    return x, A * np.sin(2 * np.pi * x / lam + phase)


def test_iri_flat_and_graded_are_zero():
    x = np.arange(0, 500, 0.25)
    assert rp.iri(_profile(x, np.zeros_like(x))).magnitude == 0.0
    # a 3 % grade 100 m up: the standard's initial slope puts the car in steady state on it;
    # what is left is rounding (1e-12 m/km against IRIs of 1-10 m/km)
    assert abs(rp.iri(_profile(x, 100.0 + 0.03 * x)).magnitude) < 1e-9


@pytest.mark.parametrize("lam", [1.0, 1.3, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0, 30.0])
def test_iri_of_a_sinusoid_is_the_golden_car_steady_state(lam):
    """IRI of A sin(2 pi x / lam) = (2/pi) (2 pi A / lam) |H_travel(V/lam)| sinc(b/lam):
    the mean of a rectified sine (2/pi) times the amplitude of the travel slope, the 250 mm
    average (base b) scaling a sine by sinc. 1 % (the issue's bound): the transient of the
    initialisation over 3 km and the hold of 0.025 m samples are below 0.3 % (measured)."""
    x, z = _sine(lam)
    got = rp.iri(_profile(x, z)).magnitude
    H = abs(models.gain(rp.golden_car(), "travel", np.array([V / lam]), V))[0]
    b = round(0.25 / 0.025) * 0.025
    expected = 2 / np.pi * (2 * np.pi * 1e-3 / lam) * H * abs(np.sinc(b / lam)) * 1000
    assert got == pytest.approx(expected, rel=0.01)


def test_iri_linear_in_amplitude_and_tracks_independent():
    x, z1 = _sine(2.5, L=400.0)
    _, z2 = _sine(7.0, A=3e-3, L=400.0)
    one = rp.iri(_profile(x, z1)).magnitude
    three = rp.iri(_profile(x, 3 * z1)).magnitude
    assert three == pytest.approx(3 * one, rel=1e-12)
    both = rp.iri(_profile(x, np.stack([z1, z2]))).magnitude
    assert both.shape == (2,)
    assert both[0] == pytest.approx(one, rel=1e-12)
    assert both[1] == pytest.approx(rp.iri(_profile(x, z2)).magnitude, rel=1e-12)


def _iri_by_loop(z, dx):
    """The standard's algorithm written out step by step (E1926 sec. 8), scipy's expm."""
    g = rp.GOLDEN_CAR
    A = np.array(
        [
            [0, 0, 1, 0],
            [0, 0, 0, 1],
            [-g["k2"], g["k2"], -g["c"], g["c"]],
            [
                g["k2"] / g["mu"],
                -(g["k1"] + g["k2"]) / g["mu"],
                g["c"] / g["mu"],
                -g["c"] / g["mu"],
            ],
        ]
    )
    B = np.array([0, 0, 0, g["k1"] / g["mu"]])
    ST = expm(A * dx / V)
    PR = np.linalg.solve(A, (ST - np.eye(4)) @ B)
    k = max(1, round(0.25 / dx))
    a = round(11 / dx)
    Z = np.array([(z[a] - z[0]) / (a * dx)] * 2 + [0.0, 0.0])
    total = 0.0
    slopes = (z[k:] - z[:-k]) / (k * dx)
    for s in slopes:
        Z = ST @ Z + PR * s
        total += abs(Z[0] - Z[1])
    return total / slopes.size * 1000


@pytest.mark.parametrize(("dx", "seed"), [(0.25, 1), (0.1, 2), (0.05, 3), (0.3048, 4)])
def test_iri_equals_the_standard_algorithm_step_by_step(dx, seed):
    p = rp.from_random(Q_(300, "m"), Q_(dx, "m"), "D", seed=seed)
    # two ways to one sum of 10^3 terms: rounding only
    assert rp.iri(p).magnitude == pytest.approx(_iri_by_loop(p.z.magnitude, dx), rel=1e-9)


def test_iri_matches_solve_ivp_of_the_continuous_golden_car():
    """Independent of the discretisation: the golden car integrated by solve_ivp on the
    linearly interpolated smoothed profile, rectified slope averaged at the same samples."""
    from scipy.integrate import solve_ivp

    dx = 0.25
    p = rp.from_random(Q_(150, "m"), Q_(dx, "m"), "C", seed=5)
    z = p.z.magnitude
    slopes = z[1:] - z[:-1]
    slopes = slopes / dx
    A, B = rp.golden_car().state_space()
    t_s = np.arange(slopes.size + 1) * dx / V

    def rhs(t, y):
        i = min(int(t / (dx / V)), slopes.size - 1)
        return A @ y + B[:, 0] * slopes[i]

    a = round(11 / dx)
    y0 = np.array([(z[a] - z[0]) / (a * dx)] * 2 + [0.0, 0.0])
    sol = solve_ivp(rhs, (0, t_s[-1]), y0, t_eval=t_s, rtol=1e-10, atol=1e-12, max_step=dx / V)
    rs = np.abs(sol.y[0] - sol.y[1])[1:]
    # 1e-6: solve_ivp at rtol 1e-10 over a forcing that jumps at every sample
    assert rp.iri(p).magnitude == pytest.approx(rs.mean() * 1000, rel=1e-6)


def test_iri_bad_input():
    x = np.arange(0, 100, 0.6)
    with pytest.raises(ParameterError, match=r"0\.6 m is coarser than the 0\.5 m"):
        rp.iri(_profile(x, np.zeros_like(x)))
    with pytest.raises(ParameterError, match="equally spaced"):
        rp.iri(_profile([0, 1, 3, 4], [0, 0, 0, 0]))
    x = np.arange(0, 10, 0.25)
    with pytest.raises(ParameterError, match="more than 11 m"):
        rp.iri(_profile(x, np.zeros_like(x)))
    with pytest.raises(ParameterError, match=r"expected a ride\.profile\.Profile"):
        rp.iri(np.zeros(10))


def test_bundled_sample_is_labelled_generated_and_reads_back():
    p = rp.sample()
    assert p.name.startswith("GENERATED") and "not a measurement" in p.name
    assert p.uniform and p.x.size == 3000
    # it is what the generator gives for the seed on its label (to the 17 digits written)
    _, z = ride.road.random_profile(Q_(300, "m"), Q_(0.1, "m"), "B", seed=13)
    np.testing.assert_allclose(p.z.magnitude, z.magnitude, rtol=1e-15, atol=1e-18)
