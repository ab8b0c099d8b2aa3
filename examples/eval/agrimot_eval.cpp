/// agrimot-eval: HOTA, CLEAR-MOT and identity metrics of MOTChallenge tracker output against
/// ground truth, computed as TrackEval computes them, printed as JSON.
///
///   agrimot-eval --gt GT.txt --tracker TR.txt [--out FILE] [--table]
///   agrimot-eval --gt-dir G --tracker-dir T   (G/<seq>/gt.txt and T/<seq>/tracker.txt)
///
/// Exit codes: 0 success; 2 a bad command line, a file that cannot be read, is malformed or
/// cannot be written, or any other failure, with one line on stderr (docs/robustness.md).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/eval/mot_metrics.hpp"
#include "agrimot/io/mot_metrics_json.hpp"
#include "agrimot/io/mot_txt.hpp"

#include "../common/output_file.hpp"
#include "../common/tool_main.hpp"

namespace fs = std::filesystem;

namespace {

struct SequenceFiles {
  std::string name;
  std::string gt;
  std::string tracker;
};

/// Throws ParseError naming `folder` unless its name can be written in JSON (UTF-8).
void check_utf8_name(const std::string& name, const std::string& folder) {
  try {
    (void)nlohmann::json(name).dump();
  } catch (const nlohmann::json::exception&) {
    throw agrimot::ParseError(folder, 0, "the folder's name is not valid UTF-8");
  }
}

/// The sequence of a single file pair is named after the folder holding the tracker file.
std::string sequence_name(const std::string& tracker_file) {
  const fs::path folder = fs::absolute(tracker_file).parent_path();
  const std::string name = folder.filename().string();
  check_utf8_name(name, folder.string());
  return name.empty() ? "sequence" : name;
}

/// The sequence of a file pair, its frames renumbered 1, 2, ... in order without the frame numbers
/// that neither file uses. Exact: a frame without boxes adds nothing to any metric of a whole
/// sequence (CLEAR's "previous frame" is the previous one with boxes on both sides, as in
/// TrackEval); and the memory of the evaluation then follows the boxes, not the largest frame
/// number a file names.
agrimot::MotSequence read_pair(const SequenceFiles& f) {
  std::vector<agrimot::io::MotRecord> gt = agrimot::io::read_mot_txt(f.gt);
  std::vector<agrimot::io::MotRecord> tracker = agrimot::io::read_mot_txt(f.tracker);
  std::vector<std::size_t> frames;
  frames.reserve(gt.size() + tracker.size());
  for (const auto* side : {&gt, &tracker}) {
    for (const auto& r : *side) frames.push_back(r.frame);
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  for (auto* side : {&gt, &tracker}) {
    for (auto& r : *side) {
      r.frame = static_cast<std::size_t>(std::lower_bound(frames.begin(), frames.end(), r.frame) -
                                         frames.begin()) +
                1;
    }
  }
  const auto boxes = [](const std::string& path, auto make) {
    try {
      return make();
    } catch (const agrimot::InvalidArgument& e) {
      throw agrimot::ParseError(path, 0, e.what());
    }
  };
  agrimot::FrameBoxes gt_boxes = boxes(f.gt, [&] { return agrimot::io::ground_truth_boxes(gt); });
  agrimot::FrameBoxes tracker_boxes =
      boxes(f.tracker, [&] { return agrimot::io::tracker_boxes(tracker); });
  return agrimot::MotSequence(std::move(gt_boxes), std::move(tracker_boxes));
}

/// Every <seq> with gt_dir/<seq>/gt.txt, paired with tracker_dir/<seq>/tracker.txt.
std::vector<SequenceFiles> sequences_in(const std::string& gt_dir, const std::string& tracker_dir) {
  if (!fs::is_directory(gt_dir)) throw agrimot::ParseError(gt_dir, 0, "not a folder");
  std::vector<SequenceFiles> out;
  for (const fs::directory_entry& e : fs::directory_iterator(gt_dir)) {
    const fs::path gt = e.path() / "gt.txt";
    if (!e.is_directory() || !fs::is_regular_file(gt)) continue;
    const std::string seq = e.path().filename().string();
    check_utf8_name(seq, e.path().string());
    const fs::path tracker = fs::path(tracker_dir) / seq / "tracker.txt";
    if (!fs::is_regular_file(tracker)) {
      throw agrimot::ParseError(tracker.string(), 0, "missing tracker file for sequence " + seq);
    }
    out.push_back({seq, gt.string(), tracker.string()});
  }
  if (out.empty()) throw agrimot::ParseError(gt_dir, 0, "no <sequence>/gt.txt found");
  std::sort(out.begin(), out.end(),
            [](const SequenceFiles& a, const SequenceFiles& b) { return a.name < b.name; });
  return out;
}

void print_table(const std::vector<std::pair<std::string, agrimot::MotResult>>& rows) {
  std::fprintf(stderr, "%-24s %7s %7s %7s %7s %7s %7s %7s %6s %6s %6s %4s %4s %4s %5s\n",
               "sequence", "HOTA", "DetA", "AssA", "LocA", "MOTA", "MOTP", "IDF1", "IDSW", "FP",
               "FN", "MT", "PT", "ML", "Frag");
  for (const auto& [name, r] : rows) {
    const auto pct = [](double v) { return 100.0 * v; };
    std::fprintf(stderr,
                 "%-24s %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %6lld %6lld %6lld %4lld %4lld "
                 "%4lld %5lld\n",
                 name.c_str(), pct(agrimot::alpha_mean(r.hota.hota())),
                 pct(agrimot::alpha_mean(r.hota.det_a())), pct(agrimot::alpha_mean(r.hota.ass_a)),
                 pct(agrimot::alpha_mean(r.hota.loc_a)), pct(r.clear.mota()), pct(r.clear.motp()),
                 pct(r.identity.idf1()), static_cast<long long>(r.clear.idsw),
                 static_cast<long long>(r.clear.fp), static_cast<long long>(r.clear.fn),
                 static_cast<long long>(r.clear.mt), static_cast<long long>(r.clear.pt),
                 static_cast<long long>(r.clear.ml), static_cast<long long>(r.clear.frag));
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Evaluates MOTChallenge tracker output against ground truth (HOTA, CLEAR-MOT, IDF1, as "
      "TrackEval) and prints the metrics as JSON."};
  std::string gt, tracker, gt_dir, tracker_dir, out_file = "-";
  bool table = false;
  auto* gt_opt = app.add_option("--gt", gt, "ground-truth file (MOTChallenge txt)");
  auto* tracker_opt = app.add_option("--tracker", tracker, "tracker file (MOTChallenge txt)");
  auto* gt_dir_opt = app.add_option("--gt-dir", gt_dir, "folder holding <sequence>/gt.txt");
  auto* tracker_dir_opt =
      app.add_option("--tracker-dir", tracker_dir, "folder holding <sequence>/tracker.txt");
  app.add_option("--out", out_file, "write the JSON to this file instead of stdout (-)");
  app.add_flag("--table", table, "also print a table of the main metrics to stderr");
  gt_opt->needs(tracker_opt);
  tracker_opt->needs(gt_opt);
  gt_dir_opt->needs(tracker_dir_opt);
  tracker_dir_opt->needs(gt_dir_opt);
  gt_opt->excludes(gt_dir_opt);
  gt_dir_opt->excludes(gt_opt);
  return agrimot_tools::tool_main("agrimot-eval", app, argc, argv, [&] {
    if (gt.empty() && gt_dir.empty()) {
      throw agrimot::Error("give --gt and --tracker, or --gt-dir and --tracker-dir (see --help)");
    }
    agrimot_tools::OutputFile out(out_file);
    const std::vector<SequenceFiles> files =
        gt.empty() ? sequences_in(gt_dir, tracker_dir)
                   : std::vector<SequenceFiles>{{sequence_name(tracker), gt, tracker}};
    std::vector<std::pair<std::string, agrimot::MotResult>> rows;
    std::vector<agrimot::MotResult> results;
    nlohmann::ordered_json json;
    json["sequences"] = nlohmann::ordered_json::object();
    for (const SequenceFiles& f : files) {
      const agrimot::MotResult r = agrimot::evaluate_mot(read_pair(f));
      json["sequences"][f.name] = agrimot::io::mot_result_json(r);
      rows.emplace_back(f.name, r);
      results.push_back(r);
    }
    const agrimot::MotResult combined = agrimot::combine_mot(results);
    json["combined"] = agrimot::io::mot_result_json(combined);
    rows.emplace_back("COMBINED", combined);
    out.stage(json.dump(2) + "\n");
    out.commit();
    if (table) print_table(rows);
    return 0;
  });
}
