#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "agrimot/io/pcd.hpp"

using agrimot::ParseError;
using agrimot::io::PcdColor;
using agrimot::io::read_pcd;
using agrimot::io::read_pcd_cloud;

namespace {

/// Appends the little-endian bytes of `bits` (an IEEE-754 pattern or an integer), low byte first.
void put(std::string& out, std::uint64_t bits, int bytes) {
  for (int k = 0; k < bytes; ++k) out += static_cast<char>((bits >> (8 * k)) & 0xff);
}

// IEEE-754 bit patterns, written out by hand.
constexpr std::uint32_t kOne = 0x3F800000;                  // 1.0f
constexpr std::uint32_t kHalf = 0x3F000000;                 // 0.5f
constexpr std::uint32_t kMinusTwo = 0xC0000000;             // -2.0f
constexpr std::uint32_t kThree = 0x40400000;                // 3.0f
constexpr std::uint32_t kNaN = 0x7FC00000;                  // quiet NaN
constexpr std::uint64_t kOneAndHalfD = 0x3FF8000000000000;  // 1.5
constexpr std::uint64_t kQuarterD = 0x3FD0000000000000;     // 0.25

}  // namespace

TEST_CASE("a hand-written ascii PCD reads to its values", "[io][pcd]") {
  // Two rows of three points; extra fields (COUNT 3 normal, U1 label) are skipped; a NaN point.
  const std::string text =
      "# .PCD v0.7 - Point Cloud Data file format\n"
      "VERSION 0.7\n"
      "FIELDS x normal y label z rgb\n"
      "SIZE 4 4 4 1 8 4\n"
      "TYPE F F F U F U\n"
      "COUNT 1 3 1 1 1 1\n"
      "WIDTH 3\n"
      "HEIGHT 2\n"
      "VIEWPOINT 1 2 3 1 0 0 0\n"
      "POINTS 6\n"
      "DATA ascii\n"
      "0.1 9 9 9 0.2 7 0.3 16711680\n"
      "-1.5 9 9 9 2.25 7 1e-3 65280\n"
      "nan 9 9 9 nan 7 nan 255\n"
      "\n"
      "1 0 0 0 2 0 3 0\n"
      "4 0 0 0 5 0 6 4294967295\n"
      "7 0 0 0 8 0 0.1 1\n";
  std::istringstream in(text);
  const auto cloud = read_pcd_cloud(in, "hand.pcd");
  REQUIRE(cloud.points.width() == 3);
  REQUIRE(cloud.points.height() == 2);
  CHECK(cloud.points.point(0, 0) == Eigen::Vector3f(0.1f, 0.2f, 0.3f));
  CHECK(cloud.points.point(0, 1) == Eigen::Vector3f(-1.5f, 2.25f, 0.001f));
  CHECK(std::isnan(cloud.points.point(0, 2).x()));
  CHECK_FALSE(cloud.points.valid(0, 2));
  CHECK(cloud.points.point(1, 0) == Eigen::Vector3f(1, 2, 3));
  CHECK(cloud.points.point(1, 2) == Eigen::Vector3f(7, 8, 0.1f));
  CHECK(cloud.color == PcdColor::rgb);
  CHECK(cloud.colors == std::vector<std::uint32_t>{0xFF0000, 0x00FF00, 0x0000FF, 0, 0xFFFFFFFF, 1});
  CHECK(cloud.viewpoint.translation == Eigen::Vector3d(1, 2, 3));
}

TEST_CASE("ascii data errors name the point's line", "[io][pcd]") {
  const std::string header =
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nDATA ascii\n";  // DATA: line 6
  const auto line_of = [&](const std::string& body) {
    std::istringstream in(header + body);
    try {
      read_pcd(in, "a.pcd");
    } catch (const ParseError& e) {
      return static_cast<long>(e.line());
    }
    return -1L;  // no error
  };
  CHECK(line_of("1 2 3\n4 five 6\n") == 8);
  CHECK(line_of("1 2 3\n4 5    \n") == 8);       // too few values
  CHECK(line_of("1 2 3\n4 5 6 7\n") == 8);       // too many values
  CHECK(line_of("1 2 3\n4 5 6\n7 8 9\n") == 9);  // a third point
  CHECK(line_of("1 2 3\n\n\n4 5 6\n") == -1);    // blank lines are fine
  CHECK(line_of("1 2 3\n        \n") == 8);      // one point short
  CHECK(line_of("1 2 3\n") == 0);                // too short to hold 2 points: no parsing
}

