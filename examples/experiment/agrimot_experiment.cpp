// agrimot-experiment: the paper's experiment end to end (§2.5, Tables 1-3, Figures 7-8) on the
// simulated greenhouse or on a dataset folder. Every plant is read and tracked before anything is
// written; the results and figures go to a staging folder that replaces --out in one rename only
// when it is complete (docs/robustness.md).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include <agrimot/io/dataset.hpp>
#include <agrimot/sim/simulated_sequence.hpp>
#include "experiment_report.hpp"
#include "run_plants.hpp"

#include "../common/pending_outputs.hpp"
#include "../common/simulation_options.hpp"
#include "../common/staging_folder.hpp"
#include "../common/tool_main.hpp"
#include "plant_files.hpp"
#include "results_json.hpp"
#include "results_markdown.hpp"
#include "run_program.hpp"

namespace {

namespace fs = std::filesystem;
using agrimot_experiment::DataSettings;

struct Options {
  std::string dataset;
  std::string out = "agrimot-results";
  std::optional<int> plants;
  agrimot_tools::SimulationOptions sim;
  unsigned threads = 0;
  bool figures = true;
};

/// Progress on stderr: frames done over all plants, and plants finished.
class Progress {
 public:
  Progress(std::size_t plants, std::size_t frames_per_plant)
      : plants_(plants), total_(plants * frames_per_plant), tty_(::isatty(STDERR_FILENO) != 0) {}

  void frame(std::size_t done, std::size_t total) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++frames_;
    if (done == total) ++finished_;
    if (tty_) {
      std::cerr << "\ragrimot-experiment: plants " << finished_ << "/" << plants_ << ", frames "
                << frames_ << "/" << total_ << std::flush;
    } else if (done == total) {
      std::cerr << "agrimot-experiment: plants " << finished_ << "/" << plants_ << " done\n";
    }
  }
  void finish() const {
    if (tty_) std::cerr << "\n";
  }

 private:
  std::mutex mutex_;
  std::size_t plants_;
  std::size_t total_;
  bool tty_;
  std::size_t frames_ = 0;
  std::size_t finished_ = 0;
};

/// The plants to run: a source factory and their number.
struct Plants {
  std::size_t count = 0;
  std::size_t frames_per_plant = 0;
  agrimot::SourceFactory make;
};

Plants simulated_plants(const Options& o) {
  Plants p;
  p.count = static_cast<std::size_t>(o.plants.value_or(7));
  p.frames_per_plant =
      static_cast<std::size_t>(o.sim.heights) * static_cast<std::size_t>(o.sim.viewpoints);
  p.make = [o](std::size_t i) -> std::unique_ptr<agrimot::SequenceSource> {
    return std::make_unique<agrimot::sim::SimulatedSequence>(o.sim.config(static_cast<int>(i)));
  };
  return p;
}

Plants dataset_plants(const Options& o) {
  if (!fs::is_directory(o.dataset)) throw agrimot::ParseError(o.dataset, 0, "not a folder");
  try {
    (void)nlohmann::json(o.dataset).dump();  // results.json names the dataset
  } catch (const nlohmann::json::exception&) {
    throw agrimot::ParseError(o.dataset, 0, "the folder's path is not valid UTF-8");
  }
  std::vector<std::string> folders = agrimot::io::list_sequence_folders(o.dataset);
  if (folders.empty()) throw agrimot::ParseError(o.dataset, 0, "holds no sequence folder");
  if (o.plants) {
    if (static_cast<std::size_t>(*o.plants) > folders.size()) {
      throw agrimot::ParseError(o.dataset, 0,
                                "--plants " + std::to_string(*o.plants) + " but only " +
                                    std::to_string(folders.size()) + " sequence folders");
    }
    folders.resize(static_cast<std::size_t>(*o.plants));
  }
  // The plants' names name their output files: two alike would write over each other.
  std::map<std::string, std::string> folder_of_name;
  for (const std::string& folder : folders) {
    const std::string name = agrimot::io::SequenceFolder(folder).sequence().name;
    const auto [it, added] = folder_of_name.emplace(name, folder);
    if (!added) {
      throw agrimot::ParseError(folder, 0,
                                "sequence name '" + name + "' is also that of " + it->second);
    }
  }
  Plants p;
  p.count = folders.size();
  p.frames_per_plant = agrimot::io::SequenceFolder(folders.front()).sequence().frames.size();
  p.make = [folders](std::size_t i) -> std::unique_ptr<agrimot::SequenceSource> {
    return std::make_unique<agrimot::io::SequenceFolder>(folders[i]);
  };
  return p;
}

agrimot::ExperimentConfig experiment_config() {
  agrimot::ExperimentConfig c;
  c.voxel_size = 0.005;
  return c;
}

/// Checks that --out can be replaced: absent, empty, or an earlier results folder.
void check_out(const fs::path& out) {
  if (!fs::exists(out)) return;
  if (!fs::is_directory(out) || !(fs::is_empty(out) || fs::exists(out / "results.json"))) {
    throw agrimot::ParseError(out.string(), 0,
                              "exists and is not an agrimot-experiment results folder");
  }
}

