#include "agrimot/perception/coco_rle.hpp"

#include <cstdint>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

using agrimot::Box;
using agrimot::Mask;

namespace {

// The 3 x 3 mask
//   0 1 0
//   0 1 1
//   0 0 0
// read column by column (COCO's order): 0 0 0 | 1 1 0 | 0 1 0, so the runs are 3 zeros, 2 ones,
// 2 zeros, 1 one, 1 zero: counts {3, 2, 2, 1, 1}.
// Compressed: counts 0..2 are written as they are, 3, 2, 2 → '3' '2' '2' (one 5-bit group each,
// no continuation, '0' + value). From the fourth on, the difference to the count two before:
// 1 − 2 = −1 and 1 − 2 = −1. −1 in one group is 0b11111 = 31 (sign bit 0x10 set, and nothing
// more to write since −1 >> 5 = −1), '0' + 31 = 'O'. String "322OO".
Mask three_by_three() { return Mask(3, 3, std::vector<std::uint8_t>{0, 1, 0, 0, 1, 1, 0, 0, 0}); }

}  // namespace

TEST_CASE("COCO RLE: counts of a hand-built mask", "[perception][coco_rle]") {
  CHECK(agrimot::coco_rle_counts(three_by_three()) == std::vector<std::uint32_t>{3, 2, 2, 1, 1});
  // First pixel true: the runs start with an empty run of zeros.
  const Mask first_on(2, 2, std::vector<std::uint8_t>{1, 0, 0, 0});
  CHECK(agrimot::coco_rle_counts(first_on) == std::vector<std::uint32_t>{0, 1, 3});
  CHECK(agrimot::coco_rle_counts(Mask(2, 2)) == std::vector<std::uint32_t>{4});
  CHECK(agrimot::coco_rle_counts(Mask(2, 2, std::vector<std::uint8_t>(4, 1))) ==
        std::vector<std::uint32_t>{0, 4});
  CHECK(agrimot::coco_rle_counts(Mask()) == std::vector<std::uint32_t>{0});
}

TEST_CASE("COCO RLE: the compressed string derived by hand", "[perception][coco_rle]") {
  CHECK(agrimot::encode_coco_rle(three_by_three()) == "322OO");
  CHECK(agrimot::decode_coco_rle(3, 3, "322OO") == three_by_three());
}

TEST_CASE("COCO RLE: multi-character numbers and signed differences", "[perception][coco_rle]") {
  // 16 = 0b10000: low group 16 has the sign bit set, so a second group (0) must follow to say
  // the number is positive: 16 | 0x20 = 48 → '`', then '0'.  100 = 3·32 + 4: '0' + (4 | 0x20)
  // = 'T', then '0' + 3 = '3'.  1 → '1'.
  CHECK(agrimot::compress_coco_rle_counts({16, 100, 1}) == "`0T31");
  CHECK(agrimot::decompress_coco_rle_counts("`0T31") == std::vector<std::uint32_t>{16, 100, 1});
  // {0, 5, 40, 3}: '0', '5'; 40 = 32 + 8 → '0' + (8 | 0x20) = 'X', '0' + 1 = '1'; the fourth
  // count is written as 3 − 5 = −2 = 0b11110 (one group, sign set) → '0' + 30 = 'N'.
  CHECK(agrimot::compress_coco_rle_counts({0, 5, 40, 3}) == "05X1N");
  CHECK(agrimot::decompress_coco_rle_counts("05X1N") == std::vector<std::uint32_t>{0, 5, 40, 3});
  // As a 48 x 1 column: rows 0..4 and 45..47 set.
  const Mask column = agrimot::decode_coco_rle(48, 1, "05X1N");
  CHECK(column.count() == 8);
  for (int row = 0; row < 48; ++row) CHECK(column(row, 0) == (row < 5 || row >= 45));
}

