"""The bad-input matrix: every public entry point refuses bad input with a ride error.

The matrix is GENERATED. Every public module of ``ride`` is walked (the names in its
``__all__``); every function decorated with :func:`ride.units.quantity` carries ``.units``, a
dict ``argument -> spec`` (``"kg >0"``, ``"N*s/m >=0"``, ``"Hz >=0"``, ``"1"``...). For each
such function a valid call is built from the specs (or taken from :data:`VALID`, the override
table, where a generic guess is not a valid combination), checked to succeed, and then one
argument at a time is replaced by a bad value: wrong dimension, an unparsable string, a plain
number, NaN, +inf, -inf, zero and negative where the spec forbids them, an empty array, NaN
inside an array, a complex value, a list of quantities of mixed dimensions, and array shapes
that do not broadcast. Each must raise the matching :class:`ride.RideError` subclass (which also
subclasses ``TypeError`` for units or ``ValueError`` for values) with a message naming the
argument.

Functions that are not decorated (they take a car, a road class, a PSD...) are listed by hand in
:data:`HAND` with a valid call and the spec their arguments should satisfy, and go through the
same perturbations. Analysis functions get wrong objects for their car/vehicle argument, and
every string option gets a bogus value.

Known defects of other modules are marked ``xfail(strict=True)`` in :data:`KNOWN_DEFECTS`, so a
fix makes the test XPASS and fail until the mark is removed (a test that cannot fail is a
defect; these do fail, on purpose, as soon as the behaviour changes).

``python tests/test_bad_input.py`` prints the counts per category (``docs/reliability.md``).
"""

from __future__ import annotations

import collections
import contextlib
import errno
import importlib
import inspect
import io
import math
import os
import re
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

import ride
from ride import Q_
from ride.errors import ParameterError, RideError, ShapeError, UnitsError
from strategies import make_special

# ---------------------------------------------------------------------------------------------
# the public surface
# ---------------------------------------------------------------------------------------------
#: Modules walked for public functions (``plot`` is optional: matplotlib, may be absent).
MODULES = sorted(ride._MODULES - {"plot", "cli", "units", "errors", "vehicle", "examples"})

JAGUAR = ride.examples.load("jaguar-xk150s")
FIESTA = ride.examples.load("fiesta-s")
CAR = JAGUAR.front_quarter()
#: A quarter car with array-valued fields (shape (2,)).
CAR2 = CAR.replace(ks=Q_([20000.0, 25000.0], "N/m"))


def public_functions():
    """(qualified name, function) for every function in the ``__all__`` of the modules."""
    out = []
    for modname in MODULES:
        mod = importlib.import_module(f"ride.{modname}")
        for name in getattr(mod, "__all__", []):
            obj = getattr(mod, name)
            if inspect.isfunction(obj) or (callable(obj) and hasattr(obj, "units")):
                if inspect.isclass(obj):
                    continue
                out.append((f"{modname}.{name}", obj))
    return out


def quantity_functions():
    """The ``@quantity``-decorated public functions (those with a ``.units`` dict)."""
    return [(q, f) for q, f in public_functions() if isinstance(getattr(f, "units", None), dict)]


# ---------------------------------------------------------------------------------------------
# valid inputs
# ---------------------------------------------------------------------------------------------
def _unit(spec: str) -> str:
    return spec.partition(" ")[0]


def _constraint(spec: str) -> str:
    return spec.partition(" ")[2].strip()


def _is_plain(spec: str) -> bool:
    return _unit(spec) in ("1", "dimensionless", "")


def make(mag, spec):
    """A value of magnitude ``mag`` in the spec's unit (a plain number for "1")."""
    return mag if _is_plain(spec) else Q_(mag, _unit(spec))


def generic_valid(specs: dict) -> dict:
    """A plausible valid call: distinct magnitudes (avoids symmetric special cases)."""
    kw = {}
    for i, (name, spec) in enumerate(specs.items()):
        kw[name] = make(0.3 + 0.05 * i if _is_plain(spec) else 1.0 + 0.25 * i, spec)
    return kw


_R = Q_(0.3, "m")
_H = Q_(0.05, "m")
#: Override table: valid kwargs where the generic guess is not a valid combination.
VALID = {
    # a node of a pure bounce (w^2 = a) is at infinity: take w^2 != a
    "bounce_pitch.node_position": dict(
        b=Q_(1.0, "m/s**2"), omega=Q_(2.0, "rad/s"), a=Q_(1.0, "1/s**2")
    ),
    # the step must be lower than the wheel radius
    "wheel_step.climb_length": dict(R=_R, H=_H),
    "wheel_step.contact_angle": dict(R=_R, H=_H),
    "wheel_step.contact_distance": dict(Ri=Q_(0.31, "m"), Rr=_R, H=_H),
    "wheel_step.impact_acceleration": dict(
        R=_R, V=Q_(5.0, "m/s"), H=_H, K=Q_(2e5, "N/m"), N=Q_(4000.0, "N")
    ),
    "wheel_step.mean_climb_acceleration": dict(R=_R, V=Q_(5.0, "m/s"), H=_H),
    "wheel_step.rigid_hub_height": dict(x=Q_(-0.1, "m"), R=_R, H=_H),
    "wheel_step.vertical_velocity_jump": dict(R=_R, V=Q_(5.0, "m/s"), H=_H),
}

_F = Q_([0.5, 1.0, 2.0], "Hz")
_T_HIST = Q_(np.arange(2000) * 1e-3, "s")
_A_HIST = Q_(np.sin(2 * np.pi * 3 * np.arange(2000) * 1e-3), "m/s**2")
_PROFILE = ride.profile.from_random(Q_(50.0, "m"), Q_(0.1, "m"), "C", seed=1)
_N = Q_([0.05, 0.1, 0.5], "1/m")
#: Undecorated functions: (valid kwargs, {argument: spec it must satisfy}). The specs are what
#: the docstrings promise; arguments not listed (cars, options) are tested separately.
HAND = {
    "road.gillespie_psd": (
        dict(n=_N, G0=Q_(3e-6, "m"), n0=Q_(0.15, "1/m")),
        {"n": "1/m >0", "G0": "m >0", "n0": "1/m >=0"},
    ),
    "road.iso8608_psd": (dict(n=_N, road_class="C"), {"n": "1/m >0"}),
    "road.to_temporal": (
        dict(n=_N, psd=Q_([1e-5, 2e-6, 1e-7], "m**3"), V=Q_(20.0, "m/s")),
        {"n": "1/m >0", "psd": "m**3 >=0", "V": "m/s >0"},
    ),
    "road.acceleration_psd": (
        dict(f=_F, psd_displacement=Q_([1e-4, 1e-5, 1e-6], "m**2/Hz")),
        {"f": "Hz >=0", "psd_displacement": "m**2/Hz >=0"},
    ),
    "road.random_profile": (
        dict(length=Q_(100.0, "m"), dx=Q_(0.5, "m"), road_class="C", seed=1),
        {"length": "m >0", "dx": "m >0"},
    ),
    "response.rms": (dict(f=_F, psd=Q_([1.0, 0.1, 0.001], "m**2/s**4/Hz")), {"f": "Hz >=0"}),
    "response.sprung_acceleration_rms": (
        dict(car=CAR, road_class="C", V=Q_(20.0, "m/s")),
        {"V": "m/s >0"},
    ),
    "response.suspension_travel_rms": (
        dict(car=CAR, road_class="C", V=Q_(20.0, "m/s")),
        {"V": "m/s >0"},
    ),
    "response.dynamic_tire_load_rms": (
        dict(car=CAR, road_class="C", V=Q_(20.0, "m/s")),
        {"V": "m/s >0"},
    ),
    "response.wheel_lift_probability": (
        dict(car=CAR, road_class="C", V=Q_(20.0, "m/s")),
        {"V": "m/s >0"},
    ),
    "response.unbalance_response": (dict(car=CAR, V=Q_(20.0, "m/s")), {"V": "m/s >=0"}),
    "comfort.iso2631_weighting": (dict(f=_F), {"f": "Hz >=0"}),
    "comfort.weighted_rms": (
        dict(f=_F, psd=Q_([0.1, 0.2, 0.1], "m**2/s**4/Hz")),
        {"f": "Hz >=0", "psd": "m**2/s**4/Hz >=0"},
    ),
    "comfort.comfort_reaction": (dict(a_w=Q_(0.5, "m/s**2")), {"a_w": "m/s**2 >=0"}),
    "comfort.weighted_sprung_acceleration": (
        dict(car=CAR, road_class="C", V=Q_(20.0, "m/s")),
        {"V": "m/s >0"},
    ),
    "transmissibility.road_to_sprung": (dict(f=_F, car=CAR), {"f": "Hz >=0"}),
    "transmissibility.road_to_unsprung": (dict(f=_F, car=CAR), {"f": "Hz >=0"}),
    "transmissibility.axle_to_sprung": (dict(f=_F, car=CAR), {"f": "Hz >=0"}),
    "transmissibility.body_to_sprung": (dict(f=_F, car=CAR), {"f": "Hz >=0"}),
    "transmissibility.road_to_suspension_travel": (dict(f=_F, car=CAR), {"f": "Hz >=0"}),
    "transmissibility.road_to_tire_force": (dict(f=_F, car=CAR), {"f": "Hz >=0"}),
    "transmissibility.road_to_sprung_1dof": (
        dict(f=_F, ms=Q_(350.0, "kg"), ks=Q_(2e4, "N/m"), cs=Q_(1000.0, "N*s/m")),
        {"f": "Hz >=0", "ms": "kg >0", "ks": "N/m >0", "cs": "N*s/m >=0"},
    ),
    "shock.shock_table": (
        dict(ms=Q_([300.0, 400.0], "kg"), ks=Q_([2e4, 3e4], "N/m")),
        {"ms": "kg >0", "ks": "N/m >0", "A": "m >=0"},
    ),
    "contact.contact_table": (
        dict(ms=Q_([300.0, 400.0], "kg"), mus=Q_([40.0, 50.0], "kg"), ks=Q_([2e4, 3e4], "N/m")),
        {"ms": "kg >0", "mus": "kg >0", "ks": "N/m >0", "V": "m/s >=0"},
    ),
    "shock.shock_summary": (dict(car=CAR), {"step": "m >=0"}),
    "contact.contact_summary": (dict(car=CAR), {"V": "m/s >=0"}),
    "gyro.engine_gyroscopic_reaction": (
        dict(I=Q_(0.2, "kg*m**2"), engine_speed=Q_(3000.0, "rpm"), yaw_rate=Q_(0.3, "rad/s")),
        {"I": "kg*m**2 >=0", "engine_speed": "rad/s", "yaw_rate": "rad/s"},
    ),
    "gyro.camber_bump_torque": (
        dict(
            I=Q_(1.0, "kg*m**2"),
            V=Q_(20.0, "m/s"),
            rolling_radius=Q_(0.3, "m"),
            camber_change=Q_(2.0, "deg"),
            section_width=Q_(0.185, "m"),
            aspect_ratio=0.65,
        ),
        {
            "I": "kg*m**2 >=0",
            "V": "m/s >0",
            "rolling_radius": "m >0",
            "camber_change": "rad",
            "section_width": "m >0",
            "aspect_ratio": "1 >0",
        },
    ),
    "gyro.gyroscopic_torque_vector": (
        dict(
            I=Q_(0.2, "kg*m**2"),
            spin=Q_([-300.0, 0.0, 0.0], "rad/s"),
            precession=Q_([0.0, 0.0, -0.5], "rad/s"),
        ),
        {"I": "kg*m**2 >=0", "spin": "rad/s", "precession": "rad/s"},
    ),
    "wheel_step.rigid_wheel_step": (
        dict(R=_R, V=Q_(5.0, "m/s"), H=_H),
        {"R": "m >0", "V": "m/s >0", "H": "m >0"},
    ),
    "wheel_step.step_shock": (
        dict(R=_R, V=Q_(5.0, "m/s"), H=_H),
        {"R": "m >0", "V": "m/s >0", "H": "m >0", "K": "N/m >0", "N": "N >0"},
    ),
    "wheel_step.flexiwhl": (
        dict(
            K=Q_(52500.0, "lbf/in"),
            N=Q_(891.7, "lbf"),
            Ri=Q_(14.09, "in"),
            V=Q_(10.0, "mph"),
            Weff=Q_(891.7, "lbf"),
            H=Q_(2.0, "in"),
        ),
        {"K": "N/m >0", "N": "N >0", "Ri": "m >0", "V": "m/s >0", "Weff": "N >0", "H": "m >0"},
    ),
    # comfort in time and profiles (issue 13)
    **{
        f"comfort.{name}": (dict(a=_A_HIST, t=_T_HIST), {"a": "m/s**2", "t": "s"})
        for name in ("crest_factor", "vdv", "weight", "weighted_rms_time")
    },
    **{
        f"comfort.{name}": (
            dict(a=_A_HIST, t=_T_HIST, tau=Q_(0.5, "s")),
            {"a": "m/s**2", "t": "s", "tau": "s >0"},
        )
        for name in ("mtvv", "running_rms", "evaluate")
    },
    "comfort.weighting_filter": (dict(weighting="Wk", fs=Q_(1000.0, "Hz")), {"fs": "Hz >0"}),
    "profile.from_random": (
        dict(length=Q_(100.0, "m"), dx=Q_(0.5, "m"), road_class="C", seed=1),
        {"length": "m >0", "dx": "m >0"},
    ),
    "profile.resample": (dict(profile=_PROFILE, dx=Q_(0.3, "m")), {"dx": "m >0"}),
    "flat_ride.flat_ride": (dict(vehicle=JAGUAR), {"V": "m/s >0", "bump": "m"}),
    "flat_ride.flat_ride_speed": (dict(vehicle=JAGUAR), {"bump": "m"}),
    # issue 12: two-track roads and the full car
    "road.coherence": (
        dict(n=_N, track_width=Q_(1.5, "m")),
        {"n": "1/m >0", "track_width": "m >0", "w": "1 >0"},
    ),
    "road.random_profile_pair": (
        dict(length=Q_(100.0, "m"), dx=Q_(0.5, "m"), road_class="C", track_width=Q_(1.5, "m")),
        {"length": "m >0", "dx": "m >0", "track_width": "m >0"},
    ),
    "full_car.gain": (
        dict(f=_F, vehicle=JAGUAR, V=Q_(20.0, "m/s"), output="acceleration"),
        {"f": "Hz >=0", "V": "m/s >0", "x": "m", "y": "m"},
    ),
    "full_car.response_psd": (
        dict(f=_F, vehicle=JAGUAR, road_class="C", V=Q_(20.0, "m/s"), output="roll"),
        {"f": "Hz >0", "V": "m/s >0"},
    ),
    "full_car.rms": (
        dict(vehicle=JAGUAR, road_class="C", V=Q_(20.0, "m/s"), output="acceleration"),
        {"V": "m/s >0", "x": "m", "y": "m"},
    ),
}

