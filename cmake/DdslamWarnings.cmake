# Warning and sanitizer flags for the project's own targets (generated code is built without them).
function(ddslam_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Woverloaded-virtual -Wcast-align -Wno-missing-field-initializers)
endfunction()

# -g1 (line tables) after the build type's -g: a sanitizer report needs functions, files and lines,
# not variables. Measured on loop_closure.cpp: 18.9 s and a 3.8 MB object against 25.5 s and 12 MB.
# -O1 (after the build type's -O2, so it wins) halves the sanitizer build's compile time (measured on
# loop_closure.cpp with g++: 38 s at -O2, 21 s at -O1) at a small cost in the tests' run time.
# tools/setup.sh --sanitize builds with clang: the whole tree in 390 s on 2 cores, g++ 726 s.
if(DDSLAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g1 -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

# The fuzz build: every object is instrumented for libFuzzer's coverage and checked by ASan + UBSan;
# the fuzz programs link libFuzzer itself (tests/fuzz/CMakeLists.txt).
if(DDSLAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DDSLAM_FUZZ needs clang (CC=clang CXX=clang++; tools/fuzz.sh sets them)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -g1 -O1)
  add_link_options(-fsanitize=address,undefined)
endif()
