#include "agrimot/perception/roi.hpp"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

using agrimot::Roid;
using Eigen::Vector3d;

TEST_CASE("Roi: the paper's eq. (1) with its bounds included", "[perception][roi]") {
  const Roid roi = Roid::paper();
  const double inf = std::numeric_limits<double>::infinity();
  // On every bound: inside (≤ and ≥ in eq. 1).
  CHECK(roi.contains(Vector3d(0.2, -0.8, 0.4)));
  CHECK(roi.contains(Vector3d(-0.2, -0.8, 0.4)));
  CHECK(roi.contains(Vector3d(0, 0, 0.4)));
  // Just past a bound: outside.
  CHECK_FALSE(roi.contains(Vector3d(std::nextafter(0.2, 1.0), 0, 1)));
  CHECK_FALSE(roi.contains(Vector3d(std::nextafter(-0.2, -1.0), 0, 1)));
  CHECK_FALSE(roi.contains(Vector3d(0, std::nextafter(-0.8, -1.0), 1)));
  CHECK_FALSE(roi.contains(Vector3d(0, 0, std::nextafter(0.4, 0.0))));
  // y and z are unbounded above.
  CHECK(roi.contains(Vector3d(0, 1e6, 1e6)));
  CHECK(roi.contains(Vector3d(0, inf, inf)));
  // NaN is never inside.
  CHECK_FALSE(roi.contains(Vector3d(0, std::numeric_limits<double>::quiet_NaN(), 1)));
}

TEST_CASE("Roi: default is unbounded; bad bounds throw", "[perception][roi]") {
  const Roid all;
  CHECK(all.contains(Vector3d(-1e300, 1e300, 0)));
  CHECK_NOTHROW(all.check());
  Roid bad;
  bad.lower.x() = 1;
  bad.upper.x() = 0;
  CHECK_THROWS_AS(bad.check(), agrimot::InvalidArgument);
  bad = Roid{};
  bad.upper.z() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(bad.check(), agrimot::InvalidArgument);
}
