// A tracker in steady use allocates nothing per frame: this executable replaces the global
// operator new with one that counts. A camera circles a plant again and again, seeing the same
// frames on each turn; once the world model is steady, 100 more frames through
// step(detections, stamp, FrameResult&) allocate nothing, with both presets and both gate
// policies, at the paper's scale and with the spatial index's grid in use.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include <agrimot/track/tracker.hpp>

#include "test_detections.hpp"

namespace {

std::atomic<long> allocations{0};

void* counted_allocation(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) { return counted_allocation(size); }
void* operator new[](std::size_t size) { return counted_allocation(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

/// One turn of a camera around a plant of `fruit` static fruit in a 0.4 x 0.4 x 1.5 m volume: 60
/// frames, each seeing the third of the fruit facing the camera (90 % detected, 5 mm noise) and
/// one false positive.
std::vector<std::vector<agrimot::Detection3d>> one_turn(int fruit) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::vector<Eigen::Vector3d> where;
  // One draw per statement: the order in which a call's arguments are evaluated is unspecified
  // (g++ and clang++ differ), and the scene must be the same whatever the compiler.
  const auto draw_point = [&] {
    const double x = 0.4 * unit(rng);
    const double y = 0.4 * unit(rng);
    const double z = 1.5 * unit(rng);
    return Eigen::Vector3d(x, y, z);
  };
  for (int i = 0; i < fruit; ++i) where.push_back(draw_point());
  std::vector<std::vector<agrimot::Detection3d>> frames;
  for (int f = 0; f < 60; ++f) {
    std::vector<agrimot::Detection3d> detections;
    for (int i = 0; i < fruit; ++i) {
      if ((i + f / 20) % 3 != 0 || unit(rng) < 0.1) continue;
      Eigen::Vector3d p = where[static_cast<std::size_t>(i)];
      for (int axis = 0; axis < 3; ++axis) p[axis] += noise(rng);
      detections.push_back(agrimot::test::detection_at(p.x(), p.y(), p.z(), 2.5e-5));
    }
    const Eigen::Vector3d false_positive = draw_point();
    detections.push_back(agrimot::test::detection_at(false_positive.x(), false_positive.y(),
                                                     false_positive.z(), 2.5e-5));
    frames.push_back(detections);
  }
  return frames;
}

/// Allocations during 100 frames after 40 turns (the world model is steady by then under every
/// configuration tested here).
long allocations_in_steady_state(const agrimot::TrackerConfig& config, int fruit) {
  const auto turn = one_turn(fruit);
  agrimot::Tracker3d tracker(config);
  agrimot::FrameResult result;
  int frame = 0;
  const auto step = [&] {
    tracker.step(turn[static_cast<std::size_t>(frame) % turn.size()], 0.1 * frame, result);
    ++frame;
  };
  while (frame < 40 * static_cast<int>(turn.size())) step();
  const std::size_t tracks = tracker.tracks().size();
  const long before = allocations.load();
  for (int k = 0; k < 100; ++k) step();
  const long allocated = allocations.load() - before;
  // The claim is about a steady world model: a track born in the measured frames may grow the
  // per-track storage, as it must.
  REQUIRE(tracker.tracks().size() == tracks);
  return allocated;
}

}  // namespace

TEST_CASE("the counting operator new sees the allocations of a vector") {
  const long before = allocations.load();
  std::vector<int> v(1000);
  CHECK(allocations.load() - before == 1);
}

TEST_CASE("steps at paper scale allocate nothing once the world model is steady") {
  for (auto policy : {agrimot::GatePolicy::forbid, agrimot::GatePolicy::unassigned_cost}) {
    for (const auto& preset :
         {agrimot::TrackerConfig::paper(), agrimot::TrackerConfig::recommended()}) {
      auto config = preset;
      config.gate_policy = policy;
      CAPTURE(static_cast<int>(policy), static_cast<int>(config.cost));
      CHECK(allocations_in_steady_state(config, 40) == 0);
      // 300 fruit: the spatial index's grid is in use.
      CHECK(allocations_in_steady_state(config, 300) == 0);
    }
  }
}
