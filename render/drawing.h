#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

class vtkRenderWindow;

namespace roomslam {

// A 2D vector drawing in pixel coordinates (origin top left, y down), the common description
// that the SVG writer and the VTK painter both draw, so floorplan.svg and floorplan.png show the
// same picture. Elements are drawn in order, later ones on top.
struct Color {
  std::uint8_t r = 0, g = 0, b = 0;
  double alpha = 1.0;
};

struct Stroke {
  Color color;
  double width = 1.0;  // pixels; 0 = no outline
  bool dashed = false;
};

struct PolylineElement {
  std::vector<Eigen::Vector2d> points;
  Stroke stroke;
  bool closed = false;
  bool filled = false;
  Color fill;
};

struct CircleElement {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 1.0;
  Color fill;
  Stroke stroke;
};

struct TextElement {
  enum class Anchor { kStart, kMiddle, kEnd };
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // baseline point
  std::string text;
  double size = 12.0;  // pixels
  Color color;
  Anchor anchor = Anchor::kStart;
  bool bold = false;
};

using DrawingElement = std::variant<PolylineElement, CircleElement, TextElement>;

struct Drawing {
  int width = 0, height = 0;
  Color background{255, 255, 255, 1.0};
  std::vector<DrawingElement> elements;
};

// SVG 1.1 text of the drawing.
std::string DrawingToSvg(const Drawing& drawing);
void WriteDrawingSvg(const std::filesystem::path& path, const Drawing& drawing);
// Rasterises the drawing with VTK's 2D context, offscreen (EGL, no X display), to a PNG.
void WriteDrawingPng(const std::filesystem::path& path, const Drawing& drawing);

// A drawing shown in a rectangle of a window (the viewer's floor-plan and plot panes). No VTK
// header here: the window is only named.
class DrawingPane {
 public:
  DrawingPane();
  ~DrawingPane();
  DrawingPane(const DrawingPane&) = delete;
  DrawingPane& operator=(const DrawingPane&) = delete;

  void AttachTo(vtkRenderWindow* window);
  // The pane's rectangle in the window, normalised (0 to 1, origin bottom left); an empty one
  // hides it.
  void SetViewport(double x0, double y0, double x1, double y1);
  // Its size in pixels now, for the drawing to be made to.
  int width() const;
  int height() const;
  // Shown from the next render of the window.
  void Show(Drawing drawing);
  // The drawing's pixel (origin top left, y down) under a window position (VTK's display
  // coordinates: pixels, origin bottom left), or nothing outside the pane.
  std::optional<Eigen::Vector2d> ToDrawing(int display_x, int display_y) const;

 private:
  struct Internal;
  std::unique_ptr<Internal> internal_;
};

}  // namespace roomslam
