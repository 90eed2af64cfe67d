"""The linear vertical vehicle models as matrices, written once.

Each model is ``M q'' + C q' + K q = F0 u + F1 u'`` with ``q`` the degrees of freedom and ``u``
the road displacement under each wheel; :mod:`ride._lti` turns it into a state space and solves
it. Every matrix is assembled from *elements*: a spring ``k`` and damper ``c`` acting on the
relative displacement ``a . q - b . u`` add ``k a a^T`` to ``K``, ``c a a^T`` to ``C``,
``k a b^T`` to ``F0`` and ``c a b^T`` to ``F1`` (Lagrange's equations of a linear spring and
damper; e.g. Gillespie, *Fundamentals of Vehicle Dynamics*, SAE 1992, ch. 5 for the quarter and
half car). So no equation of motion is typed twice, and a model is a list of its springs.

Conventions (DESIGN.md): ``z`` up, pitch ``theta`` nose up, positions ``x`` forward of the
sprung c.g.; per-wheel data in the vehicle, and the half car puts two wheels' worth at each
axle (``kf = 2 wheel_rate``, dampers ``2 damping``, unsprung ``2 unsprung_mass``, tires
``2 tire_rate``, ``2 tire_damping``). Travel is ``zs - zus`` (positive in rebound, as
:func:`ride.transmissibility.road_to_suspension_travel`); dynamic tire load is the tire
*spring*'s ``kt (zr - zus)`` per wheel (positive in compression).

All arrays are SI float64 with the vehicle's batch shape leading.

>>> import ride
>>> model = half_car(ride.examples.load("jaguar-xk150s"))
>>> model.dofs, model.inputs
(('heave', 'pitch', 'hop_front', 'hop_rear'), ('front', 'rear'))
"""

from __future__ import annotations

import dataclasses

import numpy as np

from . import _lti
from .errors import ParameterError, ShapeError
from .vehicle import QuarterCar, Vehicle, quarter_car_si

__all__ = [
    "Model",
    "Output",
    "full_car",
    "full_car_si",
    "gain",
    "half_car",
    "half_car_body",
    "modes",
    "quarter_car",
    "quarter_car_of",
    "white_road_variance",
]

_TWO_PI = 2.0 * np.pi
#: A seat further than this many wheelbases from the c.g. is refused (no overhang data).
MAX_SEAT_OFFSET = 1.5


@dataclasses.dataclass(frozen=True)
class Output:
    """A named output ``y = Sq.q + Sv.q' + Sa.q'' + Su.u`` of a model (SI per unit road input).

    ``unit`` is the SI unit of ``y`` per metre of road input (e.g. ``"1/s**2"`` for an
    acceleration per road displacement), ``label`` the words a report uses.
    """

    name: str
    Sq: np.ndarray
    Sv: np.ndarray
    Sa: np.ndarray
    Su: np.ndarray
    unit: str
    label: str


@dataclasses.dataclass(frozen=True, eq=False)
class Model:
    """A linear vehicle model ``M q'' + C q' + K q = F0 u + F1 u'`` (batched, SI).

    ``lag`` (..., m): distance of each wheel behind the first (front) one, so input ``i`` sees
    the road ``lag_i / V`` later; ``side`` the track of each input ("left", "right", or "" for
    one track). ``outputs`` maps a name to a builder ``f(model, **kw) -> Output``.
    """

    name: str
    dofs: tuple
    inputs: tuple
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    F0: np.ndarray
    F1: np.ndarray
    lag: np.ndarray
    side: tuple
    outputs: dict
    geometry: dict = dataclasses.field(default_factory=dict)

    @property
    def shape(self) -> tuple:
        """The batch shape (one model per vehicle of an array-valued Vehicle)."""
        return self.M.shape[:-2]

    @property
    def output_names(self) -> tuple:
        return tuple(self.outputs)

    def state_space(self):
        """``(A, B)`` of :func:`ride._lti.second_order`."""
        return _lti.second_order(self.M, self.C, self.K, self.F0, self.F1)

    def output(self, name, **kw) -> Output:
        """The named output (``kw`` e.g. ``x=`` for a body point); unknown names are refused
        with the list of known ones."""
        if name not in self.outputs:
            raise ParameterError(
                f"argument 'output': got {name!r}; the {self.name} has {', '.join(self.outputs)}"
            )
        return self.outputs[name](self, **kw)

    def realise(self, output: Output):
        """``(A, B, c, d, e)``: the state space and the output on it."""
        return (*self.state_space(), *self.output_map(output))

    def output_map(self, output: Output):
        """``(c, d, e)``: the output on the state of :meth:`state_space`
        (:func:`ride._lti.second_order_output`)."""
        return _lti.second_order_output(
            self.M, self.C, self.K, self.F0, self.F1, output.Sq, output.Sv, output.Sa, output.Su
        )

    def delays(self, V, *outputs):
        """Input delays ``lag / V`` (s), shape batch + V.shape + (m,). With ``outputs`` (their
        ``c`` rows, whose batch may be larger than the model's, e.g. an array of body points),
        the batch is theirs broadcast with the model's, so the speeds are crossed with the
        points, never paired with them."""
        V = np.asarray(V, dtype=float)
        lag = self.lag.reshape(*self.lag.shape[:-1], *(1,) * V.ndim, self.lag.shape[-1])
        tau = lag / V[..., None]
        if not outputs:
            return tau
        batch = np.broadcast_shapes(self.shape, *(np.shape(c)[:-1] for c in outputs))
        tau = np.reshape(tau, (*(1,) * (len(batch) - len(self.shape)), *tau.shape))
        return np.broadcast_to(tau, (*batch, *V.shape, tau.shape[-1]))


