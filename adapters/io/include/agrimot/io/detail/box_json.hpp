#pragma once
/// \file
/// Image boxes [x, y, w, h] in the dataset's JSON files: finite, of non-negative size.

#include <cmath>
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "agrimot/core/box.hpp"
#include "agrimot/io/detail/json_fields.hpp"

namespace agrimot::io::detail {

/// Throws InvalidArgument("<path>: ...") unless the box is finite with width and height >= 0.
inline void check_box(const Boxd& b, const std::string& path) {
  const double v[4] = {b.x, b.y, b.w, b.h};
  for (std::size_t i = 0; i < 4; ++i) {
    require(std::isfinite(v[i]), element_path(path, i), "must be a finite number");
  }
  require(b.w >= 0 && b.h >= 0, path, "width and height must be >= 0");
}

/// The box [x, y, w, h] at `path`; see check_box.
inline Boxd box_from_json(const nlohmann::json& j, const std::string& path) {
  double v[4];
  finite_numbers(j, 4, path, v);
  const Boxd b{v[0], v[1], v[2], v[3]};
  check_box(b, path);
  return b;
}

}  // namespace agrimot::io::detail
