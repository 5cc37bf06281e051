#include <cstdio>
#include <string>

#include "core/common/atomic_file.h"
#include "render/drawing.h"

namespace roomslam {
namespace {

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", value);
  std::string s = text;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string Rgb(const Color& c) {
  char text[16];
  std::snprintf(text, sizeof(text), "#%02x%02x%02x", c.r, c.g, c.b);
  return text;
}

std::string Escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string StrokeAttributes(const Stroke& stroke) {
  if (stroke.width <= 0.0) return " stroke=\"none\"";
  std::string a = " stroke=\"" + Rgb(stroke.color) + "\" stroke-width=\"" + Number(stroke.width) +
                  "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
  if (stroke.color.alpha < 1.0) a += " stroke-opacity=\"" + Number(stroke.color.alpha) + "\"";
  if (stroke.dashed) {
    a += " stroke-dasharray=\"" + Number(3 * stroke.width) + " " + Number(2.5 * stroke.width) + "\"";
  }
  return a;
}

std::string FillAttributes(bool filled, const Color& fill) {
  if (!filled) return " fill=\"none\"";
  std::string a = " fill=\"" + Rgb(fill) + "\"";
  if (fill.alpha < 1.0) a += " fill-opacity=\"" + Number(fill.alpha) + "\"";
  return a;
}

struct SvgVisitor {
  std::string* out;

  void operator()(const PolylineElement& e) const {
    if (e.points.size() < 2) return;
    std::string points;
    for (const auto& p : e.points) points += Number(p.x()) + "," + Number(p.y()) + " ";
    points.pop_back();
    *out += std::string("<") + (e.closed ? "polygon" : "polyline") + " points=\"" + points + "\"" +
            FillAttributes(e.filled, e.fill) + StrokeAttributes(e.stroke) + "/>\n";
  }
  void operator()(const CircleElement& e) const {
    *out += "<circle cx=\"" + Number(e.center.x()) + "\" cy=\"" + Number(e.center.y()) +
            "\" r=\"" + Number(e.radius) + "\"" + FillAttributes(true, e.fill) +
            StrokeAttributes(e.stroke) + "/>\n";
  }
  void operator()(const TextElement& e) const {
    const char* anchor = e.anchor == TextElement::Anchor::kStart    ? "start"
                         : e.anchor == TextElement::Anchor::kMiddle ? "middle"
                                                                    : "end";
    *out += "<text x=\"" + Number(e.position.x()) + "\" y=\"" + Number(e.position.y()) +
            "\" font-size=\"" + Number(e.size) + "\" text-anchor=\"" + anchor + "\" fill=\"" +
            Rgb(e.color) + "\"" + (e.bold ? " font-weight=\"bold\"" : "") + ">" +
            Escape(e.text) + "</text>\n";
  }
};

}  // namespace

std::string DrawingToSvg(const Drawing& drawing) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
         std::to_string(drawing.width) + "\" height=\"" + std::to_string(drawing.height) +
         "\" viewBox=\"0 0 " + std::to_string(drawing.width) + " " +
         std::to_string(drawing.height) +
         "\" font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"" + Rgb(drawing.background) + "\"/>\n";
  const SvgVisitor visitor{&out};
  for (const DrawingElement& element : drawing.elements) std::visit(visitor, element);
  out += "</svg>\n";
  return out;
}

void WriteDrawingSvg(const std::filesystem::path& path, const Drawing& drawing) {
  WriteFileAtomically(path, DrawingToSvg(drawing));
}

}  // namespace roomslam
