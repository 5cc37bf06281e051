# roomslam_ui: the interactive viewer (windows, keys, timeline, HUD). Depends on render.
add_library(roomslam_ui viewer.cc)
add_library(roomslam::ui ALIAS roomslam_ui)
target_link_libraries(roomslam_ui PUBLIC roomslam::render PRIVATE roomslam_warnings)
