"""``regress``: re-run the flight software on a recorded bag and compare every output with the log.

Fresh instances of :class:`NavigationNode`, :class:`GuidanceNode` and :class:`ControlNode` are
fed the *recorded inputs* of each (the topics the contract says they subscribe to, plus
``/clock``), step by step in stamp order (the ``builtin_interfaces/Time`` every contract message
starts with: the log time of our bags; ``ros2 bag record`` logs receive time instead), each
step's messages in recorded order, with the recorded parameters (the bag's
``parameters.yaml`` attachment, the scenario and vehicle files from its attachments) and the
user's ``--set`` overrides. Each node is driven by the recording alone, not by the other new
nodes, so a change in one law shows up on that node's outputs only.

Isolation: each node runs on its own context and domain id of rclpy_compat's in-process bus,
with the recorded inputs published by a player node and its outputs taken (raw CDR) by
stand-ins that carry the names of the subscribers the contract gives those outputs
(``guidance_node`` for navigation's, ``control_node`` for guidance's, ``reentry_sim_node`` for
control's), so the nodes' start-up gate (``reentry_common.lockstep``) opens exactly as in a run.

Comparison: per output topic and stamp, the new message against the recorded one: equal CDR
bytes match; otherwise both are decoded and compared leaf by leaf (``bag.flatten`` paths).
Exact by default (``==``, NaN equal to NaN); with ``tolerance`` T > 0 two floats match when
``|new - recorded| <= T * max(|new|, |recorded|)`` (``math.isclose`` with ``abs_tol=0``), and so
do strings that both read as floats (the profile coefficients of ``/guidance/status`` are
``repr(float)`` text). Integers, booleans and other strings are always compared exactly. A
recorded message without a new one (or the reverse) is a divergence too.
"""
from __future__ import annotations

import math
import os
import tempfile
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

from reentry_common.config import ConfigError
from reentry_common.topics import CONTROL, GUIDANCE, NAVIGATION, PLANT, TOPICS, topic
from reentry_sil.bag import BagError, flatten
from reentry_sil.bag.reader import find_mcap, scan_mcap
from reentry_sil.bag.run_inputs import (
    PARAMETERS_ATTACHMENT,
    SCENARIO_ATTACHMENT,
    VEHICLE_ATTACHMENT,
    scanned_attachments,
    write_attachment,
)
from reentry_sil.bag.schema import typestore
from reentry_sil.recorder.recorder_node import cdr_stamp_ns

__all__ = ["REGRESSED_NODES", "node_inputs", "node_outputs", "Divergence", "RegressResult",
           "regress_bag", "compare_cdr", "format_result"]

REGRESSED_NODES = (NAVIGATION, GUIDANCE, CONTROL)
_ORDER = {t.name: i for i, t in enumerate(TOPICS)}
# Domain ids of the in-process bus used by regress (one per node); any unused ids would do.
_DOMAINS = {NAVIGATION: 230, GUIDANCE: 231, CONTROL: 232}
_SPINS_PER_STEP = 200  # bound on callbacks per step and node (a step needs about ten)


def node_inputs(node: str) -> list[str]:
    """The contract topics ``node`` subscribes to, ``/clock`` first."""
    return [t.name for t in TOPICS if node in t.subscribers]


def node_outputs(node: str) -> list[str]:
    """The contract topics ``node`` publishes."""
    return [t.name for t in TOPICS if t.publisher == node]


@dataclass(frozen=True)
class Divergence:
    """One output message that differs: where, and the first field that does."""

    topic: str
    stamp_ns: int
    field: str  # flattened path, or '<message>' for a missing/extra message
    recorded: Any
    new: Any

    def describe(self) -> str:
        return (f"{self.topic} at t = {_t(self.stamp_ns)}, field {self.field}: "
                f"recorded {_v(self.recorded)}, new {_v(self.new)}")


@dataclass
class RegressResult:
    bag: str
    tolerance: float
    steps: int  # stamps fed
    compared: int = 0  # recorded output messages (plus new ones without a recorded twin)
    differing: int = 0
    per_topic: dict[str, list[int]] = field(default_factory=dict)  # topic -> [compared, differing]
    first: Divergence | None = None
    overrides: dict[str, dict[str, Any]] = field(default_factory=dict)
    truncated_to_ns: int | None = None  # an incomplete bag: stamps after this were not compared
    wall_time_s: float = 0.0

    @property
    def ok(self) -> bool:
        return self.differing == 0 and self.compared > 0


def _t(ns: int) -> str:
    return f"{ns / 1e9:.3f} s"


