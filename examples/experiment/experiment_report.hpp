#pragma once
/// \file
/// The paper's tables from the plants' results: Table 1 (detection precision and recall), Table 2
/// (RD and NSF per height step), Figure 7 (precision and recall per height step) and Table 3
/// (counting and tracking per height step, cumulative), plus the localisation error.

#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/eval/detection_counts.hpp"
#include "agrimot/eval/height_steps.hpp"
#include "experiment_config.hpp"
#include "plant_run.hpp"

namespace agrimot {

/// Table 1: 2D detections against the ground truth over every frame of every plant.
struct DetectionRow {
  double confidence = 0;
  double precision = 0;
  double recall = 0;
};

/// Figure 7: the same per height step, each plant's step first, then the mean over the plants.
struct DetectionStepRow {
  double confidence = 0;
  int step = 0;
  double precision = 0;
  double recall = 0;
};

/// Table 2: the camera step of the first preset, per height step, percent, mean over the plants.
struct CameraStepRow {
  double confidence = 0;
  int step = 0;
  double rd = 0;
  double nsf = 0;
};

/// Table 3: one tracker run at one height step, over frames 1 ... end of the step, mean over the
/// plants. Percentages as the paper gives them; NaN where no plant has a value.
struct WorldModelRow {
  std::string preset;
  double confidence = 0;
  int n_init = 0;
  int step = 0;
  double mape = 0;   ///< percent
  double mpe = 0;    ///< percent
  double hota = 0;   ///< percent
  double det_a = 0;  ///< percent
  double ass_a = 0;  ///< percent
  double localisation_error_mm = std::numeric_limits<double>::quiet_NaN();
};

/// Every table of the experiment.
struct ExperimentReport {
  std::vector<DetectionRow> table1;
  std::vector<CameraStepRow> table2;
  std::vector<DetectionStepRow> figure7;
  std::vector<WorldModelRow> table3;
};

namespace detail {

/// Each plant's PlantFrames of run `r`.
inline std::vector<PlantFrames> frames_of_run(const std::vector<PlantResult>& plants,
                                              std::size_t r) {
  std::vector<PlantFrames> out;
  out.reserve(plants.size());
  for (const PlantResult& p : plants) out.push_back(p.runs.at(r).frames);
  return out;
}

/// Per height step, the mean over the plants of run r's localisation error, in millimetres.
inline std::map<int, double> localisation_mm(const std::vector<PlantResult>& plants,
                                             std::size_t r) {
  std::map<int, NanMean> means;
  for (const PlantResult& p : plants) {
    for (const StepValue& v : p.runs.at(r).localisation_error) means[v.step].add(1000 * v.value);
  }
  std::map<int, double> out;
  for (const auto& [step, m] : means) out[step] = m.value();
  return out;
}

}  // namespace detail

/// The tables of `plants`, each of which ran every run of `config` (run_plant). Throws
/// InvalidArgument when a plant's runs do not match config.runs().
inline ExperimentReport make_report(const std::vector<PlantResult>& plants,
                                    const ExperimentConfig& config) {
  config.check();
  const std::vector<TrackerRun> runs = config.runs();
  for (const PlantResult& p : plants) {
    if (p.runs.size() != runs.size()) {
      throw InvalidArgument("make_report: plant '" + p.name + "' has " +
                            std::to_string(p.runs.size()) + " runs, the config " +
                            std::to_string(runs.size()));
    }
  }
  ExperimentReport report;
  if (plants.empty()) return report;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const TrackerRun& run = runs[r];
    const std::vector<HeightStepRow> rows = height_step_report(detail::frames_of_run(plants, r));
    // The detector and camera tables: once per confidence, from the first preset's first run.
    if (run.preset == 0 && run.n_init == config.n_inits.front()) {
      DetectionCounts all;
      for (const PlantResult& p : plants) {
        for (const DetectionCounts& d : p.runs[r].frames.detection) all += d;
      }
      report.table1.push_back({run.confidence, all.precision(), all.recall()});
      for (const HeightStepRow& row : rows) {
        report.table2.push_back({run.confidence, row.step, row.rd, row.nsf});
        report.figure7.push_back({run.confidence, row.step, row.precision, row.recall});
      }
    }
    const std::map<int, double> loc = detail::localisation_mm(plants, r);
    for (const HeightStepRow& row : rows) {
      WorldModelRow w;
      w.preset = config.presets[run.preset].name;
      w.confidence = run.confidence;
      w.n_init = run.n_init;
      w.step = row.step;
      w.mape = row.mape;
      w.mpe = row.mpe;
      w.hota = 100 * row.hota;
      w.det_a = 100 * row.det_a;
      w.ass_a = 100 * row.ass_a;
      const auto it = loc.find(row.step);
      if (it != loc.end()) w.localisation_error_mm = it->second;
      report.table3.push_back(w);
    }
  }
  return report;
}

}  // namespace agrimot
