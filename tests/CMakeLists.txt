find_package(GTest REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
include(GoogleTest)

# roomslam_add_test(NAME LABEL <label> SOURCES <files...> LIBS <targets...>)
function(roomslam_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main roomslam_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    ROOMSLAM_BINARY="$<TARGET_FILE:roomslam>"
    ROOMSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

roomslam_add_test(core_common_test LABEL core
  SOURCES core/pose2_test.cc core/random_test.cc core/atomic_file_test.cc core/object_class_test.cc
  LIBS roomslam::core)
roomslam_add_test(core_io_test LABEL core
  SOURCES core/world_test.cc core/text_io_test.cc core/sequence_test.cc core/map_json_test.cc
  LIBS roomslam::core ${OpenCV_LIBS})
find_package(Ceres 2.1 REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common sample_consensus)
roomslam_add_test(core_slam_test LABEL core
  SOURCES core/wall_line_test.cc core/residuals_test.cc core/association_test.cc
          core/rooms_test.cc core/room_graph_test.cc core/slam_options_test.cc
  LIBS roomslam::core Ceres::ceres)
roomslam_add_test(core_frontend_test LABEL core
  SOURCES core/front_end_test.cc core/yolo_detector_test.cc
  LIBS roomslam::core pcl_common)
target_include_directories(core_frontend_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
roomslam_add_test(slam_accuracy_test LABEL integration
  SOURCES integration/slam_accuracy_test.cc
  LIBS roomslam::core)
roomslam_add_test(core_sim_test LABEL core
  SOURCES core/raycaster_test.cc core/simulator_test.cc
  LIBS roomslam::core)
roomslam_add_test(core_eval_test LABEL core
  SOURCES core/trajectory_error_test.cc core/map_evaluation_test.cc core/g2o_export_test.cc
  LIBS roomslam::core Ceres::ceres)
roomslam_add_test(render_test LABEL render
  SOURCES render/floorplan_test.cc render/svg_test.cc render/scene_test.cc
          render/floorplan_baseline_test.cc
  LIBS roomslam::render)
roomslam_add_test(cli_test LABEL integration
  SOURCES integration/cli_test.cc
  LIBS roomslam::core ${OpenCV_LIBS})
add_dependencies(cli_test roomslam)

# Benchmarks (Google Benchmark): built with the tests, run by hand; see README "Measured".
find_package(benchmark REQUIRED)
add_executable(roomslam_benchmarks benchmarks/front_end_benchmark.cc)
target_link_libraries(roomslam_benchmarks PRIVATE roomslam::core benchmark::benchmark roomslam_warnings)

roomslam_add_test(ui_test LABEL ui
  SOURCES ui/viewer_test.cc
  LIBS roomslam::ui)
add_dependencies(ui_test roomslam)
