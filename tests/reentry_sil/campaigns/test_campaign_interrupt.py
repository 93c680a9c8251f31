"""Ctrl-C on `reentry-sil montecarlo` with two workers: exit 130 with one line, no worker left, a readable table of
the finished cases; `--resume` then completes the campaign without flying a case twice. SIGTERM (a CI time limit,
`timeout`, `kill`) to the whole process group stops it the same way with exit 143 (before: killed at once, no table,
a BrokenPipeError traceback from each worker)."""
import os
import signal
import subprocess
import time

import pyarrow.parquet as pq

DISPERSIONS = ("dispersions:\n  position_noise_m: {parameter: navigation_node.position_noise_m, "
               "distribution: uniform, low: 0.0, high: 50.0}\n")


def _start_and_stop_after_three_rows(repo, reentry_sil_exe, tmp_path, process_tag, stop):
    d = tmp_path / "d.yaml"
    d.write_text(DISPERSIONS)
    out = tmp_path / "mc"
    cmd = [str(reentry_sil_exe), "montecarlo", "--scenario", str(repo / "scenarios" / "ixv_nominal.yaml"),
           "--runs", "40", "--seed", "5", "--dispersions", str(d), "--jobs", "2", "--out", str(out)]
    tag = process_tag("mc-")
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=tag.env(),
                            start_new_session=True)
    rows = out / "rows.jsonl"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not rows.is_file() or len(rows.read_text().splitlines()) < 3):
        time.sleep(0.1)
    stop(proc)
    _, err = proc.communicate(timeout=60)
    return cmd, out, rows, proc, err, tag


def test_sigterm_to_the_process_group_stops_like_ctrl_c(repo, reentry_sil_exe, tmp_path, process_tag):
    cmd, out, rows, proc, err, tag = _start_and_stop_after_three_rows(
        repo, reentry_sil_exe, tmp_path, process_tag, lambda p: os.killpg(p.pid, signal.SIGTERM))
    assert proc.returncode == 143, err
    assert "Traceback" not in err and "Error" not in err, err
    last = err.strip().splitlines()[-1]
    assert last.startswith("reentry-sil: interrupted:") and "--resume" in last, err
    assert tag.survivors() == {}
    assert 3 <= pq.read_table(out / "runs.parquet").num_rows < 40


def test_ctrl_c_leaves_a_readable_table_and_resume_completes_it(repo, reentry_sil_exe, tmp_path, process_tag):
    cmd, out, rows, proc, err, tag = _start_and_stop_after_three_rows(
        repo, reentry_sil_exe, tmp_path, process_tag, lambda p: p.send_signal(signal.SIGINT))
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    last = err.strip().splitlines()[-1]
    assert last.startswith("reentry-sil: interrupted:") and "--resume" in last, err
    assert tag.survivors() == {}
    done = pq.read_table(out / "runs.parquet").num_rows
    assert 3 <= done < 40
    res = subprocess.run(cmd + ["--resume"], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    ids = [int(line.split(",")[0]) for line in rows.read_text().splitlines() if line.startswith('{"case_id": ')
           for line in [line.removeprefix('{"case_id": ')]]
    assert sorted(ids) == list(range(40))  # every case once
    assert pq.read_table(out / "runs.parquet").num_rows == 40
