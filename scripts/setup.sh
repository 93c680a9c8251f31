#!/usr/bin/env bash
# Set up the development environment: .venv/ with every dependency and the
# workspace's packages installed in editable mode; .venv/bin/reentry-sil works.
# On a machine with ROS 2 Jazzy sourced, the venv sees the system rclpy.
#
# Usage: scripts/setup.sh [--help]
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
cd "$(dirname "$0")/.."
PYTHON="${PYTHON:-python3}"

if ! "$PYTHON" -c 'import sys; sys.exit(sys.version_info < (3, 10))' 2>/dev/null; then
  echo "setup: error: Python 3.10 or newer is needed ('$PYTHON' is $("$PYTHON" --version 2>&1 || echo missing)); set PYTHON=..." >&2
  exit 2
fi

venv_args=()
if "$PYTHON" -c 'import rclpy' 2>/dev/null; then
  echo "setup: rclpy found: the venv will see the system's ROS 2 Python packages"
  venv_args+=(--system-site-packages)
fi
if [[ ! -x .venv/bin/python ]]; then
  "$PYTHON" -m venv "${venv_args[@]}" .venv
fi
touch .venv/COLCON_IGNORE  # keep colcon's crawl of the repository out of the venv

pip=(.venv/bin/python -m pip --disable-pip-version-check -q)
"${pip[@]}" install -r requirements.txt
"${pip[@]}" install --no-deps \
  -e ./rclpy_compat -e ./reentry_common -e ./reentry_sim_node -e ./navigation_node \
  -e ./guidance_node -e ./control_node -e ./reentry_sil
# Editable installs leave the sources uncompiled, and with PYTHONDONTWRITEBYTECODE set (as on
# this project's machines) every node process would compile them again at start-up (~0.05 s of
# CPU each; five start at once in a separate-process run). A stale .pyc is ignored by Python.
.venv/bin/python -m compileall -q -x '/(tests|\.venv)/' \
  rclpy_compat reentry_common reentry_sim_node navigation_node guidance_node control_node reentry_sil
.venv/bin/reentry-sil --help >/dev/null
echo "setup: done. Try: .venv/bin/reentry-sil --help"
