#pragma once
/// \file
/// The header of a PCD file (PCL's Point Cloud Data format, v0.7): what fields each point holds,
/// the organized WIDTH x HEIGHT grid, the VIEWPOINT and how the data section is encoded.

#include <cmath>
#include <cstddef>
#include <fstream>
#include <istream>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agrimot/core/error.hpp"
#include "agrimot/io/detail/number_text.hpp"
#include "agrimot/io/limits.hpp"

namespace agrimot::io {

/// How the data section after the header is encoded.
enum class PcdFormat {
  ascii,              ///< one text line per point, values separated by blanks
  binary,             ///< points one after another, little-endian, fields in FIELDS order
  binary_compressed,  ///< field by field (all x, then all y, ...), LZF-compressed
};

/// One FIELDS entry with its SIZE, TYPE and COUNT.
struct PcdField {
  std::string name;
  char type = 'F';  ///< 'F' floating point, 'U' unsigned integer, 'I' signed integer
  int size = 4;     ///< bytes per value: 4 or 8 for F; 1, 2, 4 or 8 for U and I
  int count = 1;    ///< values per point

  std::size_t bytes() const noexcept {
    return static_cast<std::size_t>(size) * static_cast<std::size_t>(count);
  }
};

/// VIEWPOINT: the pose of the sensor the points were acquired from, in the cloud's frame.
struct PcdViewpoint {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

/// Everything a PCD header says.
struct PcdHeader {
  std::string version = "0.7";
  std::vector<PcdField> fields;
  int width = 0;
  int height = 1;
  PcdViewpoint viewpoint;
  PcdFormat format = PcdFormat::binary;

  std::size_t points() const noexcept {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  /// Bytes one point occupies in the binary encodings.
  std::size_t point_bytes() const noexcept {
    std::size_t total = 0;
    for (const auto& f : fields) total += f.bytes();
    return total;
  }
  /// Index in `fields` of the field called `name`; -1 when there is none.
  int find(std::string_view name) const noexcept {
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (fields[i].name == name) return static_cast<int>(i);
    }
    return -1;
  }
};

namespace detail {

/// A parsed header with the 1-based lines its checks point back to.
struct ParsedPcdHeader {
  PcdHeader header;
  std::size_t fields_line = 0;
  std::size_t type_line = 0;
  std::size_t count_line = 0;
  std::size_t data_line = 0;  ///< the last header line; ascii point lines number on from here
};

inline std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > begin) words.push_back(line.substr(begin, i - begin));
  }
  return words;
}

inline bool valid_pcd_type(char type, int size) noexcept {
  if (type == 'F') return size == 4 || size == 8;
  if (type == 'U' || type == 'I') return size == 1 || size == 2 || size == 4 || size == 8;
  return false;
}

