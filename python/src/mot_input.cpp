// MOTChallenge boxes from files or numpy arrays, with the rules of the file reader.
#include "mot_input.hpp"

#include <pybind11/numpy.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "agrimot/core/error.hpp"
#include "arrays.hpp"

namespace agrimot_python {

using agrimot::InvalidArgument;
using agrimot::io::MotRecord;

namespace {

/// Whether `obj` names a file (str, bytes or os.PathLike) rather than holding rows.
bool is_path(py::handle obj) {
  return py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) ||
         py::hasattr(obj, "__fspath__");
}

/// The records of an (N, 6..10) array, checked row by row as parse_mot_line checks a line.
std::vector<MotRecord> array_records(py::handle source, const std::string& name) {
  py::array a = py::array::ensure(source);
  if (!a) throw py::type_error(name + " must be a file path or an array of rows");
  const char kind = a.dtype().kind();
  if (a.size() > 0 && kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f') {
    throw py::type_error(name + " must be a file path or an array of numbers, not dtype " +
                         std::string(py::str(a.dtype())));
  }
  if (a.ndim() != 2 || a.shape(1) < 6 || a.shape(1) > 10) {
    throw InvalidArgument(name + " must be a file path or an array of shape (N, 6..10) (frame, " +
                          "id, x, y, w, h[, conf, x, y, z]), not " + shape_text(a));
  }
  if (static_cast<std::size_t>(a.shape(0)) > max_mot_rows) {
    throw InvalidArgument(name + ": " + std::to_string(a.shape(0)) + " rows exceed the limit of " +
                          std::to_string(max_mot_rows));
  }
  const Float64Array v = as_float64(a, name.c_str());
  const auto rows = static_cast<std::size_t>(v.shape(0));
  const auto cols = static_cast<std::size_t>(v.shape(1));
  std::vector<MotRecord> out(rows);
  agrimot::io::detail::FirstAppearance seen;
  for (std::size_t i = 0; i < rows; ++i) {
    const double* row = v.data() + i * cols;
    const std::string where = name + " row " + std::to_string(i);
    double f[10] = {0, 0, 0, 0, 0, 0, 1, -1, -1, -1};
    for (std::size_t c = 0; c < cols; ++c) {
      if (!std::isfinite(row[c])) {
        throw InvalidArgument(where + ": column " + std::to_string(c) + " is not finite");
      }
      f[c] = row[c];
    }
    agrimot::io::detail::check_mot_values(f, [&](std::size_t, const std::string& what) {
      throw InvalidArgument(where + ": " + what);
    });
    MotRecord& r = out[i];
    r = agrimot::io::detail::mot_record(f);
    seen.add(r, i, "in row",
             [&](const std::string& what) { throw InvalidArgument(where + ": " + what); });
  }
  return out;
}

/// `make()`, its InvalidArgument a ParseError naming the file when the records came from one.
template <class Make>
agrimot::FrameBoxes boxes_of(const MotSource& s, const Make& make) {
  try {
    return make();
  } catch (const InvalidArgument& e) {
    if (s.path.empty()) throw;
    throw agrimot::ParseError(s.path, 0, e.what());
  }
}

}  // namespace

MotSource mot_source(py::handle source, const char* name) {
  MotSource s;
  if (is_path(source)) {
    s.path = py::module_::import("os").attr("fsdecode")(source).cast<std::string>();
    py::gil_scoped_release release;
    s.records = agrimot::io::read_mot_txt(s.path);
    return s;
  }
  s.records = array_records(source, name);
  return s;
}

agrimot::MotSequence mot_sequence(MotSource gt, MotSource tracker) {
  std::vector<std::size_t> frames;
  frames.reserve(gt.records.size() + tracker.records.size());
  for (const MotSource* side : {&gt, &tracker}) {
    for (const MotRecord& r : side->records) frames.push_back(r.frame);
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  for (MotSource* side : {&gt, &tracker}) {
    for (MotRecord& r : side->records) {
      r.frame = static_cast<std::size_t>(std::lower_bound(frames.begin(), frames.end(), r.frame) -
                                         frames.begin()) +
                1;
    }
  }
  agrimot::FrameBoxes g = boxes_of(gt, [&] { return agrimot::io::ground_truth_boxes(gt.records); });
  agrimot::FrameBoxes t =
      boxes_of(tracker, [&] { return agrimot::io::tracker_boxes(tracker.records); });
  return agrimot::MotSequence(std::move(g), std::move(t));
}

agrimot::FrameBoxes ground_truth_frames(const MotSource& gt) {
  return boxes_of(gt, [&] { return agrimot::io::ground_truth_boxes(gt.records); });
}

}  // namespace agrimot_python