def _v(value: Any) -> str:
    if isinstance(value, str) and value.startswith("<") and value.endswith(">"):
        return value  # a marker: <absent>, <none>, <published>
    return repr(value)


# -- comparison ------------------------------------------------------------------------------

def _as_float(v: Any) -> float | None:
    if isinstance(v, bool):
        return None
    if isinstance(v, float):
        return v
    if isinstance(v, str):
        try:
            return float(v)
        except ValueError:
            return None
    return None


def _same(a: Any, b: Any, tolerance: float) -> bool:
    if isinstance(a, float) and isinstance(b, float):
        if a == b or (math.isnan(a) and math.isnan(b)):
            return True
        return tolerance > 0.0 and math.isclose(a, b, rel_tol=tolerance, abs_tol=0.0)
    if tolerance > 0.0 and isinstance(a, str) and isinstance(b, str) and a != b:
        fa, fb = _as_float(a), _as_float(b)
        if fa is not None and fb is not None:
            return _same(fa, fb, tolerance)
    return type(a) is type(b) and a == b


def compare_cdr(msgtype: str, recorded: bytes, new: bytes, tolerance: float = 0.0
                ) -> tuple[str, Any, Any] | None:
    """The first differing leaf ``(path, recorded, new)`` of two CDR messages, or None if they match."""
    if bytes(recorded) == bytes(new):
        return None
    store = typestore()
    rec = list(flatten(store.deserialize_cdr(bytes(recorded), msgtype)))
    cur = list(flatten(store.deserialize_cdr(bytes(new), msgtype)))
    cur_by_path = dict(cur)
    for path, value in rec:
        if path not in cur_by_path:
            return path, value, "<absent>"
        if not _same(value, cur_by_path[path], tolerance):
            return path, value, cur_by_path[path]
    rec_paths = {p for p, _ in rec}
    for path, value in cur:
        if path not in rec_paths:
            return path, "<absent>", value
    return None


# -- the bag ---------------------------------------------------------------------------------

@dataclass
class _Recording:
    messages: list[tuple[int, str, bytes]]  # (stamp, topic, cdr) in stamp order
    types: dict[str, str]
    attachments: dict[str, bytes]
    complete: bool


def _read(bag: Path, topics: set[str]) -> _Recording:
    path, _ = find_mcap(bag)
    scan = scan_mcap(path)
    chans = {}
    types = {}
    for cid, ch in scan.channels.items():
        sch = scan.schemas.get(ch.schema_id)
        chans[cid] = ch.topic
        types[ch.topic] = sch.name if sch else ""
    # grouped by the message's own stamp (= log time in our bags; ros2 bag record logs receive time)
    msgs = [(cdr_stamp_ns(data), chans[cid], data)
            for lt, _, cid, _, _, data in sorted(scan.messages, key=lambda m: (cdr_stamp_ns(m[5]), m[0], m[1]))
            if chans[cid] in topics]
    attachments, _ = scanned_attachments(scan)
    return _Recording(msgs, types, attachments, scan.complete)


def _read_recording(bag: Path, needed: set[str]) -> _Recording:
    """The recording of ``needed`` topics; an unreadable bag or a missing topic is a ConfigError."""
    try:
        rec = _read(bag, needed)
    except BagError as exc:
        raise ConfigError(str(exc)) from None
    missing = sorted(needed - set(rec.types), key=_ORDER.get)
    if missing:
        raise ConfigError(f"{bag}: the bag lacks {', '.join(missing)} (regress needs every input and output of "
                          f"{', '.join(REGRESSED_NODES)})")
    return rec


def _steps(rec: _Recording, needed: set[str]) -> tuple[dict[int, list[tuple[str, bytes]]], int | None]:
    """(stamp -> that step's (topic, cdr) in recorded order, stamp of the cut of an incomplete bag or None)."""
    steps: dict[int, list[tuple[str, bytes]]] = {}
    for lt, topic_name, data in rec.messages:
        steps.setdefault(lt, []).append((topic_name, data))
    if rec.complete:
        return steps, None
    # a killed run: keep the stamps at which every topic was recorded
    whole = [s for s, batch in steps.items() if {t for t, _ in batch} >= needed]
    truncated = max(whole) if whole else -1
    return {s: b for s, b in steps.items() if s <= truncated}, truncated


def _by_topic(steps: dict[int, list[tuple[str, bytes]]]) -> dict[str, list[tuple[int, bytes]]]:
    """topic -> (stamp, cdr) of the steps, in stamp order."""
    out: dict[str, list[tuple[int, bytes]]] = {}
    for s in sorted(steps):
        for topic_name, data in steps[s]:
            out.setdefault(topic_name, []).append((s, data))
    return out


