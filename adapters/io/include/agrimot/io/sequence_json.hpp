#pragma once
/// \file
/// sequence.json, the description of one sequence folder (docs/dataset-format.md,
/// docs/schema/sequence.schema.json): name, camera intrinsics and, per frame, index, stamp, height
/// step, the camera pose T_rob_cam as a row-major 4 × 4 matrix of nested arrays and, optionally,
/// the paths of the frame's files.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/dataset/pinhole_camera.hpp"
#include "agrimot/dataset/sequence.hpp"
#include "agrimot/io/detail/json_fields.hpp"
#include "agrimot/io/detail/json_file.hpp"
#include "agrimot/io/detail/number_text.hpp"
#include "agrimot/io/limits.hpp"

namespace agrimot::io {

/// How far the rotation part of T_rob_cam may be from orthonormal: max |Rᵀ R − I| (a rotation
/// printed with 7 significant digits, as some logs do, stays well inside).
inline constexpr double rotation_tolerance = 1e-6;

/// Where one frame's files lie, relative to the sequence folder.
struct FrameFiles {
  std::string cloud;       ///< organized PCD
  std::string detections;  ///< image_detections JSON
  std::string gt;          ///< ground_truth JSON (unused when the sequence is unlabelled)
};

/// "000042": a frame index zero-padded to 6 digits (more digits when it needs them).
inline std::string frame_file_stem(std::int64_t index) {
  std::string digits = std::to_string(index);
  if (digits.size() < 6) digits.insert(0, 6 - digits.size(), '0');
  return digits;
}

/// The files of frame `index` when sequence.json names none: clouds/000001.pcd,
/// detections/000001.json, gt/000001.json.
inline FrameFiles default_frame_files(std::int64_t index) {
  const std::string stem = frame_file_stem(index);
  return {"clouds/" + stem + ".pcd", "detections/" + stem + ".json", "gt/" + stem + ".json"};
}

/// Everything sequence.json holds: the sequence, each frame's files, and whether the recording is
/// labelled (has ground-truth files).
struct SequenceDescription {
  Sequence sequence;
  std::vector<FrameFiles> files;  ///< one per frame
  bool labelled = true;
};

namespace detail {

/// Throws InvalidArgument("<path>: ...") unless T is finite, its last row is exactly 0 0 0 1 and
/// its linear part a rotation (orthonormal within rotation_tolerance, determinant +1).
inline void check_rigid(const Eigen::Matrix4d& T, const std::string& path) {
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      require(std::isfinite(T(r, c)),
              element_path(element_path(path, static_cast<std::size_t>(r)),
                           static_cast<std::size_t>(c)),
              "must be a finite number");
    }
  }
  require(T.row(3) == Eigen::RowVector4d(0, 0, 0, 1), path, "last row must be 0 0 0 1");
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  require(error <= rotation_tolerance, path,
          "the rotation part is not orthonormal: max |R^T R - I| = " + format_number(error) +
              " exceeds " + format_number(rotation_tolerance));
  require(R.determinant() > 0, path, "the rotation part is a reflection (determinant -1)");
}

/// A relative path of a frame file.
inline std::string relative_file(const nlohmann::json& value, const std::string& path) {
  const std::string& s = string(value, path);
  require(!s.empty(), path, "must not be empty");
  require(s.front() != '/' && s.front() != '\\' && s.find(':') == std::string::npos, path,
          "must be a path relative to the sequence folder");
  return s;
}

