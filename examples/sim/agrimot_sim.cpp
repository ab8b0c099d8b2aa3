// agrimot-sim: writes the simulated greenhouse as a dataset folder, one sequence folder per plant
// (docs/dataset-format.md), for agrimot-experiment --dataset or any other reader. The folder is
// written under a staging name and moved into place only when every plant is complete
// (docs/robustness.md).
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include <agrimot/io/dataset.hpp>
#include <agrimot/sim/simulated_sequence.hpp>

#include "../common/pending_outputs.hpp"
#include "../common/simulation_options.hpp"
#include "../common/staging_folder.hpp"
#include "../common/tool_main.hpp"

namespace {

namespace fs = std::filesystem;

struct Options {
  std::string out;
  int plants = 7;
  agrimot_tools::SimulationOptions sim;
};

void run(const Options& o) {
  const fs::path out(o.out);
  if (fs::exists(fs::symlink_status(out))) throw agrimot::ParseError(o.out, 0, "already exists");
  agrimot_tools::StagingFolder staging(out);
  for (int plant = 0; plant < o.plants; ++plant) {
    const agrimot::sim::SimulatedSequence sequence(o.sim.config(plant));
    {
      const auto lock = agrimot_tools::PendingOutputs::instance().hold();
      agrimot::io::write_sequence_folder((staging.path() / sequence.sequence().name).string(),
                                         sequence);
    }
    std::cerr << "agrimot-sim: plant " << plant + 1 << "/" << o.plants << " written\n";
  }
  staging.commit(agrimot_tools::StagingFolder::Existing::refuse);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"agrimot-sim: writes the simulated greenhouse as a dataset folder"};
  app.add_option("--out", o.out, "Dataset folder to create")->required();
  app.add_option("--plants", o.plants, "Plants")->check(CLI::PositiveNumber)->capture_default_str();
  o.sim.add_to(app);
  return agrimot_tools::tool_main("agrimot-sim", app, argc, argv, [&] {
    run(o);
    return 0;
  });
}
