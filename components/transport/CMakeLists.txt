# transport: typed publish/subscribe over Cyclone DDS or Fast DDS, chosen at run time.
ddslam_add_library(ddslam_transport
  SOURCES
    src/idl_schema.cpp
    src/ros2msg.cpp
    src/topic_discovery.cpp
    src/cdr_walker.cpp
    src/qos.cpp
    src/transport_config.cpp
    src/topic_names.cpp
    src/type_name.cpp
    src/participant.cpp
    src/node.cpp
    src/cyclone_sertype.cpp
    src/cyclonedds_backend.cpp
    src/fastdds_backend.cpp
  PUBLIC_DEPS ddslam_msgs ddslam_log ddslam_idl_sources ddslam_dds_profiles fastcdr
  PRIVATE_DEPS fastrtps CycloneDDS::ddsc)

if(BUILD_TESTING)
  ddslam_add_gtest(transport_in_process_test SOURCES test/in_process_test.cpp DEPS ddslam_transport LABELS unit)
endif()
