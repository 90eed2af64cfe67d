"""Fuzzing the file loader and the command line; atomic output; no stray files.

* random bytes and random TOML-like structures through ``Vehicle.from_toml`` /
  ``Vehicle.from_dict`` / ``QuarterCar.from_dict``: the only exception allowed is ride's own
  :class:`ride.VehicleFileError` (a :class:`ride.RideError` and a ``ValueError``);
* random option values through ``ride.cli.main``: exit status 0 or 2, never an exception
  (which the user would see as a traceback);
* ``ride.cli.write_atomic`` leaves the old file or the new one, never a partial file or a
  temporary file, when it is interrupted;
* no command writes or deletes a file unless asked (``-o``), checked in an empty working
  directory;
* the quantity grammar (issue 14): every accepted string is ``float()`` of its number times
  its unit, random text is a UnitsError or such a string, arithmetic on numbers is never
  evaluated (``9**9**9``);
* file types as ``-o`` targets and vehicle inputs: regular files, FIFOs, directories, sockets,
  symbolic links (to each, dangling, looping) and hard links, all made in temporary
  directories (never a real device);
* closed and odd streams: no stdout or stderr at all, a closed stdout object, stdout
  encodings that cannot encode the report's symbols.
"""

from __future__ import annotations

import contextlib
import io
import os
import subprocess
import sys
import textwrap

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import ride
from ride import cli
from strategies import FILE_KINDS, make_special

FIESTA = ride.examples.load("fiesta-s")
FIESTA_TEXT = ride.examples.path("fiesta-s").read_text()
VEHICLE_DICT = FIESTA.to_dict()
QUARTER_DICT = FIESTA.front_quarter().to_dict()
_TMP_OK = settings(suppress_health_check=[HealthCheck.function_scoped_fixture])

# ---- strategies --------------------------------------------------------------------------------
UNITS = [
    "kg",
    "lb",
    "slug",
    "N/m",
    "lbf/in",
    "lbf/ft",
    "kgf/cm",
    "m",
    "ft",
    "in",
    "s",
    "Hz",
    "N*s/m",
    "lbf*s/in",
    "kg*m**2",
    "lbf*ft*s**2",
    "lbf*s**2/in",
    "mph",
    "degC",
    "%",
    "rad",
]
NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**400), 10**400).map(str),  # huge ints: inf, not OverflowError
    st.sampled_from(["", "nan", "inf", "-inf", "1e400", "-0", "0x10", "1_000", "1/0", "(1"]),
)
UNIT_EXPR = st.lists(
    st.tuples(st.sampled_from(UNITS), st.sampled_from(["", "**2", "**-1", "**0.5"])),
    max_size=3,
).map(lambda parts: "*".join(u + p for u, p in parts))
SAFE_TEXT = st.text(
    alphabet=st.characters(blacklist_characters="*^", blacklist_categories=("Cs",)), max_size=30
)
QUANTITY_STRINGS = st.one_of(
    st.builds(lambda n, u: f"{n} {u}".strip(), NUMBERS, UNIT_EXPR),
    SAFE_TEXT,
)
SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(),
    st.floats(),
    QUANTITY_STRINGS,
    st.dates(),
)
VALUES = st.recursive(
    SCALARS,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4),
        st.dictionaries(
            st.one_of(SAFE_TEXT, st.sampled_from(sorted(VEHICLE_DICT))), inner, max_size=4
        ),
    ),
    max_leaves=12,
)


def _paths(d, prefix=()):
    for k, v in d.items():
        yield (*prefix, k)
        if isinstance(v, dict):
            yield from _paths(v, (*prefix, k))


@st.composite
def mutated(draw, base):
    """``base`` with a few keys replaced by random values, deleted, or added."""
    import copy

    d = copy.deepcopy(base)
    for _ in range(draw(st.integers(1, 4))):
        paths = list(_paths(d))
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        node = d
        for p in path[:-1]:
            node = node[p]
            if not isinstance(node, dict):
                break
        if not isinstance(node, dict):
            continue
        action = draw(st.sampled_from(["replace", "delete", "add"]))
        if action == "replace":
            node[path[-1]] = draw(VALUES)
        elif action == "delete":
            node.pop(path[-1], None)
        else:
            node[draw(SAFE_TEXT)] = draw(VALUES)
    return d


