#pragma once
/// \file
/// Pixel ↔ point as librealsense computes it (rs2_deproject_pixel_to_point and
/// rs2_project_point_to_pixel, for the none, brown_conrady and inverse_brown_conrady models), and
/// a uint16 depth image as an organized cloud. The SDK works in float; this works in double, so
/// results agree with the SDK's to float rounding.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "agrimot/core/error.hpp"
#include "agrimot/l515/intrinsics.hpp"
#include "agrimot/perception/point_cloud.hpp"

namespace agrimot::l515 {
namespace detail {

/// Iterations of the SDK's fixed-point undistortion (librealsense's empirically chosen 10).
inline constexpr int undistort_iterations = 10;

/// The ray (x, y, 1) through pixel (u, v): the point at depth 1. Unchecked.
inline Eigen::Vector2d pixel_ray(const Intrinsics& in, double u, double v) noexcept {
  const double xo = (u - in.ppx) / in.fx;
  const double yo = (v - in.ppy) / in.fy;
  double x = xo;
  double y = yo;
  const auto& k = in.coeffs;  // k1 k2 p1 p2 k3
  if (in.model == DistortionModel::none) return {x, y};
  // Solve distorted = f(undistorted) by fixed-point iteration on
  //   (x, y) = ((xo, yo) - tangential) / radial,  radial = 1 + k1 r² + k2 r⁴ + k3 r⁶,
  // where brown_conrady takes the tangential term at (x, y) and inverse_brown_conrady at the
  // radially scaled (x, y) · radial, both with r² = x² + y², as the SDK's projection applies them.
  const bool inverse = in.model == DistortionModel::inverse_brown_conrady;
  for (int i = 0; i < undistort_iterations; ++i) {
    const double r2 = x * x + y * y;
    const double radial = 1 + ((k[4] * r2 + k[1]) * r2 + k[0]) * r2;
    const double tx = inverse ? x * radial : x;
    const double ty = inverse ? y * radial : y;
    const double dx = 2 * k[2] * tx * ty + k[3] * (r2 + 2 * tx * tx);
    const double dy = 2 * k[3] * tx * ty + k[2] * (r2 + 2 * ty * ty);
    x = (xo - dx) / radial;
    y = (yo - dy) / radial;
  }
  return {x, y};
}

/// Pixel of the point (x, y, 1), distorted as the SDK's projection does. Unchecked.
inline Eigen::Vector2d ray_pixel(const Intrinsics& in, double x, double y) noexcept {
  if (in.model != DistortionModel::none) {
    const auto& k = in.coeffs;
    const double r2 = x * x + y * y;
    const double radial = 1 + k[0] * r2 + k[1] * r2 * r2 + k[4] * r2 * r2 * r2;
    // brown_conrady: tangential terms at the undistorted point; inverse_brown_conrady: at the
    // radially distorted one.
    const bool inverse = in.model == DistortionModel::inverse_brown_conrady;
    const double tx = inverse ? x * radial : x;
    const double ty = inverse ? y * radial : y;
    const double dx = x * radial + 2 * k[2] * tx * ty + k[3] * (r2 + 2 * tx * tx);
    const double dy = y * radial + 2 * k[3] * tx * ty + k[2] * (r2 + 2 * ty * ty);
    x = dx;
    y = dy;
  }
  return {x * in.fx + in.ppx, y * in.fy + in.ppy};
}

}  // namespace detail

/// The camera-frame point (metres) seen at pixel (u, v) at depth `depth_m` (its z), as
/// rs2_deproject_pixel_to_point computes it. Throws InvalidArgument for invalid intrinsics,
/// non-finite input or a negative depth.
inline Eigen::Vector3d deproject(const Intrinsics& in, double u, double v, double depth_m) {
  validate(in);
  if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(depth_m) || depth_m < 0) {
    throw InvalidArgument("deproject: pixel and depth must be finite, depth >= 0");
  }
  const Eigen::Vector2d ray = detail::pixel_ray(in, u, v);
  return {depth_m * ray.x(), depth_m * ray.y(), depth_m};
}

/// The pixel (u, v) at which the camera-frame point `p` appears, as rs2_project_point_to_pixel
/// computes it. Throws InvalidArgument for invalid intrinsics, a non-finite point or p.z() <= 0.
inline Eigen::Vector2d project(const Intrinsics& in, const Eigen::Vector3d& p) {
  validate(in);
  if (!p.allFinite() || !(p.z() > 0)) {
    throw InvalidArgument("project: the point must be finite and in front of the camera (z > 0)");
  }
  return detail::ray_pixel(in, p.x() / p.z(), p.y() / p.z());
}

/// The organized cloud of a width × height uint16 depth image (row-major; rows `row_stride`
/// values apart, -1 for width) in the camera frame of `in`, whose size it must have: pixel
/// (row, col) = deproject(in, col, row, depth · in.depth_scale); depth 0 (no return) gives NaN.
inline PointCloud<float> deproject_depth(const Intrinsics& in, const std::uint16_t* depth,
                                         int width, int height, std::ptrdiff_t row_stride = -1) {
  validate(in);
  if (width != in.width || height != in.height) {
    throw InvalidArgument("deproject_depth: a " + std::to_string(width) + " x " +
                          std::to_string(height) + " depth image for " + std::to_string(in.width) +
                          " x " + std::to_string(in.height) + " intrinsics");
  }
  if (depth == nullptr) throw InvalidArgument("deproject_depth: null depth image");
  if (row_stride < 0) row_stride = width;
  if (row_stride < width) throw InvalidArgument("deproject_depth: row_stride below width");
  PointCloud<float> cloud(width, height);
  float* out = cloud.data();
  for (int row = 0; row < height; ++row, out += 3 * static_cast<std::ptrdiff_t>(width)) {
    const std::uint16_t* d = depth + row * row_stride;
    for (int col = 0; col < width; ++col) {
      if (d[col] == 0) continue;  // the cloud starts NaN
      const double z = d[col] * in.depth_scale;
      const Eigen::Vector2d ray = detail::pixel_ray(in, col, row);
      float* p = out + 3 * static_cast<std::ptrdiff_t>(col);
      p[0] = static_cast<float>(z * ray.x());
      p[1] = static_cast<float>(z * ray.y());
      p[2] = static_cast<float>(z);
    }
  }
  return cloud;
}

}  // namespace agrimot::l515
