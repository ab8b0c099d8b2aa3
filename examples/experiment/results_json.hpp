#pragma once
// results.json of agrimot-experiment: the configuration that determines the run and the tables.

#include <cmath>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include <agrimot/version.hpp>
#include "experiment_config.hpp"
#include "experiment_report.hpp"

namespace agrimot_experiment {

/// What determines the data of a run besides the ExperimentConfig.
struct DataSettings {
  std::string dataset;  ///< folder read, or "" for the in-memory simulation
  std::uint64_t seed = 1;
  int plants = 0;
  int heights = 0;
  int viewpoints = 0;
  std::string detector;
};

/// A finite number, or null (NaN and ±inf have no JSON form).
inline nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

inline nlohmann::json vector_json(const Eigen::Vector3d& v) {
  return {number(v.x()), number(v.y()), number(v.z())};
}

inline nlohmann::json lift_json(const agrimot::LiftConfig& c) {
  const agrimot::SphereFitOptions& f = c.fit;
  nlohmann::json cov = nlohmann::json::array();
  for (int i = 0; i < 9; ++i) cov.push_back(c.fixed_covariance(i / 3, i % 3));
  return {{"radius_min", c.radius_min},
          {"radius_max", c.radius_max},
          {"fit",
           {{"residual", f.residual == agrimot::SphereResidual::range ? "range" : "surface"},
            {"max_iterations", f.max_iterations},
            {"step_tolerance", f.step_tolerance},
            {"degeneracy_tolerance", f.degeneracy_tolerance},
            {"ransac", f.ransac},
            {"inlier_threshold", f.inlier_threshold},
            {"ransac_max_samples", f.ransac_max_samples},
            {"ransac_confidence", f.ransac_confidence},
            {"min_radius", number(f.min_radius)},
            {"max_radius", number(f.max_radius)},
            {"seed", f.seed}}},
          {"max_fit_points", c.max_fit_points},
          {"covariance", c.covariance == agrimot::CovarianceModel::fixed ? "fixed" : "sensor"},
          {"fixed_covariance", cov},
          {"noise",
           {{"range_sigma_offset", c.noise.range_sigma_offset},
            {"range_sigma_slope", c.noise.range_sigma_slope},
            {"lateral_sigma_slope", c.noise.lateral_sigma_slope},
            {"extrinsic_sigma", c.noise.extrinsic_sigma}}},
          {"centroid_offset_factor", c.centroid_offset_factor},
          {"centroid_sigma_factor", c.centroid_sigma_factor},
          // null: unbounded on that side.
          {"roi", {{"lower", vector_json(c.roi.lower)}, {"upper", vector_json(c.roi.upper)}}}};
}

inline nlohmann::json tracker_json(const agrimot::TrackerConfig& c) {
  return {
      {"cost", c.cost == agrimot::CostModel::innovation ? "innovation" : "paper"},
      {"gate_policy", c.gate_policy == agrimot::GatePolicy::forbid ? "forbid" : "unassigned_cost"},
      {"gate", c.gate},
      {"max_misses", c.max_misses ? nlohmann::json(*c.max_misses) : nlohmann::json(nullptr)},
      {"process_noise", c.process_noise},
      {"covariance_floor", c.covariance_floor},
      {"recovery_gate", c.recovery_gate}};
}

inline nlohmann::json config_json(const agrimot::ExperimentConfig& config,
                                  const DataSettings& data) {
  nlohmann::json presets = nlohmann::json::array();
  for (const agrimot::ExperimentPreset& p : config.presets) {
    presets.push_back(
        {{"name", p.name}, {"lift", lift_json(p.lift)}, {"tracker", tracker_json(p.tracker)}});
  }
  nlohmann::json j = {
      {"dataset", data.dataset.empty() ? nlohmann::json(nullptr) : nlohmann::json(data.dataset)},
      {"plants", data.plants},
      {"presets", presets},
      {"confidences", config.confidences},
      {"n_init", config.n_inits},
      {"detection_iou", config.detection_iou},
      {"localisation_gate_m", config.localisation_gate},
      {"cloud_voxel_m", config.voxel_size},
      {"mot_frames", "numbered by position in the sequence, from 1"}};
  j["agrimot_version"] = AGRIMOT_VERSION_STRING;
  if (data.dataset.empty()) {
    j["seed"] = data.seed;
    j["heights"] = data.heights;
    j["viewpoints_per_height"] = data.viewpoints;
    j["detector"] = data.detector;
  }
  return j;
}

inline nlohmann::json report_json(const agrimot::ExperimentReport& report) {
  nlohmann::json t1 = nlohmann::json::array(), t2 = nlohmann::json::array();
  nlohmann::json f7 = nlohmann::json::array(), t3 = nlohmann::json::array();
  for (const auto& r : report.table1) {
    t1.push_back({{"confidence", r.confidence},
                  {"precision", number(r.precision)},
                  {"recall", number(r.recall)}});
  }
  for (const auto& r : report.table2) {
    t2.push_back({{"confidence", r.confidence},
                  {"height_step", r.step},
                  {"RD", number(r.rd)},
                  {"NSF", number(r.nsf)}});
  }
  for (const auto& r : report.figure7) {
    f7.push_back({{"confidence", r.confidence},
                  {"height_step", r.step},
                  {"precision", number(r.precision)},
                  {"recall", number(r.recall)}});
  }
  for (const auto& r : report.table3) {
    t3.push_back({{"preset", r.preset},
                  {"confidence", r.confidence},
                  {"n_init", r.n_init},
                  {"height_step", r.step},
                  {"MAPE", number(r.mape)},
                  {"MPE", number(r.mpe)},
                  {"HOTA", number(r.hota)},
                  {"DetA", number(r.det_a)},
                  {"AssA", number(r.ass_a)},
                  {"LocErr_mm", number(r.localisation_error_mm)}});
  }
  return {{"table1", t1}, {"table2", t2}, {"table3", t3}, {"figure7", f7}};
}

/// The whole results.json document.
inline nlohmann::json results_json(const agrimot::ExperimentConfig& config,
                                   const DataSettings& data,
                                   const agrimot::ExperimentReport& report) {
  nlohmann::json j = report_json(report);
  j["config"] = config_json(config, data);
  return j;
}

}  // namespace agrimot_experiment
