// VoxelCloud: merged clouds thinned to one mean point per voxel, checked on hand-placed points.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "agrimot/core/error.hpp"
#include "experiment/voxel_cloud.hpp"

using agrimot::VoxelCloud;
using Eigen::Vector3d;

TEST_CASE("VoxelCloud averages the points of each voxel, ordered by voxel", "[experiment]") {
  VoxelCloud cloud(0.01);
  cloud.add(Vector3d(0.012, 0.001, 0.001));  // voxel (1, 0, 0)
  cloud.add(Vector3d(0.018, 0.009, 0.003));  // voxel (1, 0, 0)
  cloud.add(Vector3d(-0.005, 0.0, 0.0));     // voxel (-1, 0, 0)
  REQUIRE(cloud.size() == 2);
  const auto points = cloud.points();
  REQUIRE(points.size() == 2);
  CHECK(points[0].isApprox(Vector3d(-0.005, 0, 0)));
  CHECK(points[1].isApprox(Vector3d(0.015, 0.005, 0.002)));
}

TEST_CASE("VoxelCloud keeps the region's points and the valid cloud points", "[experiment]") {
  agrimot::Roid region;
  region.lower = Vector3d(0, 0, 0.5);
  VoxelCloud cloud(0.005, region);
  agrimot::PointCloudf frame(2, 2);                     // all NaN: no return
  frame.set(0, 0, Eigen::Vector3f(0.1f, 0.1f, 0.1f));   // camera z 0.1 -> robot z 1.1: kept
  frame.set(1, 1, Eigen::Vector3f(0.1f, 0.1f, -0.7f));  // behind the camera: not a valid point
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vector3d(0, 0, 1);
  cloud.add(frame.view(), T);
  cloud.add(Vector3d(0.1, 0.1, 0.4));  // below the region
  const auto points = cloud.points();
  REQUIRE(points.size() == 1);
  CHECK(points[0].isApprox(Vector3d(0.1, 0.1, 1.1), 1e-6));
}

TEST_CASE("VoxelCloud rejects a voxel size that is not positive and finite", "[experiment]") {
  CHECK_THROWS_AS(VoxelCloud(0), agrimot::InvalidArgument);
  CHECK_THROWS_AS(VoxelCloud(std::numeric_limits<double>::infinity()), agrimot::InvalidArgument);
}
