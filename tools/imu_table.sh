#!/usr/bin/env bash
# The IMU figures of docs/simulator.md and docs/tinyslam.md: the worlds with an IMU (room_imu, block_imu,
# slip) through `ddslam run`, each with seeds 1, 2, 3 (a world built on the named one, `extends`), in
# four ways: the wheels alone (--no-imu), wheels + gyro (the odometry process's imu.use rate), the
# gyro and no wheels (--no-odometry: tinyslam.motion.source imu), and scans alone (--no-odometry
# --no-imu). Printed: tinyslam's ATE rmse against the simulator's truth, and the heading rms of the
# odometry process's /odom (metrics.json "odometry") for the two runs with wheels; mean over the seeds.
#   tools/imu_table.sh [OUT_DIR]     (default: a temporary directory, removed)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=tools/lib/run_table.sh
source "$repo_root/tools/lib/run_table.sh"
# One number of a run's metrics.json: `entry.key`, or "nan" when the run has none.
metric() {
  /usr/bin/python3 -c 'import json, sys
m = json.load(open(sys.argv[1])); entry, key = sys.argv[2].split(".")
print(m.get(entry, {}).get(key, float("nan")))' "$1" "$2"
}
mean() { awk '{ s += $1; n += 1 } END { if (n) printf "%.3f", s / n; else printf "-" }'; }
echo "| world | wheels: ATE | wheels + gyro: ATE | gyro, no wheels: ATE | scans alone: ATE | /odom heading rms, wheels | ... wheels + gyro |"
echo "|---|---|---|---|---|---|---|"
for world in room_imu block_imu slip; do
  declare -A values=()
  for seed in 1 2 3; do
    file="$out/$world-seed$seed.yaml"
    printf 'extends: %s\nsimulation:\n  seed: %d\n' "$repo_root/config/sim/$world.yaml" "$seed" > "$file"
    for mode in wheels fused gyro alone; do
      case "$mode" in
        wheels) flags=(--no-imu) ;;
        fused) flags=() ;;
        gyro) flags=(--no-odometry) ;;
        alone) flags=(--no-odometry --no-imu) ;;
      esac
      dir="$out/$world-$seed-$mode"
      if ! "$ddslam" run "$file" --out "$dir" "${flags[@]}" > "$dir.log" 2>&1; then
        echo "imu_table: $world seed $seed ($mode) failed: see $dir.log" >&2
        exit 1
      fi
      values[$mode]+="$(metric "$dir/metrics.json" ate.rmse_m) "
      [ "$mode" = wheels ] || [ "$mode" = fused ] && values[h$mode]+="$(metric "$dir/metrics.json" odometry.heading_rms_deg) "
    done
  done
  row="| $world"
  for key in wheels fused gyro alone; do row+=" | $(echo "${values[$key]}" | tr ' ' '\n' | grep . | mean) m"; done
  for key in hwheels hfused; do row+=" | $(echo "${values[$key]}" | tr ' ' '\n' | grep . | mean) deg"; done
  echo "$row |"
  unset values
done
