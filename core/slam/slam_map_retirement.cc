// The retirement of a room's visit into landmark priors (not in the paper): what keeps a room's
// graph to one visit however often the room is revisited.

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/slam/slam_map.h"

namespace roomslam {

void SlamMap::RetireVisit(int room_id, double sigma_rho, double sigma_theta, std::size_t keep_newest,
                          const std::map<int, Eigen::Matrix2d>* wall_marginals,
                          const std::map<int, Eigen::Matrix2d>* object_marginals) {
  ROOMSLAM_CHECK(room_id >= 0 && room_id < static_cast<int>(rooms.size()));
  Room& room = rooms[room_id];
  const std::size_t active = room.keyframes.size() - room.active_from;
  std::size_t to_retire = active > keep_newest ? active - keep_newest : 0;
  const Eigen::Matrix2d wall_q_inverse =
      Eigen::Vector2d(1.0 / (sigma_rho * sigma_rho), 1.0 / (sigma_theta * sigma_theta)).asDiagonal();
  for (; room.active_from < room.keyframes.size() && to_retire > 0; ++room.active_from, --to_retire) {
    Keyframe& kf = keyframes[room.keyframes[room.active_from]];
    kf.retired = true;
    const Pose2& r = kf.pose;
    for (const WallObservation& o : kf.walls) {
      Wall& wall = walls[o.wall];
      if (wall_marginals && wall_marginals->count(o.wall)) continue;
      // d h / d (rho, theta) for eq. (2): [[1, x sin(theta) - y cos(theta)], [0, 1]].
      Eigen::Matrix2d j;
      j << 1.0, r.x() * std::sin(wall.line.theta) - r.y() * std::cos(wall.line.theta), 0.0, 1.0;
      wall.prior_information += j.transpose() * wall_q_inverse * j;
      wall.prior = wall.line;
    }
    for (const ObjectObservation& o : kf.objects) {
      Object& object = objects[o.object];
      if (object_marginals && object_marginals->count(o.object)) continue;
      // d g / d o for eq. (1) is R^-1: the information in the world frame is R Q^-1 R^T.
      const Eigen::Matrix2d rotation = r.rotation();
      object.prior_information += rotation * ObservationCovariance(kf, o).inverse() * rotation.transpose();
      object.prior = object.position;
    }
  }
  const auto information = [](const Eigen::Matrix2d& covariance) {
    const Eigen::Matrix2d symmetric = 0.5 * (covariance + covariance.transpose());
    return Eigen::Matrix2d(symmetric.inverse());
  };
  if (wall_marginals) {
    for (const auto& [w, covariance] : *wall_marginals) {
      walls[w].prior = walls[w].line;
      walls[w].prior_information = information(covariance);
    }
  }
  if (object_marginals) {
    for (const auto& [o, covariance] : *object_marginals) {
      objects[o].prior = objects[o].position;
      objects[o].prior_information = information(covariance);
    }
  }
}

void SlamMap::RecentrePriors() {
  for (Wall& wall : walls) wall.prior = wall.line;
  for (Object& object : objects) object.prior = object.position;
}

void SlamMap::CarryVirtualWalls(const std::vector<Pose2>& poses_before) {
  std::vector<bool> carried(walls.size(), false);
  for (const Room& room : rooms) {
    if (room.merged_into >= 0 || room.keyframes.empty()) continue;
    Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();
    double sine = 0.0, cosine = 0.0;
    for (const int k : room.keyframes) {
      from += poses_before[k].translation();
      to += keyframes[k].pose.translation();
      const double turn = keyframes[k].pose.theta() - poses_before[k].theta();
      sine += std::sin(turn), cosine += std::cos(turn);
    }
    const double n = static_cast<double>(room.keyframes.size());
    const Pose2 turned(Eigen::Vector2d::Zero(), std::atan2(sine, cosine));
    const Pose2 motion(to / n - turned * (from / n), turned.theta());
    for (const int w : room.walls) {
      if (walls[w].real || carried[w]) continue;
      walls[w].line = WallInWorldFrame(walls[w].line, motion);
      carried[w] = true;
    }
  }
}

}  // namespace roomslam