#: Public functions left out of the generic matrices, with the reason.
NOT_GENERIC = {
    "display.get": "takes a unit-system name; test_display.py::test_get_names_the_systems",
    "display.render": "a template and values for it, no units of its own; "
    "test_display.py::test_note_renders_in_either_system",
    "response.h2_norm_squared": "takes polynomial coefficient arrays (plain numbers), no units",
    "response.response_psd": "H is any complex gain and psd_in any unit: only shapes and "
    "NaN are checkable (see test_response_psd_bad_input)",
    "road.cycles_per_metre": "a unit-conversion helper (value, name) tested by test_road.py",
    "gyro.torque_scale_factor": "plain numbers (a scale factor and exponents)",
    "comfort.iso2631_transfer": "returns a transfer-function object; f checked via "
    "iso2631_weighting",
    "comfort.limits_at": "a scalar-frequency table lookup (tested for f only, see below)",
    "wheel_step.elastic_wheel_step": "an ODE integration (seconds per call); its arguments "
    "share the checks of flexiwhl/step_shock",
    "sweeps.cli_sweep": "takes argparse args; tested through the CLI",
    "sweeps.read_csv": "a file reader; tested through the file tests below",
    "sweeps.to_csv": "takes a SweepResult",
    "sweeps.parse_range": "string parser; tested through the CLI (--vary)",
    "sweeps.parse_condition": "string parser; tested in test_design.py (malformed constraints)",
    "design.parse_constraint": "the same parser as sweeps.parse_condition",
    "sweeps.parse_where": "string parser; tested through the CLI (--where) in test_sweeps.py",
    "sweeps.vehicle_at": "takes a sweep result; tested in test_sweeps.py",
    "sweeps.loading_table": "reads Vehicle.loading; tested through the loading sweeps",
    "models.quarter_car": "the float layer (SI arrays, no units); its front end quarter_car_of "
    "is in CAR_FUNCS",
    "models.gain": "takes a models.Model (SI floats); tested in test_models.py",
    "models.modes": "takes a models.Model; tested in test_models.py",
    "models.white_road_variance": "takes a models.Model (SI floats); tested in test_models.py",
    "profile.iri": "takes a Profile (validated when built); tested in test_profile.py",
    "profile.read": "a file reader; bad files tested in test_profile.py",
    "profile.write": "a file writer of a Profile; tested in test_profile.py",
    "simulate.simulate": "takes a car and a Profile; V (zero, negative, units) and the "
    "profile are tested in test_simulate.py::test_bad_input",
    "comfort.weighting_state_space": "takes only the weighting name (see OPTION_CASES)",
    "comfort.weighting_polynomials": "takes only the weighting name (see OPTION_CASES)",
    "half_car.report_section": "a report builder (vehicle, options); tested through the report",
    # issue 12's figure and report builders, not yet in a table on main (noted by the envelope
    # helper): their vehicle, speeds and frequencies go through full_car.gain / rms above
    "models.full_car_si": "the float layer (SI arrays, no units); its front end full_car is in "
    "VEHICLE_FUNCS",
}


# ---------------------------------------------------------------------------------------------
# the perturbations
# ---------------------------------------------------------------------------------------------
def _wrong_unit(spec: str) -> str:
    dim = Q_(1.0, "1" if _is_plain(spec) else _unit(spec)).dimensionality
    for cand in ("s", "m", "kg"):
        if Q_(1.0, cand).dimensionality != dim:
            return cand
    raise AssertionError(spec)


def _bad_values(spec: str, valid):
    """(category, bad value, expected error class) for one argument of spec ``spec``."""
    plain = _is_plain(spec)
    unit = "1" if plain else _unit(spec)
    c = _constraint(spec)
    q = (lambda m: m) if plain else (lambda m: Q_(m, unit))
    vmag = valid if plain else valid.to(unit).magnitude
    one = float(np.ravel(vmag)[0]) if np.size(vmag) else 1.0
    out = [
        ("wrong dimension", Q_(1.0, _wrong_unit(spec)), UnitsError),
        ("unparsable string", "1.0 blargh", UnitsError),
        ("empty array", q(np.array([])), ParameterError),
        ("complex", q(np.asarray(vmag, dtype=float) * (1 + 1j)), ParameterError),
    ]
    if not plain:
        out.append(("plain number", 1.5, UnitsError))
        out.append(
            ("mixed-dimension list", [Q_(1.0, unit), Q_(1.0, _wrong_unit(spec))], UnitsError)
        )
    if c != "any":
        out += [
            ("NaN", q(math.nan), ParameterError),
            ("+inf", q(math.inf), ParameterError),
            ("-inf", q(-math.inf), ParameterError),
            ("NaN inside an array", q(np.array([one, math.nan])), ParameterError),
        ]
    if c == ">0":
        out.append(("zero where forbidden", q(0.0), ParameterError))
    if c in (">0", ">=0"):
        out.append(("negative where forbidden", q(-abs(one) - 1.0), ParameterError))
    return out


def _array(value, n):
    """``value`` (scalar or 1-element-like) repeated to shape (n,)."""
    if isinstance(value, Q_):
        return Q_(np.full(n, float(np.ravel(value.magnitude)[0])), value.units)
    return np.full(n, float(value))


# the cases: (id, category, qualified name, func, kwargs, expected error, names)
Case = collections.namedtuple("Case", "id category qual func kwargs error names")


