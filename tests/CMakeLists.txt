# Integration and end-to-end tests: real processes over real DDS, each test on its own domain id.

ddslam_add_executable(ddslam_scan_peer SOURCES support/scan_peer.cpp DEPS ddslam_runtime)

ddslam_add_gtest(integration_interop_test SOURCES integration/interop_test.cpp DEPS ddslam_test_support
                 LABELS integration TIMEOUT 200 SERIAL_TESTS "*FortyHertz*")
add_dependencies(integration_interop_test ddslam_scan_peer)

ddslam_add_gtest(unit_cdr_vectors_test SOURCES unit/cdr_vectors_test.cpp DEPS ddslam_transport ddslam_test_support
                 LABELS unit)
ddslam_add_gtest(unit_cdr_walker_test SOURCES unit/cdr_walker_test.cpp DEPS ddslam_transport LABELS unit)

ddslam_add_gtest(integration_cli_test SOURCES integration/cli_test.cpp DEPS ddslam_test_support
                 LABELS integration TIMEOUT 120 SERIAL_TESTS "TopicCli.*")
add_dependencies(integration_cli_test ddslam ddslam_scan_peer)

ddslam_add_gtest(integration_shutdown_test SOURCES integration/shutdown_test.cpp DEPS ddslam_test_support
                 LABELS integration TIMEOUT 60)
add_dependencies(integration_shutdown_test ddslam_scan_peer)

ddslam_add_gtest(integration_tinyslam_process_test
                 SOURCES integration/tinyslam_process_test.cpp
                 DEPS ddslam_test_support ddslam_runtime ddslam_msg_conversions ddslam_synthetic_world
                 LABELS integration TIMEOUT 120)
add_dependencies(integration_tinyslam_process_test tinyslam)

ddslam_add_gtest(integration_fastslam_process_test SOURCES integration/fastslam_process_test.cpp
                 DEPS ddslam_test_support ddslam_runtime ddslam_msg_conversions LABELS integration TIMEOUT 120)
add_dependencies(integration_fastslam_process_test fastslam)

ddslam_add_gtest(integration_replay_pipeline_test SOURCES integration/replay_pipeline_test.cpp
                 DEPS ddslam_test_support ddslam_runtime ddslam_msg_conversions LABELS integration TIMEOUT 180)
add_dependencies(integration_replay_pipeline_test ddslam tinyslam lidar_ingest odometry)

ddslam_add_gtest(integration_map_server_test SOURCES integration/map_server_test.cpp
                 DEPS ddslam_test_support ddslam_runtime ddslam_msg_conversions ddslam_map_io
                 LABELS integration TIMEOUT 180)
add_dependencies(integration_map_server_test map_server ddslam)

ddslam_add_gtest(integration_launcher_test
                 SOURCES integration/launcher_test.cpp
                 DEPS ddslam_test_support ddslam_runtime ddslam_msg_conversions ddslam_synthetic_world
                 LABELS integration TIMEOUT 120)
add_dependencies(integration_launcher_test ddslam tinyslam map_server)

ddslam_add_gtest(integration_run_test SOURCES integration/run_test.cpp
                 DEPS ddslam_test_support ddslam_runtime ddslam_map_io ddslam_datasets ddslam_msg_conversions
                 LABELS integration TIMEOUT 600 HEAVY)
add_dependencies(integration_run_test ddslam tinyslam fastslam lidar_ingest odometry map_server aruco fastslam_offline)

# Several robots on one domain, each graph in its namespace: runs side by side on two vendors, stock
# readers under one namespace, `ddslam topic list` (docs/multi_robot.md).
ddslam_add_gtest(integration_multi_robot_test SOURCES integration/multi_robot_test.cpp DEPS ddslam_test_support ddslam_test_files ddslam_runtime ddslam_msg_conversions
                 LABELS integration TIMEOUT 400)
add_dependencies(integration_multi_robot_test ddslam tinyslam fastslam lidar_ingest odometry map_server map_merge aruco)

# lidar_ingest reading an LDS-01 on a pseudo-terminal from an emulator.
ddslam_add_gtest(integration_lidar_driver_test SOURCES integration/lidar_driver_test.cpp
                 DEPS ddslam_test_support ddslam_runtime ddslam_msg_conversions ddslam_lidar_ingest util
                 LABELS integration TIMEOUT 120)
add_dependencies(integration_lidar_driver_test lidar_ingest)

# lidar_ingest slicing a 3D lidar's clouds, published by the test as a driver would.
ddslam_add_gtest(integration_cloud_ingest_test SOURCES integration/cloud_ingest_test.cpp
                 DEPS ddslam_test_support ddslam_test_files ddslam_runtime LABELS integration TIMEOUT 120)
add_dependencies(integration_cloud_ingest_test lidar_ingest)

# A /pose reader with each vendor's stock configuration (its own API, no XML, no environment).
add_executable(ddslam_stock_reader support/stock_reader/main.cpp support/stock_reader/cyclone_reader.cpp
               support/stock_reader/fastdds_reader.cpp)
