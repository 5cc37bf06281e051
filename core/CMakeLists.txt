# The core: the SLAM method, the simulator, file formats, in layers. Eigen in public headers
# only; OpenCV, PCL and Ceres stay inside .cc files. No VTK.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs imgproc dnn)
find_package(Ceres 2.1 REQUIRED)
# Only the PCL parts without VTK (docs/headless.md): pcl_io would drag in VTK and Qt.
find_package(PCL 1.13 REQUIRED COMPONENTS common sample_consensus)

# The text assets, compiled in so that the executable works from any folder.
set(ROOMSLAM_ASSET_FILES
    classes/coco.names
    config/default.json
    worlds/corridor40.json
    worlds/demo.json
    worlds/diagonal_hall.json
    worlds/hall.json
    worlds/home.json
    worlds/l_shape.json
    worlds/open_plan.json
    worlds/ring.json
    worlds/room_in_room.json
    worlds/small_rooms.json
    worlds/studio.json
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

# One library per layer, each linking only the layers below it (docs/architecture.md; the
# layering check, scripts/check_layers.cmake, fails the build on an include that points upward).
function(roomslam_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LAYERS;PRIVATE" ${ARGN})
  add_library(roomslam_${name} STATIC ${ARG_SOURCES})
  add_library(roomslam::${name} ALIAS roomslam_${name})
  set_target_properties(roomslam_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(roomslam_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/roomslam>)
  target_link_libraries(roomslam_${name} PUBLIC Eigen3::Eigen ${ARG_LAYERS}
                        PRIVATE $<BUILD_INTERFACE:roomslam_warnings> ${ARG_PRIVATE})
  set_property(GLOBAL APPEND PROPERTY ROOMSLAM_CORE_TARGETS roomslam_${name})
endfunction()

roomslam_layer(common
  SOURCES common/assets.cc common/atomic_file.cc common/error.cc common/file_roles.cc common/input_file.cc common/interrupt.cc common/object_class.cc
          common/output_lock.cc common/polygon.cc common/pose2.cc
          common/progress.cc common/random.cc ${bundled_assets_cc})
roomslam_layer(types
  SOURCES types/wall_line.cc
  LAYERS roomslam::common)
# ROS1 bags are read and written by core/io/rosbag (from the format's specification); only the
# md5 sums and definitions of the message types come from Debian's ROS1 message headers, which do
# not compile as C++20 (std::allocator<void>::rebind): the one file that includes them is a C++17
# library of its own behind a header of standard types (core/io/rosbag/ros_schemas.h).
find_path(TF2_MSGS_INCLUDE_DIR tf2_msgs/TFMessage.h)
find_path(NAV_MSGS_INCLUDE_DIR nav_msgs/Odometry.h)
if(NOT TF2_MSGS_INCLUDE_DIR OR NOT NAV_MSGS_INCLUDE_DIR)
  message(FATAL_ERROR "ROS1 message headers not found: install libsensor-msgs-dev libnav-msgs-dev "
                      "libgeometry-msgs-dev libtf2-msgs-dev (scripts/setup.sh does)")
endif()
add_library(roomslam_rosbag_schemas STATIC io/rosbag/ros_schemas.cc)
set_target_properties(roomslam_rosbag_schemas PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                      EXPORT_NAME rosbag_schemas)
target_include_directories(roomslam_rosbag_schemas PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(roomslam_rosbag_schemas PRIVATE $<BUILD_INTERFACE:roomslam_warnings>)
set_property(GLOBAL APPEND PROPERTY ROOMSLAM_CORE_TARGETS roomslam_rosbag_schemas)
find_package(BZip2 REQUIRED)
find_library(LZ4_LIBRARY lz4)
find_path(LZ4_INCLUDE_DIR lz4frame.h)
if(NOT LZ4_LIBRARY OR NOT LZ4_INCLUDE_DIR)
  message(FATAL_ERROR "liblz4 not found: install liblz4-dev (scripts/setup.sh does)")
endif()

roomslam_layer(io
  SOURCES io/bag.cc io/bag_export.cc io/bag_frames.cc io/bag_values.cc io/detections_file.cc io/image_io.cc
          io/json_util.cc io/rosbag/bag_format.cc io/rosbag/bag_reader.cc io/rosbag/bag_writer.cc
          io/rosbag/ros_messages.cc
          io/map_export.cc io/run_history.cc
          io/map_json.cc io/sensor.cc io/sequence.cc io/text_table.cc io/tum_trajectory.cc io/world.cc
  LAYERS roomslam::types roomslam::common nlohmann_json::nlohmann_json
  PRIVATE ${OpenCV_LIBS} roomslam_rosbag_schemas BZip2::BZip2 ${LZ4_LIBRARY} Threads::Threads)
target_include_directories(roomslam_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${LZ4_INCLUDE_DIR})
roomslam_layer(sim
  SOURCES sim/profile.cc sim/raycaster.cc sim/robot_path.cc sim/sensor_models.cc sim/simulator.cc
          sim/world_generator.cc
  LAYERS roomslam::io roomslam::types roomslam::common)
roomslam_layer(eval
  SOURCES eval/map_evaluation.cc eval/room_scores.cc eval/trajectory_error.cc
  LAYERS roomslam::io roomslam::types roomslam::common)
roomslam_layer(frontend
  SOURCES frontend/cloud_accumulator.cc frontend/cloud_builder.cc frontend/depth_cloud.cc frontend/front_end.cc
          frontend/floor_calibration.cc frontend/object_measurement.cc frontend/wall_detector.cc
          frontend/yolo_detector.cc
  LAYERS roomslam::io roomslam::types roomslam::common
  PRIVATE ${OpenCV_LIBS} pcl_common pcl_sample_consensus)
target_include_directories(roomslam_frontend SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})
roomslam_layer(slam
  SOURCES slam/background_solver.cc slam/data_association.cc slam/estimator.cc slam/g2o_export.cc
          slam/graph_fit.cc slam/heading_gate.cc slam/loop_closure.cc slam/room_graph.cc slam/room_slam.cc
          slam/room_slam_association.cc
          slam/rooms.cc slam/slam_map.cc slam/slam_map_retirement.cc slam/slam_options.cc
  LAYERS roomslam::frontend roomslam::io roomslam::types roomslam::common
  PRIVATE Ceres::ceres Threads::Threads)
roomslam_layer(pipeline
  SOURCES pipeline/frame_reader.cc pipeline/map_cloud.cc pipeline/run.cc pipeline/stage_profile.cc
  LAYERS roomslam::slam roomslam::io roomslam::types roomslam::common
  PRIVATE Threads::Threads)

# All of the core, for the programs and tests that use several layers.
add_library(roomslam_core INTERFACE)
add_library(roomslam::core ALIAS roomslam_core)
set_target_properties(roomslam_core PROPERTIES EXPORT_NAME core)
set_property(GLOBAL APPEND PROPERTY ROOMSLAM_CORE_TARGETS roomslam_core)
target_link_libraries(roomslam_core INTERFACE roomslam::pipeline roomslam::slam roomslam::frontend
                      roomslam::eval roomslam::sim roomslam::io roomslam::types roomslam::common)
