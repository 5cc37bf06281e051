cmake_minimum_required(VERSION 3.25)
# C is needed by FindMPI, which VTK's imported targets require (see docs/building.md).
project(roomslam VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(ROOMSLAM_BUILD_TESTS "Build the test suite" ON)

# Warnings for our own targets only; third-party headers are included as SYSTEM.
add_library(roomslam_warnings INTERFACE)
# GCC 12 reports false -Wstringop-overread/-Wrestrict positives inside Eigen and libstdc++.
target_compile_options(roomslam_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wno-deprecated-declarations
                       -Wno-stringop-overread -Wno-restrict)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)

# The layers of docs/architecture.md: an include that points upward fails the build.
add_custom_target(roomslam_layering ALL
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/scripts/check_layers.cmake
  COMMENT "Checking the layering (docs/architecture.md)"
  VERBATIM)

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(ui)
add_subdirectory(app)

if(ROOMSLAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