# --- assembly ------------------------------------------------------------------------------------
def _assemble(shape, n, m, masses, elements):
    """``M, C, K, F0, F1`` from the diagonal ``masses`` and the elements ``(k, c, a, b)``:
    spring ``k`` and damper ``c`` on the relative displacement ``a . q - b . u``."""
    M = np.zeros((*shape, n, n))
    C = np.zeros((*shape, n, n))
    K = np.zeros((*shape, n, n))
    F0 = np.zeros((*shape, n, m))
    F1 = np.zeros((*shape, n, m))
    for i, mass in enumerate(masses):  # over the model's few degrees of freedom, not data
        M[..., i, i] = mass
    for k, c, a, b in elements:  # over the model's few springs, not data
        a = np.broadcast_to(a, (*shape, n)) if np.ndim(a) > 1 else np.asarray(a, dtype=float)
        b = np.zeros(m) if b is None else b
        aa = np.einsum("...i,...j->...ij", a, a)
        ab = np.einsum("...i,...j->...ij", a, np.asarray(b, dtype=float))
        k = np.asarray(k, dtype=float)[..., None, None]
        c = np.asarray(c, dtype=float)[..., None, None]
        K += k * aa
        C += c * aa
        F0 += k * ab
        F1 += c * ab
    return M, C, K, F0, F1


def _vec(n, *pairs, shape=()):
    """A vector of length ``n`` (batch ``shape``) with entries ``{index: value}``."""
    v = np.zeros((*shape, n))
    for i, x in pairs:
        v[..., i] = x
    return v


def _out(model, name, unit, label, Sq=None, Sv=None, Sa=None, Su=None):
    n, m = len(model.dofs), len(model.inputs)
    z = np.zeros(n)
    return Output(
        name,
        z if Sq is None else Sq,
        z if Sv is None else Sv,
        z if Sa is None else Sa,
        np.zeros(m) if Su is None else Su,
        unit,
        label,
    )


# --- quarter car ---------------------------------------------------------------------------------
def _qc_outputs():
    e = np.eye(2)
    return {
        "sprung": lambda mo: _out(mo, "sprung", "1", "sprung displacement", Sq=e[0]),
        "unsprung": lambda mo: _out(mo, "unsprung", "1", "unsprung displacement", Sq=e[1]),
        "sprung_acceleration": lambda mo: _out(
            mo, "sprung_acceleration", "1/s**2", "sprung acceleration", Sa=e[0]
        ),
        "travel": lambda mo: _out(mo, "travel", "1", "suspension travel", Sq=e[0] - e[1]),
        "tire_deflection": lambda mo: _out(
            mo, "tire_deflection", "1", "tire deflection", Sq=-e[1], Su=np.ones(1)
        ),
        "tire_load": lambda mo: _out(
            mo,
            "tire_load",
            "N/m",
            "dynamic tire load",
            Sq=-mo.geometry["kt"][..., None] * e[1],
            Su=mo.geometry["kt"][..., None] * np.ones(1),
        ),
    }


