// Tracker::state() and Tracker(const TrackerState&): a tracker built from another's state goes on
// as the other does, and a state no tracker can be in is an InvalidArgument that says why.
// (tests/io/tracker_state_test.cpp runs the same through files over a simulated plant.)
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "agrimot/track/tracker.hpp"
#include "test_detections.hpp"

namespace tracker_state {

using agrimot::test::detection_at;

/// Five frames of three fruit, one missed now and then, and a newcomer on the last frame.
std::vector<std::vector<agrimot::Detection3d>> frames() {
  return {{detection_at(0, 0, 1, 1e-4), detection_at(0.1, 0, 1, 1e-4)},
          {detection_at(0.001, 0, 1, 1e-4), detection_at(0.1, 0.001, 1, 1e-4)},
          {detection_at(0.002, 0, 1, 1e-4), detection_at(0.3, 0, 1, 1e-4, 1)},
          {detection_at(0.1, 0.002, 1, 1e-4), detection_at(0.301, 0, 1, 1e-4, 1)},
          {detection_at(0.001, 0.001, 1, 1e-4), detection_at(0.3, 0.001, 1, 1e-4, 1),
           detection_at(0.5, 0.5, 1, 1e-4)}};
}

agrimot::TrackerConfig config() {
  agrimot::TrackerConfig c = agrimot::TrackerConfig::recommended();
  c.max_misses = 2;
  return c;
}

template <class Edit>
void require_rejected(Edit&& edit, const std::string& why) {
  agrimot::Tracker3d tracker(config());
  const auto all = frames();
  for (std::size_t k = 0; k < all.size(); ++k) tracker.step(all[k], 0.5 * static_cast<double>(k));
  agrimot::TrackerState<agrimot::ConstantPosition<double, 3>> state = tracker.state();
  REQUIRE_NOTHROW(agrimot::Tracker3d(state));
  edit(state);
  REQUIRE_THROWS_WITH(agrimot::Tracker3d(state), Catch::Matchers::Contains(why));
  REQUIRE_THROWS_AS(agrimot::Tracker3d(state), agrimot::InvalidArgument);
}

TEST_CASE("A tracker built from a state goes on as the original", "[tracker][state]") {
  const auto all = frames();
  for (std::size_t stop = 0; stop < all.size(); ++stop) {
    INFO("state taken after frame " << stop);
    agrimot::Tracker3d original(config());
    for (std::size_t k = 0; k < stop; ++k) original.step(all[k], 0.5 * static_cast<double>(k));
    agrimot::Tracker3d resumed(original.state());
    REQUIRE(resumed.frame() == original.frame());
    REQUIRE(resumed.confirmed_count() == original.confirmed_count());
    for (std::size_t k = stop; k < all.size(); ++k) {
      const agrimot::FrameResult a = original.step(all[k], 0.5 * static_cast<double>(k));
      const agrimot::FrameResult b = resumed.step(all[k], 0.5 * static_cast<double>(k));
      REQUIRE(a.detection_track == b.detection_track);
      REQUIRE(a.births == b.births);
      REQUIRE(a.removals == b.removals);
      REQUIRE(original.tracks().size() == resumed.tracks().size());
      for (std::size_t i = 0; i < original.tracks().size(); ++i) {
        const auto& x = original.tracks()[i];
        const auto& y = resumed.tracks()[i];
        REQUIRE(x.id() == y.id());
        REQUIRE(x.status() == y.status());
        REQUIRE((x.state().mean.array() == y.state().mean.array()).all());
        REQUIRE((x.state().cov.array() == y.state().cov.array()).all());
        REQUIRE(x.misses() == y.misses());
        REQUIRE(x.consecutive_hits() == y.consecutive_hits());
      }
    }
  }
  // What five frames make: ids 1 and 2 confirmed on frame 2 (2 missed frames 3 and 5), 3 born
  // on frame 3 (label 1) and confirmed on frame 4, 4 born tentative on frame 5.
  agrimot::Tracker3d tracker(config());
  for (std::size_t k = 0; k < 4; ++k) tracker.step(all[k], 0.5 * static_cast<double>(k));
  const double variance_at_4 = tracker.state().tracks[1].state.cov(0, 0);
  tracker.step(all[4], 2.0);
  const auto state = tracker.state();
  REQUIRE(state.frame == 5);
  REQUIRE(state.next_id == 5);
  REQUIRE(state.last_stamp == 2.0);
  REQUIRE(state.tracks.size() == 4);
  REQUIRE(state.tracks[1].id == 2);
  REQUIRE(state.tracks[1].hits == 3);
  REQUIRE(state.tracks[1].run == 1);
  REQUIRE(state.tracks[1].last_frame == 4);
  REQUIRE(state.tracks[3].status == agrimot::TrackStatus::tentative);
  // Track 2 was last updated on frame 4 and is predicted to frame 5 in the state: one q more.
  REQUIRE(state.tracks[1].state.cov(0, 0) == variance_at_4 + 1e-7);
}

/// The round trip of the test above for another tracker type: a tracker built from the state
/// after frame 3 gives the original's results and tracks, bit for bit, on frames 4 and 5.
template <class TrackerType>
void check_round_trip() {
  using Scalar = typename TrackerType::Scalar;
  std::vector<std::vector<agrimot::Detection<Scalar>>> all;
  for (const auto& frame : frames()) {
    all.emplace_back();
    for (const auto& d : frame) {
      agrimot::Detection<Scalar> e;
      e.position.mean = d.position.mean.cast<Scalar>();
      e.position.cov = d.position.cov.cast<Scalar>();
      e.label = d.label;
      all.back().push_back(e);
    }
  }
  TrackerType original(config());
  for (std::size_t k = 0; k < 3; ++k) original.step(all[k], Scalar(0.5) * static_cast<Scalar>(k));
  TrackerType resumed(original.state());
  for (std::size_t k = 3; k < all.size(); ++k) {
    const Scalar stamp = Scalar(0.5) * static_cast<Scalar>(k);
    REQUIRE(original.step(all[k], stamp).detection_track ==
            resumed.step(all[k], stamp).detection_track);
    REQUIRE(original.tracks().size() == resumed.tracks().size());
    for (std::size_t i = 0; i < original.tracks().size(); ++i) {
      const auto& x = original.tracks()[i];
      const auto& y = resumed.tracks()[i];
      REQUIRE(x.id() == y.id());
      REQUIRE(x.status() == y.status());
      REQUIRE((x.state().mean.array() == y.state().mean.array()).all());
      REQUIRE((x.state().cov.array() == y.state().cov.array()).all());
      REQUIRE(x.misses() == y.misses());
    }
  }
  REQUIRE(resumed.tracks().size() == 4);
}

TEST_CASE("Tracker3f and TrackerCv3d built from a state go on as the original",
          "[tracker][state]") {
  check_round_trip<agrimot::Tracker3f>();
  check_round_trip<agrimot::TrackerCv3d>();
}

TEST_CASE("A state no tracker can be in is an InvalidArgument", "[tracker][state]") {
  using State = agrimot::TrackerState<agrimot::ConstantPosition<double, 3>>;
  require_rejected([](State& s) { s.tracks[1].id = 1; }, "ids must be positive and increasing");
  require_rejected([](State& s) { s.next_id = 4; }, "below next_id");
  require_rejected([](State& s) { s.frame = 3; }, "last_frame <= frame");
  require_rejected([](State& s) { s.tracks[0].hits = 6; }, "hits <=");
  require_rejected([](State& s) { s.tracks[0].run = 0; }, "1 <= run");
  require_rejected([](State& s) { s.tracks[1].status = agrimot::TrackStatus::tentative; },
                   "tentative track");
  require_rejected([](State& s) { s.config.max_misses = 0; }, "missed more than max_misses");
  require_rejected([](State& s) { s.tracks[2].state.cov(0, 1) = 1e-3; }, "not symmetric");
  require_rejected(
      [](State& s) { s.tracks[2].state.mean(2) = std::numeric_limits<double>::quiet_NaN(); },
      "not finite");
  require_rejected([](State& s) { s.tracks[0].score = std::numeric_limits<double>::infinity(); },
                   "non-finite score");
  require_rejected([](State& s) { s.last_stamp = -std::numeric_limits<double>::infinity(); },
                   "last_stamp");
  require_rejected([](State& s) { s.model.q = -1; }, "ConstantPosition");
  require_rejected([](State& s) { s.config.gate = 0; }, "gate must be");
  require_rejected(
      [](State& s) {
        s.frame = 0;
        s.tracks.clear();
        s.next_id = 0;
      },
      "next_id must be >= 1");
}

}  // namespace tracker_state
