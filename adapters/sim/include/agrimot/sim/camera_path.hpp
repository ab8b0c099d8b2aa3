#pragma once
/// \file
/// The paper's semi-cylindrical camera path (§2.2): height levels, each a semicircle of
/// viewpoints around the stem on the robot side, the camera looking at the stem axis.

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "agrimot/core/error.hpp"
#include "agrimot/dataset/sequence.hpp"

namespace agrimot {
namespace sim {

/// The path's geometry. The paper gives the stem distance (~0.6 m) and the radius (0.3 m); the
/// heights are this simulator's choice (docs/simulation.md).
struct CameraPathConfig {
  Eigen::Vector2d stem{0.0, -0.6};  ///< stem axis (x, y), robot frame, metres
  double radius = 0.3;              ///< semicircle radius, metres
  double first_height = 0.5;        ///< z of the first level, metres
  double height_spacing = 0.1;      ///< between levels, metres
  int heights = 10;                 ///< levels
  int viewpoints = 10;              ///< per level, both ends of the semicircle included
  double frame_interval = 1.0;      ///< seconds between consecutive frames' stamps

  void check() const {
    if (heights < 1 || viewpoints < 2) {
      throw InvalidArgument("CameraPathConfig: need heights >= 1 and viewpoints >= 2, got " +
                            std::to_string(heights) + " and " + std::to_string(viewpoints));
    }
    if (!(radius > 0) || !std::isfinite(radius) || !stem.allFinite() ||
        !std::isfinite(first_height) || !std::isfinite(height_spacing) || !(frame_interval >= 0) ||
        !std::isfinite(frame_interval)) {
      throw InvalidArgument("CameraPathConfig: radius must be > 0, everything finite");
    }
  }
};

/// Camera → robot pose of a camera at `position` whose optical axis (z) points at `target`, with
/// image x to the right and y down and no roll: image "up" is robot +z. The view direction must
/// not be vertical.
inline Eigen::Isometry3d look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = target - position;
  const Eigen::Vector3d down(0, 0, -1);
  const Eigen::Vector3d x = down.cross(z);
  if (!(x.norm() > 1e-9 * z.norm())) {
    throw InvalidArgument("look_at: the view direction must not be vertical");
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(2) = z.normalized();
  T.linear().col(0) = x.normalized();
  T.linear().col(1) = T.linear().col(2).cross(T.linear().col(0));
  T.translation() = position;
  return T;
}

/// The frames of the path: level h (1-based height_step) at z = first_height + (h − 1) ·
/// height_spacing; its viewpoints at angles 0, π/(n − 1), …, π from the +x axis on the robot side
/// (y > stem y), swept in alternate directions at successive levels: levels 1, 3, … from 0 to π,
/// levels 2, 4, … back from π to 0.
/// Frames are indexed 1, 2, … and stamped (index − 1) · frame_interval.
inline std::vector<SequenceFrame> camera_path(const CameraPathConfig& config) {
  config.check();
  std::vector<SequenceFrame> frames;
  frames.reserve(static_cast<std::size_t>(config.heights) *
                 static_cast<std::size_t>(config.viewpoints));
  constexpr double pi = 3.141592653589793;
  for (int h = 0; h < config.heights; ++h) {
    const double z = config.first_height + h * config.height_spacing;
    const Eigen::Vector3d target(config.stem.x(), config.stem.y(), z);
    for (int i = 0; i < config.viewpoints; ++i) {
      const int step = h % 2 == 0 ? i : config.viewpoints - 1 - i;
      const double angle = pi * step / (config.viewpoints - 1);
      const Eigen::Vector3d position =
          target + config.radius * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
      SequenceFrame f;
      f.index = static_cast<std::int64_t>(frames.size()) + 1;
      f.stamp = static_cast<double>(frames.size()) * config.frame_interval;
      f.height_step = h + 1;
      f.T_rob_cam = look_at(position, target);
      frames.push_back(f);
    }
  }
  return frames;
}

}  // namespace sim
}  // namespace agrimot
