#pragma once
/// \file
/// One frame of ground truth as JSON (docs/schema/ground_truth.schema.json):
/// `{"frame": 1, "objects": [{"id": 7, "box": [x, y, w, h], "center": [x, y, z], "radius": r}]}`
/// with center (robot frame, metres) and radius (metres) optional.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/dataset/frame_record.hpp"
#include "agrimot/io/detail/box_json.hpp"
#include "agrimot/io/detail/json_fields.hpp"
#include "agrimot/io/detail/json_file.hpp"

namespace agrimot::io {

/// The content of one ground-truth file.
struct FrameTruth {
  std::int64_t frame = 0;  ///< the frame index the file belongs to
  std::vector<TruthObject> objects;
};

namespace detail {

/// Throws InvalidArgument("objects[i]...: ...") unless every object has a valid box, a finite
/// centre and a finite radius > 0 where given, and its id appears once.
inline void check_truth_objects(const std::vector<TruthObject>& objects) {
  std::unordered_map<int, std::size_t> first;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const TruthObject& o = objects[i];
    const std::string path = element_path("objects", i);
    check_box(o.box, path + ".box");
    if (o.center) require(o.center->allFinite(), path + ".center", "must be finite");
    if (o.radius) {
      require(std::isfinite(*o.radius) && *o.radius > 0, path + ".radius",
              "must be a finite number > 0");
    }
    const auto [it, inserted] = first.emplace(o.id, i);
    require(inserted, path + ".id",
            "id " + std::to_string(o.id) + " appears twice (also objects[" +
                std::to_string(it->second) + "])");
  }
}

inline TruthObject truth_object_from_json(const nlohmann::json& j, const std::string& path) {
  object(j, path);
  TruthObject o;
  o.id = integer<int>(field(j, "id", path), member_path(path, "id"));
  o.box = box_from_json(field(j, "box", path), member_path(path, "box"));
  if (const auto* v = optional_field(j, "center")) {
    Eigen::Vector3d c;
    finite_numbers(*v, 3, member_path(path, "center"), c.data());
    o.center = c;
  }
  if (const auto* v = optional_field(j, "radius")) {
    o.radius = finite_number(*v, member_path(path, "radius"));
  }
  return o;
}

}  // namespace detail

/// The ground truth in a parsed file; throws InvalidArgument naming the JSON path of the first
/// field that is missing, of the wrong type or out of range, and of an id given twice.
inline FrameTruth ground_truth_from_json(const nlohmann::json& j) {
  detail::object(j, "");
  FrameTruth out;
  out.frame = detail::integer<std::int64_t>(detail::field(j, "frame", ""), "frame", 1);
  const auto& list = detail::array(detail::field(j, "objects", ""), "objects");
  out.objects.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.objects.push_back(
        detail::truth_object_from_json(list[i], detail::element_path("objects", i)));
  }
  detail::check_truth_objects(out.objects);
  return out;
}

/// Parses the text of a ground-truth file; `file` names it in errors (ParseError).
inline FrameTruth parse_ground_truth_json(const std::string& text, const std::string& file) {
  const nlohmann::json j = detail::parse_json_text(text, file);
  return detail::parse_in_file(file, [&] { return ground_truth_from_json(j); });
}

/// The ground-truth file of frame `frame`; center and radius only where known. Throws
/// InvalidArgument as ground_truth_from_json would on reading it back.
inline nlohmann::ordered_json ground_truth_to_json(std::int64_t frame,
                                                   const std::vector<TruthObject>& objects) {
  detail::require(frame >= 1, "frame", "must be >= 1, is " + std::to_string(frame));
  detail::check_truth_objects(objects);
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const TruthObject& o : objects) {
    nlohmann::ordered_json j = {{"id", o.id}, {"box", {o.box.x, o.box.y, o.box.w, o.box.h}}};
    if (o.center) j["center"] = {o.center->x(), o.center->y(), o.center->z()};
    if (o.radius) j["radius"] = *o.radius;
    list.push_back(std::move(j));
  }
  return {{"frame", frame}, {"objects", std::move(list)}};
}

/// The text of the ground-truth file of `frame`: one object per line.
inline std::string ground_truth_json_text(std::int64_t frame,
                                          const std::vector<TruthObject>& objects) {
  return detail::json_text(ground_truth_to_json(frame, objects));
}

}  // namespace agrimot::io
