# Examples of codes that link libsph. Built against an installed libsph:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(libsph_examples LANGUAGES CXX)
find_package(libsph 0.1 REQUIRED)
add_executable(dam_break dam_break.cpp)
target_link_libraries(dam_break PRIVATE sph::sph)
