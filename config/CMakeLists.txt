# The vendor discovery profiles are compiled into the transport library, so every binary finds them
# wherever it runs; the files stay the one source of truth (also usable by external DDS tools).
set(DDSLAM_DDS_PROFILES
  ${CMAKE_CURRENT_SOURCE_DIR}/dds/cyclonedds-localhost.xml
  ${CMAKE_CURRENT_SOURCE_DIR}/dds/cyclonedds-lan.xml
  ${CMAKE_CURRENT_SOURCE_DIR}/dds/fastdds.xml)
ddslam_add_embedded_files(ddslam_dds_profiles DdsProfiles ${DDSLAM_DDS_PROFILES})
