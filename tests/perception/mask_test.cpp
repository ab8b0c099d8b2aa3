#include "agrimot/perception/mask.hpp"

#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

using agrimot::Box;
using agrimot::Mask;

TEST_CASE("Mask: a full-frame mask starts all false and is set per pixel", "[perception][mask]") {
  Mask m(3, 4);
  CHECK(m.frame_height() == 3);
  CHECK(m.frame_width() == 4);
  CHECK(m.full_frame());
  CHECK(m.count() == 0);
  m.set(2, 3, true);
  m.set(0, 1, true);
  CHECK(m(2, 3));
  CHECK(m(0, 1));
  CHECK_FALSE(m(1, 1));
  CHECK(m.count() == 2);
  m.set(0, 1, false);
  CHECK(m.count() == 1);
}

TEST_CASE("Mask: row-major pixels, non-zero is true", "[perception][mask]") {
  const Mask m(2, 3, std::vector<std::uint8_t>{0, 7, 0, 1, 0, 255});
  CHECK_FALSE(m(0, 0));
  CHECK(m(0, 1));
  CHECK(m(1, 0));
  CHECK(m(1, 2));
  CHECK(m.count() == 3);
}

TEST_CASE("Mask: a box-cropped mask addresses pixels in frame coordinates", "[perception][mask]") {
  // Region: columns 2..4, rows 1..2 of a 5 x 6 frame.
  const Mask m(5, 6, Box<int>{2, 1, 3, 2}, std::vector<std::uint8_t>{1, 0, 0, 0, 0, 1});
  CHECK_FALSE(m.full_frame());
  CHECK(m(1, 2));
  CHECK(m(2, 4));
  CHECK_FALSE(m(1, 3));
  CHECK_FALSE(m(0, 0));   // outside the region
  CHECK_FALSE(m(4, 5));   // outside the region
  CHECK_FALSE(m(-1, 9));  // outside the frame: false, not undefined
  CHECK(m.count() == 2);

  Mask full(5, 6);
  full.set(1, 2, true);
  full.set(2, 4, true);
  CHECK(m == full);
  full.set(0, 0, true);
  CHECK(m != full);
}

TEST_CASE("Mask: bad sizes and pixels outside the region throw", "[perception][mask]") {
  CHECK_THROWS_AS(Mask(-1, 3), agrimot::InvalidArgument);
  CHECK_THROWS_AS(Mask(2, 3, std::vector<std::uint8_t>(5, 0)), agrimot::InvalidArgument);
  CHECK_THROWS_AS(Mask(5, 6, Box<int>{4, 0, 3, 2}), agrimot::InvalidArgument);  // past the right
  CHECK_THROWS_AS(Mask(5, 6, Box<int>{0, -1, 3, 2}), agrimot::InvalidArgument);
  CHECK_THROWS_AS(Mask(5, 6, Box<int>{0, 0, -1, 2}), agrimot::InvalidArgument);
  Mask m(5, 6, Box<int>{2, 1, 3, 2});
  CHECK_THROWS_AS(m.set(0, 0, true), agrimot::InvalidArgument);
  CHECK_THROWS_AS(m.set(1, 5, true), agrimot::InvalidArgument);
  CHECK_NOTHROW(m.set(2, 4, true));
}

TEST_CASE("Mask: an empty frame", "[perception][mask]") {
  const Mask m;
  CHECK(m.frame_height() == 0);
  CHECK(m.frame_width() == 0);
  CHECK(m.count() == 0);
  CHECK(m == Mask(0, 0));
}