def quarter_car(ms, mus, ks, kt, cs=0.0, ct=0.0) -> Model:
    """The 2-DOF quarter car (Eqs 6.3/6.4 with ``cs``, ``ct``): SI floats or arrays, per wheel.

    ``ms zs'' = -ks (zs - zus) - cs (zs' - zus')``,
    ``mus zus'' = ks (zs - zus) + cs (...) - kt (zus - zr) - ct (zus' - zr')``.

    >>> mo = quarter_car(400.0, 40.0, 2.0e4, 2.0e5, 1.5e3)
    >>> mo.K.tolist()
    [[20000.0, -20000.0], [-20000.0, 220000.0]]
    """
    ms, mus, ks, kt, cs, ct = np.broadcast_arrays(
        *(np.asarray(x, dtype=float) for x in (ms, mus, ks, kt, cs, ct))
    )
    shape = ms.shape
    elements = [
        (ks, cs, np.array([1.0, -1.0]), None),  # suspension on zs - zus
        (kt, ct, np.array([0.0, 1.0]), np.array([1.0])),  # tire on zus - zr
    ]
    M, C, K, F0, F1 = _assemble(shape, 2, 1, (ms, mus), elements)
    return Model(
        name="quarter car",
        dofs=("sprung", "unsprung"),
        inputs=("road",),
        M=M,
        C=C,
        K=K,
        F0=F0,
        F1=F1,
        lag=np.zeros((*shape, 1)),
        side=("",),
        outputs=_qc_outputs(),
        geometry={"kt": kt},
    )


def quarter_car_of(car: QuarterCar) -> Model:
    """:func:`quarter_car` of a :class:`~ride.QuarterCar` (checked as every kernel checks it)."""
    return quarter_car(*quarter_car_si(car))


# --- half car ------------------------------------------------------------------------------------
def _broadcasts(name, points, shape):
    """A ShapeError naming the argument when the body points do not broadcast with the
    vehicle's (batch) shape."""
    try:
        np.broadcast_shapes(shape, np.shape(points))
    except ValueError:
        raise ShapeError(
            f"argument '{name}': body points of shape {np.shape(points)} do not broadcast with "
            f"the vehicle's shape {shape}; give one point, or one per vehicle"
        ) from None


def _body_point(mo, x):
    """``(heave, pitch)`` coefficients of the vertical displacement at ``x`` forward of the
    c.g. (``z + x theta``), checked against the body."""
    x = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(x)):
        raise ParameterError(f"argument 'x': got {x}; expected a finite position")
    _broadcasts("x", x, mo.shape)
    l = mo.geometry["wheelbase"]
    if np.any(np.abs(x) > MAX_SEAT_OFFSET * l):
        raise ParameterError(
            f"argument 'x': {np.max(np.abs(x)):.4g} m from the c.g. is off the body "
            f"(more than {MAX_SEAT_OFFSET} wheelbases); expected a point on the vehicle, "
            "x forward of the sprung c.g. in metres"
        )
    n = len(mo.dofs)
    shape = np.broadcast_shapes(mo.shape, x.shape)
    return _vec(n, (0, 1.0), (1, np.broadcast_to(x, shape)), shape=shape)


def _hc_outputs():
    def travel(i, side):
        def f(mo):
            lf, lr = mo.geometry["lf"], mo.geometry["lr"]
            arm = lf if side == "front" else -lr
            a = _vec(len(mo.dofs), (0, 1.0), (1, arm), (i, -1.0), shape=np.shape(arm))
            return _out(mo, f"travel_{side}", "1", f"{side} suspension travel", Sq=a)

        return f

    def tire(i, j, side):
        def f(mo):
            kt = mo.geometry[f"kt_{side}"]  # per wheel
            n, m = len(mo.dofs), len(mo.inputs)
            Sq = -kt[..., None] * np.eye(n)[i]
            Su = kt[..., None] * np.eye(m)[j]
            return _out(mo, f"tire_load_{side}", "N/m", f"{side} dynamic tire load", Sq=Sq, Su=Su)

        return f

    def seat(mo):
        if "seat" not in mo.dofs:
            raise ParameterError(
                "output 'seat_acceleration': the model has no seat; build it with seat=..."
            )
        return _out(
            mo,
            "seat_acceleration",
            "1/s**2",
            "seat acceleration",
            Sa=np.eye(len(mo.dofs))[mo.dofs.index("seat")],
        )

    e = lambda mo, i: np.eye(len(mo.dofs))[i]  # noqa: E731
    return {
        "heave": lambda mo: _out(mo, "heave", "1", "heave at the c.g.", Sq=e(mo, 0)),
        "pitch": lambda mo: _out(mo, "pitch", "rad/m", "pitch (nose up)", Sq=e(mo, 1)),
        "acceleration": lambda mo, x=0.0: _out(
            mo, "acceleration", "1/s**2", "vertical acceleration", Sa=_body_point(mo, x)
        ),
        "pitch_acceleration": lambda mo: _out(
            mo, "pitch_acceleration", "rad/s**2/m", "pitch acceleration", Sa=e(mo, 1)
        ),
        "travel_front": travel(2, "front"),
        "travel_rear": travel(3, "rear"),
        "tire_load_front": tire(2, 0, "front"),
        "tire_load_rear": tire(3, 1, "rear"),
        "seat_acceleration": seat,
    }


