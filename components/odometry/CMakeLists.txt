# odometry: the odometry front-end process (pass-through input in this version).
ddslam_add_executable(odometry SOURCES node/main.cpp DEPS ddslam_runtime ddslam_msg_conversions)