def _only_ride_errors(func, *args):
    try:
        func(*args)
    except ride.VehicleFileError as exc:
        assert isinstance(exc, ValueError) and str(exc)
    # any other exception propagates and fails the test: hypothesis shows the input


# ---- the loader ----------------------------------------------------------------------------------
@given(st.binary(max_size=400))
@_TMP_OK
def test_random_bytes_as_a_vehicle_file(tmp_path, data):
    path = tmp_path / "car.toml"
    path.write_bytes(data)
    _only_ride_errors(ride.Vehicle.from_toml, path)
    _only_ride_errors(ride.QuarterCar.from_toml, path)


@given(st.text(alphabet=st.characters(blacklist_characters="*^", blacklist_categories=("Cs",))))
@_TMP_OK
def test_random_text_as_a_vehicle_file(tmp_path, text):
    path = tmp_path / "car.toml"
    path.write_text(text, encoding="utf-8")
    _only_ride_errors(ride.Vehicle.from_toml, path)


@given(mutated(VEHICLE_DICT))
def test_mutated_vehicle_dicts(d):
    _only_ride_errors(ride.Vehicle.from_dict, d)


@given(mutated(QUARTER_DICT))
def test_mutated_quarter_car_dicts(d):
    _only_ride_errors(ride.QuarterCar.from_dict, d)


@given(st.dictionaries(st.one_of(SAFE_TEXT, st.sampled_from(sorted(VEHICLE_DICT))), VALUES))
def test_random_structures(d):
    _only_ride_errors(ride.Vehicle.from_dict, d)
    _only_ride_errors(ride.QuarterCar.from_dict, d)


@given(VALUES)
def test_random_top_level_values(value):
    _only_ride_errors(ride.Vehicle.from_dict, value)
    _only_ride_errors(ride.QuarterCar.from_dict, value)


@given(
    st.sampled_from(sorted(k for k in VEHICLE_DICT if k not in ("front", "rear", "name", "notes"))),
    QUANTITY_STRINGS,
)
def test_random_quantity_strings_in_a_vehicle(key, text):
    d = dict(VEHICLE_DICT)
    d[key] = text
    _only_ride_errors(ride.Vehicle.from_dict, d)