def half_car(vehicle: Vehicle, *, seat=None) -> Model:
    """The damped 4-DOF half car of a :class:`~ride.Vehicle` (bounce, pitch, two axle hops).

    ``q = (z, theta, zuf, zur)``; the front suspension acts on ``z + lf theta - zuf``, the rear
    on ``z - lr theta - zur``, each tire on ``zu - zr`` of its axle (road inputs ``front``,
    ``rear``; the rear sees the road ``l / V`` later). Per-axle values are twice the per-wheel
    ones. The undamped body part is the paper's ch. 9 system (Eqs 9.3-9.6 come from its
    determinant with rigid tires).

    Parameters
    ----------
    vehicle : Vehicle (any batch shape)
    seat : tuple (x, mass, rate, damping), optional
        A 1-DOF seat (SI floats or arrays) on the body point ``x`` forward of the c.g.

    >>> import ride
    >>> mo = half_car(ride.examples.load("jaguar-xk150s"))
    >>> round(float(mo.K[0, 1]), 1) == round(float(mo.K[1, 0]), 1)   # symmetric
    True
    """
    if not isinstance(vehicle, Vehicle):
        raise ParameterError(
            f"argument 'vehicle': got {type(vehicle).__name__}; expected a ride.Vehicle"
        )
    f, r = vehicle.front, vehicle.rear
    Ms = vehicle.sprung_mass.magnitude
    lf = vehicle.lf.magnitude
    l = vehicle.wheelbase.magnitude
    lr = l - lf
    J = (
        vehicle.pitch_inertia.magnitude
        if vehicle.pitch_inertia is not None
        else Ms * vehicle.pitch_radius_of_gyration.magnitude**2
    )
    ksf, ksr = f.wheel_rate.magnitude, r.wheel_rate.magnitude
    csf, csr = f.damping.magnitude, r.damping.magnitude
    muf, mur = f.unsprung_mass.magnitude, r.unsprung_mass.magnitude
    ktf, ktr = f.tire_rate.magnitude, r.tire_rate.magnitude
    ctf, ctr = f.tire_damping.magnitude, r.tire_damping.magnitude
    arrays = np.broadcast_arrays(
        *(
            np.asarray(x, dtype=float)
            for x in (Ms, J, lf, lr, ksf, ksr, csf, csr, muf, mur, ktf, ktr, ctf, ctr)
        )
    )
    Ms, J, lf, lr, ksf, ksr, csf, csr, muf, mur, ktf, ktr, ctf, ctr = arrays
    n = 4 if seat is None else 5
    shape = Ms.shape
    if seat is not None:
        xs, ms_, ks_, cs_ = (np.asarray(v, dtype=float) for v in seat)
        shape = np.broadcast_shapes(shape, xs.shape, ms_.shape, ks_.shape, cs_.shape)
    bc = lambda v: np.broadcast_to(v, shape)  # noqa: E731
    Ms, J, lf, lr = bc(Ms), bc(J), bc(lf), bc(lr)
    elements = [
        (2 * ksf, 2 * csf, _vec(n, (0, 1.0), (1, lf), (2, -1.0), shape=shape), None),
        (2 * ksr, 2 * csr, _vec(n, (0, 1.0), (1, -lr), (3, -1.0), shape=shape), None),
        (2 * ktf, 2 * ctf, _vec(n, (2, 1.0)), np.array([1.0, 0.0])),
        (2 * ktr, 2 * ctr, _vec(n, (3, 1.0)), np.array([0.0, 1.0])),
    ]
    masses = [Ms, J, 2 * muf, 2 * mur]
    dofs = ("heave", "pitch", "hop_front", "hop_rear")
    geometry = {"lf": lf, "lr": lr, "wheelbase": lf + lr, "kt_front": ktf, "kt_rear": ktr}
    if seat is not None:
        if np.any(np.abs(xs) > MAX_SEAT_OFFSET * (lf + lr)):
            raise ParameterError(
                f"argument 'seat': x = {np.max(np.abs(xs)):.4g} m from the c.g. is off the body "
                f"(more than {MAX_SEAT_OFFSET} wheelbases)"
            )
        elements.append((ks_, cs_, _vec(n, (4, 1.0), (0, -1.0), (1, -bc(xs)), shape=shape), None))
        masses.append(bc(ms_))
        dofs = (*dofs, "seat")
        geometry["seat_x"] = xs
    M, C, K, F0, F1 = _assemble(shape, n, 2, masses, elements)
    lag = np.stack(np.broadcast_arrays(np.zeros(shape), lf + lr), axis=-1)
    return Model(
        name="half car",
        dofs=dofs,
        inputs=("front", "rear"),
        M=M,
        C=C,
        K=K,
        F0=F0,
        F1=F1,
        lag=lag,
        side=("", ""),
        outputs=_hc_outputs(),
        geometry=geometry,
    )


