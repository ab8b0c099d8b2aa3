#pragma once
/// \file
/// The data section of a PCD file: decoding x, y, z and a packed colour from the three encodings,
/// and encoding them back. Binary values are little-endian, as PCL writes them on every platform
/// it supports; they are assembled byte by byte so the code is right on any host.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/io/detail/little_endian.hpp"
#include "agrimot/io/detail/number_text.hpp"
#include "agrimot/io/pcd_header.hpp"
#include "agrimot/perception/point_cloud.hpp"

namespace agrimot::io::detail {

/// Where the fields a cloud keeps sit among the file's fields; color is -1 without rgb / rgba.
struct CloudFields {
  int x = -1;
  int y = -1;
  int z = -1;
  int color = -1;
};

/// Finds x, y, z (F4 or F8, COUNT 1) and rgb or rgba (4 bytes, COUNT 1); ParseError otherwise.
inline CloudFields cloud_fields(const ParsedPcdHeader& parsed, const std::string& name) {
  const PcdHeader& h = parsed.header;
  CloudFields f;
  const auto require = [&](const char* field, bool coordinate) {
    const int i = h.find(field);
    if (i < 0) return i;
    const PcdField& d = h.fields[static_cast<std::size_t>(i)];
    if (d.count != 1) {
      throw ParseError(
          name, parsed.count_line,
          std::string("field '") + field + "' must have COUNT 1, has " + std::to_string(d.count));
    }
    if (coordinate ? d.type != 'F' : d.size != 4) {
      throw ParseError(name, parsed.type_line,
                       std::string("field '") + field + "' is " + d.type + std::to_string(d.size) +
                           (coordinate ? ", not F4 or F8" : ", not a 4-byte packed colour"));
    }
    return i;
  };
  f.x = require("x", true);
  f.y = require("y", true);
  f.z = require("z", true);
  for (const char* axis : {"x", "y", "z"}) {
    if (h.find(axis) < 0) {
      throw ParseError(
          name, parsed.fields_line,
          std::string("a point cloud needs fields x, y and z; '") + axis + "' is missing");
    }
  }
  f.color = require("rgb", false);
  const int rgba = require("rgba", false);
  if (f.color >= 0 && rgba >= 0) {
    throw ParseError(name, parsed.fields_line, "FIELDS holds both rgb and rgba");
  }
  if (f.color < 0) f.color = rgba;
  return f;
}

/// Point i's bytes of one field start at offset + i * stride in the decoded data section.
struct FieldSpan {
  std::size_t offset = 0;
  std::size_t stride = 0;
};

/// `binary`: whole points one after another.
inline std::vector<FieldSpan> interleaved_spans(const PcdHeader& h) {
  std::vector<FieldSpan> spans;
  std::size_t offset = 0;
  for (const auto& f : h.fields) {
    spans.push_back({offset, h.point_bytes()});
    offset += f.bytes();
  }
  return spans;
}

/// `binary_compressed` (after decompression): all values of the first field, then the next, ...
inline std::vector<FieldSpan> planar_spans(const PcdHeader& h) {
  std::vector<FieldSpan> spans;
  std::size_t offset = 0;
  for (const auto& f : h.fields) {
    spans.push_back({offset, f.bytes()});
    offset += f.bytes() * h.points();
  }
  return spans;
}

/// A floating-point value of `size` bytes (4 or 8) at p, as a Scalar.
template <class Scalar>
Scalar load_real(const std::uint8_t* p, int size) noexcept {
  if (size == 4) return static_cast<Scalar>(bit_cast_to<float>(load_le<std::uint32_t>(p)));
  return static_cast<Scalar>(bit_cast_to<double>(load_le<std::uint64_t>(p)));
}

/// Copies x, y, z (and the packed colour when `colors` is not null) of every point out of a
/// decoded binary data section laid out as `spans` says.
template <class Scalar>
void decode_binary(const std::uint8_t* data, const PcdHeader& h,
                   const std::vector<FieldSpan>& spans, const CloudFields& f, Scalar* xyz,
                   std::uint32_t* colors) {
  const int axes[3] = {f.x, f.y, f.z};
  const std::size_t n = h.points();
  // An empty cloud's buffers may be null, and even `null + 0`-style offsets into them are
  // undefined: nothing to decode.
  if (n == 0) return;
  for (int a = 0; a < 3; ++a) {
    const auto index = static_cast<std::size_t>(axes[a]);
    const FieldSpan span = spans[index];
    const int size = h.fields[index].size;
    const std::uint8_t* p = data + span.offset;
    Scalar* out = xyz + a;
    for (std::size_t i = 0; i < n; ++i, p += span.stride, out += 3) {
      *out = load_real<Scalar>(p, size);
    }
  }
  if (colors != nullptr) {
    const FieldSpan span = spans[static_cast<std::size_t>(f.color)];
    const std::uint8_t* p = data + span.offset;
    for (std::size_t i = 0; i < n; ++i, p += span.stride) colors[i] = load_le<std::uint32_t>(p);
  }
}

/// Parses the `ascii` data section: one line per point, blank lines skipped. Errors name the
/// file line (the first data line follows the header's DATA line).
template <class Scalar>
void decode_ascii(std::string_view body, const ParsedPcdHeader& parsed, const CloudFields& f,
                  const std::string& name, Scalar* xyz, std::uint32_t* colors) {
  const PcdHeader& h = parsed.header;
  std::vector<std::size_t> first_value;  // index of each field's first value on a line
  std::size_t values = 0;
  for (const auto& field : h.fields) {
    first_value.push_back(values);
    values += static_cast<std::size_t>(field.count);
  }
  const std::size_t n = h.points();
  std::vector<std::string_view> words;
  std::size_t line = parsed.data_line;
  std::size_t point = 0;
  std::size_t at = 0;
  while (at < body.size()) {
    std::size_t end = body.find('\n', at);
    if (end == std::string_view::npos) end = body.size();
    std::string_view text = body.substr(at, end - at);
    at = end + 1;
    ++line;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    words = split_words(text);
    if (words.empty()) continue;
    const auto fail = [&](const std::string& what) { throw ParseError(name, line, what); };
    if (point == n) fail("more point lines than WIDTH x HEIGHT = " + std::to_string(n));
    if (words.size() != values) {
      fail("a point line holds " + std::to_string(values) + " values, this one " +
           std::to_string(words.size()));
    }
    const int axes[3] = {f.x, f.y, f.z};
    for (int a = 0; a < 3; ++a) {
      const auto index = static_cast<std::size_t>(axes[a]);
      const std::string_view word = words[first_value[index]];
      const PcdField& field = h.fields[index];
      Scalar value{};
      if (field.size == 4) {
        const auto v = parse_number<float>(word);
        if (!v) fail("field '" + field.name + "': '" + std::string(word) + "' is not a number");
        value = static_cast<Scalar>(*v);
      } else {
        const auto v = parse_number<double>(word);
        if (!v) fail("field '" + field.name + "': '" + std::string(word) + "' is not a number");
        value = static_cast<Scalar>(*v);
      }
      xyz[3 * point + static_cast<std::size_t>(a)] = value;
    }
    if (colors != nullptr) {
      const PcdField& field = h.fields[static_cast<std::size_t>(f.color)];
      const std::string_view word = words[first_value[static_cast<std::size_t>(f.color)]];
      bool ok = false;
      if (field.type == 'U') {
        const auto v = parse_number<std::uint32_t>(word);
        ok = v.has_value();
        if (ok) colors[point] = *v;
      } else if (field.type == 'I') {
        const auto v = parse_number<std::int32_t>(word);
        ok = v.has_value();
        if (ok) colors[point] = static_cast<std::uint32_t>(*v);
      } else {
        const auto v = parse_number<float>(word);
        ok = v.has_value();
        if (ok) colors[point] = bit_cast_to<std::uint32_t>(*v);
      }
      if (!ok) {
        fail("field '" + field.name + "': '" + std::string(word) + "' is not a " + field.type +
             "4 value");
      }
    }
    ++point;
  }
  if (point != n) {
    throw ParseError(name, line,
                     "the data ends after " + std::to_string(point) +
                         " points, WIDTH x HEIGHT = " + std::to_string(n));
  }
}

/// The binary data section (interleaved or planar) of x, y, z as Scalar and an optional 4-byte
/// colour per point.
template <class Scalar>
std::vector<std::uint8_t> encode_binary(const PointCloudView<Scalar>& cloud,
                                        const std::uint32_t* colors, bool planar) {
  using Bits = std::conditional_t<sizeof(Scalar) == 4, std::uint32_t, std::uint64_t>;
  constexpr std::size_t s = sizeof(Scalar);
  const std::size_t n = cloud.size();
  const std::size_t point_bytes = 3 * s + (colors != nullptr ? 4 : 0);
  std::vector<std::uint8_t> out(n * point_bytes);
  // Field k of point i starts at offset[k] + i * stride[k].
  const std::size_t offset[4] = {0, planar ? n * s : s, planar ? 2 * n * s : 2 * s,
                                 planar ? 3 * n * s : 3 * s};
  const std::size_t stride[4] = {planar ? s : point_bytes, planar ? s : point_bytes,
                                 planar ? s : point_bytes, planar ? 4 : point_bytes};
  std::size_t i = 0;
  for (int row = 0; row < cloud.height(); ++row) {
    for (int col = 0; col < cloud.width(); ++col, ++i) {
      const auto p = cloud.point(row, col);
      for (int a = 0; a < 3; ++a) {
        const auto k = static_cast<std::size_t>(a);
        store_le(bit_cast_to<Bits>(p[a]), out.data() + offset[k] + i * stride[k]);
      }
      if (colors != nullptr) store_le(colors[i], out.data() + offset[3] + i * stride[3]);
    }
  }
  return out;
}

}  // namespace agrimot::io::detail
