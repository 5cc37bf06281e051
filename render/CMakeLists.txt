# roomslam_render: core snapshots -> VTK scenes, headless PNG, floor plan PNG/SVG.
# No VTK type appears in its public headers.
find_package(MPI COMPONENTS C)  # VTK's imported targets name MPI::MPI_C (docs/headless.md)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor RenderingCore RenderingOpenGL2 RenderingFreeType
  RenderingContext2D RenderingContextOpenGL2 IOImage InteractionStyle InteractionWidgets
  FiltersSources IOMovie IOOggTheora)
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(GLEW REQUIRED)

add_library(roomslam_render
  drawing_svg.cc
  drawing_vtk.cc
  floorplan.cc
  scene.cc
  scene_recorder.cc
  trajectory_plot.cc
  internal/offscreen_window.cc
  internal/scene_labels.cc)
add_library(roomslam::render ALIAS roomslam_render)
set_target_properties(roomslam_render PROPERTIES EXPORT_NAME render)
target_link_libraries(roomslam_render
  PUBLIC roomslam::core
  PRIVATE $<BUILD_INTERFACE:roomslam_warnings> ${VTK_LIBRARIES} OpenGL::EGL GLEW::GLEW)
vtk_module_autoinit(TARGETS roomslam_render MODULES ${VTK_LIBRARIES})
