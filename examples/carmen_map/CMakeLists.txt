# A program outside the tree that maps a CARMEN log through the installed ddslam package:
#   cmake -S examples/carmen_map -B build-example -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build build-example
cmake_minimum_required(VERSION 3.22)
project(carmen_map LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ddslam REQUIRED)
add_executable(carmen_map main.cpp)
target_link_libraries(carmen_map PRIVATE ddslam::tinyslam ddslam::datasets ddslam::eval)
