"""Message definitions, type hashes and QoS text as rosbag2 (Jazzy) stores them.

- Schema text (``ros2msg``): the root type's fields, then every dependency once, depth first,
  each dependency list in sorted order, each preceded by a blank line, a line of 80 ``=`` and
  ``MSG: pkg/Type`` -- the layout of rosbag2_cpp ``LocalMessageDefinitionSource::get_full_text``.
  The per-type text comes from the ``rosbags`` typestore (no comments: rosbag2 copies the
  installed ``.msg`` files verbatim, comments included; readers ignore comments).
- Type hash: REP-2011 ``RIHS01_...`` from ``typestore.hash_rihs01``.
- QoS: rosbag2 metadata version 9 YAML (``rosbag2_storage/src/rosbag2_storage/qos.cpp``): a list
  of profiles with string enums (``keep_last``, ``reliable``, ``volatile``, ``automatic``) and
  ``{sec, nsec}`` durations.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import yaml

__all__ = ["QosProfile", "DEFAULT_QOS", "BEST_EFFORT_QOS", "typestore", "msgdef", "type_hash",
           "qos_to_yaml", "qos_list", "qos_from_yaml"]

_PRIMITIVES = {"bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16",
               "uint16", "int32", "uint32", "int64", "uint64", "string", "wstring"}
SEPARATOR = "=" * 80


@dataclass(frozen=True)
class QosProfile:
    """An offered QoS profile as rosbag2 records it (rmw_qos_profile_t fields).

    Durations are ``(sec, nsec)``; ``(0, 0)`` is rmw's "default/unspecified" (what an rclpy
    publisher created with an int depth holds).
    """

    history: str = "keep_last"
    depth: int = 10
    reliability: str = "reliable"
    durability: str = "volatile"
    deadline: tuple[int, int] = (0, 0)
    lifespan: tuple[int, int] = (0, 0)
    liveliness: str = "automatic"
    liveliness_lease_duration: tuple[int, int] = (0, 0)
    avoid_ros_namespace_conventions: bool = False

    def to_dict(self) -> dict[str, Any]:
        """The profile as the mapping rosbag2 writes (key order as in qos.cpp)."""
        def dur(d: tuple[int, int]) -> dict[str, int]:
            return {"sec": int(d[0]), "nsec": int(d[1])}
        return {
            "history": self.history, "depth": int(self.depth), "reliability": self.reliability,
            "durability": self.durability, "deadline": dur(self.deadline),
            "lifespan": dur(self.lifespan), "liveliness": self.liveliness,
            "liveliness_lease_duration": dur(self.liveliness_lease_duration),
            "avoid_ros_namespace_conventions": bool(self.avoid_ros_namespace_conventions),
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "QosProfile":
        def dur(v: dict[str, int]) -> tuple[int, int]:
            return (int(v["sec"]), int(v["nsec"]))
        return cls(str(d["history"]), int(d["depth"]), str(d["reliability"]), str(d["durability"]),
                   dur(d["deadline"]), dur(d["lifespan"]), str(d["liveliness"]),
                   dur(d["liveliness_lease_duration"]), bool(d["avoid_ros_namespace_conventions"]))


DEFAULT_QOS = QosProfile()  # rclpy int depth 10: KEEP_LAST(10), RELIABLE, VOLATILE
BEST_EFFORT_QOS = QosProfile(depth=1, reliability="best_effort")  # e.g. a sensor-data style publisher


def qos_list(qos: QosProfile | list[QosProfile] | tuple[QosProfile, ...] | None) -> list[QosProfile]:
    if qos is None:
        return [DEFAULT_QOS]
    if isinstance(qos, QosProfile):
        return [qos]
    return list(qos)


def qos_to_yaml(profiles: list[QosProfile]) -> str:
    """The channel-metadata string ``offered_qos_profiles`` (a YAML list, block style)."""
    from .metadata import dump_yaml

    return dump_yaml([p.to_dict() for p in profiles]).rstrip("\n")


def qos_from_yaml(text: str) -> list[QosProfile]:
    if not text:
        return []
    return [QosProfile.from_dict(d) for d in (yaml.safe_load(text) or [])]


@lru_cache(maxsize=1)
def typestore():
    """The ``rosbags`` ROS 2 Jazzy typestore (shared, read-only use)."""
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_JAZZY)


def _short(name: str) -> str:
    """``pkg/msg/Type`` -> ``pkg/Type`` (how .msg files and the MSG: lines name types)."""
    parts = name.split("/")
    return f"{parts[0]}/{parts[-1]}" if len(parts) == 3 else name


def _full(name: str) -> str:
    parts = name.split("/")
    return f"{parts[0]}/msg/{parts[1]}" if len(parts) == 2 else name


def _own_text(store, msgtype: str) -> str:
    text, _ = store.gendefhash(msgtype, {}, 2)
    return text


def _deps(text: str) -> list[str]:
    found = set()
    for line in text.splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        typ = line.split()[0].split("[")[0].split("<")[0]
        if typ not in _PRIMITIVES and "/" in typ:
            found.add(typ)
    return sorted(found)


@lru_cache(maxsize=None)
def msgdef(msgtype: str) -> str:
    """The ``ros2msg`` schema text of ``msgtype`` (``pkg/msg/Type``) in rosbag2's layout."""
    store = typestore()
    if msgtype not in store.fielddefs:
        raise KeyError(f"{msgtype} is not in the ROS 2 Jazzy typestore")
    seen: set[str] = set()

    def full_text(name: str) -> str:
        text = _own_text(store, _full(name))
        out = [text]
        for dep in _deps(text):
            if dep not in seen:
                seen.add(dep)
                out.append(f"\n{SEPARATOR}\nMSG: {_short(dep)}\n")
                out.append(full_text(dep))
        return "".join(out)

    return full_text(msgtype)


@lru_cache(maxsize=None)
def type_hash(msgtype: str) -> str:
    """REP-2011 type hash ``RIHS01_<sha256>`` of ``msgtype``."""
    return typestore().hash_rihs01(msgtype)
