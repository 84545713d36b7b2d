# transport: typed publish/subscribe over Cyclone DDS or Fast DDS, chosen at run time.
ddslam_add_library(ddslam_transport
  SOURCES
    src/idl_schema.cpp
    src/ros2msg.cpp
    src/topic_discovery.cpp
    src/cdr_walker.cpp
    src/qos.cpp
    src/repeat_filter.cpp
    src/transport_config.cpp
    src/security.cpp
    src/topic_names.cpp
    src/type_name.cpp
    src/participant.cpp
    src/node.cpp
    src/cyclone_sertype.cpp
    src/cyclonedds_backend.cpp
    src/fastdds_backend.cpp
  PUBLIC_DEPS ddslam_msgs ddslam_log ddslam_idl_sources ddslam_dds_profiles fastcdr
  PRIVATE_DEPS fastrtps CycloneDDS::ddsc)
# File by file: Cyclone's C headers define macros (PID_*) that break Fast DDS's headers in one unit.
set_target_properties(ddslam_transport PROPERTIES UNITY_BUILD OFF)

# Cyclone DDS's security plugins (Debian ships them in libddsc's private directory).
find_path(DDSLAM_CYCLONE_SECURITY_DIR NAMES libdds_security_auth.so
          PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}
                /usr/local/lib /usr/lib NO_DEFAULT_PATH)
if(NOT DDSLAM_CYCLONE_SECURITY_DIR)
  message(WARNING "Cyclone DDS security plugins not found: dds.security will be refused on cyclonedds")
  set(DDSLAM_CYCLONE_SECURITY_DIR "")
endif()
set_source_files_properties(src/cyclonedds_backend.cpp PROPERTIES
                            COMPILE_DEFINITIONS "DDSLAM_CYCLONE_SECURITY_DIR=\"${DDSLAM_CYCLONE_SECURITY_DIR}\"")

if(BUILD_TESTING)
  ddslam_add_gtest(transport_in_process_test SOURCES test/in_process_test.cpp DEPS ddslam_transport LABELS unit)
  ddslam_add_gtest(transport_repeat_filter_test SOURCES test/repeat_filter_test.cpp DEPS ddslam_transport LABELS unit)
  ddslam_add_gtest(transport_topic_names_test SOURCES test/topic_names_test.cpp DEPS ddslam_transport LABELS unit)
endif()