TEST_CASE("a byte-by-byte binary PCD reads to its values", "[io][pcd]") {
  // x F4, y F4, z F8, padding "_" of COUNT 3, intensity U2, rgba U4: 4 + 4 + 8 + 3 + 2 + 4 bytes.
  std::string file =
      "VERSION .7\nFIELDS x y z _ intensity rgba\nSIZE 4 4 8 1 2 4\nTYPE F F F U U U\n"
      "COUNT 1 1 1 3 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary\n";
  put(file, kOne, 4);
  put(file, kHalf, 4);
  put(file, kOneAndHalfD, 8);
  put(file, 0xABCDEF, 3);
  put(file, 0xFFFF, 2);
  put(file, 0x80102030, 4);
  put(file, kMinusTwo, 4);
  put(file, kNaN, 4);
  put(file, kQuarterD, 8);
  put(file, 0, 3);
  put(file, 7, 2);
  put(file, 0x00FFFFFF, 4);
  std::istringstream in(file);
  const auto cloud = read_pcd_cloud<double>(in, "bytes.pcd");
  CHECK(cloud.points.point(0, 0) == Eigen::Vector3d(1.0, 0.5, 1.5));
  CHECK(cloud.points.point(0, 1).x() == -2.0);
  CHECK(std::isnan(cloud.points.point(0, 1).y()));
  CHECK(cloud.points.point(0, 1).z() == 0.25);
  CHECK(cloud.color == PcdColor::rgba);
  CHECK(cloud.colors == std::vector<std::uint32_t>{0x80102030, 0x00FFFFFF});
}

TEST_CASE("a byte-by-byte binary_compressed PCD reads to its values", "[io][pcd]") {
  // Two points, fields x y z (F4): the planar data is x0 x1 y0 y1 z0 z1, 24 bytes, stored as
  // one LZF literal run (control byte 23) followed by a back reference repeating z0 z1.
  std::string planar;
  put(planar, kOne, 4);
  put(planar, kMinusTwo, 4);
  put(planar, kHalf, 4);
  put(planar, kThree, 4);
  put(planar, kThree, 4);
  put(planar, kThree, 4);
  std::string lzf;
  lzf += static_cast<char>(19);  // 20 literal bytes: x0 x1 y0 y1 z0
  lzf += planar.substr(0, 20);
  lzf += static_cast<char>(0x40);  // length (0x40 >> 5) + 2 = 4, distance 3 + 1 = 4: z1 = z0
  lzf += static_cast<char>(3);
  std::string file =
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 2\n"
      "DATA binary_compressed\n";
  put(file, lzf.size(), 4);
  put(file, planar.size(), 4);
  file += lzf;
  std::istringstream in(file);
  const auto cloud = read_pcd(in, "lzf.pcd");
  CHECK(cloud.width() == 1);
  CHECK(cloud.height() == 2);
  CHECK(cloud.point(0, 0) == Eigen::Vector3f(1, 0.5f, 3));
  CHECK(cloud.point(1, 0) == Eigen::Vector3f(-2, 3, 3));

  SECTION("a corrupt LZF block throws ParseError with line 0") {
    std::string bad = file;
    bad[bad.size() - 1] = static_cast<char>(30);  // the back reference now reaches 31 bytes back
    std::istringstream bad_in(bad);
    try {
      read_pcd(bad_in, "lzf.pcd");
      FAIL("no exception");
    } catch (const ParseError& e) {
      CHECK(e.line() == 0);
      CHECK_THAT(e.what(), Catch::Contains("LZF") && Catch::Contains("compressed byte 21"));
    }
  }
  SECTION("a size prefix that disagrees with the header") {
    std::string bad = file;
    bad[bad.size() - lzf.size() - 4] = 28;  // uncompressed size 28, header needs 24
    std::istringstream bad_in(bad);
    CHECK_THROWS_WITH(read_pcd(bad_in, "lzf.pcd"), Catch::Contains("byte offset 4"));
  }
  SECTION("a compressed block cut short") {
    std::istringstream bad_in(file.substr(0, file.size() - 5));
    CHECK_THROWS_WITH(read_pcd(bad_in, "lzf.pcd"), Catch::Contains("byte offset 0"));
  }
  SECTION("no size prefix at all") {
    std::istringstream bad_in(file.substr(0, file.size() - lzf.size() - 3));
    CHECK_THROWS_AS(read_pcd(bad_in, "lzf.pcd"), ParseError);
  }
}

TEST_CASE("truncated binary data names the point and field where it ends", "[io][pcd]") {
  std::string file = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nHEIGHT 1\nDATA binary\n";
  for (int i = 0; i < 9; ++i) put(file, kOne, 4);
  std::istringstream whole(file);
  CHECK(read_pcd(whole, "t.pcd").point(0, 2) == Eigen::Vector3f(1, 1, 1));
  std::istringstream cut(file.substr(0, file.size() - 6));  // 30 of 36 bytes: point 2, field y
  try {
    read_pcd(cut, "t.pcd");
    FAIL("no exception");
  } catch (const ParseError& e) {
    CHECK(e.line() == 0);
    CHECK_THAT(e.what(), Catch::Contains("point 2") && Catch::Contains("field 'y'") &&
                             Catch::Contains("byte offset 30"));
  }
}

