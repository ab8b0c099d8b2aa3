#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "agrimot/io/pcd.hpp"

using agrimot::ParseError;
using agrimot::io::PcdFormat;
using agrimot::io::read_pcd;
using agrimot::io::read_pcd_header;

namespace {

const char* const kGoodHeader =
    "# .PCD v0.7 - Point Cloud Data file format\n"
    "VERSION 0.7\n"
    "FIELDS x y z normal _ intensity\n"
    "SIZE 4 4 8 4 1 2\n"
    "TYPE F F F F U U\n"
    "COUNT 1 1 1 3 2 1\n"
    "WIDTH 4\n"
    "HEIGHT 3\n"
    "VIEWPOINT 0.5 -1 2 0 1 0 0\n"
    "POINTS 12\n"
    "DATA binary\n";

/// The line of the ParseError that reading `text` as a PCD cloud throws.
std::size_t error_line(const std::string& text) {
  std::istringstream in(text);
  try {
    read_pcd(in, "bad.pcd");
  } catch (const ParseError& e) {
    CHECK(e.file() == "bad.pcd");
    return e.line();
  }
  FAIL("no ParseError for:\n" << text);
  return 0;
}

/// kGoodHeader with line `line` (1-based) replaced by `replacement` ("" drops it).
std::string with_line(std::size_t line, const std::string& replacement) {
  std::istringstream in(kGoodHeader);
  std::string out;
  std::string text;
  for (std::size_t i = 1; std::getline(in, text); ++i) {
    if (i != line) {
      out += text + "\n";
    } else if (!replacement.empty()) {
      out += replacement + "\n";
    }
  }
  return out;
}

}  // namespace

TEST_CASE("a PCD header is read field by field", "[io][pcd]") {
  std::istringstream in(kGoodHeader);
  const auto h = read_pcd_header(in, "good.pcd");
  CHECK(h.version == "0.7");
  REQUIRE(h.fields.size() == 6);
  CHECK(h.fields[2].name == "z");
  CHECK(h.fields[2].size == 8);
  CHECK(h.fields[3].name == "normal");
  CHECK(h.fields[3].count == 3);
  CHECK(h.fields[4].type == 'U');
  CHECK(h.fields[4].bytes() == 2);
  CHECK(h.width == 4);
  CHECK(h.height == 3);
  CHECK(h.points() == 12);
  CHECK(h.point_bytes() == 4 + 4 + 8 + 12 + 2 + 2);
  CHECK(h.format == PcdFormat::binary);
  CHECK(h.viewpoint.translation == Eigen::Vector3d(0.5, -1, 2));
  CHECK(h.viewpoint.rotation.w() == 0);
  CHECK(h.viewpoint.rotation.x() == 1);
  CHECK(h.find("intensity") == 5);
  CHECK(h.find("rgb") == -1);
  // The stream is left at the first data byte.
  CHECK(in.peek() == std::char_traits<char>::eof());
}

TEST_CASE("optional header lines take their defaults", "[io][pcd]") {
  std::istringstream in("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 5\nDATA ascii\n");
  const auto h = read_pcd_header(in, "minimal.pcd");
  CHECK(h.height == 1);
  CHECK(h.fields[1].count == 1);
  CHECK(h.viewpoint.rotation.w() == 1);
  CHECK(h.format == PcdFormat::ascii);
}

TEST_CASE("CRLF line ends and comment lines are accepted", "[io][pcd]") {
  std::istringstream in(
      "# comment\r\nFIELDS x y z\r\nSIZE 4 4 4\r\nTYPE F F F\r\n"
      "WIDTH 1\r\nHEIGHT 1\r\nDATA ascii\r\n1 2 3\r\n");
  const auto cloud = read_pcd(in, "crlf.pcd");
  CHECK(cloud.point(0, 0) == Eigen::Vector3f(1, 2, 3));
}

TEST_CASE("a malformed header throws ParseError at the offending line", "[io][pcd]") {
  CHECK(error_line(with_line(2, "VERSION")) == 2);                          // no value
  CHECK(error_line(with_line(3, "FIELDS x y z normal _ x")) == 3);          // x twice
  CHECK(error_line(with_line(4, "SIZE 4 4 8 4 1")) == 4);                   // 5 sizes, 6 fields
  CHECK(error_line(with_line(4, "SIZE 4 4 8 4 1 two")) == 4);               // not a number
  CHECK(error_line(with_line(5, "TYPE F F F F U Q")) == 5);                 // no such type
  CHECK(error_line(with_line(5, "TYPE F F U F U U")) == 5);                 // z must be F
  CHECK(error_line(with_line(4, "SIZE 4 4 8 2 1 2")) == 5);                 // F2 is no type
  CHECK(error_line(with_line(6, "COUNT 1 1 1 3 0 1")) == 6);                // COUNT 0
  CHECK(error_line(with_line(6, "COUNT 1 2 1 3 2 1")) == 6);                // y with COUNT 2
  CHECK(error_line(with_line(7, "WIDTH -4")) == 7);                         // negative
  CHECK(error_line(with_line(7, "WIDTH 4 4")) == 7);                        // two values
  CHECK(error_line(with_line(8, "HEIGHT 3\nHEIGHT 3")) == 9);               // repeated
  CHECK(error_line(with_line(9, "VIEWPOINT 0 0 0 1 0 0")) == 9);            // 6 values
  CHECK(error_line(with_line(9, "VIEWPOINT 0 0 nan 1 0 0 0")) == 9);        // not finite
  CHECK(error_line(with_line(10, "POINTS 13")) == 10);                      // != 4 x 3
  CHECK(error_line(with_line(11, "DATA binary_lzf")) == 11);                // no such encoding
  CHECK(error_line(with_line(10, "PONTS 12")) == 10);                       // unknown keyword
  CHECK(error_line(with_line(3, "FIELDS x y normal _ intensity w")) == 3);  // no z
  CHECK(error_line(with_line(4, "")) == 10);                                // no SIZE: at DATA
  CHECK(error_line(with_line(7, "")) == 10);                                // no WIDTH: at DATA
  CHECK(error_line(with_line(11, "")) == 10);                               // no DATA: last line
  CHECK(error_line("") == 0);                                               // empty file
}

TEST_CASE("a missing file throws ParseError naming it", "[io][pcd]") {
  CHECK_THROWS_AS(read_pcd("/nonexistent/cloud.pcd"), ParseError);
  CHECK_THROWS_WITH(read_pcd_header("/nonexistent/cloud.pcd"),
                    Catch::Contains("/nonexistent/cloud.pcd"));
}
