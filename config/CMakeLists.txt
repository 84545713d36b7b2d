# The vendor discovery profiles are compiled into the transport library, so every binary finds them
# wherever it runs; the files stay the one source of truth (also usable by external DDS tools).
set(DDSLAM_DDS_PROFILES
  ${CMAKE_CURRENT_SOURCE_DIR}/dds/cyclonedds-localhost.xml
  ${CMAKE_CURRENT_SOURCE_DIR}/dds/cyclonedds-lan.xml
  ${CMAKE_CURRENT_SOURCE_DIR}/dds/fastdds.xml)
set(profiles_cpp ${CMAKE_CURRENT_BINARY_DIR}/dds_profiles.cpp)
add_custom_command(
  OUTPUT ${profiles_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${profiles_cpp} -DNAMESPACE=ddslam::embedded -DFUNCTION=DdsProfiles
          -DHEADER=transport/embedded_files.hpp "-DINPUTS=${DDSLAM_DDS_PROFILES}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${DDSLAM_DDS_PROFILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding the DDS profiles"
  VERBATIM)
add_library(ddslam_dds_profiles STATIC ${profiles_cpp})
target_include_directories(ddslam_dds_profiles PUBLIC ${PROJECT_SOURCE_DIR}/components/transport/include)
