#include "render/floorplan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/common/object_class.h"

namespace roomslam {
namespace {

constexpr int kHeaderPx = 46;
constexpr int kFooterPx = 56;
constexpr int kMinWidthPx = 640;

const Color kRealWall{20, 150, 60};
const Color kVirtualWall{215, 40, 40};
const Color kEstimate{30, 90, 200};
const Color kOdometry{235, 140, 30};
const Color kGroundTruth{120, 120, 120};
const Color kGrid{236, 236, 236};
const Color kText{40, 40, 40};
const Color kRoomFill{228, 238, 250, 0.7};
const Color kCorridorFill{250, 240, 215, 0.7};

struct Bounds {
  Eigen::Vector2d min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Eigen::Vector2d max = -min;
  void Add(const Eigen::Vector2d& p) {
    if (!p.allFinite()) return;
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool Empty() const { return !(min.x() <= max.x()); }
};

Bounds MapBounds(const FloorPlanInput& input) {
  Bounds trajectory;
  for (const auto* points : {&input.estimate, &input.odometry, &input.groundtruth}) {
    for (const auto& p : *points) trajectory.Add(p);
  }
  for (const auto& o : input.map.objects) trajectory.Add(o.position);
  Bounds all = trajectory;
  // Rooms count too, but a corner far from everything (nearly parallel walls) must not blow up
  // the picture: corners are clamped to 15 m around what the robot saw.
  for (const auto& room : input.map.rooms) {
    for (const auto& corner : room.polygon) {
      Eigen::Vector2d p = corner;
      if (!trajectory.Empty()) {
        p = p.cwiseMax((trajectory.min.array() - 15.0).matrix())
                .cwiseMin((trajectory.max.array() + 15.0).matrix());
      }
      all.Add(p);
    }
  }
  if (all.Empty()) all.Add({-1.0, -1.0}), all.Add({1.0, 1.0});
  all.Add(all.min - Eigen::Vector2d(0.5, 0.5));
  all.Add(all.max + Eigen::Vector2d(0.5, 0.5));
  return all;
}

struct Layout {
  FloorPlanFrame frame;
  int width = 0, height = 0;
};

Layout ComputeLayout(const FloorPlanInput& input, const FloorPlanStyle& style) {
  const Bounds b = MapBounds(input);
  const Eigen::Vector2d extent = b.max - b.min;
  const double usable = style.max_size_px - 2.0 * style.margin_px - kHeaderPx - kFooterPx;
  const double scale = std::min(style.pixels_per_metre, usable / std::max(extent.x(), extent.y()));
  Layout layout;
  const int map_width = static_cast<int>(std::ceil(extent.x() * scale)) + 2 * style.margin_px;
  layout.width = std::max(kMinWidthPx, map_width);
  layout.height =
      static_cast<int>(std::ceil(extent.y() * scale)) + 2 * style.margin_px + kHeaderPx + kFooterPx;
  const double centring = 0.5 * (layout.width - map_width);
  layout.frame.scale = scale;
  layout.frame.origin = {b.min.x() - (style.margin_px + centring) / scale,
                         b.max.y() + (style.margin_px + kHeaderPx) / scale};
  return layout;
}

PolylineElement Line(std::vector<Eigen::Vector2d> points, Color color, double width,
                     bool dashed = false) {
  PolylineElement e;
  e.points = std::move(points);
  e.stroke = {color, width, dashed};
  return e;
}

TextElement Text(Eigen::Vector2d at, std::string text, double size, Color color,
                 TextElement::Anchor anchor = TextElement::Anchor::kStart, bool bold = false) {
  return {at, std::move(text), size, color, anchor, bold};
}

std::string Metres(double metres) {
  char text[32];
  std::snprintf(text, sizeof(text), metres < 1.0 ? "%.1f m" : "%.0f m", metres);
  return text;
}

void AddTrajectory(const std::vector<Eigen::Vector2d>& points, const FloorPlanFrame& f,
                   Color color, double width, bool dashed, Drawing* d) {
  if (points.size() < 2) return;
  std::vector<Eigen::Vector2d> pixels;
  for (const auto& p : points) pixels.push_back(f.ToPixel(p));
  d->elements.push_back(Line(std::move(pixels), color, width, dashed));
}

void AddLegendAndScale(const Layout& layout, Drawing* d) {
  const double y = layout.height - kFooterPx / 2.0;
  // Scale bar: the round length nearest to 120 px.
  double length = 0.5;
  for (const double candidate : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    if (candidate * layout.frame.scale <= 200.0) length = candidate;
  }
  const double bar = length * layout.frame.scale;
  const Eigen::Vector2d start(20.0, y + 6.0);
  d->elements.push_back(Line({start, start + Eigen::Vector2d(bar, 0)}, kText, 3.0));
  for (const double x : {0.0, bar}) {
    d->elements.push_back(
        Line({start + Eigen::Vector2d(x, -6), start + Eigen::Vector2d(x, 4)}, kText, 1.5));
  }
  d->elements.push_back(Text(start + Eigen::Vector2d(bar / 2, -9), Metres(length), 12, kText,
                             TextElement::Anchor::kMiddle));

  double x = 20.0 + bar + 40.0;
  auto item = [&](Color color, bool dashed, double width, const std::string& label) {
    d->elements.push_back(Line({{x, y}, {x + 28, y}}, color, width, dashed));
    d->elements.push_back(Text({x + 34, y + 4}, label, 12, kText));
    x += 34 + 7.0 * static_cast<double>(label.size()) + 18;
  };
  item(kRealWall, false, 3.5, "real wall");
  item(kVirtualWall, true, 2.5, "virtual wall");
  item(kEstimate, false, 2.0, "estimate");
  item(kOdometry, false, 1.2, "odometry");
  item(kGroundTruth, true, 1.5, "ground truth");
}

// A 1 m grid over the map area.
void AddGrid(const FloorPlanFrame& f, Drawing* d) {
  const Eigen::Vector2d top_left = f.origin;
  const Eigen::Vector2d bottom_right = f.origin + Eigen::Vector2d(d->width, -d->height) / f.scale;
  const double map_top = kHeaderPx, map_bottom = d->height - kFooterPx;
  for (double gx = std::ceil(top_left.x()); gx <= bottom_right.x(); gx += 1.0) {
    const double px = f.ToPixel({gx, 0}).x();
    d->elements.push_back(Line({{px, map_top}, {px, map_bottom}}, kGrid, 1.0));
  }
  for (double gy = std::ceil(bottom_right.y()); gy <= top_left.y(); gy += 1.0) {
    const double py = f.ToPixel({0, gy}).y();
    if (py < map_top || py > map_bottom) continue;
    d->elements.push_back(Line({{0, py}, {static_cast<double>(d->width), py}}, kGrid, 1.0));
  }
}

// Rooms: fills first, then virtual walls, then real walls on top (a wall shared by two rooms
// may be real in one and still virtual in the other), then free walls as the parts seen.
void AddRooms(const std::vector<RoomSnapshot>& rooms, const std::vector<FreeWallSnapshot>& free_walls,
              const FloorPlanFrame& f, Drawing* d) {
  for (const RoomSnapshot& room : rooms) {
    PolylineElement fill;
    for (const auto& corner : room.polygon) fill.points.push_back(f.ToPixel(corner));
    fill.closed = true;
    fill.filled = true;
    fill.fill = room.corridor ? kCorridorFill : kRoomFill;
    fill.stroke.width = 0.0;
    d->elements.push_back(std::move(fill));
  }
  for (const bool real : {false, true}) {
    for (const RoomSnapshot& room : rooms) {
      for (int k = 0; k < 4; ++k) {
        if (room.walls[k].real != real) continue;
        const Eigen::Vector2d a = f.ToPixel(room.polygon[(k + 3) % 4]);
        const Eigen::Vector2d b = f.ToPixel(room.polygon[k]);
        d->elements.push_back(real ? Line({a, b}, kRealWall, 3.5) : Line({a, b}, kVirtualWall, 2.5, true));
      }
    }
  }
  for (const FreeWallSnapshot& w : free_walls) d->elements.push_back(Line({f.ToPixel(w.from), f.ToPixel(w.to)}, kRealWall, 3.5));
}

// Object markers; their labels go beside them, on whichever side does not cover a label
// already placed (boxes estimated from the text's length).
void AddObjects(const std::vector<ObjectSnapshot>& objects, const FloorPlanFrame& f, bool labels, Drawing* d) {
  struct Box {
    Eigen::Vector2d low, high;
    bool Overlaps(const Box& o) const {
      return low.x() < o.high.x() && o.low.x() < high.x() && low.y() < o.high.y() && o.low.y() < high.y();
    }
  };
  std::vector<Box> placed;
  for (const ObjectSnapshot& object : objects) {
    const Rgb c = ObjectClassColor(object.class_name);
    const Eigen::Vector2d p = f.ToPixel(object.position);
    d->elements.push_back(CircleElement{p, 5.5, {c.r, c.g, c.b}, {{50, 50, 50}, 1.0}});
    if (!labels) continue;
    const double width = 6.2 * static_cast<double>(object.class_name.size()), height = 12.0;
    const Eigen::Vector2d offsets[] = {{8, 4}, {8, 17}, {8, -9}, {-8 - width, 4}, {-8 - width, 17}, {-8 - width, -9}};
    Eigen::Vector2d at = p + offsets[0];
    for (const Eigen::Vector2d& offset : offsets) {
      const Box box{p + offset - Eigen::Vector2d(0, height - 2), p + offset + Eigen::Vector2d(width, 2)};
      bool free = true;
      for (const Box& other : placed) free = free && !box.Overlaps(other);
      if (free) {
        at = p + offset;
        break;
      }
    }
    placed.push_back({at - Eigen::Vector2d(0, height - 2), at + Eigen::Vector2d(width, 2)});
    d->elements.push_back(Text(at, object.class_name, 11, kText));
  }
}

void AddRoomLabels(const std::vector<RoomSnapshot>& rooms, const FloorPlanFrame& f, Drawing* d) {
  for (const RoomSnapshot& room : rooms) {
    if (room.part > 0) continue;  // one label a room
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const auto& corner : room.polygon) centre += corner / 4.0;
    const Eigen::Vector2d p = f.ToPixel(centre);
    d->elements.push_back(Text(p, "R" + std::to_string(room.id), 14, kText, TextElement::Anchor::kMiddle, true));
    if (room.corridor) {
      d->elements.push_back(Text(p + Eigen::Vector2d(0, 14), "corridor", 10, kText, TextElement::Anchor::kMiddle));
    }
  }
}

}  // namespace

FloorPlanFrame FloorPlanFrameOf(const FloorPlanInput& input, const FloorPlanStyle& style) {
  return ComputeLayout(input, style).frame;
}

Drawing BuildFloorPlan(const FloorPlanInput& input, const FloorPlanStyle& style) {
  const Layout layout = ComputeLayout(input, style);
  const FloorPlanFrame& f = layout.frame;
  Drawing d;
  d.width = layout.width;
  d.height = layout.height;
  AddGrid(f, &d);
  AddRooms(input.map.rooms, input.map.free_walls, f, &d);
  AddTrajectory(input.groundtruth, f, kGroundTruth, 1.5, true, &d);
  AddTrajectory(input.odometry, f, kOdometry, 1.2, false, &d);
  AddTrajectory(input.estimate, f, kEstimate, 2.0, false, &d);
  if (!input.estimate.empty()) {
    d.elements.push_back(CircleElement{f.ToPixel(input.estimate.front()), 5.0, {255, 255, 255}, {kEstimate, 2.0}});
    d.elements.push_back(CircleElement{f.ToPixel(input.estimate.back()), 5.0, kEstimate, {kEstimate, 1.0}});
  }
  AddObjects(input.map.objects, f, style.labels, &d);
  if (style.labels) AddRoomLabels(input.map.rooms, f, &d);
  d.elements.push_back(Text({20, 24}, input.title, 17, kText, TextElement::Anchor::kStart, true));
  d.elements.push_back(Text({20, 40}, input.map.method, 11, {110, 110, 110}));
  AddLegendAndScale(layout, &d);
  return d;
}

void WriteFloorPlan(const std::filesystem::path& png, const std::filesystem::path& svg,
                    const FloorPlanInput& input, const FloorPlanStyle& style) {
  const Drawing drawing = BuildFloorPlan(input, style);
  WriteDrawingSvg(svg, drawing);
  WriteDrawingPng(png, drawing);
}

}  // namespace roomslam
