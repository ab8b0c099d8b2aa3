#pragma once
/// \file
/// The largest inputs the readers accept. Each is checked against the sizes a file declares
/// before anything of that size is allocated or decoded, so that a few bytes claiming a huge
/// cloud or image end in a ParseError naming the file instead of gigabytes of memory. Every limit
/// is far above what a depth camera records (an L515 cloud is 1024 x 768 points, its colour image
/// 1920 x 1080 pixels); docs/robustness.md ("Reader limits") lists them with their messages.

#include <cstddef>

namespace agrimot::io {

/// The readers' limits on declared sizes.
struct Limits {
  /// Points of one PCD cloud (WIDTH x HEIGHT): 2^26, an 8192 x 8192 grid.
  static constexpr std::size_t max_cloud_points = std::size_t{1} << 26;
  /// Bytes of a PCD data section once decoded (WIDTH x HEIGHT x the bytes of a point, which is
  /// what binary_compressed data expands to): 2^30, 1 GiB.
  static constexpr std::size_t max_pcd_data_bytes = std::size_t{1} << 30;
  /// Pixels of a detections file's image_size (height x width): 2^26, an 8192 x 8192 image.
  static constexpr std::size_t max_image_pixels = std::size_t{1} << 26;
  /// Mask pixels one detections file may decode, over all its masks (each is stored for the
  /// region around its box and true pixels, a byte per pixel): 2^28, 256 MiB.
  static constexpr std::size_t max_mask_pixels = std::size_t{1} << 28;
};

}  // namespace agrimot::io
