// agrimot.evaluate_mot, agrimot.evaluate_mot_sequences (HOTA, CLEAR-MOT, identity: the numbers and
// names agrimot-eval writes) and the counting errors of the paper (MPE, MAPE).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/eval/counting.hpp"
#include "agrimot/eval/mot_metrics.hpp"
#include "agrimot/io/mot_metrics_json.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "mot_input.hpp"

namespace agrimot_python {
namespace {

using agrimot::InvalidArgument;

/// The Python value of a JSON value: numbers stay int or float, arrays become lists.
py::object python_of(const nlohmann::ordered_json& j) {
  if (j.is_number_unsigned()) return py::int_(j.get<std::uint64_t>());
  if (j.is_number_integer()) return py::int_(j.get<std::int64_t>());
  if (j.is_number_float()) return py::float_(j.get<double>());
  if (j.is_boolean()) return py::bool_(j.get<bool>());
  if (j.is_string()) return py::str(j.get<std::string>());
  if (j.is_array()) {
    py::list out;
    for (const auto& v : j) out.append(python_of(v));
    return std::move(out);
  }
  if (j.is_object()) {
    py::dict out;
    for (const auto& [key, v] : j.items()) out[py::str(key)] = python_of(v);
    return std::move(out);
  }
  return py::none();
}

/// The metrics of a result, as agrimot-eval writes them.
py::dict metrics_dict(const agrimot::MotResult& r) {
  return python_of(agrimot::io::mot_result_json(r));
}

/// The metrics of one ground-truth / tracker pair, evaluated with the GIL released.
agrimot::MotResult evaluate_pair(py::handle gt, py::handle tracker) {
  MotSource g = mot_source(gt, "gt");
  MotSource t = mot_source(tracker, "tracker");
  py::gil_scoped_release release;
  return agrimot::evaluate_mot(mot_sequence(std::move(g), std::move(t)));
}

/// agrimot.evaluate_mot.
py::dict evaluate_mot_py(const py::object& gt, const py::object& tracker) {
  return metrics_dict(evaluate_pair(gt, tracker));
}

/// agrimot.evaluate_mot_sequences: each pair in the order given, then all combined.
py::dict evaluate_mot_sequences_py(const py::object& sequences) {
  std::vector<std::pair<std::string, py::object>> pairs;
  if (py::isinstance<py::dict>(sequences)) {
    for (const auto& item : py::reinterpret_borrow<py::dict>(sequences)) {
      pairs.emplace_back(py::str(item.first), py::reinterpret_borrow<py::object>(item.second));
    }
  } else if (py::isinstance<py::list>(sequences) || py::isinstance<py::tuple>(sequences)) {
    std::size_t i = 0;
    for (const py::handle item : sequences) {
      pairs.emplace_back(std::to_string(i++), py::reinterpret_borrow<py::object>(item));
    }
  } else {
    throw py::type_error(
        "sequences must be a dict {name: (gt, tracker)} or a list of (gt, tracker) pairs");
  }
  if (pairs.empty()) throw InvalidArgument("evaluate_mot_sequences: no sequence given");
  py::dict per_sequence;
  std::vector<agrimot::MotResult> results;
  for (const auto& [name, pair] : pairs) {
    if (!(py::isinstance<py::tuple>(pair) || py::isinstance<py::list>(pair)) ||
        py::len(pair) != 2) {
      throw py::type_error("sequence '" + name + "' must be a (gt, tracker) pair");
    }
    const py::sequence both = py::reinterpret_borrow<py::sequence>(pair);
    results.push_back(evaluate_pair(both[0], both[1]));
    per_sequence[py::str(name)] = metrics_dict(results.back());
  }
  py::dict out;
  out["sequences"] = per_sequence;
  out["combined"] = metrics_dict(agrimot::combine_mot(results));
  return out;
}

/// A (n,) array of counts as ints.
std::vector<int> counts_of(py::handle counts, const char* name) {
  py::array a = py::array::ensure(counts);
  if (!a) throw py::type_error(std::string(name) + " must be an array of counts");
  require_shape(a, name, {-1});
  const auto c = as_int64(a, name);
  std::vector<int> out(static_cast<std::size_t>(c.size()));
  for (py::ssize_t i = 0; i < c.size(); ++i) {
    const std::int64_t v = c.at(i);
    if (v < 0 || v > std::numeric_limits<int>::max()) {
      throw InvalidArgument(std::string(name) + "[" + std::to_string(i) +
                            "] = " + std::to_string(v) + " is not a count (0 to 2^31 - 1)");
    }
    out[static_cast<std::size_t>(i)] = static_cast<int>(v);
  }
  return out;
}

/// agrimot.count_errors.
py::dict count_errors_py(const py::object& actual, const py::object& predicted) {
  const agrimot::CountErrors e =
      agrimot::count_errors(counts_of(actual, "actual"), counts_of(predicted, "predicted"));
  py::dict out;
  out["MPE"] = e.mpe;
  out["MAPE"] = e.mape;
  out["frames"] = e.frames;
  return out;
}

/// agrimot.seen_object_counts.
py::array_t<std::int64_t> seen_object_counts_py(const py::object& gt) {
  const agrimot::FrameBoxes boxes = ground_truth_frames(mot_source(gt, "gt"));
  const std::vector<int> counts = agrimot::seen_object_counts(boxes);
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(counts.size()));
  for (std::size_t i = 0; i < counts.size(); ++i) {
    out.mutable_at(static_cast<py::ssize_t>(i)) = counts[i];
  }
  return out;
}

}  // namespace