target_link_libraries(ddslam_stock_reader PRIVATE ddslam_msgs_c ddslam_msgs_fastdds_types fastrtps)
set_target_properties(ddslam_stock_reader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
ddslam_set_warnings(ddslam_stock_reader)

# bringup/robot.yaml on ROS 2's default discovery, each case in a network namespace of its own.
ddslam_add_gtest(integration_robot_graph_test
                 SOURCES integration/robot_graph_test.cpp
                 DEPS ddslam_test_support ddslam_runtime ddslam_msg_conversions ddslam_map_io ddslam_synthetic_world
                 LABELS integration TIMEOUT 180 NETNS)
add_dependencies(integration_robot_graph_test ddslam tinyslam fastslam lidar_ingest odometry map_server camera aruco bridge
                 ddslam_stock_reader)

# The camera path: camera -> aruco -> /landmarks, hostile frames, image folders replayed.
ddslam_add_gtest(integration_camera_pipeline_test SOURCES integration/camera_pipeline_test.cpp
                 DEPS ddslam_test_support ddslam_runtime ddslam_msg_conversions ddslam_image_messages opencv_imgcodecs
                 LABELS integration TIMEOUT 120)
add_dependencies(integration_camera_pipeline_test camera aruco ddslam)

# Every C++ source follows .clang-format.
add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/tools/check_format.sh)
# Labelled "source": it checks the sources, not a build, so the sanitizer pass skips it (tools/test.sh).
set_tests_properties(format_check PROPERTIES LABELS "unit;source")

# The layers of docs/architecture.md: keys, common and the cores include nothing from above them.
add_test(NAME layers_check COMMAND ${PROJECT_SOURCE_DIR}/tools/check_layers.sh)
set_tests_properties(layers_check PROPERTIES LABELS "unit;source")

# Every process's declared keys: meanings, units, ranges, defaults.
ddslam_add_gtest(unit_declared_keys_test SOURCES unit/declared_keys_test.cpp DEPS ddslam_declared_keys LABELS unit)

# docs/configuration.md's key tables are the declarations' (ddslam config markdown).
add_test(NAME config_docs COMMAND ddslam config markdown --check ${PROJECT_SOURCE_DIR}/docs/configuration.md)
set_tests_properties(config_docs PROPERTIES LABELS "unit")

# rosbag2 / MCAP end to end: record, the reference reader and writer (node, tools/node), sqlite3 bags.
# SERIAL, not HEAVY: each case's process records the suite's one Intel run on domain 116 first, so
# two cases at once cross (seen: 1820 scans recorded of 910).
ddslam_add_gtest(integration_rosbag_test SOURCES integration/rosbag_test.cpp
                 DEPS ddslam_test_support ddslam_rosbag ddslam_msg_conversions SQLite::SQLite3 yaml-cpp
                 LABELS integration TIMEOUT 600 SERIAL)
add_dependencies(integration_rosbag_test ddslam tinyslam lidar_ingest odometry map_server aruco)

# The Foxglove bridge live: an independent client (node) and the built-in page in headless Chromium.
ddslam_add_gtest(integration_bridge_test SOURCES integration/bridge_test.cpp
                 DEPS ddslam_test_support yaml-cpp opencv_imgcodecs opencv_core LABELS integration TIMEOUT 300 SERIAL)
add_dependencies(integration_bridge_test ddslam bridge tinyslam lidar_ingest odometry map_server aruco)

# DDS Security: keystores from `ddslam security`, secured and unsecured peers on each vendor.
ddslam_add_gtest(integration_security_test SOURCES integration/security_test.cpp DEPS ddslam_test_support
                 LABELS integration TIMEOUT 120)
add_dependencies(integration_security_test ddslam ddslam_scan_peer)

# Two hosts on a lossy link (network namespaces, iptables and tc netem the test creates; root). Not in
# the sanitizer pass: it measures the network, and ASan's slowdown only distorts discovery's pace over
# the lossy link (the same peers and transport run under ASan in the interop tests); tools/test.sh
# leaves its cases (TwoHosts.*) out of that pass. SERIAL: each case runs alone, so that no other
# case's load shapes what it measures (once, beside the other two-host cases and the robot graph,
# Fast DDS's sensor peers did not match across the lossy link within 90 s; alone, 6 of 6 runs
# matched within 6 s).
ddslam_add_gtest(integration_network_faults_test SOURCES integration/network_faults_test.cpp DEPS ddslam_test_support
                 LABELS integration TIMEOUT 400 SERIAL)
add_dependencies(integration_network_faults_test ddslam_scan_peer)

# The 2-minute soak (tools/soak.sh --check; the 30-minute run is a benchmark, docs/reliability.md):
# the live graph at 40 Hz in real time. Not in the sanitizer pass, where ASan's quarantine makes
# resident memory meaningless. COST: ctest starts it first, beside the short cases, rather than last
# of the parallel ones with a core idle beside it (129 s of the Release pass, measured).
add_test(NAME soak.two_minutes COMMAND ${PROJECT_SOURCE_DIR}/tools/soak.sh --minutes 2 --check)
set_tests_properties(soak.two_minutes PROPERTIES LABELS "soak;integration" TIMEOUT 420 COST 10000
                     ENVIRONMENT "DDSLAM_BUILD_DIR=${PROJECT_BINARY_DIR};DDSLAM_DOMAIN_ID=175;DDSLAM_DDS_DISCOVERY=localhost")
