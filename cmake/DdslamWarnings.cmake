# Warning and sanitizer flags for the project's own targets (generated code is built without them).
function(ddslam_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Woverloaded-virtual -Wcast-align -Wno-missing-field-initializers)
endfunction()

if(DDSLAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The fuzz build: every object is instrumented for libFuzzer's coverage and checked by ASan + UBSan;
# the fuzz programs link libFuzzer itself (tests/fuzz/CMakeLists.txt).
if(DDSLAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DDSLAM_FUZZ needs clang (CC=clang CXX=clang++; tools/fuzz.sh sets them)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()
