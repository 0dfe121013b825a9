"""bikedyn from Python: is a bicycle self-stable, and at which speeds?

The linearised Whipple bicycle model in canonical form
``M q'' + v C1 q' + (g K0 + v² K2) q = T``, q = (lean, steer), its eigenvalues, weave and
capsize speeds, and the nonlinear motion, computed by the bikedyn Rust library. Units are SI
throughout: lengths m, angles rad, masses kg, inertias kg m², speeds m/s, eigenvalues 1/s,
torques N m, times s.

>>> import bikedyn
>>> bike = bikedyn.Bicycle.from_library("Benchmark")
>>> round(bike.stability().weave_speed, 4)
4.2924

Errors are :class:`ValueError` subclasses (:class:`ParameterError`,
:class:`UnknownBicycleError`, :class:`UnknownModelError`, :class:`GeometryError`,
:class:`AnalysisError`, :class:`SimulationError`) with the messages the command line gives.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _bikedyn as _ext
from ._bikedyn import (
    AnalysisError,
    BikedynError,
    GeometryError,
    ParameterError,
    SimulationError,
    UnknownBicycleError,
    UnknownModelError,
)

__all__ = [
    "AnalysisError",
    "BatchResult",
    "Bicycle",
    "BikedynError",
    "DEFAULT_MODEL",
    "GeometryError",
    "ParameterError",
    "SimulationError",
    "SpeedCheck",
    "Stability",
    "UnknownBicycleError",
    "UnknownModelError",
    "bicycles",
    "geometry_batch",
    "geometry_inputs",
    "models",
    "stability_batch",
]

__version__ = "0.1.0"

#: The model used when none is given.
DEFAULT_MODEL = "whipple"
#: The highest speed of a stability analysis by default (m/s).
DEFAULT_MAX_SPEED: float = _ext.DEFAULT_MAX_SPEED

PathLike = Union[str, "os.PathLike[str]"]


def models() -> List[Dict[str, Any]]:
    """The generated models: ``name``, ``description``, ``default``, canonical
    ``coordinates``, the ``lean`` and ``steer`` coordinates of their roles, the ``gravity``
    parameter, ``parameters`` as (name, unit, meaning) and ``inputs`` as
    (name, unit, coordinate)."""
    return _ext.models_list()


def bicycles() -> List[Dict[str, Any]]:
    """The embedded library: ``name`` (for :meth:`Bicycle.from_library`), ``description``,
    ``valid`` (usable or not), ``problem`` (why not, or None) and ``warnings``."""
    return _ext.bicycles_list()


def geometry_inputs(path: Optional[PathLike] = None) -> Dict[str, float]:
    """The numeric inputs (``table.key``: lengths m, angles degrees, masses kg, densities
    kg/m³) of the geometry file ``path``, or of the nominal bicycle and rider (a 1982 Schwinn
    LeTour with a 70 kg rider, Moore & Hubbard 2008) when None."""
    return dict(_ext.geometry_inputs(None if path is None else os.fspath(path)))


def _speed_text(v: Optional[float]) -> str:
    return "none" if v is None else f"{v:.6f} m/s ({v * 3.6:.2f} km/h)"


@dataclass(frozen=True)
class Stability:
    """Critical speeds (m/s) of one design on [0, max_speed], as ``bikedyn stability``.

    ``weave_speed``: where the weave becomes stable and every eigenvalue has a negative real
    part, the start of the self-stable range; ``capsize_speed``: its end, where a real
    eigenvalue (capsize) crosses zero; ``weave_birth_speed``: where two real eigenvalues meet
    and form the weave pair; ``stable_range``: (weave, end), end None when the stable
    interval reaches ``max_speed``; ``stable_intervals``: every interval of [0, max_speed]
    with all eigenvalues in the left half-plane; ``warnings``: what validation found possible
    but implausible. Speeds are None where there is none.
    """

    weave_speed: Optional[float]
    capsize_speed: Optional[float]
    weave_birth_speed: Optional[float]
    stable_range: Optional[Tuple[float, Optional[float]]]
    stable_intervals: Tuple[Tuple[float, float], ...]
    warnings: Tuple[str, ...] = ()

    @classmethod
    def _from(cls, d: Mapping[str, Any], warnings: Sequence[str]) -> "Stability":
        rng = d["stable_range"]
        return cls(
            weave_speed=d["weave_speed"],
            capsize_speed=d["capsize_speed"],
            weave_birth_speed=d["weave_birth_speed"],
            stable_range=None if rng is None else (rng[0], rng[1]),
            stable_intervals=tuple((lo, hi) for lo, hi in d["stable_intervals"]),
            warnings=tuple(warnings),
        )

    def __str__(self) -> str:
        lines = [
            f"weave speed        {_speed_text(self.weave_speed)}",
            f"capsize speed      {_speed_text(self.capsize_speed)}",
            f"weave born at      {_speed_text(self.weave_birth_speed)}",
        ]
        if self.stable_range is None:
            lines.append("not self-stable at any speed considered")
        else:
            lo, hi = self.stable_range
            if hi is None:
                lines.append(f"self-stable from {lo:.4f} m/s ({lo * 3.6:.1f} km/h) up to the highest speed considered")
            else:
                lines.append(
                    f"self-stable from {lo:.4f} m/s ({lo * 3.6:.1f} km/h) to {hi:.4f} m/s ({hi * 3.6:.1f} km/h)"
                )
        lines.extend(f"warning: {w}" for w in self.warnings)
        return "\n".join(lines)


@dataclass(frozen=True)
class SpeedCheck:
    """Whether a design balances itself at ``speed`` (m/s): ``self_stable`` (every
    eigenvalue has a negative real part), and by how much it misses: ``below_weave_by``,
    ``above_capsize_by`` (m/s, None when it does not)."""

    speed: float
    self_stable: bool
    below_weave_by: Optional[float]
    above_capsize_by: Optional[float]

    def __bool__(self) -> bool:
        return self.self_stable


@dataclass(frozen=True)
class BatchResult:
    """Critical speeds of many designs (m/s), one entry per design in input order: NaN where
    a design has none or is invalid; ``error`` is None, or the message of an invalid
    design (naming the design and the parameter)."""

    weave_speed: np.ndarray
    capsize_speed: np.ndarray
    weave_birth_speed: np.ndarray
    error: List[Optional[str]] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.weave_speed)

    def to_dict(self) -> Dict[str, Any]:
        """The columns ``weave_speed``, ``capsize_speed``, ``weave_birth_speed``, ``error``."""
        return {
            "weave_speed": self.weave_speed,
            "capsize_speed": self.capsize_speed,
            "weave_birth_speed": self.weave_birth_speed,
            "error": self.error,
        }


def _number(source: str, name: str, value: Any) -> float:
    value = getattr(value, "nominal_value", value)
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{source}: `{name}` = {value!r}: expected a number") from None


class Bicycle:
    """A model (``whipple`` by default, see :func:`models`) with a validated parameter set.

    ``Bicycle(parameters)`` takes a mapping of the model's parameters by BicycleParameters'
    names (for the Whipple model the Meijaard et al. 2007 benchmark parameters ``w, c, lam,
    rR, rF, mR, IRxx, IRyy, xB, zB, mB, IBxx, IByy, IBzz, IBxz, xH, zH, mH, IHxx, IHyy,
    IHzz, IHxz, mF, IFxx, IFyy, g``; SI units: m, rad, kg, kg m², m/s²). Use
    :meth:`from_library`, :meth:`from_file`, :meth:`from_geometry` and
    :meth:`from_bicycleparameters` for the other sources. ``strict=True`` refuses, instead of
    warning about, principal moments that miss the triangle inequality.
    """

    __slots__ = ("_design",)

    def __init__(
        self,
        parameters: Mapping[str, Any],
        *,
        model: str = DEFAULT_MODEL,
        strict: bool = False,
        source: str = "parameters",
    ) -> None:
        if not isinstance(parameters, Mapping):
            raise TypeError(f"Bicycle() takes a mapping of parameter names to values, not {type(parameters).__name__}")
        values = [(str(k), _number(source, str(k), v)) for k, v in parameters.items()]
        self._design = _ext.design_from_parameters(values, source, model, strict, False)

    @classmethod
    def _wrap(cls, design: Any) -> "Bicycle":
        bike = cls.__new__(cls)
        bike._design = design
        return bike

    @classmethod
    def from_library(cls, name: str, *, model: str = DEFAULT_MODEL, strict: bool = False) -> "Bicycle":
        """A bicycle of the embedded library (see :func:`bicycles`), e.g. ``Benchmark``,
        ``Browser`` or ``Browser+Jason`` (any letter case)."""
        return cls._wrap(_ext.design_from_library(name, model, strict))

    @classmethod
    def from_file(cls, path: PathLike, *, model: str = DEFAULT_MODEL, strict: bool = False) -> "Bicycle":
        """A parameter file: TOML (``name = value``), BicycleParameters text
        (``name = value+/-sigma``) or a BicycleParameters YAML parameter set (``.yml``:
        ``Meijaard2007``, ``Moore2019``, or ``MooreRiderLean2012`` with
        ``model="rider_lean"``), as ``bikedyn --params``."""
        return cls._wrap(_ext.design_from_file(os.fspath(path), model, strict))

    @classmethod
    def from_geometry(
        cls,
        geometry: Union[None, PathLike, Mapping[str, float]] = None,
        *,
        changes: Optional[Mapping[str, float]] = None,
        model: str = DEFAULT_MODEL,
        strict: bool = False,
    ) -> "Bicycle":
        """Benchmark parameters generated from frame and rider dimensions (Moore & Hubbard
        2008), as ``bikedyn --geometry``: ``geometry`` is a geometry file's path, or a mapping
        of input changes (e.g. ``{"trail": 0.08}``; keys as ``table.key`` or bare, values in
        m, degrees, kg) to the nominal bicycle and rider; None is the nominal one.
        ``changes`` applies further changes to a file's inputs."""
        path: Optional[str] = None
        extra: Dict[str, float] = {}
        if isinstance(geometry, Mapping):
            extra.update(geometry)
        elif geometry is not None:
            path = os.fspath(geometry)
        if changes:
            extra.update(changes)
        items = [(str(k), _number("geometry", str(k), v)) for k, v in extra.items()]
        return cls._wrap(_ext.design_from_geometry(path, items, model, strict))

    @classmethod
    def from_bicycleparameters(cls, bicycle: Any, *, model: str = DEFAULT_MODEL, strict: bool = False) -> "Bicycle":
        """A BicycleParameters ``Bicycle`` (its ``parameters['Benchmark']``), or such a dict of
        benchmark parameters. Values with uncertainties (``uncertainties.ufloat``) are taken
        at their nominal value; keys the model has no parameter for are ignored."""
        params = getattr(bicycle, "parameters", None)
        if isinstance(params, Mapping) and "Benchmark" in params:
            values = params["Benchmark"]
            source = f"BicycleParameters {getattr(bicycle, 'bicycleName', 'Bicycle')}"
        elif isinstance(bicycle, Mapping):
            values, source = bicycle, "BicycleParameters parameters"
        else:
            raise TypeError(
                "from_bicycleparameters() takes a BicycleParameters Bicycle with benchmark parameters, "
                f"or a dict of them, not {type(bicycle).__name__}"
            )
        items = [(str(k), _number(source, str(k), v)) for k, v in values.items()]
        return cls._wrap(_ext.design_from_parameters(items, source, model, strict, True))

    # -- what it is ---------------------------------------------------------------------

    @property
    def model(self) -> str:
        """The model's name."""
        return self._design.model

    @property
    def source(self) -> str:
        """Where the parameters came from (a path, a library name, ``parameters``)."""
        return self._design.source

    @property
    def coordinates(self) -> List[str]:
        """The canonical coordinates q, in matrix order (rad)."""
        return self._design.coordinates

    @property
    def lean(self) -> Optional[str]:
        """The coordinate the model's roles name lean."""
        return self._design.roles[0]

    @property
    def steer(self) -> Optional[str]:
        """The coordinate the model's roles name steer."""
        return self._design.roles[1]

    @property
    def warnings(self) -> List[str]:
        """What reading and validating the parameters found possible but implausible."""
        return self._design.warnings

    @property
    def parameters(self) -> Dict[str, float]:
        """The model's parameters (SI units), in the evaluators' order."""
        return self._design.parameters()

    def __repr__(self) -> str:
        return f"Bicycle(model={self.model!r}, source={self.source!r})"

    # -- linear analysis ----------------------------------------------------------------

    def canonical(self) -> Dict[str, Any]:
        """The canonical matrices as n×n arrays: ``M`` (kg m²), ``C0`` (N m s),
        ``C1`` (kg m², per m/s of speed), ``K0`` (kg m, per m/s² of gravity), ``K2`` (kg, per
        (m/s)² of speed), ``Ks`` (N m), and ``g`` (m/s²)."""
        return self._design.canonical()

    def eig(self, speeds: Any, vectors: bool = False) -> Any:
        """The 2n eigenvalues (1/s) at each of ``speeds`` (m/s) as a complex array
        (n_speeds, 2n), sorted by real part as ``bikedyn eig``. With ``vectors=True`` also the
        mode shapes, complex (n_speeds, 2n, n): the amplitudes of the coordinates in each
        eigenvector, the largest of modulus 1 and phase 0."""
        v = np.ascontiguousarray(np.atleast_1d(np.asarray(speeds, dtype=np.float64)))
        if v.ndim != 1:
            raise ValueError(f"speeds must be a number or a 1-d array, got shape {v.shape}")
        return self._design.eig(v, vectors)

    def stability(self, max_speed: float = DEFAULT_MAX_SPEED) -> Stability:
        """The weave, capsize and weave-birth speeds and the self-stable intervals on
        [0, max_speed] (m/s)."""
        return Stability._from(self._design.stability(float(max_speed)), self.warnings)

    def check_speed(self, speed: float, max_speed: float = DEFAULT_MAX_SPEED) -> SpeedCheck:
        """Whether the bicycle balances itself (hands free) at ``speed`` (m/s), as
        ``bikedyn stability --check-speed``."""
        d = self._design.check_speed(float(speed), float(max_speed))
        return SpeedCheck(d["speed"], d["self_stable"], d["below_weave_by"], d["above_capsize_by"])

    # -- nonlinear motion ---------------------------------------------------------------

    def eom(
        self,
        speed: float,
        lean: float = 0.0,
        steer: float = 0.0,
        lean_rate: float = 0.0,
        steer_rate: float = 0.0,
        lean_torque: float = 0.0,
        steer_torque: float = 0.0,
        *,
        set: Optional[Mapping[str, float]] = None,
        inputs: Optional[Mapping[str, float]] = None,
    ) -> Dict[str, Any]:
        """The nonlinear equations of motion at one state, as ``bikedyn eom --json``: every
        coordinate (rad), speed (rad/s) and ``<coordinate>_acc`` (rad/s²) by name, ``speed``
        (m/s), ``speed_rate`` (m/s²), ``contact_x_rate``, ``contact_y_rate`` (m/s),
        ``kinetic_energy``, ``potential_energy`` (J) and ``units``. The start is steady
        straight running at ``speed`` with lean, steer (rad) and their rates (rad/s) on the
        coordinates the model's roles name; torques in N m; ``set`` and ``inputs`` give other
        coordinates, speeds and inputs by name."""
        rows = self._design.eom(
            float(speed),
            [float(lean), float(steer)],
            [float(lean_rate), float(steer_rate)],
            [float(lean_torque), float(steer_torque)],
            [(k, float(v)) for k, v in (set or {}).items()],
            [(k, float(v)) for k, v in (inputs or {}).items()],
        )
        out: Dict[str, Any] = {name: value for name, value, _ in rows}
        out["units"] = {name: unit for name, _, unit in rows}
        return out

    def simulate(
        self,
        speed: float,
        lean: float = 0.0,
        steer: float = 0.0,
        lean_rate: float = 0.0,
        steer_rate: float = 0.0,
        lean_torque: float = 0.0,
        steer_torque: float = 0.0,
        *,
        duration: float = 5.0,
        step: float = 0.01,
        pulse: Optional[Tuple[float, float, float]] = None,
        set: Optional[Mapping[str, float]] = None,
        inputs: Optional[Mapping[str, float]] = None,
        fall_lean: float = _ext.DEFAULT_FALL_LEAN,
        steer_limit: float = _ext.DEFAULT_STEER_LIMIT,
        rtol: float = _ext.DEFAULT_RTOL,
        atol: float = _ext.DEFAULT_ATOL,
    ) -> Dict[str, Any]:
        """The nonlinear motion for ``duration`` seconds sampled every ``step`` seconds, as
        ``bikedyn simulate --json``: one numpy array per column (``t`` s, ``x``, ``y`` m, the
        coordinates rad, their rates rad/s, ``speed`` m/s, ``energy`` J), ``units`` and the
        ``summary`` (``fell_over``, ``fall_cause``, ``fall_time``, ``max_constraint_residual``,
        ``energy_drift``, …). ``pulse`` = (amplitude N m, start s, duration s) of a steer
        torque pulse; the start, torques, ``set`` and ``inputs`` as for :meth:`eom`; a fall is
        |lean| ≥ ``fall_lean`` or |steer| ≥ ``steer_limit`` (rad)."""
        columns, summary = self._design.simulate(
            float(speed),
            [float(lean), float(steer)],
            [float(lean_rate), float(steer_rate)],
            [float(lean_torque), float(steer_torque)],
            [(k, float(v)) for k, v in (set or {}).items()],
            [(k, float(v)) for k, v in (inputs or {}).items()],
            float(duration),
            float(step),
            float(fall_lean),
            float(steer_limit),
            float(rtol),
            float(atol),
            None if pulse is None else tuple(float(x) for x in pulse),
        )
        out: Dict[str, Any] = {name: values for name, _, values in columns}
        out["units"] = {name: unit for name, unit, _ in columns}
        out["summary"] = json.loads(summary)
        return out