def _toml_string(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


@given(
    st.dictionaries(
        st.sampled_from(sorted(QUARTER_DICT) + ["sprung_weight", "bogus"]),
        QUANTITY_STRINGS,
        min_size=1,
    )
)
@_TMP_OK
def test_random_toml_quarter_cars(tmp_path, d):
    text = "\n".join(f"{k} = {_toml_string(v)}" for k, v in d.items() if "\n" not in v)
    path = tmp_path / "q.toml"
    path.write_text(text, encoding="utf-8")
    _only_ride_errors(ride.QuarterCar.from_toml, path)


def test_power_tower_in_a_file_is_refused_quickly():
    """A vehicle file must not hang the loader. pint evaluates ``9**9**9`` with Python ints
    (a 370-million-digit number), so the parser refuses powers of numbers."""
    code = textwrap.dedent(
        """
        import ride
        try:
            ride.QuarterCar.from_dict({"ms": "9**9**9 kg", "mus": "1 kg", "ks": "1 N/m",
                                       "kt": "1 N/m"})
        except ride.VehicleFileError:
            pass
        """
    )
    try:
        # the parse itself takes microseconds and the hang hours: 60 s leaves room for a slow
        # interpreter start on a loaded machine (2 s did not) and still catches the hang
        proc = subprocess.run([sys.executable, "-c", code], timeout=60, capture_output=True)
    except subprocess.TimeoutExpired:
        pytest.fail("'9**9**9 kg' hangs the quantity parser (pint evaluates int powers)")
    assert proc.returncode == 0, proc.stderr


# ---- the command line -----------------------------------------------------------------------
def run_cli(args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = cli.main(args)
        except SystemExit as exc:
            status = exc.code
    return status, out.getvalue(), err.getvalue()


OPTION_TEXT = st.one_of(QUANTITY_STRINGS, st.sampled_from(["30 mph", "2 in", "0 mph", "-5 in"]))


@given(st.sampled_from(["--speed", "--step"]), OPTION_TEXT)
@settings(max_examples=40)
def test_cli_report_options_never_traceback(option, value):
    status, _, err = run_cli(["report", "fiesta-s", f"{option}={value}"])
    assert status in (0, 2)
    assert "Traceback" not in err
    if status == 2:
        assert err.startswith("ride") and "error" in err


@given(
    st.sampled_from(["lf", "sprung_mass", "front.wheel_rate", "rear.damping", "bogus", ""]),
    st.one_of(
        st.builds(lambda a, b, n: f"{a}:{b}:{n}", QUANTITY_STRINGS, QUANTITY_STRINGS, NUMBERS),
        SAFE_TEXT,
    ),
)
@settings(max_examples=40)
def test_cli_sweep_ranges_never_traceback(path, spec):
    if len(spec) > 200:
        return
    status, _, err = run_cli(["sweep", "fiesta-s", "--vary", f"{path}={spec}"])
    assert status in (0, 2)
    assert "Traceback" not in err


# ---- atomic output and no stray files ----
def test_write_atomic_replaces_whole(tmp_path):
    target = tmp_path / "out.txt"
    target.write_text("old")
    cli.write_atomic(target, "new contents")
    assert target.read_text() == "new contents"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.txt"]
    cli.write_atomic(target, b"\x00bytes")
    assert target.read_bytes() == b"\x00bytes"


@pytest.mark.parametrize("exc", [KeyboardInterrupt, OSError(28, "No space left on device")])
def test_write_atomic_interrupted_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch, exc):
    target = tmp_path / "out.txt"
    target.write_text("old")

    def boom(*args, **kwargs):
        raise exc

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(type(exc) if isinstance(exc, BaseException) else exc):
        cli.write_atomic(target, "new")
    assert target.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.txt"]


def test_write_atomic_failing_midway_leaves_no_partial_file(tmp_path):
    target = tmp_path / "new.txt"
    with pytest.raises(TypeError):
        cli.write_atomic(target, 12345)  # neither str nor bytes: fails while writing
    assert list(tmp_path.iterdir()) == []


def test_interrupted_report_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)

    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "replace", interrupt)
    status, _, err = run_cli(["report", "fiesta-s", "-o", "report.txt"])
    assert status == 130 and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []


NO_OUTPUT_COMMANDS = [
    ["examples"],
    ["report", "jaguar-xk150s"],
    ["report", "fiesta-s", "--format", "json", "--units", "imperial"],
    ["report", "fiesta-s", "--format", "html"],
    ["report", "fiesta-s", "--format", "markdown"],
    ["sweep", "fiesta-s", "--vary", "lf=0.8 m:0.9 m:3"],
    ["plot", "fiesta-s", "list"],
    ["plot", "fiesta-s", "no-such-figure"],
    ["report", "no-such-car"],
]


@pytest.mark.parametrize("argv", NO_OUTPUT_COMMANDS, ids=" ".join)
def test_no_file_is_written_unless_asked(tmp_path, monkeypatch, argv):
    monkeypatch.chdir(tmp_path)
    status, _, err = run_cli(argv)
    assert status in (0, 2) and "Traceback" not in err
    assert list(tmp_path.iterdir()) == [], "a file was written without -o"


