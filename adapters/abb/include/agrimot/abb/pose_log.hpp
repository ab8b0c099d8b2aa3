#pragma once
/// \file
/// Flange pose logs as CSV, one pose per line: a time stamp, the position in mm and the
/// quaternion scalar first, as RAPID writes a robtarget's trans and rot:
///
///     stamp,x,y,z,q1,q2,q3,q4
///     0.000,600.0,0.0,800.0,0.7071068,0,0.7071068,0
///
/// The header line is optional. With it, columns are found by name (any order; other columns,
/// such as cf1 or a frame number, are ignored); without it, a line holds exactly these eight
/// values in this order. Blank lines and lines starting with '#' are skipped. Fields are numbers,
/// unquoted; the stamp's unit is the log's own (seconds from ROS, milliseconds from a controller).

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <istream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agrimot/abb/pose.hpp"
#include "agrimot/core/error.hpp"

namespace agrimot::abb {

/// One logged pose, in metres.
struct StampedPose {
  double stamp = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

namespace detail {

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

inline std::vector<std::string_view> split_csv(std::string_view line) {
  std::vector<std::string_view> fields;
  for (;;) {
    const std::size_t comma = line.find(',');
    fields.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return fields;
    line.remove_prefix(comma + 1);
  }
}

inline bool parse_double(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return !text.empty() && ec == std::errc() && ptr == end && std::isfinite(value);
}

}  // namespace detail

/// The column names, in the order a header-less line holds them.
inline constexpr std::array<const char*, 8> pose_log_columns = {"stamp", "x",  "y",  "z",
                                                                "q1",    "q2", "q3", "q4"};

/// Reads a pose log from `in`; `name` appears in errors. Throws ParseError naming the line and
/// the column: a missing column in the header, a field that is not a finite number, a row short
/// of fields, a quaternion whose norm is off 1 by more than quaternion_norm_tolerance.
inline std::vector<StampedPose> read_pose_log(std::istream& in, const std::string& name) {
  std::array<std::size_t, 8> column{0, 1, 2, 3, 4, 5, 6, 7};
  std::size_t fields_per_row = column.size();  // exact without a header, at least with one
  bool first = true;
  bool has_header = false;
  std::vector<StampedPose> poses;
  std::string text;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    const std::string_view content = detail::trim(text);
    if (content.empty() || content.front() == '#') continue;
    const auto fields = detail::split_csv(content);
    const auto fail = [&](const std::string& what) { throw ParseError(name, line, what); };
    double probe = 0;
    if (first && !detail::parse_double(fields[0], probe)) {
      has_header = true;
      fields_per_row = 0;
      for (std::size_t c = 0; c < column.size(); ++c) {
        std::size_t found = fields.size();
        for (std::size_t f = 0; f < fields.size(); ++f) {
          std::string key(fields[f]);
          for (char& ch : key) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
          if (key == pose_log_columns[c]) found = f;
        }
        if (found == fields.size()) {
          fail(std::string("the header has no column '") + pose_log_columns[c] + "'");
        }
        column[c] = found;
        fields_per_row = std::max(fields_per_row, found + 1);
      }
      first = false;
      continue;
    }
    first = false;
    if (has_header ? fields.size() < fields_per_row : fields.size() != fields_per_row) {
      fail("expected " + std::string(has_header ? "at least " : "") +
           std::to_string(fields_per_row) + " comma-separated values, found " +
           std::to_string(fields.size()));
    }
    double v[8];
    for (std::size_t c = 0; c < column.size(); ++c) {
      if (!detail::parse_double(fields[column[c]], v[c])) {
        fail(std::string("column '") + pose_log_columns[c] + "': '" +
             std::string(fields[column[c]]) + "' is not a finite number");
      }
    }
    const std::string problem = detail::quaternion_problem(v[4], v[5], v[6], v[7]);
    if (!problem.empty()) fail("columns q1..q4: " + problem);
    poses.push_back({v[0], pose_from_abb(Eigen::Vector3d(v[1], v[2], v[3]),
                                         Eigen::Vector4d(v[4], v[5], v[6], v[7]))});
  }
  return poses;
}

/// Reads the pose log at `path`; see read_pose_log(std::istream&, ...).
inline std::vector<StampedPose> read_pose_log(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "cannot open the file");
  return read_pose_log(in, path);
}

}  // namespace agrimot::abb
