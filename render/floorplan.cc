#include "render/floorplan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "core/common/object_class.h"
#include "core/common/polygon.h"
#include "core/eval/map_evaluation.h"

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
const Color kWallLine{140, 190, 150};  // a real wall's infinite line, under what was seen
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

// The bounds of what is drawn, on the page (the map turned by -angle).
Bounds MapBounds(const FloorPlanInput& input, double angle) {
  const Eigen::Rotation2Dd to_page(-angle);
  Bounds trajectory;
  for (const auto* points : {&input.estimate, &input.odometry, &input.groundtruth}) {
    for (const auto& p : *points) trajectory.Add(to_page * p);
  }
  for (const auto& o : input.map.objects) trajectory.Add(to_page * o.position);
  Bounds all = trajectory;
  // Rooms count too, but a corner far from everything (nearly parallel walls) must not blow up
  // the picture: corners are clamped to 15 m around what the robot saw.
  for (const auto& room : input.map.rooms) {
    for (const auto& corner : room.polygon) {
      Eigen::Vector2d p = to_page * corner;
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
  const double angle = style.square_to_walls ? FloorPlanAngle(input.map) : 0.0;
  const Bounds b = MapBounds(input, angle);
  const Eigen::Vector2d extent = b.max - b.min;
  Layout layout;
  layout.frame.angle = angle;
  if (style.page_width_px > 0 && style.page_height_px > 0) {
    const double usable_x = std::max(1.0, style.page_width_px - 2.0 * style.margin_px);
    const double usable_y = std::max(1.0, style.page_height_px - 2.0 * style.margin_px - kHeaderPx - kFooterPx);
    const double scale = std::min(usable_x / extent.x(), usable_y / extent.y());
    layout.width = style.page_width_px;
    layout.height = style.page_height_px;
    layout.frame.scale = scale;
    layout.frame.origin = {b.min.x() - (style.margin_px + 0.5 * (usable_x - extent.x() * scale)) / scale,
                           b.max.y() + (style.margin_px + kHeaderPx + 0.5 * (usable_y - extent.y() * scale)) / scale};
    return layout;
  }
  const double usable = style.max_size_px - 2.0 * style.margin_px - kHeaderPx - kFooterPx;
  const double scale = std::min(style.pixels_per_metre, usable / std::max(extent.x(), extent.y()));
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

void AddLegendAndScale(const Layout& layout, bool legend, Drawing* d) {
  const double y = layout.height - kFooterPx / 2.0;
  // Scale bar: the longest round length that fits in 200 px, 0.5 m at least.
  double length = 0.5;
  for (double decade = 1.0; decade * layout.frame.scale <= 200.0; decade *= 10.0) {
    for (const double step : {1.0, 2.0, 5.0}) {
      if (step * decade * layout.frame.scale <= 200.0) length = step * decade;
    }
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

  if (!legend) return;
  // The legend beside the bar, in two rows where the page is too narrow for one.
  struct Item {
    Color color;
    bool dashed;
    double width;
    std::string label;
    double Space() const { return 34 + 7.0 * static_cast<double>(label.size()) + 18; }
  };
  const Item items[] = {{kRealWall, false, 3.5, "wall, where seen"}, {kWallLine, false, 1.2, "wall line"},
                        {kVirtualWall, true, 2.5, "virtual wall"},   {kEstimate, false, 2.0, "estimate"},
                        {kOdometry, false, 1.2, "odometry"},         {kGroundTruth, true, 1.5, "ground truth"}};
  const double first_x = 20.0 + bar + 40.0;
  double total = first_x;
  for (const Item& item : items) total += item.Space();
  double x = first_x, row_y = total <= layout.width ? y : y - 8.0;
  for (const Item& item : items) {
    if (x > first_x && x + item.Space() > layout.width) x = first_x, row_y += 18.0;
    d->elements.push_back(Line({{x, row_y}, {x + 28, row_y}}, item.color, item.width, item.dashed));
    d->elements.push_back(Text({x + 34, row_y + 4}, item.label, 12, kText));
    x += item.Space();
  }
}

// A 1 m grid over the map area, square to the page; coarser (2, 5, 10, 20 m ...) where lines a
// metre apart would lie closer than 8 px, so that a map of any extent has a few hundred lines.
void AddGrid(const FloorPlanFrame& f, Drawing* d) {
  const Eigen::Vector2d top_left = f.origin;
  const Eigen::Vector2d bottom_right = f.origin + Eigen::Vector2d(d->width, -d->height) / f.scale;
  const double map_top = kHeaderPx, map_bottom = d->height - kFooterPx;
  double spacing = 1.0;
  for (double decade = 1.0; spacing * f.scale < 8.0; decade *= 10.0) {
    for (const double step : {1.0, 2.0, 5.0}) {
      if (spacing * f.scale < 8.0) spacing = step * decade;
    }
  }
  for (double gx = spacing * std::ceil(top_left.x() / spacing); gx <= bottom_right.x(); gx += spacing) {
    const double px = f.PageToPixel({gx, 0}).x();
    d->elements.push_back(Line({{px, map_top}, {px, map_bottom}}, kGrid, 1.0));
  }
  for (double gy = spacing * std::ceil(bottom_right.y() / spacing); gy <= top_left.y(); gy += spacing) {
    const double py = f.PageToPixel({0, gy}).y();
    if (py < map_top || py > map_bottom) continue;
    d->elements.push_back(Line({{0, py}, {static_cast<double>(d->width), py}}, kGrid, 1.0));
  }
}

// The pieces of a wall seen within the side from a to b (their ends' feet on it).
std::vector<std::array<Eigen::Vector2d, 2>> ClippedPieces(const std::vector<WallPiece>& pieces, const Eigen::Vector2d& a,
                                                          const Eigen::Vector2d& b) {
  std::vector<std::array<Eigen::Vector2d, 2>> clipped;
  const double length = (b - a).norm();
  if (length < 1e-9) return clipped;
  const Eigen::Vector2d t = (b - a) / length;
  for (const WallPiece& piece : pieces) {
    const double s0 = std::clamp(t.dot(piece[0] - a), 0.0, length), s1 = std::clamp(t.dot(piece[1] - a), 0.0, length);
    if (std::fabs(s1 - s0) > 1e-6) clipped.push_back({a + std::min(s0, s1) * t, a + std::max(s0, s1) * t});
  }
  return clipped;
}

// Rooms: fills first, then virtual walls, then the lines of real walls thin and what was seen
// of them thick on top (a wall shared by two rooms may be real in one and still virtual in the
// other), then free walls as the parts seen. A real wall with no seen pieces (a map.json of an
// older version) is drawn thick along its whole side.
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
  std::vector<PolylineElement> seen;
  for (const RoomSnapshot& room : rooms) {
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d a = room.polygon[(k + 3) % 4], b = room.polygon[k];
      const WallSnapshot& wall = room.walls[k];
      if (!wall.real) {
        d->elements.push_back(Line({f.ToPixel(a), f.ToPixel(b)}, kVirtualWall, 2.5, true));
      } else if (wall.seen.empty()) {
        seen.push_back(Line({f.ToPixel(a), f.ToPixel(b)}, kRealWall, 3.5));
      } else {
        d->elements.push_back(Line({f.ToPixel(a), f.ToPixel(b)}, kWallLine, 1.2));
        for (const auto& piece : ClippedPieces(wall.seen, a, b)) {
          seen.push_back(Line({f.ToPixel(piece[0]), f.ToPixel(piece[1])}, kRealWall, 3.5));
        }
      }
    }
  }
  for (const FreeWallSnapshot& w : free_walls) {
    if (w.seen.empty()) seen.push_back(Line({f.ToPixel(w.from), f.ToPixel(w.to)}, kRealWall, 3.5));
    for (const auto& piece : ClippedPieces(w.seen, w.from, w.to)) {
      seen.push_back(Line({f.ToPixel(piece[0]), f.ToPixel(piece[1])}, kRealWall, 3.5));
    }
  }
  for (PolylineElement& line : seen) d->elements.push_back(std::move(line));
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

// A room's label: its id, its floor area (all its parts), and whether it is a corridor.
void AddRoomLabels(const std::vector<RoomSnapshot>& rooms, const FloorPlanFrame& f, Drawing* d) {
  std::map<int, double> areas;
  for (const RoomSnapshot& room : rooms) {
    areas[room.id] += PolygonArea(std::vector<Eigen::Vector2d>(room.polygon.begin(), room.polygon.end()));
  }
  for (const RoomSnapshot& room : rooms) {
    if (room.part > 0) continue;  // one label a room
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const auto& corner : room.polygon) centre += corner / 4.0;
    const Eigen::Vector2d p = f.ToPixel(centre);
    d->elements.push_back(Text(p, "R" + std::to_string(room.id), 14, kText, TextElement::Anchor::kMiddle, true));
    char area[48];
    std::snprintf(area, sizeof(area), "%.1f m\u00b2%s", areas[room.id], room.corridor ? ", corridor" : "");
    d->elements.push_back(Text(p + Eigen::Vector2d(0, 14), area, 10, kText, TextElement::Anchor::kMiddle));
  }
}

}  // namespace

double FloorPlanAngle(const MapSnapshot& map) {
  // The seen pieces' directions modulo 90 degrees, weighted by length.
  QuarterTurnMean mean;
  auto add = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d along = b - a;
    mean.Add(std::atan2(along.y(), along.x()), along.norm());
  };
  for (const RoomSnapshot& room : map.rooms) {
    for (const WallSnapshot& wall : room.walls) {
      for (const WallPiece& piece : wall.seen) add(piece[0], piece[1]);
    }
  }
  for (const FreeWallSnapshot& wall : map.free_walls) {
    for (const WallPiece& piece : wall.seen) add(piece[0], piece[1]);
  }
  return mean.Mean().value_or(0.0);
}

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
  AddLegendAndScale(layout, style.legend, &d);
  return d;
}

void WriteFloorPlan(const std::filesystem::path& png, const std::filesystem::path& svg,
                    const FloorPlanInput& input, const FloorPlanStyle& style) {
  const Drawing drawing = BuildFloorPlan(input, style);
  WriteDrawingSvg(svg, drawing);
  WriteDrawingPng(png, drawing);
}

}  // namespace roomslam
