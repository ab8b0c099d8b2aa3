#pragma once
/// \file
/// 16-bit depth images (CV_16UC1, one count per depth unit, 0 = no return): read from PNG, TIFF or
/// PGM, and made from an organized cloud's z. Deprojection into a cloud is agrimot::l515's
/// deproject_depth(intrinsics, mat.ptr<std::uint16_t>(), mat.cols, mat.rows, mat.step1()).

#include <cmath>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/perception/point_cloud.hpp"

namespace agrimot::opencv {

/// Reads a single-channel 16-bit depth image, as cv::imread(IMREAD_UNCHANGED) decodes it (PGM's
/// big-endian samples come out as values). Throws ParseError when the file cannot be read or
/// holds anything else.
inline cv::Mat read_depth_image(const std::string& path) {
  cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw ParseError(path, 0, "cv::imread cannot read the image");
  if (image.type() != CV_16UC1) {
    throw ParseError(path, 0,
                     "a depth image is CV_16UC1; this one is " + cv::typeToString(image.type()));
  }
  return image;
}

/// The CV_16UC1 depth image of `cloud`: round(z / depth_scale) where the point is valid, 0
/// elsewhere. Throws InvalidArgument when depth_scale is not finite and positive or a valid z
/// does not fit 16 bits.
template <class Scalar>
cv::Mat depth_from_cloud(const PointCloudView<Scalar>& cloud, double depth_scale) {
  if (!(depth_scale > 0) || !std::isfinite(depth_scale)) {
    throw InvalidArgument("depth_from_cloud: depth_scale must be finite and > 0");
  }
  cv::Mat depth(cloud.height(), cloud.width(), CV_16UC1, cv::Scalar(0));
  for (int row = 0; row < cloud.height(); ++row) {
    auto* out = depth.ptr<std::uint16_t>(row);
    for (int col = 0; col < cloud.width(); ++col) {
      if (!cloud.valid(row, col)) continue;
      const double counts =
          std::round(static_cast<double>(cloud.point(row, col).z()) / depth_scale);
      if (counts > 65535) {
        throw InvalidArgument("depth_from_cloud: z at (" + std::to_string(row) + ", " +
                              std::to_string(col) + ") exceeds 65535 depth units");
      }
      out[col] = static_cast<std::uint16_t>(counts);
    }
  }
  return depth;
}

}  // namespace agrimot::opencv
