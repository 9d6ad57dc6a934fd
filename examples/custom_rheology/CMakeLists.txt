# An out-of-tree wcmps plugin: configure it against an installed wcmps,
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/wcmps/prefix && cmake --build build
# which builds build/libcross_rheology.so and its manifest (README.md).
cmake_minimum_required(VERSION 3.25)
project(cross_rheology LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(wcmps 0.1 REQUIRED)
wcmps_add_plugin(cross_rheology SOURCES cross.cpp)
