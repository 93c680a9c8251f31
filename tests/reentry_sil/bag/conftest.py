"""Fixtures of the bag-layer tests: the realistic message mix and a bag written from it."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pytest

from reentry_sil.bag import BEST_EFFORT_QOS, BagWriter, flatten
from reentry_sil.bag.samples import MIX_TOPICS, realistic_mix

STEPS = 60  # sim seconds: 900 messages, several chunks with the default 10 s chunk span
RUN_INFO = {"command": "reentry-sil run scenarios/ixv_nominal.yaml", "scenario": "ixv_nominal",
            "git_revision": "0123abc", "seed": 7,
            "parameters": {"control_node": {"bank_rate_limit_deg_s": 15.0}}}
SCENARIO_YAML = "name: ixv_nominal\nentry_interface:\n  altitude_m: 120000.0\n"
PARAMS_YAML = "control_node:\n  ros__parameters:\n    bank_rate_limit_deg_s: 15.0\n"


@dataclass
class WrittenBag:
    path: Path  # the bag directory
    mcap: Path
    messages: list  # (topic, msgtype, log_time_ns, cdr, msg) in write order
    run_info: dict
    attachments: dict


def write_bag(out: Path, messages, *, compression: str = "zstd", **kw) -> Path:
    """Write ``messages`` (from ``realistic_mix``) into a bag directory ``out``."""
    with BagWriter(out, run_info=RUN_INFO, compression=compression,
                   attachments={"scenario.yaml": SCENARIO_YAML, "params.yaml": PARAMS_YAML},
                   **kw) as w:
        for topic, msgtype in MIX_TOPICS.items():
            w.add_topic(topic, msgtype, BEST_EFFORT_QOS if topic == "/clock" else None)
        for topic, _, lt, data, _ in messages:
            w.write(topic, lt, data)
    return out


@pytest.fixture(scope="session")
def mix() -> list:
    """The realistic mix: 15 contract topics x STEPS one-second steps."""
    return list(realistic_mix(STEPS))


@pytest.fixture
def bag(tmp_path: Path, mix: list) -> WrittenBag:
    """A closed bag of the mix in a temporary folder."""
    out = write_bag(tmp_path / "bag", mix)
    return WrittenBag(out, out / "bag_0.mcap", mix, RUN_INFO,
                      {"scenario.yaml": SCENARIO_YAML, "params.yaml": PARAMS_YAML})


def leaves(msg) -> list:
    """A message as its flattened ``(path, value)`` list (exact values; arrays included)."""
    return list(flatten(msg))


@pytest.fixture(scope="session")
def tools():
    """Helpers and constants for the tests (conftest modules are not importable by name)."""
    from types import SimpleNamespace

    return SimpleNamespace(write_bag=write_bag, leaves=leaves, RUN_INFO=RUN_INFO, STEPS=STEPS,
                           SCENARIO_YAML=SCENARIO_YAML, PARAMS_YAML=PARAMS_YAML)
