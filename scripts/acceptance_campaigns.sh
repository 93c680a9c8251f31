#!/usr/bin/env bash
# Issue 13's acceptance campaigns, as measured in docs/guidance_control.md ("Robustness"): anyone can run them again.
#
#   scripts/acceptance_campaigns.sh OUT [JOBS] [SPLINE_SWEEP_RUNS] [SPLINE_SWEEP_SEED]
#
# Into OUT/: the 1000-run default-dispersion IXV Monte Carlo (seed 2026) and a held-out one (400 runs, seed 7) with
# the Shuttle-style profile; the 300-entry envelope sweep (seed 31, targets across each entry's band) with it; per
# spline mode the 1000-run Monte Carlo (seed 2026) and an envelope sweep (SPLINE_SWEEP_SEED, default 91, the
# fourteenth session's equidistant one; the seventh session's were seed 61; SPLINE_SWEEP_RUNS entries, default
# 300). far_from_load_factor is not flown: it is the far_from_dynamic_pressure profile bit for bit (thesis L2108;
# tests/guidance_node/test_spline_profile.py checks it). Each campaign folder has its table, summary and plots; each
# sweep's numbers by geometry go to OUT/<name>.report (scripts/envelope_report.py). On 2 cores: about 15 min for the
# Shuttle-style campaigns, 4 min per spline Monte Carlo, 50-100 min per 300-entry spline sweep (the eighth session's
# machine, about 2.5 times slower: 11-14 min per spline Monte Carlo).
set -euo pipefail
out=${1:?usage: scripts/acceptance_campaigns.sh OUT [JOBS] [SPLINE_SWEEP_RUNS] [SPLINE_SWEEP_SEED]}
jobs=${2:-0}
spline_runs=${3:-300}
spline_seed=${4:-91}
here=$(cd "$(dirname "$0")/.." && pwd)
sil="$here/.venv/bin/reentry-sil"
py="$here/.venv/bin/python"
scenario="$here/scenarios/ixv_nominal.yaml"
bounds="$here/scenarios/sweeps/envelope_band.yaml"
mkdir -p "$out"
job_opt=()
if [ "$jobs" != 0 ]; then job_opt=(--jobs "$jobs"); fi

"$sil" montecarlo --scenario "$scenario" --runs 1000 --seed 2026 --out "$out/mc_shuttle" "${job_opt[@]}"
"$sil" montecarlo --scenario "$scenario" --runs 400 --seed 7 --out "$out/mc_shuttle_seed7" "${job_opt[@]}"
"$sil" sweep --scenario "$scenario" --random 300 --seed 31 --bounds "$bounds" --out "$out/sweep_shuttle" "${job_opt[@]}"
"$py" "$here/scripts/envelope_report.py" "$out/sweep_shuttle" | tee "$out/sweep_shuttle.report"
for mode in equidistant far_from_ceiling far_from_dynamic_pressure far_from_heat_flux; do
    "$sil" montecarlo --scenario "$scenario" --runs 1000 --seed 2026 --out "$out/mc_spline_$mode" \
        --set guidance_node.profile=spline --set "guidance_node.spline_mode=$mode" "${job_opt[@]}"
done
for mode in equidistant far_from_ceiling far_from_dynamic_pressure far_from_heat_flux; do
    "$sil" sweep --scenario "$scenario" --random "$spline_runs" --seed "$spline_seed" --bounds "$bounds" \
        --out "$out/sweep_spline_$mode" --set guidance_node.profile=spline \
        --set "guidance_node.spline_mode=$mode" "${job_opt[@]}"
    "$py" "$here/scripts/envelope_report.py" "$out/sweep_spline_$mode" | tee "$out/sweep_spline_$mode.report"
done
