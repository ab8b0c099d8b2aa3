#pragma once
/// \file
/// COCO run lengths of box-cropped masks without a full-frame image: encoding walks the stored
/// region only and decoding fills a region around the true pixels, so a mask of a 960 × 540 frame
/// costs its box, not half a megabyte.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "agrimot/core/box.hpp"
#include "agrimot/core/error.hpp"
#include "agrimot/perception/mask.hpp"

namespace agrimot::io::detail {

/// The COCO counts of `mask` over its whole frame (column-major runs, starting with false), equal
/// to coco_rle_counts(mask).
inline std::vector<std::uint32_t> region_rle_counts(const Mask& mask) {
  std::vector<std::uint32_t> counts;
  bool current = false;
  std::uint64_t run = 0;
  const auto add = [&](bool pixel, std::uint64_t n) {
    if (n == 0) return;
    if (pixel != current) {
      counts.push_back(static_cast<std::uint32_t>(run));
      run = 0;
      current = pixel;
    }
    run += n;
  };
  const auto h = static_cast<std::uint64_t>(mask.frame_height());
  const Box<int>& r = mask.region();
  add(false, static_cast<std::uint64_t>(r.x) * h);
  for (int col = r.x; col < r.x + r.w; ++col) {
    add(false, static_cast<std::uint64_t>(r.y));
    for (int row = r.y; row < r.y + r.h; ++row) add(mask(row, col), 1);
    add(false, h - static_cast<std::uint64_t>(r.y + r.h));
  }
  add(false, static_cast<std::uint64_t>(mask.frame_width() - r.x - r.w) * h);
  counts.push_back(static_cast<std::uint32_t>(run));
  return counts;
}

/// The pixel rectangle that covers `box` (corners rounded outward), clipped to the frame.
inline Box<int> covering_region(const Boxd& box, int frame_height, int frame_width) {
  const auto clip = [](double v, int high) {
    return static_cast<int>(std::min(std::max(v, 0.0), static_cast<double>(high)));
  };
  const int x0 = clip(std::floor(box.x), frame_width);
  const int y0 = clip(std::floor(box.y), frame_height);
  const int x1 = clip(std::ceil(box.x + box.w), frame_width);
  const int y1 = clip(std::ceil(box.y + box.h), frame_height);
  return {x0, y0, std::max(x1 - x0, 0), std::max(y1 - y0, 0)};
}

/// The region mask_from_counts stores the mask of a height × width frame that COCO counts encode
/// for: the smallest one holding both its true pixels and the pixels under `box` (the detection's
/// box: lift() reads a detection's mask inside it). Walks the runs, allocates nothing. Throws
/// InvalidArgument when the counts do not add up to height · width.
inline Box<int> mask_region(int height, int width, const std::vector<std::uint32_t>& counts,
                            const Boxd& box) {
  const auto h = static_cast<std::uint64_t>(height);
  const std::uint64_t total = h * static_cast<std::uint64_t>(width);
  std::uint64_t sum = 0;
  for (const std::uint32_t c : counts) sum += c;
  if (sum != total) {
    throw InvalidArgument("counts add up to " + std::to_string(sum) + " pixels, the " +
                          std::to_string(height) + " x " + std::to_string(width) + " mask has " +
                          std::to_string(total));
  }
  const Box<int> region = covering_region(box, height, width);
  int col0 = region.w > 0 && region.h > 0 ? region.x : width;
  int row0 = region.w > 0 && region.h > 0 ? region.y : height;
  int col1 = region.w > 0 && region.h > 0 ? region.x + region.w : 0;
  int row1 = region.w > 0 && region.h > 0 ? region.y + region.h : 0;
  std::uint64_t at = 0;
  for (std::size_t i = 0; i < counts.size(); at += counts[i], ++i) {
    if (i % 2 == 0 || counts[i] == 0) continue;
    const std::uint64_t last = at + counts[i] - 1;
    const auto first_col = static_cast<int>(at / h);
    const auto last_col = static_cast<int>(last / h);
    col0 = std::min(col0, first_col);
    col1 = std::max(col1, last_col + 1);
    // A run that crosses a column boundary covers the bottom of one column and the top of the next.
    row0 = std::min(row0, first_col == last_col ? static_cast<int>(at % h) : 0);
    row1 = std::max(row1, first_col == last_col ? static_cast<int>(last % h) + 1 : height);
  }
  return col1 > col0 && row1 > row0 ? Box<int>{col0, row0, col1 - col0, row1 - row0}
                                    : Box<int>{0, 0, 0, 0};
}

/// The mask of a height × width frame that COCO counts encode, stored for mask_region(height,
/// width, counts, box). Throws InvalidArgument as mask_region does.
inline Mask mask_from_counts(int height, int width, const std::vector<std::uint32_t>& counts,
                             const Boxd& box) {
  const Box<int> region = mask_region(height, width, counts, box);
  const auto h = static_cast<std::uint64_t>(height);
  std::vector<std::uint8_t> pixels(
      static_cast<std::size_t>(region.w) * static_cast<std::size_t>(region.h), 0);
  std::uint64_t at = 0;
  for (std::size_t i = 0; i < counts.size(); at += counts[i], ++i) {
    if (i % 2 == 0) continue;
    for (std::uint64_t k = at; k < at + counts[i]; ++k) {
      const auto row = static_cast<std::size_t>(k % h) - static_cast<std::size_t>(region.y);
      const auto col = static_cast<std::size_t>(k / h) - static_cast<std::size_t>(region.x);
      pixels[row * static_cast<std::size_t>(region.w) + col] = 1;
    }
  }
  return Mask(height, width, region, std::move(pixels));
}

}  // namespace agrimot::io::detail
