#!/usr/bin/env bash
# ddslam test suite: setup (packages + Release build), then every ctest case.
#   tools/test.sh [ctest arguments...]     e.g. tools/test.sh -L unit
# DDSLAM_SANITIZE=1 runs the same suite on an AddressSanitizer/UBSan build in build-asan/.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ "${DDSLAM_SANITIZE:-0}" == "1" ]]; then
  "$repo_root/tools/setup.sh" --sanitize
  # Debian's libfastrtps 2.9 deletes RTPSReader/RTPSWriter through a base pointer whose sized delete
  # does not match (reported inside the library, not in ddslam code): that one check is off.
  export ASAN_OPTIONS="${ASAN_OPTIONS:-new_delete_type_mismatch=0:detect_leaks=1:abort_on_error=0}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  build_dir="${DDSLAM_BUILD_DIR:-$repo_root/build-asan}"
  # Checks of the sources themselves (clang-format) ran in the Release pass already; the soak
  # measures resident memory, which ASan's quarantine makes meaningless, and the two-host tests
  # measure the network, whose discovery pace ASan's slowdown distorts. Five accuracy cases whose
  # code paths other cases here run as well are left to the Release pass, to keep .ci/run within its
  # time: the tinyslam runs on the weak worlds and the fast-turn deskew comparison (the same
  # processes as RunSimulation.TinySlamFollowsTheSimulatedLaser), fastslam's 10-seed statistics (the
  # core under RunMrclam), the camera run on Fast DDS (its Cyclone DDS twin stays) and localization
  # on Intel (two whole-log runs; RunLocalization runs the same code on the simulated room). So are
  # the rosbag runs (whole pipeline runs recorded and replayed: the bag readers and writer run here
  # under the rosbag unit tests, RecordCli and the rosbag fuzz target), the loop closure
  # determinism case (two drives; LoopClosure.TakesTheDriftOut drives the same code once), Intel's
  # whole-log mapping on Fast DDS (its Cyclone DDS twin stays) and RosbagCamera (the camera run
  # recorded and replayed; RunCamera stays): 204 s and 134 s under ASan, 19 s and 38 s in Release.
  set -- -LE "source|soak" \
    -E "TwoHosts\\.|RunSimulation\\.WithTheOdometryFusion|RunSimulation\\.DeskewCorrects|FastSlamSeeds\\.|RunCamera\\..*/fastdds|RunLocalizationIntel\\.|RosbagRun\\.|RosbagCamera\\.|LoopClosure\\.ADeterministicRun|RunIntel\\..*/fastdds" \
    "$@"
else
  "$repo_root/tools/setup.sh"
  build_dir="${DDSLAM_BUILD_DIR:-$repo_root/build}"
fi
cd "$build_dir"
# Every file a test writes goes under one directory per build (GoogleTest's TempDir() reads
# TEST_TMPDIR), emptied before the run and removed after a passing one, so repeated runs leave
# nothing in /tmp; a failing run's files stay there to be looked at.
export TEST_TMPDIR="$build_dir/test-tmp"
rm -rf "$TEST_TMPDIR" && mkdir -p "$TEST_TMPDIR"
ctest --output-on-failure -j "$(nproc)" "$@"
rm -rf "$TEST_TMPDIR"
