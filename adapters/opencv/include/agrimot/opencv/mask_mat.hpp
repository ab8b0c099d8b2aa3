#pragma once
/// \file
/// Binary masks as cv::Mat (CV_8UC1, non-zero is true) and as image files read with cv::imread.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/perception/mask.hpp"

namespace agrimot::opencv {

/// A full-frame Mask of a single-channel 8-bit Mat (non-zero pixels are true). Throws
/// InvalidArgument for any other type.
inline Mask mask_from_mat(const cv::Mat& mat) {
  if (mat.dims > 2 || mat.type() != CV_8UC1) {
    throw InvalidArgument("mask_from_mat: expected a CV_8UC1 Mat, got type " +
                          cv::typeToString(mat.type()));
  }
  std::vector<std::uint8_t> pixels(mat.total());
  for (int row = 0; row < mat.rows; ++row) {
    const std::uint8_t* in = mat.ptr<std::uint8_t>(row);
    std::copy(in, in + mat.cols, pixels.begin() + static_cast<std::ptrdiff_t>(row) * mat.cols);
  }
  return Mask(mat.rows, mat.cols, std::move(pixels));
}

/// The frame of `mask` as a CV_8UC1 Mat: 255 where true, 0 elsewhere.
inline cv::Mat mask_to_mat(const Mask& mask) {
  cv::Mat mat(mask.frame_height(), mask.frame_width(), CV_8UC1, cv::Scalar(0));
  const auto& r = mask.region();
  for (int row = r.y; row < r.y + r.h; ++row) {
    auto* out = mat.ptr<std::uint8_t>(row);
    for (int col = r.x; col < r.x + r.w; ++col) out[col] = mask(row, col) ? 255 : 0;
  }
  return mat;
}

/// Reads a mask image (PNG, or any format cv::imread reads): one channel of 8 or 16 bits,
/// non-zero pixels true. Throws ParseError when the file cannot be read or is not such an image.
inline Mask read_mask_image(const std::string& path) {
  const cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw ParseError(path, 0, "cv::imread cannot read the image");
  if (image.channels() != 1 || (image.depth() != CV_8U && image.depth() != CV_16U)) {
    throw ParseError(
        path, 0,
        "a mask has one channel of 8 or 16 bits; this image is " + cv::typeToString(image.type()));
  }
  cv::Mat binary;
  cv::compare(image, 0, binary, cv::CMP_NE);  // CV_8UC1, 255 where non-zero
  return mask_from_mat(binary);
}

}  // namespace agrimot::opencv