void bind_metrics(py::module_& m) {
  m.def("evaluate_mot", &evaluate_mot_py, py::arg("gt"), py::arg("tracker"), R"doc(
HOTA, CLEAR-MOT and identity metrics of one sequence, computed as TrackEval computes them.

The same numbers under the same names as agrimot-eval writes for a sequence: HOTA, DetA, AssA,
LocA, DetRe, DetPr, AssRe, AssPr, HOTA(0), LocA(0), OWTA, MOTA, MOTP, MODA, IDSW, FP, FN, MT, PT,
ML, Frag, IDF1, IDP, IDR, IDTP, IDFP, IDFN (scores as fractions in [0, 1], counts as int), and
HOTA_alpha, DetA_alpha, AssA_alpha (lists of the 19 values at alpha = 0.05, 0.10, ..., 0.95;
HOTA and the others are their means). A score that is undefined (no box on either side) is
NaN where agrimot-eval writes null. Ground-truth rows whose conf column truncates to 0 are not
evaluated, as in MOTChallenge. Releases the GIL while it reads files and evaluates.

Parameters
----------
gt, tracker : str or os.PathLike or array_like
    A MOTChallenge text file (frame,id,x,y,w,h,conf,x,y,z per line), or an array of shape
    (N, 6..10) with its columns: frame (integer >= 1), id (integer), box x, y, w, h (pixels,
    w, h >= 0)[, conf (default 1), world x, y, z]. Each id at most once per frame.

Returns
-------
dict
    The metrics, keys in agrimot-eval's (and TrackEval's) order.

Raises
------
agrimot.ParseError
    For a file that cannot be opened (a missing one included) or is malformed; names the file
    and line.
agrimot.InvalidArgument
    For an array of another shape, over 2**26 rows, or a row that breaks the rules above.
TypeError
    For an array of a dtype that is not real.
)doc");
  m.def("evaluate_mot_sequences", &evaluate_mot_sequences_py, py::arg("sequences"), R"doc(
The metrics of several sequences and of all of them together, as agrimot-eval --gt-dir writes.

Each family is combined as TrackEval combines it (HOTA from summed TP, FN, FP and TP-weighted
AssA per alpha; CLEAR and identity from summed counts), which is not the mean of the sequences'
values. Releases the GIL while it reads files and evaluates.

Parameters
----------
sequences : dict or list
    {name: (gt, tracker)}, or a list of (gt, tracker) pairs (named '0', '1', ...); gt and
    tracker as agrimot.evaluate_mot takes them.

Returns
-------
dict
    {'sequences': {name: metrics}, 'combined': metrics}, each metrics dict as
    agrimot.evaluate_mot returns it.

Raises
------
agrimot.InvalidArgument, agrimot.ParseError, TypeError
    As agrimot.evaluate_mot, and for no sequence or an item that is not a pair.
)doc");
  m.def("count_errors", &count_errors_py, py::arg("actual"), py::arg("predicted"), R"doc(
Counting errors of the paper (eqs. 3-4): MPE and MAPE of predicted counts against actual ones.

MPE = 100/n sum (A - P) / A and MAPE = 100/n sum |A - P| / A over the n entries with A > 0 (an
entry with A = 0 has no percentage error and is left out). Positive MPE means under-counting.
The entries are frames of one sequence (agrimot.seen_object_counts gives A per frame) or plants.

Parameters
----------
actual, predicted : array_like of int, shape (n,)
    Counts, >= 0: integers, or floats that are whole numbers.

Returns
-------
dict
    {'MPE': float, 'MAPE': float, 'frames': n}, percent; both NaN when no A is > 0.

Raises
------
agrimot.InvalidArgument
    For lengths that differ, a count that is negative, beyond 2**31 - 1 or not a whole number,
    or not 1-D.
TypeError
    For a dtype that is not real.
)doc");
  m.def("seen_object_counts", &seen_object_counts_py, py::arg("gt"), R"doc(
The actual count of every frame: the distinct ground-truth ids seen in frames 1 ... t.

Parameters
----------
gt : str or os.PathLike or array_like
    MOTChallenge ground truth, as agrimot.evaluate_mot takes it (rows whose conf truncates to 0
    left out). Frames are numbered as given.

Returns
-------
numpy.ndarray of int64, shape (last frame,)
    Entry t - 1 is the count after frame t.

Raises
------
agrimot.ParseError, agrimot.InvalidArgument, TypeError
    As agrimot.evaluate_mot, and for a frame above 2**24.
)doc");
}

}  // namespace agrimot_python
