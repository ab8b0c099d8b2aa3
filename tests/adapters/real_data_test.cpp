// Real recordings through the adapters together: depth images (OpenCV) deprojected with the
// RealSense camera model (l515), compared with PCL's clouds (io), and moved between frames with
// poses (abb's quaternion convention).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "agrimot/abb/pose.hpp"
#include "agrimot/io/pcd.hpp"
#include "agrimot/l515/l515.hpp"
#include "agrimot/opencv/depth_mat.hpp"

using agrimot::PointCloud;
using agrimot::l515::DistortionModel;
using agrimot::l515::Intrinsics;

namespace {

const std::string kData = std::string(AGRIMOT_TEST_DATA_DIR) + "/real/";

Intrinsics pinhole(int width, int height, double fx, double fy, double cx, double cy,
                   double depth_scale) {
  Intrinsics in;
  in.width = width;
  in.height = height;
  in.fx = fx;
  in.fy = fy;
  in.ppx = cx;
  in.ppy = cy;
  in.model = DistortionModel::none;
  in.depth_scale = depth_scale;
  return in;
}

PointCloud<float> deproject(const Intrinsics& in, const cv::Mat& depth) {
  return agrimot::l515::deproject_depth(in, depth.ptr<std::uint16_t>(), depth.cols, depth.rows,
                                        static_cast<std::ptrdiff_t>(depth.step1()));
}

}  // namespace

TEST_CASE("PCL's Kinect clouds are the deprojection of their depth TIFFs", "[real][l515][io]") {
  // The folder's intrinsics XML: fx = fy = 525, cx = 320, cy = 240, z = 0.001 · depth.
  const Intrinsics kinect = pinhole(640, 480, 525, 525, 320, 240, 0.001);
  for (const char* stamp :
       {"20121214T142255.814212", "20121214T142256.068683", "20121214T142256.332395"}) {
    CAPTURE(stamp);
    const std::string frame = kData + "pcl_kinect_grabber/";
    const cv::Mat depth =
        agrimot::opencv::read_depth_image(frame + "tiff/frame_" + stamp + "_depth.tiff");
    const auto ours = deproject(kinect, depth);
    const auto pcl = agrimot::io::read_pcd(frame + "pcd/frame_" + stamp + ".pcd");
    REQUIRE(pcl.width() == 640);
    REQUIRE(pcl.height() == 480);
    std::size_t nan_mismatches = 0;
    std::size_t valid = 0;
    double max_error = 0;
    for (int row = 0; row < 480; ++row) {
      for (int col = 0; col < 640; ++col) {
        const bool no_depth = depth.at<std::uint16_t>(row, col) == 0;
        const auto p = pcl.point(row, col);
        nan_mismatches += no_depth != std::isnan(p.z());
        if (no_depth) continue;
        ++valid;
        max_error =
            std::max(max_error, (p.cast<double>() - ours.point(row, col).cast<double>()).norm());
      }
    }
    CHECK(nan_mismatches == 0);
    CHECK(valid > 260000);
    CHECK(max_error <= 1e-6);
  }
}

TEST_CASE("the WUR tomato depth image deprojects with its color_int intrinsics", "[real][l515]") {
  Intrinsics in =
      agrimot::l515::read_intrinsics_json(kData + "wur_tomato_depth/oak-d-s2-poe_conf.json",
                                          "/color_int", agrimot::l515::ForeignDistortion::ignore);
  in.depth_scale = 0.001;  // no DepthScale key: the demo's default, millimetres
  const cv::Mat depth =
      agrimot::opencv::read_depth_image(kData + "wur_tomato_depth/A_1a111b40_depth.png");
  const auto cloud = deproject(in, depth);
  std::size_t valid = 0;
  double z_min = 1e9;
  double z_max = 0;
  for (int row = 0; row < cloud.height(); ++row) {
    for (int col = 0; col < cloud.width(); ++col) {
      if (!cloud.valid(row, col)) continue;
      ++valid;
      const double z = cloud.point(row, col).z();
      z_min = std::min(z_min, z);
      z_max = std::max(z_max, z);
    }
  }
  // The folder's README: 7,839,160 of 8,294,400 pixels valid, 730..2505 mm.
  CHECK(valid == 7839160);
  CHECK(z_min == Approx(0.730).margin(1e-6));
  CHECK(z_max == Approx(2.505).margin(1e-6));
  // The principal point's ray is the optical axis.
  const auto centre = agrimot::l515::deproject(in, in.ppx, in.ppy, 1.5);
  CHECK(centre.head<2>().norm() < 1e-15);
}

