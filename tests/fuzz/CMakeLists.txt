# One libFuzzer executable per parser; scripts/fuzz.sh builds and runs them.
set(fuzz_targets frame_list trajectory detections sequence_json world config map_json map_outputs image bag
    bag_messages)
foreach(target ${fuzz_targets})
  add_executable(fuzz_${target} fuzz_${target}.cc)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${target} PRIVATE roomslam::core roomslam_warnings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_map_outputs PRIVATE roomslam::render)  # the floor plan's drawing and SVG
list(TRANSFORM fuzz_targets PREPEND fuzz_)
add_custom_target(roomslam_fuzzers DEPENDS ${fuzz_targets})
