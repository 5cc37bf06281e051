#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_line.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/frontend/internal/organized_cloud.h"

namespace roomslam::frontend_internal {
namespace {

// A line found in one image row: its points (robot frame, on the floor plane) and fitted line.
struct RowLine {
  int row = 0;                          // the sampled row's index, 0 the top one
  std::vector<Eigen::Vector2d> points;
  WallLine line;
};

// Splits collinear points at gaps wider than `max_gap` and keeps the long, well-supported runs.
// Runs across gaps of at most a doorway's width count their lengths together: the two short
// stubs of a wall either side of a door are that wall (not in the paper).
void AddRuns(int row, std::vector<Eigen::Vector2d> points, const WallDetectorOptions& options,
             std::vector<RowLine>* lines) {
  const auto fit = FitLine(Eigen::Map<const Eigen::Matrix2Xd>(points.front().data(), 2,
                                                              static_cast<Eigen::Index>(points.size())));
  if (!fit) return;
  const Eigen::Vector2d direction = fit->direction();
  std::sort(points.begin(), points.end(), [&](const auto& a, const auto& b) {
    return a.dot(direction) < b.dot(direction);
  });
  struct Run {
    std::size_t start, end;  // [start, end) in points
    double length;
  };
  std::vector<Run> runs;
  std::size_t start = 0;
  for (std::size_t i = 1; i <= points.size(); ++i) {
    if (i < points.size() && (points[i] - points[i - 1]).dot(direction) <= options.max_gap_m) continue;
    if (static_cast<int>(i - start) >= options.min_inliers) {
      runs.push_back({start, i, (points[i - 1] - points[start]).dot(direction)});
    }
    start = i;
  }
  for (std::size_t first = 0; first < runs.size();) {
    std::size_t last = first;  // runs [first, last] are one wall across doorways
    double length = runs[first].length;
    while (last + 1 < runs.size() &&
           (points[runs[last + 1].start] - points[runs[last].end - 1]).dot(direction) <= options.doorway_gap_m) {
      length += runs[++last].length;
    }
    for (std::size_t r = first; r <= last; ++r) {
      if (length < options.min_line_length_m) continue;
      RowLine run;
      run.row = row;
      run.points.assign(points.begin() + static_cast<std::ptrdiff_t>(runs[r].start),
                        points.begin() + static_cast<std::ptrdiff_t>(runs[r].end));
      const auto refit = FitLine(Eigen::Map<const Eigen::Matrix2Xd>(
          run.points.front().data(), 2, static_cast<Eigen::Index>(run.points.size())));
      if (refit) {
        run.line = *refit;
        lines->push_back(std::move(run));
      }
    }
    first = last + 1;
  }
}

// RANSAC on one row's points: up to max_lines_per_row lines, each removed before the next.
void FitRow(int row, std::vector<Eigen::Vector2d> points, const WallDetectorOptions& options,
            std::vector<RowLine>* lines) {
  for (int attempt = 0; attempt < options.max_lines_per_row; ++attempt) {
    if (static_cast<int>(points.size()) < options.min_inliers) return;
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    cloud->points.reserve(points.size());
    for (const auto& p : points) {
      cloud->points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f);
    }
    cloud->width = static_cast<std::uint32_t>(cloud->points.size());
    cloud->height = 1;
    // random = false: PCL seeds its generator with a constant, so runs are repeatable.
    auto model = std::make_shared<pcl::SampleConsensusModelLine<pcl::PointXYZ>>(cloud, false);
    pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model);
    ransac.setDistanceThreshold(options.ransac_distance_m);
    ransac.setMaxIterations(options.ransac_iterations);
    if (!ransac.computeModel()) return;
    pcl::Indices inliers;
    ransac.getInliers(inliers);
    if (static_cast<int>(inliers.size()) < options.min_inliers) return;
    std::vector<bool> is_inlier(points.size(), false);
    std::vector<Eigen::Vector2d> line_points, rest;
    for (const auto index : inliers) is_inlier[static_cast<std::size_t>(index)] = true;
    for (std::size_t i = 0; i < points.size(); ++i) {
      (is_inlier[i] ? line_points : rest).push_back(points[i]);
    }
    AddRuns(row, std::move(line_points), options, lines);
    points = std::move(rest);
  }
}

struct Group {
  std::vector<const RowLine*> members;
  WallLine mean;
};

bool Near(const WallLine& a, const WallLine& b, const WallDetectorOptions& options) {
  return std::fabs(a.rho - b.rho) < options.group_rho_m &&
         AngleDistance(a.theta, b.theta) < options.group_theta_deg * kDegree;
}

// What one sampled row gives the seen-over test: its readings within the height band, and the
// base-frame rays (depth 1 m) of its columns that read nothing within the cloud's range.
struct RowView {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector3f> empty_rays;
};

