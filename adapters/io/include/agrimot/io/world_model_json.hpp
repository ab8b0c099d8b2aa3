#pragma once
/// \file
/// The world model as JSON: `{"tracks": [{"id", "status", "mean", "cov", "label", "box", "hits"}]}`
/// with the covariance as 9 numbers, row-major, and the box as [x, y, w, h].

#include <vector>

#include <nlohmann/json.hpp>

#include "agrimot/track/track.hpp"

namespace agrimot::io {

/// "tentative" or "confirmed".
inline const char* to_string(TrackStatus status) {
  return status == TrackStatus::confirmed ? "confirmed" : "tentative";
}

/// One track as a JSON object.
template <class Model>
nlohmann::json track_to_json(const Track<Model>& track) {
  const auto p = track.position();
  nlohmann::json cov = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) cov.push_back(p.cov(r, c));
  }
  const auto& b = track.box();
  return {{"id", track.id()},
          {"status", to_string(track.status())},
          {"mean", {p.mean.x(), p.mean.y(), p.mean.z()}},
          {"cov", cov},
          {"label", track.label()},
          {"box", {b.x, b.y, b.w, b.h}},
          {"hits", track.hits()}};
}

/// Every track of a world model (tentative ones included, with their status).
template <class Model>
nlohmann::json world_model_to_json(const std::vector<Track<Model>>& tracks) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& track : tracks) list.push_back(track_to_json(track));
  return {{"tracks", list}};
}

}  // namespace agrimot::io
