"""Shared by the tests that start processes: an environment tag to find them again in /proc; and the steep
high-latitude entry of the Shuttle-style steep-handover and footprint tests."""
import math
import os
import time
import uuid
from pathlib import Path

import pytest


def environ(pid: int) -> dict[str, str]:
    try:
        raw = Path(f"/proc/{pid}/environ").read_bytes()
    except OSError:
        return {}
    return dict(item.split("=", 1) for item in raw.decode(errors="replace").split("\0") if "=" in item)


def cmdline(pid: int) -> list[str]:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().decode(errors="replace").split("\0")
    except OSError:
        return []


class ProcessTag:
    """An environment variable that every process a test starts inherits (their children too), so the
    test finds them in /proc whatever their parent: to see what ran, and to check that none is left."""

    VAR = "REENTRY_SIL_TEST_TAG"
    cmdline = staticmethod(cmdline)

    def __init__(self, prefix: str = ""):
        self.value = f"{prefix}{uuid.uuid4().hex}"

    def env(self, base: dict | None = None) -> dict[str, str]:
        """``base`` (the current environment by default) with the tag."""
        env = dict(os.environ if base is None else base)
        env[self.VAR] = self.value
        return env

    def processes(self) -> dict[int, dict[str, str]]:
        """{pid: environ} of the live (non-zombie) processes but this one that carry the tag."""
        out = {}
        for entry in Path("/proc").iterdir():
            if entry.name.isdigit() and int(entry.name) != os.getpid():
                env = environ(int(entry.name))
                if env.get(self.VAR) == self.value:
                    out[int(entry.name)] = env
        return out

    def survivors(self, timeout_s: float = 5.0) -> dict[int, str]:
        """{pid: command line} of the tagged processes still alive after waiting up to ``timeout_s`` for them."""
        deadline = time.monotonic() + timeout_s
        while self.processes() and time.monotonic() < deadline:
            time.sleep(0.1)
        return {pid: " ".join(cmdline(pid)) for pid in self.processes()}


@pytest.fixture(scope="session")
def process_tag():
    """Makes a new :class:`ProcessTag`: ``process_tag()``, ``process_tag("b-")``."""
    return ProcessTag


STEEP_ENTRY_EIP = {"altitude_m": 120000.0, "latitude_deg": 78.758, "longitude_deg": -142.990, "velocity_mps": 7457.3,
                   "flight_path_angle_deg": -1.056, "heading_deg": 126.118}
_STEEP_ENTRY_TOWARD_DEG = (38.763, -96.803)  # the sweep case's target, 4898 km away


@pytest.fixture(scope="session")
def steep_entry_scenario(tmp_path_factory):
    """A scenario file: the eighteenth session's seed-131 sweep case 150, a southward entry from 78.8 deg N that
    steepens to -2 deg of flight-path angle in pre-entry whatever its bank, aimed 4300 km along its great circle
    (near its band's near edge)."""
    import yaml

    from reentry_common.earth import destination_point, initial_bearing_rad

    lat0, lon0 = math.radians(STEEP_ENTRY_EIP["latitude_deg"]), math.radians(STEEP_ENTRY_EIP["longitude_deg"])
    bearing = initial_bearing_rad(lat0, lon0, *map(math.radians, _STEEP_ENTRY_TOWARD_DEG))
    lat, lon = destination_point(lat0, lon0, bearing, 4_300_000.0)
    path = tmp_path_factory.mktemp("steep") / "steep_entry.yaml"
    path.write_text(yaml.safe_dump({"name": "steep_entry", "eip": STEEP_ENTRY_EIP, "target": {
        "latitude_deg": math.degrees(lat), "longitude_deg": math.degrees(lon), "altitude_m": 26000.0, "mach": 1.5}}))
    return path