def half_car_body(vehicle: Vehicle) -> Model:
    """The paper's springs-only bounce-pitch body (ch. 9, ch. 13): :func:`half_car` with its
    axles held to the road (rigid tires, no unsprung masses).

    ``q = (z, theta)``, inputs the displacements under the ``front`` and ``rear`` axles; the
    matrices are the body block of the half car's (``M``, ``C``, ``K``) and its coupling to
    the axles (``F0 = -K_bu``, ``F1 = -C_bu``), so nothing is assembled twice. Outputs
    "heave", "pitch", "acceleration" (``x=``), "pitch_acceleration".

    >>> import ride
    >>> body = half_car_body(ride.examples.load("jaguar-xk150s"))
    >>> body.dofs, body.K.shape
    (('heave', 'pitch'), (2, 2))
    """
    full = half_car(vehicle)
    b, u = slice(0, 2), slice(2, 4)
    keep = ("heave", "pitch", "acceleration", "pitch_acceleration")
    return dataclasses.replace(
        full,
        name="half-car body",
        dofs=full.dofs[:2],
        M=full.M[..., b, b],
        C=full.C[..., b, b],
        K=full.K[..., b, b],
        F0=-full.K[..., b, u],
        F1=-full.C[..., b, u],
        outputs={k: v for k, v in full.outputs.items() if k in keep},
    )


# --- full car ------------------------------------------------------------------------------------
#: The four wheels of the full car: (name, axle, side, lateral sign: +1 left).
WHEELS = (
    ("front_left", "front", "left", 1.0),
    ("front_right", "front", "right", -1.0),
    ("rear_left", "rear", "left", 1.0),
    ("rear_right", "rear", "right", -1.0),
)
_FC_DOFS = (
    "heave",
    "pitch",
    "roll",
    "hop_front_left",
    "hop_front_right",
    "hop_rear_left",
    "hop_rear_right",
)


def _wheel_point(mo, i):
    """``(x, y)`` of wheel ``i`` (``WHEELS`` order) in the body frame, SI arrays."""
    _, axle, _, sign = WHEELS[i]
    g = mo.geometry
    x = g["lf"] if axle == "front" else -g["lr"]
    return x, sign * g[f"track_{axle}"] / 2.0