// The share of a wall's pieces that sampled rows above its highest line see past. A wall reaches
// the ceiling and hides what lies behind it; a sofa's back or a counter does not. A piece is seen
// past where a ray from above crosses the line within it and ends at least seen_over_margin_m
// behind it; or where no ray from above reads anything at the line and rays of at least two rows
// read nothing at all though a wall would have answered them: a low face at the edge of the
// sensor's reach, with nothing within reach behind it (one row reading nothing is a dropout).
// Those rays count only where they would meet the wall within the height band, no farther from
// the camera than `reach` (the line's own readings) and within seen_over_empty_incidence_deg of
// its normal (a wall seen at a grazing angle returns nothing). Not in the paper. Bins of 0.1 m
// along the line.
double SeenOverShare(const WallMeasurement& wall, int top_row, const std::vector<RowView>& rows,
                     const Eigen::Vector3f& origin, double reach, const WallDetectorOptions& options) {
  constexpr double kBin = 0.1;
  struct Bin {
    bool over = false, answered = false;
    int empty_rows = 0, last_empty_row = -1;  // the rows above with a ray reading nothing here
  };
  const Eigen::Vector2d normal = wall.line.normal();
  const Eigen::Vector2d direction = wall.line.direction();
  const Eigen::Vector2d camera_xy = origin.head<2>().cast<double>();
  const double camera_side = normal.dot(camera_xy) - wall.line.rho;
  if (camera_side >= 0.0) return 0.0;  // the camera is not in front of the line
  std::vector<std::pair<double, std::vector<Bin>>> pieces;  // each piece's start along, and its bins
  for (const WallMeasurement::Piece& piece : wall.pieces) {
    const auto [from, to] = std::minmax({piece.from.dot(direction), piece.to.dot(direction)});
    const auto bins = static_cast<std::size_t>(std::max(1.0, std::ceil((to - from) / kBin)));
    pieces.push_back({from, std::vector<Bin>(bins)});
  }
  const auto bin_at = [&](double along) -> Bin* {
    for (auto& [from, bins] : pieces) {
      const double offset = (along - from) / kBin;
      if (offset >= 0.0 && offset < static_cast<double>(bins.size())) return &bins[static_cast<std::size_t>(offset)];
    }
    return nullptr;
  };
  const double min_cosine = std::cos(options.seen_over_empty_incidence_deg * kDegree);
  for (int k = 0; k < top_row; ++k) {
    const RowView& row = rows[static_cast<std::size_t>(k)];
    for (const Eigen::Vector2d& p : row.points) {
      const double behind = normal.dot(p) - wall.line.rho;
      if (behind <= -options.seen_over_margin_m) continue;  // something before the line
      const double t = -camera_side / (behind - camera_side);  // where the ray crosses the line
      Bin* bin = bin_at((camera_xy + t * (p - camera_xy)).dot(direction));
      if (!bin) continue;
      if (behind >= options.seen_over_margin_m) {
        bin->over = true;
      } else {
        bin->answered = true;
      }
    }
    for (const Eigen::Vector3f& ray : row.empty_rays) {  // none unless the option is on (DetectWalls)
      const Eigen::Vector2d ray_xy = ray.head<2>().cast<double>();
      const double approach = normal.dot(ray_xy);  // the line's normal points away from the camera
      if (approach <= min_cosine * static_cast<double>(ray.norm())) continue;  // grazing, or away
      const double depth = -camera_side / approach;
      const Eigen::Vector3d hit = origin.cast<double>() + depth * ray.cast<double>();
      if (hit.z() < options.min_point_height_m || hit.z() > options.max_point_height_m) continue;
      if ((hit.head<2>() - camera_xy).norm() > reach) continue;
      Bin* bin = bin_at(hit.head<2>().dot(direction));
      if (bin && bin->last_empty_row != k) ++bin->empty_rows, bin->last_empty_row = k;
    }
  }
  double total = 0.0, over = 0.0;
  for (const auto& [from, bins] : pieces) {
    for (const Bin& bin : bins) {
      total += 1.0;
      if (bin.over || (!bin.answered && bin.empty_rows >= 2)) over += 1.0;
    }
  }
  return over / total;
}

}  // namespace

