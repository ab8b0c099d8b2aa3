#pragma once
/// \file
/// One frame of 3D detections as a JSON object, the input of agrimot-track:
/// `{"frame": 1, "stamp": 0.0, "detections": [{"mean": [x, y, z], "cov": [9 numbers, row-major],
///   "label": 0, "box": [x, y, w, h], "score": 0.9}]}`.
/// label, box and score are optional (0, zero box, 1); a box has finite values and a width and
/// height >= 0, as MOTChallenge files need.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/io/detail/box_json.hpp"
#include "agrimot/io/detail/json_fields.hpp"
#include "agrimot/track/detection.hpp"

namespace agrimot::io {

/// A parsed input frame.
struct DetectionFrame {
  std::int64_t frame = 0;
  double stamp = 0;
  std::vector<Detection3d> detections;
};

namespace detail {

inline Detection3d detection_from_json(const nlohmann::json& j, const std::string& path) {
  require(j.is_object(), path, "must be an object");
  Detection3d d;
  finite_numbers(field(j, "mean", path), 3, path + ".mean", d.position.mean.data());
  double cov[9];
  finite_numbers(field(j, "cov", path), 9, path + ".cov", cov);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) d.position.cov(r, c) = cov[3 * r + c];
  }
  if (const auto it = j.find("label"); it != j.end()) {
    d.label = integer<int>(*it, path + ".label");
  }
  if (const auto it = j.find("box"); it != j.end()) d.box = box_from_json(*it, path + ".box");
  if (const auto it = j.find("score"); it != j.end()) d.score = finite_number(*it, path + ".score");
  return d;
}

}  // namespace detail

/// Parses one frame; throws InvalidArgument naming the offending field (e.g. `detections[2].cov`):
/// one missing or of the wrong type, a number that is not finite (text cannot hold one, a JSON
/// value built in memory can), an integer out of the range of its type (a label beyond int).
inline DetectionFrame detection_frame_from_json(const nlohmann::json& j) {
  detail::require(j.is_object(), "frame", "must be a JSON object");
  DetectionFrame out;
  out.frame = detail::integer<std::int64_t>(detail::field(j, "frame", ""), "frame");
  out.stamp = detail::finite_number(detail::field(j, "stamp", ""), "stamp");
  const auto& detections = detail::field(j, "detections", "");
  detail::require(detections.is_array(), "detections", "must be an array");
  out.detections.reserve(detections.size());
  for (std::size_t i = 0; i < detections.size(); ++i) {
    out.detections.push_back(
        detail::detection_from_json(detections[i], "detections[" + std::to_string(i) + "]"));
  }
  return out;
}

/// Parses one line of newline-delimited JSON; throws ParseError(file, line, ...) on any problem.
inline DetectionFrame parse_detection_frame(const std::string& text, const std::string& file,
                                            std::size_t line) {
  try {
    return detection_frame_from_json(nlohmann::json::parse(text));
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(file, line, std::string("invalid JSON: ") + e.what());
  } catch (const InvalidArgument& e) {
    throw ParseError(file, line, e.what());
  }
}

}  // namespace agrimot::io
