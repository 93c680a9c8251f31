"""Strict reading of the user's YAML files: one clear error naming the key.

Every user-facing file (scenario, vehicle) is read through :class:`Section`,
which refuses unknown keys, missing keys, non-numbers, NaN/inf and values out
of range with a :class:`ConfigError` whose message names the file and the
dotted key, e.g. ``scenario.yaml: eip.velocity_mps: must be > 0, got -5``.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Iterable

import yaml

__all__ = ["ConfigError", "Section", "load_yaml_mapping", "ros_parameter_sections"]


class ConfigError(ValueError):
    """A user input error; its message is the one line shown to the user."""


def load_yaml_mapping(path: str | Path, what: str) -> dict:
    """Read a YAML file whose top level must be a mapping."""
    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"{what} file not found: {p}")
    try:
        data = yaml.safe_load(p.read_text())
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or "invalid YAML"
        raise ConfigError(f"{p}: malformed YAML{where}: {problem}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{p}: cannot read {what} file: {exc}") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{p}: the {what} file must be a YAML mapping of keys, got {type(data).__name__}")
    return data


class Section:
    """A mapping from a user file, read key by key with validation."""

    def __init__(self, data: Any, source: str, prefix: str = ""):
        self.source = source
        self.prefix = prefix
        if not isinstance(data, dict):
            raise self.error(f"must be a mapping of keys, got {_describe(data)}", key=None)
        self.data = data

    def _name(self, key: str | None) -> str:
        if key is None:
            return self.prefix or "(top level)"
        return f"{self.prefix}.{key}" if self.prefix else key

    def error(self, message: str, key: str | None) -> ConfigError:
        return ConfigError(f"{self.source}: {self._name(key)}: {message}")

    def check_keys(self, required: Iterable[str], optional: Iterable[str] = ()) -> None:
        required = list(required)
        allowed = set(required) | set(optional)
        for key in self.data:
            if key not in allowed:
                hint = _closest(str(key), allowed)
                extra = f" (did you mean '{hint}'?)" if hint else f" (allowed: {', '.join(sorted(allowed))})"
                raise self.error(f"unknown key{extra}", key=str(key))
        for key in required:
            if key not in self.data:
                raise self.error("missing required key", key=key)

    def has(self, key: str) -> bool:
        return key in self.data

    def section(self, key: str) -> "Section":
        return Section(self.data[key], self.source, self._name(key))

    def number(
        self,
        key: str,
        *,
        minimum: float | None = None,
        maximum: float | None = None,
        exclusive_minimum: float | None = None,
        default: float | None = None,
    ) -> float:
        if key not in self.data:
            if default is None:
                raise self.error("missing required key", key=key)
            return float(default)
        return self.check_number(
            self.data[key], key, minimum=minimum, maximum=maximum, exclusive_minimum=exclusive_minimum
        )

    def check_number(self, value, key, *, minimum=None, maximum=None, exclusive_minimum=None) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.error(f"must be a number, got {_describe(value)}", key=key)
        v = float(value)
        if not math.isfinite(v):
            raise self.error(f"must be a finite number, got {v}", key=key)
        if exclusive_minimum is not None and not v > exclusive_minimum:
            raise self.error(f"must be > {exclusive_minimum:g}, got {v:g}", key=key)
        if minimum is not None and v < minimum:
            raise self.error(f"must be >= {minimum:g}, got {v:g}", key=key)
        if maximum is not None and v > maximum:
            raise self.error(f"must be <= {maximum:g}, got {v:g}", key=key)
        return v

    def number_list(self, key: str, *, min_length: int = 1, **bounds) -> list[float]:
        if key not in self.data:
            raise self.error("missing required key", key=key)
        value = self.data[key]
        if not isinstance(value, list) or len(value) < min_length:
            raise self.error(f"must be a list of at least {min_length} numbers, got {_describe(value)}", key=key)
        return [self.check_number(v, f"{key}[{i}]", **bounds) for i, v in enumerate(value)]

    def string(self, key: str, default: str | None = None, choices: Iterable[str] | None = None) -> str:
        if key not in self.data:
            if default is None:
                raise self.error("missing required key", key=key)
            return default
        value = self.data[key]
        if not isinstance(value, str) or not value:
            raise self.error(f"must be a non-empty string, got {_describe(value)}", key=key)
        if choices is not None and value not in choices:
            raise self.error(f"must be one of {', '.join(choices)}, got '{value}'", key=key)
        return value


def _describe(value: Any) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, str):
        return f"the string '{value}'"
    if isinstance(value, (list, dict)):
        return f"a {type(value).__name__} of {len(value)}"
    return f"{type(value).__name__} {value!r}"


def _closest(key: str, allowed: Iterable[str]) -> str | None:
    import difflib

    matches = difflib.get_close_matches(key, list(allowed), n=1, cutoff=0.6)
    return matches[0] if matches else None


def ros_parameter_sections(path: str | Path, what: str, nodes: Iterable[str] | None = None) -> dict[str, "Section"]:
    """The ``ros__parameters`` section of every node of a ROS-layout parameter file
    (``node_name: {ros__parameters: {...}}``); ``nodes``: the node names the file must hold, no others."""
    top = Section(load_yaml_mapping(path, what), str(path))
    if nodes is not None:
        top.check_keys(required=list(nodes))
    out = {}
    for node in top.data:
        sec = top.section(str(node))
        sec.check_keys(required=["ros__parameters"])
        out[str(node)] = sec.section("ros__parameters")
    return out