void write_results(const fs::path& dir, const agrimot::ExperimentConfig& config,
                   const DataSettings& data, const std::vector<agrimot::PlantResult>& plants,
                   const agrimot::ExperimentReport& report) {
  for (std::size_t i = 0; i < plants.size(); ++i) {
    agrimot_experiment::write_plant_files(dir, config, plants[i], i == 0);
  }
  const std::string source =
      data.dataset.empty()
          ? "Simulated greenhouse: " + std::to_string(data.plants) + " plants, seed " +
                std::to_string(data.seed) + ", " + std::to_string(data.heights) +
                " height steps, detector " + data.detector + "."
          : "Dataset " + data.dataset + ": " + std::to_string(data.plants) + " plants.";
  agrimot_experiment::write_text(dir / "results.md",
                                 agrimot_experiment::results_markdown(config, report, source));
  agrimot_experiment::write_text(
      dir / "results.json", agrimot_experiment::results_json(config, data, report).dump(2) + "\n");
}

/// The plotting script: next to the executable, else in the source tree.
std::string plot_script() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = exe.parent_path() / "plot_results.py";
    if (fs::exists(beside)) return beside.string();
  }
  return AGRIMOT_PLOT_SCRIPT;
}

/// The first Python that has matplotlib: python3 on the PATH, else Debian's.
std::optional<std::string> python_with_matplotlib() {
  for (const char* python : {"python3", "/usr/bin/python3"}) {
    if (agrimot_experiment::run_program({python, "-c", "import matplotlib"}, true) == 0) {
      return std::string(python);
    }
  }
  return std::nullopt;
}

/// Draws the figures into `folder` (the staging folder: they are published with the results);
/// false when the script failed.
bool make_figures(const fs::path& folder, const fs::path& out) {
  const std::string script = plot_script();
  const std::optional<std::string> python = python_with_matplotlib();
  if (!python) {
    std::cerr << "agrimot-experiment: figures skipped: install python3-matplotlib (apt-get install "
                 "python3-matplotlib), then run: python3 "
              << script << " " << out.string() << "\n";
    return true;
  }
  if (agrimot_experiment::run_program({*python, script, folder.string()}, false) != 0) {
    std::cerr << "agrimot-experiment: the figure script failed: " << *python << " " << script << " "
              << out.string() << "\n";
    return false;
  }
  return true;
}

void print_summary(const agrimot::ExperimentReport& report, const fs::path& out, double seconds) {
  char line[256];
  std::cerr << "\nTable 1 (detections, IoU 0.5, all frames):\n";
  for (const auto& r : report.table1) {
    std::snprintf(line, sizeof line, "  confidence %.1f: precision %.3f, recall %.3f\n",
                  r.confidence, r.precision, r.recall);
    std::cerr << line;
  }
  int last = 0;
  for (const auto& r : report.table3) last = std::max(last, r.step);
  std::cerr << "Table 3, whole sequence (height step " << last << "):\n"
            << "  preset       conf n_init   MAPE    MPE   HOTA   DetA   AssA  LocErr(mm)\n";
  for (const auto& r : report.table3) {
    if (r.step != last) continue;
    std::snprintf(line, sizeof line, "  %-12s %.1f  %d     %6.2f %6.2f %6.2f %6.2f %6.2f %7.1f\n",
                  r.preset.c_str(), r.confidence, r.n_init, r.mape, r.mpe, r.hota, r.det_a, r.ass_a,
                  r.localisation_error_mm);
    std::cerr << line;
  }
  std::snprintf(line, sizeof line, "%.1f", seconds);
  std::cerr << "Results in " << out.string() << "/: results.md, results.json, mot/, gt/, "
            << "world_models/, ply/, figures/ (" << line << " s)\n";
}

int run(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out(o.out);
  check_out(out);
  const Plants plants = o.dataset.empty() ? simulated_plants(o) : dataset_plants(o);
  const agrimot::ExperimentConfig config = experiment_config();
  Progress progress(plants.count, plants.frames_per_plant);
  const std::vector<agrimot::PlantResult> results = agrimot::run_plants(
      plants.count, plants.make, config, o.threads,
      [&](std::size_t, std::size_t done, std::size_t total) { progress.frame(done, total); });
  progress.finish();
  const agrimot::ExperimentReport report = agrimot::make_report(results, config);

  DataSettings data;
  data.dataset = o.dataset;
  data.seed = o.sim.seed;
  data.plants = static_cast<int>(plants.count);
  data.heights = o.sim.heights;
  data.viewpoints = o.sim.viewpoints;
  data.detector = o.sim.detector;
  agrimot_tools::StagingFolder staging(out);
  try {
    const auto lock = agrimot_tools::PendingOutputs::instance().hold();
    write_results(staging.path(), config, data, results, report);
  } catch (const agrimot::Error& e) {
    throw agrimot::Error(staging.as_output(e.what()));
  } catch (const fs::filesystem_error& e) {
    throw agrimot::Error(staging.as_output(e.what()));
  }
  const bool figures_ok = !o.figures || make_figures(staging.path(), out);
  check_out(out);  // still free, or results, after the run's minutes
  staging.commit(agrimot_tools::StagingFolder::Existing::replace);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  print_summary(report, out, elapsed.count());
  return figures_ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"agrimot-experiment: the paper's experiment (Tables 1-3, Figures 7-8)"};
  auto* dataset =
      app.add_option("--dataset", o.dataset, "Dataset folder (one sequence folder per plant)");
  app.add_option("--out", o.out, "Results folder (replaced)")->capture_default_str();
  app.add_option("--plants", o.plants, "Plants (simulation: default 7; dataset: the first N)")
      ->check(CLI::PositiveNumber);
  for (CLI::Option* sim : o.sim.add_to(app)) dataset->excludes(sim);
  app.add_option("--threads", o.threads, "Worker threads (0: one per hardware thread)")
      ->capture_default_str();
  app.add_flag("!--no-figures", o.figures, "Do not run the plotting script");
  return agrimot_tools::tool_main("agrimot-experiment", app, argc, argv, [&] { return run(o); });
}
