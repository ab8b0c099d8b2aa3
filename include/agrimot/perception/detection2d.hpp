#pragma once
/// \file
/// A 2D detection from any instance-segmentation detector: the input of perception::lift.

#include "agrimot/core/box.hpp"
#include "agrimot/perception/mask.hpp"

namespace agrimot {

/// One object found in a colour image: image box (pixels), mask over the image (registered to
/// the organized cloud, so mask pixel (row, col) is cloud point (row, col)), score and class.
template <class Scalar>
struct ImageDetection {
  Box<Scalar> box;
  Mask mask;
  Scalar score = 1;
  int label = 0;
};

using Detection2d = ImageDetection<double>;
using Detection2f = ImageDetection<float>;

}  // namespace agrimot
