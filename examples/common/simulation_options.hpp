#pragma once
// The simulated greenhouse's command-line options, shared by agrimot-sim and agrimot-experiment.

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <agrimot/sim/simulated_sequence.hpp>

namespace agrimot_tools {

/// --seed, --heights, --viewpoints and --detector of a simulated run.
struct SimulationOptions {
  std::uint64_t seed = 1;
  int heights = 10;
  int viewpoints = 10;
  std::string detector = "calibrated";

  /// Adds the options to `app` and returns them (for excludes()).
  std::vector<CLI::Option*> add_to(CLI::App& app) {
    return {
        app.add_option("--seed", seed, "Seed of the simulated greenhouse")->capture_default_str(),
        app.add_option("--heights", heights, "Height steps of the simulated camera path")
            ->check(CLI::Range(1, 10))
            ->capture_default_str(),
        app.add_option("--viewpoints", viewpoints, "Viewpoints per height step")
            ->check(CLI::Range(2, 100))
            ->capture_default_str(),
        app.add_option("--detector", detector, "Simulated detector")
            ->check(CLI::IsMember({"oracle", "calibrated"}))
            ->capture_default_str(),
    };
  }

  /// The simulation of plant `plant` (0-based) with these options.
  agrimot::sim::SimulationConfig config(int plant) const {
    agrimot::sim::SimulationConfig c;
    c.seed = seed;
    c.plant = plant;
    c.heights = heights;
    c.viewpoints = viewpoints;
    c.detector = detector == "oracle" ? agrimot::sim::DetectorMode::oracle
                                      : agrimot::sim::DetectorMode::calibrated;
    return c;
  }
};

}  // namespace agrimot_tools
