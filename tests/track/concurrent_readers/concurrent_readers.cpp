// Const members of a tracker called from several threads at once, after each step of a scene in
// which most tracks are out of view (their predictions deferred): under ThreadSanitizer any data
// race fails the run, and every reader must see the world model that one thread reading alone
// sees (a copy of the tracker, read after the others).
#include <agrimot/track/tracker.hpp>

#include <atomic>
#include <cstdio>
#include <random>
#include <thread>
#include <vector>

namespace {

/// A sum over the world model that changes with any bit of any track's state.
double checksum(const std::vector<agrimot::Tracker3d::TrackType>& tracks) {
  double sum = 0;
  for (const auto& t : tracks) {
    sum +=
        static_cast<double>(t.id()) + t.state().mean.sum() + 1e6 * t.state().cov.sum() + t.hits();
  }
  return sum;
}

int failures = 0;

void expect(bool ok, const char* what, int frame) {
  if (!ok) {
    std::fprintf(stderr, "frame %d: %s\n", frame, what);
    ++failures;
  }
}

}  // namespace

int main() {
  // 300 fruit along a 6 m row; a camera 0.4 m wide moves 2 cm a frame, so most tracks are out of
  // view on every frame and only brought up to date when read.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.002);
  std::vector<Eigen::Vector3d> fruit;
  for (int i = 0; i < 300; ++i) fruit.emplace_back(6.0 * unit(rng), 0.4 * unit(rng), unit(rng));

  agrimot::Tracker3d tracker(agrimot::TrackerConfig::recommended());
  constexpr int readers = 4;
  for (int frame = 0; frame < 60; ++frame) {
    const double camera = 0.1 * frame;
    std::vector<agrimot::Detection3d> detections;
    for (const auto& p : fruit) {
      if (std::abs(p.x() - camera) > 0.2) continue;
      agrimot::Detection3d d;
      d.position = {p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)),
                    4e-6 * Eigen::Matrix3d::Identity()};
      detections.push_back(d);
    }
    tracker.step(detections, 0.1 * frame);

    // What one reader alone sees, from a copy made before anyone reads.
    const agrimot::Tracker3d alone = tracker;
    const double expected = checksum(alone.tracks());
    const std::size_t expected_count = alone.confirmed_count();
    const agrimot::TrackId last = alone.tracks().empty() ? 0 : alone.tracks().back().id();

    std::atomic<int> waiting{readers};
    std::vector<double> seen(readers, 0.0);
    std::vector<std::size_t> counts(readers, 0);
    std::vector<std::thread> threads;
    for (int r = 0; r < readers; ++r) {
      threads.emplace_back([&, r] {
        waiting.fetch_sub(1);
        while (waiting.load() > 0) {
        }
        if (r % 2 == 0) {
          seen[static_cast<std::size_t>(r)] = checksum(tracker.tracks());
        } else {
          // Every live id through find(), in an order of this thread's own, then the whole.
          std::vector<agrimot::Tracker3d::TrackType> found;
          for (agrimot::TrackId id = last; id >= 1; --id) {
            if (const auto* t = tracker.find(id)) found.push_back(*t);
          }
          std::vector<agrimot::Tracker3d::TrackType> in_order(found.rbegin(), found.rend());
          seen[static_cast<std::size_t>(r)] = checksum(in_order);
        }
        counts[static_cast<std::size_t>(r)] = tracker.confirmed_count();
      });
    }
    for (auto& t : threads) t.join();
    for (int r = 0; r < readers; ++r) {
      expect(seen[static_cast<std::size_t>(r)] == expected, "a reader saw another world model",
             frame);
      expect(counts[static_cast<std::size_t>(r)] == expected_count,
             "a reader saw another confirmed count", frame);
    }
  }
  expect(tracker.tracks().size() > 200, "the scene did not build a large world model", 60);
  if (failures == 0)
    std::printf("concurrent readers: 60 frames, %d readers each, agreed\n", readers);
  return failures == 0 ? 0 : 1;
}
