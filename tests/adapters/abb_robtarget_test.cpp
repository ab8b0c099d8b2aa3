#include <catch2/catch.hpp>

#include <array>
#include <string>

#include "agrimot/abb/abb.hpp"

using agrimot::ParseError;
using agrimot::abb::parse_robtarget;
using agrimot::abb::parse_robtarget_data;

namespace {

/// Rotation matrices written out by hand (columns are the images of x, y, z).
Eigen::Matrix3d rows(double a, double b, double c, double d, double e, double f, double g, double h,
                     double i) {
  Eigen::Matrix3d m;
  m << a, b, c, d, e, f, g, h, i;
  return m;
}

std::string error_of(const std::string& text) {
  try {
    parse_robtarget(text, "targets.mod", 12);
  } catch (const ParseError& e) {
    CHECK(e.file() == "targets.mod");
    CHECK(e.line() == 12);
    return e.what();
  }
  FAIL("no ParseError for " << text);
  return "";
}

}  // namespace

TEST_CASE("a robtarget's parts are read, trans in metres", "[abb]") {
  const auto t = parse_robtarget_data(
      "[[600,-25.5,1200],[1,0,0,0],[0,-1,2,1],[9E+09,9E+09,9E+09,9E+09,9E+09,-45.5]]");
  CHECK(t.pose.translation().isApprox(Eigen::Vector3d(0.6, -0.0255, 1.2), 1e-15));
  CHECK(t.pose.linear().isIdentity(0));
  REQUIRE(t.robconf);
  CHECK(*t.robconf == std::array<int, 4>{0, -1, 2, 1});
  REQUIRE(t.extax);
  CHECK((*t.extax)[0] == 9e9);
  CHECK((*t.extax)[5] == -45.5);
}

TEST_CASE("robtarget rotations of 90 degrees about each axis", "[abb]") {
  // q = (cos 45°, sin 45° · axis), to RAPID's 7 digits; normalised on reading.
  const auto about = [](const char* q) -> Eigen::Matrix3d {
    return parse_robtarget(std::string("[[0,0,0],") + q + "]").linear();
  };
  CHECK(about("[0.7071068,0.7071068,0,0]").isApprox(rows(1, 0, 0, 0, 0, -1, 0, 1, 0), 1e-12));
  CHECK(about("[0.7071068,0,0.7071068,0]").isApprox(rows(0, 0, 1, 0, 1, 0, -1, 0, 0), 1e-12));
  CHECK(about("[0.7071068,0,0,0.7071068]").isApprox(rows(0, -1, 0, 1, 0, 0, 0, 0, 1), 1e-12));
  // 180° about x: y -> -y, z -> -z.
  CHECK(about("[0,1,0,0]").isApprox(rows(1, 0, 0, 0, -1, 0, 0, 0, -1), 1e-15));
}

TEST_CASE("a RAPID declaration and a plain pose are accepted", "[abb]") {
  const auto declared = parse_robtarget_data(
      "CONST robtarget pView := [ [ 10, 20, 30 ] ,\n [ +1, 0, 0, 0 ],\t[0,0,0,0],\n"
      "  [9E9,9E9,9E9,9E9,9E9,9E9] ];");
  CHECK(declared.pose.translation().isApprox(Eigen::Vector3d(0.01, 0.02, 0.03), 1e-15));
  const auto plain = parse_robtarget_data("[[1,2,3],[1,0,0,0]]");
  CHECK_FALSE(plain.robconf);
  CHECK_FALSE(plain.extax);
  // A norm within 1e-3 of 1 is rounding and normalised away.
  const auto rounded = parse_robtarget("[[0,0,0],[1.0005,0,0,0]]");
  CHECK(rounded.linear().isIdentity(1e-15));
}

TEST_CASE("malformed robtargets throw ParseError naming the field", "[abb]") {
  CHECK_THAT(error_of("[[1,2],[1,0,0,0]]"), Catch::Contains("trans"));
  CHECK_THAT(error_of("[[1,2,3],[1,0,zero,0]]"),
             Catch::Contains("rot[3]") && Catch::Contains("'zero'"));
  CHECK_THAT(error_of("[[1,2,3],[1.01,0,0,0]]"), Catch::Contains("rot") && Catch::Contains("norm"));
  CHECK_THAT(error_of("[[1,2,3],[0,0,0,0]]"), Catch::Contains("norm is 0"));
  CHECK_THAT(error_of("[[1,2,3],[1,0,0,0],[0,0.5,0,0]]"), Catch::Contains("robconf[2]"));
  CHECK_THAT(error_of("[[1,2,3],[1,0,0,0],[0,0,0,0],[1,2,3]]"), Catch::Contains("extax"));
  CHECK_THAT(error_of("[[1,2,3],[1,0,0,0]"), Catch::Contains("ends inside a list"));
  CHECK_THAT(error_of("[[1,2,3],[1,0,0,0]] x"), Catch::Contains("after the closing"));
  CHECK_THAT(error_of("[[1,2,3];[1,0,0,0]]"), Catch::Contains("expected ',' or ']'"));
  CHECK_THAT(error_of("robtarget p1;"), Catch::Contains("expected '['"));
  CHECK_THAT(error_of("[[1,,3],[1,0,0,0]]"), Catch::Contains("expected a number"));
  CHECK_THAT(error_of("[[1,2,3]]"), Catch::Contains("[trans, rot]"));
  CHECK_THAT(error_of("[[1,2,nan],[1,0,0,0]]"), Catch::Contains("trans[3]"));
  CHECK_THAT(error_of(std::string(100, '[')), Catch::Contains("nested too deep"));
  CHECK_THAT(error_of(""), Catch::Contains("expected '['"));
}
