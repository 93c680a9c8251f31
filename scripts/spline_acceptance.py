#!/usr/bin/env python3
"""Issue 12's acceptance of the spline profile (printed, direct loop, the shipped parameter set).

The IXV case (scenarios/ixv_nominal.yaml) in each of the five modes, and every shipped scenario in the
equidistant mode: each planned as ``run`` plans it (the pre-entry sweep) and flown closed loop; one line per
flight with the pre-entry bank, the terminal errors, the limits exceeded and whether it meets the spec.

Usage: .venv/bin/python scripts/spline_acceptance.py [--jobs N]
"""
from __future__ import annotations

import argparse
import math
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
MODES = ("equidistant", "far_from_ceiling", "far_from_dynamic_pressure", "far_from_load_factor",
         "far_from_heat_flux")


def fly(case: tuple[str, str]) -> tuple[str, str, dict, float]:
    from reentry_sil.planning.pre_entry import plan_pre_entry_bank
    from reentry_sil.reports.report import closed_loop_terminal
    from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop

    scenario, mode = case
    setup = FlightSetup.from_files(REPO / "scenarios" / f"{scenario}.yaml",
                                   overrides={"guidance_node": {"profile": "spline", "spline_mode": mode}})
    bank = plan_pre_entry_bank(setup).bank_rad
    return scenario, mode, closed_loop_terminal(setup, fly_closed_loop(setup, pre_entry_bank_rad=bank)), bank


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    scenarios = sorted(p.stem for p in (REPO / "scenarios").glob("*.yaml"))
    cases = [("ixv_nominal", m) for m in MODES] + [(s, "equidistant") for s in scenarios if s != "ixv_nominal"]
    failed = 0
    print(f"{'scenario':24s} {'mode':26s} {'bank':>5s} {'range km':>9s} {'miss km':>8s} {'vel %':>7s} "
          f"{'alt %':>6s}  spec")
    with ProcessPoolExecutor(args.jobs) as pool:
        for scenario, mode, t, bank in pool.map(fly, cases):
            e = t["errors"]
            failed += not t["meets_spec"]
            over = ", over " + " ".join(t["limits_exceeded"]) if t["limits_exceeded"] else ""
            print(f"{scenario:24s} {mode:26s} {math.degrees(bank):5.1f} {e['range_km']:+9.2f} "
                  f"{e['miss_distance_km']:8.2f} {e['velocity_pct']:+7.3f} {e['altitude_pct']:+6.2f}  "
                  f"{'yes' if t['meets_spec'] else 'NO'}{over}", flush=True)
    print(f"{len(cases) - failed} of {len(cases)} meet the spec")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
