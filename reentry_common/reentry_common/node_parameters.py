"""One parameter mechanism for every node: type, bounds, choices and description declared once.

Each field of a node's parameter dataclass is one ROS parameter, declared with :func:`describe`::

    gain_multiplier: float = describe(0.04, "common factor on Kp, Ki and Kd [-]",
                                      minimum=0.0, exclusive_minimum=True, maximum=100.0)

The field's :class:`ParameterSpec` (in its metadata) is the single source of truth. It serves
the node declaration (a ``ParameterDescriptor`` with ``FloatingPointRange``/``IntegerRange`` and
``read_only``, as rclpy has them; :func:`declare_node_parameters`), the ROS-layout file loader
(:func:`load_node_parameters`), the ``--set`` coercion of runs and scripts
(:func:`coerce_parameter`), and the generated ``config/*.yaml`` files and docs tables. A
dataclass's ``__post_init__`` keeps only the rules between fields.

The type is the default's: ``bool``, ``int``, ``float`` (an integer in a file or ``--set`` is
taken as a float), ``str``, or a ``list`` of floats or of strings (a non-empty default says which;
an empty one is refused: rclpy declares ``[]`` a byte array, ros2/rclpy#912).
Every invalid value becomes a
:class:`~reentry_common.config.ConfigError` whose message is the one line a user reads.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, TypeVar

from .config import ConfigError, ros_parameter_sections

__all__ = [
    "NodeParameters",
    "ParameterSpec",
    "describe",
    "parameter_specs",
    "parameter_defaults",
    "coerce_parameter",
    "make_parameters",
    "load_node_parameters",
    "declare_node_parameters",
    "parameter_type_errors",
]

T = TypeVar("T")
_INT64 = (-(2**63), 2**63 - 1)
_KINDS = {bool: "true or false", int: "an integer", float: "a number", str: "a string", list: "a list of numbers"}


@dataclass(frozen=True)
class ParameterSpec:
    """What a parameter may hold: its kind, bounds, choices, list length, and whether it is read-only."""

    description: str
    kind: type
    minimum: float | None = None
    maximum: float | None = None
    exclusive_minimum: bool = False
    exclusive_maximum: bool = False
    choices: tuple[str, ...] | None = None
    length: int | None = None  # lists: exact number of elements
    read_only: bool = True
    element: type = float  # lists: float or str
    source: str = ""  # where the default comes from (thesis line, table, tuning), for the docs

    def constraint(self) -> str:
        """The rule in words (descriptor ``additional_constraints``, docs), e.g. ``in (0, 100]``."""
        if self.choices:
            return "one of " + ", ".join(self.choices)
        if self.kind is list:
            what = "finite numbers" if self.element is float else "strings"
            return f"{self.length} {what}" if self.length else what
        lo, hi = self.minimum, self.maximum
        if lo is not None and hi is not None:
            return f"in {'(' if self.exclusive_minimum else '['}{lo:g}, {hi:g}{')' if self.exclusive_maximum else ']'}"
        if lo is not None:
            return f"{'>' if self.exclusive_minimum else '>='} {lo:g}"
        if hi is not None:
            return f"{'<' if self.exclusive_maximum else '<='} {hi:g}"
        return ""

    def check(self, name: str, value: Any) -> Any:
        """``value`` with this parameter's type, or ValueError naming ``name`` and the rule."""
        value = self._typed(name, value)
        if self.kind is list:
            if self.element is str:
                bad = [v for v in value if not isinstance(v, str)]
            else:
                bad = [
                    v for v in value if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v)
                ]
            if bad or (self.length is not None and len(value) != self.length):
                raise ValueError(f"{name} must be a list of {self.constraint()}, got {value!r}")
            return [self.element(v) for v in value]
        if self.kind in (int, float) and not self._within(value):
            raise ValueError(f"{name} must be {self.constraint()}, got {value!r}")
        if self.choices and value not in self.choices:
            raise ValueError(f"{name} must be {self.constraint()}, got {value!r}")
        return value

    def _typed(self, name: str, value: Any) -> Any:
        kind = self.kind
        ok = isinstance(value, kind) and not (kind is not bool and isinstance(value, bool))
        if kind is float and isinstance(value, int) and not isinstance(value, bool):
            value, ok = float(value), True
        if not ok:
            raise ValueError(f"{name} must be {_KINDS[kind]}, got {value!r}")
        if kind is float and not math.isfinite(value):
            raise ValueError(f"{name} must be a finite number, got {value!r}")
        return value

    def _within(self, v: float) -> bool:
        lo, hi = self.minimum, self.maximum
        if lo is not None and (v < lo or (self.exclusive_minimum and v == lo)):
            return False
        return not (hi is not None and (v > hi or (self.exclusive_maximum and v == hi)))

    def descriptor(self, ros) -> Any:
        """The rcl_interfaces ``ParameterDescriptor`` of this spec, built with the runtime's classes
        (``ros``: :mod:`reentry_common.ros`); the range is closed, as ROS has it (an exclusive bound
        is also written in ``additional_constraints`` and checked when a value is set)."""
        d = ros.ParameterDescriptor(
            description=self.description, read_only=self.read_only, additional_constraints=self.constraint()
        )
        if self.kind in (int, float) and (self.minimum is not None or self.maximum is not None):
            if self.kind is int:
                lo = _INT64[0] if self.minimum is None else int(self.minimum)
                hi = _INT64[1] if self.maximum is None else int(self.maximum)
                d.integer_range = [ros.IntegerRange(from_value=lo, to_value=hi, step=1)]
            else:
                lo = -math.inf if self.minimum is None else float(self.minimum)
                hi = math.inf if self.maximum is None else float(self.maximum)
                d.floating_point_range = [ros.FloatingPointRange(from_value=lo, to_value=hi, step=0.0)]
        return d


