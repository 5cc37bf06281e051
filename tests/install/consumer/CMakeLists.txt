# A project of its own that uses an installed roomslam (tests/install/check_install.sh builds it
# against a temporary prefix): what `find_package(roomslam)` gives another C++ project.
cmake_minimum_required(VERSION 3.25)
project(roomslam_consumer LANGUAGES CXX)  # the render component enables C, which VTK needs
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(roomslam 0.1 REQUIRED COMPONENTS render)

add_executable(map_a_floor map_a_floor.cc)
target_link_libraries(map_a_floor PRIVATE roomslam::core)

add_executable(draw_a_floor draw_a_floor.cc)
target_link_libraries(draw_a_floor PRIVATE roomslam::render)