def _fc_point(mo, x, y, name="x"):
    """``(heave, pitch, roll)`` coefficients of the vertical displacement at ``(x, y)``:
    ``z + x theta + y phi`` (x forward, y left of the c.g.; roll positive right side down)."""
    a = _body_point(mo, x)  # checks x; (..., 7) with heave and pitch set
    y = np.asarray(y, dtype=float)
    if not np.all(np.isfinite(y)):
        raise ParameterError(f"argument 'y': got {y}; expected a finite lateral position")
    _broadcasts("y", y, a.shape[:-1])
    half = np.maximum(mo.geometry["track_front"], mo.geometry["track_rear"]) / 2.0
    if np.any(np.abs(y) > half + 0.5):
        raise ParameterError(
            f"argument 'y': {np.max(np.abs(y)):.4g} m from the centre line is off the body "
            "(more than half the track + 0.5 m); expected y positive to the left, in metres"
        )
    shape = np.broadcast_shapes(a.shape[:-1], y.shape)
    a = np.array(np.broadcast_to(a, (*shape, a.shape[-1])))
    a[..., 2] = np.broadcast_to(y, shape)
    return a


def _fc_outputs():
    e = lambda mo, i: np.eye(len(mo.dofs))[i]  # noqa: E731

    def travel(i):
        name = WHEELS[i][0]

        def f(mo):
            x, y = _wheel_point(mo, i)
            shape = np.broadcast_shapes(np.shape(x), np.shape(y))
            a = _vec(7, (0, 1.0), (1, x), (2, y), (3 + i, -1.0), shape=shape)
            return _out(mo, f"travel_{name}", "1", f"{name.replace('_', ' ')} travel", Sq=a)

        return f

    def tire(i):
        name, axle = WHEELS[i][0], WHEELS[i][1]

        def f(mo):
            kt = mo.geometry[f"kt_{axle}"]
            Sq = -kt[..., None] * np.eye(7)[3 + i]
            Su = kt[..., None] * np.eye(4)[i]
            label = f"{name.replace('_', ' ')} dynamic tire load"
            return _out(mo, f"tire_load_{name}", "N/m", label, Sq=Sq, Su=Su)

        return f

    outputs = {
        "heave": lambda mo: _out(mo, "heave", "1", "heave at the c.g.", Sq=e(mo, 0)),
        "pitch": lambda mo: _out(mo, "pitch", "rad", "pitch (nose up)", Sq=e(mo, 1)),
        "roll": lambda mo: _out(mo, "roll", "rad", "roll (right side down)", Sq=e(mo, 2)),
        "acceleration": lambda mo, x=0.0, y=0.0: _out(
            mo, "acceleration", "1/s**2", "vertical acceleration", Sa=_fc_point(mo, x, y)
        ),
        "pitch_acceleration": lambda mo: _out(
            mo, "pitch_acceleration", "rad/s**2", "pitch acceleration", Sa=e(mo, 1)
        ),
        "roll_acceleration": lambda mo: _out(
            mo, "roll_acceleration", "rad/s**2", "roll acceleration", Sa=e(mo, 2)
        ),
    }
    for i, (name, *_) in enumerate(WHEELS):
        outputs[f"travel_{name}"] = travel(i)
    for i, (name, *_) in enumerate(WHEELS):
        outputs[f"tire_load_{name}"] = tire(i)
    return outputs


