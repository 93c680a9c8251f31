"""The golden bag: the IXV case's flight-software traffic, kept in ``tests/data/`` for regression.

It holds what ``regress`` needs and nothing else: ``/clock`` and every input and output topic of
navigation, guidance and control (11 of the contract's 17 topics; the plant's telemetry-only
topics ``/sim/navsat``, ``/sim/flight_path``, ``/sim/aero``, ``/sim/loads``, ``/sim/heating``
and ``/sim/corridor`` are left out), with the run info and the scenario and parameter files as
attachments. The run is made like ``reentry-sil run`` (``prepare_mission``: footprint check and
pre-entry sweep; the four nodes in-process on one executor) with file paths relative to the
repository, so the stored ``parameters.yaml`` names no machine's folders.

``scripts/refresh_golden_bag.py`` rewrites it; docs/logging.md says when.
"""
from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path
from typing import Any

from reentry_common.topics import TOPICS
from reentry_sil.bag import BagWriter
from reentry_sil.bag.reader import find_mcap, scan_mcap
from reentry_sil.bag.schema import DEFAULT_QOS, qos_from_yaml
from reentry_sil.regression.regress import REGRESSED_NODES, node_inputs, node_outputs

__all__ = ["GOLDEN_SCENARIO", "GOLDEN_DIR", "GOLDEN_SPLINE_DIR", "GOLDEN_SPLINE_OVERRIDES", "GOLDEN_TOLERANCE",
           "golden_topics", "filter_bag", "record_golden_bag"]

GOLDEN_SCENARIO = "scenarios/ixv_nominal.yaml"  # relative to the repository
GOLDEN_DIR = "tests/data/golden_ixv_nominal"
# The same case flown with the spline profile (thesis ch. 4, equidistant mode): its own golden bag.
GOLDEN_SPLINE_DIR = "tests/data/golden_ixv_spline"
GOLDEN_SPLINE_OVERRIDES = {"guidance_node": {"profile": "spline", "spline_mode": "equidistant"}}
# The relative tolerance of the regression gate against a committed golden bag. On the machine that recorded it the
# code reproduces it bit for bit; on a CPU with other SIMD extensions (AVX-512 against AVX2: numpy dispatches its
# dot products and transcendental functions by them) the last bit of a value differs now and then (measured
# between two machines of this project: 1 of 9696 values, 1e-16 relative). Regress re-runs each step on the
# recorded inputs, so such a difference cannot grow; a real change of behaviour is many orders above it.
GOLDEN_TOLERANCE = 1e-12


def golden_topics() -> list[str]:
    """``/clock`` and the inputs and outputs of the regressed nodes, in contract order."""
    wanted = {t for n in REGRESSED_NODES for t in node_inputs(n) + node_outputs(n)} | {"/clock"}
    return [t.name for t in TOPICS if t.name in wanted]


def filter_bag(src: Path, dst: Path, topics: list[str], *, run_info: dict[str, Any] | None = None) -> dict:
    """Copy the messages of ``topics`` from bag ``src`` into a new bag ``dst`` (like ``mcap filter``).

    Log and publish times, per-topic order, offered QoS and the attachments are kept; the run
    info is the source's, updated with ``run_info``. Returns ``{topic: count}``.
    """
    path, _ = find_mcap(src)
    scan = scan_mcap(path)
    chans = {}
    info: dict[str, Any] = {}
    for name, rec in scan.metadata:
        if name == "reentry_sil":
            info = dict(rec)
    info.update(run_info or {})
    atts = {a["name"]: bytes(a["data"]) for a in scan.attachments}
    counts: dict[str, int] = {}
    with BagWriter(Path(dst), run_info=info, attachments=atts) as w:
        for cid, ch in sorted(scan.channels.items()):
            if ch.topic in topics:
                profiles = qos_from_yaml(ch.metadata.get("offered_qos_profiles", "")) or [DEFAULT_QOS]
                w.add_topic(ch.topic, scan.schemas[ch.schema_id].name, profiles)
                chans[cid] = ch.topic
        for lt, _, cid, _, pt, data in scan.messages:  # file order: the order they were recorded
            if cid in chans:
                w.write(chans[cid], lt, data, publish_time_ns=pt)
                counts[chans[cid]] = counts.get(chans[cid], 0) + 1
    return counts


def record_golden_bag(repo: Path, out: Path, *, git_revision: str = "unknown",
                      overrides: dict[str, dict[str, Any]] | None = None) -> dict:
    """Fly the golden case in-process from ``repo`` and write the golden bag directory ``out``.

    ``overrides``: parameters of the run (``{node: {name: value}}``, e.g. the spline profile's).
    ``out`` must not exist. Returns ``{topic: count}``.
    """
    from reentry_sil.runs.in_process import run_in_process
    from reentry_sil.runs.mission import prepare_mission
    from reentry_sil.runs.run_parameters import write_parameters_file

    repo = Path(repo).resolve()
    here = os.getcwd()
    os.chdir(repo)  # the nodes open the scenario by its relative path, as from a checkout
    try:
        setup = prepare_mission(Path(GOLDEN_SCENARIO), None, overrides or {})
        params = {node: dict(values) for node, values in setup.params.items()}
        for values in params.values():
            if "scenario_file" in values:
                values["scenario_file"] = GOLDEN_SCENARIO
        with tempfile.TemporaryDirectory(prefix="reentry-golden-") as tmp:
            params_file = write_parameters_file(params, Path(tmp) / "parameters.yaml")
            run_info = {"command": "scripts/refresh_golden_bag.py", "mode": "in-process",
                        "git_revision": git_revision, "scenario": GOLDEN_SCENARIO,
                        "parameters_file": "parameters.yaml (attachment)",
                        "golden": f"topics: {' '.join(golden_topics())}"}
            result = run_in_process(params_file, Path(tmp) / "bag", run_info=run_info,
                                    attachments={"scenario.yaml": Path(GOLDEN_SCENARIO),
                                                 "parameters.yaml": params_file})
            if result.exit_code != 0:
                raise RuntimeError(f"the golden run failed: {result.failure}")
            return filter_bag(Path(tmp) / "bag", Path(out), golden_topics())
    finally:
        os.chdir(here)


def replace_dir(new: Path, target: Path) -> None:
    """Put directory ``new`` in place of ``target`` (removing the old one)."""
    if target.exists():
        shutil.rmtree(target)
    shutil.move(str(new), str(target))
