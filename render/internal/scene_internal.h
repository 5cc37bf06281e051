#pragma once

// Private to render/: the VTK side of SceneRenderer.

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkProp.h>
#include <cstdint>
#include <memory>
#include <vector>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "render/internal/scene_labels.h"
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
  // The scene's props in groups that Show() rebuilds only when what they draw changed (their
  // signature): the map's layers change at graph poses, the trajectories and the robot every
  // frame, the accumulated cloud in chunks of which only the newest change.
  struct Layer {
    std::vector<vtkSmartPointer<vtkProp>> props;
    std::uint64_t signature = 0;
    bool built = false;
  };
  enum LayerId { kGrid, kRooms, kObjects, kTrajectories, kCloud, kRobot, kHud, kLegend, kInspection, kLayerCount };
  Layer layers[kLayerCount];
  // The labels a layer's last build made (rooms, objects), drawn together by `labels`.
  std::vector<render_internal::SceneLabel> layer_labels[kLayerCount];
  render_internal::SceneLabels labels;
  // Replaces a layer's props by those `build` adds to a staging renderer, unless its signature
  // is unchanged; where the new props are alike the old one for one, the old actors are kept and
  // given the new data (Recycle in scene.cc), so the renderer's props stay as they were.
  template <typename Build>
  void UpdateLayer(LayerId id, std::uint64_t signature, Build build);
  // The accumulated cloud: chunks of kChunkPoints points, each its own actor.
  static constexpr std::size_t kChunkPoints = 16384;
  struct Chunk {
    vtkSmartPointer<vtkPolyData> data;
    vtkSmartPointer<vtkActor> actor;
    std::size_t first = 0, filled = 0;  // the cloud's points [first, first + filled) are in it
    std::size_t visible = 0;            // of which the first `visible` are drawn
  };
  std::vector<Chunk> chunks;
  std::vector<vtkSmartPointer<vtkProp>> props;  // what the last Show() put into the renderer
  // Makes `wanted` the renderer's scene props, in that order: the props that stay keep what the
  // graphics card holds for them.
  void ReplaceProps(std::vector<vtkSmartPointer<vtkProp>> wanted);
  std::uint64_t shows = 0;                       // Show() calls: the signature of what changes each frame
  const CloudPoints* accumulated_source = nullptr;
  std::uint64_t accumulated_version = 0;
  void ShowAccumulated(const CloudPoints* cloud, std::size_t count, std::uint64_t version);
  // The video being written (OpenVideo), into a temporary file until CloseVideo().
  struct Video;
  std::unique_ptr<Video> video;
  void Frame();  // places the camera for the current view
  void ResetClippingRange();  // near and far planes around what the scene can hold
  void UseOffscreen(int width, int height);  // the offscreen window of this size, made once
  ~Internal();
};

}  // namespace roomslam
