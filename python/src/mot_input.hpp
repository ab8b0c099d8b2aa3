#pragma once
/// \file
/// MOTChallenge boxes from a file (str or os.PathLike) or from an (N, 6..10) array with the
/// file's columns, for agrimot.evaluate_mot and the counting metrics.
#include <pybind11/pybind11.h>
#include <string>
#include <vector>
#include "agrimot/eval/frame_boxes.hpp"
#include "agrimot/eval/mot_sequence.hpp"
#include "agrimot/io/mot_txt.hpp"

namespace agrimot_python {

namespace py = pybind11;

/// One side of a sequence as given: its records, and the file they came from ("" for an array).
struct MotSource {
  std::vector<agrimot::io::MotRecord> records;
  std::string path;
};

/// The most rows an array may have: 2^26 (a file has no limit but its length).
constexpr std::size_t max_mot_rows = std::size_t{1} << 26;

/// The records of `source`: a str, bytes or os.PathLike names a MOTChallenge file (read with the
/// GIL released; ParseError naming the file and line for what agrimot::io::read_mot_txt rejects,
/// a missing file included); anything else is read as an array of rows frame, id, x, y, w, h
/// [, conf, x, y, z], any real dtype, with the file reader's rules (frames integers >= 1, ids
/// integers, w and h >= 0, finite values, an id once per frame; conf defaults to 1, world
/// coordinates to -1), each fault an InvalidArgument naming `name` and the row.
MotSource mot_source(py::handle source, const char* name);

/// Ground truth and tracker of one sequence as agrimot-eval pairs them: frames renumbered 1, 2,
/// ... in order, without the frame numbers neither side uses (exact for every metric of a whole
/// sequence), ground-truth rows whose conf truncates to 0 left out. A fault found on building
/// the boxes is a ParseError naming the file, or an InvalidArgument for an array.
agrimot::MotSequence mot_sequence(MotSource gt, MotSource tracker);

/// The ground-truth boxes of `gt` with their frame numbers as given (conf 0 rows left out).
agrimot::FrameBoxes ground_truth_frames(const MotSource& gt);

}  // namespace agrimot_python
