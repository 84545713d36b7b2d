# `cmake --install BUILD [--prefix P]`: the cores as an exported CMake package, usable with no DDS:
#   find_package(ddslam REQUIRED)  ->  ddslam::tinyslam, ddslam::fastslam, ddslam::datasets, ...
# Static libraries, so a library's private dependencies are exported with it (datasets reads its
# logs through config and odometry).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(DDSLAM_EXPORTED_LIBRARIES grid keys config odometry datasets posegraph tinyslam fastslam eval)
foreach(name ${DDSLAM_EXPORTED_LIBRARIES})
  set_target_properties(ddslam_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ddslam_${name} EXPORT ddslamTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  get_target_property(headers ddslam_${name} DDSLAM_HEADERS)
  if(name STREQUAL "config")
    # common's include directory holds the log and checkpoint headers too, whose libraries are not
    # exported: only config's.
    install(FILES ${headers}/common/config.hpp ${headers}/common/key_loader.hpp
            DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/common)
  else()
    install(DIRECTORY ${headers}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()

set(DDSLAM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ddslam)
install(EXPORT ddslamTargets NAMESPACE ddslam:: DESTINATION ${DDSLAM_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ddslamConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/ddslamConfig.cmake INSTALL_DESTINATION ${DDSLAM_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ddslamConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ddslamConfig.cmake ${PROJECT_BINARY_DIR}/ddslamConfigVersion.cmake
        DESTINATION ${DDSLAM_CMAKE_DIR})
