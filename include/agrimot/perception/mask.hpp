#pragma once
/// \file
/// Binary image masks: a whole frame, or one rectangular region of it (a detection's box).

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "agrimot/core/box.hpp"
#include "agrimot/core/error.hpp"

namespace agrimot {

/// A binary mask over a frame of frame_height() × frame_width() pixels. Pixels are stored for a
/// rectangular region of the frame (the whole frame, or a box around the object) and are false
/// outside it, so a box-cropped mask costs only its box. Pixels are addressed in frame coordinates
/// (row, column), like cv::Mat and COCO's size = [height, width].
class Mask {
 public:
  /// An empty 0 × 0 frame.
  Mask() = default;

  /// A full-frame mask, all false.
  Mask(int frame_height, int frame_width)
      : Mask(frame_height, frame_width, Box<int>{0, 0, frame_width, frame_height}) {}

  /// A full-frame mask from row-major pixels (non-zero is true); pixels.size() must be h·w.
  Mask(int frame_height, int frame_width, std::vector<std::uint8_t> pixels)
      : Mask(frame_height, frame_width, Box<int>{0, 0, frame_width, frame_height},
             std::move(pixels)) {}

  /// A mask of `region` (x = first column, y = first row, w columns, h rows) inside the frame,
  /// all false. The region must lie inside the frame.
  Mask(int frame_height, int frame_width, const Box<int>& region)
      : Mask(frame_height, frame_width, region,
             std::vector<std::uint8_t>(region_size(frame_height, frame_width, region), 0)) {}

  /// A mask of `region` from its row-major pixels (non-zero is true); pixels.size() must be
  /// region.w · region.h.
  Mask(int frame_height, int frame_width, const Box<int>& region, std::vector<std::uint8_t> pixels)
      : frame_height_(frame_height),
        frame_width_(frame_width),
        region_(region),
        pixels_(std::move(pixels)) {
    if (pixels_.size() != region_size(frame_height, frame_width, region)) {
      throw InvalidArgument("Mask: " + std::to_string(pixels_.size()) + " pixels given for a " +
                            std::to_string(region.w) + " x " + std::to_string(region.h) +
                            " region");
    }
    for (std::uint8_t& p : pixels_) p = p != 0 ? 1 : 0;
  }

  int frame_height() const noexcept { return frame_height_; }
  int frame_width() const noexcept { return frame_width_; }
  /// The stored region of the frame; pixels outside it are false.
  const Box<int>& region() const noexcept { return region_; }
  bool full_frame() const noexcept {
    return region_.x == 0 && region_.y == 0 && region_.w == frame_width_ &&
           region_.h == frame_height_;
  }

  /// The pixel at frame row `row`, column `col`; false outside the region (and outside the frame).
  bool operator()(int row, int col) const noexcept {
    if (!in_region(row, col)) return false;
    return pixels_[index(row, col)] != 0;
  }

  /// Sets the pixel at frame row `row`, column `col`, which must lie inside the region.
  void set(int row, int col, bool value) {
    if (!in_region(row, col)) {
      throw InvalidArgument("Mask::set: pixel (" + std::to_string(row) + ", " +
                            std::to_string(col) + ") is outside the mask's region");
    }
    pixels_[index(row, col)] = value ? 1 : 0;
  }

  /// Number of true pixels.
  std::size_t count() const noexcept {
    std::size_t n = 0;
    for (std::uint8_t p : pixels_) n += p;
    return n;
  }

  /// Same frame size and the same true pixels, however each mask stores its region.
  friend bool operator==(const Mask& a, const Mask& b) noexcept {
    if (a.frame_height_ != b.frame_height_ || a.frame_width_ != b.frame_width_) return false;
    if (a.region_.x == b.region_.x && a.region_.y == b.region_.y && a.region_.w == b.region_.w &&
        a.region_.h == b.region_.h) {
      return a.pixels_ == b.pixels_;
    }
    return a.count() == b.count() && a.subset_of(b);
  }
  friend bool operator!=(const Mask& a, const Mask& b) noexcept { return !(a == b); }

 private:
  static std::size_t region_size(int frame_height, int frame_width, const Box<int>& r) {
    if (frame_height < 0 || frame_width < 0) throw InvalidArgument("Mask: negative frame size");
    if (r.w < 0 || r.h < 0) throw InvalidArgument("Mask: negative region size");
    if (r.x < 0 || r.y < 0 || r.x > frame_width - r.w || r.y > frame_height - r.h) {
      throw InvalidArgument(
          "Mask: region (x " + std::to_string(r.x) + ", y " + std::to_string(r.y) + ", w " +
          std::to_string(r.w) + ", h " + std::to_string(r.h) + ") is not inside the " +
          std::to_string(frame_width) + " x " + std::to_string(frame_height) + " frame");
    }
    return static_cast<std::size_t>(r.w) * static_cast<std::size_t>(r.h);
  }

  bool in_region(int row, int col) const noexcept {
    return row >= region_.y && row - region_.y < region_.h && col >= region_.x &&
           col - region_.x < region_.w;
  }
  std::size_t index(int row, int col) const noexcept {
    return static_cast<std::size_t>(row - region_.y) * static_cast<std::size_t>(region_.w) +
           static_cast<std::size_t>(col - region_.x);
  }

  /// Every true pixel of *this is true in `other`.
  bool subset_of(const Mask& other) const noexcept {
    for (int r = 0; r < region_.h; ++r) {
      for (int c = 0; c < region_.w; ++c) {
        const int row = region_.y + r;
        const int col = region_.x + c;
        if ((*this)(row, col) && !other(row, col)) return false;
      }
    }
    return true;
  }

  int frame_height_ = 0;
  int frame_width_ = 0;
  Box<int> region_{0, 0, 0, 0};
  std::vector<std::uint8_t> pixels_;
};

}  // namespace agrimot
