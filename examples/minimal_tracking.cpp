// Two tomatoes seen over three frames by a moving camera: the world model ends with two
// confirmed fruits, each fused from its detections.
#include <agrimot/agrimot.hpp>

#include <cstdio>
#include <vector>

int main() {
  const Eigen::Matrix3d R = 1e-4 * Eigen::Matrix3d::Identity();  // (1 cm)² per axis
  auto tomato = [&](double x, double y, double z) {
    agrimot::Detection3d d;
    d.position = agrimot::Gaussian3d{Eigen::Vector3d(x, y, z), R};
    d.box = {100, 120, 40, 40};
    d.score = 0.9;
    return d;
  };

  agrimot::Tracker3d tracker(agrimot::TrackerConfig::recommended());
  const std::vector<std::vector<agrimot::Detection3d>> frames = {
      {tomato(0.02, 0.60, 1.10), tomato(-0.05, 0.62, 1.18)},
      {tomato(0.03, 0.61, 1.11), tomato(-0.05, 0.61, 1.17)},
      {tomato(0.02, 0.60, 1.10)},  // the second fruit is hidden behind a leaf
  };
  double stamp = 0.0;
  for (const auto& detections : frames) tracker.step(detections, stamp += 0.5);

  for (const auto& t : tracker.tracks()) {
    const Eigen::Vector3d p = t.position().mean;
    std::printf("track %llu %s at (%.3f, %.3f, %.3f) m, %d hits\n",
                static_cast<unsigned long long>(t.id()), t.confirmed() ? "confirmed" : "tentative",
                p.x(), p.y(), p.z(), t.hits());
  }
  return tracker.confirmed_count() == 2 ? 0 : 1;
}
