// PLY world models. The library writes PLY and reads none, so this target fuzzes the writer: the
// bytes are points and spheres (little-endian float32 / float64 and colours), which write_ply must
// write or reject with InvalidArgument (a value that is not finite, a radius <= 0). Property: the
// file holds the header and 15 bytes per vertex, 13 per face, the counts its header names.
#include <array>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "agrimot/io/detail/json_file.hpp"
#include "agrimot/io/ply.hpp"
#include "fuzz_contract.hpp"
#include "targets.hpp"

namespace {

/// Takes `n` bytes from the front of [data, data + size); false when fewer are left.
bool take(const std::uint8_t*& data, std::size_t& size, void* out, std::size_t n) {
  if (size < n) return false;
  std::memcpy(out, data, n);
  data += n;
  size -= n;
  return true;
}

}  // namespace

void agrimot::fuzz::ply(const std::uint8_t* data, std::size_t size) {
  // The first byte splits the rest between points (15 bytes each) and spheres (35 bytes each).
  std::uint8_t points_wanted = 0;
  if (!take(data, size, &points_wanted, 1)) return;
  std::vector<io::PlyPoint> points;
  io::PlyPoint p{};
  while (points.size() < points_wanted && take(data, size, p.position.data(), 12) &&
         take(data, size, p.rgb.data(), 3)) {
    points.push_back(p);
  }
  std::vector<io::PlySphere> spheres;
  io::PlySphere s{};
  while (take(data, size, s.center.data(), 24) && take(data, size, &s.radius, 8) &&
         take(data, size, s.rgb.data(), 3)) {
    spheres.push_back(s);
  }
  static const std::string path = (std::filesystem::temp_directory_path() /
                                   ("agrimot_fuzz_" + std::to_string(getpid()) + ".ply"))
                                      .string();
  check_contract([&] {
    io::write_ply(path, points, spheres);
    const std::size_t vertices = points.size() + io::ply_sphere_vertices * spheres.size();
    const std::size_t faces = io::ply_sphere_faces * spheres.size();
    const std::string text = io::detail::read_text_file(path);
    const std::string end = "end_header\n";
    const std::size_t body = text.find(end);
    require(body != std::string::npos, "the file has a header");
    require(text.find("element vertex " + std::to_string(vertices) + "\n") < body &&
                text.find("element face " + std::to_string(faces) + "\n") < body,
            "the header counts the vertices and faces");
    require(text.size() - body - end.size() == 15 * vertices + 13 * faces,
            "15 bytes a vertex and 13 a face follow the header");
  });
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}
