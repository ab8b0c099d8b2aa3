// MOTChallenge txt reading, writing and validation.
#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "agrimot/io/mot_txt.hpp"

using agrimot::ParseError;
using agrimot::io::MotRecord;
using agrimot::io::parse_mot_txt;

namespace {

std::vector<MotRecord> parse(const std::string& text) {
  std::istringstream in(text);
  return parse_mot_txt(in, "test.txt");
}

/// The line number of the ParseError that parsing `text` throws (0 when none is thrown).
std::size_t error_line(const std::string& text) {
  try {
    parse(text);
  } catch (const ParseError& e) {
    CHECK(e.file() == "test.txt");
    return e.line();
  }
  return 0;
}

}  // namespace

TEST_CASE("MOT txt reads 6 to 10 columns with defaults for the missing ones", "[eval][mot_txt]") {
  const auto r = parse(
      "1,3,113.84,274.5,57.307,130.05,-1,-1,-1,-1\n"
      "2, 4 ,1,2,3,4\r\n"
      "\n"
      "2,5,1,2,3,4,0.5,\n"
      "3,6,1,2,3,4,1,7.5,8,9\n");
  REQUIRE(r.size() == 4);
  CHECK(r[0].frame == 1);
  CHECK(r[0].id == 3);
  CHECK(r[0].box.x == 113.84);
  CHECK(r[0].box.h == 130.05);
  CHECK(r[0].conf == -1);
  CHECK(r[1].id == 4);
  CHECK(r[1].conf == 1);  // default
  CHECK(r[1].x == -1);
  CHECK(r[2].conf == 0.5);
  CHECK(r[3].x == 7.5);
  CHECK(r[3].z == 9);
}

TEST_CASE("MOT txt rejects malformed lines with file and line", "[eval][mot_txt]") {
  CHECK(error_line("1,1,0,0,1,1\n1,2,0,0,1,1\n1,1,5,5,1,1\n") == 3);  // id 1 twice in frame 1
  CHECK_THROWS_WITH(parse("1,1,0,0,1,1\n1,2,0,0,1,1\n1,1,5,5,1,1\n"),
                    Catch::Contains("id 1 appears twice in frame 1 (first on line 1)"));
  CHECK(error_line("1,1,0,0,1,1\n2,1,0,zero,1,1\n") == 2);
  CHECK(error_line("1,1,0,0,-1,1\n") == 1);  // negative width
  CHECK(error_line("1,1,0,0,1,-0.5\n") == 1);
  CHECK(error_line("0,1,0,0,1,1\n") == 1);  // frames start at 1
  CHECK(error_line("1.5,1,0,0,1,1\n") == 1);
  CHECK(error_line("1,2.5,0,0,1,1\n") == 1);
  CHECK(error_line("1,1,0,0,1\n") == 1);
  CHECK(error_line("1,1,0,0,1,1,1,1,1,1,1\n") == 1);
  CHECK(error_line("1,1,nan,0,1,1\n") == 1);
  CHECK(error_line("1,1,0,inf,1,1\n") == 1);
  CHECK(error_line("1,1,,0,1,1\n") == 1);
  CHECK(error_line("1,1,0,0,1,1\n2,1,0,0,1,1\n") == 0);  // same id in two frames is fine
}

TEST_CASE("MOT txt round-trips through the writer exactly", "[eval][mot_txt]") {
  std::vector<MotRecord> records = {{1, 7, {0.1, 1e-7, 123456.789, 3}, 0.25, -1, -1, -1},
                                    {12, 3, {5, 6, 7, 8}, 1, 1.5, -2.25, 1e10}};
  std::ostringstream out;
  agrimot::io::write_mot_txt(out, records);
  CHECK(out.str().substr(0, 32) == "1,7,0.1,1e-07,123456.789,3,0.25,");
  const auto back = parse(out.str());
  REQUIRE(back.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(back[i].frame == records[i].frame);
    CHECK(back[i].id == records[i].id);
    CHECK(back[i].box.x == records[i].box.x);
    CHECK(back[i].box.y == records[i].box.y);
    CHECK(back[i].box.w == records[i].box.w);
    CHECK(back[i].box.h == records[i].box.h);
    CHECK(back[i].conf == records[i].conf);
    CHECK(back[i].z == records[i].z);
  }
}

TEST_CASE("ground truth drops boxes whose conf truncates to 0, as MOTChallenge",
          "[eval][mot_txt]") {
  const auto r =
      parse("1,1,0,0,1,1,1\n1,2,0,0,1,1,0\n1,3,0,0,1,1,0.5\n1,4,0,0,1,1,-1\n1,5,0,0,1,1\n");
  const agrimot::FrameBoxes gt = agrimot::io::ground_truth_boxes(r);
  CHECK(gt.num_boxes() == 3);  // ids 1, 4, 5
  CHECK(gt.original_id(0) == 1);
  CHECK(gt.original_id(1) == 4);
  CHECK(gt.original_id(2) == 5);
  CHECK(agrimot::io::tracker_boxes(r).num_boxes() == 5);
}

TEST_CASE("reading a missing file is a ParseError naming it", "[eval][mot_txt]") {
  CHECK_THROWS_AS(agrimot::io::read_mot_txt("/nonexistent/gt.txt"), ParseError);
}
