#pragma once
/// \file
/// Organized point clouds in PCD files (PCL's format): reading and writing the `ascii`, `binary`
/// and `binary_compressed` encodings. A cloud keeps x, y, z (F4 or F8) and, when the file has one,
/// the packed `rgb` / `rgba` colour; every other field (normals, intensity, padding `_`, U / I
/// fields, COUNT > 1) is skipped by its size. Invalid points are NaN, as PCL writes them.

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/io/detail/lzf.hpp"
#include "agrimot/io/detail/number_text.hpp"
#include "agrimot/io/detail/pcd_data.hpp"
#include "agrimot/io/pcd_header.hpp"
#include "agrimot/perception/point_cloud.hpp"

namespace agrimot::io {

/// The colour field a cloud carries. Either holds 0xAARRGGBB packed into 32 bits; PCL keeps `rgb`
/// in an F4 whose bits are that integer (alpha unused) and `rgba` in a U4.
enum class PcdColor { none, rgb, rgba };

/// An organized cloud with what a PCD file carries beside the points.
template <class Scalar>
struct PcdCloud {
  PointCloud<Scalar> points;
  PcdColor color = PcdColor::none;
  std::vector<std::uint32_t> colors;  ///< one packed colour per point, row-major; empty for none
  PcdViewpoint viewpoint;
};

using PcdCloudf = PcdCloud<float>;
using PcdCloudd = PcdCloud<double>;

namespace detail {

inline std::string read_rest(std::istream& in) {
  std::string data;
  const auto here = in.tellg();
  if (here != std::istream::pos_type(-1) && in.seekg(0, std::ios::end)) {
    const auto end = in.tellg();
    in.seekg(here);
    if (end > here) data.reserve(static_cast<std::size_t>(end - here));
  }
  in.clear();
  char buffer[1 << 16];
  while (in.read(buffer, sizeof(buffer)), in.gcount() > 0) {
    data.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  return data;
}

/// The field that holds byte `offset` of a point.
inline const PcdField& field_at(const PcdHeader& h, std::size_t offset) {
  for (const auto& f : h.fields) {
    if (offset < f.bytes()) return f;
    offset -= f.bytes();
  }
  return h.fields.back();
}

/// The `binary` data section, checked to hold every point; bytes after the last point are ignored,
/// as PCL ignores them.
inline const std::uint8_t* binary_data(const std::string& body, const PcdHeader& h,
                                       const std::string& name) {
  const std::size_t need = h.points() * h.point_bytes();
  if (body.size() < need) {
    const std::size_t have = body.size();
    throw ParseError(name, 0,
                     "binary data truncated: WIDTH x HEIGHT = " + std::to_string(h.points()) +
                         " points of " + std::to_string(h.point_bytes()) + " bytes need " +
                         std::to_string(need) + " bytes, the data section holds " +
                         std::to_string(have) + "; it ends in point " +
                         std::to_string(have / h.point_bytes()) + ", field '" +
                         field_at(h, have % h.point_bytes()).name + "' (byte offset " +
                         std::to_string(have) + ")");
  }
  return reinterpret_cast<const std::uint8_t*>(body.data());
}

/// The `binary_compressed` data section, decompressed: a 4-byte compressed size, a 4-byte
/// uncompressed size, then one LZF stream of the planar (field by field) data.
inline std::vector<std::uint8_t> compressed_data(const std::string& body, const PcdHeader& h,
                                                 const std::string& name) {
  const auto fail = [&](const std::string& what) {
    throw ParseError(name, 0, "binary_compressed data: " + what);
  };
  if (body.size() < 8) {
    fail("the data section holds " + std::to_string(body.size()) +
         " bytes, fewer than its 8-byte size prefix");
  }
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(body.data());
  const std::size_t compressed = load_le<std::uint32_t>(bytes);
  const std::size_t uncompressed = load_le<std::uint32_t>(bytes + 4);
  const std::size_t need = h.points() * h.point_bytes();
  if (uncompressed != need) {
    fail("the uncompressed size at byte offset 4 is " + std::to_string(uncompressed) +
         ", WIDTH x HEIGHT = " + std::to_string(h.points()) + " points of " +
         std::to_string(h.point_bytes()) + " bytes need " + std::to_string(need));
  }
  if (compressed > body.size() - 8) {
    fail("the compressed size at byte offset 0 is " + std::to_string(compressed) + ", only " +
         std::to_string(body.size() - 8) + " bytes follow the prefix");
  }
  // One LZF chunk of at most 3 bytes expands to at most 264: a bound that rejects absurd sizes
  // before allocating.
  if (uncompressed > 88 * compressed + 32) {
    fail(std::to_string(compressed) + " LZF bytes cannot expand to " +
         std::to_string(uncompressed));
  }
  std::vector<std::uint8_t> data(uncompressed);
  lzf_decompress(bytes + 8, compressed, data.data(), data.size(), name);
  return data;
}

template <class Scalar>
void write_pcd_header(std::ostream& out, int width, int height, PcdColor color,
                      const PcdViewpoint& viewpoint, PcdFormat format) {
  const char* size = sizeof(Scalar) == 4 ? "4" : "8";
  const char* color_name = color == PcdColor::rgb ? "rgb" : "rgba";
  // PCL stores rgb as F4 in binary data and writes it as an unsigned integer (TYPE U) in ascii.
  const char* color_type = color == PcdColor::rgb && format != PcdFormat::ascii ? "F" : "U";
  const bool has_color = color != PcdColor::none;
  const auto& t = viewpoint.translation;
  const auto& q = viewpoint.rotation;
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z"
      << (has_color ? std::string(" ") + color_name : "") << "\nSIZE " << size << ' ' << size << ' '
      << size << (has_color ? " 4" : "") << "\nTYPE F F F"
      << (has_color ? std::string(" ") + color_type : "") << "\nCOUNT 1 1 1"
      << (has_color ? " 1" : "") << "\nWIDTH " << width << "\nHEIGHT " << height << "\nVIEWPOINT "
      << format_number(t.x()) << ' ' << format_number(t.y()) << ' ' << format_number(t.z()) << ' '
      << format_number(q.w()) << ' ' << format_number(q.x()) << ' ' << format_number(q.y()) << ' '
      << format_number(q.z()) << "\nPOINTS "
      << static_cast<std::size_t>(width) * static_cast<std::size_t>(height) << "\nDATA "
      << (format == PcdFormat::ascii    ? "ascii"
          : format == PcdFormat::binary ? "binary"
                                        : "binary_compressed")
      << '\n';
}

template <class Scalar>
void write_pcd_ascii(std::ostream& out, const PointCloudView<Scalar>& cloud,
                     const std::uint32_t* colors) {
  std::string line;
  std::size_t i = 0;
  for (int row = 0; row < cloud.height(); ++row) {
    for (int col = 0; col < cloud.width(); ++col, ++i) {
      const auto p = cloud.point(row, col);
      line = format_number(p.x());
      line += ' ';
      line += format_number(p.y());
      line += ' ';
      line += format_number(p.z());
      if (colors != nullptr) {
        line += ' ';
        line += format_number(colors[i]);
      }
      line += '\n';
      out << line;
    }
  }
}

inline void write_u32_sizes(std::ostream& out, std::size_t compressed, std::size_t uncompressed) {
  std::uint8_t prefix[8];
  store_le(static_cast<std::uint32_t>(compressed), prefix);
  store_le(static_cast<std::uint32_t>(uncompressed), prefix + 4);
  out.write(reinterpret_cast<const char*>(prefix), sizeof(prefix));
}

template <class Scalar>
void write_pcd(std::ostream& out, const PointCloudView<Scalar>& cloud, PcdColor color,
               const std::vector<std::uint32_t>& colors, const PcdViewpoint& viewpoint,
               PcdFormat format) {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "PCD coordinates are F4 (float) or F8 (double)");
  if (color == PcdColor::none ? !colors.empty() : colors.size() != cloud.size()) {
    throw InvalidArgument("write_pcd: " + std::to_string(colors.size()) + " colours for " +
                          std::to_string(cloud.size()) + " points with color " +
                          (color == PcdColor::none ? "none" : "set"));
  }
  if (!viewpoint.translation.allFinite() || !viewpoint.rotation.coeffs().allFinite()) {
    throw InvalidArgument("write_pcd: the viewpoint is not finite");
  }
  const std::uint32_t* packed = color == PcdColor::none ? nullptr : colors.data();
  write_pcd_header<Scalar>(out, cloud.width(), cloud.height(), color, viewpoint, format);
  if (format == PcdFormat::ascii) {
    write_pcd_ascii(out, cloud, packed);
  } else if (format == PcdFormat::binary) {
    const auto data = encode_binary(cloud, packed, false);
    out.write(reinterpret_cast<const char*>(data.data()),
              static_cast<std::streamsize>(data.size()));
  } else {
    const auto planar = encode_binary(cloud, packed, true);
    const auto lzf = lzf_compress(planar.data(), planar.size());
    constexpr std::size_t uint32_max = std::numeric_limits<std::uint32_t>::max();
    if (planar.size() > uint32_max || lzf.size() > uint32_max) {
      throw InvalidArgument("write_pcd: binary_compressed holds at most 4 GiB of point data");
    }
    write_u32_sizes(out, lzf.size(), planar.size());
    out.write(reinterpret_cast<const char*>(lzf.data()), static_cast<std::streamsize>(lzf.size()));
  }
  if (!out) throw Error("write_pcd: writing the stream failed");
}

template <class Write>
void write_file(const std::string& path, Write&& write) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("write_pcd: cannot open '" + path + "' for writing");
  write(out);
  out.close();
  if (!out) throw Error("write_pcd: writing '" + path + "' failed");
}

}  // namespace detail

