#pragma once
// results.md of agrimot-experiment: Tables 1-3 laid out as in the paper.

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "experiment_config.hpp"
#include "experiment_report.hpp"

namespace agrimot_experiment {

/// `v` with `digits` decimals; an en dash for NaN.
inline std::string fixed(double v, int digits = 2) {
  if (std::isnan(v)) return "–";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

inline std::string confidence_text(double c) { return fixed(c, 1); }

inline void table1_markdown(std::ostringstream& md, const agrimot::ExperimentReport& report) {
  md << "## Table 1. Detection precision and recall (IoU 0.5), all frames of all plants\n\n"
     << "| Confidence threshold | Precision | Recall |\n|---|---|---|\n";
  for (const auto& r : report.table1) {
    md << "| " << confidence_text(r.confidence) << " | " << fixed(r.precision, 3) << " | "
       << fixed(r.recall, 3) << " |\n";
  }
  md << "\n";
}

inline void table2_markdown(std::ostringstream& md, const agrimot::ExperimentConfig& config,
                            const agrimot::ExperimentReport& report) {
  md << "## Table 2. Rejected detections (RD, %) and non-valid sphere fits (NSF, %), preset `"
     << config.presets.front().name << "`\n\n| Confidence threshold |";
  for (const double c : config.confidences) md << " " << confidence_text(c) << " | |";
  md << "\n|---|";
  for (std::size_t i = 0; i < config.confidences.size(); ++i) md << "---|---|";
  md << "\n| Height step |";
  for (std::size_t i = 0; i < config.confidences.size(); ++i) md << " RD | NSF |";
  md << "\n";
  std::set<int> steps;
  for (const auto& r : report.table2) steps.insert(r.step);
  for (const int step : steps) {
    md << "| " << step << " |";
    for (const double c : config.confidences) {
      for (const auto& r : report.table2) {
        if (r.step == step && r.confidence == c) md << " " << fixed(r.rd) << " | " << fixed(r.nsf);
      }
      md << " |";
    }
    md << "\n";
  }
  md << "\n";
}

inline void table3_markdown(std::ostringstream& md, const agrimot::ExperimentConfig& config,
                            const agrimot::ExperimentReport& report) {
  std::set<int> steps;
  for (const auto& r : report.table3) steps.insert(r.step);
  const int last = steps.empty() ? 0 : *steps.rbegin();
  for (const agrimot::ExperimentPreset& preset : config.presets) {
    md << "## Table 3. Counting and tracking per height step (cumulative), preset `" << preset.name
       << "`\n\n| Confidence threshold | |";
    for (const double c : config.confidences) md << " " << confidence_text(c) << " | | | | | |";
    md << "\n|---|---|";
    for (std::size_t i = 0; i < config.confidences.size(); ++i) md << "---|---|---|---|---|---|";
    md << "\n| Height step | n_init |";
    for (std::size_t i = 0; i < config.confidences.size(); ++i) {
      md << " MAPE | MPE | HOTA | DetA | AssA | LocErr (mm) |";
    }
    md << "\n";
    for (const int step : steps) {
      for (std::size_t n = 0; n < config.n_inits.size(); ++n) {
        const int n_init = config.n_inits[n];
        md << "| " << (n == 0 ? std::to_string(step) + (step == last ? "*" : "") : "") << " | "
           << n_init << " |";
        for (const double c : config.confidences) {
          for (const auto& r : report.table3) {
            if (r.preset != preset.name || r.confidence != c || r.n_init != n_init ||
                r.step != step) {
              continue;
            }
            md << " " << fixed(r.mape) << " | " << fixed(r.mpe) << " | " << fixed(r.hota) << " | "
               << fixed(r.det_a) << " | " << fixed(r.ass_a) << " | "
               << fixed(r.localisation_error_mm, 1) << " |";
          }
        }
        md << "\n";
      }
    }
    md << "\nThe height step marked * holds the whole sequence.\n\n";
  }
}

/// The whole results.md document.
inline std::string results_markdown(const agrimot::ExperimentConfig& config,
                                    const agrimot::ExperimentReport& report,
                                    const std::string& data_description) {
  std::ostringstream md;
  md << "# agrimot-experiment results\n\n" << data_description << "\n\n";
  table1_markdown(md, report);
  table2_markdown(md, config, report);
  table3_markdown(md, config, report);
  return md.str();
}

}  // namespace agrimot_experiment
