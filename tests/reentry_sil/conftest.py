"""Shared by the tests that start processes: an environment tag to find them again in /proc."""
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
