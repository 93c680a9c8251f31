#!/usr/bin/env python3
"""Benchmark of the guidance profiles (printed numbers, not a timed test): step and flight times.

For each profile (shuttle, spline in the given modes) on a scenario: the whole direct-mode flight
(``fly_closed_loop``, plant + navigation + guidance + control, after the pre-flight plan: best of
``--repeat``), and the guidance step alone (``EntryGuidance.update`` timed inside ``--repeat`` more
flights, each step's least time over them: median, 99th percentile and largest over the closed-loop
steps, and every step, pre-entry too, over issue 12's 0.5 ms, by name; the handover step, the first
closed-loop one, which holds the spline's node-14 move (its translation follows, a search per step); the
largest closed-loop step of a single flight, noise included; the first step, which builds the profile during
pre-entry).

``--warm N`` adds the same steps warm: each repeated on N copies of its guidance state (``copy.deepcopy`` before
the step), the least and the median over the copies; the difference to the flight's number is what running once,
with cold caches, costs a step. It also runs the handover in the flight on two copies in a row: the first pays
for the caches, the second does not.

Usage: .venv/bin/python scripts/bench_guidance_profiles.py [--scenario S] [--repeat N] [--modes m1,m2] [--warm N]
Issue 12's targets: a spline guidance step <= 0.5 ms, a whole direct-mode flight <= 0.5 s.
"""
from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
TARGET_STEP_S = 0.5e-3  # issue 12: a spline guidance step at most 0.5 ms


def measure(scenario: Path, overrides: dict, repeat: int) -> dict:
    from guidance_node.entry_guidance import EntryGuidance
    from reentry_sil.planning.pre_entry import plan_pre_entry_bank
    from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop

    setup = FlightSetup.from_files(scenario, overrides=overrides)
    bank = plan_pre_entry_bank(setup).bank_rad
    flights, runs = [], []
    original = EntryGuidance.update
    for _ in range(repeat):
        r = fly_closed_loop(setup, pre_entry_bank_rad=bank)
        flights.append(r.wall_time_s)
        steps: list[float] = []

        def timed(self, nav, steps=steps):
            t0 = time.perf_counter()
            out = original(self, nav)
            steps.append(time.perf_counter() - t0)
            return out

        EntryGuidance.update = timed
        try:
            r = fly_closed_loop(setup, pre_entry_bank_rad=bank)
        finally:
            EntryGuidance.update = original
        runs.append(steps)
    # The flights are identical: per step, the least time over the flights (another job's time slice or a
    # garbage collection in one flight is not the step's cost); the single flights' largest step besides.
    best = [min(s) for s in zip(*runs)]
    phases = [o.phase.value for o in r.guidance]
    handover = next(i for i, p in enumerate(phases) if p != "pre_entry")
    closed = sorted(s for s, p in zip(best, phases) if p != "pre_entry")
    return {"flight_s": min(flights), "steps": len(best), "median_ms": 1e3 * statistics.median(closed),
            "p99_ms": 1e3 * closed[int(0.99 * (len(closed) - 1))], "max_ms": 1e3 * closed[-1],
            "handover_ms": 1e3 * best[handover], "first_ms": 1e3 * best[0],
            "max_single_ms": 1e3 * min(max(s for s, p in zip(run, phases) if p != "pre_entry") for run in runs),
            "over_target": [(_step_name(i, handover), 1e3 * t) for i, t in enumerate(best) if t > TARGET_STEP_S],
            "bank_deg": math.degrees(bank)}


def _step_name(i: int, handover: int) -> str:
    """A step's name by its place: the build (first step), pre-entry k, the handover, or handover+k."""
    if i == 0:
        return "build"
    if i < handover:
        return f"pre-entry {i}"
    return "handover" if i == handover else f"handover+{i - handover}"


def measure_warm(scenario: Path, overrides: dict, copies: int) -> dict:
    """The build, the handover and the step 50 steps after it (spline: a heat-flux-peak one), each timed on ``copies``
    copies of the guidance state it starts from: (least, median) over the copies [ms]."""
    import copy

    from guidance_node.entry_guidance import EntryGuidance
    from reentry_sil.planning.pre_entry import plan_pre_entry_bank
    from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop

    setup = FlightSetup.from_files(scenario, overrides=overrides)
    bank = plan_pre_entry_bank(setup).bank_rad
    phases = [o.phase.value for o in fly_closed_loop(setup, pre_entry_bank_rad=bank).guidance]
    handover = next(i for i, p in enumerate(phases) if p != "pre_entry")
    wanted = {0: "build", handover: "handover", handover + 50: "step"}
    states: dict[str, tuple] = {}
    original = EntryGuidance.update
    count = iter(range(len(phases)))

    in_flight: list[float] = []

    def grab(self, nav):
        i = next(count)
        if i in wanted:
            states[wanted[i]] = (copy.deepcopy(self), nav)
        if i == handover:  # twice in a row on copies, in the flight: the first pays for cold caches
            first, second = copy.deepcopy(self), copy.deepcopy(self)
            for g in (first, second):
                t0 = time.perf_counter()
                original(g, nav)
                in_flight.append(time.perf_counter() - t0)
        return original(self, nav)

    EntryGuidance.update = grab
    try:
        fly_closed_loop(setup, pre_entry_bank_rad=bank)
    finally:
        EntryGuidance.update = original
    out = {}
    for name, (state, nav) in states.items():
        guidance = [copy.deepcopy(state) for _ in range(copies)]
        times = []
        for g in guidance:
            t0 = time.perf_counter()
            g.update(nav)
            times.append(time.perf_counter() - t0)
        out[name] = (1e3 * min(times), 1e3 * statistics.median(times))
    out["handover_in_flight"] = (1e3 * in_flight[0], 1e3 * in_flight[1])
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", type=Path, default=REPO / "scenarios" / "ixv_nominal.yaml")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--modes", default="equidistant")
    ap.add_argument("--warm", type=int, default=0, metavar="N", help="also time the steps warm, on N state copies")
    args = ap.parse_args(argv)
    runs = [("shuttle", {})] + [(f"spline {m}", {"guidance_node": {"profile": "spline", "spline_mode": m}})
                                for m in args.modes.split(",")]
    for name, ov in runs:
        m = measure(args.scenario, ov, args.repeat)
        print(f"{name:28s} flight {m['flight_s']:.3f} s ({m['steps']} steps); closed-loop guidance step median "
              f"{m['median_ms']:.3f} ms, p99 {m['p99_ms']:.3f} ms, max {m['max_ms']:.3f} ms, handover "
              f"{m['handover_ms']:.3f} ms (largest in one flight {m['max_single_ms']:.3f} ms); first step (the "
              f"build, pre-entry) {m['first_ms']:.3f} ms")
        print(f"{'':28s} steps over {1e3 * TARGET_STEP_S:.1f} ms: " + (", ".join(
            f"{name} {ms:.3f}" for name, ms in m["over_target"]) or "none"))
        if args.warm > 0:
            w = measure_warm(args.scenario, ov, args.warm)
            print(f"{'':28s} warm ({args.warm} copies, least/median): " + ", ".join(
                f"{k} {lo:.3f}/{med:.3f} ms" for k, (lo, med) in (("build", w["build"]), ("handover", w["handover"]),
                                                                  ("the step 50 after it", w["step"]))))
            print(f"{'':28s} handover in the flight on two copies in a row: first {w['handover_in_flight'][0]:.3f} ms, "
                  f"second {w['handover_in_flight'][1]:.3f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
