// agrimot-track: the world model over 3D detections computed elsewhere (Python, ROS, ...).
// Reads newline-delimited JSON frames from a file or stdin, writes the final world model as JSON
// and, optionally, the per-frame confirmed tracks in MOTChallenge format and the tracker's state,
// from which a later run goes on (--state, --state-every, --resume). Every input line is read and
// tracked before anything is written, and the outputs replace what was there only once all are
// written (docs/robustness.md).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include <agrimot/agrimot.hpp>
#include <agrimot/io/detection_frame_json.hpp>
#include <agrimot/io/mot_txt.hpp>
#include <agrimot/io/tracker_state_json.hpp>
#include <agrimot/io/world_model_json.hpp>

#include "../common/output_file.hpp"
#include "../common/tool_main.hpp"

namespace {

struct Options {
  std::string input = "-";
  std::string preset = "paper";
  std::optional<int> n_init;
  std::optional<double> gate;
  std::optional<std::string> cost;
  std::string out = "-";
  std::string mot;
  std::string state;
  std::size_t state_every = 0;
  std::string resume;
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

/// The longest input line read: a frame of 20,000 detections takes about 3 MB.
constexpr std::size_t max_line_bytes = std::size_t{64} << 20;

/// Reads the next line, without its '\n', into `line`; false at the end of the input. Throws
/// ParseError for a line longer than max_line_bytes before storing more of it.
bool read_line(std::istream& in, std::string& line, const std::string& name, std::size_t number) {
  line.clear();
  std::streambuf& buffer = *in.rdbuf();
  for (;;) {
    const int c = buffer.sbumpc();
    if (c == std::char_traits<char>::eof()) return !line.empty();
    if (c == '\n') return true;
    if (line.size() == max_line_bytes) {
      throw agrimot::ParseError(name, number, "line longer than 64 MiB");
    }
    line.push_back(static_cast<char>(c));
  }
}

/// The tracker's failure on a frame, under the name and number of its line.
template <class Step>
void step_line(const std::string& name, std::size_t number, Step&& step) {
  try {
    step();
  } catch (const agrimot::ParseError&) {
    throw;
  } catch (const agrimot::Error& e) {
    throw agrimot::ParseError(name, number, e.what());
  } catch (const std::bad_alloc&) {
    throw agrimot::ParseError(name, number, "out of memory");
  }
}

int run(const Options& options) {
  // Every output is checked before any input is read, and written only once all of it is.
  agrimot_tools::OutputFile world_model(options.out);
  std::optional<agrimot_tools::OutputFile> mot_file;
  if (!options.mot.empty()) mot_file.emplace(options.mot);

  std::ifstream file;
  std::istream* in = &std::cin;
  const std::string name = options.input == "-" ? std::string("<stdin>") : options.input;
  if (options.input != "-") {
    if (std::filesystem::is_directory(options.input)) {
      throw agrimot::ParseError(options.input, 0, "is a folder, not a file");
    }
    file.open(options.input, std::ios::binary);
    if (!file) throw agrimot::ParseError(options.input, 0, "cannot open file");
    in = &file;
  }
  // Resumed, the tracker goes on with the saved configuration, model, tracks and ids.
  agrimot::Tracker3d tracker =
      options.resume.empty() ? agrimot::Tracker3d(make_config(options))
                             : agrimot::io::load_tracker_state<agrimot::Tracker3d>(options.resume);
  const auto save_state = [&] {
    agrimot_tools::write_output(options.state,
                                agrimot::io::tracker_state_file_text(tracker.state()));
  };
  std::vector<agrimot::io::MotRecord> mot;
  agrimot::FrameResult result;
  std::optional<std::int64_t> previous_frame;
  std::string line;
  for (std::size_t number = 1; read_line(*in, line, name, number); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    step_line(name, number, [&] {
      const auto frame = agrimot::io::parse_detection_frame(line, name, number);
      if (frame.frame < 1 || (previous_frame && frame.frame <= *previous_frame)) {
        throw agrimot::Error("frame must be >= 1 and increase from line to line");
      }
      previous_frame = frame.frame;
      tracker.step(frame.detections, frame.stamp, result);
      append_mot_records(frame, result, tracker, mot);
    });
    if (options.state_every > 0 && tracker.frame() % options.state_every == 0) save_state();
  }
  world_model.stage(agrimot::io::world_model_to_json(tracker.tracks()).dump(2) + "\n");
  if (mot_file) {
    std::ostringstream text;
    agrimot::io::write_mot_txt(text, mot);
    mot_file->stage(text.str());
  }
  std::optional<agrimot_tools::OutputFile> state_file;
  if (!options.state.empty()) {
    state_file.emplace(options.state);
    state_file->stage(agrimot::io::tracker_state_file_text(tracker.state()));
  }
  // All or none: an interruption waits for the renames.
  const auto lock = agrimot_tools::PendingOutputs::instance().hold();
  world_model.commit();
  if (mot_file) mot_file->commit();
  if (state_file) state_file->commit();
  return 0;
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
  auto* state = app.add_option("--state", options.state,
                               "Tracker state file written at the end (for --resume)");
  app.add_option("--state-every", options.state_every,
                 "Also write --state every N frames, so that a stopped run can go on")
      ->check(CLI::PositiveNumber)
      ->needs(state);
  auto* resume = app.add_option("--resume", options.resume,
                                "Go on from this tracker state file (its configuration is used)");
  for (const char* setting : {"--preset", "--n-init", "--gate", "--cost"}) {
    resume->excludes(app.get_option(setting));
  }
  return agrimot_tools::tool_main("agrimot-track", app, argc, argv, [&] { return run(options); });
}