/// Reads the PCD data in `in` (opened in binary mode; `name` appears in errors). Throws
/// ParseError: for a malformed header with its line, for ascii data with the point's line, for
/// truncated binary data or a corrupt LZF block with line 0 and the byte offset and field.
template <class Scalar = float>
PcdCloud<Scalar> read_pcd_cloud(std::istream& in, const std::string& name) {
  static_assert(std::is_floating_point_v<Scalar>, "read_pcd_cloud: Scalar is float or double");
  const auto parsed = detail::parse_pcd_header(in, name);
  const PcdHeader& h = parsed.header;
  const auto fields = detail::cloud_fields(parsed, name);
  const std::string body = detail::read_rest(in);
  const std::size_t n = h.points();

  PcdCloud<Scalar> cloud;
  const auto allocate = [&]() {
    cloud.points = PointCloud<Scalar>(h.width, h.height);
    if (fields.color >= 0) cloud.colors.resize(n);
  };
  const auto colors = [&]() { return fields.color >= 0 ? cloud.colors.data() : nullptr; };
  if (h.format == PcdFormat::ascii) {
    std::size_t values = 0;
    for (const auto& f : h.fields) values += static_cast<std::size_t>(f.count);
    // A point line is at least its values, single blanks between them and a line end.
    if (n > 0 && body.size() + 1 < n * 2 * values) {
      throw ParseError(name, 0,
                       "ascii data truncated: " + std::to_string(body.size()) +
                           " bytes cannot hold WIDTH x HEIGHT = " + std::to_string(n) + " points");
    }
    allocate();
    detail::decode_ascii(body, parsed, fields, name, cloud.points.data(), colors());
  } else if (h.format == PcdFormat::binary) {
    const std::uint8_t* data = detail::binary_data(body, h, name);
    allocate();
    detail::decode_binary(data, h, detail::interleaved_spans(h), fields, cloud.points.data(),
                          colors());
  } else {
    const auto data = detail::compressed_data(body, h, name);
    allocate();
    detail::decode_binary(data.data(), h, detail::planar_spans(h), fields, cloud.points.data(),
                          colors());
  }
  if (fields.color >= 0) {
    cloud.color = h.fields[static_cast<std::size_t>(fields.color)].name == "rgb" ? PcdColor::rgb
                                                                                 : PcdColor::rgba;
  }
  cloud.viewpoint = h.viewpoint;
  return cloud;
}