def _arg_cases(qual, func, valid, specs):
    cases = []
    for name, spec in specs.items():
        base = valid.get(name, make(1.0, spec))
        for category, bad, error in _bad_values(spec, base):
            kw = dict(valid)
            kw[name] = bad
            cases.append(
                Case(f"{qual}-{name}-{category}", category, qual, func, kw, error, (name,))
            )
    # shapes that do not broadcast: the first array-able argument at (2,), each other at (3,)
    names = [n for n in specs if n in valid and np.ndim(getattr(valid[n], "magnitude", 1)) == 0]
    if len(names) >= 2:
        first = names[0]
        scalar_only = qual in SCALAR_ONLY
        for other in names[1:]:
            kw = dict(valid)
            kw[first] = _array(valid[first], 2)
            kw[other] = _array(valid[other], 3)
            cases.append(
                Case(
                    f"{qual}-{first}+{other}-shapes",
                    "non-broadcasting shapes",
                    qual,
                    func,
                    kw,
                    ParameterError if scalar_only else ShapeError,
                    (first,) if scalar_only else (first, other),
                )
            )
    return cases


def decorated_cases():
    cases = []
    for qual, func in quantity_functions():
        valid = VALID.get(qual) or generic_valid(func.units)
        cases += _arg_cases(qual, func, valid, func.units)
    return cases


def hand_cases():
    funcs = dict(public_functions())
    cases = []
    for qual, (valid, specs) in HAND.items():
        cases += _arg_cases(qual, funcs[qual], valid, specs)
    return cases


def _valid_calls():
    calls = [(q, f, VALID.get(q) or generic_valid(f.units)) for q, f in quantity_functions()]
    funcs = dict(public_functions())
    calls += [(q, funcs[q], v) for q, (v, _) in HAND.items()]
    return calls


#: Known defects (case id -> what is wrong); strict xfail so a fix is noticed.
KNOWN_DEFECTS: dict[str, str] = {}
#: Functions that take scalars only: an array is a ParameterError naming the argument.
SCALAR_ONLY = {
    "wheel_step.flexiwhl",
    "road.random_profile",
    "profile.from_random",
    "profile.resample",
    "comfort.weighting_filter",
    "road.random_profile_pair",
}


def _known(case_id):
    """The recorded defect of a case id (exact, or ``qual-*`` for a whole function)."""
    return KNOWN_DEFECTS.get(case_id) or KNOWN_DEFECTS.get(case_id.rsplit("-", 1)[0] + "-*")


def run_cases(cases, check):
    """Run ``check`` on every case; fail listing each unexpected result.

    A case recorded in :data:`KNOWN_DEFECTS` must still fail (strict): when a defect is fixed,
    this reports it so the record is removed.
    """
    failures, fixed = [], []
    for case in cases:
        case_id = case.id if hasattr(case, "id") else case[0]
        try:
            check(case)
        except Exception as exc:  # AssertionError from the checks, or the wrong exception
            if not _known(case_id):
                failures.append(f"{case_id}: {type(exc).__name__}: {exc}"[:400])
        else:
            if _known(case_id):
                fixed.append(case_id)
    assert not failures, "\n".join(failures)
    assert not fixed, f"fixed, remove from KNOWN_DEFECTS: {fixed}"


def _by_function(cases):
    groups = collections.defaultdict(list)
    for c in cases:
        groups[c.qual].append(c)
    return [pytest.param(cs, id=q) for q, cs in sorted(groups.items())]


BUILTIN = {UnitsError: TypeError, ParameterError: ValueError, ShapeError: ValueError}


def check_raises(case):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a numpy RuntimeWarning is a silent NaN in the making
        with pytest.raises(RideError) as info:
            case.func(**case.kwargs)
    err = info.value
    assert isinstance(err, case.error), f"{type(err).__name__}: {err}"
    assert isinstance(err, BUILTIN[case.error])
    msg = str(err)
    for name in case.names:
        assert re.search(rf"\b{re.escape(name)}\b", msg), msg


# ---------------------------------------------------------------------------------------------
# tests: the generated matrices
# ---------------------------------------------------------------------------------------------
def test_the_walk_finds_the_public_surface():
    quals = {q for q, _ in quantity_functions()}
    assert len(quals) > 60
    assert {"quarter_car.bounce_frequency", "damping.damped_frequency", "shock.period"} <= quals
    # every undecorated public function is covered by HAND, the car/option tests or NOT_GENERIC
    undecorated = {q for q, f in public_functions() if not hasattr(f, "units")}
    covered = set(HAND) | set(NOT_GENERIC) | set(CAR_FUNCS) | set(VEHICLE_FUNCS)
    covered |= {q for q, *_ in OPTION_CASES} | set(NO_ARGUMENT_FUNCS)
    missing = sorted(undecorated - covered)
    assert not missing, f"public functions not in any bad-input table: {missing}"


@pytest.mark.parametrize("qual, func, kwargs", [pytest.param(*c, id=c[0]) for c in _valid_calls()])
def test_valid_baseline_call_succeeds(qual, func, kwargs):
    """The matrix is honest only if the unperturbed call works."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        func(**kwargs)


@pytest.mark.parametrize("cases", _by_function(decorated_cases()))
def test_decorated_function_refuses(cases):
    """All the perturbations of one function (run in one test: ~3500 cases in < 1 s)."""
    run_cases(cases, check_raises)


@pytest.mark.parametrize("cases", _by_function(hand_cases()))
def test_undecorated_function_refuses(cases):
    run_cases(cases, check_raises)


# ---------------------------------------------------------------------------------------------
# arguments declared "any" (NaN and inf pass the boundary): inf must not turn into a silent NaN
# ---------------------------------------------------------------------------------------------
def any_cases():
    cases = []
    for qual, func in quantity_functions():
        valid = VALID.get(qual) or generic_valid(func.units)
        for name, spec in func.units.items():
            if _constraint(spec) != "any":
                continue
            for label, bad in (("+inf", math.inf), ("-inf", -math.inf)):
                kw = dict(valid)
                kw[name] = make(bad, spec)
                cases.append(
                    Case(f"{qual}-{name}-{label}", f"{label} where 'any'", qual, func, kw, None, ())
                )
    return cases


def check_no_silent_nan(case):
    """Either a ride error, or a result without NaN and without a numpy RuntimeWarning."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            result = case.func(**case.kwargs)
        except RideError:
            return
    parts = result if isinstance(result, tuple) else (result,)
    for part in parts:
        mag = np.asarray(getattr(part, "magnitude", part))
        if mag.dtype.kind in "fc":
            assert not np.any(np.isnan(mag)), f"NaN from {case.id}"


@pytest.mark.parametrize("cases", _by_function(any_cases()))
def test_infinite_any_argument_gives_no_silent_nan(cases):
    run_cases(cases, check_no_silent_nan)


# ---------------------------------------------------------------------------------------------
# analysis functions: wrong objects for the car / vehicle
# ---------------------------------------------------------------------------------------------
_V = Q_(20.0, "m/s")
#: Functions whose first argument is a QuarterCar: extra valid kwargs.
CAR_FUNCS = {
    "quarter_car.natural_frequencies": {},
    "damping.quarter_car_modes": {},
    "damping.damping_summary": {},
    "shock.shock_summary": {},
    "shock.unsprung_mass_study": {"change": [0.0, 0.5]},
    "contact.contact_summary": {},
    "response.sprung_acceleration_rms": {"road_class": "C", "V": _V},
    "response.suspension_travel_rms": {"road_class": "C", "V": _V},
    "response.dynamic_tire_load_rms": {"road_class": "C", "V": _V},
    "response.wheel_lift_probability": {"road_class": "C", "V": _V},
    "response.unbalance_response": {"V": _V},
    "response.ride_vibration_summary": {},
    "transmissibility.road_to_sprung": {"f": _F},
    "transmissibility.road_to_unsprung": {"f": _F},
    "transmissibility.axle_to_sprung": {"f": _F},
    "transmissibility.body_to_sprung": {"f": _F},
    "transmissibility.road_to_suspension_travel": {"f": _F},
    "transmissibility.road_to_tire_force": {"f": _F},
    "transmissibility.paper_gain": {"f": _F},
    "comfort.weighted_sprung_acceleration": {"road_class": "C", "V": _V},
    "comfort.comfort_summary": {},
    **{f"figures.figure_6_{n}": {} for n in (6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17)},
    "figures.figure_14_1": {},
    "models.quarter_car_of": {},
    "figures.dip_sweep": {"vary": "mus"},
}
#: Functions whose first argument is a Vehicle.
VEHICLE_FUNCS = {
    "bounce_pitch.uncoupled_frequencies": {},
    "bounce_pitch.principal_modes": {},
    "bounce_pitch.bounce_pitch_summary": {},
    "bounce_pitch.half_car": {},
    "conjugate.conjugate_points": {},
    "conjugate.conjugate_summary": {},
    "spring_center.spring_center_of": {},
    "olley.olley_checks": {},
    "models.half_car": {},
    "models.half_car_body": {},
    "half_car.modes": {},
    "half_car.gain": {"f": _F, "V": _V, "output": "pitch"},
    "half_car.response_psd": {"f": _F, "road_class": "C", "V": _V, "output": "pitch"},
    "half_car.rms": {"road_class": "C", "V": _V, "output": "pitch"},
    "half_car.wheel_lift_probability": {"road_class": "C", "V": _V},
    "half_car.half_car_summary": {},
    "half_car.figure_gains": {},
    "half_car.figure_seat_comfort": {},
    "comfort.seat_comfort": {"road_class": "C", "V": _V},
    "flat_ride.flat_ride": {},
    "flat_ride.flat_ride_speed": {},
    "flat_ride.flat_ride_summary": {},
    "reporting.report": {},
    "sweeps.sweep": {"vary": {"sprung_mass": Q_([1000.0, 1200.0], "kg")}},
    "sweeps.paths": {},
    "sweeps.output_names": {},
    "envelope.envelope": {"speeds": ["50 km/h"], "road_classes": "C"},
    "envelope.report_section": {},
    "envelope.heatmap": {"speeds": ["50 km/h"], "road_classes": "C"},
    "design.optimize": {
        "vary": {"front.damping": ("500 N*s/m", "2000 N*s/m")},
        "objective": "front.sprung_acceleration_rms",
    },
    "models.full_car": {},
    "full_car.modes": {},
    "full_car.roll_frequency": {},
    "full_car.gain": {"f": _F, "V": _V, "output": "roll"},
    "full_car.response_psd": {"f": _F, "road_class": "C", "V": _V, "output": "roll"},
    "full_car.rms": {"road_class": "C", "V": _V, "output": "roll"},
    "full_car.full_car_road": {},
    "full_car.roll_mode": {},
    "full_car.figure_roll_gain": {},
    "full_car.figure_coherence": {},
}
#: Functions that accept either (a Vehicle is taken as its average quarter car).
EITHER = {
    "comfort.comfort_summary",
    "comfort.weighted_sprung_acceleration",
    "sweeps.sweep",
    "sweeps.paths",
    "sweeps.output_names",
}
#: ``car=None`` means the paper's own car (not declared as a default in the signature).
ACCEPTS_NONE = {"response.ride_vibration_summary"}
#: Functions without required arguments (the figure-data builders have defaults).
NO_ARGUMENT_FUNCS = {"figures.figure_6_2", "figures.figure_6_3", "profile.sample"}

