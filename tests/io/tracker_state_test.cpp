// A tracker's state saved to a file and loaded back: a tracker restored mid-sequence gives the
// world model of one that never stopped, to the last bit; a file cut short or corrupted anywhere,
// of another model, or of a state no tracker can be in is a ParseError naming it; a failed write
// leaves the previous file.
#include <sys/resource.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../same_bits.hpp"
#include "../same_world.hpp"
#include "../tool_runner.hpp"
#include "agrimot/io/tracker_state_json.hpp"
#include "agrimot/sim/camera_path.hpp"
#include "agrimot/sim/greenhouse.hpp"

namespace tracker_state_test {

using agrimot::FrameResult;

using agrimot::test::require_same_result;
using agrimot::test::require_same_tracks;
using agrimot::test::same_bits;

/// One frame of a simulated recording: its stamp and detections.
template <class Scalar>
struct SimFrame {
  Scalar stamp;
  std::vector<agrimot::Detection<Scalar>> detections;
};

/// The detections of the paper's camera path (10 heights x 10 viewpoints) around the plant of
/// interest of a simulated greenhouse (agrimot::sim, seed 3). With `whole_scene`, every fruit of
/// the scene, the neighbours' and the next row's included (a few hundred), within 1.2 m of the
/// camera and 55 degrees of its optical axis; else the plant's own fruit within 0.75 m and 40
/// degrees (a few dozen). Seen with 5 mm noise across and 10 mm along the view ray (the
/// covariance in the robot frame), missed one time in ten, two classes (by fruit id), and now
/// and then a false detection near the plant. Positions are drawn, not rendered: what matters
/// here is a long, realistic frame sequence.
template <class Scalar>
std::vector<SimFrame<Scalar>> simulated_plant(bool whole_scene) {
  const agrimot::sim::GreenhouseConfig greenhouse_config;
  const agrimot::sim::Greenhouse greenhouse =
      agrimot::sim::make_greenhouse(3, 2, greenhouse_config);
  agrimot::sim::CameraPathConfig path;
  path.stem = {0.0, greenhouse_config.row_y};
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<SimFrame<Scalar>> frames;
  for (const agrimot::SequenceFrame& f : agrimot::sim::camera_path(path)) {
    SimFrame<Scalar> out{static_cast<Scalar>(f.stamp), {}};
    const Eigen::Vector3d camera = f.T_rob_cam.translation();
    const Eigen::Matrix3d R = f.T_rob_cam.rotation();
    const Eigen::Vector3d axis = R.col(2);
    Eigen::Matrix3d cov = R * Eigen::Vector3d(25e-6, 25e-6, 100e-6).asDiagonal() * R.transpose();
    cov = 0.5 * (cov + cov.transpose()).eval();
    const auto add = [&](const Eigen::Vector3d& p, int label) {
      const Eigen::Vector3d sample =
          p + R * Eigen::Vector3d(0.005 * noise(rng), 0.005 * noise(rng), 0.01 * noise(rng));
      agrimot::Detection<Scalar> d;
      d.position.mean = sample.cast<Scalar>();
      d.position.cov = cov.cast<Scalar>();
      d.label = label;
      d.box = {static_cast<Scalar>(400 * unit(rng)), static_cast<Scalar>(300 * unit(rng)),
               Scalar(40), Scalar(38)};
      d.score = static_cast<Scalar>(0.5 + 0.5 * unit(rng));
      out.detections.push_back(d);
    };
    const std::size_t fruits =
        whole_scene ? greenhouse.scene.fruits.size() : greenhouse.interest_fruits;
    const double range = whole_scene ? 1.2 : 0.75;
    const double least_cos = std::cos((whole_scene ? 55.0 : 40.0) / 180.0 * 3.14159265358979);
    for (std::size_t i = 0; i < fruits; ++i) {
      const agrimot::sim::Fruit& fruit = greenhouse.scene.fruits[i];
      const Eigen::Vector3d d = fruit.center - camera;
      if (d.norm() > range || d.normalized().dot(axis) < least_cos) continue;
      if (unit(rng) < 0.1) continue;
      add(fruit.center, fruit.id % 2);
    }
    if (unit(rng) < 0.3) {
      add(camera + 0.5 * axis + 0.1 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng)), 0);
    }
    frames.push_back(std::move(out));
  }
  return frames;
}

