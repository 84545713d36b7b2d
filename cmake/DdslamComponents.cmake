# ddslam_add_library(NAME SOURCES ... [INCLUDE_DIR dir] [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
#   A component library: INCLUDE_DIR (default include/) is public, warnings on. A process's
#   configuration reader shared with an offline tool uses INCLUDE_DIR node.
function(ddslam_add_library name)
  cmake_parse_arguments(ARG "" "INCLUDE_DIR" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT ARG_INCLUDE_DIR)
    set(ARG_INCLUDE_DIR include)
  endif()
  add_library(${name} STATIC ${ARG_SOURCES})
  # The headers' directory in the tree; an installed library's are under include/ (DdslamInstall.cmake).
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${ARG_INCLUDE_DIR}>
                                            $<INSTALL_INTERFACE:include>)
  set_target_properties(${name} PROPERTIES DDSLAM_HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_INCLUDE_DIR}
                                           UNITY_BUILD ${DDSLAM_UNITY_BUILD})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  ddslam_set_warnings(${name})
endfunction()

# ddslam_add_executable(NAME SOURCES ... DEPS ...): a process or tool in build/bin.
function(ddslam_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${DDSLAM_UNITY_BUILD})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  ddslam_set_warnings(${name})
endfunction()

# ddslam_add_gtest(NAME SOURCES ... DEPS ... [LABELS ...] [SERIAL] [HEAVY] [SERIAL_TESTS filter]): a
# GoogleTest program, each TEST a ctest case. SERIAL: its cases run alone (they measure the network
# or a pace, which other cases' load would shape); SERIAL_TESTS: only the cases matching the gtest
# filter do (load-sensitive ones, e.g. "no loss at 40 Hz best effort"); HEAVY: whole end-to-end runs,
# whose results do not depend on the load but whose load would starve timing-sensitive cases: label
# `heavy`, which tools/test.sh runs nproc at a time in a round of their own (plain `ctest -j` runs
# them beside the rest); NETNS: each case runs in a network namespace of its own
# (tests/support/in_netns.sh; exit 77 = skipped where namespaces are not permitted).
function(ddslam_add_gtest name)
  cmake_parse_arguments(ARG "SERIAL;HEAVY;NETNS" "TIMEOUT;SERIAL_TESTS" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  ddslam_set_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  set(environment "DDSLAM_BIN_DIR=${PROJECT_BINARY_DIR}/bin;DDSLAM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(ARG_NETNS)
    # NETNS: every test case runs in a network namespace of its own (tests/support/in_netns.sh), where
    # the product's default discovery (lan: multicast) reaches only the namespace's loopback.
    set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR ${PROJECT_SOURCE_DIR}/tests/support/in_netns.sh)
  else()
    # Elsewhere the tests isolate themselves: every process they start, and every ddslam verb, on the
    # loopback-only profile (the environment variable overrides config layers; --set still wins).
    list(APPEND environment "DDSLAM_DDS_DISCOVERY=localhost")
  endif()
  set(properties LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT} SKIP_RETURN_CODE 77)
  if(ARG_SERIAL_TESTS)
    gtest_discover_tests(${name} TEST_FILTER "-${ARG_SERIAL_TESTS}" TEST_LIST ${name}_cases
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES ${properties} RUN_SERIAL ${ARG_SERIAL} DISCOVERY_TIMEOUT 30)
    gtest_discover_tests(${name} TEST_FILTER "${ARG_SERIAL_TESTS}" TEST_LIST ${name}_serial_cases
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES ${properties} RUN_SERIAL TRUE DISCOVERY_TIMEOUT 30)
  else()
    gtest_discover_tests(${name} TEST_LIST ${name}_cases
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES ${properties} RUN_SERIAL ${ARG_SERIAL} DISCOVERY_TIMEOUT 30)
  endif()
  # The environment goes on the discovered cases from an include file ctest reads after theirs:
  # gtest_discover_tests would spread a list-valued property over the property/value pairs after it.
  # The cases that run alone also take the label `serial`: tools/test.sh runs every other case first,
  # nproc at a time, then the heavy ones nproc at a time, then these one by one, so that no core
  # waits for a serial case's turn.
  set(round_labels "")
  set(serial_lists ${name}_serial_cases)
  if(ARG_SERIAL)
    list(APPEND serial_lists ${name}_cases)
  elseif(ARG_HEAVY)
    set(heavy_lists ${name}_cases)
  endif()
  foreach(round serial heavy)
    foreach(list ${${round}_lists})
      string(APPEND round_labels "if(${list})\n  set_tests_properties(\${${list}} PROPERTIES LABELS \"${ARG_LABELS};${round}\")\nendif()\n")
    endforeach()
  endforeach()
  set(environment_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_environment.cmake)
  file(GENERATE OUTPUT ${environment_file}
       CONTENT "foreach(list ${name}_cases ${name}_serial_cases)\n  if(\${list})\n    set_tests_properties(\${\${list}} PROPERTIES ENVIRONMENT \"${environment}\")\n  endif()\nendforeach()\n${round_labels}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${environment_file})
endfunction()

# ddslam_add_embedded_files(TARGET FUNCTION FILES ...): a static library defining
# `ddslam::embedded::FUNCTION()` (declared in transport/embedded_files.hpp) with each file's name and text.
function(ddslam_add_embedded_files target function)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/${target}.cpp)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${output} -DNAMESPACE=ddslam::embedded -DFUNCTION=${function}
            -DHEADER=transport/embedded_files.hpp "-DINPUTS=${ARGN}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
    DEPENDS ${ARGN} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
    COMMENT "Embedding ${function}"
    VERBATIM)
  add_library(${target} STATIC ${output})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/components/transport/include)
endfunction()
