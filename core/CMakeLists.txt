# roomslam_core: the SLAM method, the simulator, file formats. Eigen in public headers only;
# OpenCV, PCL and Ceres stay inside .cc files. No VTK.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs imgproc dnn)
find_package(Ceres 2.1 REQUIRED)
# Only the PCL parts without VTK (docs/headless.md): pcl_io would drag in VTK and Qt.
find_package(PCL 1.13 REQUIRED COMPONENTS common sample_consensus)

# The text assets, compiled in so that the executable works from any folder.
set(ROOMSLAM_ASSET_FILES
    classes/coco.names
    config/default.json
    worlds/demo.json
    worlds/hall.json
    worlds/l_shape.json
    worlds/ring.json
    worlds/small_rooms.json
    worlds/suite.json
    worlds/t_junction.json)
list(TRANSFORM ROOMSLAM_ASSET_FILES PREPEND ${PROJECT_SOURCE_DIR}/assets/ OUTPUT_VARIABLE asset_paths)
set(bundled_assets_cc ${CMAKE_CURRENT_BINARY_DIR}/bundled_assets.cc)
string(REPLACE ";" "|" asset_list "${ROOMSLAM_ASSET_FILES}")  # ';' would split the argument
add_custom_command(
  OUTPUT ${bundled_assets_cc}
  COMMAND ${CMAKE_COMMAND} -DASSET_ROOT=${PROJECT_SOURCE_DIR}/assets
          -DASSETS=${asset_list} -DOUTPUT=${bundled_assets_cc}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/common/embed_assets.cmake
  DEPENDS ${asset_paths} ${CMAKE_CURRENT_SOURCE_DIR}/common/embed_assets.cmake
  COMMENT "Embedding assets/"
  VERBATIM)

add_library(roomslam_core
  common/assets.cc
  common/atomic_file.cc
  common/error.cc
  common/object_class.cc
  common/pose2.cc
  common/progress.cc
  common/random.cc
  eval/map_evaluation.cc
  eval/trajectory_error.cc
  frontend/cloud_accumulator.cc
  frontend/cloud_builder.cc
  frontend/depth_cloud.cc
  frontend/front_end.cc
  frontend/object_measurement.cc
  frontend/wall_detector.cc
  frontend/yolo_detector.cc
  io/detections_file.cc
  io/g2o_export.cc
  io/image_io.cc
  io/json_util.cc
  io/map_json.cc
  io/sensor.cc
  io/sequence.cc
  io/text_table.cc
  io/tum_trajectory.cc
  io/world.cc
  pipeline/estimator.cc
  pipeline/run.cc
  sim/raycaster.cc
  sim/robot_path.cc
  sim/simulator.cc
  sim/world_generator.cc
  slam/data_association.cc
  slam/room_graph.cc
  slam/room_slam.cc
  slam/rooms.cc
  slam/slam_map.cc
  slam/slam_options.cc
  slam/wall_line.cc
  ${bundled_assets_cc})
add_library(roomslam::core ALIAS roomslam_core)
target_include_directories(roomslam_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(roomslam_core
  PUBLIC Eigen3::Eigen
  PRIVATE roomslam_warnings nlohmann_json::nlohmann_json ${OpenCV_LIBS} Ceres::ceres
          pcl_common pcl_sample_consensus Threads::Threads)
target_include_directories(roomslam_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})
