// Soak test: a fixed scene of 40 fruit seen for many frames, each fruit missed one time in five,
// with clutter, under max_misses: the world model stays bounded, so the tracker's memory must
// stop growing after a warm-up. The CI version runs 10^4 frames; the [.soak] one 10^6,
// whose numbers are in docs/robustness.md ("Soak test").
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <random>
#include <vector>

#include <unistd.h>

#include <agrimot/track/tracker.hpp>

#include "test_detections.hpp"

namespace soak {

/// Resident memory of the process (bytes), from /proc/self/statm.
double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  double size = 0;
  double resident = 0;
  statm >> size >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

/// What is measured at a checkpoint.
struct Sample {
  std::int64_t frame;
  std::size_t tracks;
  double index_bytes;  ///< index_bytes_per_track() x tracks
  double resident;
};

/// Runs `frames` frames and returns a sample every `every` frames.
std::vector<Sample> run(std::int64_t frames, std::int64_t every, bool print) {
  std::mt19937_64 rng(1000000);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.002);
  std::vector<Eigen::Vector3d> fruit;
  for (int i = 0; i < 40; ++i) fruit.emplace_back(unit(rng), 0.4 * unit(rng), 0.5 + unit(rng));
  agrimot::TrackerConfig config = agrimot::TrackerConfig::recommended();
  config.max_misses = 10;
  agrimot::Tracker3d tracker(config);
  std::vector<agrimot::Detection3d> detections;
  agrimot::FrameResult result;
  std::vector<Sample> samples;
  for (std::int64_t f = 1; f <= frames; ++f) {
    detections.clear();
    for (const Eigen::Vector3d& p : fruit) {
      if (unit(rng) < 0.2) continue;  // missed
      detections.push_back(agrimot::test::detection_at(p.x() + noise(rng), p.y() + noise(rng),
                                                       p.z() + noise(rng), 4e-6));
    }
    for (int k = static_cast<int>(4 * unit(rng)); k > 0; --k) {  // clutter anywhere in the scene
      detections.push_back(
          agrimot::test::detection_at(unit(rng), 0.4 * unit(rng), 0.5 + unit(rng), 4e-6));
    }
    tracker.step(detections, 0.1 * static_cast<double>(f), result);
    if (f % every == 0) {
      const std::size_t tracks = tracker.tracks().size();
      samples.push_back({f, tracks, tracker.index_bytes_per_track() * static_cast<double>(tracks),
                         resident_bytes()});
      if (print) {
        std::cout << "frame " << f << ": " << tracks << " tracks, index "
                  << samples.back().index_bytes << " B, resident "
                  << samples.back().resident / 1048576 << " MiB\n";
      }
    }
  }
  return samples;
}

/// The largest value of `field` over samples [begin, end).
template <class Field>
double largest(const std::vector<Sample>& s, std::size_t begin, std::size_t end, Field field) {
  double m = 0;
  for (std::size_t k = begin; k < end; ++k) m = std::max(m, static_cast<double>(field(s[k])));
  return m;
}

/// After a warm-up of the first fifth, the second half of the run holds no more tracks, index
/// bytes or resident memory than the second fifth did.
void check_flat(const std::vector<Sample>& s) {
  const std::size_t n = s.size();
  REQUIRE(n >= 10);
  const auto tracks = [](const Sample& x) { return x.tracks; };
  const auto index = [](const Sample& x) { return x.index_bytes; };
  const auto resident = [](const Sample& x) { return x.resident; };
  INFO("tracks " << largest(s, n / 5, 2 * n / 5, tracks) << " then " << largest(s, n / 2, n, tracks)
                 << "; index bytes " << largest(s, n / 5, 2 * n / 5, index) << " then "
                 << largest(s, n / 2, n, index) << "; resident "
                 << largest(s, n / 5, 2 * n / 5, resident) << " then "
                 << largest(s, n / 2, n, resident));
  // The world model: the 40 fruit and the clutter of the last max_misses frames at most.
  CHECK(largest(s, 0, n, tracks) <= 40 + 11 * 3);
  // The index is sized by its largest world model, which warm-up has seen: at most a tenth more
  // (a rare burst of clutter) later.
  CHECK(largest(s, n / 2, n, index) <= 1.1 * largest(s, n / 5, 2 * n / 5, index));
  // Pages are touched once: at most 1 MiB more (what the test's own output may take).
  CHECK(largest(s, n / 2, n, resident) <= largest(s, n / 5, 2 * n / 5, resident) + 1048576);
}

}  // namespace soak

TEST_CASE("soak: 10^4 frames of a bounded scene keep the tracker's memory flat", "[track][soak]") {
  soak::check_flat(soak::run(10000, 250, false));
}

// About a minute: run once with the tag [.soak]; prints the checkpoints.
TEST_CASE("soak: 10^6 frames of a bounded scene keep the tracker's memory flat", "[.soak]") {
  soak::check_flat(soak::run(1000000, 50000, true));
}
