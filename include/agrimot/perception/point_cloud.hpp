#pragma once
/// \file
/// Organized (image-structured) point clouds: a non-owning view and an owning container.

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "agrimot/core/error.hpp"

namespace agrimot {

/// Non-owning view of an organized H × W cloud of XYZ points in the camera frame (metres).
/// Each point is three consecutive Scalars x, y, z; consecutive points of a row lie
/// `point_stride` Scalars apart and consecutive rows `row_stride` Scalars apart, so padded
/// layouts (XYZRGB, cv::Mat rows with a step) are viewed without copying.
template <class Scalar>
class PointCloudView {
 public:
  using Point = Eigen::Matrix<Scalar, 3, 1>;

  /// `row_stride` < 0 means tightly packed rows (width * point_stride).
  PointCloudView(const Scalar* data, int width, int height, std::ptrdiff_t point_stride = 3,
                 std::ptrdiff_t row_stride = -1)
      : data_(data),
        width_(width),
        height_(height),
        point_stride_(point_stride),
        row_stride_(row_stride < 0 ? point_stride * width : row_stride) {
    if (width < 0 || height < 0) throw InvalidArgument("PointCloudView: negative size");
    if (data == nullptr && width * height > 0) throw InvalidArgument("PointCloudView: null data");
    if (point_stride < 3) throw InvalidArgument("PointCloudView: point_stride must be >= 3");
    if (row_stride_ < point_stride_ * width) {
      throw InvalidArgument("PointCloudView: row_stride smaller than a row of points");
    }
  }

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  std::size_t size() const noexcept {
    return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  }

  /// The point at image row `row`, column `col` (unchecked, like Eigen's operator()).
  Point point(int row, int col) const noexcept {
    const Scalar* p = data_ + row * row_stride_ + col * point_stride_;
    return Point(p[0], p[1], p[2]);
  }

  /// A point is valid when every coordinate is finite and it lies in front of the camera (z > 0).
  static bool is_valid(const Point& p) noexcept {
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()) && p.z() > 0;
  }

  bool valid(int row, int col) const noexcept { return is_valid(point(row, col)); }

 private:
  const Scalar* data_;
  int width_;
  int height_;
  std::ptrdiff_t point_stride_;
  std::ptrdiff_t row_stride_;
};

/// Owning organized cloud, tightly packed x, y, z per point, row-major; new points are NaN.
template <class Scalar>
class PointCloud {
 public:
  using Point = Eigen::Matrix<Scalar, 3, 1>;

  PointCloud() = default;
  PointCloud(int width, int height)
      : width_(checked(width)),
        height_(checked(height)),
        xyz_(3 * static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_),
             std::numeric_limits<Scalar>::quiet_NaN()) {}

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  std::size_t size() const noexcept { return xyz_.size() / 3; }

  Point point(int row, int col) const noexcept {
    const Scalar* p = at(row, col);
    return Point(p[0], p[1], p[2]);
  }
  void set(int row, int col, const Point& p) noexcept {
    Scalar* q = at(row, col);
    q[0] = p.x();
    q[1] = p.y();
    q[2] = p.z();
  }
  bool valid(int row, int col) const noexcept {
    return PointCloudView<Scalar>::is_valid(point(row, col));
  }

  /// Raw storage: 3 * width * height Scalars.
  Scalar* data() noexcept { return xyz_.data(); }
  const Scalar* data() const noexcept { return xyz_.data(); }

  PointCloudView<Scalar> view() const {
    return PointCloudView<Scalar>(xyz_.data(), width_, height_);
  }

 private:
  static int checked(int n) {
    if (n < 0) throw InvalidArgument("PointCloud: negative size");
    return n;
  }
  Scalar* at(int row, int col) noexcept { return xyz_.data() + 3 * (row * width_ + col); }
  const Scalar* at(int row, int col) const noexcept {
    return xyz_.data() + 3 * (row * width_ + col);
  }

  int width_ = 0;
  int height_ = 0;
  std::vector<Scalar> xyz_;
};

using PointCloudViewf = PointCloudView<float>;
using PointCloudViewd = PointCloudView<double>;
using PointCloudf = PointCloud<float>;
using PointCloudd = PointCloud<double>;

}  // namespace agrimot
