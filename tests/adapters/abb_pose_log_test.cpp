#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "agrimot/abb/abb.hpp"

using agrimot::InvalidArgument;
using agrimot::ParseError;
using agrimot::abb::camera_pose;
using agrimot::abb::parse_robtarget;
using agrimot::abb::read_pose_log;

namespace {

std::string log_error(const std::string& text, std::size_t* line = nullptr) {
  std::istringstream in(text);
  try {
    read_pose_log(in, "poses.csv");
  } catch (const ParseError& e) {
    if (line != nullptr) *line = e.line();
    return e.what();
  }
  FAIL("no ParseError for " << text);
  return "";
}

}  // namespace

TEST_CASE("a pose log with a header finds columns by name", "[abb]") {
  std::istringstream in(
      "# flange poses, tool0 in wobj0\n"
      "frame, q1, q2, q3, q4, x, y, z, stamp\n"
      "\n"
      "7, 0.7071068, 0, 0, 0.7071068, 500, 0, 1000, 12.5\n"
      "8, 1, 0, 0, 0, -100, 250.5, 0, 13.0\r\n");
  const auto log = read_pose_log(in, "poses.csv");
  REQUIRE(log.size() == 2);
  CHECK(log[0].stamp == 12.5);
  CHECK(log[0].pose.translation().isApprox(Eigen::Vector3d(0.5, 0, 1.0), 1e-15));
  CHECK(
      (log[0].pose.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  CHECK(log[1].pose.translation().isApprox(Eigen::Vector3d(-0.1, 0.2505, 0), 1e-15));
}

TEST_CASE("a pose log without a header is stamp,x,y,z,q1,q2,q3,q4", "[abb]") {
  std::istringstream in("0,1,2,3,1,0,0,0\n0.1,4,5,6,0,1,0,0\n");
  const auto log = read_pose_log(in, "poses.csv");
  REQUIRE(log.size() == 2);
  CHECK(log[1].stamp == 0.1);
  CHECK(log[1].pose.translation().isApprox(Eigen::Vector3d(0.004, 0.005, 0.006), 1e-15));
  CHECK((log[1].pose.linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitY()));
}

TEST_CASE("malformed pose logs name the line and column", "[abb]") {
  std::size_t line = 0;
  CHECK_THAT(log_error("stamp,x,y,q1,q2,q3,q4\n", &line), Catch::Contains("no column 'z'"));
  CHECK(line == 1);
  CHECK_THAT(log_error("0,1,2,3,1,0,0,0\n# ok\n1,1,two,3,1,0,0,0\n", &line),
             Catch::Contains("column 'y'") && Catch::Contains("'two'"));
  CHECK(line == 3);
  CHECK_THAT(log_error("0,1,2,3,1,0,0\n", &line), Catch::Contains("expected 8"));
  CHECK_THAT(log_error("0,1,2,3,1,0,0,0,9\n", &line), Catch::Contains("expected 8"));
  CHECK_THAT(log_error("stamp,x,y,z,q1,q2,q3,q4\n0,1,2,3,1,0,0\n", &line),
             Catch::Contains("at least 8"));
  CHECK(line == 2);
  CHECK_THAT(log_error("0,1,2,3,0.9,0,0,0\n", &line),
             Catch::Contains("q1..q4") && Catch::Contains("norm"));
  CHECK_THAT(log_error("0,1,2,3,1,0,0,inf\n", &line), Catch::Contains("column 'q4'"));
  CHECK_THROWS_AS(read_pose_log("/nonexistent/poses.csv"), ParseError);
}

TEST_CASE("the hand-eye composition T_rob_cam = T_rob_flange T_flange_cam", "[abb]") {
  // Flange at (0.5, 0, 1.0) m, turned 90° about the base z axis.
  const Eigen::Isometry3d T_rob_flange =
      parse_robtarget("[[500,0,1000],[0.7071068,0,0,0.7071068]]");
  // Camera 5 cm along the flange's x and 10 cm along its z, turned 90° about the flange's x.
  const Eigen::Isometry3d T_flange_cam =
      agrimot::abb::pose_from_quaternion({0.05, 0, 0.1}, std::sqrt(0.5), std::sqrt(0.5), 0, 0);
  const Eigen::Isometry3d T_rob_cam = camera_pose(T_rob_flange, T_flange_cam);
  // By hand: the camera origin is R_z(90°)·(0.05, 0, 0.1) + (0.5, 0, 1) = (0.5, 0.05, 1.1).
  CHECK(T_rob_cam.translation().isApprox(Eigen::Vector3d(0.5, 0.05, 1.1), 1e-12));
  // A point 1 m in front of the camera: R_x(90°)·(0, 0, 1) = (0, −1, 0) in the flange frame, plus
  // the offset (0.05, −1, 0.1); R_z(90°) maps it to (1, 0.05, 0.1); plus (0.5, 0, 1).
  CHECK((T_rob_cam * Eigen::Vector3d(0, 0, 1)).isApprox(Eigen::Vector3d(1.5, 0.05, 1.1), 1e-12));
  // The camera's optical axis points along the base's +x.
  CHECK((T_rob_cam.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));

  const std::vector<agrimot::abb::StampedPose> log = {{3.5, T_rob_flange}};
  const auto cams = agrimot::abb::camera_poses(log, T_flange_cam);
  REQUIRE(cams.size() == 1);
  CHECK(cams[0].stamp == 3.5);
  CHECK(cams[0].pose.isApprox(T_rob_cam));
}

TEST_CASE("the hand-eye composition rejects transforms that are not rigid", "[abb]") {
  Eigen::Isometry3d scaled = Eigen::Isometry3d::Identity();
  scaled.linear() *= 1.01;
  CHECK_THROWS_WITH(camera_pose(scaled, Eigen::Isometry3d::Identity()),
                    Catch::Contains("T_rob_flange"));
  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(camera_pose(Eigen::Isometry3d::Identity(), nan),
                    Catch::Contains("T_flange_cam"));
  Eigen::Isometry3d mirror = Eigen::Isometry3d::Identity();
  mirror.linear()(2, 2) = -1;
  CHECK_THROWS_AS(camera_pose(mirror, Eigen::Isometry3d::Identity()), InvalidArgument);
  CHECK_THROWS_AS(agrimot::abb::pose_from_quaternion({0, 0, 0}, 2, 0, 0, 0), InvalidArgument);
}
