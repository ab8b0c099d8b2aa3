#pragma once
/// \file
/// Organized clouds as cv::Mat: a CV_32FC3 (or C4, or CV_64F) Mat viewed as a PointCloudView
/// without copying, through its row step, and PointCloud storage shown to OpenCV as a Mat.

#include <cstddef>
#include <string>
#include <type_traits>

#include <opencv2/core.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/perception/point_cloud.hpp"

namespace agrimot::opencv {
namespace detail {

template <class Scalar>
constexpr int cv_depth() noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "clouds are float (CV_32F) or double (CV_64F)");
  return std::is_same_v<Scalar, float> ? CV_32F : CV_64F;
}

}  // namespace detail

/// A view of `mat`'s points without copying: 3 or 4 channels of Scalar (x, y, z first), rows
/// `mat.step` bytes apart (so ROIs and padded rows work). The view borrows mat's data: keep the
/// Mat alive while the view is in use. An empty Mat (of any type) gives an empty view; other
/// types throw InvalidArgument.
template <class Scalar = float>
PointCloudView<Scalar> cloud_view(const cv::Mat& mat) {
  if (mat.empty()) return PointCloudView<Scalar>(nullptr, 0, 0);
  if (mat.dims > 2 || mat.depth() != detail::cv_depth<Scalar>() ||
      (mat.channels() != 3 && mat.channels() != 4)) {
    throw InvalidArgument("cloud_view: expected a 2-D Mat of 3 or 4 " +
                          std::string(std::is_same_v<Scalar, float> ? "CV_32F" : "CV_64F") +
                          " channels, got type " + cv::typeToString(mat.type()));
  }
  if (mat.step[0] % sizeof(Scalar) != 0) {
    throw InvalidArgument("cloud_view: the row step is not a whole number of values");
  }
  return PointCloudView<Scalar>(mat.ptr<Scalar>(), mat.cols, mat.rows, mat.channels(),
                                static_cast<std::ptrdiff_t>(mat.step[0] / sizeof(Scalar)));
}

/// A Mat (CV_32FC3 for float, CV_64FC3 for double) over `cloud`'s storage, without copying:
/// writes through either show in both. Valid while `cloud` lives and is not reassigned.
template <class Scalar>
cv::Mat mat_view(PointCloud<Scalar>& cloud) {
  return cv::Mat(cloud.height(), cloud.width(), CV_MAKETYPE(detail::cv_depth<Scalar>(), 3),
                 cloud.data());
}

/// A new CV_32FC3 / CV_64FC3 Mat holding the points of `view` (whatever its strides).
template <class Scalar>
cv::Mat to_mat(const PointCloudView<Scalar>& view) {
  cv::Mat mat(view.height(), view.width(), CV_MAKETYPE(detail::cv_depth<Scalar>(), 3));
  for (int row = 0; row < view.height(); ++row) {
    auto* out = mat.ptr<cv::Vec<Scalar, 3>>(row);
    for (int col = 0; col < view.width(); ++col) {
      const auto p = view.point(row, col);
      out[col] = cv::Vec<Scalar, 3>(p.x(), p.y(), p.z());
    }
  }
  return mat;
}

/// A new PointCloud holding the points of `mat` (see cloud_view for the types accepted).
template <class Scalar = float>
PointCloud<Scalar> to_point_cloud(const cv::Mat& mat) {
  const PointCloudView<Scalar> view = cloud_view<Scalar>(mat);
  PointCloud<Scalar> cloud(view.width(), view.height());
  for (int row = 0; row < view.height(); ++row) {
    for (int col = 0; col < view.width(); ++col) cloud.set(row, col, view.point(row, col));
  }
  return cloud;
}

}  // namespace agrimot::opencv
