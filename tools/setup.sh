#!/usr/bin/env bash
# ddslam setup: installs the Debian packages the project needs (only those missing), then configures
# and builds Release into build/. Idempotent: a second run with nothing to do is quiet and quick.
#   tools/setup.sh [--sanitize | --fuzz] [--processes | --main-job] [--mrpt] [--no-build]
# --sanitize: an ASan + UBSan build in build-asan/ (clang: it builds the tree in about half of g++'s
# time with the sanitizers on, docs/reliability.md); --fuzz: clang and libFuzzer too, and the fuzz
# targets (tests/fuzz) in build-fuzz/ (tools/fuzz.sh runs them); --processes: only the processes a
# graph launches and the CLI (the `processes` target: what tools/run.sh needs), not the tests,
# fuzzers and benchmarks; --main-job: what the README's first command runs, the processes without the
# camera parts (the camera and aruco processes, image replay, `ddslam aruco`: OpenCV, about half of
# the packages) in a new build; an existing build keeps what it has. Any other setup turns the camera
# parts on in the same build, which reuses every object already compiled. --mrpt: also the MRPT
# apps Debian ships (icp-slam, carmen2rawlog, rawlog-edit), which tools/compare_mrpt.sh runs on
# the bundled logs beside ddslam.
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${DDSLAM_BUILD_DIR:-$repo_root/build}"
build_type="Release"
cmake_extra=()
do_build=1
fuzz=0
sanitize=0
processes_only=0
main_job=0
mrpt=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) build_dir="${DDSLAM_BUILD_DIR:-$repo_root/build-asan}"; build_type="RelWithDebInfo"
                sanitize=1
                cmake_extra+=("-DDDSLAM_SANITIZE=ON" "-DBUILD_BENCHMARKS=OFF"
                              "-DCMAKE_C_COMPILER=clang" "-DCMAKE_CXX_COMPILER=clang++") ;;
    --fuzz) fuzz=1; build_dir="${DDSLAM_BUILD_DIR:-$repo_root/build-fuzz}"; build_type="RelWithDebInfo"
            cmake_extra+=("-DDDSLAM_FUZZ=ON" "-DBUILD_TESTING=OFF" "-DBUILD_BENCHMARKS=OFF"
                          "-DCMAKE_C_COMPILER=clang" "-DCMAKE_CXX_COMPILER=clang++") ;;
    --processes) processes_only=1 ;;
    --main-job) processes_only=1; main_job=1 ;;
    --mrpt) mrpt=1 ;;
    --no-build) do_build=0 ;;
    *) echo "setup.sh: unknown argument '$arg' (expected --sanitize, --fuzz, --processes, --main-job, --mrpt or --no-build)" >&2
       exit 2 ;;
  esac
done

# What the processes and the CLI need to build and run ...
packages=(
  build-essential cmake ninja-build pkg-config
  cyclonedds-dev cyclonedds-tools
  libfastrtps-dev libfastcdr-dev fastddsgen default-jre-headless
  libeigen3-dev libyaml-cpp-dev
  zlib1g-dev libzstd-dev liblz4-dev libbz2-dev libsqlite3-dev openssl
)
# ... the camera parts' (OpenCV with contrib, for aruco): left out by --main-job in a new build, or
# in one already configured without them ...
camera_packages=(libopencv-dev libopencv-contrib-dev)
camera_off_in_cache() { grep -q '^DDSLAM_WITH_CAMERA:BOOL=OFF' "$build_dir/CMakeCache.txt" 2>/dev/null; }
with_camera=ON
if ((main_job)) && { [[ ! -f "$build_dir/CMakeCache.txt" ]] || camera_off_in_cache; }; then
  with_camera=OFF
fi
[[ "$with_camera" == "ON" ]] && packages+=("${camera_packages[@]}")
# ... and what only the tests and benchmarks need (GoogleTest, Google Benchmark, Ceres as the pose
# graph's reference solver, clang-format, network namespaces and faults, headless Chromium for the
# bridge's page, python3-rosbag and python3-roslz4 as the reference ROS 1 bag reader and writer): --processes leaves them out, and configures without the tests and benchmarks.
test_packages=(
  libgtest-dev libgmock-dev libbenchmark-dev libceres-dev clang-format
  iproute2 iptables util-linux chromium python3-rosbag python3-roslz4
)
((processes_only)) || packages+=("${test_packages[@]}")
# The sanitizer and fuzz builds: clang with its sanitizer and libFuzzer runtimes.
((fuzz || sanitize)) && packages+=(clang libclang-rt-14-dev)
# What users would pick instead, for the comparison (tools/compare_mrpt.sh).
((mrpt)) && packages+=(mrpt-apps time)

missing=()
for p in "${packages[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)"
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]})); then
  if [[ $EUID -eq 0 ]]; then
    as_root=()
  elif command -v sudo >/dev/null 2>&1; then
    as_root=(sudo)
  else
    echo "setup.sh: these Debian packages are missing: ${missing[*]}" >&2
    echo "setup.sh: installing them needs root; run as root or install sudo." >&2
    exit 1
  fi
  echo "setup.sh: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${as_root[@]}" apt-get update -qq
  "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The independent checkers the tests run with node (tools/node/package.json, versions locked):
# @mcap/core reads what `ddslam record` writes; @foxglove/ws-protocol talks to the bridge.
node_dir="$repo_root/tools/node"
if ((processes_only)); then
  :  # the node checkers serve the tests only
elif [[ ! -f "$node_dir/node_modules/.package-lock.json" || "$node_dir/package-lock.json" -nt "$node_dir/node_modules/.package-lock.json" ]]; then
  if ! command -v npm >/dev/null 2>&1; then
    echo "setup.sh: npm is missing (Debian: nodejs npm); the tests read MCAP files and talk to the bridge with node" >&2
    exit 1
  fi
  echo "setup.sh: installing the node checkers (tools/node)"
  npm ci --prefix "$node_dir" --no-audit --no-fund --loglevel=error >/dev/null
fi

((do_build)) || exit 0

# --processes configures a new build without the tests and benchmarks (their packages may be
# missing); a later full setup switches them on in the same build, which then reuses every object.
with_tests=ON
if ((processes_only)) && [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  with_tests=OFF
fi
if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  cmake -S "$repo_root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" \
    -DBUILD_TESTING="$with_tests" -DBUILD_BENCHMARKS="$with_tests" -DDDSLAM_WITH_CAMERA="$with_camera" \
    "${cmake_extra[@]}" >/dev/null
elif ! ((processes_only)) && ((fuzz == 0)) && grep -q '^BUILD_TESTING:BOOL=OFF' "$build_dir/CMakeCache.txt"; then
  cmake -S "$repo_root" -B "$build_dir" -DBUILD_TESTING=ON -DBUILD_BENCHMARKS=ON -DDDSLAM_WITH_CAMERA=ON \
    "${cmake_extra[@]}" >/dev/null
elif [[ "$with_camera" == "ON" ]] && camera_off_in_cache; then
  cmake -S "$repo_root" -B "$build_dir" -DDDSLAM_WITH_CAMERA=ON "${cmake_extra[@]}" >/dev/null
fi
# Quiet when the build is up to date; otherwise the normal build output.
build_target=()
((fuzz)) && build_target=(--target fuzz_targets)
((processes_only)) && build_target=(--target processes)
if cmake --build "$build_dir" "${build_target[@]}" -- -n 2>/dev/null | grep -q '^ninja: no work to do'; then
  exit 0
fi
cmake --build "$build_dir" "${build_target[@]}" --parallel "$(nproc)"
