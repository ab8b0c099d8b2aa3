#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "agrimot/io/pcd.hpp"

using agrimot::io::PcdColor;
using agrimot::io::PcdFormat;
using agrimot::io::read_pcd_cloud;
using agrimot::io::read_pcd_header;

namespace {

const char* const kFrames[] = {"20121214T142255.814212", "20121214T142256.068683",
                               "20121214T142256.332395"};

std::string frame_path(const char* stamp) {
  return std::string(AGRIMOT_TEST_DATA_DIR) + "/real/pcl_kinect_grabber/pcd/frame_" + stamp +
         ".pcd";
}

}  // namespace

TEST_CASE("PCL's own binary_compressed Kinect frames read", "[io][pcd][real]") {
  for (const char* stamp : kFrames) {
    CAPTURE(stamp);
    const auto header = read_pcd_header(frame_path(stamp));
    CHECK(header.format == PcdFormat::binary_compressed);
    CHECK(header.find("rgba") == 3);
    // PCL's OpenNI grabber writes the sensor orientation as qw qx qy qz = 0 1 0 0.
    CHECK(header.viewpoint.rotation.coeffs() == Eigen::Vector4d(1, 0, 0, 0));  // x y z w

    const auto cloud = read_pcd_cloud(frame_path(stamp));
    REQUIRE(cloud.points.width() == 640);
    REQUIRE(cloud.points.height() == 480);
    CHECK(cloud.color == PcdColor::rgba);
    CHECK(cloud.colors.size() == 640u * 480u);
    // The folder's README: about 271k valid pixels, NaN elsewhere; 671..1713 mm in the first frame.
    std::size_t valid = 0;
    double z_min = 1e9;
    double z_max = 0;
    for (int row = 0; row < 480; ++row) {
      for (int col = 0; col < 640; ++col) {
        const auto p = cloud.points.point(row, col);
        if (std::isnan(p.z())) {
          CHECK(std::isnan(p.x()));
          continue;
        }
        ++valid;
        z_min = std::min(z_min, static_cast<double>(p.z()));
        z_max = std::max(z_max, static_cast<double>(p.z()));
      }
    }
    CHECK(valid > 260000);
    CHECK(valid < 280000);
    if (stamp == kFrames[0]) {
      CHECK(z_min == Approx(0.671).margin(1e-6));
      CHECK(z_max == Approx(1.713).margin(1e-6));
    }
  }
}

TEST_CASE("a real frame survives every encoding unchanged", "[io][pcd][real]") {
  const auto cloud = read_pcd_cloud(frame_path(kFrames[0]));
  for (const auto format : {PcdFormat::ascii, PcdFormat::binary, PcdFormat::binary_compressed}) {
    std::stringstream file;
    agrimot::io::write_pcd(file, cloud, format);
    const std::size_t bytes = file.str().size();
    const auto back = read_pcd_cloud(file, "frame.pcd");
    bool same = true;
    for (std::size_t i = 0; i < 3 * cloud.points.size(); ++i) {
      const float a = cloud.points.data()[i];
      const float b = back.points.data()[i];
      same = same && (a == b || (std::isnan(a) && std::isnan(b)));
    }
    CHECK(same);
    CHECK(back.colors == cloud.colors);
    CHECK(back.viewpoint.rotation.coeffs() == cloud.viewpoint.rotation.coeffs());
    if (format == PcdFormat::binary_compressed) {
      CHECK(bytes < 640 * 480 * 16 / 2);  // NaN runs and smooth depth compress well
    }
  }
}
