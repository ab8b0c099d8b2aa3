// agrimot-track: the world model over 3D detections computed elsewhere (Python, ROS, ...).
// Reads newline-delimited JSON frames from a file or stdin, writes the final world model as JSON
// and, optionally, the per-frame confirmed tracks in MOTChallenge format. Every input line is read
// and tracked before anything is written, so a bad line leaves no partial output.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include <agrimot/agrimot.hpp>
#include <agrimot/io/detection_frame_json.hpp>
#include <agrimot/io/mot_txt.hpp>
#include <agrimot/io/world_model_json.hpp>

namespace {

struct Options {
  std::string input = "-";
  std::string preset = "paper";
  std::optional<int> n_init;
  std::optional<double> gate;
  std::optional<std::string> cost;
  std::string out = "-";
  std::string mot;
};

agrimot::TrackerConfig make_config(const Options& o) {
  auto config = o.preset == "recommended" ? agrimot::TrackerConfig::recommended()
                                          : agrimot::TrackerConfig::paper();
  if (o.n_init) config.n_init = *o.n_init;
  if (o.gate) config.gate = *o.gate;
  if (o.cost) {
    config.cost =
        *o.cost == "innovation" ? agrimot::CostModel::innovation : agrimot::CostModel::paper;
  }
  return config;
}

/// Appends one MOTChallenge record per confirmed track that a detection of this frame went to,
/// with that detection's box and score.
void append_mot_records(const agrimot::io::DetectionFrame& frame,
                        const agrimot::FrameResult& result, const agrimot::Tracker3d& tracker,
                        std::vector<agrimot::io::MotRecord>& records) {
  for (std::size_t j = 0; j < frame.detections.size(); ++j) {
    const auto* track = tracker.find(result.detection_track[j]);
    if (track == nullptr || !track->confirmed()) continue;
    agrimot::io::MotRecord record;
    record.frame = static_cast<std::size_t>(frame.frame);
    record.id = static_cast<std::int64_t>(track->id());
    record.box = frame.detections[j].box;
    record.conf = frame.detections[j].score;
    records.push_back(record);
  }
}

/// Writes `text` to `path` ("-" is stdout) through a temporary file renamed into place.
void write_output(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text;
    return;
  }
  const std::string partial = path + ".partial";
  {
    std::ofstream file(partial, std::ios::binary);
    file << text;
    if (!file) throw agrimot::Error("cannot write " + partial);
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    throw agrimot::Error("cannot move " + partial + " to " + path);
  }
}

void run(const Options& options) {
  std::ifstream file;
  std::istream* in = &std::cin;
  const std::string name = options.input == "-" ? std::string("<stdin>") : options.input;
  if (options.input != "-") {
    file.open(options.input);
    if (!file) throw agrimot::ParseError(options.input, 0, "cannot open file");
    in = &file;
  }
  agrimot::Tracker3d tracker(make_config(options));
  std::vector<agrimot::io::MotRecord> mot;
  agrimot::FrameResult result;
  std::optional<std::int64_t> previous_frame;
  std::string line;
  for (std::size_t number = 1; std::getline(*in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto frame = agrimot::io::parse_detection_frame(line, name, number);
    if (frame.frame < 1 || (previous_frame && frame.frame <= *previous_frame)) {
      throw agrimot::ParseError(name, number, "frame must be >= 1 and increase from line to line");
    }
    previous_frame = frame.frame;
    try {
      tracker.step(frame.detections, frame.stamp, result);
    } catch (const agrimot::InvalidArgument& e) {
      throw agrimot::ParseError(name, number, e.what());
    }
    append_mot_records(frame, result, tracker, mot);
  }
  if (in->bad()) throw agrimot::ParseError(name, 0, "read error");
  write_output(options.out, agrimot::io::world_model_to_json(tracker.tracks()).dump(2) + "\n");
  if (!options.mot.empty()) {
    std::ostringstream text;
    agrimot::io::write_mot_txt(text, mot);
    write_output(options.mot, text.str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"agrimot-track: builds the 3D world model from newline-delimited JSON detections"};
  app.add_option("input", options.input, "Input file, one JSON frame per line; - for stdin");
  app.add_option("--preset", options.preset, "Tracker preset")
      ->check(CLI::IsMember({"paper", "recommended"}));
  app.add_option("--n-init", options.n_init, "Associations before a track is confirmed")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--gate", options.gate, "Gate on the squared Mahalanobis cost")
      ->check(CLI::PositiveNumber);
  app.add_option("--cost", options.cost, "Association cost")
      ->check(CLI::IsMember({"paper", "innovation"}));
  app.add_option("--out", options.out, "World model JSON output; - for stdout");
  app.add_option("--mot", options.mot, "MOTChallenge output of the confirmed tracks per frame");
  CLI11_PARSE(app, argc, argv);
  try {
    run(options);
  } catch (const agrimot::Error& e) {
    std::cerr << "agrimot-track: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
