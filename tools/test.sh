#!/usr/bin/env bash
# ddslam test suite: setup (packages + Release build), then every ctest case (those that share the
# machine nproc at a time, the whole end-to-end runs nproc at a time among themselves, then those
# that run alone).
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
  # Left to the Release pass, to keep .ci/run within its time:
  # - checks of the sources (clang-format) and the soak, whose resident memory ASan's quarantine
  #   makes meaningless (labels source, soak); the two-host tests, which measure the network, whose
  #   discovery pace ASan's slowdown distorts (TwoHosts.*);
  # - whole-log runs whose processes and code other cases here run under ASan as well: tinyslam on
  #   the weak worlds, the ring corridor and the fast-turn deskew (RunSimulation.TinySlamFollowsTheSimulatedLaser runs
  #   those processes), Intel's whole-log mapping and the drifted logs (RobotGraphLive/intel20x runs
  #   tinyslam with loop closure on the same log, live), localization on Intel (RunLocalization runs that code on the
  #   simulated room), fastslam's 10-seed statistics and MRCLAM on Fast DDS (RunMrclam on Cyclone DDS
  #   stays), the camera runs from pixels (the camera and aruco processes run here in the camera
  #   pipeline and robot camera graph cases, fastslam in RunMrclam), the launch/run equality on the
  #   simulated world (its CoreSLAM twin stays), the localization runs on Fast DDS (their Cyclone DDS
  #   twin stays: RunLocalization), the rosbag and ROS 1 bag runs (the bag readers and writers run
  #   here in the rosbag unit tests, RecordCli and the rosbag fuzz target) and the loop
  #   closure determinism case (LoopClosure.TakesTheDriftOut drives the same code), the scans-alone
  #   runs (their core in TinySlam.ScansAlone* and ConstantVelocity.*, the node's keys in
  #   TinySlamNodeConfig.*) and the 3D lidar run (its slice in CloudSlice.* and the point_cloud fuzz
  #   target, the lidar_ingest process in CloudIngest.*), the gyro-without-wheels runs (tinyslam's
  #   gyro prediction in WithGyroTurn.* and ScanPairing.WithAGyro*; the IMU's replay and the
  #   odometry's fusion run here in RunSimulation.WheelsAndGyroHoldTheHeading), fastslam's unknown
  #   association on the worlds that break known association and on MRCLAM (its core in
  #   Association.*, Existence.*, Proposal.* and FastSlamUnknownAssociation.*, the fastslam process
  #   in RunMrclam), the multi-robot runs (namespaces: InProcessTest.TwoNamespacesOnOneDomainNeverCross;
  #   map_merge: MapMerge.*; the stock readers: RobotGraphVendor.*), and, at the stop that added those,
  #   the whole runs whose processes other cases here run: fastslam's grid on the room (its core in
  #   ParticleGrid.*), the slipping wheels with the gyro (WithGyroTurn.*, the odometry process in
  #   WheelTicks.*), tinyslam killed mid-mapping (FastSlamKilledMidMapping runs the same respawn and
  #   resume, TinySlamCheckpoint.* tinyslam's), the live replays (paced, the processes in TinySlamLive and
  #   FastSlamLive), CoreSLAM's logs (CoreslamReplay.*, WheelTicks.*), the launch/run equality (Launch.*,
  #   RunSimulation.TinySlamFollowsTheSimulatedLaser), the mount calibration on the room (its core in
  #   MountCalibration.*) and localization on the room (TinySlamLocalization.*). Each costs 5 to
  #   10 times its Release time under ASan: RunIntel 166 s, RunCamera 120 s, RosbagCamera 134 s.
  # - cases that wait or pace rather than compute, whose code other cases here run: the 40 Hz interop
  #   cases (a paced stream measuring loss; the same peers run every other interop case here),
  #   FastSLAM's localization runs (77 s here; its core in FastSlamLocalization.*, the process in
  #   RunMrclam), the mount calibration on the Intel log (44 s; the same calibration on the simulated
  #   room stays), every verb's --help (41 s of process starts), the uncertified participant's 15 s
  #   waits for nothing to arrive (the other Secured cases stay), the lossless determinism case
  #   (its replay path runs in RunSimulation.TinySlamFollowsTheSimulatedLaser), the simulated 40 Hz
  #   live replay (paced at real time; the Intel live replay stays) and the CLI on ROS 2's default
  #   discovery (a network namespace's multicast; the CLI's verbs run here in their own cases).
  labels_left_out="source|soak"
  set -- -E "TwoHosts\\.|RunSimulation\\.WithTheOdometryFusion|RunSimulation\\.DeskewCorrects|RunSimulation\\.TheRingCorridor|RunSimulation\\.WithTheDriversTiming|RunIntel\\.|RunIntelFull\\.|RunDriftedLogs\\.|RunLocalizationIntel\\.|FastSlamSeeds\\.|RunMrclam\\..*/fastdds|RunCamera\\.|RosbagCamera\\.|LaunchEqualsRun\\..*/simulation|RunLocalization\\..*/fastdds|RosbagRun\\.|Ros1BagRun\\.|LoopClosure\\.ADeterministicRun|Interop\\.FortyHertz|RunFastSlamLocalization\\.|RunLaserMount\\.Calibrated|HelpCli\\.|Secured\\.AParticipantWithoutACertificate|RunSimulation\\.LosslessIsLossless|RobotGraphLive\\..*/sim40hz|RobotGraph\\.TheCliReachesTheRobotGraphWithNoDiscoveryFlags|RunSimulation\\.ScansAlone|RunSimulation\\.TheGyroWithoutWheels|CloudRun\\.|FastSlamAssociation\\.|RunMrclamMl\\.|MultiRobot\\.|RobotGraph\\.TwoNamespaced|RunSimulation\\.FastSlamMapsTheWorld|RunSimulation\\.WheelsAndGyro|RobotGraph\\.TheSlamBackendKilled|RobotGraphLive\\.|RunCoreslam\\.|LaunchEqualsRun\\.|RunLaserMount\\.|RunLocalization\\." \
    "$@"
else
  "$repo_root/tools/setup.sh"
  build_dir="${DDSLAM_BUILD_DIR:-$repo_root/build}"
  labels_left_out=""
fi
cd "$build_dir"
# Every file a test writes goes under one directory per build (GoogleTest's TempDir() reads
# TEST_TMPDIR), emptied before the run and removed after a passing one, so repeated runs leave
# nothing in /tmp; a failing run's files stay there to be looked at.
export TEST_TMPDIR="$build_dir/test-tmp"
rm -rf "$TEST_TMPDIR" && mkdir -p "$TEST_TMPDIR"
# Three rounds: every case that may share the machine, nproc at a time; the whole end-to-end runs
# (label `heavy`), nproc at a time among themselves; then the cases that run alone (label `serial`)
# one by one (cmake/DdslamComponents.cmake). In one round ctest held a core idle before each serial
# case until the cases beside it ended (docs/reliability.md).
rc=0
left_out=()
[[ -n "$labels_left_out" ]] && left_out=(-LE "$labels_left_out")
ctest --output-on-failure -j "$(nproc)" -LE "serial|heavy${labels_left_out:+|$labels_left_out}" "$@" || rc=$?
ctest --output-on-failure -j "$(nproc)" -L heavy "${left_out[@]}" "$@" || rc=$?
ctest --output-on-failure -L serial "${left_out[@]}" "$@" || rc=$?
((rc == 0)) || exit "$rc"
rm -rf "$TEST_TMPDIR"