def full_car_si(
    Ms, J, Jx, lf, lr, tf, tr, ksf, ksr, csf, csr, muf, mur, ktf, ktr, ctf, ctr, karf=0.0, karr=0.0
) -> Model:
    """The 7-DOF full car from SI floats or arrays (per-wheel data, one value per axle).

    ``q = (z, theta, phi, zu_fl, zu_fr, zu_rl, zu_rr)``: heave up, pitch nose up, roll
    positive *right side down* (ISO 8855's sense for x forward, y left, z up), the four wheel
    hops up. A body point at ``(x, y)`` (x forward of the c.g., y to the left) moves
    ``z + x theta + y phi``. Elements (``ride.models`` header):

    * per wheel ``i`` at ``(x_i, y_i)``: suspension ``ks``, ``cs`` on ``z + x_i theta + y_i phi
      - zu_i``; tire ``kt``, ``ct`` on ``zu_i - zr_i``;
    * per axle an anti-roll bar ``kar`` on the *relative* travel ``Delta_left - Delta_right``
      (``Delta`` = body point minus wheel): the force at each wheel is ``kar`` times the
      left-minus-right travel (DESIGN.md's ``anti_roll_rate``).

    So the axle roll stiffness (rigid tires) is ``K_phi = (ks / 2 + kar) t^2`` per radian:
    the springs give ``2 ks (t/2)^2`` and the bar ``kar t`` at each wheel times the arm
    ``t/2``, twice (Gillespie 1992, ch. 7, roll stiffness of a solid/independent axle with
    the bar rate referred to the wheels). ``tf``, ``tr``: track widths; ``Jx``: roll inertia
    about the longitudinal axis through the sprung c.g. (the roll axis of this model: the
    springs act vertically at the wheels, no roll centres or lateral dynamics).

    >>> mo = full_car_si(1000.0, 1500.0, 400.0, 1.2, 1.4, 1.5, 1.5, 2e4, 2e4, 1.5e3, 1.5e3,
    ...                  40.0, 40.0, 2e5, 2e5, 0.0, 0.0, karf=1e4)
    >>> mo.inputs
    ('front_left', 'front_right', 'rear_left', 'rear_right')
    >>> round(float(mo.K[2, 2]))   # rigid-tire roll stiffness: (2e4/2 + 1e4 + 2e4/2) 1.5^2
    67500
    """
    arrays = np.broadcast_arrays(
        *(
            np.asarray(x, dtype=float)
            for x in (
                Ms,
                J,
                Jx,
                lf,
                lr,
                tf,
                tr,
                ksf,
                ksr,
                csf,
                csr,
                muf,
                mur,
                ktf,
                ktr,
                ctf,
                ctr,
                karf,
                karr,
            )
        )
    )
    (Ms, J, Jx, lf, lr, tf, tr, ksf, ksr, csf, csr, muf, mur, ktf, ktr, ctf, ctr, karf, karr) = (
        arrays
    )
    shape = Ms.shape
    per = {"front": (ksf, csf, ktf, ctf, muf, lf, tf), "rear": (ksr, csr, ktr, ctr, mur, -lr, tr)}
    elements, masses = [], [Ms, J, Jx]
    eye4 = np.eye(4)
    for i, (_, axle, _, sign) in enumerate(WHEELS):  # over the four wheels, not data
        ks, cs, kt, ct, mu, x, t = per[axle]
        a = _vec(7, (0, 1.0), (1, x), (2, sign * t / 2.0), (3 + i, -1.0), shape=shape)
        elements.append((ks, cs, a, None))
        elements.append((kt, ct, _vec(7, (3 + i, 1.0)), eye4[i]))
        masses.append(mu)
    for j, (kar, t) in enumerate(((karf, tf), (karr, tr))):
        # Delta_left - Delta_right = t phi - zu_left + zu_right
        a = _vec(7, (2, t), (3 + 2 * j, -1.0), (4 + 2 * j, 1.0), shape=shape)
        elements.append((kar, np.zeros(shape), a, None))
    M, C, K, F0, F1 = _assemble(shape, 7, 4, masses, elements)
    l = lf + lr
    lag = np.stack(np.broadcast_arrays(np.zeros(shape), np.zeros(shape), l, l), axis=-1)
    geometry = {
        "lf": lf,
        "lr": lr,
        "wheelbase": l,
        "track_front": tf,
        "track_rear": tr,
        "kt_front": ktf,
        "kt_rear": ktr,
    }
    return Model(
        name="full car",
        dofs=_FC_DOFS,
        inputs=tuple(w[0] for w in WHEELS),
        M=M,
        C=C,
        K=K,
        F0=F0,
        F1=F1,
        lag=lag,
        side=tuple(w[2] for w in WHEELS),
        outputs=_fc_outputs(),
        geometry=geometry,
    )


def roll_data_si(vehicle: Vehicle):
    """``(Jx, tf, tr, karf, karr)`` of a vehicle as SI magnitudes, or a ParameterError saying
    what is missing (the full car needs both tracks and a roll inertia form)."""
    if not isinstance(vehicle, Vehicle):
        raise ParameterError(
            f"argument 'vehicle': got {type(vehicle).__name__}; expected a ride.Vehicle"
        )
    missing = []
    tracks = []
    for axle in ("front", "rear"):
        t = getattr(getattr(vehicle, axle), "track", None)
        if t is None:
            missing.append(f"{axle}.track")
        tracks.append(t)
    Jq = getattr(vehicle, "roll_inertia", None)
    kq = getattr(vehicle, "roll_radius_of_gyration", None)
    if Jq is None and kq is None:
        missing.append("roll_inertia (or roll_radius_of_gyration)")
    if missing:
        raise ParameterError(
            f"the vehicle has no roll data: missing {', '.join(missing)} (the full car needs "
            "both tracks and the roll inertia)"
        )
    Ms = vehicle.sprung_mass.magnitude
    Jx = Jq.magnitude if Jq is not None else Ms * kq.magnitude**2
    bars = [getattr(getattr(vehicle, axle), "anti_roll_rate", None) for axle in ("front", "rear")]
    karf, karr = (0.0 if b is None else b.magnitude for b in bars)
    return Jx, tracks[0].magnitude, tracks[1].magnitude, karf, karr


