"""Ctrl-C on a separate-process run: every child ends, the user reads one line, the bag stays readable."""
import os
import select
import signal
import subprocess
import time
import uuid
from pathlib import Path

import pytest

TAG = "REENTRY_SIL_TEST_TAG"


def _tagged(tag):
    """Processes (other than this one) whose environment carries the tag: the launcher and its children."""
    pids = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit() and int(entry.name) != os.getpid():
            try:
                if f"{TAG}={tag}".encode() in Path(f"/proc/{entry.name}/environ").read_bytes().split(b"\0"):
                    pids.append(int(entry.name))
            except OSError:
                pass
    return pids


@pytest.mark.slow
def test_ctrl_c_on_the_launcher_ends_every_child(reentry_sil_exe, repo, tmp_path):
    """SIGINT (Ctrl-C) to ``reentry-sil run --mode processes`` while it flies: it exits 130 with
    'interrupted', no process of the run (router, recorder, four nodes) is left, and the bag
    written so far opens with ``reentry-sil info``."""
    tag = uuid.uuid4().hex
    out = tmp_path / "run"
    proc = subprocess.Popen([reentry_sil_exe, "run", "--scenario", str(repo / "scenarios/ixv_nominal.yaml"),
                             "--out", str(out), "--mode", "processes"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, env=dict(os.environ, **{TAG: tag}))
    seen, deadline = b"", time.monotonic() + 60.0
    try:
        while b"the flight software is up" not in seen:
            assert time.monotonic() < deadline and proc.poll() is None, seen.decode(errors="replace")[-500:]
            if select.select([proc.stderr], [], [], 0.5)[0]:
                seen += os.read(proc.stderr.fileno(), 65536)
        assert len(_tagged(tag)) >= 6  # launcher, router, recorder, four nodes (minus nothing yet)
        proc.send_signal(signal.SIGINT)
        rest = proc.communicate(timeout=30)[1]
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 130
    assert b"reentry-sil: interrupted" in rest and b"Traceback" not in seen + rest
    for _ in range(50):
        if not _tagged(tag):
            break
        time.sleep(0.1)
    assert _tagged(tag) == []
    info = subprocess.run([reentry_sil_exe, "info", str(out / "bag")], capture_output=True, text=True, timeout=60)
    assert info.returncode == 0, info.stderr
    assert "/clock" in info.stdout
