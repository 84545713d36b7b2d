#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs `ddslam run` — with no arguments on the
# bundled full-rate Intel Research Lab log (13631 scans) with tinySLAM, results in runs/intel/
# (report.md, map.png, ...).
#   tools/run.sh                       # the bundled default
#   tools/run.sh LOG --out DIR [...]   # any `ddslam run` arguments
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The bundled default needs the laser processes only (no camera parts, so no OpenCV: --main-job);
# any other job may replay a camera, so every process is built. tools/test.sh builds the rest.
if [ $# -eq 0 ]; then
  "$repo_root/tools/setup.sh" --main-job
  set -- "$repo_root/tests/data/carmen/intel-full.clf.gz" --backend tinyslam --out "$repo_root/runs/intel"
else
  "$repo_root/tools/setup.sh" --processes
fi
exec "${DDSLAM_BUILD_DIR:-$repo_root/build}/bin/ddslam" run "$@"
