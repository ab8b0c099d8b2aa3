#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "agrimot/io/detail/mask_rle.hpp"
#include "agrimot/perception/coco_rle.hpp"

using agrimot::Box;
using agrimot::Boxd;
using agrimot::Mask;
using agrimot::io::detail::mask_from_counts;
using agrimot::io::detail::region_rle_counts;

TEST_CASE("region RLE agrees with the full-frame COCO encoder and decoder", "[mask_rle]") {
  // Random frames, regions and pixels against coco_rle_counts / mask_from_coco_rle_counts, which
  // walk every pixel of the frame.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int h = 1 + static_cast<int>(rng() % 9);
    const int w = 1 + static_cast<int>(rng() % 9);
    const int rx = static_cast<int>(rng() % static_cast<unsigned>(w + 1));
    const int ry = static_cast<int>(rng() % static_cast<unsigned>(h + 1));
    const int rw = static_cast<int>(rng() % static_cast<unsigned>(w - rx + 1));
    const int rh = static_cast<int>(rng() % static_cast<unsigned>(h - ry + 1));
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(rw * rh));
    for (auto& p : pixels) p = rng() % 3 == 0 ? 1 : 0;
    const Mask mask(h, w, Box<int>{rx, ry, rw, rh}, pixels);
    const std::vector<std::uint32_t> counts = agrimot::coco_rle_counts(mask);
    INFO("trial " << trial);
    REQUIRE(region_rle_counts(mask) == counts);

    const Boxd box{static_cast<double>(rng() % 10) - 0.5, static_cast<double>(rng() % 10) - 0.5,
                   static_cast<double>(rng() % 5), static_cast<double>(rng() % 5)};
    const Mask back = mask_from_counts(h, w, counts, box);
    CHECK(back == mask);
    CHECK(back == agrimot::mask_from_coco_rle_counts(
                      h, w, std::vector<std::int64_t>(counts.begin(), counts.end())));
    // The region holds every true pixel (checked by equality) and the box's pixels in the frame.
    const auto& r = back.region();
    const auto expected = agrimot::io::detail::covering_region(box, h, w);
    if (expected.w > 0 && expected.h > 0) {
      CHECK(r.x <= expected.x);
      CHECK(r.y <= expected.y);
      CHECK(r.x + r.w >= expected.x + expected.w);
      CHECK(r.y + r.h >= expected.y + expected.h);
    }
  }
}

TEST_CASE("covering_region rounds a box outward and clips it to the frame", "[mask_rle]") {
  const auto r = agrimot::io::detail::covering_region({-0.5, 1.5, 3.0, 10.0}, 6, 4);
  CHECK(r.x == 0);  // floor(-0.5) = -1, clipped
  CHECK(r.y == 1);  // floor(1.5)
  CHECK(r.w == 3);  // ceil(2.5) = 3
  CHECK(r.h == 5);  // ceil(11.5) = 12, clipped to 6
  const auto empty = agrimot::io::detail::covering_region({7.0, 1.0, 2.0, 2.0}, 6, 4);
  CHECK(empty.w == 0);
}

TEST_CASE("mask_region sizes the region mask_from_counts fills", "[mask_rle]") {
  // A 4 x 3 frame (column-major runs): counts 5, 2, 5 make rows 1..2 of column 1 true; the box
  // [2, 0, 1, 1] adds column 2, row 0. The smallest region holding both: x 1..2, y 0..2.
  const std::vector<std::uint32_t> counts = {5, 2, 5};
  const Boxd box{2, 0, 1, 1};
  const Box<int> region = agrimot::io::detail::mask_region(4, 3, counts, box);
  CHECK((region.x == 1 && region.y == 0 && region.w == 2 && region.h == 3));
  const Box<int> stored = mask_from_counts(4, 3, counts, box).region();
  CHECK((stored.x == 1 && stored.y == 0 && stored.w == 2 && stored.h == 3));
  CHECK_THROWS_AS(agrimot::io::detail::mask_region(4, 3, {5, 2, 4}, box), agrimot::InvalidArgument);
}
