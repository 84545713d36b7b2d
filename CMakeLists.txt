cmake_minimum_required(VERSION 3.22)
# idlc emits C99, so C is enabled beside C++.
project(ddslam VERSION 0.1.0 DESCRIPTION "ROS 2-compatible 2D SLAM over plain DDS" LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(BUILD_TESTING "Build the unit, integration and end-to-end tests" ON)
option(BUILD_BENCHMARKS "Build the Google Benchmark programs and benchmark tools" ON)
option(DDSLAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DDSLAM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; ASan + UBSan; see tools/fuzz.sh)" OFF)
# The component libraries and processes compile as unity sources (a target's files in batches of 8):
# the DDS, Eigen and OpenCV headers are parsed once a batch instead of once a file, which cuts the
# first command's build by a quarter (docs/performance.md). The tests compile file by file. The
# transport library stays file by file (Cyclone's C macros clash with Fast DDS's C++ headers).
option(DDSLAM_UNITY_BUILD "Compile the component libraries and processes as unity sources" ON)
# The camera parts: the camera and aruco processes, the replay of image folders, videos and simulated
# cameras, `ddslam aruco`. They need OpenCV with its contrib modules (aruco), about half of the
# Debian packages a first install brings; the README's first command leaves them out (its bundled
# laser job runs none of them) and the test command turns them on (tools/setup.sh).
option(DDSLAM_WITH_CAMERA "Build the camera and ArUco parts (OpenCV with contrib)" ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(DdslamWarnings)
include(DdslamComponents)

find_package(Threads REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
if(DDSLAM_WITH_CAMERA)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d aruco)
elseif(BUILD_TESTING OR BUILD_BENCHMARKS OR DDSLAM_FUZZ)
  message(FATAL_ERROR "the tests, benchmarks and fuzz targets need the camera parts: configure with "
                      "-DDDSLAM_WITH_CAMERA=ON (or -DBUILD_TESTING=OFF -DBUILD_BENCHMARKS=OFF)")
endif()

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(idl)
add_subdirectory(config)
add_subdirectory(components)
if(BUILD_TESTING OR BUILD_BENCHMARKS)
  add_subdirectory(tests/support)
endif()
add_subdirectory(bringup)
add_subdirectory(tools)
# What a graph launches and the CLI: the README's first command builds only these (tools/setup.sh
# --main-job: without the camera parts); the test command builds everything.
add_custom_target(processes)
add_dependencies(processes ddslam replay lidar_ingest odometry tinyslam fastslam map_server map_merge bridge)
if(DDSLAM_WITH_CAMERA)
  add_dependencies(processes aruco camera)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
include(DdslamInstall)
if(BUILD_TESTING OR DDSLAM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
