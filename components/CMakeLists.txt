add_subdirectory(common)
add_subdirectory(transport)
add_subdirectory(grid)
add_subdirectory(tinyslam)
