#pragma once

// Private to render/: the scene's text labels (room names, object classes) drawn by one 2D
// actor. Each label is rasterised once into a shared texture; before every render the labels'
// anchors are projected into the viewport and one textured quad per label is drawn in a single
// call. A text actor per label (vtkBillboardTextActor3D) costs a software renderer a draw call,
// a texture and a bounds computation each: with a building's hundred labels, more than its
// quarter of a million points.

#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

class vtkImageData;
class vtkPolyData;
class vtkRenderer;
class vtkTexturedActor2D;

namespace roomslam::render_internal {

struct SceneLabel {
  std::string text;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  // map frame: the bottom centre of the text
  int size = 13;                                 // points
  bool bold = false;
  std::array<double, 3> color = {0, 0, 0};
  // Equal when they draw the same pixels (the place aside).
  bool SameLook(const SceneLabel& other) const {
    return text == other.text && size == other.size && bold == other.bold && color == other.color;
  }
};

class SceneLabels {
 public:
  SceneLabels();
  ~SceneLabels();
  SceneLabels(const SceneLabels&) = delete;
  SceneLabels& operator=(const SceneLabels&) = delete;

  // The labels to draw; the texture is made again only when a text or its look changed.
  void Set(std::vector<SceneLabel> labels);
  // Places the quads for the renderer's camera and viewport: called before each render.
  void Place(vtkRenderer* renderer);
  vtkTexturedActor2D* actor() const { return actor_; }
  std::size_t size() const { return labels_.size(); }

 private:
  void Rasterise();

  std::vector<SceneLabel> labels_;
  // Where each label's pixels are in the texture (texels: x, y, width, height).
  std::vector<std::array<int, 4>> cells_;
  vtkSmartPointer<vtkImageData> atlas_;
  vtkSmartPointer<vtkPolyData> quads_;
  vtkSmartPointer<vtkTexturedActor2D> actor_;
};

}  // namespace roomslam::render_internal
