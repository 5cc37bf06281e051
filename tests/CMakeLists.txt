find_package(GTest REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
include(GoogleTest)

# roomslam_add_test(NAME LABEL <label> [COST <n>] SOURCES <files...> LIBS <targets...>)
# COST: CTest starts the costliest tests first, so that on a fresh clone (no timings recorded
# yet) the long accuracy tests do not start last and leave a core idle at the end.
function(roomslam_add_test name)
  cmake_parse_arguments(ARG "" "LABEL;COST" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main roomslam_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    ROOMSLAM_BINARY="$<TARGET_FILE:roomslam>"
    ROOMSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} COST ${ARG_COST} DISCOVERY_TIMEOUT 60)
endfunction()

roomslam_add_test(core_common_test LABEL core
  SOURCES core/common/pose2_test.cc core/common/random_test.cc core/common/atomic_file_test.cc
          core/common/object_class_test.cc core/common/polygon_test.cc
  LIBS roomslam::common)
roomslam_add_test(core_types_test LABEL core
  SOURCES core/types/wall_line_test.cc
  LIBS roomslam::types)
# ROS's own bag library, the tests' reference for roomslam's reader and writer (a C++17 library
# of its own: ROS1's headers do not compile as C++20). Its CMake package needs ROS 2's ament
# Python modules, so the parts are found directly; rosbag/bag.h includes Debian's ROS 2
# pluginlib, whose headers sit one folder deeper each.
set(rosbag_include_dirs "")
foreach(dir pluginlib class_loader rcutils rcpputils ament_index_cpp)
  list(APPEND rosbag_include_dirs /usr/include/${dir})
