cmake_minimum_required(VERSION 3.25)
# C is needed by FindMPI, which VTK's imported targets require (the README says so of the
# `render` component, which enables C in a consumer's project for the same reason).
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

# The programs' allocator (the roomslam program and the benchmarks link roomslam_malloc):
# glibc's malloc slows the back-end as a long run's heap grows (a 500-room floor's optimisations
# took longer per iteration in its last tenth than in its first, with graphs of the same size);
# tcmalloc's per-size free lists do not, and every stage of a run is faster with it (README,
# Speed). Not with the sanitizers, which bring their own malloc, nor in fuzzing builds.
set(ROOMSLAM_MALLOC "tcmalloc" CACHE STRING "The programs' allocator: tcmalloc, jemalloc or system")
add_library(roomslam_malloc INTERFACE)
if(ROOMSLAM_SANITIZE STREQUAL "" AND NOT ROOMSLAM_FUZZ AND NOT ROOMSLAM_MALLOC STREQUAL "system")
  if(ROOMSLAM_MALLOC STREQUAL "tcmalloc")
    find_library(ROOMSLAM_TCMALLOC_LIBRARY NAMES tcmalloc_minimal REQUIRED)
    target_link_libraries(roomslam_malloc INTERFACE ${ROOMSLAM_TCMALLOC_LIBRARY})
  elseif(ROOMSLAM_MALLOC STREQUAL "jemalloc")
    find_library(ROOMSLAM_JEMALLOC_LIBRARY NAMES jemalloc REQUIRED)
    target_link_libraries(roomslam_malloc INTERFACE ${ROOMSLAM_JEMALLOC_LIBRARY})
  else()
    message(FATAL_ERROR "ROOMSLAM_MALLOC is tcmalloc, jemalloc or system, not '${ROOMSLAM_MALLOC}'")
  endif()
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

include(GNUInstallDirs)
add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(ui)
add_subdirectory(app)

# Installation (`cmake --install build --prefix P`): the program in P/bin; the layers' static
# libraries in P/lib and their public headers (no internal/ folder) under P/include/roomslam/,
# as the sources include them ("core/pipeline/run.h"); a CMake package, `find_package(roomslam)`,
# with roomslam::core (every core layer) and, as component `render`, roomslam::render and
# roomslam::ui, which alone need VTK; the bundled assets under P/share/roomslam/, the README and
# docs under P/share/doc/roomslam/. The libraries are static: a consumer links their private
# dependencies too (Ceres, PCL, OpenCV, bzip2 and lz4), which the package finds for it.
set(ROOMSLAM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/roomslam)
get_property(roomslam_core_targets GLOBAL PROPERTY ROOMSLAM_CORE_TARGETS)
install(TARGETS ${roomslam_core_targets} EXPORT roomslamCoreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS roomslam_render roomslam_ui EXPORT roomslamRenderTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS roomslam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(layer core render ui)
  install(DIRECTORY ${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/roomslam/${layer}
          FILES_MATCHING PATTERN "*.h" PATTERN "internal" EXCLUDE PATTERN "rosbag" EXCLUDE)
endforeach()
install(EXPORT roomslamCoreTargets NAMESPACE roomslam:: DESTINATION ${ROOMSLAM_CMAKE_DIR})
install(EXPORT roomslamRenderTargets NAMESPACE roomslam:: DESTINATION ${ROOMSLAM_CMAKE_DIR})
install(DIRECTORY assets/worlds assets/config assets/classes DESTINATION ${CMAKE_INSTALL_DATADIR}/roomslam)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
include(CMakePackageConfigHelpers)
# The package's dependencies, as the build found them (core/CMakeLists.txt, render/CMakeLists.txt).
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/roomslamConfig.cmake @ONLY CONTENT [=[
# roomslam @PROJECT_VERSION@: find_package(roomslam [COMPONENTS render]) gives roomslam::core
# (and with `render`, roomslam::render and roomslam::ui, which need VTK).
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.4 NO_MODULE)
find_dependency(Threads)
find_dependency(nlohmann_json 3)
find_dependency(OpenCV 4 COMPONENTS core imgcodecs imgproc dnn)
find_dependency(Ceres 2.1)
find_dependency(PCL 1.13 COMPONENTS common sample_consensus)
find_dependency(BZip2)
include(${CMAKE_CURRENT_LIST_DIR}/roomslamCoreTargets.cmake)
set(roomslam_core_FOUND TRUE)
foreach(component IN LISTS roomslam_FIND_COMPONENTS)
  if(component STREQUAL "render")
    # Debian's VTK targets name MPI::MPI_C, which FindMPI looks for only with C enabled.
    get_property(roomslam_languages GLOBAL PROPERTY ENABLED_LANGUAGES)
    if(NOT "C" IN_LIST roomslam_languages)
      enable_language(C)
    endif()
    find_package(MPI QUIET COMPONENTS C)
    find_dependency(VTK 9.1 COMPONENTS CommonCore CommonDataModel CommonColor RenderingCore RenderingOpenGL2
      RenderingFreeType RenderingContext2D RenderingContextOpenGL2 IOImage InteractionStyle InteractionWidgets
      FiltersSources IOMovie IOOggTheora)
    find_dependency(OpenGL COMPONENTS EGL)
    find_dependency(GLEW)
    include(${CMAKE_CURRENT_LIST_DIR}/roomslamRenderTargets.cmake)
    set(roomslam_render_FOUND TRUE)
  elseif(NOT component STREQUAL "core")
    set(roomslam_${component}_FOUND FALSE)
    set(roomslam_NOT_FOUND_MESSAGE "roomslam has the components core and render, not '${component}'")
  endif()
endforeach()
check_required_components(roomslam)
]=])
write_basic_package_version_file(${PROJECT_BINARY_DIR}/roomslamConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/roomslamConfig.cmake ${PROJECT_BINARY_DIR}/roomslamConfigVersion.cmake
        DESTINATION ${ROOMSLAM_CMAKE_DIR})

# A Debian package: `cpack -G DEB` in the build folder (after the build). Its run-time
# dependencies come from dpkg-shlibdeps, plus Mesa's EGL and drivers, which VTK's offscreen
# rendering loads at run time; building against the package needs the -dev packages it suggests.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME roomslam)
set(CPACK_PACKAGE_VENDOR "roomslam")
set(CPACK_PACKAGE_CONTACT "roomslam developers <roomslam@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Semantic floor plans for indoor robots: RoomSLAM with objects, walls and rooms")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev, libceres-dev, libpcl-dev, libopencv-dev, libvtk9-dev, nlohmann-json3-dev, libbz2-dev, liblz4-dev")
include(CPack)

if(ROOMSLAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
