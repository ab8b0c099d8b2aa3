// Tentative/confirmed lifecycle (paper §2.4.2) for n_init = 0, 1, 3 and max_misses.
#include <catch2/catch.hpp>

#include <agrimot/track/tracker.hpp>

#include "test_detections.hpp"

using agrimot::TrackStatus;
using agrimot::test::detection_at;

namespace {

agrimot::Tracker3d make_tracker(int n_init) {
  auto config = agrimot::TrackerConfig::paper();
  config.n_init = n_init;
  return agrimot::Tracker3d(config);
}

const auto the_fruit = detection_at(0.0, 0.6, 1.0, 1e-4);

}  // namespace

TEST_CASE("n_init = 0 confirms a track at birth") {
  auto tracker = make_tracker(0);
  const auto result = tracker.step({the_fruit}, 0.0);
  REQUIRE(result.births.size() == 1);
  REQUIRE(tracker.tracks().size() == 1);
  CHECK(tracker.tracks()[0].status() == TrackStatus::confirmed);
  CHECK(tracker.tracks()[0].id() == 1);
  CHECK(result.detection_track == std::vector<agrimot::TrackId>{1});
}

TEST_CASE("a detection seen once disappears when n_init >= 1") {
  for (int n_init : {1, 3}) {
    auto tracker = make_tracker(n_init);
    tracker.step({the_fruit}, 0.0);
    REQUIRE(tracker.tracks().size() == 1);
    CHECK(tracker.tracks()[0].status() == TrackStatus::tentative);
    const auto result = tracker.step({}, 1.0);
    CHECK(tracker.tracks().empty());
    CHECK(result.removals == std::vector<agrimot::TrackId>{1});
  }
}

TEST_CASE("a fruit seen on two consecutive frames is confirmed with n_init = 1") {
  auto tracker = make_tracker(1);
  tracker.step({the_fruit}, 0.0);
  tracker.step({the_fruit}, 1.0);
  REQUIRE(tracker.tracks().size() == 1);
  CHECK(tracker.tracks()[0].status() == TrackStatus::confirmed);
  CHECK(tracker.tracks()[0].hits() == 2);
  CHECK(tracker.confirmed_count() == 1);
}

TEST_CASE("n_init = 3 needs three further consecutive associations") {
  auto tracker = make_tracker(3);
  for (int frame = 0; frame < 3; ++frame) {
    tracker.step({the_fruit}, frame);
    REQUIRE(tracker.tracks().size() == 1);
    CHECK(tracker.tracks()[0].status() == TrackStatus::tentative);
  }
  tracker.step({the_fruit}, 3.0);
  CHECK(tracker.tracks()[0].status() == TrackStatus::confirmed);
  CHECK(tracker.tracks()[0].consecutive_hits() == 4);
}

TEST_CASE("a tentative track that misses one frame is removed even after several hits") {
  auto tracker = make_tracker(3);
  tracker.step({the_fruit}, 0.0);
  tracker.step({the_fruit}, 1.0);
  tracker.step({}, 2.0);
  CHECK(tracker.tracks().empty());
  // The fruit seen again starts a new track with a new id.
  tracker.step({the_fruit}, 3.0);
  REQUIRE(tracker.tracks().size() == 1);
  CHECK(tracker.tracks()[0].id() == 2);
}

TEST_CASE("under paper a confirmed track survives 100 frames of misses") {
  auto tracker = make_tracker(1);
  tracker.step({the_fruit}, 0.0);
  tracker.step({the_fruit}, 1.0);
  for (int frame = 2; frame < 102; ++frame) {
    const auto result = tracker.step({}, frame);
    CHECK(result.removals.empty());
  }
  REQUIRE(tracker.tracks().size() == 1);
  const auto& track = tracker.tracks()[0];
  CHECK(track.confirmed());
  CHECK(track.misses() == 100);
  CHECK(track.consecutive_hits() == 0);
  CHECK(track.age() == 101);
  CHECK(track.last_frame() == 2);
  // Constant position: the mean stays, the variance grows by q on each of the 100 missed steps.
  CHECK(track.position().mean.isApprox(the_fruit.position.mean, 1e-15));
  const double fused = 1.0 / (1.0 / 1e-4 + 1.0 / (1e-4 + 1e-3));  // two updates, one predict
  CHECK(track.position().cov(0, 0) == Approx(fused + 100 * 1e-3).epsilon(1e-12));
}

TEST_CASE("max_misses deletes a confirmed track after that many consecutive misses") {
  auto config = agrimot::TrackerConfig::paper();
  config.n_init = 0;
  config.max_misses = 5;
  agrimot::Tracker3d tracker(config);
  tracker.step({the_fruit}, 0.0);
  for (int frame = 1; frame <= 5; ++frame) {
    tracker.step({}, frame);
    REQUIRE(tracker.tracks().size() == 1);
  }
  const auto result = tracker.step({}, 6.0);
  CHECK(tracker.tracks().empty());
  CHECK(result.removals == std::vector<agrimot::TrackId>{1});
}

TEST_CASE("an association takes over the detection's label, box and score") {
  auto tracker = make_tracker(0);
  tracker.step({the_fruit}, 0.0);
  auto moved = the_fruit;
  moved.box = {50, 60, 70, 80};
  moved.score = 0.55;
  tracker.step({moved}, 1.0);
  const auto& track = tracker.tracks().at(0);
  CHECK(track.box().x == 50);
  CHECK(track.box().h == 80);
  CHECK(track.score() == 0.55);
}

TEST_CASE("ids are stable and increasing; removed ids are not reused") {
  auto tracker = make_tracker(0);
  tracker.step({the_fruit, detection_at(1.0, 0.6, 1.0, 1e-4)}, 0.0);
  tracker.step({detection_at(2.0, 0.6, 1.0, 1e-4)}, 1.0);
  std::vector<agrimot::TrackId> ids;
  for (const auto& t : tracker.tracks()) ids.push_back(t.id());
  CHECK(ids == std::vector<agrimot::TrackId>{1, 2, 3});
}