def describe(
    default: Any,
    description: str,
    *,
    minimum: float | None = None,
    maximum: float | None = None,
    exclusive_minimum: bool = False,
    exclusive_maximum: bool = False,
    choices: tuple[str, ...] | None = None,
    length: int | None = None,
    read_only: bool = True,
    source: str = "",
) -> Any:
    """A dataclass field that is a node parameter: its default and its :class:`ParameterSpec`."""
    kind = list if isinstance(default, (list, tuple)) else type(default)
    if kind not in _KINDS:
        raise TypeError(f"unsupported parameter type {kind.__name__} (default {default!r})")
    if kind is list and not default:  # rclpy types a declared [] as a byte array (ros2/rclpy#912), as rclpy_compat does
        raise TypeError(f"a list parameter needs a non-empty default: rclpy would declare {description!r} a byte array")
    element = str if kind is list and all(isinstance(v, str) for v in default) else float
    spec = ParameterSpec(
        description,
        kind,
        minimum,
        maximum,
        exclusive_minimum,
        exclusive_maximum,
        tuple(choices) if choices else None,
        length,
        read_only,
        element,
        source,
    )
    spec.check("default", list(default) if kind is list else default)  # a bad declaration fails at import
    meta = {"parameter": spec, "description": description}
    if kind is list:
        value = [element(v) for v in default]
        return dataclasses.field(default_factory=lambda: list(value), metadata=meta)
    return dataclasses.field(default=default, metadata=meta)


class NodeParameters:
    """Base of the parameter dataclasses: each field is checked against its spec on construction
    (an integer given for a float becomes a float); :meth:`check_rules` holds the rules between fields."""

    def __post_init__(self):
        for name, spec in parameter_specs(type(self)).items():
            value = getattr(self, name)
            checked = spec.check(name, value)
            if checked is not value:
                object.__setattr__(self, name, checked)
        self.check_rules()

    def check_rules(self) -> None:
        """Raise ValueError if the fields, each valid, do not fit together."""


def parameter_specs(cls) -> dict[str, ParameterSpec]:
    """{name: spec} of a parameter dataclass, in declaration order."""
    return {f.name: f.metadata["parameter"] for f in dataclasses.fields(cls) if "parameter" in f.metadata}


def parameter_defaults(cls) -> dict[str, Any]:
    """{name: default} of a parameter dataclass (for YAML files and docs)."""
    out = {}
    for f in dataclasses.fields(cls):
        out[f.name] = f.default if f.default is not dataclasses.MISSING else f.default_factory()
    return out


