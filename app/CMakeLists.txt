# The roomslam executable: a thin main over core, render and ui.
add_executable(roomslam
  command_bag.cc
  command_calibrate.cc
  command_bench.cc
  command_config.cc
  command_eval.cc
  command_export.cc
  command_floorplan.cc
  command_run.cc
  command_simulate.cc
  command_view.cc
  flags.cc
  main.cc
  map_evaluation_report.cc
  map_exports.cc
  out_of_memory.cc
  run_job.cc)
target_link_libraries(roomslam PRIVATE roomslam::core roomslam::render roomslam::ui nlohmann_json::nlohmann_json
                      CLI11::CLI11 roomslam_warnings roomslam_malloc)
