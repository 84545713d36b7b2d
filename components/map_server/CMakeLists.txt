# map_server: the core (the served map, the session check, the saves; no DDS) and the process that
# republishes the map latched and answers save requests (grid/map_io writes the files).
ddslam_add_library(ddslam_map_server SOURCES src/map_store.cpp PUBLIC_DEPS ddslam_map_io ddslam_keys)
# The process's declared keys (also listed by `ddslam config`).
ddslam_add_library(ddslam_map_server_node_config SOURCES node/node_config.cpp INCLUDE_DIR node
                   PUBLIC_DEPS ddslam_map_server ddslam_runtime)
ddslam_add_executable(map_server SOURCES node/main.cpp node/map_server_node.cpp
                      DEPS ddslam_map_server_node_config ddslam_runtime ddslam_msg_conversions)

if(BUILD_TESTING)
  ddslam_add_gtest(map_server_test SOURCES test/map_store_test.cpp DEPS ddslam_map_server ddslam_test_files LABELS unit)
endif()

# g++ 12 takes the nested StorePolicy::save_prefix of a default NodeConfig for uninitialised where
# it is destroyed (a false -Wmaybe-uninitialized inside std::string, GCC bug 105562; clang is quiet).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(node/main.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
