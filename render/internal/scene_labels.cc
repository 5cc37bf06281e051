#include "render/internal/scene_labels.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkRenderer.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkTexture.h>
#include <vtkTexturedActor2D.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace roomslam::render_internal {

SceneLabels::SceneLabels()
    : atlas_(vtkSmartPointer<vtkImageData>::New()),
      quads_(vtkSmartPointer<vtkPolyData>::New()),
      actor_(vtkSmartPointer<vtkTexturedActor2D>::New()) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  mapper->SetInputData(quads_);
  mapper->ScalarVisibilityOff();
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(atlas_);
  texture->InterpolateOff();  // texels onto pixels one to one
  texture->SetColorModeToDirectScalars();
  actor_->SetMapper(mapper);
  actor_->SetTexture(texture);
}

SceneLabels::~SceneLabels() = default;

void SceneLabels::Set(std::vector<SceneLabel> labels) {
  const bool same = labels.size() == labels_.size() &&
                    std::equal(labels.begin(), labels.end(), labels_.begin(),
                               [](const SceneLabel& a, const SceneLabel& b) { return a.SameLook(b); });
  labels_ = std::move(labels);
  if (!same) Rasterise();
}

void SceneLabels::Rasterise() {
  // Each text rendered alone, then stacked in columns of one RGBA image, a row or column of
  // texels between neighbours so that they never bleed into each other. A column is at most
  // kColumnHeight texels high, so that a building's thousands of labels (a 500-room map holds
  // about 1,500) stay within the texture size every OpenGL implementation takes; VTK would
  // otherwise shrink a larger image to fit, blurring every label.
  constexpr int kColumnHeight = 2048;
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  std::vector<vtkSmartPointer<vtkImageData>> images;
  cells_.clear();
  int width = 1, height = 1;
  int column_x = 0, column_width = 0, column_y = 1;
  for (const SceneLabel& label : labels_) {
    vtkNew<vtkTextProperty> property;
    property->SetFontSize(label.size);
    property->SetBold(label.bold);
    property->SetColor(label.color[0], label.color[1], label.color[2]);
    property->SetJustificationToLeft();
    property->SetVerticalJustificationToBottom();
    auto image = vtkSmartPointer<vtkImageData>::New();
    int dims[2] = {0, 0};
    if (!renderer || label.text.empty() || !renderer->RenderString(property, vtkStdString(label.text), image, dims, 72)) {
      dims[0] = dims[1] = 0;
    }
    if (column_y + dims[1] + 1 > kColumnHeight && column_y > 1) {  // the next column
      column_x += column_width + 1;
      column_width = 0;
      column_y = 1;
    }
    images.push_back(image);
    cells_.push_back({column_x, column_y, dims[0], dims[1]});
    column_width = std::max(column_width, dims[0]);
    column_y += dims[1] + 1;
    width = std::max(width, column_x + column_width);
    height = std::max(height, column_y);
  }
  atlas_->SetDimensions(width, height, 1);
  atlas_->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* atlas = static_cast<unsigned char*>(atlas_->GetScalarPointer());
  std::memset(atlas, 0, static_cast<std::size_t>(width) * height * 4);
  for (std::size_t i = 0; i < images.size(); ++i) {
    const auto& [x, y, w, h] = cells_[i];
    if (w == 0 || h == 0) continue;
    vtkImageData* image = images[i];
    const int* extent = image->GetExtent();
    const int components = image->GetNumberOfScalarComponents();
    for (int row = 0; row < h; ++row) {
      for (int column = 0; column < w; ++column) {
        const auto* from = static_cast<const unsigned char*>(
            image->GetScalarPointer(extent[0] + column, extent[2] + row, extent[4]));
        unsigned char* to = atlas + 4 * (static_cast<std::size_t>(y + row) * width + x + column);
        for (int c = 0; c < 4; ++c) to[c] = c < components ? from[c] : 255;
      }
    }
  }
  atlas_->Modified();
}

void SceneLabels::Place(vtkRenderer* renderer) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> texels;
  texels->SetNumberOfComponents(2);
  vtkNew<vtkCellArray> cells;
  const int* atlas_size = atlas_->GetDimensions();
  const int* origin = renderer->GetOrigin();
  const int* size = renderer->GetSize();
  for (std::size_t i = 0; i < labels_.size(); ++i) {
    const auto& [x, y, w, h] = cells_[i];
    if (w == 0 || h == 0) continue;
    const Eigen::Vector3d& at = labels_[i].at;
    renderer->SetWorldPoint(at.x(), at.y(), at.z(), 1.0);
    renderer->WorldToDisplay();
    const double* display = renderer->GetDisplayPoint();
    if (display[2] < 0.0 || display[2] > 1.0) continue;  // behind the camera or past its far plane
    // Whole pixels, so that texels fall onto pixels; relative to the viewport.
    const double left = std::floor(display[0] - origin[0] - 0.5 * w), bottom = std::floor(display[1] - origin[1]);
    if (left + w < 0 || bottom + h < 0 || left > size[0] || bottom > size[1]) continue;
    vtkIdType ids[4];
    const double corners[4][2] = {{0, 0}, {1.0 * w, 0}, {1.0 * w, 1.0 * h}, {0, 1.0 * h}};
    for (int k = 0; k < 4; ++k) {
      ids[k] = points->InsertNextPoint(left + corners[k][0], bottom + corners[k][1], 0.0);
      texels->InsertNextTuple2((x + corners[k][0]) / atlas_size[0], (y + corners[k][1]) / atlas_size[1]);
    }
    cells->InsertNextCell(4, ids);
  }
  quads_->SetPoints(points);
  quads_->SetPolys(cells);
  quads_->GetPointData()->SetTCoords(texels);
  quads_->Modified();
}

}  // namespace roomslam::render_internal