endforeach()
find_path(ROSBAG_INCLUDE_DIR rosbag/bag.h)
set(rosbag_libraries "")
foreach(lib rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
  find_library(ROSBAG_${lib}_LIBRARY ${lib})
  if(NOT ROSBAG_${lib}_LIBRARY)
    message(FATAL_ERROR "lib${lib} not found: install librosbag-storage-dev (scripts/setup.sh does)")
  endif()
  list(APPEND rosbag_libraries ${ROSBAG_${lib}_LIBRARY})
endforeach()
if(NOT ROSBAG_INCLUDE_DIR)
  message(FATAL_ERROR "rosbag/bag.h not found: install librosbag-storage-dev (scripts/setup.sh does)")
endif()
add_library(roomslam_reference_bag STATIC tools/reference_bag.cc)
set_target_properties(roomslam_reference_bag PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(roomslam_reference_bag PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(roomslam_reference_bag SYSTEM PRIVATE ${rosbag_include_dirs})
target_link_libraries(roomslam_reference_bag PRIVATE ${rosbag_libraries} roomslam_warnings)

# The sequence tests write their sequences with the simulator; the bag tests map them too.
roomslam_add_test(core_io_test LABEL core
  SOURCES core/io/world_test.cc core/io/text_io_test.cc core/io/sequence_test.cc core/io/map_json_test.cc
          core/io/map_export_test.cc core/io/run_history_test.cc core/io/bag_test.cc
          core/io/rosbag/ros_messages_test.cc core/io/rosbag/bag_reader_test.cc
  LIBS roomslam::core roomslam_reference_bag ${OpenCV_LIBS})
find_package(Ceres 2.1 REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common sample_consensus)
roomslam_add_test(core_slam_test LABEL core
  SOURCES core/slam/residuals_test.cc core/slam/association_test.cc core/slam/rooms_test.cc
          core/slam/room_graph_test.cc core/slam/graph_fit_test.cc core/slam/slam_map_test.cc core/slam/slam_options_test.cc core/slam/g2o_export_test.cc
          core/slam/room_slam_test.cc core/slam/room_leaving_test.cc core/slam/heading_gate_test.cc
  LIBS roomslam::core Ceres::ceres)
roomslam_add_test(core_frontend_test LABEL core
  SOURCES core/frontend/floor_calibration_test.cc core/frontend/front_end_test.cc core/frontend/yolo_detector_test.cc
          core/frontend/wall_accuracy_test.cc
  LIBS roomslam::core pcl_common)
target_include_directories(core_frontend_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
roomslam_add_test(slam_accuracy_test LABEL integration COST 100
  SOURCES integration/slam_accuracy_test.cc
  LIBS roomslam::core)
roomslam_add_test(real_floor_test LABEL integration COST 60
  SOURCES integration/real_floor_test.cc
  LIBS roomslam::core)
roomslam_add_test(profile_accuracy_test LABEL integration COST 100
  SOURCES integration/profile_accuracy_test.cc
  LIBS roomslam::core)
roomslam_add_test(core_pipeline_test LABEL core
  SOURCES core/pipeline/frame_reader_test.cc
  LIBS roomslam::core ${OpenCV_LIBS})
roomslam_add_test(core_sim_test LABEL core
  SOURCES core/sim/raycaster_test.cc core/sim/sensor_models_test.cc core/sim/simulator_test.cc
          core/sim/world_generator_test.cc
  LIBS roomslam::sim)
roomslam_add_test(core_eval_test LABEL core
  SOURCES core/eval/trajectory_error_test.cc core/eval/map_evaluation_test.cc core/eval/room_scores_test.cc
  LIBS roomslam::core)
roomslam_add_test(render_test LABEL render
  SOURCES render/floorplan_test.cc render/svg_test.cc render/scene_test.cc render/line_chart_test.cc
          render/floorplan_baseline_test.cc
  LIBS roomslam::render)
roomslam_add_test(cli_test LABEL integration
  SOURCES integration/cli_test.cc
  LIBS roomslam::core ${OpenCV_LIBS})
add_dependencies(cli_test roomslam)
# The list of bad inputs and faults, one test each.
roomslam_add_test(bad_input_test LABEL integration
  SOURCES integration/bad_input_test.cc integration/bag_input_cases.cc integration/input_limit_cases.cc
          integration/output_path_cases.cc
  LIBS ${OpenCV_LIBS})
add_dependencies(bad_input_test roomslam)
# The exports, read back with PCL's io (which links VTK, so only this test uses it).
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
roomslam_add_test(export_test LABEL integration
  SOURCES integration/export_test.cc
  LIBS roomslam::core pcl_common pcl_io)
target_include_directories(export_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
add_dependencies(export_test roomslam)
# Signals, a second process on one output, a killed run.
roomslam_add_test(fault_test LABEL integration
  SOURCES integration/fault_test.cc
  LIBS roomslam::core)
add_dependencies(fault_test roomslam)
# simulate --bag and demo interrupted while they write their sets; the display; the address space.
roomslam_add_test(set_fault_test LABEL integration
  SOURCES integration/set_fault_test.cc)
add_dependencies(set_fault_test roomslam)

# The layering check on the tree, and on a fixture with an upward include and a use of another
# layer's internals, which it must report.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/scripts/check_layers.cmake)
add_test(NAME layering_reports_upward_includes
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/upward_include
          -DTABLE=${PROJECT_SOURCE_DIR}/docs/architecture.md -P ${PROJECT_SOURCE_DIR}/scripts/check_layers.cmake)
set_tests_properties(layering layering_reports_upward_includes PROPERTIES LABELS core)
set_tests_properties(layering_reports_upward_includes PROPERTIES
  PASS_REGULAR_EXPRESSION "upward.h includes \"core/slam/room_slam.h\".*uses_internal.cc includes .*layering: 2 violations")

# Benchmarks (Google Benchmark): built with the tests, run by hand; see README "Measured".
find_package(benchmark REQUIRED)
add_executable(roomslam_benchmarks benchmarks/front_end_benchmark.cc)
target_link_libraries(roomslam_benchmarks PRIVATE roomslam::core benchmark::benchmark roomslam_warnings
                      roomslam_malloc)
# The plain-VTK floor for the viewer's redraw rate (scripts/viewer_speed.sh).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore RenderingCore RenderingOpenGL2 InteractionStyle)
add_executable(vtk_points_floor benchmarks/vtk_points_floor.cc)
target_link_libraries(vtk_points_floor PRIVATE ${VTK_LIBRARIES} roomslam_warnings)
vtk_module_autoinit(TARGETS vtk_points_floor MODULES ${VTK_LIBRARIES})

roomslam_add_test(ui_test LABEL ui
  SOURCES ui/viewer_test.cc
  LIBS roomslam::ui)
add_dependencies(ui_test roomslam)

# libFuzzer targets, one per parser (scripts/fuzz.sh runs them on the seed corpora in fuzz/corpus).
if(ROOMSLAM_FUZZ)
  add_subdirectory(fuzz)
endif()

# Installation: `cmake --install` into a temporary prefix, a consumer project built against it
# with find_package(roomslam), and the installed program's demo run from outside the trees.
add_test(NAME install_and_consume
  COMMAND ${PROJECT_SOURCE_DIR}/tests/install/check_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_and_consume PROPERTIES LABELS install COST 50 TIMEOUT 1200)
