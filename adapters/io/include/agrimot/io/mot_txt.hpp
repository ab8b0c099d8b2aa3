#pragma once
/// \file
/// MOTChallenge text files: one box per line, `frame,id,x,y,w,h,conf,x,y,z` (frames from 1;
/// box = left, top, width, height in pixels; 6 to 10 columns), as ground truth and as tracker
/// output for HOTA / CLEAR-MOT / IDF1.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <functional>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "agrimot/core/box.hpp"
#include "agrimot/core/error.hpp"
#include "agrimot/eval/frame_boxes.hpp"
#include "agrimot/eval/mot_sequence.hpp"
#include "agrimot/io/detail/number_text.hpp"

namespace agrimot::io {

/// One line of a MOTChallenge file.
struct MotRecord {
  std::size_t frame = 1;  ///< 1-based frame number
  std::int64_t id = 0;    ///< object or track id
  Boxd box;               ///< left, top, width, height
  double conf = 1;        ///< tracker: confidence; ground truth: 0 = ignore this box (default 1)
  double x = -1;          ///< world coordinates, -1 when unused (default -1)
  double y = -1;
  double z = -1;
};

namespace detail {

inline std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

/// The comma-separated fields of `line`, trimmed; a trailing comma adds no field.
inline std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (fields.size() > 1 && fields.back().empty()) fields.pop_back();
  return fields;
}

/// Checks a MOTChallenge row's ten finite values (frame, id, x, y, w, h, conf, world x, y, z):
/// the frame an integer >= 1 and the id an integer, both exact in a double, and the box's width
/// and height >= 0. On the first that is not, calls `fail(column, what)`, which must throw.
template <class Fail>
void check_mot_values(const double (&v)[10], const Fail& fail) {
  constexpr double max_integer = 9007199254740992.0;  // 2^53: every integer below is exact
  if (v[0] < 1 || v[0] != std::floor(v[0]) || v[0] > max_integer) {
    fail(0, "frame must be an integer >= 1");
  }
  if (v[1] != std::floor(v[1]) || std::fabs(v[1]) > max_integer) fail(1, "id must be an integer");
  if (v[4] < 0 || v[5] < 0) fail(4, "box width and height must be >= 0");
}

/// The record of a row's ten values, checked by check_mot_values.
inline MotRecord mot_record(const double (&v)[10]) {
  MotRecord r;
  r.frame = static_cast<std::size_t>(v[0]);
  r.id = static_cast<std::int64_t>(v[1]);
  r.box = {v[2], v[3], v[4], v[5]};
  r.conf = v[6];
  r.x = v[7];
  r.y = v[8];
  r.z = v[9];
  return r;
}

/// Reads one MOTChallenge line; throws ParseError naming `file` and `line_no`.
inline MotRecord parse_mot_line(std::string_view line, const std::string& file,
                                std::size_t line_no) {
  static const char* const names[] = {"frame",  "id",   "x",       "y",       "width",
                                      "height", "conf", "world x", "world y", "world z"};
  const std::vector<std::string_view> fields = split_fields(line);
  if (fields.size() < 6 || fields.size() > 10) {
    throw ParseError(
        file, line_no,
        "expected 6 to 10 comma-separated columns, found " + std::to_string(fields.size()));
  }
  double v[10] = {0, 0, 0, 0, 0, 0, 1, -1, -1, -1};
  for (std::size_t c = 0; c < fields.size(); ++c) {
    const auto number = parse_number<double>(fields[c]);
    if (!number || !std::isfinite(*number)) {
      throw ParseError(
          file, line_no,
          std::string(names[c]) + " is not a finite number: '" + std::string(fields[c]) + "'");
    }
    v[c] = *number;
  }
  check_mot_values(v, [&](std::size_t column, const std::string& what) {
    throw ParseError(file, line_no,
                     column < 2 ? what + ": '" + std::string(fields[column]) + "'" : what);
  });
  return mot_record(v);
}

struct FrameIdHash {
  std::size_t operator()(const std::pair<std::size_t, std::int64_t>& k) const noexcept {
    return std::hash<std::size_t>()(k.first * 0x9E3779B97F4A7C15ull ^
                                    static_cast<std::size_t>(k.second));
  }
};

/// Where each (frame, id) of a list of MOT rows first appeared, for the rule that an id appears
/// once per frame: the text reader counts lines, agrimot.evaluate_mot's arrays count rows.
class FirstAppearance {
 public:
  /// Throws, through fail(message), when r's id already appeared in r's frame; else records it
  /// at `place`. `unit` names the places: "on line", "in row".
  template <class Fail>
  void add(const MotRecord& r, std::size_t place, const char* unit, const Fail& fail) {
    const auto inserted = first_.emplace(std::make_pair(r.frame, r.id), place);
    if (!inserted.second) {
      fail("id " + std::to_string(r.id) + " appears twice in frame " + std::to_string(r.frame) +
           " (first " + unit + " " + std::to_string(inserted.first->second) + ")");
    }
  }

