"""US76 atmosphere: the cached, interpolated table against the standard's own numbers."""
import math
import subprocess
import sys

import numpy as np
import pytest

from reentry_common.atmosphere import compute_us76_table, us76

# U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), geometric altitude; the values
# of ../shared/notes/entry-guidance-references.md.
US76_TABLE = [
    # z [km], T [K], p [Pa], rho [kg/m^3], a [m/s]
    (0, 288.150, 101325, 1.22500, 340.294),
    (11, 216.774, 22700.0, 0.364802, 295.154),
    (20, 216.650, 5529.31, 0.0889099, 295.070),
    (26, 222.544, 2188.38, 0.0342566, 299.056),
    (32, 228.490, 889.064, 0.0135552, 303.025),
    (47, 269.684, 115.851, 1.49652e-3, 329.210),
    (51, 270.650, 70.4580, 9.06902e-4, 329.799),
    (71, 216.846, 4.47956, 7.19652e-5, 295.203),
    (86, 186.867, 0.373380, 6.95782e-6, 274.096),
    (100, 195.08, 3.2011e-2, 5.604e-7, None),
    (120, 360.00, 2.5382e-3, 2.222e-8, None),
]


@pytest.mark.parametrize("z_km,t,p,rho,a", US76_TABLE)
def test_us76_standard_values(z_km, t, p, rho, a):
    """Table lookups match the published US76 values: 0.1 % up to 86 km, 1 % above.

    Pressure at 120 km is the one exception, checked separately below.
    """
    tol = 1e-3 if z_km <= 86 else 1e-2
    s = us76()(z_km * 1000.0)
    assert s.temperature_k == pytest.approx(t, rel=tol)
    if z_km != 120:
        assert s.pressure_pa == pytest.approx(p, rel=tol)
    assert s.density_kgpm3 == pytest.approx(rho, rel=tol)
    if a is not None:
        assert s.speed_of_sound_mps == pytest.approx(a, rel=tol)


@pytest.mark.xfail(
    strict=True,
    reason="ussa1976 0.3.4 puts atomic oxygen ~7 % above US76 Table VIII between 86 and 150 km "
    "(n_O(100 km) 4.61e17 vs 4.298e17 m^-3), so total number density and pressure at 120 km are "
    "1.3 % high; density, which the dynamics use, stays within 0.8 %. See docs/models.md.",
)
def test_us76_pressure_at_120_km_within_1_percent():
    """Upstream deviation, kept visible: this starts passing (and so fails as XPASS) once ussa1976 is fixed."""
    assert us76()(120e3).pressure_pa == pytest.approx(2.5382e-3, rel=1e-2)


def test_us76_pressure_at_120_km_within_known_deviation():
    """Pressure at 120 km stays within the 1.5 % the upstream deviation explains."""
    assert us76()(120e3).pressure_pa == pytest.approx(2.5382e-3, rel=1.5e-2)


def test_interpolation_between_grid_points_matches_the_full_model():
    """Off-grid lookups agree with ussa1976 evaluated exactly there (log-linear density, 1e-4)."""
    import ussa1976

    z = np.array([130.0, 10_950.0, 25_950.0, 47_050.0, 71_020.0, 85_990.0, 99_950.0, 150_050.0, 499_990.0])
    exact = ussa1976.compute(z=z)
    atm = us76()
    for i, zi in enumerate(z):
        s = atm(float(zi))
        assert s.density_kgpm3 == pytest.approx(float(exact["rho"][i]), rel=1e-4), zi
        assert s.pressure_pa == pytest.approx(float(exact["p"][i]), rel=1e-4), zi
        assert s.temperature_k == pytest.approx(float(exact["t"][i]), rel=1e-4), zi


def test_speed_of_sound_is_continuous_across_86_km():
    """Above 86 km a = sqrt(1.4 R* T / M) joins US76's own value at 86 km within 0.2 %."""
    atm = us76()
    below, above = atm(85_900.0).speed_of_sound_mps, atm(86_100.0).speed_of_sound_mps
    assert above == pytest.approx(below, rel=2e-3)
    assert all(math.isfinite(atm(z).speed_of_sound_mps) for z in (90e3, 200e3, 999e3))


def test_density_inverse_lookup():
    """altitude_of_density inverts the table: the 26 km density gives back 26 km."""
    assert float(us76().altitude_of_density(0.0342566)) == pytest.approx(26_000.0, abs=2.0)


def test_shipped_table_is_the_ussa1976_evaluation():
    """data/us76_dz100m.npz is what compute_us76_table() gives (scripts/gen_us76_table.py --check): bit for bit on
    the machine that made it, within 1e-12 relative on another (ussa1976 evaluates with numpy, whose SIMD paths
    differ in the last bits between CPUs: 2e-14 measured). The flight code reads the shipped table, the same
    numbers on every machine."""
    from pathlib import Path

    from reentry_common import atmosphere

    fresh = compute_us76_table()
    with np.load(Path(atmosphere.__file__).with_name("data") / atmosphere.TABLE_FILE) as data:
        for name in atmosphere.TABLE_FIELDS:
            assert np.allclose(data[name], fresh[name], rtol=1e-12, atol=0.0), name
    assert atmosphere.TABLE_FIELDS == tuple(fresh)


def test_table_loads_without_ussa1976_installed():
    """A stock Jazzy machine has no ussa1976 (no rosdep key): the nodes' us76() must not need it."""
    code = (
        "import sys, importlib.metadata as m\n"
        "sys.modules['ussa1976'] = None\n"
        "real = m.version\n"
        "def version(name):\n"
        "    if name == 'ussa1976':\n"
        "        raise m.PackageNotFoundError(name)\n"
        "    return real(name)\n"
        "m.version = version\n"
        "from reentry_common.atmosphere import us76\n"
        "print(f'{us76()(26000.0).density_kgpm3:.5e}')\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert float(out.stdout) == pytest.approx(0.0342566, rel=1e-4)  # US76 at 26 km
