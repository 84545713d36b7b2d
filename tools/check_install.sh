#!/usr/bin/env bash
# The cores as an installed package: `cmake --install` of a build into a fresh prefix, then the
# example outside the tree (examples/carmen_map) configured against it with find_package(ddslam),
# built, and run on the bundled 100-scan Intel log; fails unless it maps every scan.
#   tools/check_install.sh [BUILD_DIR]     (default build/, made by tools/setup.sh)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-$repo_root/build}"
work="$(mktemp -d /tmp/ddslam-install-XXXXXX)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$repo_root/examples/carmen_map" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/example" -j "$(nproc)" > "$work/build.log"
"$work/example/carmen_map" "$repo_root/tests/data/carmen/intel-first100.clf.gz" "$work/intel.tum"
poses="$(wc -l < "$work/intel.tum")"
if [[ "$poses" -ne 100 ]]; then
  echo "check_install: the installed example mapped $poses of the log's 100 scans" >&2
  exit 1
fi
echo "check_install: find_package(ddslam) from $work/prefix: the example mapped all 100 scans"