_WRONG_OBJECTS = {
    "None": None,
    "str": "jaguar-xk150s",
    "int": 3,
    "dict": {"ms": "1 kg"},
    "Quantity": Q_(1.0, "kg"),
}


def _object_cases():
    funcs = dict(public_functions())
    cases = []
    for table, wrong_class in ((CAR_FUNCS, JAGUAR), (VEHICLE_FUNCS, CAR)):
        for qual, extra in table.items():
            func = funcs[qual]
            params = inspect.signature(func).parameters
            argname = next(n for n in ("car", "vehicle", "subject") if n in params)
            bad = dict(_WRONG_OBJECTS)
            if qual not in EITHER:
                bad[type(wrong_class).__name__] = wrong_class
            for label, obj in bad.items():
                # some builders take car=None for the paper's own car
                if label == "None" and (params[argname].default is None or qual in ACCEPTS_NONE):
                    continue
                cases.append((qual, func, argname, label, obj, extra))
    return cases


ObjectCase = collections.namedtuple("ObjectCase", "id qual func argname label obj extra")


def _object_params():
    groups = collections.defaultdict(list)
    for qual, func, argname, label, obj, extra in _object_cases():
        groups[qual].append(
            ObjectCase(f"{qual}-object-{label}", qual, func, argname, label, obj, extra)
        )
    return [pytest.param(cs, id=q) for q, cs in sorted(groups.items())]


def _check_object(case):
    with pytest.raises(RideError) as info:
        case.func(**{case.argname: case.obj}, **case.extra)
    assert isinstance(info.value, (TypeError, ValueError))
    assert f"'{case.argname}'" in str(info.value), str(info.value)


@pytest.mark.parametrize("cases", _object_params())
def test_analysis_function_refuses_wrong_object(cases):
    run_cases(cases, _check_object)


# ---------------------------------------------------------------------------------------------
# string options: a bogus value is a ParameterError naming the option
# ---------------------------------------------------------------------------------------------
_B = Q_(2.0, "in")
OPTION_CASES = [
    ("damping.damped_frequency", dict(fn=Q_(1.0, "Hz"), zeta=0.3), "overdamped"),
    (
        "damping.damping_ratio",
        dict(c=Q_(1e3, "N*s/m"), k=Q_(2e4, "N/m"), m=Q_(300, "kg")),
        "method",
    ),
    ("damping.quarter_car_modes", dict(car=CAR), "method"),
    (
        "quarter_car.tire_split_factor",
        generic_valid(ride.quarter_car.tire_split_factor.units),
        "method",
    ),
    ("bounce_pitch.principal_modes", dict(vehicle=JAGUAR), "method"),
    (
        "bounce_pitch.principal_frequencies",
        generic_valid(ride.bounce_pitch.principal_frequencies.units),
        "method",
    ),
    ("conjugate.conjugate_points", dict(vehicle=JAGUAR), "method"),
    ("conjugate.conjugate_r", generic_valid(ride.conjugate.conjugate_r.units), "method"),
    ("road.iso8608_psd", dict(n=_N, road_class="C"), "road_class"),
    ("road.iso8608_psd", dict(n=_N, road_class="C"), "value"),
    ("road.iso8608_roughness", dict(road_class="C"), "road_class"),
    ("road.gillespie_g0", dict(road_class="C"), "road_class"),
    (
        "road.random_profile",
        dict(length=Q_(10, "m"), dx=Q_(0.5, "m"), road_class="C"),
        "road_class",
    ),
    ("response.road_velocity_level", dict(road_class="C", V=_V), "road_class"),
    ("response.sprung_acceleration_rms", dict(car=CAR, road_class="C", V=_V), "road_class"),
    ("response.sprung_acceleration_rms", dict(car=CAR, road_class="C", V=_V), "value"),
    ("figures.figure_6_2", dict(road_class="C"), "road_class"),
    ("figures.figure_6_3", dict(road_class="C"), "road_class"),
    ("comfort.iso2631_weighting", dict(f=_F), "weighting"),
    ("comfort.weighted_rms", dict(f=_F, psd=Q_([0.1, 0.2, 0.1], "m**2/s**4/Hz")), "weighting"),
    ("comfort.comfort_reaction", dict(a_w=Q_(0.5, "m/s**2")), "rule"),
    ("comfort.comfort_summary", dict(car=CAR), "weighting"),
    ("comfort.weighting_state_space", {}, "weighting"),
    ("comfort.weighting_polynomials", {}, "weighting"),
    ("comfort.weighted_sprung_acceleration", dict(car=CAR, road_class="C", V=_V), "method"),
    ("comfort.seat_comfort", dict(vehicle=JAGUAR, road_class="C", V=_V), "rule"),
    ("comfort.seat_comfort", dict(vehicle=JAGUAR, road_class="C", V=_V), "value"),
    ("comfort.seat_comfort", dict(vehicle=JAGUAR, road_class="C", V=_V), "model"),
    ("half_car.rms", dict(vehicle=JAGUAR, road_class="C", V=_V, output="pitch"), "output"),
    ("half_car.rms", dict(vehicle=JAGUAR, road_class="C", V=_V, output="pitch"), "weighting"),
    ("half_car.gain", dict(f=_F, vehicle=JAGUAR, V=_V, output="pitch"), "output"),
    ("gyro.engine_gyroscopic_reaction", HAND["gyro.engine_gyroscopic_reaction"][0], "layout"),
    ("gyro.engine_gyroscopic_reaction", HAND["gyro.engine_gyroscopic_reaction"][0], "rotation"),
    ("flat_ride.flat_ride", dict(vehicle=JAGUAR), "quarter"),
    ("transmissibility.paper_gain", dict(f=_F, car=CAR), "which"),
    ("transmissibility.paper_gain", dict(f=_F, car=CAR), "symbols"),
    ("wheel_step.flexiwhl", HAND["wheel_step.flexiwhl"][0], "method"),
    ("road.random_profile_pair", HAND["road.random_profile_pair"][0], "road_class"),
    ("full_car.roll_frequency", dict(vehicle=JAGUAR), "method"),
    ("full_car.rms", HAND["full_car.rms"][0], "output"),
    ("full_car.rms", HAND["full_car.rms"][0], "road_class"),
    ("full_car.rms", HAND["full_car.rms"][0], "coherence"),
    ("full_car.rms", HAND["full_car.rms"][0], "weighting"),
    ("full_car.gain", HAND["full_car.gain"][0], "coherence"),
]


@pytest.mark.parametrize(
    "qual, kwargs, option",
    [
        pytest.param(
            q,
            k,
            o,
            id=f"{q}-{o}",
            marks=[pytest.mark.xfail(strict=True, reason=KNOWN_DEFECTS[f"{q}-{o}"])]
            if f"{q}-{o}" in KNOWN_DEFECTS
            else [],
        )
        for q, k, o in OPTION_CASES
    ],
)
@pytest.mark.parametrize("bogus", ["bogus", 7])
def test_bogus_option_is_refused(qual, kwargs, option, bogus):
    func = dict(public_functions())[qual]
    kw = dict(kwargs)
    kw[option] = bogus
    with pytest.raises(RideError) as info:
        func(**kw)
    assert isinstance(info.value, (ValueError, TypeError))
    assert f"'{option}'" in str(info.value) or option in str(info.value), str(info.value)


def test_options_are_valid_without_the_bogus_value():
    funcs = dict(public_functions())
    for qual, kwargs, _ in OPTION_CASES:
        funcs[qual](**kwargs)


def test_response_psd_shapes():
    with pytest.raises(ShapeError, match="psd_in"):
        ride.response.response_psd(np.ones(3), Q_(np.ones(4), "m**2/Hz"))


def test_response_psd_bad_input():
    H = np.ones(3)
    with pytest.raises(ParameterError):
        ride.response.response_psd(H, Q_([1.0, math.nan, 1.0], "m**2/Hz"))


def test_limits_at_bad_frequency():
    with pytest.raises(UnitsError, match="'f'"):
        ride.comfort.limits_at(Q_(1.0, "m"))
    with pytest.raises(ParameterError, match="'f'"):
        ride.comfort.limits_at(Q_(math.nan, "Hz"))


# ---------------------------------------------------------------------------------------------
# the dataclasses: constructor fields, from_dict keys, TOML files
# ---------------------------------------------------------------------------------------------
FRONT = FIESTA.front
VEHICLE_FIELDS = {
    "sprung_mass": "kg >0",
    "wheelbase": "m >0",
    "lf": "m >0",
    "pitch_inertia": "kg*m**2 >0",
}


def _quarter_kwargs():
    return {k: getattr(CAR, k) for k in ride.QuarterCar._SPECS}


def _axle_kwargs():
    return {k: getattr(FRONT, k) for k in ride.Axle._SPECS}


def _vehicle_kwargs():
    return dict(
        sprung_mass=JAGUAR.sprung_mass,
        wheelbase=JAGUAR.wheelbase,
        lf=JAGUAR.lf,
        front=JAGUAR.front,
        rear=JAGUAR.rear,
        pitch_inertia=JAGUAR.pitch_inertia,
    )


