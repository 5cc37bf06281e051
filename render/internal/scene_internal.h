#pragma once

// Private to render/: the VTK side of SceneRenderer.

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkProp.h>
#include <memory>
#include <vector>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "render/scene.h"

namespace roomslam {

struct SceneRenderer::Internal {
  vtkSmartPointer<vtkRenderer> renderer;
  vtkSmartPointer<vtkRenderWindow> offscreen;
  int offscreen_width = 0, offscreen_height = 0;
  SceneView view = SceneView::kTopDown;
  // What the camera frames: the map's extent and the robot.
  Eigen::Vector2d low = Eigen::Vector2d(-3, -3), high = Eigen::Vector2d(3, 3);
  bool has_robot = false;
  Pose2 robot;
  std::string help;
  std::vector<vtkSmartPointer<vtkProp>> props;  // what the last Show() added
  vtkSmartPointer<vtkActor> accumulated_actor;
  vtkSmartPointer<vtkPolyData> accumulated_data;
  std::uint64_t accumulated_version = 0;
  std::size_t accumulated_count = 0;
  // The video being written (OpenVideo), into a temporary file until CloseVideo().
  struct Video;
  std::unique_ptr<Video> video;
  void Frame();  // places the camera for the current view
  void UseOffscreen(int width, int height);  // the offscreen window of this size, made once
  ~Internal();
};

}  // namespace roomslam
