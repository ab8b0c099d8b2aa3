#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "agrimot/opencv/opencv.hpp"

using agrimot::InvalidArgument;
using agrimot::Mask;
using agrimot::ParseError;
using agrimot::PointCloud;

namespace {

const std::string kSlambook = std::string(AGRIMOT_TEST_DATA_DIR) + "/real/slambook_rgbd_poses";

}  // namespace

TEST_CASE("a CV_32FC3 Mat is viewed as a cloud without copying, through its step", "[opencv]") {
  cv::Mat mat(4, 5, CV_32FC3);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 5; ++c) mat.at<cv::Vec3f>(r, c) = cv::Vec3f(float(c), float(r), 10.0f);
  }
  const cv::Mat roi = mat(cv::Rect(1, 2, 3, 2));  // columns 1..3 of rows 2..3: a padded step
  const auto view = agrimot::opencv::cloud_view(roi);
  CHECK(view.width() == 3);
  CHECK(view.height() == 2);
  CHECK(view.point(0, 0) == Eigen::Vector3f(1, 2, 10));
  CHECK(view.point(1, 2) == Eigen::Vector3f(3, 3, 10));
  mat.at<cv::Vec3f>(3, 3)[2] = 7;  // the view sees the Mat's memory
  CHECK(view.point(1, 2).z() == 7);

  cv::Mat four(2, 2, CV_64FC4, cv::Scalar(1, 2, 3, 99));
  const auto view4 = agrimot::opencv::cloud_view<double>(four);
  CHECK(view4.point(1, 1) == Eigen::Vector3d(1, 2, 3));

  CHECK_THROWS_AS(agrimot::opencv::cloud_view(cv::Mat(2, 2, CV_8UC3)), InvalidArgument);
  CHECK_THROWS_AS(agrimot::opencv::cloud_view(cv::Mat(2, 2, CV_32FC2)), InvalidArgument);
  CHECK_THROWS_AS(agrimot::opencv::cloud_view<double>(mat), InvalidArgument);
  CHECK(agrimot::opencv::cloud_view(cv::Mat()).size() == 0);
}

TEST_CASE("PointCloud storage is shown to OpenCV as a Mat and copied both ways", "[opencv]") {
  PointCloud<float> cloud(3, 2);
  cloud.set(1, 2, {4, 5, 6});
  cv::Mat shared = agrimot::opencv::mat_view(cloud);
  CHECK(shared.type() == CV_32FC3);
  CHECK(shared.at<cv::Vec3f>(1, 2) == cv::Vec3f(4, 5, 6));
  shared.at<cv::Vec3f>(0, 0) = cv::Vec3f(1, 2, 3);
  CHECK(cloud.point(0, 0) == Eigen::Vector3f(1, 2, 3));

  const cv::Mat copy = agrimot::opencv::to_mat(cloud.view());
  CHECK(copy.data != shared.data);
  CHECK(copy.at<cv::Vec3f>(1, 2) == cv::Vec3f(4, 5, 6));
  CHECK(std::isnan(copy.at<cv::Vec3f>(0, 1)[0]));
  const auto back = agrimot::opencv::to_point_cloud(copy);
  CHECK(back.point(0, 0) == Eigen::Vector3f(1, 2, 3));
  CHECK_FALSE(back.valid(1, 1));
}

TEST_CASE("masks to and from CV_8U Mats and PNG files", "[opencv]") {
  cv::Mat m(3, 4, CV_8UC1, cv::Scalar(0));
  m.at<std::uint8_t>(1, 2) = 1;
  m.at<std::uint8_t>(2, 3) = 200;
  const Mask mask = agrimot::opencv::mask_from_mat(m);
  CHECK(mask.frame_height() == 3);
  CHECK(mask.frame_width() == 4);
  CHECK(mask.count() == 2);
  CHECK(mask(1, 2));
  CHECK(mask(2, 3));
  CHECK_FALSE(mask(0, 0));

  Mask boxed(3, 4, agrimot::Box<int>{1, 1, 2, 2});
  boxed.set(2, 2, true);
  const cv::Mat out = agrimot::opencv::mask_to_mat(boxed);
  CHECK(cv::countNonZero(out) == 1);
  CHECK(out.at<std::uint8_t>(2, 2) == 255);

  const std::string png = "agrimot_opencv_mask_test.png";
  REQUIRE(cv::imwrite(png, m));
  CHECK(agrimot::opencv::read_mask_image(png) == mask);
  REQUIRE(cv::imwrite(png, cv::Mat(3, 4, CV_8UC3, cv::Scalar(0, 0, 255))));
  CHECK_THROWS_AS(agrimot::opencv::read_mask_image(png), ParseError);
  std::remove(png.c_str());
  CHECK_THROWS_AS(agrimot::opencv::read_mask_image("/nonexistent/mask.png"), ParseError);
  CHECK_THROWS_AS(agrimot::opencv::mask_from_mat(cv::Mat(2, 2, CV_16UC1)), InvalidArgument);
}

TEST_CASE("16-bit PGM depth reads in its big-endian byte order", "[opencv][real]") {
  // The folder's README: frame 1 has 209,236 valid pixels, 946..9823 mm.
  const cv::Mat depth = agrimot::opencv::read_depth_image(kSlambook + "/depth/1.pgm");
  CHECK(depth.cols == 640);
  CHECK(depth.rows == 480);
  CHECK(cv::countNonZero(depth) == 209236);
  double low = 0;
  double high = 0;
  cv::minMaxLoc(depth, &low, &high, nullptr, nullptr, depth != 0);
  CHECK(low == 946);
  CHECK(high == 9823);
  CHECK_THROWS_AS(agrimot::opencv::read_depth_image(kSlambook + "/color/1.png"), ParseError);
}

TEST_CASE("a cloud's z becomes a CV_16U depth image", "[opencv]") {
  PointCloud<float> cloud(2, 2);
  cloud.set(0, 0, {0.1f, 0.2f, 0.5f});
  cloud.set(1, 1, {0, 0, 1.23449f});
  const cv::Mat depth = agrimot::opencv::depth_from_cloud(cloud.view(), 0.001);
  CHECK(depth.type() == CV_16UC1);
  CHECK(depth.at<std::uint16_t>(0, 0) == 500);
  CHECK(depth.at<std::uint16_t>(0, 1) == 0);  // NaN: no return
  CHECK(depth.at<std::uint16_t>(1, 1) == 1234);
  cloud.set(1, 0, {0, 0, 70.0f});
  CHECK_THROWS_AS(agrimot::opencv::depth_from_cloud(cloud.view(), 0.001), InvalidArgument);
  CHECK_THROWS_AS(agrimot::opencv::depth_from_cloud(cloud.view(), 0.0), InvalidArgument);
}