def _parameters(rec: _Recording, bag: Path, workdir: Path, params_files: list[Path] | None,
                overrides: dict[str, dict[str, Any]]) -> Path:
    """The parameter file of the re-run: recorded values, then ``params_files``, then ``overrides``."""
    from reentry_sil.runs.run_parameters import run_parameters, write_parameters_file

    recorded = _recorded_parameters(rec, bag, workdir, params_files)
    scenario = (write_attachment(rec.attachments, SCENARIO_ATTACHMENT, workdir / "scenario.yaml")
                or recorded.get(GUIDANCE, {}).get("scenario_file", ""))
    if not scenario:
        raise ConfigError(f"{bag}: no scenario: the bag has no scenario.yaml attachment and no guidance_node."
                          "scenario_file parameter")
    vehicle = (write_attachment(rec.attachments, VEHICLE_ATTACHMENT, workdir / "vehicle.yaml")
               or recorded.get(GUIDANCE, {}).get("vehicle_file", "") or None)
    # the re-run has no recorder: a recorded recorder_node would hold the node's start gate closed
    fixed = {node: {k: v for k, v in values.items() if k not in ("scenario_file", "vehicle_file", "recorder_node")}
             for node, values in recorded.items()}
    params = run_parameters(Path(scenario), Path(vehicle) if vehicle else None, overrides, fixed=fixed)
    return write_parameters_file(params, workdir / "parameters.yaml")


def _recorded_parameters(rec: _Recording, bag: Path, workdir: Path,
                         params_files: list[Path] | None) -> dict[str, dict[str, Any]]:
    """The re-run nodes' recorded parameters (attachment, then ``params_files``), each declared by the current node."""
    from reentry_sil.runs.run_parameters import read_parameters_file, run_parameters

    recorded: dict[str, dict[str, Any]] = {}
    stored = write_attachment(rec.attachments, PARAMETERS_ATTACHMENT, workdir / "recorded_parameters.yaml")
    if stored is not None:
        recorded = read_parameters_file(stored)
    elif not params_files:
        raise ConfigError(f"{bag}: the bag has no parameters.yaml attachment: give the run's parameters "
                          "with --params-file")
    for extra in params_files or []:
        for node, values in read_parameters_file(extra).items():
            recorded.setdefault(node, {}).update(values)
    defaults = run_parameters(Path("unused.yaml"), None, {})
    # only the re-run nodes' parameters matter (the plant is not re-run: its values are not used)
    recorded = {node: values for node, values in recorded.items() if node in REGRESSED_NODES}
    for node, values in recorded.items():
        for name in values:
            if name not in defaults[node]:
                raise ConfigError(f"{bag}: the recorded parameter {node}.{name} is not declared by the current "
                                  f"{node}: the bag predates a parameter change (refresh it, or --set around it)")
    return recorded


# -- the re-run ------------------------------------------------------------------------------

@contextmanager
def _in_process_bus() -> Iterator[None]:
    """RMW_IMPLEMENTATION unset while contexts are created: regress always uses the in-process bus."""
    saved = os.environ.pop("RMW_IMPLEMENTATION", None)
    try:
        yield
    finally:
        if saved is not None:
            os.environ["RMW_IMPLEMENTATION"] = saved