@pytest.mark.parametrize(
    "argv, name",
    [
        (["report", "fiesta-s", "-o", "r.md", "--format", "markdown"], "r.md"),
        (["sweep", "fiesta-s", "--vary", "lf=0.8 m:0.9 m:3", "-o", "s.csv"], "s.csv"),
    ],
)
def test_output_only_where_asked(tmp_path, monkeypatch, argv, name):
    monkeypatch.chdir(tmp_path)
    status, out, err = run_cli(argv)
    assert status == 0, err
    assert sorted(p.name for p in tmp_path.iterdir()) == [name]
    assert (tmp_path / name).read_text()
    assert out == ""


def test_real_ride_report_in_an_empty_directory_writes_nothing(tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "ride", "report", "jaguar-xk150s"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("ride report")
    assert list(tmp_path.iterdir()) == []


# ---- the quantity grammar (issue 14) ------------------------------------------------------
_UNIT_NAMES = ["kg", "lbf", "in", "s", "m", "N", "ft", "mph", "Hz", "cpm", "slug", "rad", "deg"]
_NUMBER_TEXT = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**30), 10**30).map(str),
    st.builds(
        lambda sign, a, b, e: f"{sign}{a}.{b}{e}",
        st.sampled_from(["", "+", "-"]),
        st.integers(0, 10**6),
        st.integers(0, 10**6).map(str),
        st.one_of(st.just(""), st.integers(-400, 400).map(lambda k: f"e{k}")),
    ),
    st.builds(lambda b: f".{b}", st.integers(0, 999)),
)
_FACTOR = st.builds(
    lambda name, power: name + power,
    st.sampled_from(_UNIT_NAMES),
    st.sampled_from(["", "**2", "**-1", "**3", "^2", "**(-2)"]),
)
_UNIT_TEXT = st.recursive(
    _FACTOR,
    lambda inner: st.one_of(
        st.builds(
            lambda a, op, b: f"{a}{op}{b}", inner, st.sampled_from(["*", "/", " * ", " / "]), inner
        ),
        st.builds(lambda a: f"({a})", inner),
    ),
    max_leaves=5,
)


@given(_NUMBER_TEXT, st.sampled_from(["", " ", "  "]), st.one_of(st.just(""), _UNIT_TEXT))
@settings(max_examples=200, deadline=None)
def test_grammar_gives_float_of_the_number_times_the_unit(number, space, unit_text):
    """Every accepted string is float(its numeric part) times its unit, exactly."""
    text = f"{number}{space or (' ' if unit_text else '')}{unit_text}"
    q = ride.units.parse_quantity(text)
    expected = float(number)
    assert q.magnitude == expected or (expected != expected and q.magnitude != q.magnitude)
    want = (
        ride.ureg.parse_units(unit_text.replace("^", "**"))
        if unit_text
        else ride.ureg.dimensionless
    )
    assert q.units == want


def _float_prefix(text):
    """float() of the longest prefix float() reads (underscores aside), or None."""
    for end in range(len(text), 0, -1):
        head = text[:end]
        if "_" in head:
            continue
        try:
            return float(head)
        except ValueError:
            continue
    return None


@given(st.text(max_size=40))
@settings(max_examples=300, deadline=1000)
def test_grammar_on_random_text_accepts_only_numbers_with_units(text):
    """Random text: a UnitsError, or a Quantity whose magnitude is float() of the number the
    text starts with; never another exception, never slow (the deadline)."""
    try:
        q = ride.units.parse_quantity(text)
    except ride.UnitsError:
        return
    expected = _float_prefix(text.strip())
    assert expected is not None, text
    assert q.magnitude == expected or (expected != expected and q.magnitude != q.magnitude)


@given(
    st.lists(
        st.sampled_from(["9", "**", "^", "(", ")", "*", "/", "kg", " ", "1", "e", "999", ".", "-"]),
        max_size=30,
    ).map("".join)
)
@settings(max_examples=200, deadline=1000)
def test_grammar_never_evaluates_arithmetic(text):
    """Towers and products of numbers are refused quickly, whatever their arrangement."""
    try:
        q = ride.units.parse_quantity(text)
    except ride.UnitsError:
        return
    assert q.magnitude == _float_prefix(text.strip())


