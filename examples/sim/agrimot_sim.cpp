// agrimot-sim: writes the simulated greenhouse as a dataset folder, one sequence folder per plant
// (docs/dataset-format.md), for agrimot-experiment --dataset or any other reader. The folder is
// written under a staging name and moved into place only when every plant is complete.
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include <agrimot/io/dataset.hpp>
#include <agrimot/sim/simulated_sequence.hpp>

#include "../common/simulation_options.hpp"

namespace {

namespace fs = std::filesystem;

struct Options {
  std::string out;
  int plants = 7;
  agrimot_tools::SimulationOptions sim;
};

void run(const Options& o) {
  const fs::path out(o.out);
  if (fs::exists(out)) throw agrimot::ParseError(o.out, 0, "already exists");
  const fs::path staging = o.out + ".partial";
  fs::remove_all(staging);
  try {
    for (int plant = 0; plant < o.plants; ++plant) {
      const agrimot::sim::SimulatedSequence sequence(o.sim.config(plant));
      agrimot::io::write_sequence_folder((staging / sequence.sequence().name).string(), sequence);
      std::cerr << "agrimot-sim: plant " << plant + 1 << "/" << o.plants << " written\n";
    }
    fs::rename(staging, out);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
    throw;
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"agrimot-sim: writes the simulated greenhouse as a dataset folder"};
  app.add_option("--out", o.out, "Dataset folder to create")->required();
  app.add_option("--plants", o.plants, "Plants")->check(CLI::PositiveNumber)->capture_default_str();
  o.sim.add_to(app);
  CLI11_PARSE(app, argc, argv);
  try {
    run(o);
  } catch (const agrimot::Error& e) {
    std::cerr << "agrimot-sim: " << e.what() << "\n";
    return 2;
  } catch (const fs::filesystem_error& e) {
    std::cerr << "agrimot-sim: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
