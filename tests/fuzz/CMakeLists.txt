# Fuzz targets (docs/reliability.md). Every test build has <name>_replay: the ctest case
# fuzz.<name> runs the target over its seed corpus (corpus/<name>) and the crashers found so far
# (regressions/<name>). With DDSLAM_FUZZ=ON (clang; tools/fuzz.sh) each target is also a libFuzzer
# program, fuzz/<name>_fuzz, built by the target `fuzz_targets`.
add_library(ddslam_fuzz_support STATIC fuzz_support.cpp)
# Targets include a process's node/ headers by their path from the source root.
target_include_directories(ddslam_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
ddslam_set_warnings(ddslam_fuzz_support)

if(DDSLAM_FUZZ)
  add_custom_target(fuzz_targets)
endif()

function(ddslam_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/targets/${name}_fuzz.cpp)
  if(DDSLAM_FUZZ)
    add_executable(${name}_fuzz ${source})
    target_link_libraries(${name}_fuzz PRIVATE ddslam_fuzz_support ${ARG_DEPS})
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    ddslam_set_warnings(${name}_fuzz)
    set_target_properties(${name}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    add_dependencies(fuzz_targets ${name}_fuzz)
  elseif(BUILD_TESTING)
    add_executable(${name}_replay ${source} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    target_link_libraries(${name}_replay PRIVATE ddslam_fuzz_support ${ARG_DEPS})
    ddslam_set_warnings(${name}_replay)
    set_target_properties(${name}_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    add_test(NAME fuzz.${name} COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                                       ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS "unit;fuzz" TIMEOUT 120
                         ENVIRONMENT "DDSLAM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endif()
endfunction()

ddslam_add_fuzz_target(cdr_walker DEPS ddslam_transport)
ddslam_add_fuzz_target(dataset DEPS ddslam_datasets)
ddslam_add_fuzz_target(config DEPS ddslam_datasets ddslam_runtime ddslam_tinyslam_node_config ddslam_fastslam_node_config
                       ddslam_lidar_ingest_node_config ddslam_odometry_node_config ddslam_aruco_node_config
                       ddslam_camera_node_config ddslam_map_server_node_config ddslam_bridge_node_config ddslam_replay)
ddslam_add_fuzz_target(map_file DEPS ddslam_map_io)
ddslam_add_fuzz_target(launch_graph DEPS ddslam_launcher)
ddslam_add_fuzz_target(rosbag DEPS ddslam_bag_dataset ddslam_rosbag)
ddslam_add_fuzz_target(lidar_protocol DEPS ddslam_lidar_ingest)
ddslam_add_fuzz_target(point_cloud DEPS ddslam_lidar_ingest)
ddslam_add_fuzz_target(bridge DEPS ddslam_bridge)
ddslam_add_fuzz_target(grid_merge DEPS ddslam_map_merge)
