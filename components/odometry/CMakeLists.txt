# odometry: kinematics core (no DDS) and the odometry front-end process (pass-through input in
# this version; the core's velocity and wheel-tick integration are the next inputs to wire).
ddslam_add_library(ddslam_odometry SOURCES src/kinematics.cpp PUBLIC_DEPS ddslam_grid)
ddslam_add_executable(odometry SOURCES node/main.cpp DEPS ddslam_runtime ddslam_msg_conversions)
if(BUILD_TESTING)
  ddslam_add_gtest(odometry_test SOURCES test/kinematics_test.cpp DEPS ddslam_odometry LABELS unit)
endif()