def full_car(vehicle: Vehicle) -> Model:
    """The damped 7-DOF full car of a :class:`~ride.Vehicle` with roll data.

    Heave, pitch, roll (right side down positive) and the four wheel hops on per-wheel springs,
    dampers and tires, with each axle's anti-roll bar (:func:`full_car_si`). Inputs
    ``("front_left", "front_right", "rear_left", "rear_right")``, lag ``(0, 0, l, l)``, side
    ``("left", "right", "left", "right")``. With identical left and right inputs it is the
    half car (:func:`half_car`): the same per-axle totals, no roll.

    Outputs: ``"heave"``, ``"pitch"``, ``"roll"`` (rad per m of road), ``"acceleration"`` at
    ``x=``, ``y=`` (forward of the c.g., left of the centre line), ``"pitch_acceleration"``,
    ``"roll_acceleration"``, ``"travel_<wheel>"`` and ``"tire_load_<wheel>"`` for each wheel.
    No lateral acceleration: the model has no lateral degree of freedom or roll centres.
    """
    Jx, tf, tr, karf, karr = roll_data_si(vehicle)
    f, r = vehicle.front, vehicle.rear
    Ms = vehicle.sprung_mass.magnitude
    lf = vehicle.lf.magnitude
    lr = vehicle.wheelbase.magnitude - lf
    J = (
        vehicle.pitch_inertia.magnitude
        if vehicle.pitch_inertia is not None
        else Ms * vehicle.pitch_radius_of_gyration.magnitude**2
    )
    m = lambda a, k: getattr(a, k).magnitude  # noqa: E731
    return full_car_si(
        Ms, J, Jx, lf, lr, tf, tr,
        m(f, "wheel_rate"), m(r, "wheel_rate"), m(f, "damping"), m(r, "damping"),
        m(f, "unsprung_mass"), m(r, "unsprung_mass"), m(f, "tire_rate"), m(r, "tire_rate"),
        m(f, "tire_damping"), m(r, "tire_damping"), karf, karr,
    )  # fmt: skip


# --- analyses on any model -----------------------------------------------------------------------
def modes(model: Model):
    """Damped modes of the model (:func:`ride._lti.modes`), ascending natural frequency."""
    A, _ = model.state_space()
    return _lti.modes(A, len(model.dofs))


def gain(model: Model, output, f, V, **kw):
    """Complex gain of ``output`` per unit road displacement at the first wheel.

    Every wheel sees the same road, delayed by ``lag / V`` (wheelbase filtering); with one track
    per side (the full car) the left and right inputs are taken as the same road here (use the
    full-car module for two tracks). Shape: batch + V.shape + f.shape.

    Parameters
    ----------
    model : Model
    output : str or Output
    f : array [Hz]; V : array [m/s] (> 0)
    """
    out = model.output(output, **kw) if isinstance(output, str) else output
    A, B, c, d, e = model.realise(out)
    V = np.asarray(V, dtype=float)
    f = np.asarray(f, dtype=float)
    s = 1j * _TWO_PI * f
    return _lti.freqresp(A, B, c, d, s, e, model.delays(V))


def white_road_variance(model: Model, output, V, level, **kw):
    """Exact variance of ``output`` on a ``w = 2`` road (white road velocity of one-sided PSD
    ``level`` [m^2/s per Hz]) at speeds ``V``; every wheel sees the same track, delayed.

    ``sigma^2 = level / 2 * int h(t)^2 dt`` (:func:`ride._lti.white_velocity_variance`); ``inf``
    for outputs that follow the road's long waves (heave) and for outputs that see the road
    velocity directly. Shape batch + V.shape; ``level`` broadcasts with that.
    """
    out = model.output(output, **kw) if isinstance(output, str) else output
    A, B, c, d, e = model.realise(out)
    V = np.asarray(V, dtype=float)
    energy = _lti.white_velocity_variance(A, B, c, d, model.delays(V), e)
    return 0.5 * np.asarray(level, dtype=float) * energy
