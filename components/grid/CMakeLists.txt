# grid: occupancy grid types, cell models, ray tracing; shared by the SLAM backends and the map server.
ddslam_add_library(ddslam_grid SOURCES src/cell_block.cpp src/laser_scan.cpp src/occupancy_grid.cpp src/occupied_fraction.cpp)
# nav2 map files (YAML + PGM): a library of its own, so the grid core stays free of YAML.
ddslam_add_library(ddslam_map_io SOURCES src/map_io.cpp src/map_image.cpp src/map_picture.cpp src/pixel_font.cpp src/series_plot.cpp PUBLIC_DEPS ddslam_grid
                  PRIVATE_DEPS yaml-cpp ZLIB::ZLIB)

if(BUILD_TESTING)
  ddslam_add_gtest(grid_test SOURCES test/cell_block_test.cpp test/cell_model_test.cpp test/occupancy_grid_test.cpp
                   test/occupied_fraction_test.cpp DEPS ddslam_grid LABELS unit)
  ddslam_add_gtest(map_io_test SOURCES test/map_io_test.cpp test/map_picture_test.cpp DEPS ddslam_map_io LABELS unit)
endif()
