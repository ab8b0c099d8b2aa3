// Prints sphere fits and lifted detections in full precision, so that two builds can be compared
// fit by fit (compare_fit_dumps.py; docs/performance.md):
//   agrimot_fit_dump caps [MAX_ITERATIONS]  the benchmarks' 400 caps (caps.hpp), both presets:
//                                           set, preset, cap, status, iterations, centre, radius
//   agrimot_fit_dump lift                   every fifth frame of the default greenhouse's plant 1,
//                                           both presets: frame, detection, status, position
// MAX_ITERATIONS replaces both presets' SphereFitOptions::max_iterations.

#include <agrimot/perception/lift.hpp>
#include <agrimot/sim/simulated_sequence.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "caps.hpp"

namespace {

using agrimot::LiftConfig;

LiftConfig preset(int p) { return p == 0 ? LiftConfig::paper() : LiftConfig::recommended(); }

void print_caps(int max_iterations) {
  for (const long points : {2000L, 500L}) {
    for (int p = 0; p < 2; ++p) {
      agrimot::SphereFitOptions o = preset(p).fit;
      if (max_iterations >= 0) o.max_iterations = max_iterations;
      const std::vector<agrimot::bench::Cap>& caps = agrimot::bench::benchmark_caps(points);
      for (std::size_t k = 0; k < caps.size(); ++k) {
        const agrimot::SphereFit f = agrimot::fit_sphere(caps[k].points, o);
        std::printf("caps%ld %d %zu %d %d %.17g %.17g %.17g %.17g\n", points, p, k,
                    static_cast<int>(f.status), f.iterations, f.center.x(), f.center.y(),
                    f.center.z(), f.radius);
      }
    }
  }
}

void print_lift() {
  const agrimot::sim::SimulatedSequence seq{agrimot::sim::SimulationConfig{}};
  for (int p = 0; p < 2; ++p) {
    for (std::size_t k = 0; k < seq.sequence().frames.size(); k += 5) {
      const agrimot::FrameRecord frame = seq.frame(k);
      const agrimot::LiftResult r = agrimot::lift(frame.detections, frame.cloud,
                                                  seq.sequence().frames[k].T_rob_cam, preset(p));
      std::vector<const agrimot::Detection3d*> kept(r.status.size(), nullptr);
      for (std::size_t i = 0; i < r.detections.size(); ++i)
        kept[r.input_index[i]] = &r.detections[i];
      for (std::size_t j = 0; j < r.status.size(); ++j) {
        const Eigen::Vector3d x = kept[j] ? kept[j]->position.mean : Eigen::Vector3d::Zero();
        std::printf("lift %d %zu.%zu %d 0 %.17g %.17g %.17g %.17g\n", p, k, j,
                    static_cast<int>(r.status[j]), x.x(), x.y(), x.z(),
                    kept[j] ? kept[j]->radius : 0.0);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "caps" && argc <= 3) {
    print_caps(argc == 3 ? std::atoi(argv[2]) : -1);
    return 0;
  }
  if (mode == "lift" && argc == 2) {
    print_lift();
    return 0;
  }
  std::fprintf(stderr, "usage: agrimot_fit_dump caps [MAX_ITERATIONS] | agrimot_fit_dump lift\n");
  return 2;
}
