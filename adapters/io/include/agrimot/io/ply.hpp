#pragma once
/// \file
/// The world model over a point cloud as a binary little-endian PLY file: the points as coloured
/// vertices, each sphere (a tracked fruit) as a coloured icosphere mesh. MeshLab, CloudCompare and
/// Open3D open it; the points have no faces and show as a cloud.
///
///     element vertex <points + 162 · spheres>   float x y z, uchar red green blue
///     element face <320 · spheres>              list uchar int vertex_indices

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "agrimot/core/error.hpp"
#include "agrimot/io/detail/little_endian.hpp"

namespace agrimot::io {

/// A sphere drawn as a mesh: centre and radius (metres), colour.
struct PlySphere {
  Eigen::Vector3d center;
  double radius;
  std::array<std::uint8_t, 3> rgb;
};

/// A point of the cloud: position and colour.
struct PlyPoint {
  Eigen::Vector3f position;
  std::array<std::uint8_t, 3> rgb;
};

/// Triangles of a sphere's mesh: an icosahedron subdivided twice (each triangle split into four,
/// the new vertices pushed onto the sphere), 20 · 4² faces on 10 · 4² + 2 vertices.
inline constexpr int ply_sphere_subdivisions = 2;
inline constexpr std::size_t ply_sphere_faces = 320;
inline constexpr std::size_t ply_sphere_vertices = 162;

namespace detail {

/// The unit icosphere: vertices on the unit sphere and counter-clockwise (outward) triangles.
struct UnitMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
};

inline UnitMesh unit_icosphere(int subdivisions) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;  // the golden ratio
  UnitMesh m;
  m.vertices = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& v : m.vertices) v.normalize();
  m.faces = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoints;
    const auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto [it, inserted] = midpoints.emplace(key, static_cast<int>(m.vertices.size()));
      if (inserted) {
        m.vertices.push_back(
            (m.vertices[static_cast<std::size_t>(a)] + m.vertices[static_cast<std::size_t>(b)])
                .normalized());
      }
      return it->second;
    };
    std::vector<std::array<int, 3>> faces;
    faces.reserve(4 * m.faces.size());
    for (const auto& [a, b, c] : m.faces) {
      const int ab = midpoint(a, b);
      const int bc = midpoint(b, c);
      const int ca = midpoint(c, a);
      faces.push_back({a, ab, ca});
      faces.push_back({b, bc, ab});
      faces.push_back({c, ca, bc});
      faces.push_back({ab, bc, ca});
    }
    m.faces = std::move(faces);
  }
  return m;
}

/// Appends one vertex record: x y z as little-endian float32, then r g b.
inline void append_vertex(std::vector<std::uint8_t>& out, const Eigen::Vector3f& p,
                          const std::array<std::uint8_t, 3>& rgb) {
  std::uint8_t record[15];
  for (std::size_t i = 0; i < 3; ++i) {
    store_le(bit_cast_to<std::uint32_t>(p[static_cast<Eigen::Index>(i)]), record + 4 * i);
  }
  record[12] = rgb[0];
  record[13] = rgb[1];
  record[14] = rgb[2];
  out.insert(out.end(), record, record + sizeof(record));
}

/// Appends one face record: the count 3, then three little-endian int32 indices.
inline void append_face(std::vector<std::uint8_t>& out, const std::array<std::uint32_t, 3>& v) {
  std::uint8_t record[13];
  record[0] = 3;
  for (std::size_t i = 0; i < 3; ++i) store_le(v[i], record + 1 + 4 * i);
  out.insert(out.end(), record, record + sizeof(record));
}

}  // namespace detail

/// Writes `points` and `spheres` to the PLY file at `path` (see the file comment for the layout:
/// the points are vertices 0 .. points.size() − 1, sphere i's mesh the ply_sphere_vertices after
/// them). Throws InvalidArgument for a point or centre that is not finite or a radius that is not
/// finite and > 0, Error naming the path when the file cannot be written.
inline void write_ply(const std::string& path, const std::vector<PlyPoint>& points,
                      const std::vector<PlySphere>& spheres) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].position.allFinite()) {
      throw InvalidArgument("write_ply: point " + std::to_string(i) + " is not finite");
    }
  }
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const PlySphere& s = spheres[i];
    if (!s.center.allFinite() || !std::isfinite(s.radius) || !(s.radius > 0)) {
      throw InvalidArgument("write_ply: sphere " + std::to_string(i) +
                            " needs a finite centre and a finite radius > 0");
    }
  }
  const std::size_t vertices = points.size() + ply_sphere_vertices * spheres.size();
  if (vertices > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw InvalidArgument("write_ply: " + std::to_string(vertices) +
                          " vertices exceed the int32 face indices");
  }
  const detail::UnitMesh unit = detail::unit_icosphere(ply_sphere_subdivisions);
  const std::size_t faces = unit.faces.size() * spheres.size();

  std::vector<std::uint8_t> body;
  body.reserve(15 * vertices + 13 * faces);
  for (const PlyPoint& p : points) detail::append_vertex(body, p.position, p.rgb);
  for (const PlySphere& s : spheres) {
    for (const Eigen::Vector3d& u : unit.vertices) {
      detail::append_vertex(body, (s.center + s.radius * u).cast<float>(), s.rgb);
    }
  }
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const std::size_t first = points.size() + i * unit.vertices.size();
    for (const auto& [a, b, c] : unit.faces) {
      detail::append_face(body, {static_cast<std::uint32_t>(first + static_cast<std::size_t>(a)),
                                 static_cast<std::uint32_t>(first + static_cast<std::size_t>(b)),
                                 static_cast<std::uint32_t>(first + static_cast<std::size_t>(c))});
    }
  }

  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment agrimot world model\nelement vertex " +
      std::to_string(vertices) +
      "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
      "property uchar green\nproperty uchar blue\nelement face " +
      std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(path + ": cannot open the file for writing");
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(reinterpret_cast<const char*>(body.data()), static_cast<std::streamsize>(body.size()));
  out.close();
  if (!out) throw Error(path + ": writing the file failed");
}

}  // namespace agrimot::io
