#!/usr/bin/env bash
# FastSLAM accuracy table on MRCLAM Dataset 6: ATE after alignment and landmark RMSE after Kabsch
# alignment, mean and std over seeds, for robots 1-5 and 10 / 30 / 100 / 1000 particles, with the
# rest of config/fastslam.yaml. Runs the core directly (fastslam_offline), two runs at a time;
# `ddslam run` measures the default through the real processes. Robots 2-5 are not bundled: give
# the shared data folder (default: ../shared/data/mrclam/Dataset6 next to the repository).
#   tools/fastslam_accuracy.sh [DATASET_DIR] [SEEDS]     (default 10 seeds)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$repo_root/tools/setup.sh"
bin="${DDSLAM_BUILD_DIR:-$repo_root/build}/bin"
dataset="${1:-$repo_root/../shared/data/mrclam/Dataset6}"
seeds="${2:-10}"
if [[ ! -e "$dataset/Robot5_Odometry.dat" && ! -e "$dataset/Robot5_Odometry.dat.gz" ]]; then
  echo "fastslam_accuracy.sh: $dataset does not hold robots 1-5 of MRCLAM Dataset 6" >&2
  exit 3
fi
for robot in 1 2 3 4 5; do
  for particles in 10 30 100 1000; do
    for seed in $(seq 1 "$seeds"); do
      printf '%q %q --robot %s --config %q --set fastslam.particles=%s --set fastslam.seed=%s\n' \
        "$bin/fastslam_offline" "$dataset" "$robot" "$repo_root/config/fastslam.yaml" "$particles" "$seed"
    done
  done
done | xargs -P 2 -I{} sh -c '{}' | sort -t, -k1,1 -k2,2n | awk '
  # "robot R, P particles, seed S: ATE A m (dead reckoning D m), landmarks N RMSE L m, resamples ..."
  /^robot/ {
    key = $2 " " $3; gsub(",", "", key)
    if (!(key in n)) order[++keys] = key
    k = ++n[key]; ate[key, k] = $8; dr[key] = $12; lm[key, k] = $17
  }
  function stats(a, key,  i, s, mu, v) {
    s = 0; for (i = 1; i <= n[key]; ++i) s += a[key, i]; mu = s / n[key]
    v = 0; for (i = 1; i <= n[key]; ++i) v += (a[key, i] - mu) ^ 2
    worst = 0; for (i = 1; i <= n[key]; ++i) if (a[key, i] > worst) worst = a[key, i]
    return sprintf("%.3f +- %.3f", mu, sqrt(v / n[key]))
  }
  END {
    print "| robot | particles | seeds | ATE m | worst ATE m | dead reckoning m | landmark RMSE m |"
    print "|---|---|---|---|---|---|---|"
    for (i = 1; i <= keys; ++i) {
      key = order[i]; split(key, part, " ")
      a = stats(ate, key); w = worst; l = stats(lm, key)
      printf "| %s | %s | %d | %s | %.3f | %.3f | %s |\n", part[1], part[2], n[key], a, w, dr[key], l
    }
  }'