namespace {

/// slambook's pose.txt: one "tx ty tz qx qy qz qw" line per frame, T_wc (camera → world).
std::vector<Eigen::Isometry3d> read_slambook_poses(const std::string& path) {
  std::ifstream in(path);
  std::vector<Eigen::Isometry3d> poses;
  double t[3];
  double q[4];
  while (in >> t[0] >> t[1] >> t[2] >> q[0] >> q[1] >> q[2] >> q[3]) {
    poses.push_back(agrimot::abb::pose_from_quaternion({t[0], t[1], t[2]}, q[3], q[0], q[1], q[2]));
  }
  return poses;
}

/// Fraction of frame `from`'s points that, moved into frame `to` by T_to_from and projected,
/// land on a pixel whose depth agrees within 3 %, among those landing on a pixel with depth.
double agreement(const PointCloud<float>& from, const Eigen::Isometry3d& T_to_from,
                 const Intrinsics& in, const cv::Mat& depth_to, std::size_t& overlapping) {
  std::size_t agree = 0;
  overlapping = 0;
  for (int row = 0; row < from.height(); ++row) {
    for (int col = 0; col < from.width(); ++col) {
      if (!from.valid(row, col)) continue;
      const Eigen::Vector3d p = T_to_from * from.point(row, col).cast<double>();
      if (!(p.z() > 0)) continue;
      const Eigen::Vector2d pixel = agrimot::l515::project(in, p);
      const long u = std::lround(pixel.x());
      const long v = std::lround(pixel.y());
      if (u < 0 || v < 0 || u >= in.width || v >= in.height) continue;
      const std::uint16_t d = depth_to.at<std::uint16_t>(static_cast<int>(v), static_cast<int>(u));
      if (d == 0) continue;
      ++overlapping;
      const double z = d * in.depth_scale;
      agree += std::abs(p.z() - z) <= 0.03 * z;
    }
  }
  return overlapping == 0 ? 0 : static_cast<double>(agree) / static_cast<double>(overlapping);
}

}  // namespace

TEST_CASE("slambook frames agree where they overlap once moved through the world frame",
          "[real][l515][abb]") {
  // The folder's README: fx = 518, fy = 519, cx = 325.5, cy = 253.5, depth in mm.
  const Intrinsics in = pinhole(640, 480, 518, 519, 325.5, 253.5, 0.001);
  const std::string dir = kData + "slambook_rgbd_poses/";
  const auto T_wc = read_slambook_poses(dir + "pose.txt");
  REQUIRE(T_wc.size() == 5);
  const cv::Mat depth2 = agrimot::opencv::read_depth_image(dir + "depth/2.pgm");
  const cv::Mat depth3 = agrimot::opencv::read_depth_image(dir + "depth/3.pgm");
  const auto cloud2 = deproject(in, depth2);

  // p_3 = T_wc3⁻¹ · T_wc2 · p_2.
  std::size_t overlapping = 0;
  const double right = agreement(cloud2, T_wc[2].inverse() * T_wc[1], in, depth3, overlapping);
  CAPTURE(right, overlapping);
  CHECK(overlapping > 50000);
  CHECK(right >= 0.70);
  // Reading the poses as world → camera instead breaks the agreement.
  std::size_t inverted_overlap = 0;
  const double wrong = agreement(cloud2, T_wc[2] * T_wc[1].inverse(), in, depth3, inverted_overlap);
  CAPTURE(wrong, inverted_overlap);
  CHECK(wrong < 0.10);
}
