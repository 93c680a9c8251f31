#!/usr/bin/env python3
"""Write the shipped US76 table ``reentry_common/reentry_common/data/us76_dz100m.npz`` from ``ussa1976``.

The nodes read that file (``reentry_common.atmosphere.us76``) and need no ``ussa1976`` at run time.
Before writing, the table is checked: a uniform 100 m grid from 0 to 1000 km, every value finite and
positive, density and pressure decreasing with altitude, and the US76 sea-level and 86 km values
(NOAA-S/T 76-1562) to 0.1 %, as tests/reentry_common checks them. The file also records the ``ussa1976``
version it came from.

Usage: ``.venv/bin/python scripts/gen_us76_table.py [--check]``
(``--check``: write nothing; exit 1 if the shipped file differs from a fresh evaluation).
"""

from __future__ import annotations

import argparse
import io
import sys
from importlib import metadata
from pathlib import Path

import numpy as np

from reentry_common.atmosphere import GRID_STEP_M, TABLE_FIELDS, TABLE_FILE, TOP_ALTITUDE_M, compute_us76_table

OUT = Path(__file__).resolve().parents[1] / "reentry_common" / "reentry_common" / "data" / TABLE_FILE
# z [m], T [K], p [Pa], rho [kg/m^3] (US76 Tables I and VI)
REFERENCE = ((0.0, 288.150, 101325.0, 1.22500), (86000.0, 186.867, 0.373380, 6.95782e-6))


def check(table: dict[str, np.ndarray]) -> list[str]:
    """What is wrong with a table (empty: nothing)."""
    z = table["altitude_m"]
    problems = []
    if len(z) != int(TOP_ALTITUDE_M / GRID_STEP_M) + 1 or z[0] != 0.0 or not np.allclose(np.diff(z), GRID_STEP_M):
        problems.append("grid is not 0..1000 km every 100 m")
    for name in TABLE_FIELDS[1:]:
        if not (np.all(np.isfinite(table[name])) and np.all(table[name] > 0.0)):
            problems.append(f"{name}: not finite and positive everywhere")
    for name in ("pressure_pa", "density_kgpm3"):
        if not np.all(np.diff(table[name]) < 0.0):
            problems.append(f"{name}: does not decrease with altitude")
    for zr, t, p, rho in REFERENCE:
        i = int(round(zr / GRID_STEP_M))
        for name, ref in (("temperature_k", t), ("pressure_pa", p), ("density_kgpm3", rho)):
            if abs(table[name][i] / ref - 1.0) > 1e-3:
                problems.append(f"{name} at {zr / 1e3:g} km: {table[name][i]:.6g}, US76 {ref:.6g}")
    return problems


def encode(table: dict[str, np.ndarray]) -> bytes:
    """The .npz bytes: the fields plus the ussa1976 version (deterministic: no timestamps in the arrays)."""
    buf = io.BytesIO()
    np.savez_compressed(
        buf,
        **{k: np.asarray(table[k], dtype=np.float64) for k in TABLE_FIELDS},
        ussa1976_version=np.array(metadata.version("ussa1976")),
    )
    return buf.getvalue()


def same_table(path: Path, table: dict[str, np.ndarray]) -> bool:
    """True when the file holds these arrays: exactly, or within 1e-12 relative (ussa1976 evaluates with numpy,
    whose SIMD paths differ in the last bits between CPUs; tests/reentry_common/test_atmosphere.py)."""
    with np.load(path) as data:
        return all(np.allclose(data[k], table[k], rtol=1e-12, atol=0.0) for k in TABLE_FIELDS)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="compare with the shipped file, write nothing")
    args = ap.parse_args(argv)
    table = compute_us76_table()
    problems = check(table)
    if problems:
        print("gen_us76_table: the evaluated table fails its checks: " + "; ".join(problems), file=sys.stderr)
        return 1
    if args.check:
        ok = OUT.is_file() and same_table(OUT, table)
        print(f"{OUT.name}: {'up to date' if ok else 'differs from ussa1976 ' + metadata.version('ussa1976')}")
        return 0 if ok else 1
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_bytes(encode(table))
    print(f"wrote {OUT} ({OUT.stat().st_size} bytes, ussa1976 {metadata.version('ussa1976')})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