# -- batches -------------------------------------------------------------------------------


def _columns(data: Any, what: str = "params") -> Tuple[List[str], List[np.ndarray], int]:
    """Names and float64 columns of equal length from a mapping of arrays (scalars are
    broadcast), a pandas DataFrame or a numpy structured array."""
    if isinstance(data, np.ndarray) and data.dtype.names:
        items = [(name, data[name]) for name in data.dtype.names]
    elif hasattr(data, "columns") and hasattr(data, "__getitem__") and not isinstance(data, Mapping):
        items = [(str(name), np.asarray(data[name])) for name in data.columns]
    elif isinstance(data, Mapping):
        items = list(data.items())
    else:
        raise TypeError(
            f"{what} must be a dict of equal-length arrays, a pandas DataFrame or a numpy structured array, "
            f"not {type(data).__name__}"
        )
    arrays = []
    for name, values in items:
        try:
            a = np.asarray(values, dtype=np.float64)
        except (TypeError, ValueError):
            raise ParameterError(f"{what}: `{name}` is not numeric") from None
        if a.ndim > 1:
            raise ValueError(f"{what}: `{name}` must be 1-d (one value per design), got shape {a.shape}")
        arrays.append((str(name), a))
    lengths = [(name, a.shape[0]) for name, a in arrays if a.ndim == 1]
    n = lengths[0][1] if lengths else 1
    for name, length in lengths:
        if length != n:
            raise ValueError(
                f"{what}: `{name}` has {length} values, but `{lengths[0][0]}` has {n}: "
                "every column needs one value per design"
            )
    names = [name for name, _ in arrays]
    columns = [np.ascontiguousarray(np.broadcast_to(a, (n,)) if a.ndim == 0 else a) for _, a in arrays]
    return names, columns, n