class _Harness:
    """One node under test on its own context: a player of its inputs, stand-ins taking its outputs."""

    def __init__(self, node_name: str, node_class, params_file: Path):
        from rclpy_compat.context import Context
        from reentry_common.lockstep import contract_outputs
        from reentry_common.ros import Node, executors, message_type, rclpy

        self.name = node_name
        self.context = Context()
        with _in_process_bus():
            rclpy.init(args=["reentry-sil-regress", "--ros-args", "--params-file", str(params_file)],
                       context=self.context, domain_id=_DOMAINS[node_name])
        self.inputs = node_inputs(node_name)
        self.outputs = node_outputs(node_name)
        self.received: dict[str, list[tuple[int, bytes]]] = {t: [] for t in self.outputs}
        self.nodes = []
        try:
            player = Node("reentry_regress_player", context=self.context, use_global_arguments=False)
            self.nodes.append(player)
            self.publishers = {t: player.create_publisher(message_type(topic(t).type), t, topic(t).depth)
                               for t in self.inputs}
            # stand-ins named as the contract's subscribers of the outputs, so the gate opens as in a run
            wanted = contract_outputs(node_name)
            names = sorted({s for subs in wanted.values() for s in subs})
            by_name = {n: [t for t in self.outputs if n in wanted.get(t, ())] for n in names}
            rest = [t for t in self.outputs if not wanted.get(t)]
            if rest:
                by_name["reentry_regress_outputs"] = rest
            for stand_in, topics in by_name.items():
                n = Node(stand_in, context=self.context, use_global_arguments=False)
                for t in topics:
                    n.create_subscription(message_type(topic(t).type), t,
                                          lambda data, t=t: self._take(t, data), 1000, raw=True)
                self.nodes.append(n)
            self.node = node_class(context=self.context)
            self.nodes.append(self.node)
            self.executor = executors.SingleThreadedExecutor(context=self.context)
            for n in self.nodes:
                self.executor.add_node(n)
        except BaseException:
            self.close()
            raise
        self._expected: dict[str, int] = {}

    def _take(self, topic_name: str, data: bytes) -> None:
        self.received[topic_name].append((cdr_stamp_ns(data), bytes(data)))

    def wait_ready(self, timeout_s: float = 10.0) -> None:
        """Spin until the node has subscribed to every input (its start-up gate has opened)."""
        end = time.monotonic() + timeout_s
        while any(p.get_subscription_count() == 0 for p in self.publishers.values()):
            if time.monotonic() > end:
                missing = [t for t, p in self.publishers.items() if p.get_subscription_count() == 0]
                raise RuntimeError(f"{self.name} did not subscribe to {', '.join(missing)} within {timeout_s:g} s")
            self.executor.spin_once(timeout_sec=0.01)

    def feed(self, batch: list[tuple[str, bytes]], expected: dict[str, int]) -> None:
        """Publish one step's recorded inputs, then spin until the step's outputs are in (bounded)."""
        for topic_name, data in batch:
            self.publishers[topic_name].publish(data)
        goal = {t: len(self.received[t]) + n for t, n in expected.items()}
        for _ in range(_SPINS_PER_STEP):
            if goal and all(len(self.received[t]) >= n for t, n in goal.items()):
                break
            self.executor.spin_once(timeout_sec=0.0)

    def drain(self) -> None:
        for _ in range(_SPINS_PER_STEP):
            self.executor.spin_once(timeout_sec=0.0)

    def close(self) -> None:
        for n in reversed(self.nodes):
            try:
                n.destroy_node()
            except Exception:  # noqa: BLE001 - best effort on the way out
                pass
        self.nodes = []
        self.context.try_shutdown()


def regress_bag(bag: Path, overrides: dict[str, dict[str, Any]] | None = None, *,
                tolerance: float = 0.0, params_files: list[Path] | None = None) -> RegressResult:
    """Re-run navigation, guidance and control on the recorded inputs of ``bag`` and compare outputs.

    Parameters
    ----------
    bag : Path
        A bag directory (or ``.mcap``) of a run: it must hold every input and output topic of
        the three nodes and ``/clock``; a bag left by a killed run is compared up to the last
        stamp at which all of them were recorded.
    overrides : dict, optional
        ``{node: {parameter: value}}`` on top of the recorded parameters (``--set``).
    tolerance : float
        Relative tolerance on floats; 0 = exact.
    params_files : list of Path, optional
        ROS-layout parameter files applied after the recorded parameters (for bags without a
        ``parameters.yaml`` attachment, e.g. from ``ros2 bag record``).
    """
    overrides = overrides or {}
    _check_arguments(tolerance, overrides)
    t0 = time.perf_counter()
    bag = Path(bag)
    if not bag.exists():
        raise ConfigError(f"bag not found: {bag}")
    classes = _node_classes()
    needed = {t for n in REGRESSED_NODES for t in node_inputs(n) + node_outputs(n)}
    rec = _read_recording(bag, needed)
    steps, truncated = _steps(rec, needed)
    result = RegressResult(str(bag), tolerance, len(steps), overrides=overrides, truncated_to_ns=truncated)
    with tempfile.TemporaryDirectory(prefix="reentry-regress-") as tmp:
        params_file = _parameters(rec, bag, Path(tmp), params_files, overrides)
        new = _rerun(steps, classes, params_file)
    _compare(result, _by_topic(steps), new, rec.types, truncated)
    result.wall_time_s = time.perf_counter() - t0
    return result