def coerce_parameter(cls, name: str, value: Any, where: str) -> Any:
    """``value`` checked against the spec of ``cls.name``; ConfigError ``where: ...`` otherwise."""
    try:
        return parameter_specs(cls)[name].check(name, value)
    except ValueError as exc:
        raise ConfigError(f"{where}: {exc}") from None


def make_parameters(cls: type[T], values: dict[str, Any], where: str) -> T:
    """The dataclass from ``values`` (missing names take their defaults); an unknown name or a value
    its spec or the rules refuse gives a ConfigError ``where: ...``."""
    specs = parameter_specs(cls)
    unknown = sorted(set(values) - set(specs))
    if unknown:
        import difflib

        hint = difflib.get_close_matches(unknown[0], list(specs), n=1)
        raise ConfigError(
            f"{where}: unknown parameter '{unknown[0]}'" + (f" (did you mean '{hint[0]}'?)" if hint else "")
        )
    try:
        return cls(**values)
    except (ValueError, TypeError) as exc:
        raise ConfigError(f"{where}: {exc}") from None


def load_node_parameters(cls: type[T], node: str, path: str | Path, *, required: bool = False) -> T:
    """A node's parameters from a ROS-layout file (``node: {ros__parameters: {...}}``); names the file
    does not hold take their defaults (as ROS does) unless ``required``. ``use_sim_time`` is ROS's own."""
    sec = ros_parameter_sections(path, f"{node} parameter", nodes=[node])[node]
    values = {k: v for k, v in sec.data.items() if k != "use_sim_time"}
    if required:
        sec.check_keys(required=list(parameter_specs(cls)), optional=["use_sim_time"])
    return make_parameters(cls, values, f"{path}: {node}.ros__parameters")


def parameter_type_errors() -> tuple[type[Exception], ...]:
    """The runtime's exceptions for an override of the wrong type or an invalid value (rclpy or rclpy_compat)."""
    import importlib

    from .ros import rclpy

    exc = importlib.import_module(f"{rclpy.__name__}.exceptions")
    return exc.InvalidParameterTypeException, exc.InvalidParameterValueException


def declare_node_parameters(node, cls: type[T], on_change: Callable[[T], None] | None = None) -> T:
    """Declare every field of ``cls`` on ``node`` with its descriptor; return the checked values.

    An override the runtime refuses (wrong type, out of range) or that breaks a rule becomes a
    :class:`ConfigError` naming the node and the parameter. Later sets through the parameter API
    (``set_parameters``, the parameter services of rclpy) are checked by the same specs and
    cross-field rules; ``on_change`` receives the new dataclass when a set is accepted.
    """
    from . import ros

    specs = parameter_specs(cls)
    type_error, value_error = parameter_type_errors()
    values = {}
    for name, default in parameter_defaults(cls).items():
        spec = specs[name]
        try:
            node.declare_parameter(name, default, spec.descriptor(ros))
        except (type_error, value_error) as exc:
            reason = str(exc).removesuffix(f": {name}")
            if isinstance(exc, value_error):
                rule = spec.constraint()
            else:  # ROS types a value as written: 12 is an integer, not a double
                rule = "a floating-point number (write 12.0, not 12)" if spec.kind is float else _KINDS[spec.kind]
            raise ConfigError(f"{node.get_name()}: invalid parameter: {name} must be {rule} ({reason})") from None
        value = node.get_parameter(name).value
        values[name] = list(value) if spec.kind is list else value
    params = make_parameters(cls, values, f"{node.get_name()}: invalid parameter")
    current = {"params": params}

    def on_set(parameters):
        changes = {
            p.name: (list(p.value) if specs[p.name].kind is list else p.value) for p in parameters if p.name in specs
        }
        try:
            new = make_parameters(cls, {**dataclasses.asdict(current["params"]), **changes}, node.get_name())
        except ConfigError as exc:
            return ros.SetParametersResult(successful=False, reason=str(exc))
        current["params"] = new
        if on_change is not None:
            on_change(new)
        return ros.SetParametersResult(successful=True)

    node.add_on_set_parameters_callback(on_set)
    return params