/// Runs `config` over the simulated plant without a stop, saving its state to a file after frames
/// 1, 2, 17, 50 and 99 (reading the state, like reading the tracks, changes nothing), then from
/// each file loaded into a fresh tracker: every FrameResult and the world model after every
/// remaining frame must be the uninterrupted run's.
template <class TrackerType>
void check_restart(const agrimot::TrackerConfig& config, bool whole_scene,
                   std::size_t least_tracks) {
  using Scalar = typename TrackerType::Scalar;
  const std::vector<SimFrame<Scalar>> frames = simulated_plant<Scalar>(whole_scene);
  REQUIRE(frames.size() == 100);
  const std::vector<std::size_t> stops = {1, 33, 99};  // after the births, mid-run, at the end
  const agrimot::test::ScratchDir dir("tracker_state");
  const auto file = [&](std::size_t stop) {
    return (dir / ("state_" + std::to_string(stop) + ".json")).string();
  };
  std::vector<FrameResult> results;
  std::vector<std::vector<typename TrackerType::TrackType>> worlds;
  std::size_t most_tracks = 0;
  {
    TrackerType uninterrupted(config);
    for (const auto& f : frames) {
      results.push_back(uninterrupted.step(f.detections, f.stamp));
      worlds.push_back(uninterrupted.tracks());
      most_tracks = std::max(most_tracks, worlds.back().size());
      if (std::find(stops.begin(), stops.end(), results.size()) != stops.end()) {
        agrimot::io::save_tracker_state(file(results.size()), uninterrupted);
      }
    }
  }
  REQUIRE(most_tracks >= least_tracks);

  for (const std::size_t stop : stops) {
    INFO("stopped after frame " << stop);
    TrackerType resumed = agrimot::io::load_tracker_state<TrackerType>(file(stop));
    REQUIRE(resumed.frame() == static_cast<std::int64_t>(stop));
    require_same_tracks(resumed.tracks(), worlds[stop - 1]);
    for (std::size_t k = stop; k < frames.size(); ++k) {
      INFO("frame " << k + 1);
      const FrameResult r = resumed.step(frames[k].detections, frames[k].stamp);
      require_same_result(r, results[k]);
      require_same_tracks(resumed.tracks(), worlds[k]);
    }
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

/// Recomputes the checksum of an edited state text, as a tool that edits it deliberately would.
std::string reseal(std::string text) {
  const std::string key = "\"checksum\": \"fnv1a64:";
  const std::size_t at = text.rfind(key);
  const std::uint64_t sum = agrimot::io::detail::fnv1a64(text.data(), at);
  text.replace(at + key.size(), 16, agrimot::io::detail::hex64(sum));
  return text;
}

/// A small world model after five frames: ids 1 (seen on every frame), 2 (confirmed, missed frames
/// 3 and 5), 3 (confirmed on frame 5) and 4 (born on frame 5, tentative).
agrimot::Tracker3d small_tracker() {
  agrimot::TrackerConfig config = agrimot::TrackerConfig::recommended();
  config.max_misses = 3;
  config.max_pairs_per_frame = 12345;
  agrimot::Tracker3d tracker(config);
  const auto at = [](double x, double var, int label) {
    agrimot::Detection3d d;
    d.position.mean << x, 0.1, 0.5;
    d.position.cov = var * Eigen::Matrix3d::Identity();
    d.position.cov(0, 1) = d.position.cov(1, 0) = var / 3;
    d.label = label;
    d.box = {12.5, 7, 30, 31};
    d.score = 0.8125;
    return d;
  };
  tracker.step({at(0, 1e-4, 0), at(0.2, 2e-4, 1)}, 0.0);
  tracker.step({at(0.001, 1e-4, 0), at(0.201, 2e-4, 1)}, 0.5);
  tracker.step({at(0.002, 1e-4, 0)}, 1.0);
  tracker.step({at(0.0015, 1e-4, 0), at(0.199, 2e-4, 1), at(-0.4, 1e-4, 0)}, 1.5);
  tracker.step({at(0.001, 1e-4, 0), at(-0.401, 1e-4, 0), at(0.6, 1e-4, 0)}, 2.0);
  return tracker;
}

template <class Action>
void require_parse_error_naming(const std::string& file, const std::string& part, Action&& act) {
  try {
    act();
    FAIL("no ParseError");
  } catch (const agrimot::ParseError& e) {
    REQUIRE(e.file() == file);
    REQUIRE_THAT(e.what(), Catch::Matchers::Contains(part));
  }
}

TEST_CASE("FNV-1a 64 gives the published test vectors", "[io][tracker_state]") {
  using agrimot::io::detail::fnv1a64;
  CHECK(fnv1a64("", 0) == 0xcbf29ce484222325ULL);
  CHECK(fnv1a64("a", 1) == 0xaf63dc4c8601ec8cULL);
  CHECK(fnv1a64("foobar", 6) == 0x85944171f73967e8ULL);
}

TEST_CASE("A Tracker3d restored mid-sequence goes on as if it never stopped",
          "[io][tracker_state]") {
  // The recommended preset over the whole scene: a few hundred tracks (the spatial index's
  // grid), recovery pass and covariance floor; and the paper's over one plant, with max_misses
  // for expiry.
  check_restart<agrimot::Tracker3d>(agrimot::TrackerConfig::recommended(), true, 200);
  agrimot::TrackerConfig paper = agrimot::TrackerConfig::paper();
  paper.max_misses = 5;
  paper.n_init = 2;
  check_restart<agrimot::Tracker3d>(paper, false, 20);
}

TEST_CASE("A TrackerCv3d restored mid-sequence goes on as if it never stopped",
          "[io][tracker_state]") {
  // A model predicted on every frame costs every track against every detection: one plant.
  // (The float trackers share this code; their state round trip is in tests/track.)
  agrimot::TrackerConfig cv = agrimot::TrackerConfig::recommended();
  cv.process_noise = 1e-6;
  cv.max_misses = 10;
  check_restart<agrimot::TrackerCv3d>(cv, false, 30);
}

TEST_CASE("A tracker state file reads back bit for bit", "[io][tracker_state]") {
  const agrimot::test::ScratchDir dir("tracker_state");
  const std::string file = (dir / "state.json").string();
  const agrimot::Tracker3d tracker = small_tracker();
  agrimot::io::save_tracker_state(file, tracker);
  const auto a = tracker.state();
  const auto b = agrimot::io::read_tracker_state<agrimot::ConstantPosition<double, 3>>(file);
  REQUIRE(b.frame == 5);
  REQUIRE(b.next_id == 5);
  REQUIRE(same_bits(b.last_stamp, 2.0));
  REQUIRE(b.config.max_misses == 3);
  REQUIRE(b.config.max_pairs_per_frame == 12345);
  REQUIRE(same_bits(b.config.gate, a.config.gate));
  REQUIRE(same_bits(b.model.q, 1e-7));
  REQUIRE(b.tracks.size() == 4);
  for (std::size_t i = 0; i < a.tracks.size(); ++i) {
    REQUIRE(b.tracks[i].id == a.tracks[i].id);
    REQUIRE(b.tracks[i].status == a.tracks[i].status);
    REQUIRE(same_bits(b.tracks[i].state.mean, a.tracks[i].state.mean));
    REQUIRE(same_bits(b.tracks[i].state.cov, a.tracks[i].state.cov));
    REQUIRE(b.tracks[i].birth_frame == a.tracks[i].birth_frame);
    REQUIRE(b.tracks[i].last_frame == a.tracks[i].last_frame);
    REQUIRE(b.tracks[i].hits == a.tracks[i].hits);
    REQUIRE(b.tracks[i].run == a.tracks[i].run);
    REQUIRE(same_bits(b.tracks[i].score, 0.8125));
  }
  REQUIRE(b.tracks[0].hits == 5);
  REQUIRE(b.tracks[1].id == 2);
  REQUIRE(b.tracks[1].hits == 3);
  REQUIRE(b.tracks[1].run == 1);
  REQUIRE(b.tracks[1].last_frame == 4);
  REQUIRE(b.tracks[2].status == agrimot::TrackStatus::confirmed);
  REQUIRE(b.tracks[2].run == 2);
  REQUIRE(b.tracks[3].id == 4);
  REQUIRE(b.tracks[3].status == agrimot::TrackStatus::tentative);
}

TEST_CASE("A state file cut short or with a byte changed: ParseError", "[io][tracker_state]") {
  const agrimot::test::ScratchDir dir("tracker_state");
  const std::string file = (dir / "state.json").string();
  agrimot::io::save_tracker_state(file, small_tracker());
  const std::string text = read_file(file);
  REQUIRE(text.size() > 1000);
  const std::string broken = (dir / "broken.json").string();
  const auto load = [&] { agrimot::io::load_tracker_state<agrimot::Tracker3d>(broken); };
  // Every third length, and one bit of every third byte (the bit goes round with the position, so
  // each of the eight is flipped): every length and byte took seven seconds in the sanitized
  // build, for no other kind of damage.
  for (std::size_t n = 0; n < text.size(); n += 3) {
    INFO("cut to " << n << " bytes");
    write_file(broken, text.substr(0, n));
    require_parse_error_naming(broken, "", load);
  }
  for (std::size_t i = 1; i < text.size(); i += 3) {
    // One bit of the byte, the bit going round with the position.
    const int bit = 1 << (i % 8);
    INFO("byte " << i << " xor " << bit);
    std::string flipped = text;
    flipped[i] = static_cast<char>(static_cast<unsigned char>(flipped[i]) ^ bit);
    write_file(broken, flipped);
    require_parse_error_naming(broken, "", load);
  }
  // The untouched file still loads.
  write_file(broken, text);
  REQUIRE(agrimot::io::load_tracker_state<agrimot::Tracker3d>(broken).frame() == 5);
  require_parse_error_naming((dir / "missing.json").string(), "cannot open", [&] {
    agrimot::io::read_tracker_state<agrimot::ConstantPosition<double, 3>>(
        (dir / "missing.json").string());
  });
}

TEST_CASE("A state kept as text reads back as the file does", "[io][tracker_state]") {
  using Model = agrimot::ConstantPosition<double, 3>;
  const agrimot::Tracker3d tracker = small_tracker();
  const std::string text = agrimot::io::tracker_state_file_text(tracker.state());
  const agrimot::Tracker3d restored(agrimot::io::tracker_state_from_text<Model>(text, "pickle"));
  agrimot::test::require_same_world(restored, tracker);
  // The checksum, the model and the state's consistency are checked as for a file, and the name
  // given stands for the file in the error.
  std::string flipped = text;
  flipped[text.size() / 2] = static_cast<char>(flipped[text.size() / 2] ^ 1);
  require_parse_error_naming(
      "pickle", "", [&] { agrimot::io::tracker_state_from_text<Model>(flipped, "pickle"); });
  require_parse_error_naming("pickle", "", [&] {
    agrimot::io::tracker_state_from_text<agrimot::ConstantVelocity<double, 3>>(text, "pickle");
  });
}

TEST_CASE("A state file of another model or scalar is rejected", "[io][tracker_state]") {
  const agrimot::test::ScratchDir dir("tracker_state");
  const std::string file = (dir / "state.json").string();
  agrimot::io::save_tracker_state(file, small_tracker());
  require_parse_error_naming(file, "constant_position (double, state_dim 3)",
                             [&] { agrimot::io::load_tracker_state<agrimot::TrackerCv3d>(file); });
  require_parse_error_naming(file, "constant_position (float, state_dim 3)",
                             [&] { agrimot::io::load_tracker_state<agrimot::Tracker3f>(file); });
  agrimot::io::save_tracker_state(file, agrimot::TrackerCv3d());
  require_parse_error_naming(file, "constant_velocity (double, state_dim 6)",
                             [&] { agrimot::io::load_tracker_state<agrimot::Tracker3d>(file); });
  // A fresh tracker's state loads into a fresh tracker.
  REQUIRE(agrimot::io::load_tracker_state<agrimot::TrackerCv3d>(file).frame() == 0);
}

TEST_CASE("A state file with a good checksum but a bad state: ParseError", "[io][tracker_state]") {
  const agrimot::test::ScratchDir dir("tracker_state");
  const std::string file = (dir / "state.json").string();
  agrimot::io::save_tracker_state(file, small_tracker());
  const std::string text = read_file(file);
  const auto edited = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    std::string out = text;
    out.replace(at, from.size(), to);
    return reseal(out);
  };
  const std::string bad = (dir / "bad.json").string();
  const auto check = [&](const std::string& from, const std::string& to, const std::string& why) {
    INFO(from << " -> " << to);
    write_file(bad, edited(from, to));
    require_parse_error_naming(bad, why,
                               [&] { agrimot::io::load_tracker_state<agrimot::Tracker3d>(bad); });
  };
  check("\"version\": 1", "\"version\": 2", "version: is 2");
  check("\"format\": \"agrimot-tracker-state\"", "\"format\": \"agrimot-tracker\"", "format");
  check("{\"id\":2,", "{\"id\":1,", "ids must be positive and increasing");
  check("\"next_id\": 5", "\"next_id\": 4", "below next_id");
  check("\"frame\": 5", "\"frame\": 2", "last_frame <= frame");
  check("\"hits\":5", "\"hits\":6", "hits <= last_frame - birth_frame + 1");
  check("\"status\":\"tentative\"", "\"status\":\"lost\"", "tracks[3].status");
  check("\"status\":\"confirmed\",\"label\":1", "\"status\":\"tentative\",\"label\":1",
        "tentative track");
  check("\"gate\":", "\"gate\":-", "gate must be finite and > 0");
  check("\"q\":1e-07", "\"q\":-1e-07", "ConstantPosition");
  check("\"max_misses\":3", "\"max_misses\":0", "missed more than max_misses");
  check("\"cov\":[", "\"cov\":[7,", "tracks[0].cov");
  // And the reseal itself is right: the untouched text resealed still loads.
  write_file(bad, reseal(text));
  REQUIRE(agrimot::io::load_tracker_state<agrimot::Tracker3d>(bad).frame() == 5);
}

TEST_CASE("A state write that fails leaves the previous file whole", "[io][tracker_state]") {
  const agrimot::test::ScratchDir dir("tracker_state");
  const std::string file = (dir / "state.json").string();
  agrimot::io::save_tracker_state(file, agrimot::Tracker3d());
  const std::string previous = read_file(file);
  // Files may grow only a little past the previous one: the write of a larger state fails part
  // way (EFBIG).
  rlimit old_limit{};
  REQUIRE(::getrlimit(RLIMIT_FSIZE, &old_limit) == 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old_limit;
  small.rlim_cur = previous.size() + 64;
  REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
  bool failed = false;
  try {
    agrimot::io::save_tracker_state(file, small_tracker());
  } catch (const agrimot::Error& e) {
    failed = true;
    INFO(e.what());
    CHECK_THAT(e.what(), Catch::Matchers::Contains(file));
  }
  REQUIRE(::setrlimit(RLIMIT_FSIZE, &old_limit) == 0);
  std::signal(SIGXFSZ, old_handler);
  REQUIRE(failed);
  REQUIRE(read_file(file) == previous);
  REQUIRE(agrimot::io::load_tracker_state<agrimot::Tracker3d>(file).frame() == 0);
  // Nothing else is left in the folder: the temporary file was removed.
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  REQUIRE(entries == 1);
  // And with the limit lifted the new state replaces the old one.
  agrimot::io::save_tracker_state(file, small_tracker());
  REQUIRE(agrimot::io::load_tracker_state<agrimot::Tracker3d>(file).frame() == 5);
}

}  // namespace tracker_state_test
