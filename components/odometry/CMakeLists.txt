# odometry: the kinematics and estimator core (no DDS) and the odometry front-end process.
ddslam_add_library(ddslam_odometry SOURCES src/kinematics.cpp src/odometry_estimator.cpp src/gyro.cpp src/heading_fusion.cpp
                  PUBLIC_DEPS ddslam_grid ddslam_keys)
# The process's declared keys (also listed by `ddslam config`).
ddslam_add_library(ddslam_odometry_node_config SOURCES node/node_config.cpp INCLUDE_DIR node PUBLIC_DEPS ddslam_runtime ddslam_odometry)
ddslam_add_executable(odometry SOURCES node/main.cpp node/odometry_node.cpp
                      DEPS ddslam_odometry_node_config ddslam_runtime ddslam_msg_conversions ddslam_odometry)
if(BUILD_TESTING)
  ddslam_add_gtest(odometry_test SOURCES test/kinematics_test.cpp test/odometry_estimator_test.cpp test/gyro_test.cpp
                   DEPS ddslam_odometry LABELS unit)
endif()