inline PinholeCamera camera_from_json(const nlohmann::json& j, const std::string& path) {
  object(j, path);
  PinholeCamera camera;
  camera.width = integer<int>(field(j, "width", path), member_path(path, "width"), 1);
  camera.height = integer<int>(field(j, "height", path), member_path(path, "height"), 1);
  // The frames' clouds and images are this size: a limit on it bounds what a frame allocates.
  const std::size_t pixels =
      static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
  require(pixels <= Limits::max_image_pixels, path,
          std::to_string(camera.width) + " x " + std::to_string(camera.height) + " = " +
              std::to_string(pixels) + " pixels exceed the reader's limit of " +
              std::to_string(Limits::max_image_pixels) +
              " (agrimot::io::Limits::max_image_pixels)");
  camera.fx = finite_number(field(j, "fx", path), member_path(path, "fx"));
  camera.fy = finite_number(field(j, "fy", path), member_path(path, "fy"));
  camera.cx = finite_number(field(j, "cx", path), member_path(path, "cx"));
  camera.cy = finite_number(field(j, "cy", path), member_path(path, "cy"));
  return camera;
}

/// A 4 × 4 matrix given as 4 rows of 4 numbers.
inline Eigen::Matrix4d matrix4_from_json(const nlohmann::json& j, const std::string& path) {
  require(j.is_array() && j.size() == 4, path, "must be 4 rows of 4 numbers (a 4 x 4 matrix)");
  Eigen::Matrix4d T;
  for (std::size_t r = 0; r < 4; ++r) {
    const std::string row_path = element_path(path, r);
    require(j[r].is_array() && j[r].size() == 4, row_path,
            "must be a row of 4 numbers (a 4 x 4 matrix)");
    for (std::size_t c = 0; c < 4; ++c) {
      T(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
          number(j[r][c], element_path(row_path, c));
    }
  }
  return T;
}

inline void frame_from_json(const nlohmann::json& j, const std::string& path, SequenceFrame& frame,
                            FrameFiles& files) {
  object(j, path);
  frame.index = integer<std::int64_t>(field(j, "index", path), member_path(path, "index"));
  frame.stamp = number(field(j, "stamp", path), member_path(path, "stamp"));
  frame.height_step = integer<int>(field(j, "height_step", path), member_path(path, "height_step"));
  frame.T_rob_cam.matrix() =
      matrix4_from_json(field(j, "T_rob_cam", path), member_path(path, "T_rob_cam"));
  files = default_frame_files(frame.index);
  if (const auto* v = optional_field(j, "cloud")) {
    files.cloud = relative_file(*v, member_path(path, "cloud"));
  }
  if (const auto* v = optional_field(j, "detections")) {
    files.detections = relative_file(*v, member_path(path, "detections"));
  }
  if (const auto* v = optional_field(j, "gt")) {
    files.gt = relative_file(*v, member_path(path, "gt"));
  }
}

}  // namespace detail

namespace detail {

/// What keeps `name` from naming one file inside a folder, or null: tools name their outputs after
/// a sequence, so a name must not reach outside the folder they write to.
inline const char* file_name_problem(const std::string& name) {
  if (name.empty()) return "must not be empty";
  if (name == "." || name == "..") return "must not be . or ..";
  if (name.size() > 255) return "must be at most 255 bytes long";
  for (const char c : name) {
    if (c == '/' || c == '\\') return "must not hold / or \\";
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      return "must not hold control characters";
    }
  }
  return nullptr;
}

}  // namespace detail

/// Throws InvalidArgument("<JSON path>: <problem>") unless `sequence` is what sequence.json may
/// hold: a name that can name a file (not empty, . or .., at most 255 bytes, without /, \ and
/// control characters); a valid camera; frame indices >= 1 and strictly increasing; finite,
/// non-decreasing stamps; height steps >= 1 and non-decreasing; every T_rob_cam rigid (see
/// rotation_tolerance) with last row 0 0 0 1.
inline void validate_sequence(const Sequence& sequence) {
  if (const char* problem = detail::file_name_problem(sequence.name)) {
    throw InvalidArgument(std::string("name: ") + problem);
  }
  try {
    sequence.camera.check();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string("camera: ") + e.what());
  }
  const SequenceFrame* previous = nullptr;
  for (std::size_t k = 0; k < sequence.frames.size(); ++k) {
    const SequenceFrame& f = sequence.frames[k];
    const std::string path = detail::element_path("frames", k);
    detail::require(f.index >= 1, path + ".index", "must be >= 1, is " + std::to_string(f.index));
    detail::require(std::isfinite(f.stamp), path + ".stamp", "must be a finite number");
    detail::require(f.height_step >= 1, path + ".height_step",
                    "must be >= 1, is " + std::to_string(f.height_step));
    detail::check_rigid(f.T_rob_cam.matrix(), path + ".T_rob_cam");
    if (previous != nullptr) {
      detail::require(f.index > previous->index, path + ".index",
                      "frame indices must increase strictly: " + std::to_string(f.index) +
                          " follows " + std::to_string(previous->index));
      detail::require(f.stamp >= previous->stamp, path + ".stamp",
                      "stamps must not decrease: " + detail::format_number(f.stamp) + " follows " +
                          detail::format_number(previous->stamp));
      detail::require(f.height_step >= previous->height_step, path + ".height_step",
                      "height steps must not decrease: " + std::to_string(f.height_step) +
                          " follows " + std::to_string(previous->height_step));
    }
    previous = &f;
  }
}