TEST_CASE("COCO RLE: counts form, column-major", "[perception][coco_rle]") {
  const Mask m = agrimot::mask_from_coco_rle_counts(3, 3, {3, 2, 2, 1, 1});
  CHECK(m == three_by_three());
  // Zero-length runs in the middle are allowed.
  const Mask z = agrimot::mask_from_coco_rle_counts(2, 2, {1, 0, 1, 2});
  CHECK(z.count() == 2);
  CHECK(z(1, 1));
  CHECK(z(0, 1));  // column-major: pixels 2 and 3 are (0, 1) and (1, 1)
}

TEST_CASE("COCO RLE: a box-cropped mask encodes like the full frame", "[perception][coco_rle]") {
  const Mask cropped(3, 3, Box<int>{1, 0, 2, 2}, std::vector<std::uint8_t>{1, 0, 1, 1});
  CHECK(agrimot::encode_coco_rle(cropped) == "322OO");
}

TEST_CASE("COCO RLE: round trip of a larger mask", "[perception][coco_rle]") {
  Mask m(37, 53);
  for (int row = 0; row < 37; ++row) {
    for (int col = 0; col < 53; ++col) {
      const int dr = row - 18;
      const int dc = col - 25;
      if (dr * dr + dc * dc <= 150 || (row + 3 * col) % 17 == 0) m.set(row, col, true);
    }
  }
  const std::string text = agrimot::encode_coco_rle(m);
  CHECK(agrimot::decode_coco_rle(37, 53, text) == m);
  std::uint64_t sum = 0;
  for (std::uint32_t c : agrimot::coco_rle_counts(m)) sum += c;
  CHECK(sum == 37u * 53u);
}

TEST_CASE("COCO RLE: malformed input throws", "[perception][coco_rle]") {
  using agrimot::InvalidArgument;
  using agrimot::ParseError;
  // Counts that do not add up to h * w, negative counts.
  CHECK_THROWS_AS(agrimot::mask_from_coco_rle_counts(3, 3, {3, 2, 2, 1}), InvalidArgument);
  CHECK_THROWS_AS(agrimot::mask_from_coco_rle_counts(3, 3, {3, 2, 2, 1, 2}), InvalidArgument);
  CHECK_THROWS_AS(agrimot::mask_from_coco_rle_counts(3, 3, {3, -2, 8}), InvalidArgument);
  CHECK_THROWS_AS(agrimot::mask_from_coco_rle_counts(2, 2, {}), InvalidArgument);
  CHECK_THROWS_AS(agrimot::mask_from_coco_rle_counts(-1, 2, {0}), InvalidArgument);
  // Strings: right counts for a wrong size, a bad character, a truncated number, a difference
  // that makes a count negative (−6 → 'J'; 5 − 6 = −1), an over-long number.
  CHECK_THROWS_AS(agrimot::decode_coco_rle(3, 4, "322OO"), ParseError);
  CHECK_THROWS_AS(agrimot::decode_coco_rle(3, 3, "322O~"), ParseError);
  CHECK_THROWS_AS(agrimot::decode_coco_rle(3, 3, "32 2OO"), ParseError);
  CHECK_THROWS_AS(agrimot::decompress_coco_rle_counts("T"), ParseError);
  CHECK_THROWS_AS(agrimot::decompress_coco_rle_counts("05X1J"), ParseError);
  CHECK_THROWS_AS(agrimot::decompress_coco_rle_counts(std::string(13, 'o') + "0"), ParseError);
  try {
    agrimot::decode_coco_rle(3, 3, "32!OO", "frame_0007.json");
    FAIL("no exception");
  } catch (const ParseError& e) {
    CHECK(e.file() == "frame_0007.json");
    CHECK(std::string(e.what()).find("offset 2") != std::string::npos);
  }
  // An empty frame: "" (no counts) and "0" (one empty run) both decode.
  CHECK(agrimot::decode_coco_rle(0, 0, "") == Mask());
  CHECK(agrimot::decode_coco_rle(0, 5, "0") == Mask(0, 5));
}
