#include <catch2/catch.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "../tool_runner.hpp"
#include "agrimot/io/detail/json_file.hpp"
#include "agrimot/io/ply.hpp"

using agrimot::io::PlyPoint;
using agrimot::io::PlySphere;
using agrimot::io::write_ply;
using agrimot::test::ScratchDir;

namespace {

std::uint32_t u32_at(const std::string& body, std::size_t offset) {
  const auto* p = reinterpret_cast<const unsigned char*>(body.data() + offset);
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

float float_at(const std::string& body, std::size_t offset) {
  const std::uint32_t bits = u32_at(body, offset);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

struct PlyFile {
  std::string header;
  std::string body;
};

PlyFile read_ply(const std::string& path) {
  const std::string text = agrimot::io::detail::read_text_file(path);
  const std::string end = "end_header\n";
  const auto at = text.find(end);
  REQUIRE(at != std::string::npos);
  return {text.substr(0, at + end.size()), text.substr(at + end.size())};
}

constexpr std::size_t kVertexBytes = 3 * 4 + 3;  // float x y z, uchar r g b
constexpr std::size_t kFaceBytes = 1 + 3 * 4;    // uchar 3, int a b c

}  // namespace

TEST_CASE("write_ply writes points and icosphere meshes in binary little-endian", "[ply]") {
  const ScratchDir scratch("agrimot_ply");
  const std::string path = (scratch / "world.ply").string();
  const std::vector<PlyPoint> points = {{{0.1f, -0.2f, 1.0f / 3.0f}, {10, 20, 30}},
                                        {{-1.5f, 2.25e-3f, 7.0f}, {255, 0, 128}}};
  const std::vector<PlySphere> spheres = {{{0.0, -0.6, 1.0}, 0.03, {200, 30, 30}},
                                          {{0.05, -0.55, 1.1}, 0.025, {30, 200, 30}},
                                          {{-0.1, -0.62, 0.9}, 0.04, {30, 30, 200}}};
  write_ply(path, points, spheres);
  const PlyFile ply = read_ply(path);

  // A twice-subdivided icosahedron: F = 20 · 4² = 320 and, by Euler (V − E + F = 2 with
  // E = 3F / 2 = 480), V = 162.
  const std::size_t vertices = 2 + 3 * 162;
  const std::size_t faces = 3 * 320;
  CHECK(ply.header ==
        "ply\nformat binary_little_endian 1.0\ncomment agrimot world model\n"
        "element vertex " +
            std::to_string(vertices) +
            "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
            "property uchar green\nproperty uchar blue\nelement face " +
            std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n");
  REQUIRE(ply.body.size() == vertices * kVertexBytes + faces * kFaceBytes);

  // Point 1 reads back bit for bit.
  const std::size_t p1 = kVertexBytes;
  CHECK(float_at(ply.body, p1) == -1.5f);
  CHECK(float_at(ply.body, p1 + 4) == 2.25e-3f);
  CHECK(float_at(ply.body, p1 + 8) == 7.0f);
  CHECK(static_cast<unsigned char>(ply.body[p1 + 12]) == 255);
  CHECK(static_cast<unsigned char>(ply.body[p1 + 13]) == 0);
  CHECK(static_cast<unsigned char>(ply.body[p1 + 14]) == 128);
  CHECK(float_at(ply.body, 8) == 1.0f / 3.0f);

  // Sphere vertices lie on their sphere (to float rounding) in the sphere's colour.
  std::vector<Eigen::Vector3d> v(vertices);
  for (std::size_t i = 0; i < vertices; ++i) {
    const std::size_t at = i * kVertexBytes;
    v[i] = Eigen::Vector3d(float_at(ply.body, at), float_at(ply.body, at + 4),
                           float_at(ply.body, at + 8));
  }
  for (std::size_t s = 0; s < spheres.size(); ++s) {
    for (std::size_t i = 2 + 162 * s; i < 2 + 162 * (s + 1); ++i) {
      CHECK((v[i] - spheres[s].center).norm() == Approx(spheres[s].radius).epsilon(1e-5));
      CHECK(static_cast<unsigned char>(ply.body[i * kVertexBytes + 12]) == spheres[s].rgb[0]);
    }
  }

  // Faces: triangles of their sphere's vertices, facing outward, every edge shared by exactly two
  // faces (a closed surface).
  const std::size_t face0 = vertices * kVertexBytes;
  for (std::size_t s = 0; s < spheres.size(); ++s) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (std::size_t f = 320 * s; f < 320 * (s + 1); ++f) {
      const std::size_t at = face0 + f * kFaceBytes;
      REQUIRE(ply.body[at] == 3);
      std::array<std::uint32_t, 3> idx{};
      for (std::size_t k = 0; k < 3; ++k) {
        idx[k] = u32_at(ply.body, at + 1 + 4 * k);
        REQUIRE(idx[k] >= 2 + 162 * s);
        REQUIRE(idx[k] < 2 + 162 * (s + 1));
      }
      for (std::size_t k = 0; k < 3; ++k) ++edges[std::minmax(idx[k], idx[(k + 1) % 3])];
      const Eigen::Vector3d a = v[idx[0]], b = v[idx[1]], c = v[idx[2]];
      const Eigen::Vector3d normal = (b - a).cross(c - a);
      CHECK(normal.dot((a + b + c) / 3.0 - spheres[s].center) > 0);
    }
    CHECK(edges.size() == 480);
    for (const auto& [edge, count] : edges) CHECK(count == 2);
  }
}

TEST_CASE("write_ply of points alone has an empty face element", "[ply]") {
  const ScratchDir scratch("agrimot_ply");
  const std::string path = (scratch / "cloud.ply").string();
  write_ply(path, {{{1, 2, 3}, {1, 2, 3}}}, {});
  const PlyFile ply = read_ply(path);
  CHECK_THAT(ply.header, Catch::Contains("element vertex 1\n"));
  CHECK_THAT(ply.header, Catch::Contains("element face 0\n"));
  CHECK(ply.body.size() == kVertexBytes);
}

TEST_CASE("write_ply rejects what a viewer cannot draw", "[ply]") {
  const ScratchDir scratch("agrimot_ply");
  const std::string path = (scratch / "bad.ply").string();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_WITH(write_ply(path, {{{0, 0, 0}, {0, 0, 0}}, {{0, nan, 0}, {0, 0, 0}}}, {}),
                    Catch::Contains("point 1 is not finite"));
  CHECK_THROWS_WITH(write_ply(path, {}, {{{0, 0, 0}, 0.0, {0, 0, 0}}}),
                    Catch::Contains("sphere 0 needs a finite centre and a finite radius > 0"));
  CHECK_THROWS_AS(write_ply((scratch / "absent/x.ply").string(), {}, {}), agrimot::Error);
}