def field_cases():
    """The bad values of every field of QuarterCar, Axle and Vehicle (constructor)."""
    cases = []
    tables = (
        ("QuarterCar", ride.QuarterCar, _quarter_kwargs(), ride.QuarterCar._SPECS),
        ("Axle", ride.Axle, _axle_kwargs(), ride.Axle._SPECS),
        ("Vehicle", ride.Vehicle, _vehicle_kwargs(), VEHICLE_FIELDS),
    )
    for owner, cls, valid, specs in tables:
        cases += _arg_cases(owner, cls, valid, specs)
    return cases


def test_valid_dataclasses_build():
    ride.QuarterCar(**_quarter_kwargs())
    ride.Axle(**_axle_kwargs())
    ride.Vehicle(**_vehicle_kwargs())


@pytest.mark.parametrize("cases", _by_function(field_cases()))
def test_dataclass_field_refuses(cases):
    run_cases(cases, check_raises)


def _vehicle_with(**changes):
    kw = _vehicle_kwargs()
    kw.update(changes)
    return ride.Vehicle(**kw)


@pytest.mark.parametrize(
    "changes, error, words",
    [
        (dict(lf=JAGUAR.wheelbase), ParameterError, ["'lf'", "wheelbase"]),
        (dict(lf=JAGUAR.wheelbase * 1.5), ParameterError, ["'lf'", "wheelbase"]),
        (dict(lf=Q_(0.0, "m")), ParameterError, ["'lf'"]),
        (dict(lf=Q_([1.0, 3.0], "m")), ParameterError, ["'lf'"]),  # one element outside
        (dict(pitch_radius_of_gyration=Q_(1.0, "m")), ParameterError, ["both"]),
        (dict(pitch_inertia=None), ParameterError, ["neither"]),
        (dict(front={}), ParameterError, ["'front'", "Axle"]),
        (dict(rear=CAR), ParameterError, ["'rear'", "Axle"]),
        (dict(name=3), ParameterError, ["'name'"]),
        (dict(wheelbase=Q_([2.5, 2.6], "m"), lf=Q_([1.0, 1.1, 1.2], "m")), ShapeError, ["lf"]),
        (
            dict(
                front=FRONT.replace(wheel_rate=Q_([1e4, 2e4], "N/m")), lf=Q_([1.0, 1.1, 1.2], "m")
            ),
            ShapeError,
            ["front.wheel_rate", "lf"],
        ),
    ],
    ids=lambda v: None if isinstance(v, dict) else str(v),
)
def test_vehicle_combinations_refused(changes, error, words):
    with pytest.raises(error) as info:
        _vehicle_with(**changes)
    for w in words:
        assert w in str(info.value)


def test_payload_moving_the_cg_outside_is_refused():
    with pytest.raises(ParameterError, match="not between the axles"):
        FIESTA.with_payload(Q_(10000.0, "kg"), Q_(10.0, "m"))
    with pytest.raises(UnitsError, match="'mass'"):
        FIESTA.with_payload(Q_(1.0, "m"), FIESTA.lf)
    with pytest.raises(ParameterError, match="'mass'"):
        FIESTA.with_payload(Q_(-1.0, "kg"), FIESTA.lf)


def test_replace_with_unknown_field_is_a_ride_error():
    with pytest.raises(RideError, match="bogus"):
        CAR.replace(bogus=1)


# ---- from_dict -------------------------------------------------------------------------------
QUARTER_DICT = CAR.to_dict()
VEHICLE_DICT = JAGUAR.to_dict()
#: wrong types of a value, as TOML or a user's dict can give them
WRONG_TYPES = {
    "int": 3,
    "float": 2.5,
    "bool": True,
    "table": {"value": 1},
    "empty list": [],
    "date": __import__("datetime").date(1958, 1, 1),
    "list of mixed dimensions": ["1 kg", "1 m"],
}
#: bad quantity strings: (label, text for a mass / a rate, must also hold for optional keys)
BAD_STRINGS = [
    ("wrong dimension", "1 s"),
    ("junk", "heavy"),
    ("NaN", "nan {u}"),
    ("infinite", "1e400 {u}"),
    ("negative", "-1 {u}"),
    ("empty string", ""),
    ("offset unit", "10 degC"),
    ("unparsable number", "1/0 {u}"),
    ("huge integer", "2**10000 {u}"),  # was an OverflowError from float()
]
_SI = {"kg >0": "kg", "N/m >0": "N/m", "N*s/m >=0": "N*s/m", "m >0": "m", "kg*m**2 >0": "kg*m**2"}


def _flat_keys(d, prefix=""):
    """(dotted key, spec) of every quantity key of a vehicle/quarter-car dict."""
    specs = {
        **ride.QuarterCar._SPECS,
        **ride.Axle._SPECS,
        **VEHICLE_FIELDS,
        "pitch_radius_of_gyration": "m >0",
    }
    out = []
    for k, v in d.items():
        if isinstance(v, dict):
            out += _flat_keys(v, prefix + k + ".")
        elif k in specs:
            out.append((prefix + k, specs[k]))
    return out


def _set(d, dotted, value=None, *, delete=False):
    d = __import__("copy").deepcopy(d)
    *parents, last = dotted.split(".")
    node = d
    for p in parents:
        node = node[p]
    if delete:
        del node[last]
    else:
        node[last] = value
    return d


FileCase = collections.namedtuple("FileCase", "id category qual func data words")


def dict_cases():
    cases = []
    tables = (
        ("QuarterCar.from_dict", ride.QuarterCar.from_dict, QUARTER_DICT, {"cs", "ct"}),
        ("Vehicle.from_dict", ride.Vehicle.from_dict, VEHICLE_DICT, {"damping", "tire_damping"}),
    )
    for qual, func, base, optional in tables:
        for key, spec in _flat_keys(base):
            unit = _SI[spec]
            short = key.rsplit(".", 1)[-1]
            if short not in optional and short not in ("pitch_inertia",):
                cases.append(
                    FileCase(
                        f"{qual}-{key}-missing",
                        "missing key",
                        qual,
                        func,
                        _set(base, key, delete=True),
                        [key],
                    )
                )
            for label, value in WRONG_TYPES.items():
                cases.append(
                    FileCase(
                        f"{qual}-{key}-{label}",
                        "wrong type of value",
                        qual,
                        func,
                        _set(base, key, value),
                        [key],
                    )
                )
            for label, text in BAD_STRINGS:
                if label == "negative" and spec.endswith(">=0"):
                    continue
                cases.append(
                    FileCase(
                        f"{qual}-{key}-{label}",
                        "bad quantity string",
                        qual,
                        func,
                        _set(base, key, text.format(u=unit)),
                        [short],
                    )
                )
            if spec.endswith(">0"):
                cases.append(
                    FileCase(
                        f"{qual}-{key}-zero",
                        "bad quantity string",
                        qual,
                        func,
                        _set(base, key, f"0 {unit}"),
                        [short],
                    )
                )
        # unknown keys at every level, and tables where a value is due
        for where in ["", *(k + "." for k, v in base.items() if isinstance(v, dict))]:
            cases.append(
                FileCase(
                    f"{qual}-{where}bogus-unknown",
                    "unknown key",
                    qual,
                    func,
                    _set(base, where + "bogus", "1 kg"),
                    [where + "bogus"],
                )
            )
    # both mass and weight ("duplicated" in meaning)
    for qual, func, base, key, alt in (
        ("QuarterCar.from_dict", ride.QuarterCar.from_dict, QUARTER_DICT, "ms", "sprung_weight"),
        ("QuarterCar.from_dict", ride.QuarterCar.from_dict, QUARTER_DICT, "mus", "unsprung_weight"),
        ("Vehicle.from_dict", ride.Vehicle.from_dict, VEHICLE_DICT, "sprung_mass", "sprung_weight"),
        (
            "Vehicle.from_dict",
            ride.Vehicle.from_dict,
            VEHICLE_DICT,
            "front.unsprung_mass",
            "front.unsprung_weight",
        ),
    ):
        cases.append(
            FileCase(
                f"{qual}-{key}+{alt}",
                "mass and weight both given",
                qual,
                func,
                _set(base, alt, "1000 N"),
                [key, alt],
            )
        )
    v = VEHICLE_DICT
    more = [
        ("lf-equal-wheelbase", "lf outside the wheelbase", _set(v, "lf", v["wheelbase"]), ["lf"]),
        ("lf-beyond", "lf outside the wheelbase", _set(v, "lf", "100 m"), ["lf"]),
        (
            "both-inertia",
            "both or neither inertia form",
            _set(v, "pitch_radius_of_gyration", "1 m"),
            ["both"],
        ),
        (
            "neither-inertia",
            "both or neither inertia form",
            _set(v, "pitch_inertia", delete=True),
            ["neither"],
        ),
        ("front-missing", "missing key", _set(v, "front", delete=True), ["front"]),
        ("front-not-table", "wrong type of value", _set(v, "front", "soft"), ["front"]),
        ("rear-list", "wrong type of value", _set(v, "rear", [1, 2]), ["rear"]),
        ("name-int", "wrong type of value", _set(v, "name", 3), ["name"]),
        ("notes-list", "wrong type of value", _set(v, "notes", ["a"]), ["notes"]),
        ("top-not-table", "wrong type of value", [1, 2], ["top level"]),
        ("non-string-key", "unknown key", {**v, 1: "x"}, ["1"]),
    ]
    cases += [
        FileCase(f"Vehicle.from_dict-{i}", c, "Vehicle.from_dict", ride.Vehicle.from_dict, d, w)
        for i, c, d, w in more
    ]
    return cases


def _check_file_case(case):
    with pytest.raises(ride.VehicleFileError) as info:
        case.func(case.data)
    assert isinstance(info.value, ValueError)
    msg = str(info.value)
    for w in case.words:
        assert w in msg, msg


@pytest.mark.parametrize("cases", _by_function(dict_cases()))
def test_from_dict_refuses(cases):
    run_cases(cases, _check_file_case)


def test_bundled_dicts_round_trip():
    assert ride.QuarterCar.from_dict(QUARTER_DICT) == CAR
    assert ride.Vehicle.from_dict(VEHICLE_DICT) == JAGUAR


