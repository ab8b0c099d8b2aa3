#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "agrimot/io/detail/lzf.hpp"

using agrimot::ParseError;
using agrimot::io::detail::lzf_compress;
using agrimot::io::detail::lzf_decompress;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes decode(const Bytes& stream, std::size_t size) {
  Bytes out(size);
  lzf_decompress(stream.data(), stream.size(), out.data(), out.size(), "test.lzf");
  return out;
}

Bytes text(const std::string& s) { return Bytes(s.begin(), s.end()); }

}  // namespace

TEST_CASE("LZF literal runs copy ctrl + 1 bytes", "[io][lzf]") {
  // ctrl 2 -> 3 literal bytes, ctrl 0 -> 1 literal byte.
  CHECK(decode({0x02, 'a', 'b', 'c', 0x00, 'd'}, 4) == text("abcd"));
}

TEST_CASE("LZF back references copy from behind the output end", "[io][lzf]") {
  // "abc", then ctrl 0x80: length (0x80 >> 5) + 2 = 6, offset byte 2: distance 2 + 1 = 3.
  CHECK(decode({0x02, 'a', 'b', 'c', 0x80, 0x02}, 9) == text("abcabcabc"));
  // Overlapping source: distance 1 repeats the last byte. ctrl 0x20: length 1 + 2 = 3.
  CHECK(decode({0x00, 'x', 0x20, 0x00}, 4) == text("xxxx"));
  // Length field 7 extends by the next byte: 7 + 10 + 2 = 19 copies of 'z'.
  CHECK(decode({0x00, 'z', 0xE0, 10, 0x00}, 20) == Bytes(20, 'z'));
  // The distance's high bits come from ctrl & 0x1f: (1 << 8) + 0 + 1 = 257 bytes back.
  Bytes stream;
  Bytes expected;
  for (int run = 0; run < 8; ++run) {  // 8 literal runs of 32 bytes, then one more byte
    stream.push_back(31);
    for (int k = 0; k < 32; ++k) {
      stream.push_back(static_cast<std::uint8_t>(run * 32 + k));
      expected.push_back(static_cast<std::uint8_t>(run * 32 + k));
    }
  }
  stream.insert(stream.end(), {0x00, 0xAA});
  expected.push_back(0xAA);
  stream.insert(stream.end(), {0x21, 0x00});  // length 3, distance 257: bytes 0, 1, 2
  expected.insert(expected.end(), {0, 1, 2});
  CHECK(decode(stream, expected.size()) == expected);
}

TEST_CASE("corrupt LZF streams throw ParseError naming the byte", "[io][lzf]") {
  SECTION("a back reference before the start of the output") {
    CHECK_THROWS_AS(decode({0x20, 0x00}, 3), ParseError);
    CHECK_THROWS_WITH(decode({0x00, 'a', 0x20, 0x01}, 4),
                      Catch::Contains("compressed byte 2") && Catch::Contains("2 bytes back"));
  }
  SECTION("a literal run past the end of the input") {
    CHECK_THROWS_WITH(decode({0x05, 'a', 'b'}, 6), Catch::Contains("runs past the end"));
  }
  SECTION("a back reference without its offset or length byte") {
    CHECK_THROWS_WITH(decode({0x00, 'a', 0x20}, 4), Catch::Contains("offset byte"));
    CHECK_THROWS_WITH(decode({0x00, 'a', 0xE0}, 12), Catch::Contains("length byte"));
  }
  SECTION("output that overflows or falls short") {
    CHECK_THROWS_WITH(decode({0x02, 'a', 'b', 'c'}, 2), Catch::Contains("overflows"));
    CHECK_THROWS_WITH(decode({0x00, 'a', 0x80, 0x00}, 4), Catch::Contains("overflows"));
    CHECK_THROWS_WITH(decode({0x02, 'a', 'b', 'c'}, 5), Catch::Contains("decodes to 3 bytes"));
  }
  SECTION("the error carries the source name and line 0") {
    try {
      decode({0x20, 0x00}, 3);
      FAIL("no exception");
    } catch (const ParseError& e) {
      CHECK(e.file() == "test.lzf");
      CHECK(e.line() == 0);
    }
  }
}

TEST_CASE("LZF compression round-trips and shrinks repetitive data", "[io][lzf]") {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<Bytes> inputs = {{}, {7}, {1, 2}, {1, 2, 3}, Bytes(100000, 0), text("abababababab")};
  Bytes noise(70000);
  for (auto& b : noise) b = static_cast<std::uint8_t>(byte(rng));
  inputs.push_back(noise);
  // Repeats at distances around the 8192-byte window and lengths past the 264-byte maximum.
  Bytes far(30000);
  for (std::size_t i = 0; i < far.size(); ++i) {
    far[i] = i < 8191 ? static_cast<std::uint8_t>(byte(rng)) : far[i - 8191];
  }
  inputs.push_back(far);
  Bytes runs;
  for (int r = 0; r < 200; ++r)
    runs.insert(runs.end(), static_cast<std::size_t>(r * 7 % 600), static_cast<std::uint8_t>(r));
  inputs.push_back(runs);

  for (const auto& in : inputs) {
    const Bytes stream = lzf_compress(in.data(), in.size());
    CHECK(decode(stream, in.size()) == in);
  }
  CHECK(lzf_compress(inputs[4].data(), inputs[4].size()).size() < 2000);  // 100000 zeros
  CHECK(lzf_compress(far.data(), far.size()).size() < 8192 + 8192 / 32 + 1000);
}
