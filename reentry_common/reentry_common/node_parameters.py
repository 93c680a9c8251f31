"""Declare a node's parameters from a dataclass of defaults, and read them back validated.

Each field of the dataclass is one ROS parameter: its default is the field's,
its description the field's ``metadata["description"]``. Validation is the
dataclass's own (``__post_init__`` raising ``ValueError``); an invalid value
becomes a :class:`~reentry_common.config.ConfigError` naming the node and
parameter, the one line a user reads.
"""
from __future__ import annotations

import dataclasses
from typing import Any, TypeVar

from .config import ConfigError

__all__ = ["declare_dataclass_parameters", "describe", "parameter_defaults", "parameter_type_errors"]

T = TypeVar("T")


def describe(default: Any, description: str, **kwargs) -> Any:
    """A dataclass field with a default and the description its ROS parameter carries."""
    if isinstance(default, (list, tuple)):
        value = list(default)
        return dataclasses.field(default_factory=lambda: list(value), metadata={"description": description}, **kwargs)
    return dataclasses.field(default=default, metadata={"description": description}, **kwargs)


def parameter_defaults(cls) -> dict[str, Any]:
    """{name: default} of a parameter dataclass (for YAML files and docs)."""
    out = {}
    for f in dataclasses.fields(cls):
        out[f.name] = f.default if f.default is not dataclasses.MISSING else f.default_factory()
    return out


_KINDS = {bool: "true or false", int: "an integer", float: "a floating-point number (write 12.0, not 12)",
          str: "a string", list: "a list like the default"}


def parameter_type_errors() -> tuple[type[Exception], ...]:
    """The runtime's exceptions for an override of the wrong type or an invalid value (rclpy or rclpy_compat)."""
    import importlib

    from .ros import rclpy

    exc = importlib.import_module(f"{rclpy.__name__}.exceptions")
    return exc.InvalidParameterTypeException, exc.InvalidParameterValueException


def declare_dataclass_parameters(node, cls: type[T], descriptor_type, read_only: bool = False) -> T:
    """Declare every field of ``cls`` on ``node`` (defaults from the dataclass) and return the validated values.

    An override of the wrong type (``-p gain:=2`` for a double: rclpy refuses it) becomes a
    :class:`ConfigError` too, not a traceback.
    """
    values = {}
    errors = parameter_type_errors()
    for name, default in parameter_defaults(cls).items():
        f = next(x for x in dataclasses.fields(cls) if x.name == name)
        descriptor = descriptor_type(description=f.metadata.get("description", ""), read_only=read_only)
        try:
            node.declare_parameter(name, default, descriptor)
        except errors as exc:
            reason = str(exc).removesuffix(f": {name}")
            raise ConfigError(f"{node.get_name()}: invalid parameter: {name} must be {_KINDS[type(default)]} "
                              f"({reason})") from None
        value = node.get_parameter(name).value
        values[name] = list(value) if isinstance(default, list) else value
    try:
        return cls(**values)
    except (ValueError, TypeError) as exc:
        raise ConfigError(f"{node.get_name()}: invalid parameter: {exc}") from None