# ---- TOML files ------------------------------------------------------------------------------
_GOOD_TOML = ride.examples.path("fiesta-s").read_text()
TOML_CASES = {
    "duplicated key": (_GOOD_TOML.replace("[front]", 'wheelbase = "3 m"\n[front]'), ["line"]),
    "duplicated table": (_GOOD_TOML + '\n[front]\nwheel_rate = "1 N/m"\n', ["line"]),
    "duplicated key in a table": (
        _GOOD_TOML.replace("[rear]\n", '[rear]\ntire_rate = "1 N/m"\n'),
        ["line"],
    ),
    "not TOML": ("this is not toml", ["not valid TOML"]),
    "unterminated string": ('name = "x', ["not valid TOML"]),
    "binary": (b"\xff\xfe\x00\x01", ["UTF-8"]),
    "empty file": ("", ["missing"]),
    "quantity as a number": (
        _GOOD_TOML.replace('wheelbase = "7.5 ft"', "wheelbase = 7.5"),
        ["wheelbase"],
    ),
    "lf outside": (_GOOD_TOML.replace('lf = "2.78 ft"', 'lf = "8 ft"'), ["lf"]),
    "both inertia forms": (
        _GOOD_TOML.replace("[front]", 'pitch_inertia = "100 kg*m**2"\n[front]'),
        ["both"],
    ),
    "unknown key": (_GOOD_TOML.replace("[front]", 'colour = "red"\n[front]'), ["colour"]),
}


@pytest.mark.parametrize("label", sorted(TOML_CASES))
@pytest.mark.parametrize("cls", [ride.Vehicle, ride.QuarterCar], ids=["Vehicle", "QuarterCar"])
def test_bad_toml_file_refused(tmp_path, label, cls):
    text, words = TOML_CASES[label]
    path = tmp_path / "car.toml"
    (path.write_bytes if isinstance(text, bytes) else path.write_text)(text)
    with pytest.raises(ride.VehicleFileError) as info:
        cls.from_toml(path)
    msg = str(info.value)
    assert str(path) in msg, msg  # the file is named
    if cls is ride.Vehicle:
        for w in words:
            assert w in msg, msg


@pytest.mark.parametrize("where", ["missing.toml", "a-directory"])
def test_unreadable_file_refused(tmp_path, where):
    (tmp_path / "a-directory").mkdir()
    with pytest.raises(ride.VehicleFileError, match="cannot read"):
        ride.Vehicle.from_toml(tmp_path / where)


def test_from_toml_of_a_non_path_is_a_ride_error():
    with pytest.raises(RideError):
        ride.Vehicle.from_toml(None)


def test_unknown_bundled_vehicle():
    with pytest.raises(ride.VehicleFileError, match="bogus"):
        ride.examples.load("bogus")


# ---------------------------------------------------------------------------------------------
# the command line: exit status 2, the error on stderr, no traceback, no stray file
# ---------------------------------------------------------------------------------------------
def run_cli(args):
    """Run ``ride.cli.main`` in-process; (status, stdout, stderr). A traceback is a failure."""
    import contextlib
    import io

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = ride.cli.main(args)
        except SystemExit as exc:  # argparse
            status = exc.code
    return status, out.getvalue(), err.getvalue()


def _bad_vehicle_file(tmp):
    p = tmp / "bad.toml"
    p.write_text(_GOOD_TOML.replace('lf = "2.78 ft"', 'lf = "8 ft"'))
    return str(p)


# (id, argv with {tmp} and {bad} placeholders, argparse error?)
CLI_CASES = [
    ("no command", [], "help"),
    ("unknown command", ["fly"], True),
    ("examples extra argument", ["examples", "x"], True),
    ("report unknown vehicle", ["report", "no-such-car"], False),
    ("report missing file", ["report", "{tmp}/missing.toml"], False),
    ("report directory", ["report", "{tmp}"], False),
    ("report bad vehicle file", ["report", "{bad}"], False),
    ("report bad --format", ["report", "fiesta-s", "--format", "pdf"], True),
    ("report bad --units", ["report", "fiesta-s", "--units", "cgs"], True),
    ("report --speed junk", ["report", "fiesta-s", "--speed", "fast"], False),
    ("report --speed wrong dimension", ["report", "fiesta-s", "--speed", "1 kg"], False),
    ("report --speed NaN", ["report", "fiesta-s", "--speed", "nan mph"], False),
    ("report --step negative", ["report", "fiesta-s", "--step", "-1 in"], False),
    ("report -o into missing dir", ["report", "fiesta-s", "-o", "{tmp}/no/dir/r.txt"], False),
    ("sweep without --vary", ["sweep", "fiesta-s"], True),
    ("sweep --vary without =", ["sweep", "fiesta-s", "--vary", "lf"], False),
    ("sweep --vary unknown path", ["sweep", "fiesta-s", "--vary", "bogus=1 m:2 m:3"], False),
    ("sweep --vary bad range", ["sweep", "fiesta-s", "--vary", "lf=xyz"], False),
    ("sweep --vary N=0", ["sweep", "fiesta-s", "--vary", "lf=1 m:1.2 m:0"], False),
    ("sweep --vary wrong dimension", ["sweep", "fiesta-s", "--vary", "lf=1 kg:2 kg:3"], False),
    ("sweep --vary lf outside", ["sweep", "fiesta-s", "--vary", "lf=1 m:20 m:3"], False),
    (
        "sweep --vary twice",
        ["sweep", "fiesta-s", "--vary", "lf=1 m:1.1 m:2", "--vary", "lf=1 m:1.1 m:2"],
        False,
    ),
    (
        "sweep bad --outputs",
        ["sweep", "fiesta-s", "--vary", "lf=1 m:1.1 m:2", "--outputs", "bogus"],
        False,
    ),
    ("sweep unknown vehicle", ["sweep", "nope", "--vary", "lf=1 m:1.1 m:2"], False),
    ("plot unknown figure", ["plot", "fiesta-s", "no-such-figure", "-o", "{tmp}/x.png"], False),
    ("plot unknown vehicle", ["plot", "nope", "fig", "-o", "{tmp}/x.png"], False),
    # issue 14
    ("report -o ''", ["report", "fiesta-s", "-o", ""], False),
    ("report -o a directory", ["report", "fiesta-s", "-o", "{tmp}"], False),
    ("report -o .", ["report", "fiesta-s", "-o", "."], False),
    ("report -o its input", ["report", "{good}", "-o", "{good}"], False),
    (
        "sweep --output its input",
        ["sweep", "{good}", "--vary", "lf=1 m:1.1 m:2", "-o", "{good}"],
        False,
    ),
    ("report --speed decimal comma", ["report", "fiesta-s", "--speed", "1,5 km/h"], False),
    ("report --speed a list", ["report", "fiesta-s", "--speed", "[60, 70] mph"], False),
    ("report --speed a range", ["report", "fiesta-s", "--speed", "60 mph:70 mph:3"], False),
    ("report --speed no number", ["report", "fiesta-s", "--speed", "mph"], False),
    ("report --step thousands", ["report", "fiesta-s", "--step", "1 414 mm"], False),
    (
        "sweep --vary power tower",
        ["sweep", "fiesta-s", "--vary", "sprung_mass=9**9**9 kg:2000 kg:3"],
        False,
    ),
    ("sweep --vary huge N", ["sweep", "fiesta-s", "--vary", "lf=1 m:1.1 m:1000000000000"], False),
    (
        "sweep too many points",
        [
            "sweep",
            "fiesta-s",
            "--vary",
            "lf=1 m:1.1 m:10000",
            "--vary",
            "sprung_mass=1 kg:2 kg:1000",
        ],
        False,
    ),
    ("report a nested file", ["report", "{deep}"], False),
]

CliCase = collections.namedtuple("CliCase", "id argv usage")


def _good_vehicle_file(tmp):
    p = tmp / "good.toml"
    p.write_text(_GOOD_TOML)
    return str(p)


def _deep_vehicle_file(tmp):
    p = tmp / "deep.toml"
    p.write_text("x = " + "[" * 5000 + "]" * 5000 + "\n")
    return str(p)


def _check_cli(case, tmp_path):
    files = {"bad": _bad_vehicle_file(tmp_path), "good": _good_vehicle_file(tmp_path)}
    files["deep"] = _deep_vehicle_file(tmp_path)
    good_before = Path(files["good"]).read_text()
    argv = [a.format(tmp=tmp_path, **files) for a in case.argv]
    before = sorted(p.name for p in tmp_path.iterdir())
    try:
        status, _out, err = run_cli(argv)
    except Exception as exc:  # an exception escaping main() is a traceback for the user
        raise AssertionError(f"traceback: {type(exc).__name__}: {exc}") from None
    assert status == 2, (status, err)
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    if case.usage == "help":  # the help text, on stderr
        assert "usage:" in err
    elif case.usage:  # argparse: usage lines, then one error line
        assert lines and "error:" in lines[-1], err
    else:
        assert len(lines) == 1 and lines[0].startswith("ride: error: "), err
    if "-o" in case.argv:
        target = case.argv[case.argv.index("-o") + 1].format(tmp=tmp_path, **files)
        assert ".tmp" not in err, err  # never the temporary file's name
        if "missing dir" in case.id:  # the write itself failed: name the user's path
            assert target in err, err
    after = sorted(p.name for p in tmp_path.iterdir())
    assert after == before, "a file was written or deleted on error"
    assert Path(files["good"]).read_text() == good_before, "the input file was overwritten"


