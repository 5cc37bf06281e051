# roomslam_ui: the interactive viewer (window, keys, timeline, HUD). Depends on render.
find_package(VTK 9.1 REQUIRED COMPONENTS RenderingCore RenderingOpenGL2 InteractionStyle
  InteractionWidgets IOImage)
find_package(X11 REQUIRED)  # the viewer checks that its display answers before VTK opens it
add_library(roomslam_ui
  key_script.cc
  viewer.cc
  viewer_controller.cc
  viewer_inspector.cc
  viewer_panes.cc
  viewer_session.cc
  x_display.cc)
add_library(roomslam::ui ALIAS roomslam_ui)
set_target_properties(roomslam_ui PROPERTIES EXPORT_NAME ui)
target_link_libraries(roomslam_ui PUBLIC roomslam::render PRIVATE $<BUILD_INTERFACE:roomslam_warnings> ${VTK_LIBRARIES} X11::X11)
vtk_module_autoinit(TARGETS roomslam_ui MODULES ${VTK_LIBRARIES})