/// Reads header lines up to and including DATA; the stream is left at the first data byte.
inline ParsedPcdHeader parse_pcd_header(std::istream& in, const std::string& name) {
  ParsedPcdHeader parsed;
  PcdHeader& h = parsed.header;
  std::vector<int> sizes;
  std::vector<int> counts;
  std::vector<char> types;
  std::size_t size_line = 0;
  std::size_t width_line = 0;
  std::size_t height_line = 0;
  std::size_t points_line = 0;
  std::size_t version_line = 0;
  std::size_t viewpoint_line = 0;
  long long points = -1;

  std::string text;
  std::size_t line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const auto words = split_words(text);
    if (words.empty() || words[0].front() == '#') continue;
    const std::string key(words[0]);
    const std::vector<std::string_view> values(words.begin() + 1, words.end());
    const auto fail = [&](const std::string& what) { throw ParseError(name, line, what); };
    const auto once = [&](std::size_t& seen) {
      if (seen != 0) {
        fail("second " + key + " line (the first is line " + std::to_string(seen) + ")");
      }
      seen = line;
    };
    const auto integer = [&](std::string_view word, long long low, long long high) {
      const auto v = parse_number<long long>(word);
      if (!v || *v < low || *v > high) {
        fail(key + ": '" + std::string(word) + "' is not an integer in [" + std::to_string(low) +
             ", " + std::to_string(high) + "]");
      }
      return *v;
    };
    const auto one_value = [&]() {
      if (values.size() != 1) {
        fail(key + " takes one value, found " + std::to_string(values.size()));
      }
      return values[0];
    };
    constexpr long long max_int = std::numeric_limits<int>::max();

    if (key == "VERSION") {
      once(version_line);
      h.version = std::string(one_value());
    } else if (key == "FIELDS") {
      once(parsed.fields_line);
      if (values.empty()) fail("FIELDS lists no field");
      for (const auto& v : values) {
        const std::string field(v);
        if (field != "_" && h.find(field) >= 0) fail("FIELDS names '" + field + "' twice");
        h.fields.push_back(PcdField{field, 'F', 4, 1});
      }
    } else if (key == "SIZE") {
      once(size_line);
      for (const auto& v : values) sizes.push_back(static_cast<int>(integer(v, 1, 8)));
    } else if (key == "TYPE") {
      once(parsed.type_line);
      for (const auto& v : values) {
        if (v.size() != 1 || (v[0] != 'F' && v[0] != 'U' && v[0] != 'I')) {
          fail("TYPE: '" + std::string(v) + "' is none of F, U, I");
        }
        types.push_back(v[0]);
      }
    } else if (key == "COUNT") {
      once(parsed.count_line);
      for (const auto& v : values) counts.push_back(static_cast<int>(integer(v, 1, max_int)));
    } else if (key == "WIDTH") {
      once(width_line);
      h.width = static_cast<int>(integer(one_value(), 0, max_int));
    } else if (key == "HEIGHT") {
      once(height_line);
      h.height = static_cast<int>(integer(one_value(), 0, max_int));
    } else if (key == "POINTS") {
      once(points_line);
      points = integer(one_value(), 0, std::numeric_limits<long long>::max());
    } else if (key == "VIEWPOINT") {
      once(viewpoint_line);
      if (values.size() != 7) fail("VIEWPOINT takes 7 values (tx ty tz qw qx qy qz)");
      double v[7];
      for (int i = 0; i < 7; ++i) {
        const auto number = parse_number<double>(values[static_cast<std::size_t>(i)]);
        if (!number || !std::isfinite(*number)) {
          fail("VIEWPOINT: '" + std::string(values[static_cast<std::size_t>(i)]) +
               "' is not a finite number");
        }
        v[i] = *number;
      }
      h.viewpoint.translation = Eigen::Vector3d(v[0], v[1], v[2]);
      h.viewpoint.rotation = Eigen::Quaterniond(v[3], v[4], v[5], v[6]);
    } else if (key == "DATA") {
      parsed.data_line = line;
      const auto format = one_value();
      if (format == "ascii") {
        h.format = PcdFormat::ascii;
      } else if (format == "binary") {
        h.format = PcdFormat::binary;
      } else if (format == "binary_compressed") {
        h.format = PcdFormat::binary_compressed;
      } else {
        fail("DATA: '" + std::string(format) + "' is none of ascii, binary, binary_compressed");
      }
      break;
    } else {
      fail("unknown header keyword '" + key + "'");
    }
  }
  if (parsed.data_line == 0) throw ParseError(name, line, "the header ends without a DATA line");

  const auto fail_at = [&](std::size_t at, const std::string& what) {
    throw ParseError(name, at, what);
  };
  const std::size_t n = h.fields.size();
  const auto check_length = [&](std::size_t at, const char* key, std::size_t length) {
    if (at == 0) fail_at(parsed.data_line, std::string("no ") + key + " line before DATA");
    if (length != n) {
      fail_at(at, std::string(key) + " lists " + std::to_string(length) + " values for " +
                      std::to_string(n) + " FIELDS");
    }
  };
  check_length(parsed.fields_line, "FIELDS", n);
  check_length(size_line, "SIZE", sizes.size());
  check_length(parsed.type_line, "TYPE", types.size());
  if (parsed.count_line != 0) check_length(parsed.count_line, "COUNT", counts.size());
  for (std::size_t i = 0; i < n; ++i) {
    PcdField& f = h.fields[i];
    f.size = sizes[i];
    f.type = types[i];
    f.count = parsed.count_line != 0 ? counts[i] : 1;
    if (!valid_pcd_type(f.type, f.size)) {
      fail_at(parsed.type_line, "field '" + f.name + "': TYPE " + f.type + " with SIZE " +
                                    std::to_string(f.size) + " is not a PCD type");
    }
  }
  if (width_line == 0) fail_at(parsed.data_line, "no WIDTH line before DATA");
  if (points >= 0 && static_cast<std::size_t>(points) != h.points()) {
    fail_at(points_line, "POINTS " + std::to_string(points) +
                             " differs from WIDTH x HEIGHT = " + std::to_string(h.points()));
  }
  // Checked before any reader allocates for them; the product cannot overflow, as each factor is
  // within its limit first.
  if (h.points() > Limits::max_cloud_points) {
    fail_at(width_line, "WIDTH x HEIGHT = " + std::to_string(h.points()) +
                            " points exceed the reader's limit of " +
                            std::to_string(Limits::max_cloud_points) +
                            " (agrimot::io::Limits::max_cloud_points)");
  }
  if (h.point_bytes() > Limits::max_pcd_data_bytes ||
      h.points() * h.point_bytes() > Limits::max_pcd_data_bytes) {
    fail_at(width_line, "WIDTH x HEIGHT = " + std::to_string(h.points()) + " points of " +
                            std::to_string(h.point_bytes()) +
                            " bytes exceed the reader's limit of " +
                            std::to_string(Limits::max_pcd_data_bytes) +
                            " bytes of point data (agrimot::io::Limits::max_pcd_data_bytes)");
  }
  return parsed;
}

}  // namespace detail

/// Reads the header of the PCD data in `in` (named `name` in errors); the stream is left at the
/// first byte of the data section. Throws ParseError with the offending line.
inline PcdHeader read_pcd_header(std::istream& in, const std::string& name) {
  return detail::parse_pcd_header(in, name).header;
}

/// Reads the header of the PCD file at `path`.
inline PcdHeader read_pcd_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open the file");
  return read_pcd_header(in, path);
}

}  // namespace agrimot::io
