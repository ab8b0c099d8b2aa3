#pragma once
/// \file
/// A 3D detection, the tracker's input: what Algorithm 1 of the paper produces per object.

#include <cstdint>

#include "agrimot/core/box.hpp"
#include "agrimot/core/gaussian.hpp"

namespace agrimot {

/// Where a detection's 3D position came from.
enum class PositionSource : std::uint8_t {
  given,     ///< supplied by the caller (no perception step)
  sphere,    ///< centre of a valid sphere fit
  centroid,  ///< mean of the masked points (sphere fit not valid: NSF in the paper)
};

/// One detected object: 3D position (robot frame) with its uncertainty, class, image box and
/// detector score; the sphere radius and position source are carried along from perception.
template <class Scalar>
struct Detection {
  Gaussian<Scalar, 3> position;
  int label = 0;
  Box<Scalar> box;
  Scalar score = 1;
  Scalar radius = 0;  ///< fitted sphere radius in metres; 0 when none was fitted
  PositionSource source = PositionSource::given;
};

using Detection3d = Detection<double>;
using Detection3f = Detection<float>;

}  // namespace agrimot
