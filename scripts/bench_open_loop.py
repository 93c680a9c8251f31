#!/usr/bin/env python3
"""Benchmark: open-loop IXV propagation time, and the accuracy of the default step.

Flies the IXV scenario at a constant bank with the default integration (one RK4
step per 1 s GNC step) and with a 10x finer step, reports the wall time of each
(best of N repeats, the US76 table already loaded) and the terminal differences.
Not a test: run it by hand and quote its numbers.

Usage: scripts/bench_open_loop.py [--bank-deg B] [--repeats N]
"""
import argparse
import math
import statistics
import time
from pathlib import Path

from reentry_common.atmosphere import us76
from reentry_common.earth import WGS84, ecef_from_geodetic
from reentry_common.scenario import load_scenario
from reentry_common.vehicle import load_vehicle
from reentry_sim_node.dynamics import EntryDynamics
from reentry_sim_node.entry_plant import EntryPlant, PlantSettings
from reentry_sim_node.open_loop import fly_constant_bank

REPO = Path(__file__).resolve().parents[1]


def fly(scenario, vehicle, bank_rad, substeps):
    t0 = time.perf_counter()
    plant = EntryPlant(EntryDynamics(vehicle), scenario, PlantSettings(rk4_substeps=substeps))
    points = fly_constant_bank(plant, bank_rad)
    return time.perf_counter() - t0, points


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bank-deg", type=float, default=50.0)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    scenario = load_scenario(REPO / "scenarios" / "ixv_nominal.yaml")
    vehicle = load_vehicle()
    t0 = time.perf_counter()
    us76()
    print(f"US76 table load (cache or compute): {time.perf_counter() - t0:.3f} s")
    bank = math.radians(args.bank_deg)
    results = {}
    for substeps in (1, 10):
        times = []
        for _ in range(args.repeats):
            wall, points = fly(scenario, vehicle, bank, substeps)
            times.append(wall)
        results[substeps] = points[-1]
        evals = 4 * substeps * (len(points) - 1)
        print(f"rk4_substeps={substeps:2d}: flight {points[-1].time_s:7.1f} s in {len(points) - 1} steps, "
              f"wall best {min(times) * 1e3:6.1f} ms, median {statistics.median(times) * 1e3:6.1f} ms, "
              f"~{min(times) / evals * 1e6:.1f} us per derivative evaluation")
    a, b = results[1], results[10]
    pa = ecef_from_geodetic(WGS84, a.latitude_rad, a.longitude_rad, a.altitude_m)
    pb = ecef_from_geodetic(WGS84, b.latitude_rad, b.longitude_rad, b.altitude_m)
    print("default step vs 10x finer, at the Mach trigger:")
    print(f"  position {math.dist(pa, pb):.3f} m, altitude {a.altitude_m - b.altitude_m:+.4f} m, "
          f"speed {a.speed_mps - b.speed_mps:+.5f} m/s, time {a.time_s - b.time_s:+.6f} s, "
          f"heat load {100 * (a.heat_load_jpm2 / b.heat_load_jpm2 - 1):+.5f} %")


if __name__ == "__main__":
    main()
