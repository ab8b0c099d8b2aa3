#pragma once
/// \file
/// Axis-aligned image box (x, y, width, height) and its intersection over union.

#include <algorithm>
#include <limits>

namespace agrimot {

/// An image-plane box: top-left corner (x, y), width w and height h, in pixels.
template <class Scalar>
struct Box {
  Scalar x = 0;
  Scalar y = 0;
  Scalar w = 0;
  Scalar h = 0;

  Scalar area() const { return w * h; }
};

using Boxd = Box<double>;
using Boxf = Box<float>;

/// Intersection over union of two boxes, with the conventions of the MOT evaluation toolkits
/// (TrackEval): corners are formed as x + w, y + h; a box whose area is at most machine epsilon
/// intersects nothing, so an IoU with it is 0.
template <class Scalar>
Scalar iou(const Box<Scalar>& a, const Box<Scalar>& b) {
  constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar ax1 = a.x + a.w;
  const Scalar ay1 = a.y + a.h;
  const Scalar bx1 = b.x + b.w;
  const Scalar by1 = b.y + b.h;
  const Scalar area_a = (ax1 - a.x) * (ay1 - a.y);
  const Scalar area_b = (bx1 - b.x) * (by1 - b.y);
  Scalar inter = std::max(std::min(ax1, bx1) - std::max(a.x, b.x), Scalar(0)) *
                 std::max(std::min(ay1, by1) - std::max(a.y, b.y), Scalar(0));
  const Scalar uni = area_a + area_b - inter;
  if (area_a <= eps || area_b <= eps || uni <= eps) return Scalar(0);
  return inter / uni;
}

}  // namespace agrimot
