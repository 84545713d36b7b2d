#!/usr/bin/env bash
# tinySLAM accuracy table on the bundled Intel log: Kuemmerle relations error (all relations, and the
# subset whose both stamps are scan stamps) for the base and modified cell models, with and without
# the occupancy estimator, at 0.05 / 0.1 / 0.2 m cells, mean and std over 10 matcher seeds. Runs the
# core directly (tinyslam_offline); `ddslam run` measures the default through the real processes.
#   tools/tinyslam_accuracy.sh [SEEDS]     (default 10)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$repo_root/tools/setup.sh"
bin="${DDSLAM_BUILD_DIR:-$repo_root/build}/bin"
seeds="${1:-10}"
log="$repo_root/tests/data/carmen/intel.clf.gz"
relations="$(mktemp)"
trap 'rm -f "$relations"' EXIT
zcat "$repo_root/tests/data/carmen/intel.relations.gz" > "$relations"
echo "| cell model | estimator | cell m | translation m (all) | rotation deg (all) | translation m (scan stamps) | worst seed m | median scan ms |"
echo "|---|---|---|---|---|---|---|---|"
for model in base modified; do
  for estimator in false true; do
    for cell in 0.05 0.1 0.2; do
      for seed in $(seq 1 "$seeds"); do
        "$bin/tinyslam_offline" "$log" "$relations" --config "$repo_root/config/tinyslam.yaml" \
          --set tinyslam.map.cell_model=$model --set tinyslam.map.occupancy_estimator=$estimator \
          --set tinyslam.map.resolution_m=$cell --set tinyslam.matcher.seed="$seed" 2>&1
      done | awk -v m=$model -v e=$estimator -v c=$cell '
        /^translation_m/ { t[++n] = $2; r[n] = $6 }
        /^exact/ { x[n] = $3 }
        /^scan time/ { ms[n + 1] = $4 }   # printed before the relations of its run
        function mean(a,  i, s) { s = 0; for (i = 1; i <= n; ++i) s += a[i]; return s / n }
        function sd(a,  i, s, mu) { mu = mean(a); s = 0; for (i = 1; i <= n; ++i) s += (a[i] - mu) ^ 2; return sqrt(s / n) }
        END {
          worst = 0; for (i = 1; i <= n; ++i) if (t[i] > worst) worst = t[i]
          for (i = 2; i <= n; ++i) { v = ms[i]; for (j = i - 1; j >= 1 && ms[j] > v; --j) ms[j + 1] = ms[j]; ms[j + 1] = v }
          printf "| %s | %s | %.2f | %.3f +- %.3f | %.2f +- %.2f | %.3f +- %.3f | %.3f | %.2f |\n", m, e == "true" ? "on" : "off", c,
                 mean(t), sd(t), mean(r), sd(r), mean(x), sd(x), worst, ms[int((n + 1) / 2)]
        }'
    done
  done
done