/// Reads the PCD file at `path`.
template <class Scalar = float>
PcdCloud<Scalar> read_pcd_cloud(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open the file");
  return read_pcd_cloud<Scalar>(in, path);
}

/// Reads the points of the PCD data in `in`; see read_pcd_cloud.
template <class Scalar = float>
PointCloud<Scalar> read_pcd(std::istream& in, const std::string& name) {
  return std::move(read_pcd_cloud<Scalar>(in, name).points);
}

/// Reads the points of the PCD file at `path`; see read_pcd_cloud.
template <class Scalar = float>
PointCloud<Scalar> read_pcd(const std::string& path) {
  return std::move(read_pcd_cloud<Scalar>(path).points);
}

/// Writes `cloud` (x, y, z as F4 for float, F8 for double, its colour and viewpoint) as PCD.
template <class Scalar>
void write_pcd(std::ostream& out, const PcdCloud<Scalar>& cloud,
               PcdFormat format = PcdFormat::binary_compressed) {
  detail::write_pcd(out, cloud.points.view(), cloud.color, cloud.colors, cloud.viewpoint, format);
}

template <class Scalar>
void write_pcd(const std::string& path, const PcdCloud<Scalar>& cloud,
               PcdFormat format = PcdFormat::binary_compressed) {
  detail::write_file(path, [&](std::ostream& out) { write_pcd(out, cloud, format); });
}

/// Writes the points of `cloud` as PCD, without colour, at the identity viewpoint.
template <class Scalar>
void write_pcd(std::ostream& out, const PointCloudView<Scalar>& cloud,
               PcdFormat format = PcdFormat::binary_compressed) {
  detail::write_pcd(out, cloud, PcdColor::none, {}, PcdViewpoint{}, format);
}

template <class Scalar>
void write_pcd(const std::string& path, const PointCloudView<Scalar>& cloud,
               PcdFormat format = PcdFormat::binary_compressed) {
  detail::write_file(path, [&](std::ostream& out) { write_pcd(out, cloud, format); });
}

template <class Scalar>
void write_pcd(std::ostream& out, const PointCloud<Scalar>& cloud,
               PcdFormat format = PcdFormat::binary_compressed) {
  write_pcd(out, cloud.view(), format);
}

template <class Scalar>
void write_pcd(const std::string& path, const PointCloud<Scalar>& cloud,
               PcdFormat format = PcdFormat::binary_compressed) {
  write_pcd(path, cloud.view(), format);
}

}  // namespace agrimot::io
