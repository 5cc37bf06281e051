#include <vtkBrush.h>
#include <vtkContext2D.h>
#include <vtkContextActor.h>
#include <vtkContextItem.h>
#include <vtkContextScene.h>
#include <vtkObjectFactory.h>
#include <vtkPen.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <cmath>
#include <vector>

#include "render/drawing.h"
#include "render/internal/offscreen_window.h"

namespace roomslam {
namespace {

// Splits a polyline into the same dashes the SVG writer asks for (3 w on, 2.5 w off), so both
// pictures match without relying on the GL device's line stipple.
std::vector<std::vector<Eigen::Vector2d>> Dashes(const std::vector<Eigen::Vector2d>& points,
                                                 double width) {
  const double on = 3.0 * width, off = 2.5 * width;
  std::vector<std::vector<Eigen::Vector2d>> dashes;
  std::vector<Eigen::Vector2d> current{points.front()};
  bool drawing = true;
  double left = on;
  for (std::size_t i = 1; i < points.size(); ++i) {
    Eigen::Vector2d a = points[i - 1];
    const Eigen::Vector2d b = points[i];
    double remaining = (b - a).norm();
    while (remaining > 1e-9) {
      const double step = std::min(left, remaining);
      a += (b - a).normalized() * step;
      remaining -= step;
      left -= step;
      if (drawing) current.push_back(a);
      if (left <= 1e-9) {
        if (drawing && current.size() > 1) dashes.push_back(current);
        drawing = !drawing;
        left = drawing ? on : off;
        current = {a};
      }
    }
  }
  if (drawing && current.size() > 1) dashes.push_back(current);
  return dashes;
}

class DrawingItem : public vtkContextItem {
 public:
  static DrawingItem* New();
  vtkTypeMacro(DrawingItem, vtkContextItem)

  void SetDrawing(const Drawing* drawing) { drawing_ = drawing; }

  bool Paint(vtkContext2D* painter) override {
    for (const DrawingElement& element : drawing_->elements) {
      std::visit([this, painter](const auto& e) { Draw(painter, e); }, element);
    }
    return true;
  }

 private:
  // VTK's 2D context has y up.
  std::vector<float> Flip(const std::vector<Eigen::Vector2d>& points) const {
    std::vector<float> xy;
    for (const auto& p : points) {
      xy.push_back(static_cast<float>(p.x()));
      xy.push_back(static_cast<float>(drawing_->height - p.y()));
    }
    return xy;
  }

  // A stroke's points without those within half a pixel of the last one kept (the last point
  // stays): the same line on screen, drawn from a trajectory's thousands of poses in a few
  // hundred segments.
  static std::vector<Eigen::Vector2d> Thinned(const std::vector<Eigen::Vector2d>& points) {
    std::vector<Eigen::Vector2d> thin;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (thin.empty() || i + 1 == points.size() || (points[i] - thin.back()).squaredNorm() >= 0.25) {
        thin.push_back(points[i]);
      }
    }
    return thin;
  }

  static unsigned char Alpha(const Color& c) {
    return static_cast<unsigned char>(std::lround(255.0 * c.alpha));
  }

  static void ApplyStroke(vtkContext2D* painter, const Stroke& stroke) {
    vtkPen* pen = painter->GetPen();
    if (stroke.width <= 0.0) {
      pen->SetLineType(vtkPen::NO_PEN);
      return;
    }
    pen->SetLineType(vtkPen::SOLID_LINE);
    pen->SetColor(stroke.color.r, stroke.color.g, stroke.color.b, Alpha(stroke.color));
    pen->SetWidth(static_cast<float>(stroke.width));
  }

  void Draw(vtkContext2D* painter, const PolylineElement& e) const {
    if (e.points.size() < 2) return;
    if (e.filled && e.points.size() >= 3) {
      painter->GetPen()->SetLineType(vtkPen::NO_PEN);
      painter->GetBrush()->SetColor(e.fill.r, e.fill.g, e.fill.b, Alpha(e.fill));
      std::vector<float> xy = Flip(e.points);
      painter->DrawPolygon(xy.data(), static_cast<int>(e.points.size()));
    }
    if (e.stroke.width <= 0.0) return;
    std::vector<Eigen::Vector2d> outline = e.points;
    if (e.closed) outline.push_back(e.points.front());
    outline = Thinned(outline);
    ApplyStroke(painter, e.stroke);
    if (!e.stroke.dashed) {
      std::vector<float> xy = Flip(outline);
      painter->DrawPoly(xy.data(), static_cast<int>(outline.size()));
      return;
    }
    // The dashes as the segments of one call: a call each costs more than its pixels.
    std::vector<Eigen::Vector2d> segments;
    for (const auto& dash : Dashes(outline, e.stroke.width)) {
      for (std::size_t i = 1; i < dash.size(); ++i) segments.insert(segments.end(), {dash[i - 1], dash[i]});
    }
    if (segments.empty()) return;
    std::vector<float> xy = Flip(segments);
    painter->DrawLines(xy.data(), static_cast<int>(segments.size()));
  }

