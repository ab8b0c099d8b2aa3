#pragma once
// Bit-for-bit equality of world models and frame results: what the tests of a restored tracker
// (tests/io/tracker_state_test.cpp) and of a failed step (tests/track/all_or_nothing_test.cpp)
// require of a tracker that must go on exactly as another one.

#include <catch2/catch.hpp>

#include <cstddef>
#include <vector>

#include "agrimot/track/frame_result.hpp"
#include "agrimot/track/track_id.hpp"
#include "same_bits.hpp"

namespace agrimot::test {

/// Whether two tracks are the same, to the last bit.
template <class TrackType>
bool same_track(const TrackType& a, const TrackType& b) {
  return a.id() == b.id() && a.status() == b.status() &&
         same_bits(a.state().mean, b.state().mean) && same_bits(a.state().cov, b.state().cov) &&
         a.label() == b.label() && same_bits(a.score(), b.score()) &&
         same_bits(a.box().x, b.box().x) && same_bits(a.box().y, b.box().y) &&
         same_bits(a.box().w, b.box().w) && same_bits(a.box().h, b.box().h) &&
         a.hits() == b.hits() && a.consecutive_hits() == b.consecutive_hits() &&
         a.misses() == b.misses() && a.age() == b.age() && a.last_frame() == b.last_frame();
}

/// Checks that two world models are the same, to the last bit; names the first track that is
/// not (one check per world model: tests run it over thousands of them).
template <class TrackType>
void require_same_tracks(const std::vector<TrackType>& a, const std::vector<TrackType>& b) {
  REQUIRE(a.size() == b.size());
  std::size_t i = 0;
  while (i < a.size() && same_track(a[i], b[i])) ++i;
  const TrackId first_different = i < a.size() ? a[i].id() : 0;
  REQUIRE(first_different == 0);
}

/// Checks that two trackers are at the same frame with the same world model, to the last bit, and
/// find every track by its id.
template <class TrackerType>
void require_same_world(const TrackerType& a, const TrackerType& b) {
  REQUIRE(a.frame() == b.frame());
  REQUIRE(a.confirmed_count() == b.confirmed_count());
  require_same_tracks(a.tracks(), b.tracks());
  for (const auto& track : a.tracks()) REQUIRE(b.find(track.id()) != nullptr);
}

/// Checks that two steps gave the same associations, births and removals.
inline void require_same_result(const FrameResult& a, const FrameResult& b) {
  REQUIRE(a.frame == b.frame);
  REQUIRE(a.detection_track == b.detection_track);
  REQUIRE(a.births == b.births);
  REQUIRE(a.removals == b.removals);
}

}  // namespace agrimot::test
