#pragma once
/// \file
/// The pinhole-plus-distortion camera model of Intel RealSense streams (the SDK's rs2_intrinsics),
/// and the facts of the L515 set-up the paper recorded with: a 960 × 540 colour stream with the
/// depth aligned to it, in the L515's depth unit of 0.25 mm.

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include "agrimot/core/error.hpp"

namespace agrimot::l515 {

/// Width of the paper's colour stream; aligned depth and the organized cloud share it.
inline constexpr int color_aligned_width = 960;
/// Height of the paper's colour stream.
inline constexpr int color_aligned_height = 540;
/// Metres per depth count on the L515 (the SDK's depth scale; fixed at 0.25 mm on the L500
/// series, where D400 cameras default to 1 mm).
inline constexpr double default_depth_scale = 0.00025;

/// The distortion models deprojection supports; the values are the SDK's rs2_distortion numbers.
enum class DistortionModel : int {
  none = 0,                   ///< RS2_DISTORTION_NONE: a plain pinhole
  inverse_brown_conrady = 2,  ///< RS2_DISTORTION_INVERSE_BROWN_CONRADY
  brown_conrady = 4,          ///< RS2_DISTORTION_BROWN_CONRADY (the L515 colour stream)
};

/// One stream's intrinsics, field for field as rs2_intrinsics, plus the depth scale of the depth
/// values that accompany it. Pixel (0, 0) is the centre of the top-left pixel; x right, y down,
/// z forward, metres.
struct Intrinsics {
  int width = color_aligned_width;
  int height = color_aligned_height;
  double fx = 0;   ///< focal length in pixel widths
  double fy = 0;   ///< focal length in pixel heights
  double ppx = 0;  ///< principal point, pixels from the left edge
  double ppy = 0;  ///< principal point, pixels from the top edge
  DistortionModel model = DistortionModel::none;
  std::array<double, 5> coeffs{};            ///< k1, k2, p1, p2, k3 (the SDK's order)
  double depth_scale = default_depth_scale;  ///< metres per depth count
};

/// The SDK's name of a model, as rs2_distortion_to_string writes it ("Brown Conrady", ...).
inline const char* to_string(DistortionModel model) noexcept {
  switch (model) {
    case DistortionModel::none:
      return "None";
    case DistortionModel::inverse_brown_conrady:
      return "Inverse Brown Conrady";
    case DistortionModel::brown_conrady:
      return "Brown Conrady";
  }
  return "None";
}

/// The model with rs2_distortion number `value`; InvalidArgument for the models deprojection
/// cannot invert (modified Brown-Conrady, F-theta, Kannala-Brandt) and for unknown numbers.
inline DistortionModel distortion_model_from_rs2(int value) {
  switch (value) {
    case 0:
      return DistortionModel::none;
    case 2:
      return DistortionModel::inverse_brown_conrady;
    case 4:
      return DistortionModel::brown_conrady;
    default:
      throw InvalidArgument(
          "rs2_distortion " + std::to_string(value) +
          " is not one of none (0), inverse_brown_conrady (2), brown_conrady (4)");
  }
}

/// Throws InvalidArgument naming the first field that is out of range: a positive size, finite
/// positive focal lengths and depth scale, finite principal point and coefficients.
inline void validate(const Intrinsics& in) {
  const auto fail = [](const std::string& what) { throw InvalidArgument("Intrinsics: " + what); };
  if (in.width <= 0 || in.height <= 0) {
    fail("width and height must be positive, got " + std::to_string(in.width) + " x " +
         std::to_string(in.height));
  }
  const auto positive = [&](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) fail(std::string(name) + " must be finite and > 0");
  };
  positive(in.fx, "fx");
  positive(in.fy, "fy");
  positive(in.depth_scale, "depth_scale");
  if (!std::isfinite(in.ppx) || !std::isfinite(in.ppy)) fail("ppx and ppy must be finite");
  for (std::size_t i = 0; i < in.coeffs.size(); ++i) {
    if (!std::isfinite(in.coeffs[i])) fail("coeffs[" + std::to_string(i) + "] is not finite");
  }
  const int m = static_cast<int>(in.model);
  if (m != 0 && m != 2 && m != 4) fail("model " + std::to_string(m) + " is not supported");
}

/// Intrinsics from any struct with rs2_intrinsics' members (width, height, ppx, ppy, fx, fy,
/// model, coeffs[5]) — rs2_intrinsics itself, with no build dependency on librealsense.
template <class Rs2Intrinsics>
Intrinsics from_rs2_intrinsics(const Rs2Intrinsics& rs, double depth_scale = default_depth_scale) {
  Intrinsics in;
  in.width = rs.width;
  in.height = rs.height;
  in.fx = rs.fx;
  in.fy = rs.fy;
  in.ppx = rs.ppx;
  in.ppy = rs.ppy;
  in.model = distortion_model_from_rs2(static_cast<int>(rs.model));
  for (std::size_t i = 0; i < in.coeffs.size(); ++i) in.coeffs[i] = rs.coeffs[i];
  in.depth_scale = depth_scale;
  validate(in);
  return in;
}

}  // namespace agrimot::l515
