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
# Sanitizer and fuzzing builds (scripts/test.sh --sanitize, scripts/fuzz.sh), in build folders
# of their own. Debian's PCL and Ceres are not instrumented, and under AddressSanitizer Eigen
# stops assuming an aligned malloc, so memory Eigen allocates inside those libraries and frees in
# roomslam would be reported as heap-buffer-overflows: EIGEN_MALLOC_ALREADY_ALIGNED keeps one
# allocator on both sides.
set(ROOMSLAM_SANITIZE "" CACHE STRING "Sanitizers to build with: address (with undefined), thread, or empty")
option(ROOMSLAM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(ROOMSLAM_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
elseif(ROOMSLAM_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT ROOMSLAM_SANITIZE STREQUAL "")
  message(FATAL_ERROR "ROOMSLAM_SANITIZE is address, thread or empty, not '${ROOMSLAM_SANITIZE}'")
endif()
if(ROOMSLAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROOMSLAM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings for our own targets only; third-party headers are included as SYSTEM.
add_library(roomslam_warnings INTERFACE)
target_compile_options(roomslam_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wno-deprecated-declarations)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false -Wstringop-overread/-Wrestrict positives inside Eigen and libstdc++.
  target_compile_options(roomslam_warnings INTERFACE -Wno-stringop-overread -Wno-restrict)
endif()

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
