#!/usr/bin/env bash
# ddslam test suite: setup (packages + Release build), then every ctest case.
#   tools/test.sh [ctest arguments...]     e.g. tools/test.sh -L unit
# DDSLAM_SANITIZE=1 runs the same suite on an AddressSanitizer/UBSan build in build-asan/.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ "${DDSLAM_SANITIZE:-0}" == "1" ]]; then
  "$repo_root/tools/setup.sh" --sanitize
  build_dir="${DDSLAM_BUILD_DIR:-$repo_root/build-asan}"
else
  "$repo_root/tools/setup.sh"
  build_dir="${DDSLAM_BUILD_DIR:-$repo_root/build}"
fi
cd "$build_dir"
ctest --output-on-failure -j "$(nproc)" "$@"
