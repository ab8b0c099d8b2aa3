#pragma once
// The per-plant files of agrimot-experiment: ground truth and tracker output as MOTChallenge
// text, the final world models as JSON, PLY scenes and the data of the Figure 8 plot.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <agrimot/core/error.hpp>
#include <agrimot/io/mot_txt.hpp>
#include <agrimot/io/ply.hpp>
#include <agrimot/io/world_model_json.hpp>
#include "experiment_config.hpp"
#include "plant_run.hpp"

namespace agrimot_experiment {

namespace fs = std::filesystem;

/// Radius (metres) of a sphere drawn for a track none of whose detections had a sphere fit.
constexpr double default_track_radius = 0.03;

/// The configurations whose world models are drawn (PLY, Figure 8): confidence 0.7, n_init 1.
constexpr double drawn_confidence = 0.7;
constexpr int drawn_n_init = 1;

inline void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();  // the last buffered bytes are written here, and may fail here
  if (!out) throw agrimot::Error(path.string() + ": cannot write");
}

/// "c0.5_n0": the folder of a run's files below its preset's.
inline std::string run_folder(const agrimot::TrackerRun& run) {
  char text[64];
  std::snprintf(text, sizeof text, "c%g_n%d", run.confidence, run.n_init);
  return text;
}

inline void write_gt(const fs::path& out, const agrimot::PlantResult& plant) {
  std::vector<agrimot::io::MotRecord> records;
  records.reserve(plant.gt.size());
  for (const agrimot::TrackedBox& b : plant.gt) records.push_back({b.frame, b.id, b.box});
  const fs::path path = out / "gt" / plant.name / "gt.txt";
  fs::create_directories(path.parent_path());
  agrimot::io::write_mot_txt(path.string(), records);
}

inline void write_run(const fs::path& out, const agrimot::ExperimentConfig& config,
                      const agrimot::PlantResult& plant, const agrimot::RunResult& run) {
  const fs::path folder = fs::path(config.presets[run.run.preset].name) / run_folder(run.run);
  std::vector<agrimot::io::MotRecord> records;
  records.reserve(run.mot.size());
  for (const agrimot::TrackerBox& b : run.mot) {
    records.push_back({b.frame, static_cast<std::int64_t>(b.id), b.box, b.score});
  }
  const fs::path mot = out / "mot" / folder / (plant.name + ".txt");
  fs::create_directories(mot.parent_path());
  agrimot::io::write_mot_txt(mot.string(), records);
  write_text(out / "world_models" / folder / (plant.name + ".json"),
             agrimot::io::world_model_to_json(run.world_model).dump(2) + "\n");
}

inline bool drawn(const agrimot::RunResult& run) {
  return run.run.confidence == drawn_confidence && run.run.n_init == drawn_n_init;
}

inline double track_radius(const agrimot::RunResult& run, std::size_t position) {
  const double r = run.mean_radius[position];
  return r > 0 ? r : default_track_radius;
}

/// The confirmed tracks as spheres (blue: matched to a fruit, red: false positive) over the grey
/// merged cloud.
inline void write_ply(const fs::path& path, const agrimot::PlantResult& plant,
                      const agrimot::RunResult& run) {
  std::vector<agrimot::io::PlyPoint> points;
  points.reserve(plant.cloud.size());
  for (const Eigen::Vector3d& p : plant.cloud) points.push_back({p.cast<float>(), {150, 150, 150}});
  std::vector<agrimot::io::PlySphere> spheres;
  for (std::size_t c = 0; c < run.confirmed.size(); ++c) {
    const std::size_t i = run.confirmed[c];
    const bool matched = run.final_matching.track_to_fruit[c] >= 0;
    spheres.push_back({run.world_model[i].position().mean, track_radius(run, i),
                       matched ? std::array<std::uint8_t, 3>{40, 90, 220}
                               : std::array<std::uint8_t, 3>{220, 40, 40}});
  }
  fs::create_directories(path.parent_path());
  agrimot::io::write_ply(path.string(), points, spheres);
}

/// A coordinate rounded to 0.1 mm, to keep the plot data small.
inline double mm(double v) { return std::round(v * 1e4) / 1e4; }

/// The front view (x-z) of one plant: the cloud, and per drawn run the confirmed tracks with
/// their match status and the seen fruits no track matched.
inline nlohmann::json figure8_json(const agrimot::ExperimentConfig& config,
                                   const agrimot::PlantResult& plant) {
  nlohmann::json points = nlohmann::json::array();
  for (const Eigen::Vector3d& p : plant.cloud) points.push_back({mm(p.x()), mm(p.z())});
  nlohmann::json runs = nlohmann::json::array();
  for (const agrimot::RunResult& run : plant.runs) {
    if (!drawn(run)) continue;
    nlohmann::json tracks = nlohmann::json::array(), misses = nlohmann::json::array();
    for (std::size_t c = 0; c < run.confirmed.size(); ++c) {
      const std::size_t i = run.confirmed[c];
      const Eigen::Vector3d m = run.world_model[i].position().mean;
      tracks.push_back({{"id", run.world_model[i].id()},
                        {"x", m.x()},
                        {"y", m.y()},
                        {"z", m.z()},
                        {"radius", track_radius(run, i)},
                        {"false_positive", run.final_matching.track_to_fruit[c] < 0}});
    }
    for (std::size_t f = 0; f < plant.fruits.size(); ++f) {
      if (run.final_matching.fruit_to_track[f] >= 0) continue;
      const agrimot::SeenFruit& fruit = plant.fruits[f];
      misses.push_back({{"id", fruit.id},
                        {"x", fruit.center.x()},
                        {"y", fruit.center.y()},
                        {"z", fruit.center.z()},
                        {"radius", fruit.radius > 0 ? fruit.radius : default_track_radius}});
    }
    runs.push_back({{"preset", config.presets[run.run.preset].name},
                    {"confidence", run.run.confidence},
                    {"n_init", run.run.n_init},
                    {"tracks", tracks},
                    {"misses", misses}});
  }
  return {{"plant", plant.name}, {"points_xz", points}, {"runs", runs}};
}

/// Every file of one plant below `out`; the Figure 8 data only when `with_figure8`.
inline void write_plant_files(const fs::path& out, const agrimot::ExperimentConfig& config,
                              const agrimot::PlantResult& plant, bool with_figure8) {
  write_gt(out, plant);
  for (const agrimot::RunResult& run : plant.runs) {
    write_run(out, config, plant, run);
    if (drawn(run) && !plant.cloud.empty()) {
      const std::string name = config.presets[run.run.preset].name;
      write_ply(out / "ply" / (plant.name + "_" + name + "_" + run_folder(run.run) + ".ply"), plant,
                run);
    }
  }
  if (with_figure8 && !plant.cloud.empty()) {
    write_text(out / ("figure8_" + plant.name + ".json"),
               figure8_json(config, plant).dump() + "\n");
  }
}

}  // namespace agrimot_experiment