# ---- file types (issue 14): FIFOs, directories, links, sockets; never a real device ---------
# make_special and FILE_KINDS (tests/strategies.py) make each kind in the test's tmp dir.
WRITABLE = {"regular", "symlink-to-regular", "dangling-symlink"}


def _snapshot(d):
    out = {}
    for p in sorted(d.iterdir()):
        st_ = os.lstat(p)
        out[p.name] = (
            st_.st_mode & 0o170000,
            st_.st_ino,
            os.readlink(p) if p.is_symlink() else None,
        )
    return out


@pytest.mark.parametrize("kind", FILE_KINDS)
def test_output_to_every_file_type(tmp_path, monkeypatch, kind):
    """-o on each kind: regular files and links to them are replaced (links kept as links);
    anything else is refused with exit 2 and left exactly as it was; no temporary remains."""
    monkeypatch.chdir(tmp_path)
    close = make_special(kind, tmp_path / "out")
    try:
        before = _snapshot(tmp_path)
        status, _, err = run_cli(["report", "fiesta-s", "-o", "out"])
        after = _snapshot(tmp_path)
    finally:
        close()
    assert "Traceback" not in err and ".tmp" not in err
    assert not any(n.endswith(".tmp") for n in after)
    if kind in WRITABLE:
        assert status == 0, err
        assert (tmp_path / "out").read_text().strip() != "old"
        if "symlink" in kind:
            assert (tmp_path / "out").is_symlink() and after["out"] == before["out"]
    else:
        assert status == 2 and err.startswith("ride: error: cannot write 'out'"), err
        assert after == before


@pytest.mark.parametrize("kind", FILE_KINDS)
def test_vehicle_input_of_every_file_type(tmp_path, kind):
    """A vehicle 'file' of each kind: read if it is (a link to) a regular file, else one
    VehicleFileError; a FIFO never blocks (O_NONBLOCK, refused before reading)."""
    path = tmp_path / "car.toml"
    close = make_special(kind, path)
    try:
        if kind in ("regular", "symlink-to-regular", "hard-link"):
            path.resolve().write_text(FIESTA_TEXT)
            assert ride.Vehicle.from_toml(path) == FIESTA
        else:
            with pytest.raises(ride.VehicleFileError, match="cannot read file"):
                ride.Vehicle.from_toml(path)
    finally:
        close()


# ---- closed and odd streams (issue 14) ------------------------------------------------------
@pytest.mark.parametrize(
    "argv",
    [["examples"], ["report", "fiesta-s"], ["sweep", "fiesta-s", "--vary", "lf=0.8 m:0.9 m:2"]],
)
def test_no_stdout_no_stderr_no_exception(monkeypatch, argv):
    """pythonw, or `ride ... >&- 2>&-`: sys.stdout and sys.stderr are None."""
    monkeypatch.setattr(sys, "stdout", None)
    monkeypatch.setattr(sys, "stderr", None)
    assert cli.main(argv) == 2


@pytest.mark.parametrize("argv", [["examples"], ["report", "fiesta-s"], ["report", "nope"]])
def test_a_closed_stdout_object_is_one_line(argv):
    out = io.StringIO()
    out.close()
    err = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = cli.main(argv)
    assert status == 2 and err.getvalue().count("\n") == 1 and "closed" in err.getvalue()


@given(st.sampled_from(["ascii", "latin-1", "cp1252", "cp437", "utf-16", "koi8-r"]))
@settings(max_examples=6, deadline=None)
def test_any_stdout_encoding_prints_the_examples(encoding):
    raw = io.BytesIO()
    stream = io.TextIOWrapper(raw, encoding=encoding)
    with contextlib.redirect_stdout(stream), contextlib.redirect_stderr(io.StringIO()) as err:
        status = cli.main(["examples"])
    stream.flush()
    assert status == 0 and err.getvalue() == ""
    assert "jaguar-xk150s" in raw.getvalue().decode(encoding)
