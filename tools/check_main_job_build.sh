#!/usr/bin/env bash
# The build the README's first command makes (tools/setup.sh --main-job: no camera parts) refuses
# what needs them by name and says how to get them, rather than failing obscurely: `ddslam aruco`,
# the replay of a simulated camera world and of an image folder, and a graph that launches the camera.
# Run after tools/run.sh on a fresh clone (.ci/run), before anything turns the camera parts on.
#   tools/check_main_job_build.sh [BUILD_DIR]     (default build/)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-$repo_root/build}"
ddslam="$build_dir/bin/ddslam"
if ! grep -q '^DDSLAM_WITH_CAMERA:BOOL=OFF' "$build_dir/CMakeCache.txt"; then
  echo "check_main_job_build: $build_dir has the camera parts; nothing to check" >&2
  exit 1
fi
failures=0
# expect NAME EXIT_CODE TEXT COMMAND...: the command exits with EXIT_CODE and says TEXT on stderr.
expect() {
  local name="$1" code="$2" text="$3"
  shift 3
  local err status=0
  err="$("$@" 2>&1 >/dev/null)" || status=$?
  if [[ "$status" -ne "$code" || "$err" != *"$text"* ]]; then
    echo "check_main_job_build: $name: exit $status (expected $code), stderr: $err" >&2
    failures=$((failures + 1))
  else
    echo "check_main_job_build: $name: refused as expected"
  fi
}
[[ -x "$build_dir/bin/aruco" || -x "$build_dir/bin/camera" ]] && {
  echo "check_main_job_build: camera or aruco was built" >&2
  failures=$((failures + 1))
}
image="$(ls "$repo_root"/tests/data/aruco/*.png | head -1)"
expect "ddslam aruco" 1 "this build has no camera parts" "$ddslam" aruco detect "$image"
expect "a camera world" 3 "the world has a camera, but this build has no camera parts" \
  "$ddslam" replay "$repo_root/config/sim/room_camera.yaml" --set replay.wait_s=0
expect "an image folder" 3 "an image folder or video, but this build has no camera parts" \
  "$ddslam" replay "$repo_root/tests/data/aruco" --set replay.wait_s=0
expect "a graph with the camera" 2 "'camera' is not an executable" \
  "$ddslam" launch "$repo_root/bringup/robot_camera.yaml"
exit $((failures > 0))
