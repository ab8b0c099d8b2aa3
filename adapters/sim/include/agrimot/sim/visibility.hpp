#pragma once
/// \file
/// What of each tomato a rendered view shows: its visible pixels, their count and tight box, and
/// its mask — the ground truth of a frame and the raw material of the synthetic detector.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "agrimot/core/box.hpp"
#include "agrimot/perception/mask.hpp"
#include "agrimot/sim/renderer.hpp"

namespace agrimot {
namespace sim {

/// The visible part of one tomato in a view.
struct VisibleFruit {
  std::size_t fruit = 0;  ///< index in Scene::fruits
  int pixels = 0;         ///< pixels where it is the nearest surface
  Box<int> box;           ///< tight box of those pixels: first column, first row, columns, rows
};

/// Every tomato with at least one visible pixel, in increasing fruit index.
inline std::vector<VisibleFruit> visible_fruits(const RenderedView& view) {
  struct Extent {
    int pixels = 0;
    int col0 = 0, col1 = -1, row0 = 0, row1 = -1;
  };
  std::vector<Extent> extent(view.silhouette.size());
  for (int row = 0; row < view.height; ++row) {
    for (int col = 0; col < view.width; ++col) {
      const std::int32_t label = view.label[view.index(row, col)];
      if (label < 0) continue;
      Extent& e = extent[static_cast<std::size_t>(label)];
      if (e.pixels++ == 0) {
        e.col0 = e.col1 = col;
        e.row0 = e.row1 = row;
      } else {
        e.col0 = std::min(e.col0, col);
        e.col1 = std::max(e.col1, col);
        e.row1 = row;  // rows are visited in increasing order
      }
    }
  }
  std::vector<VisibleFruit> out;
  for (std::size_t i = 0; i < extent.size(); ++i) {
    const Extent& e = extent[i];
    if (e.pixels == 0) continue;
    out.push_back(
        {i, e.pixels, Box<int>{e.col0, e.row0, e.col1 - e.col0 + 1, e.row1 - e.row0 + 1}});
  }
  return out;
}

/// The mask of a tomato's visible pixels, cropped to its box.
inline Mask visible_mask(const RenderedView& view, const VisibleFruit& v) {
  Mask mask(view.height, view.width, v.box);
  const auto label = static_cast<std::int32_t>(v.fruit);
  for (int row = v.box.y; row < v.box.y + v.box.h; ++row) {
    for (int col = v.box.x; col < v.box.x + v.box.w; ++col) {
      if (view.label[view.index(row, col)] == label) mask.set(row, col, true);
    }
  }
  return mask;
}

/// A pixel box as the double box of detections and ground truth.
inline Boxd to_boxd(const Box<int>& b) {
  return {static_cast<double>(b.x), static_cast<double>(b.y), static_cast<double>(b.w),
          static_cast<double>(b.h)};
}

}  // namespace sim
}  // namespace agrimot