  void Draw(vtkContext2D* painter, const CircleElement& e) const {
    ApplyStroke(painter, e.stroke);
    painter->GetBrush()->SetColor(e.fill.r, e.fill.g, e.fill.b, Alpha(e.fill));
    painter->DrawEllipse(static_cast<float>(e.center.x()),
                         static_cast<float>(drawing_->height - e.center.y()),
                         static_cast<float>(e.radius), static_cast<float>(e.radius));
  }

  void Draw(vtkContext2D* painter, const TextElement& e) const {
    vtkTextProperty* text = painter->GetTextProp();
    text->SetFontFamilyToArial();
    text->SetFontSize(static_cast<int>(std::lround(e.size)));
    text->SetBold(e.bold);
    text->SetColor(e.color.r / 255.0, e.color.g / 255.0, e.color.b / 255.0);
    text->SetOpacity(e.color.alpha);
    text->SetJustification(e.anchor == TextElement::Anchor::kStart    ? VTK_TEXT_LEFT
                           : e.anchor == TextElement::Anchor::kMiddle ? VTK_TEXT_CENTERED
                                                                      : VTK_TEXT_RIGHT);
    text->SetVerticalJustificationToBottom();
    painter->DrawString(static_cast<float>(e.position.x()),
                        static_cast<float>(drawing_->height - e.position.y()), e.text.c_str());
  }

  const Drawing* drawing_ = nullptr;
};

vtkStandardNewMacro(DrawingItem);

}  // namespace

void WriteDrawingPng(const std::filesystem::path& path, const Drawing& drawing) {
  auto window = render_internal::CreateOffscreenWindow(drawing.width, drawing.height);
  window->SetMultiSamples(0);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(drawing.background.r / 255.0, drawing.background.g / 255.0,
                          drawing.background.b / 255.0);
  auto item = vtkSmartPointer<DrawingItem>::New();
  item->SetDrawing(&drawing);
  auto actor = vtkSmartPointer<vtkContextActor>::New();
  actor->GetScene()->AddItem(item);
  renderer->AddActor(actor);
  window->AddRenderer(renderer);
  render_internal::WriteWindowPng(window, path);
}

struct DrawingPane::Internal {
  Drawing drawing;
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<DrawingItem> item = vtkSmartPointer<DrawingItem>::New();
  vtkSmartPointer<vtkContextActor> actor = vtkSmartPointer<vtkContextActor>::New();
};

DrawingPane::DrawingPane() : internal_(std::make_unique<Internal>()) {
  internal_->item->SetDrawing(&internal_->drawing);
  internal_->actor->GetScene()->AddItem(internal_->item);
  internal_->renderer->AddActor(internal_->actor);
  internal_->renderer->InteractiveOff();  // the mouse's camera moves are the 3D view's
  internal_->renderer->SetBackground(1.0, 1.0, 1.0);
}

DrawingPane::~DrawingPane() = default;

void DrawingPane::AttachTo(vtkRenderWindow* window) { window->AddRenderer(internal_->renderer); }

void DrawingPane::SetViewport(double x0, double y0, double x1, double y1) {
  internal_->renderer->SetViewport(x0, y0, x1, y1);
  internal_->renderer->SetDraw(x1 > x0 && y1 > y0);
}

int DrawingPane::width() const {
  const int* size = internal_->renderer->GetSize();
  return size ? size[0] : 0;
}

int DrawingPane::height() const {
  const int* size = internal_->renderer->GetSize();
  return size ? size[1] : 0;
}

void DrawingPane::Show(Drawing drawing) {
  internal_->drawing = std::move(drawing);
  const Color& b = internal_->drawing.background;
  internal_->renderer->SetBackground(b.r / 255.0, b.g / 255.0, b.b / 255.0);
  internal_->item->Modified();
}

std::optional<Eigen::Vector2d> DrawingPane::ToDrawing(int display_x, int display_y) const {
  if (!internal_->renderer->GetDraw()) return std::nullopt;
  const int* origin = internal_->renderer->GetOrigin();
  const int* size = internal_->renderer->GetSize();
  const int x = display_x - origin[0], y = display_y - origin[1];
  if (x < 0 || y < 0 || x >= size[0] || y >= size[1]) return std::nullopt;
  // The drawing is painted from the pane's bottom left, its height upwards.
  return Eigen::Vector2d(x, internal_->drawing.height - y);
}

}  // namespace roomslam