TEST_CASE("truncated and corrupted files throw agrimot::Error, nothing else", "[io][pcd]") {
  agrimot::io::PcdCloud<float> cloud;
  cloud.points = agrimot::PointCloud<float>(4, 3);
  for (int i = 0; i < 12; ++i) {
    cloud.points.set(i / 4, i % 4, Eigen::Vector3f(0.25f * float(i), -1.5f, 1.0f + float(i % 3)));
    cloud.colors.push_back(0x00102030u * static_cast<std::uint32_t>(i));
  }
  cloud.color = PcdColor::rgb;
  for (const auto format : {agrimot::io::PcdFormat::ascii, agrimot::io::PcdFormat::binary,
                            agrimot::io::PcdFormat::binary_compressed}) {
    std::ostringstream out;
    agrimot::io::write_pcd(out, cloud, format);
    const std::string file = out.str();
    std::size_t rejected = 0;
    const auto read = [&](const std::string& text) {
      std::istringstream in(text);
      try {
        read_pcd_cloud(in, "damaged.pcd");
      } catch (const agrimot::Error&) {
        ++rejected;
      }
    };
    for (std::size_t n = 0; n < file.size(); ++n) read(file.substr(0, n));
    if (format != agrimot::io::PcdFormat::ascii) {
      CHECK(rejected == file.size());  // every proper prefix lacks binary data
    }
    for (std::size_t at = 0; at < file.size(); ++at) {
      for (const char value : {'\0', '\x7f', '\xff', '9', ' '}) {
        std::string damaged = file;
        damaged[at] = value;
        read(damaged);
      }
    }
  }
}

TEST_CASE("an empty cloud reads in every encoding", "[io][pcd]") {
  for (const char* format : {"ascii", "binary", "binary_compressed"}) {
    std::string file = std::string("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 0\nHEIGHT 0\n") +
                       "DATA " + format + "\n";
    if (std::string(format) == "binary_compressed") put(file, 0, 8);
    std::istringstream in(file);
    CHECK(read_pcd(in, "empty.pcd").size() == 0);
  }
}

TEST_CASE("a 0-point PCD with a colour field reads to an empty cloud in every encoding",
          "[io][pcd]") {
  // WIDTH 0 with HEIGHT 3 and the reverse: the cloud keeps its grid, no colours, and writes back.
  for (const char* grid : {"WIDTH 0\nHEIGHT 3\n", "WIDTH 5\nHEIGHT 0\n"}) {
    for (const char* format : {"ascii", "binary", "binary_compressed"}) {
      std::string file = std::string("FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\n") + grid +
                         "DATA " + format + "\n";
      if (std::string(format) == "binary_compressed") put(file, 0, 8);
      std::istringstream in(file);
      const auto cloud = read_pcd_cloud(in, "empty.pcd");
      CHECK(cloud.points.size() == 0);
      CHECK(cloud.points.width() * cloud.points.height() == 0);
      CHECK(cloud.color == PcdColor::rgb);
      CHECK(cloud.colors.empty());
      std::ostringstream out;
      agrimot::io::write_pcd(out, cloud);
      std::istringstream back(out.str());
      CHECK(read_pcd_cloud(back, "back.pcd").points.size() == 0);
    }
  }
}

TEST_CASE("a binary_compressed PCD declaring a 4 GB cloud is a ParseError before decoding",
          "[io][pcd]") {
  // 49 MB of LZF claimed to expand to 4 GB (2^28 points of x y z rgb): rejected on the header's
  // WIDTH x HEIGHT, with a few bytes of data present.
  std::string file =
      "FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nWIDTH 16384\nHEIGHT 16384\n"
      "DATA binary_compressed\n";
  put(file, 49000000, 4);
  put(file, 0xFFFFFFFF, 4);
  file += std::string(64, '\0');
  std::istringstream in(file);
  try {
    read_pcd(in, "huge.pcd");
    FAIL("no exception");
  } catch (const ParseError& e) {
    CHECK(e.line() == 4);  // the WIDTH line
    CHECK_THAT(e.what(), Catch::Contains("huge.pcd:4: WIDTH x HEIGHT = 268435456 points exceed") &&
                             Catch::Contains("Limits::max_cloud_points"));
  }
}

TEST_CASE("a PCD whose point data exceeds Limits::max_pcd_data_bytes is a ParseError",
          "[io][pcd]") {
  // Within the point limit (8192 x 8192 = 2^26 points), but 20 bytes a point are 1.25 GiB; and a
  // single point whose padding field has COUNT 2^31 - 1.
  const auto error_of = [](const std::string& header) {
    std::istringstream in(header + "DATA binary\n");
    try {
      read_pcd(in, "big.pcd");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of("FIELDS x y z pad\nSIZE 4 4 4 1\nTYPE F F F U\nCOUNT 1 1 1 8\n"
                      "WIDTH 8192\nHEIGHT 8192\n"),
             Catch::Contains("big.pcd:5: WIDTH x HEIGHT = 67108864 points of 20 bytes exceed") &&
                 Catch::Contains("Limits::max_pcd_data_bytes"));
  CHECK_THAT(error_of("FIELDS x y z pad\nSIZE 4 4 4 1\nTYPE F F F U\nCOUNT 1 1 1 2147483647\n"
                      "WIDTH 1\nHEIGHT 1\n"),
             Catch::Contains("points of 2147483659 bytes exceed"));
}
