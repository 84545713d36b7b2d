# lidar_ingest: the scan filter and cloud slice core (no DDS) and the process.
find_package(Eigen3 REQUIRED NO_MODULE)
ddslam_add_library(ddslam_lidar_ingest SOURCES src/scan_filter.cpp src/beam_timing.cpp src/lds01_protocol.cpp src/scip2_protocol.cpp src/serial_port.cpp
                   src/cloud_slice.cpp src/mount_chain.cpp
                   PUBLIC_DEPS ddslam_grid Eigen3::Eigen)
# The process's declared keys (also listed by `ddslam config`).
ddslam_add_library(ddslam_lidar_ingest_node_config SOURCES node/node_config.cpp INCLUDE_DIR node PUBLIC_DEPS ddslam_lidar_ingest ddslam_runtime)
ddslam_add_executable(lidar_ingest SOURCES node/main.cpp node/lidar_ingest_node.cpp DEPS ddslam_lidar_ingest_node_config ddslam_runtime ddslam_msg_conversions)
if(BUILD_TESTING)
  ddslam_add_gtest(lidar_ingest_test SOURCES test/scan_filter_test.cpp test/lds01_protocol_test.cpp test/scip2_protocol_test.cpp test/beam_timing_test.cpp test/cloud_slice_test.cpp test/mount_chain_test.cpp DEPS ddslam_lidar_ingest ddslam_test_files LABELS unit)
endif()
