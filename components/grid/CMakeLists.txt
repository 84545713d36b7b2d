# grid: occupancy grid types, cell models, ray tracing; shared by the SLAM backends and the map server.
ddslam_add_library(ddslam_grid SOURCES src/occupancy_grid.cpp src/occupied_fraction.cpp)

if(BUILD_TESTING)
  ddslam_add_gtest(grid_test SOURCES test/cell_model_test.cpp test/occupancy_grid_test.cpp
                   test/occupied_fraction_test.cpp DEPS ddslam_grid LABELS unit)
endif()