/// The description in a parsed sequence.json; throws InvalidArgument naming the JSON path of the
/// first field that is missing, of the wrong type or out of range (see validate_sequence).
inline SequenceDescription sequence_description_from_json(const nlohmann::json& j) {
  detail::object(j, "");
  SequenceDescription out;
  out.sequence.name = detail::string(detail::field(j, "name", ""), "name");
  out.sequence.camera = detail::camera_from_json(detail::field(j, "camera", ""), "camera");
  if (const auto* v = detail::optional_field(j, "labelled")) {
    out.labelled = detail::boolean(*v, "labelled");
  }
  const auto& frames = detail::array(detail::field(j, "frames", ""), "frames");
  out.sequence.frames.resize(frames.size());
  out.files.resize(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    detail::frame_from_json(frames[k], detail::element_path("frames", k), out.sequence.frames[k],
                            out.files[k]);
  }
  validate_sequence(out.sequence);
  return out;
}

/// Parses the text of sequence.json; `file` names it in errors. Throws ParseError
/// ("<file>: frames[3].T_rob_cam: last row must be 0 0 0 1"; for malformed JSON "<file>:<line>:").
inline SequenceDescription parse_sequence_description(const std::string& text,
                                                      const std::string& file) {
  const nlohmann::json j = detail::parse_json_text(text, file);
  return detail::parse_in_file(file, [&] { return sequence_description_from_json(j); });
}

/// The sequence in the text of sequence.json; see parse_sequence_description.
inline Sequence parse_sequence_json(const std::string& text, const std::string& file) {
  return parse_sequence_description(text, file).sequence;
}

/// sequence.json for `sequence` with the default file names (validated first: InvalidArgument as
/// validate_sequence throws it). `labelled` = false marks a recording without ground truth.
inline nlohmann::ordered_json sequence_to_json(const Sequence& sequence, bool labelled = true) {
  validate_sequence(sequence);
  const PinholeCamera& c = sequence.camera;
  nlohmann::ordered_json frames = nlohmann::ordered_json::array();
  for (const SequenceFrame& f : sequence.frames) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (int r = 0; r < 4; ++r) {
      const auto row = f.T_rob_cam.matrix().row(r);
      rows.push_back({row(0), row(1), row(2), row(3)});
    }
    frames.push_back({{"index", f.index},
                      {"stamp", f.stamp},
                      {"height_step", f.height_step},
                      {"T_rob_cam", std::move(rows)}});
  }
  return {{"name", sequence.name},
          {"camera",
           {{"width", c.width},
            {"height", c.height},
            {"fx", c.fx},
            {"fy", c.fy},
            {"cx", c.cx},
            {"cy", c.cy}}},
          {"labelled", labelled},
          {"frames", std::move(frames)}};
}

/// The text of sequence.json for `sequence`: one frame per line.
inline std::string sequence_json_text(const Sequence& sequence, bool labelled = true) {
  return detail::json_text(sequence_to_json(sequence, labelled));
}

}  // namespace agrimot::io
