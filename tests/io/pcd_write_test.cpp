#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "agrimot/io/pcd.hpp"

using agrimot::Error;
using agrimot::InvalidArgument;
using agrimot::PointCloud;
using agrimot::io::PcdCloud;
using agrimot::io::PcdColor;
using agrimot::io::PcdFormat;
using agrimot::io::read_pcd_cloud;
using agrimot::io::write_pcd;

namespace {

/// Equal coordinate by coordinate, NaN equal to NaN (NaN marks an invalid point).
template <class Scalar>
bool same_points(const PointCloud<Scalar>& a, const PointCloud<Scalar>& b) {
  if (a.width() != b.width() || a.height() != b.height()) return false;
  for (std::size_t i = 0; i < 3 * a.size(); ++i) {
    const Scalar p = a.data()[i];
    const Scalar q = b.data()[i];
    if (!(p == q || (std::isnan(p) && std::isnan(q)))) return false;
  }
  return true;
}

/// A 7 × 5 cloud of values that need every digit (thirds, tiny and huge magnitudes) and NaNs.
template <class Scalar>
PcdCloud<Scalar> sample_cloud(PcdColor color) {
  PcdCloud<Scalar> cloud;
  cloud.points = PointCloud<Scalar>(7, 5);
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  for (int row = 0; row < 5; ++row) {
    for (int col = 0; col < 7; ++col) {
      const Scalar k = static_cast<Scalar>(row * 7 + col);
      if ((row + col) % 4 == 3) {
        cloud.points.set(row, col, {nan, nan, nan});
      } else {
        cloud.points.set(
            row, col, {k / 3, -k * static_cast<Scalar>(1e-7), static_cast<Scalar>(1e30) / (k + 1)});
      }
      if (color != PcdColor::none) {
        cloud.colors.push_back(0x01020304u * static_cast<std::uint32_t>(row * 7 + col));
      }
    }
  }
  cloud.color = color;
  cloud.viewpoint.translation = {0.1, -2.0 / 3.0, 1e-9};
  cloud.viewpoint.rotation = Eigen::Quaterniond(std::sqrt(0.5), 0, std::sqrt(0.5), 0);
  return cloud;
}

template <class Scalar>
PcdCloud<Scalar> round_trip(const PcdCloud<Scalar>& cloud, PcdFormat format) {
  std::stringstream file;
  write_pcd(file, cloud, format);
  return read_pcd_cloud<Scalar>(file, "round_trip.pcd");
}

}  // namespace

TEMPLATE_TEST_CASE("PCD round trips are exact in all three encodings", "[io][pcd]", float, double) {
  for (const auto format : {PcdFormat::ascii, PcdFormat::binary, PcdFormat::binary_compressed}) {
    for (const auto color : {PcdColor::none, PcdColor::rgb, PcdColor::rgba}) {
      CAPTURE(static_cast<int>(format), static_cast<int>(color));
      const auto cloud = sample_cloud<TestType>(color);
      const auto back = round_trip(cloud, format);
      CHECK(same_points(back.points, cloud.points));
      CHECK(back.color == color);
      CHECK(back.colors == cloud.colors);
      CHECK(back.viewpoint.translation == cloud.viewpoint.translation);
      CHECK(back.viewpoint.rotation.coeffs() == cloud.viewpoint.rotation.coeffs());
    }
  }
}

TEST_CASE("the written header is PCL's v0.7 layout", "[io][pcd]") {
  PcdCloud<float> cloud;
  cloud.points = PointCloud<float>(2, 1);
  cloud.points.set(0, 0, {1, 0.5f, -2});
  cloud.color = PcdColor::rgb;
  cloud.colors = {0xFF8000, 0x0000FF};
  std::ostringstream ascii;
  write_pcd(ascii, cloud, PcdFormat::ascii);
  CHECK(ascii.str() ==
        "# .PCD v0.7 - Point Cloud Data file format\n"
        "VERSION 0.7\n"
        "FIELDS x y z rgb\n"
        "SIZE 4 4 4 4\n"
        "TYPE F F F U\n"
        "COUNT 1 1 1 1\n"
        "WIDTH 2\n"
        "HEIGHT 1\n"
        "VIEWPOINT 0 0 0 1 0 0 0\n"
        "POINTS 2\n"
        "DATA ascii\n"
        "1 0.5 -2 16744448\n"
        "nan nan nan 255\n");

  // Binary rgb is an F4 holding the packed bits, as PCL's PointXYZRGB stores it.
  std::ostringstream binary;
  write_pcd(binary, cloud, PcdFormat::binary);
  const std::string text = binary.str();
  CHECK(text.find("TYPE F F F F\n") != std::string::npos);
  const std::string data = text.substr(text.find("DATA binary\n") + 12);
  REQUIRE(data.size() == 2 * 16);
  CHECK(data.substr(0, 4) == std::string("\x00\x00\x80\x3F", 4));   // 1.0f, little-endian
  CHECK(data.substr(12, 4) == std::string("\x00\x80\xFF\x00", 4));  // 0x00FF8000
}

TEST_CASE("write_pcd writes a view with its strides", "[io][pcd]") {
  // x y z plus one padding float per point, rows padded to 9 floats.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> data = {1, 2, 3, 99, 4,   5,   6,   99, 99,
                                   7, 8, 9, 99, nan, nan, nan, 99, 99};
  const agrimot::PointCloudView<float> view(data.data(), 2, 2, 4, 9);
  std::stringstream file;
  write_pcd(file, view, PcdFormat::binary);
  const auto back = agrimot::io::read_pcd(file, "view.pcd");
  CHECK(back.point(0, 1) == Eigen::Vector3f(4, 5, 6));
  CHECK(back.point(1, 0) == Eigen::Vector3f(7, 8, 9));
  CHECK_FALSE(back.valid(1, 1));
}

TEST_CASE("write_pcd rejects inconsistent input", "[io][pcd]") {
  auto cloud = sample_cloud<float>(PcdColor::rgb);
  std::ostringstream out;
  SECTION("colours of the wrong length") {
    cloud.colors.pop_back();
    CHECK_THROWS_AS(write_pcd(out, cloud), InvalidArgument);
  }
  SECTION("colours without a colour field") {
    cloud.color = PcdColor::none;
    CHECK_THROWS_AS(write_pcd(out, cloud), InvalidArgument);
  }
  SECTION("a viewpoint that is not finite") {
    cloud.viewpoint.translation.x() = std::numeric_limits<double>::infinity();
    CHECK_THROWS_AS(write_pcd(out, cloud), InvalidArgument);
  }
  SECTION("a path that cannot be written") {
    CHECK_THROWS_AS(write_pcd("/nonexistent/dir/cloud.pcd", cloud), Error);
  }
}

TEST_CASE("write_pcd to a file and back", "[io][pcd]") {
  const auto cloud = sample_cloud<float>(PcdColor::rgba);
  const std::string path = "agrimot_io_pcd_write_test.pcd";
  write_pcd(path, cloud);
  const auto back = read_pcd_cloud(path);
  CHECK(same_points(back.points, cloud.points));
  CHECK(back.colors == cloud.colors);
  write_pcd(path, cloud.points, PcdFormat::ascii);
  CHECK(same_points(agrimot::io::read_pcd(path), cloud.points));
  std::remove(path.c_str());
}
