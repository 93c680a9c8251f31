"""``cd ros2_ws && colcon build`` builds every package of the repository, as on a ROS 2 machine."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGES = ["rclpy_compat", "reentry_common", "reentry_sim_node", "navigation_node", "guidance_node", "control_node", "reentry_sil"]


@pytest.fixture(scope="module")
def colcon_install(tmp_path_factory, repo):
    colcon = Path(sys.executable).parent / "colcon"
    if not colcon.exists():
        colcon = shutil.which("colcon")
        if colcon is None:
            pytest.fail("colcon is not installed: run scripts/setup.sh")
    base = tmp_path_factory.mktemp("colcon")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    res = subprocess.run(
        [str(colcon), "--log-base", str(base / "log"), "build", "--build-base", str(base / "build"),
         "--install-base", str(base / "install"), "--event-handlers", "console_cohesion-"],
        cwd=repo / "ros2_ws", capture_output=True, text=True, timeout=600, env=env,
    )
    assert res.returncode == 0, res.stdout + res.stderr
    assert f"Summary: {len(PACKAGES)} packages finished" in res.stdout, res.stdout
    return base / "install"


@pytest.mark.parametrize("package", PACKAGES)
def test_every_package_is_installed_with_its_ament_index_entry(colcon_install, package):
    assert (colcon_install / package / "share" / package / "package.xml").is_file()
    assert (colcon_install / package / "share" / "ament_index" / "resource_index" / "packages" / package).is_file()


def test_ros2_run_finds_the_command_line(colcon_install):
    """`ros2 run reentry_sil reentry-sil` looks in lib/<package>/; the installed copy runs from the install tree."""
    exe = colcon_install / "reentry_sil" / "lib" / "reentry_sil" / "reentry-sil"
    assert exe.is_file() and os.access(exe, os.X_OK)
    site = sorted(str(p) for p in colcon_install.glob("*/lib/python3*/site-packages"))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(site))
    res = subprocess.run(
        [str(exe), "--help"], capture_output=True, text=True, timeout=60, env=env
    )
    assert res.returncode == 0, res.stderr
    assert "run" in res.stdout
    where = subprocess.run(
        [sys.executable, "-c", "import reentry_common.vehicle as v; print(v.__file__)"],
        capture_output=True, text=True, env=env, timeout=60,
    )
    assert str(colcon_install) in where.stdout


def test_vehicle_data_is_installed(colcon_install):
    found = list(colcon_install.glob("reentry_common/lib/python3*/site-packages/reentry_common/data/vehicles/ixv*"))
    assert {p.name for p in found} == {"ixv.yaml", "ixv_aero.csv"}