 private:
  std::unordered_map<std::pair<std::size_t, std::int64_t>, std::size_t, FrameIdHash> first_;
};

}  // namespace detail

/// Reads MOTChallenge lines from `in`; `name` is the file name used in errors. Blank lines are
/// skipped. Throws ParseError (with file and line) for a wrong number of columns, a field that is
/// not a finite number, a frame that is not an integer >= 1, an id that is not an integer, a
/// negative width or height, and an id given twice in one frame.
inline std::vector<MotRecord> parse_mot_txt(std::istream& in, const std::string& name) {
  std::vector<MotRecord> records;
  detail::FirstAppearance seen;
  std::string line;
  for (std::size_t line_no = 1; std::getline(in, line); ++line_no) {
    if (detail::trim(line).empty()) continue;
    const MotRecord r = detail::parse_mot_line(line, name, line_no);
    seen.add(r, line_no, "on line",
             [&](const std::string& what) { throw ParseError(name, line_no, what); });
    records.push_back(r);
  }
  if (in.bad()) throw ParseError(name, 0, "read error");
  return records;
}

/// Reads the MOTChallenge file at `path`; see parse_mot_txt.
inline std::vector<MotRecord> read_mot_txt(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "cannot open file");
  return parse_mot_txt(in, path);
}

/// Writes `records` as MOTChallenge lines, every number in its shortest exact form.
inline void write_mot_txt(std::ostream& out, const std::vector<MotRecord>& records) {
  using detail::format_number;
  for (const MotRecord& r : records) {
    out << format_number(r.frame) << ',' << format_number(r.id) << ',' << format_number(r.box.x)
        << ',' << format_number(r.box.y) << ',' << format_number(r.box.w) << ','
        << format_number(r.box.h) << ',' << format_number(r.conf) << ',' << format_number(r.x)
        << ',' << format_number(r.y) << ',' << format_number(r.z) << '\n';
  }
}

/// Writes `records` to the file at `path`; throws Error when it cannot be written.
inline void write_mot_txt(const std::string& path, const std::vector<MotRecord>& records) {
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot open file for writing");
  write_mot_txt(out, records);
  out.close();  // the last buffered bytes are written here, and may fail here
  if (!out) throw Error(path + ": write failed");
}

/// The ground-truth boxes of `records`. As in MOTChallenge (and TrackEval), a box whose conf
/// column, truncated to an integer, is 0 is not evaluated.
inline FrameBoxes ground_truth_boxes(const std::vector<MotRecord>& records) {
  std::vector<TrackedBox> boxes;
  boxes.reserve(records.size());
  for (const MotRecord& r : records) {
    if (std::trunc(r.conf) != 0) boxes.push_back({r.frame, r.id, r.box});
  }
  return FrameBoxes(boxes);
}

/// The tracker boxes of `records`, all of them.
inline FrameBoxes tracker_boxes(const std::vector<MotRecord>& records) {
  std::vector<TrackedBox> boxes;
  boxes.reserve(records.size());
  for (const MotRecord& r : records) boxes.push_back({r.frame, r.id, r.box});
  return FrameBoxes(boxes);
}

/// Reads a ground-truth file and a tracker file into a sequence ready for evaluation.
/// Throws ParseError naming the file for what read_mot_txt rejects, and for a frame above
/// FrameBoxes::max_frames.
inline MotSequence read_mot_sequence(const std::string& gt_path, const std::string& tracker_path) {
  const auto boxes = [](const std::string& path, auto make) {
    const std::vector<MotRecord> records = read_mot_txt(path);
    try {
      return make(records);
    } catch (const InvalidArgument& e) {
      throw ParseError(path, 0, e.what());
    }
  };
  FrameBoxes gt = boxes(gt_path, ground_truth_boxes);
  FrameBoxes tracker = boxes(tracker_path, tracker_boxes);
  return MotSequence(std::move(gt), std::move(tracker));
}

}  // namespace agrimot::io
