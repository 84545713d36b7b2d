# odometry: kinematics core (no DDS) and the odometry front-end process (pass-through and velocity
# inputs; the core's wheel-tick integration waits for a JointState-style input message).
ddslam_add_library(ddslam_odometry SOURCES src/kinematics.cpp PUBLIC_DEPS ddslam_grid)
ddslam_add_executable(odometry SOURCES node/main.cpp DEPS ddslam_runtime ddslam_msg_conversions ddslam_odometry)
if(BUILD_TESTING)
  ddslam_add_gtest(odometry_test SOURCES test/kinematics_test.cpp DEPS ddslam_odometry LABELS unit)
endif()