def _batch(raw: Tuple[np.ndarray, np.ndarray, np.ndarray, List[Optional[str]]]) -> BatchResult:
    weave, capsize, birth, error = raw
    return BatchResult(weave, capsize, birth, list(error))


def stability_batch(
    params: Any,
    model: str = DEFAULT_MODEL,
    max_speed: float = DEFAULT_MAX_SPEED,
    *,
    strict: bool = False,
    first_index: int = 0,
) -> BatchResult:
    """Weave, capsize and weave-birth speeds (m/s) of many designs at once, computed in Rust
    across all cores with the GIL released.

    ``params`` holds every parameter of the model (see :func:`models`) as equal-length arrays
    (scalars are broadcast): a dict, a pandas DataFrame or a numpy structured array. An
    invalid design gets NaN speeds and its message in ``error`` (``design <i>: <parameter> =
    …``, with i counted from ``first_index``); one bad design never fails the batch.
    """
    names, columns, _ = _columns(params)
    return _batch(_ext.stability_batch(names, columns, model, float(max_speed), strict, int(first_index)))


def geometry_batch(
    inputs: Any,
    base: Optional[PathLike] = None,
    model: str = DEFAULT_MODEL,
    max_speed: float = DEFAULT_MAX_SPEED,
    *,
    strict: bool = False,
) -> BatchResult:
    """As :func:`stability_batch` for designs generated from a geometry: the geometry file
    ``base`` (the nominal bicycle and rider when None) with the inputs named in ``inputs``
    (see :func:`geometry_inputs`; m, degrees, kg) set per design."""
    names, columns, _ = _columns(inputs, "inputs")
    path = None if base is None else os.fspath(base)
    return _batch(_ext.geometry_stability_batch(path, names, columns, model, float(max_speed), strict))

