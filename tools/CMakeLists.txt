# Every process's declared keys, for `ddslam config` and the test of the declarations.
ddslam_add_library(ddslam_declared_keys SOURCES ddslam/declared_keys.cpp INCLUDE_DIR ddslam
                   PUBLIC_DEPS ddslam_keys PRIVATE_DEPS ddslam_runtime ddslam_lidar_ingest_node_config
                   ddslam_odometry_node_config ddslam_tinyslam_node_config ddslam_fastslam_node_config
                   ddslam_map_server_node_config ddslam_map_merge_node_config ddslam_bridge_node_config ddslam_replay)
# The camera and aruco processes' keys, in builds with the camera parts (CMakeLists.txt).
if(DDSLAM_WITH_CAMERA)
  target_link_libraries(ddslam_declared_keys PRIVATE ddslam_camera_node_config ddslam_aruco_node_config)
  target_compile_definitions(ddslam_declared_keys PRIVATE DDSLAM_WITH_CAMERA=1)
endif()
# The default map_server NodeConfig it describes meets the false g++ 12 warning
# components/map_server/CMakeLists.txt explains.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(ddslam/declared_keys.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
# The ddslam CLI: build/bin/ddslam VERB ... (`ddslam aruco` only says so in a build without the
# camera parts).
if(DDSLAM_WITH_CAMERA)
  set(cli_camera_sources ddslam/aruco_verb.cpp)
  set(cli_camera_deps ddslam_camera_io ddslam_aruco opencv_imgcodecs opencv_imgproc)
else()
  set(cli_camera_sources ddslam/aruco_verb_absent.cpp)
  set(cli_camera_deps)
endif()
ddslam_add_executable(ddslam SOURCES ddslam/main.cpp ddslam/verb_table.cpp ddslam/cli_node.cpp ddslam/topic_verbs.cpp ddslam/replay_verb.cpp
                      ddslam/map_verbs.cpp ddslam/eval_verbs.cpp ddslam/launch_verb.cpp
                      ddslam/run_verb.cpp ${cli_camera_sources}
                      ddslam/record_verb.cpp ddslam/keystore.cpp ddslam/security_verb.cpp ddslam/config_verb.cpp
                      DEPS ddslam_runtime ddslam_datasets ddslam_msg_conversions ddslam_map_io ddslam_eval
                           ddslam_launcher ddslam_rosbag ddslam_bag_dataset ddslam_recorder ddslam_replay ddslam_run
                           ddslam_declared_keys ${cli_camera_deps})
target_compile_definitions(ddslam PRIVATE DDSLAM_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")

if(BUILD_BENCHMARKS)
  # Round trip of the project's transport against each vendor's raw API (tools/bench_transport.sh).
  add_library(ddslam_bench_raw_cyclone STATIC bench/raw_cyclone_endpoint.cpp)
  target_link_libraries(ddslam_bench_raw_cyclone PUBLIC ddslam_transport PRIVATE ddslam_msgs_c)
  # Scan -> pose latency of the live graph (tools/bench_live.sh).
  ddslam_add_executable(ddslam_bench_live_latency SOURCES bench/live_latency.cpp
                        DEPS ddslam_runtime ddslam_msg_conversions)
  # Image stamp -> /landmarks latency through the aruco process (tools/bench_aruco.sh).
  ddslam_add_executable(ddslam_bench_aruco_latency SOURCES bench/aruco_latency.cpp
                        DEPS ddslam_runtime ddslam_msg_conversions ddslam_image_messages ddslam_camera_mounts opencv_imgcodecs)
  ddslam_add_executable(ddslam_bench_roundtrip SOURCES bench/roundtrip.cpp
                        DEPS ddslam_transport ddslam_msgs_fastdds_types ddslam_bench_raw_cyclone fastrtps)
endif()

# Offline accuracy of the tinySLAM core on a CARMEN log (no DDS).
ddslam_add_executable(tinyslam_offline SOURCES bench/tinyslam_offline.cpp
                      DEPS ddslam_tinyslam_node_config ddslam_runtime ddslam_datasets ddslam_eval ddslam_odometry)

# Offline accuracy of the FastSLAM core on an MRCLAM robot or a simulated world (no DDS).
ddslam_add_executable(fastslam_offline SOURCES bench/fastslam_offline.cpp
                      DEPS ddslam_fastslam_node_config ddslam_runtime ddslam_datasets ddslam_eval)