std::vector<WallMeasurement> DetectWalls(const Frame& frame, const std::vector<std::uint8_t>& mask,
                                         const CameraIntrinsics& camera, const Eigen::Vector2d& camera_xy,
                                         const WallDetectorOptions& options) {
  const int height = frame.height, width = frame.width;
  // Columns at a fixed angular spacing: a row yields as many points at 640x480 as at 320x240,
  // so that min_inliers and the RANSAC iterations mean the same at any image size.
  const int step = std::max(1, static_cast<int>(std::lround(camera.PixelsForAngle(options.column_spacing_deg * kDegree))));
  std::vector<RowLine> lines;
  std::vector<RowView> row_views(static_cast<std::size_t>(options.rows_sampled));
  const bool check_seen_over = options.seen_over_share < 1.0;
  const bool check_empty = check_seen_over && options.seen_over_empty_incidence_deg > 0.0;
  for (int k = 0; k < options.rows_sampled; ++k) {
    const double fraction =
        options.rows_sampled == 1
            ? options.top_row_fraction
            : options.top_row_fraction + (options.bottom_row_fraction - options.top_row_fraction) *
                                             k / (options.rows_sampled - 1);
    const int v = std::clamp(static_cast<int>(std::lround(fraction * (height - 1))), 0, height - 1);
    std::vector<Eigen::Vector2d> points;
    RowView& view = row_views[static_cast<std::size_t>(k)];
    for (int u = 0; u < width; u += step) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      if (!mask.empty() && mask[i]) continue;
      if (!frame.Valid(i)) {
        // Nothing read, or only beyond the cloud's range (a reading nearer than it is something).
        if (check_empty && (frame.raw[i] == 0 || frame.raw[i] > frame.valid_to)) {
          view.empty_rays.push_back((*frame.rays)[i]);
        }
        continue;
      }
      const Eigen::Vector3f p = frame.Point(i);
      if (p.z() < options.min_point_height_m || p.z() > options.max_point_height_m) continue;
      points.emplace_back(p.x(), p.y());
    }
    if (check_seen_over) view.points = points;
    FitRow(k, std::move(points), options, &lines);
  }

  // Group the row lines by parameter proximity, longest evidence first.
  std::vector<const RowLine*> order;
  for (const RowLine& line : lines) order.push_back(&line);
  std::stable_sort(order.begin(), order.end(), [](const RowLine* a, const RowLine* b) {
    return a->points.size() > b->points.size();
  });
  std::vector<Group> groups;
  for (const RowLine* line : order) {
    Group* home = nullptr;
    for (Group& g : groups) {
      if (Near(g.mean, line->line, options)) {
        home = &g;
        break;
      }
    }
    if (!home) {
      groups.push_back({{line}, line->line});
    } else {
      home->members.push_back(line);
    }
  }

  std::vector<WallMeasurement> walls;
  for (const Group& group : groups) {
    if (static_cast<int>(group.members.size()) < options.min_group_lines) continue;
    // The wall's parameters from all of the group's points together (the paper averages the
    // lines' parameters; a joint fit weighs each row by its evidence).
    std::vector<Eigen::Vector2d> points;
    for (const RowLine* member : group.members) {
      points.insert(points.end(), member->points.begin(), member->points.end());
    }
    const Eigen::Map<const Eigen::Matrix2Xd> matrix(points.front().data(), 2,
                                                    static_cast<Eigen::Index>(points.size()));
    const auto fit = FitLine(matrix);
    if (!fit) continue;
    WallMeasurement wall;
    wall.line = *fit;
    wall.lines = static_cast<int>(group.members.size());
    wall.points = static_cast<int>(points.size());
    const Eigen::Vector2d direction = fit->direction();
    // Each row's run is contiguous; their union along the wall is what its points cover.
    std::vector<std::pair<double, double>> spans;
    for (const RowLine* member : group.members) {
      double low = 1e18, high = -1e18;
      for (const auto& p : member->points) low = std::min(low, p.dot(direction)), high = std::max(high, p.dot(direction));
      spans.emplace_back(low, high);
    }
    std::sort(spans.begin(), spans.end());
    const Eigen::Vector2d foot = fit->rho * fit->normal();
    for (const auto& [low, high] : spans) {
      if (!wall.pieces.empty() && low <= direction.dot(wall.pieces.back().to) + options.max_gap_m) {
        if (high > direction.dot(wall.pieces.back().to)) wall.pieces.back().to = foot + high * direction;
      } else {
        wall.pieces.push_back({foot + low * direction, foot + high * direction});
      }
    }
    wall.from = wall.pieces.front().from;
    wall.to = wall.pieces.back().to;
    if (check_seen_over) {
      int top_row = options.rows_sampled;
      for (const RowLine* member : group.members) top_row = std::min(top_row, member->row);
      double reach = 0.0;  // the farthest of the line's own readings from the camera
      for (const Eigen::Vector2d& p : points) reach = std::max(reach, (p - camera_xy).norm());
      if (SeenOverShare(wall, top_row, row_views, frame.origin, reach, options) > options.seen_over_share) {
        continue;
      }
    }
    walls.push_back(wall);
  }
  return walls;
}

}  // namespace roomslam::frontend_internal
