#pragma once
/// \file
/// The clouds of a sequence merged in the robot frame and thinned to one point per voxel: the
/// backdrop against which a world model is shown (paper, Figure 8).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agrimot/core/error.hpp"
#include "agrimot/perception/point_cloud.hpp"
#include "agrimot/perception/roi.hpp"

namespace agrimot {

/// Points gathered from many clouds into cubic voxels; each voxel reports the mean of its points.
class VoxelCloud {
 public:
  /// Voxels of edge `voxel_size` (metres); points outside `region` (robot frame) are left out.
  /// Throws InvalidArgument unless voxel_size is finite and > 0.
  explicit VoxelCloud(double voxel_size, const Roid& region = Roid{})
      : voxel_size_(voxel_size), region_(region) {
    if (!(std::isfinite(voxel_size) && voxel_size > 0)) {
      throw InvalidArgument("VoxelCloud: voxel_size must be finite and > 0");
    }
    region_.check();
  }

  /// Adds the valid points of a camera-frame cloud, taken to the robot frame by T_rob_cam.
  void add(const PointCloudView<float>& cloud, const Eigen::Isometry3d& T_rob_cam) {
    for (int row = 0; row < cloud.height(); ++row) {
      for (int col = 0; col < cloud.width(); ++col) {
        const Eigen::Vector3f p = cloud.point(row, col);
        if (!PointCloudView<float>::is_valid(p)) continue;
        add(T_rob_cam * p.cast<double>());
      }
    }
  }

  /// Adds one robot-frame point.
  void add(const Eigen::Vector3d& p) {
    if (!region_.contains(p)) return;
    const Eigen::Vector3d cell = (p / voxel_size_).array().floor();
    if ((cell.array().abs() >= double(half_range)).any()) return;
    const auto code = [](double c) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(c) + half_range);
    };
    const std::uint64_t key = (code(cell.x()) << 42) | (code(cell.y()) << 21) | code(cell.z());
    Sum& s = voxels_[key];
    s.sum += p;
    ++s.count;
  }

  /// Number of occupied voxels.
  std::size_t size() const { return voxels_.size(); }

  /// The mean point of every occupied voxel, ordered by voxel (x, then y, then z index).
  std::vector<Eigen::Vector3d> points() const {
    std::vector<std::pair<std::uint64_t, Eigen::Vector3d>> sorted;
    sorted.reserve(voxels_.size());
    for (const auto& [key, s] : voxels_) {
      sorted.emplace_back(key, s.sum / static_cast<double>(s.count));
    }
    std::sort(sorted.begin(), sorted.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Eigen::Vector3d> out;
    out.reserve(sorted.size());
    for (const auto& entry : sorted) out.push_back(entry.second);
    return out;
  }

 private:
  /// Voxel indices lie in (-half_range, half_range): 21 bits per axis, ±5 km at 5 mm.
  static constexpr std::int64_t half_range = std::int64_t(1) << 20;

  struct Sum {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::int64_t count = 0;
  };

  double voxel_size_;
  Roid region_;
  std::unordered_map<std::uint64_t, Sum> voxels_;
};

}  // namespace agrimot