def test_cli_user_errors(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    cases = [CliCase(f"cli-{i}", argv, usage) for i, argv, usage in CLI_CASES]
    run_cases(cases, lambda c: _check_cli(c, tmp_path))


def test_cli_debug_shows_the_traceback():
    with pytest.raises(RideError):
        ride.cli.main(["--debug", "report", "no-such-car"])


def test_cli_real_process_has_no_traceback(tmp_path):
    import subprocess
    import sys

    proc = subprocess.run(
        [sys.executable, "-m", "ride", "report", _bad_vehicle_file(tmp_path)],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=tmp_path,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert proc.stderr.startswith("ride: error: ") and proc.stderr.count("\n") == 1


# ---------------------------------------------------------------------------------------------
# issue 14: the quantity grammar, files and streams, numeric limits, work budgets
# ---------------------------------------------------------------------------------------------
#: Strings the grammar refuses (pint read most of them as something else), for a mass.
GRAMMAR_STRINGS = [
    "1,5 kg",
    "1.414,3 kg",
    "1,414.3 kg",
    "1 414 kg",
    "1_000 kg",
    "[60, 70] kg",
    "kg",
    "9**9**9 kg",
    "2**10000 kg",
    "10**6 kg",
    "2 ^ 3 kg",
    "1/3 kg",
    "1 kg m",
    "1 kg²",
    "1 kg·m/m",
    "1 kg**99",
    "1 kg**0.5",
    "1 kg:2 kg:3",
    "1 (kg",
    "1 kg*",
    "__import__('os') kg",
    "1 kg; 2",
]
#: Entry points that read a mass string: (label, call).
GRAMMAR_ENTRIES = {
    "API argument": lambda t: ride.quarter_car.bounce_frequency(t, "1 N/m"),
    "vehicle file value": lambda t: ride.Vehicle.from_dict({**VEHICLE_DICT, "sprung_mass": t}),
    "sweep value": lambda t: ride.sweep(
        JAGUAR, {"sprung_mass": [t]}, ["dynamic_index"], as_xarray=False
    ),
    "sweep range": lambda t: ride.sweep(
        JAGUAR,
        {"sprung_mass": f"{t.replace(':', ' ')}:2000 kg:3"},
        ["dynamic_index"],
        as_xarray=False,
    ),
}


def grammar_cases():
    return [
        (f"grammar-{entry}-{text}", entry, text)
        for entry in GRAMMAR_ENTRIES
        for text in GRAMMAR_STRINGS
    ]


def _check_grammar(case):
    _, entry, text = case
    with pytest.raises((UnitsError, ride.VehicleFileError)) as info:
        GRAMMAR_ENTRIES[entry](text)
    assert "could not parse" in str(info.value) or "number" in str(info.value), info.value


@pytest.mark.parametrize("entry", sorted(GRAMMAR_ENTRIES))
def test_the_grammar_refuses_at_every_entry(entry):
    run_cases([c for c in grammar_cases() if c[1] == entry], _check_grammar)


def _refused(error, words=()):
    """A check: the call raises ``error`` with every one of ``words`` in its message."""

    def check(call):
        with pytest.raises(error) as info:
            call()
        for w in words:
            assert w in str(info.value), info.value

    return check


def _finite_or_refused(call):
    """Finite physical inputs: a finite result, or a ParameterError (never NaN or inf)."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", RuntimeWarning)
            out = call()
    except ParameterError:
        return
    mag = out.magnitude if hasattr(out, "magnitude") else out
    assert np.all(np.isfinite(mag)), out


_OTHER = __import__("pint").UnitRegistry()
_OTHER.define("smoot = 1.7018 m")


def _wheel_rate_angle(q):
    return lambda: ride.quarter_car.wheel_rate(Q_(2e4, "N/m"), 0.8, inclination=q)


#: (category, expected, id, call, check): the values of issue 14's defects 9-11.
VALUE_CASES = [
    *(
        (
            "value: not an angle for an angle",
            "UnitsError",
            f"angle-{u or 'bare'}",
            _wheel_rate_angle(Q_(0.3, u)),
            _refused(UnitsError, ["inclination", "angle"]),
        )
        for u in ("neper", "dB", "percent", "", "ppm", "octave")
    ),
    *(
        (
            "value: logarithmic or offset unit",
            "UnitsError",
            f"log-{u}",
            lambda u=u: ride.quarter_car.wheel_rate(Q_(2e4, "N/m"), Q_(0.8, u)),
            _refused(UnitsError, ["motion_ratio"]),
        )
        for u in ("dB", "neper", "decade", "octave")
    ),
    (
        "value: logarithmic or offset unit",
        "UnitsError",
        "offset-degC",
        lambda: ride.quarter_car.bounce_frequency(Q_(300, "kg"), Q_(20, "degC")),
        _refused(UnitsError, ["offset"]),
    ),
    *(
        (
            "value: masked array",
            "ParameterError",
            f"masked-{name}",
            call,
            _refused(ParameterError, ["masked"]),
        )
        for name, call in {
            "ms": lambda: ride.quarter_car.bounce_frequency(
                Q_(np.ma.masked_array([300.0, 1.0], [0, 1]), "kg"), Q_(2e4, "N/m")
            ),
            "ks": lambda: ride.quarter_car.bounce_frequency(
                Q_(300.0, "kg"), Q_(np.ma.masked_array([2e4]), "N/m")
            ),
            "f": lambda: ride.comfort.iso2631_weighting(Q_(np.ma.masked_array([1.0, 2.0]), "Hz")),
            "zeta": lambda: ride.damping.damped_frequency(
                Q_(1.0, "Hz"), np.ma.masked_array([0.2, 0.3], [1, 0])
            ),
        }.items()
    ),
    (
        "value: unit of another registry",
        "UnitsError",
        "foreign-smoot",
        lambda: ride.shock.static_deflection(Q_(300, "kg"), _OTHER.Quantity(2e4, "N/smoot")),
        _refused(UnitsError, ["smoot"]),
    ),
    (
        "value: dimensioned scale factor",
        "UnitsError",
        "torque_scale_factor-m",
        lambda: ride.gyro.torque_scale_factor(Q_(2, "m")),
        _refused(UnitsError, ["scale"]),
    ),
    *(
        (
            "value: finite inputs, non-finite result",
            "finite result or ParameterError",
            f"weighting-{w}-{f:g}",
            lambda w=w, f=f: ride.comfort.iso2631_weighting(Q_(f, "Hz"), w),
            _finite_or_refused,
        )
        for w in sorted(ride.comfort.WEIGHTINGS)
        for f in (1e77, 1e200, 1.7e308)
    ),
    *(
        (
            "value: finite inputs, non-finite result",
            "finite result or ParameterError",
            f"{name}-{f:g}",
            lambda name=name, f=f: getattr(ride.transmissibility, name)(Q_(f, "Hz"), CAR),
            _finite_or_refused,
        )
        for name in (
            "road_to_sprung",
            "road_to_unsprung",
            "axle_to_sprung",
            "body_to_sprung",
            "road_to_suspension_travel",
            "road_to_tire_force",
        )
        for f in (1e77, 1e200)
    ),
    *(
        (
            "value: finite inputs, non-finite result",
            "finite result or ParameterError",
            f"bounce_frequency-{ms}-{ks}",
            lambda ms=ms, ks=ks: ride.quarter_car.bounce_frequency(Q_(ms, "kg"), Q_(ks, "N/m")),
            _finite_or_refused,
        )
        for ms, ks in ((1e-300, 1e300), (5e-324, 1e308), (1e300, 1e-300))
    ),
    (
        "value: finite inputs, non-finite result",
        "finite result or ParameterError",
        "random_profile-w400",
        lambda: ride.road.random_profile(Q_(100, "m"), Q_(0.1, "m"), "C", w=400, seed=1)[1],
        _finite_or_refused,
    ),
    *(
        (
            "work budget: refused before the work",
            "ParameterError",
            name,
            call,
            _refused(ParameterError, [word]),
        )
        for name, word, call in (
            (
                "random_profile-1e300m",
                "samples",
                lambda: ride.road.random_profile(Q_(1e300, "m"), Q_(1e-10, "m"), "C", seed=1),
            ),
            (
                "random_profile-1e9-samples",
                "samples",
                lambda: ride.road.random_profile(Q_(1e6, "m"), Q_(1e-3, "m"), "C", seed=1),
            ),
            (
                "sweep-1e7-points",
                "GB for its results",
                lambda: ride.sweep(
                    JAGUAR,
                    {"lf": "1 m:1.2 m:10000", "sprung_mass": "300 kg:400 kg:1000"},
                    as_xarray=False,
                ),
            ),
            (
                "parse_range-1e12",
                "at most",
                lambda: ride.sweeps.parse_range(
                    "1 m:2 m:10**12".replace("10**12", "1000000000000")
                ),
            ),
            (
                "elastic_wheel_step-steps",
                "steps_per_period",
                lambda: ride.wheel_step.elastic_wheel_step(
                    "2000 lbf/in", "891.7 lbf", "13.87 in", "10 mph", "1 in", steps_per_period=1e9
                ),
            ),
            (
                "elastic_wheel_step-distance",
                "distance",
                lambda: ride.wheel_step.elastic_wheel_step(
                    "2000 lbf/in", "891.7 lbf", "13.87 in", "10 mph", "1 in", distance="1e6 m"
                ),
            ),
        )
    ),
    *(
        (
            "bogus option value",
            "ParameterError",
            f"issue14-{name}",
            call,
            _refused(ParameterError, [word]),
        )
        for name, word, call in (
            (
                "seed-True",
                "seed",
                lambda: ride.road.random_profile(Q_(100, "m"), Q_(0.5, "m"), "C", seed=True),
            ),
            ("grid-no", "grid", lambda: ride.sweep(JAGUAR, {"lf": "1 m:1.1 m:2"}, grid="no")),
            ("chunks-0", "chunks", lambda: ride.sweep(JAGUAR, {"lf": "1 m:1.1 m:2"}, chunks=0)),
            (
                "chunks-bool",
                "chunks",
                lambda: ride.sweep(JAGUAR, {"lf": "1 m:1.1 m:2"}, chunks=True),
            ),
        )
    ),
]


@pytest.mark.parametrize("category", sorted({c[0] for c in VALUE_CASES}))
def test_issue_14_values(category):
    cases = [c for c in VALUE_CASES if c[0] == category]
    failures = []
    for _, _, case_id, call, check in cases:
        try:
            check(call)
        except Exception as exc:  # collected, reported together
            failures.append(f"{case_id}: {type(exc).__name__}: {exc}")
    assert not failures, "\n".join(failures)


#: Objects for -o and for a vehicle file, made in a temporary directory (never a real device):
#: the file-system kinds by strategies.make_special, the vehicle-file contents here.
_CONTENT_KINDS = {
    "over 1 MB": _GOOD_TOML + "# pad\n" * 200_000,
    "nested 5000 deep": "x = " + "[" * 5000 + "]" * 5000 + "\n",
    "nested 40 deep": "x = " + "[" * 40 + "]" * 40 + "\n",
}


def _make_kind(kind, path):
    """Make ``kind`` at ``path``: a vehicle file of that content, or a file-system object
    (:data:`strategies.FILE_KINDS`; a hard link's file holds a good vehicle). A closer."""
    if kind in _CONTENT_KINDS:
        path.write_text(_CONTENT_KINDS[kind])
        return lambda: None
    return make_special(kind, path, content=_GOOD_TOML)


OUTPUT_KINDS = [
    "fifo",
    "directory",
    "socket",
    "symlink-to-fifo",
    "symlink-to-directory",
    "symlink-loop",
    "hard-link",
]
INPUT_KINDS = [
    "fifo",
    "directory",
    "socket",
    "symlink-to-fifo",
    "symlink-to-directory",
    "symlink-loop",
    "over 1 MB",
    "nested 5000 deep",
    "nested 40 deep",
]


def _snapshot(d):
    return {
        p.name: (os.lstat(p).st_mode, os.lstat(p).st_ino, os.lstat(p).st_nlink)
        for p in sorted(Path(d).iterdir())
    }


def _check_output_kind(kind, tmp):
    path = tmp / "out"
    close = _make_kind(kind, path)
    try:
        before = _snapshot(tmp)
        status, _, err = run_cli(["report", "fiesta-s", "-o", str(path)])
        assert status == 2 and err.startswith("ride: error: cannot write"), err
        assert ".tmp" not in err and str(path) in err, err
        assert _snapshot(tmp) == before
    finally:
        close()


def _check_input_kind(kind, tmp):
    path = tmp / "car.toml"
    close = _make_kind(kind, path)
    try:
        with pytest.raises(ride.VehicleFileError) as info:
            ride.Vehicle.from_toml(path)
        assert str(path) in str(info.value)
    finally:
        close()


@pytest.mark.parametrize("kind", OUTPUT_KINDS)
def test_output_file_kinds_are_refused(kind, tmp_path):
    _check_output_kind(kind, tmp_path)


@pytest.mark.parametrize("kind", INPUT_KINDS)
def test_vehicle_file_kinds_are_refused(kind, tmp_path):
    _check_input_kind(kind, tmp_path)


#: Streams: (id, a stdout stand-in, expected status, what stderr must be).
def _stream_cases():
    class Raising(io.StringIO):
        def __init__(self, exc):
            super().__init__()
            self.exc = exc

        def write(self, s):
            raise self.exc

    closed = io.StringIO()
    closed.close()
    return [
        ("broken pipe", Raising(BrokenPipeError(errno.EPIPE, "Broken pipe")), 141, ""),
        ("EPIPE", Raising(OSError(errno.EPIPE, "Broken pipe")), 141, ""),
        ("disk full", Raising(OSError(errno.ENOSPC, "No space left on device")), 2, "space"),
        ("I/O error", Raising(OSError(errno.EIO, "Input/output error")), 2, "Input/output"),
        ("closed", closed, 2, "closed"),
        ("None", None, 2, "closed"),
        ("ascii", io.TextIOWrapper(io.BytesIO(), encoding="ascii"), 0, ""),
        ("latin-1", io.TextIOWrapper(io.BytesIO(), encoding="latin-1"), 0, ""),
        ("cp437", io.TextIOWrapper(io.BytesIO(), encoding="cp437"), 0, ""),
    ]


def _check_stream(case):
    """``ride report`` with ``case``'s stdout: the status, at most one line on stderr."""
    _, stream, want, words = case
    err = io.StringIO()
    old = sys.stdout
    try:
        sys.stdout = stream
        with contextlib.redirect_stderr(err):
            status = ride.cli.main(["report", "fiesta-s"])
    finally:
        sys.stdout = old
    text = err.getvalue()
    assert status == want, (status, text)
    assert "Traceback" not in text and text.count("\n") <= 1 and words in text, text


@pytest.mark.parametrize("case", _stream_cases(), ids=lambda c: c[0] if isinstance(c, tuple) else c)
def test_streams(case):
    _check_stream(case)


# ---------------------------------------------------------------------------------------------
# counting (docs/reliability.md)
# ---------------------------------------------------------------------------------------------
def counts():
    table = collections.Counter()
    for c in decorated_cases() + hand_cases():
        table[(c.category, c.error.__name__)] += 1
    table[("wrong object for a car/vehicle argument", "ParameterError")] += len(_object_cases())
    table[("bogus option value", "ParameterError")] += 2 * len(OPTION_CASES)
    for c in field_cases():
        table[(f"dataclass field: {c.category}", c.error.__name__)] += 1
    for c in dict_cases():
        table[(f"from_dict: {c.category}", "VehicleFileError")] += 1
    table[("TOML file: malformed / bad content", "VehicleFileError")] += 2 * len(TOML_CASES)
    table[("command line: user error", "exit 2, one line on stderr")] += len(CLI_CASES)
    table[("quantity string refused by the grammar", "UnitsError")] += len(grammar_cases())
    for category, expected, *_ in VALUE_CASES:
        table[(category, expected)] += 1
    table[("output file: not a regular file, or hard links", "exit 2, nothing changed")] += len(
        OUTPUT_KINDS
    )
    table[("vehicle file: type, size, nesting", "VehicleFileError")] += len(INPUT_KINDS)
    table[("standard output: closed, broken, full, not UTF-8", "quiet exit / one line")] += len(
        _stream_cases()
    )
    return table


def results():
    """Run every case outside pytest: {(category, expected): [tried, passed, known defect]}."""
    import tempfile
    from pathlib import Path

    table = collections.defaultdict(lambda: [0, 0, 0])

    def tally(key, case_id, check, case):
        row = table[key]
        row[0] += 1
        try:
            check(case)
        except Exception:
            if _known(case_id):
                row[2] += 1
            return
        if not _known(case_id):
            row[1] += 1

    for c in decorated_cases() + hand_cases():
        tally((f"function argument: {c.category}", c.error.__name__), c.id, check_raises, c)
    for c in any_cases():
        tally(
            ("infinite value where the spec says 'any'", "no NaN, no warning"),
            c.id,
            check_no_silent_nan,
            c,
        )
    for c in field_cases():
        tally((f"dataclass field: {c.category}", c.error.__name__), c.id, check_raises, c)
    for qual, func, argname, label, obj, extra in _object_cases():
        oc = ObjectCase(f"{qual}-object-{label}", qual, func, argname, label, obj, extra)
        tally(
            ("wrong object for a car/vehicle argument", "ParameterError"), oc.id, _check_object, oc
        )
    funcs = dict(public_functions())
    for qual, kwargs, option in OPTION_CASES:
        for bogus in ("bogus", 7):

            def check(_, qual=qual, kwargs=kwargs, option=option, bogus=bogus):
                with pytest.raises(RideError):
                    funcs[qual](**{**kwargs, option: bogus})

            tally(("bogus option value", "ParameterError"), f"{qual}-{option}", check, None)
    for c in dict_cases():
        tally((f"from_dict: {c.category}", "VehicleFileError"), c.id, _check_file_case, c)
    with tempfile.TemporaryDirectory() as tmp:
        for label, (text, _words) in TOML_CASES.items():
            for cls in (ride.Vehicle, ride.QuarterCar):
                path = Path(tmp) / "car.toml"
                (path.write_bytes if isinstance(text, bytes) else path.write_text)(text)

                def check(_, cls=cls, path=path):
                    with pytest.raises(ride.VehicleFileError):
                        cls.from_toml(path)

                tally(
                    ("TOML file: malformed / bad content", "VehicleFileError"), label, check, None
                )
        for kind in OUTPUT_KINDS:
            sub = Path(tempfile.mkdtemp(dir=tmp))
            tally(
                ("output file: not a regular file, or hard links", "exit 2, nothing changed"),
                f"out-{kind}",
                lambda k, sub=sub: _check_output_kind(k, sub),
                kind,
            )
        for kind in INPUT_KINDS:
            sub = Path(tempfile.mkdtemp(dir=tmp))
            tally(
                ("vehicle file: type, size, nesting", "VehicleFileError"),
                f"in-{kind}",
                lambda k, sub=sub: _check_input_kind(k, sub),
                kind,
            )
        for i, argv, usage in CLI_CASES:
            case = CliCase(f"cli-{i}", argv, usage)
            sub = Path(tempfile.mkdtemp(dir=tmp))
            cwd = os.getcwd()
            os.chdir(sub)
            try:
                tally(
                    ("command line: user error", "exit 2, error on stderr, no traceback"),
                    case.id,
                    lambda c, sub=sub: _check_cli(c, sub),
                    case,
                )
            finally:
                os.chdir(cwd)
    for c in grammar_cases():
        tally(("quantity string refused by the grammar", "UnitsError"), c[0], _check_grammar, c)
    for category, expected, case_id, call, check in VALUE_CASES:
        tally((category, expected), case_id, lambda c, check=check: check(c), call)
    for c in _stream_cases():
        tally(
            ("standard output: closed, broken, full, not UTF-8", "quiet exit / one line"),
            c[0],
            _check_stream,
            c,
        )
    return dict(table)


def table_lines() -> list[str]:
    """The counts table of docs/reliability.md, every case run outside pytest."""
    total = [0, 0, 0]
    lines = [
        "| category of bad input | cases tried | expected | passed | known defect |",
        "|---|---:|---|---:|---:|",
    ]
    for (category, error), (n, ok, known) in sorted(results().items()):
        lines.append(f"| {category} | {n} | {error} | {ok} | {known} |")
        total = [t + v for t, v in zip(total, (n, ok, known), strict=True)]
    lines.append(f"| **total** | **{total[0]}** | | **{total[1]}** | **{total[2]}** |")
    return lines


def write_table(doc) -> None:
    """Replace the counts table in ``doc`` (from its header row to its total row)."""
    text = Path(doc).read_text(encoding="utf-8").splitlines()
    start = next(i for i, ln in enumerate(text) if ln.startswith("| category of bad input |"))
    end = next(i for i in range(start, len(text)) if text[i].startswith("| **total** |"))
    text[start : end + 1] = table_lines()
    Path(doc).write_text("\n".join(text) + "\n", encoding="utf-8")


if __name__ == "__main__":  # pragma: no cover
    # python tests/test_bad_input.py            print the table
    # python tests/test_bad_input.py --write    regenerate it in docs/reliability.md
    print(f"{len(quantity_functions())} decorated functions, {len(HAND)} undecorated by hand")
    if "--write" in sys.argv:
        write_table(Path(__file__).resolve().parents[1] / "docs" / "reliability.md")
    else:
        print("\n".join(table_lines()))