def _check_arguments(tolerance: float, overrides: dict[str, dict[str, Any]]) -> None:
    """Refuse a real-rclpy runtime, a bad tolerance and overrides of the plant (not re-run)."""
    from reentry_common.ros import USING_REAL_RCLPY

    if USING_REAL_RCLPY:
        raise ConfigError("regress runs the nodes on rclpy_compat's in-process bus: set REENTRY_SIL_RUNTIME=compat")
    if not (math.isfinite(tolerance) and tolerance >= 0.0):
        raise ConfigError(f"--tolerance must be a finite number >= 0, got {tolerance!r}")
    for node in overrides:
        if node == PLANT:
            raise ConfigError(f"--set {node}.*: regress re-runs {', '.join(REGRESSED_NODES)} only; "
                              f"{node} is not re-run (its recorded outputs are the inputs)")


def _node_classes() -> dict[str, type]:
    """The class of each re-run node, by node name."""
    from control_node.control_node import ControlNode
    from guidance_node.guidance_node import GuidanceNode
    from navigation_node.navigation_node import NavigationNode

    return {NAVIGATION: NavigationNode, GUIDANCE: GuidanceNode, CONTROL: ControlNode}


def _rerun(steps: dict[int, list[tuple[str, bytes]]], classes: dict[str, type],
           params_file: Path) -> dict[str, list[tuple[int, bytes]]]:
    """Feed every node its recorded inputs step by step; the outputs taken, by topic."""
    harnesses: list[_Harness] = []
    try:
        for name in REGRESSED_NODES:
            harnesses.append(_Harness(name, classes[name], params_file))
        for h in harnesses:
            h.wait_ready()
        for s in sorted(steps):
            for h in harnesses:
                _feed_step(h, steps[s])
        for h in harnesses:
            h.drain()
        return {t: v for h in harnesses for t, v in h.received.items()}
    finally:
        for h in reversed(harnesses):
            h.close()


def _feed_step(h: _Harness, batch: list[tuple[str, bytes]]) -> None:
    """One step's recorded inputs to one node, awaiting as many outputs as were recorded at that step."""
    inputs = [(t, d) for t, d in batch if t in h.publishers]
    expected: dict[str, int] = {}
    for t, _ in batch:
        if t in h.received:
            expected[t] = expected.get(t, 0) + 1
    if inputs:
        h.feed(inputs, expected)


def _compare(result: RegressResult, recorded: dict[str, list[tuple[int, bytes]]],
             new: dict[str, list[tuple[int, bytes]]], types: dict[str, str], truncated: int | None) -> None:
    first_key = None
    for topic_name in sorted(new, key=_ORDER.get):
        rec_by: dict[int, list[bytes]] = {}
        for s, d in recorded.get(topic_name, []):
            rec_by.setdefault(s, []).append(d)
        new_by: dict[int, list[bytes]] = {}
        for s, d in new[topic_name]:
            if truncated is not None and s > truncated:
                continue
            new_by.setdefault(s, []).append(d)
        counts = result.per_topic.setdefault(topic_name, [0, 0])
        for s in sorted(set(rec_by) | set(new_by)):
            r, n = rec_by.get(s, []), new_by.get(s, [])
            for i in range(max(len(r), len(n))):
                counts[0] += 1
                if i >= len(n):
                    diff = ("<message>", "<published>", "<none>")
                elif i >= len(r):
                    diff = ("<message>", "<none>", "<published>")
                else:
                    diff = compare_cdr(types[topic_name], r[i], n[i], result.tolerance)
                if diff is None:
                    continue
                counts[1] += 1
                key = (s, _ORDER[topic_name])
                if first_key is None or key < first_key:
                    first_key = key
                    result.first = Divergence(topic_name, s, *diff)
    result.compared = sum(c for c, _ in result.per_topic.values())
    result.differing = sum(d for _, d in result.per_topic.values())


def format_result(result: RegressResult) -> str:
    """One line: OK with the counts, or the first divergence and the number of differing messages."""
    how = "exactly" if result.tolerance == 0.0 else f"within relative tolerance {result.tolerance:g}"
    cut = "" if result.truncated_to_ns is None else f", up to t = {_t(result.truncated_to_ns)} (incomplete bag)"
    if result.ok:
        return (f"regress: OK: {result.compared} output messages of {', '.join(REGRESSED_NODES)} match the "
                f"recording {how} ({result.steps} steps{cut})")
    if result.first is None:
        return f"regress: FAIL: no output messages to compare ({result.steps} steps{cut})"
    topics = ", ".join(f"{t} {d}/{c}" for t, (c, d) in result.per_topic.items() if d)
    return (f"regress: FAIL: first divergence: {result.first.describe()}; {result.differing} of "
            f"{result.compared} output messages differ ({topics}; compared {how}{cut})")
