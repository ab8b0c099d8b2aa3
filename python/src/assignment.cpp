// agrimot.linear_sum_assignment, scipy.optimize.linear_sum_assignment's signature and semantics on
// agrimot::solve_assignment, and agrimot.sparse_assignment, the same solver on a matrix given by
// its allowed pairs (solve_assignment(SparseCost)), for gated problems.
#include <Python.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "agrimot/assign/assignment.hpp"
#include "agrimot/assign/detail/cost_check.hpp"
#include "agrimot/assign/solve_assignment.hpp"
#include "agrimot/assign/sparse_cost.hpp"
#include "agrimot/core/error.hpp"
#include "arrays.hpp"
#include "bindings.hpp"

namespace py = pybind11;

namespace agrimot_python {
namespace {

using RowMajorMap =
    Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
using ColMajorMap =
    Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor>>;
using IndexArray = py::array_t<std::int64_t>;
using Entry = agrimot::SparseCost::Entry;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double max_abs_cost = agrimot::detail::max_abs_cost;

/// bool(obj), as scipy reads `maximize`.
bool truth(py::handle obj) {
  const int value = PyObject_IsTrue(obj.ptr());
  if (value < 0) throw py::error_already_set();
  return value != 0;
}

/// `n` as an int, the solver's index type; throws InvalidArgument beyond it.
int checked_extent(long long n, const std::string& what) {
  if (n > std::numeric_limits<int>::max()) {
    throw agrimot::InvalidArgument(what + " " + std::to_string(n) + " exceeds " +
                                   std::to_string(std::numeric_limits<int>::max()));
  }
  return static_cast<int>(n);
}

/// Rethrows an error of solve_assignment under the name of the Python function.
[[noreturn]] void rethrow_as(const agrimot::InvalidArgument& e, const char* function) {
  const std::string message = e.what();
  const std::string prefix = "solve_assignment: ";
  if (message.compare(0, prefix.size(), prefix) != 0) throw;
  throw agrimot::InvalidArgument(function + (": " + message.substr(prefix.size())));
}

/// What is wrong with a cost `x` the solver cannot take, for messages.
const char* invalid_cost_text(double x) {
  return std::isnan(x)   ? "is NaN"
         : std::isinf(x) ? (x > 0 ? "is +inf" : "is -inf")
                         : "is beyond +-1e300";
}

/// The costs allowed, for messages.
const char* allowed_costs_text(bool maximise) {
  return maximise ? "; with maximize=True costs must be finite with |c| <= 1e300, or -inf for a "
                    "forbidden pair"
                  : "; costs must be finite with |c| <= 1e300, or +inf for a forbidden pair";
}

/// The cost the solver minimises for `x`, given with maximize=True: -x, and +inf (forbidden) for
/// -inf, as scipy negates the matrix. False for NaN, +inf and |x| > 1e300.
bool maximised_cost(double x, double& out) {
  if (x == -inf) {
    out = inf;
    return true;
  }
  out = -x;
  return std::abs(x) <= max_abs_cost;
}

// --- linear_sum_assignment ------------------------------------------------------------------

/// Writes maximised_cost of the rows x cols matrix at `src` (element strides src_row, src_col)
/// to `dst` (element strides dst_row, dst_col), visiting `dst` in its storage order; src and dst
/// may be the same storage.
void negate_costs(const double* src, std::ptrdiff_t src_row, std::ptrdiff_t src_col, double* dst,
                  std::ptrdiff_t dst_row, std::ptrdiff_t dst_col, std::ptrdiff_t rows,
                  std::ptrdiff_t cols) {
  const auto one = [&](std::ptrdiff_t i, std::ptrdiff_t j) {
    const double x = src[i * src_row + j * src_col];
    if (!maximised_cost(x, dst[i * dst_row + j * dst_col])) {
      throw agrimot::InvalidArgument("linear_sum_assignment: cost(" + std::to_string(i) + ", " +
                                     std::to_string(j) + ") " + invalid_cost_text(x) +
                                     allowed_costs_text(true));
    }
  };
  if (dst_row == 1) {
    for (std::ptrdiff_t j = 0; j < cols; ++j) {
      for (std::ptrdiff_t i = 0; i < rows; ++i) one(i, j);
    }
  } else {
    for (std::ptrdiff_t i = 0; i < rows; ++i) {
      for (std::ptrdiff_t j = 0; j < cols; ++j) one(i, j);
    }
  }
}

/// Element strides (row, col) of a float64 array.
std::pair<std::ptrdiff_t, std::ptrdiff_t> element_strides(const py::array& a) {
  const auto item = static_cast<std::ptrdiff_t>(sizeof(double));
  return {static_cast<std::ptrdiff_t>(a.strides(0)) / item,
          static_cast<std::ptrdiff_t>(a.strides(1)) / item};
}

/// (row_ind, col_ind) of a full assignment of min(rows, cols) pairs, sorted by row; throws
/// InvalidArgument("cost matrix is infeasible") when forbidden pairs left fewer.
py::tuple full_assignment_indices(const agrimot::Assignment& result, int rows, int cols) {
  const int pairs = std::min(rows, cols);
  IndexArray row_ind(pairs);
  IndexArray col_ind(pairs);
  std::int64_t* r = row_ind.mutable_data();
  std::int64_t* c = col_ind.mutable_data();
  int k = 0;
  for (int i = 0; i < rows && k < pairs; ++i) {
    const int j = result.row_to_col[static_cast<std::size_t>(i)];
    if (j < 0) continue;
    r[k] = i;
    c[k] = j;
    ++k;
  }
  if (k < pairs) throw agrimot::InvalidArgument("cost matrix is infeasible");
  return py::make_tuple(std::move(row_ind), std::move(col_ind));
}

py::tuple linear_sum_assignment(const py::object& cost_matrix, const py::object& maximize) {
  const bool maximise = truth(maximize);
  // A list is read as float64 at once, as scipy reads it; an array is checked first.
  const py::array given = py::isinstance<py::array>(cost_matrix)
                              ? py::reinterpret_borrow<py::array>(cost_matrix)
                              : from_any_as_float64(cost_matrix, false);
  if (given.ndim() != 2) {
    throw agrimot::InvalidArgument("linear_sum_assignment: expected a matrix (2-D array), got a " +
                                   std::to_string(given.ndim()) + "-D array of shape " +
                                   shape_text(given));
  }
  require_real_dtype(given, "cost_matrix");
  const int rows = checked_extent(given.shape(0), "linear_sum_assignment: cost_matrix's rows");
  const int cols = checked_extent(given.shape(1), "linear_sum_assignment: cost_matrix's columns");
  if (rows == 0 || cols == 0) return py::make_tuple(IndexArray(0), IndexArray(0));

  // The solver works in place on row-major storage with rows <= cols, and on column-major storage
  // with rows >= cols (the row-major storage of the transpose); a copy, when one is needed, is
  // made in that layout.
  py::array a = as_float64_contiguous(given, "cost_matrix", rows > cols);
  const bool c_order = (a.flags() & py::array::c_style) != 0;
  const bool f_order = (a.flags() & py::array::f_style) != 0;
  const bool fortran = rows > cols ? f_order : !c_order;
  // With maximize=True the solver gets the negated costs: in place in an array of ours (a copy,
  // or the array numpy made of a list), else in a new array in the solver's layout.
  const bool negate_in_place = maximise && !a.is(cost_matrix);
  const bool negate_to_new = maximise && !negate_in_place;
  py::array negated = a;
  if (negate_to_new) {
    require_allocatable(a.size(), sizeof(double), "cost_matrix");
    const std::vector<py::ssize_t> shape{rows, cols};
    if (rows > cols) {
      negated = py::array_t<double, py::array::f_style>(shape);
    } else {
      negated = py::array_t<double, py::array::c_style>(shape);
    }
  }
  const double* src = static_cast<const double*>(a.data());
  const auto [src_row, src_col] = element_strides(a);
  double* dst = maximise ? static_cast<double*>(negated.mutable_data()) : nullptr;
  const auto [dst_row, dst_col] = element_strides(negated);
  const bool dst_fortran = negate_to_new ? rows > cols : fortran;

  agrimot::Assignment result;
  {
    py::gil_scoped_release release;
    try {
      const double* c = src;
      if (maximise) {
        negate_costs(src, src_row, src_col, dst, dst_row, dst_col, rows, cols);
        c = dst;
      }
      result = dst_fortran ? agrimot::solve_assignment(ColMajorMap(c, rows, cols))
                           : agrimot::solve_assignment(RowMajorMap(c, rows, cols));
    } catch (const agrimot::InvalidArgument& e) {
      rethrow_as(e, "linear_sum_assignment");
    }
  }
  return full_assignment_indices(result, rows, cols);
}

// --- sparse_assignment ----------------------------------------------------------------------

/// The pairs of a sparse problem, as given: index and cost arrays, and the matrix's extents.
struct SparseInput {
  py::array rows;   ///< int64 or uint64, 1-D, C-contiguous
  py::array cols;   ///< int64 or uint64, 1-D, C-contiguous
  py::array costs;  ///< float64, 1-D, contiguous
  bool rows_unsigned = false;
  bool cols_unsigned = false;
  int n_rows = 0;
  int n_cols = 0;
};

/// One extent of `shape`, a non-negative integer that fits int.
int shape_extent(py::handle value, const char* what) {
  PyObject* index = PyNumber_Index(value.ptr());
  if (index == nullptr) {
    PyErr_Clear();
    throw py::type_error(std::string("sparse_assignment: shape's ") + what +
                         " must be an integer, not " +
                         std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  }
  int overflow = 0;
  const long long n = PyLong_AsLongLongAndOverflow(index, &overflow);
  Py_DECREF(index);
  if (overflow < 0 || (overflow == 0 && n < 0)) {
    throw agrimot::InvalidArgument(std::string("sparse_assignment: shape's ") + what +
                                   " must not be negative");
  }
  if (overflow > 0) {
    throw agrimot::InvalidArgument(std::string("sparse_assignment: shape's ") + what + " exceeds " +
                                   std::to_string(std::numeric_limits<int>::max()));
  }
  return checked_extent(n, std::string("sparse_assignment: shape's ") + what);
}

/// A 1-D array of integer indices as int64 (signed dtypes) or uint64 (unsigned ones), C-contiguous;
/// an empty array of any real dtype (np.array([]) is float64) is taken as empty int64.
py::array index_array(const py::array& a, const char* name) {
  const char kind = a.dtype().kind();
  const bool empty = a.size() == 0 && (kind == 'f' || kind == 'b');
  if (kind != 'i' && kind != 'u' && !empty) {
    throw py::type_error(std::string("sparse_assignment: ") + name +
                         " must hold integers, not dtype " + std::string(py::str(a.dtype())));
  }
  using Signed = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
  using Unsigned = py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>;
  if (kind == 'u') {
    if (!Unsigned::check_(a)) require_allocatable(a.size(), sizeof(std::uint64_t), name);
    return Unsigned::ensure(a);
  }
  if (!Signed::check_(a)) require_allocatable(a.size(), sizeof(std::int64_t), name);
  return Signed::ensure(a);
}

/// Checks the three arrays and the shape of sparse_assignment(rows, cols, costs, shape).
SparseInput sparse_input(const py::object& rows, const py::object& cols, const py::object& costs,
                         const py::object& shape) {
  const char* names[3] = {"rows", "cols", "costs"};
  const py::object objects[3] = {rows, cols, costs};
  py::array arrays[3];
  for (int k = 0; k < 3; ++k) {
    // A list of costs is read as float64 at once (Python ints beyond int64 too).
    arrays[k] = k == 2 ? as_float64_contiguous(objects[k], names[k], false)
                       : as_array(objects[k], names[k]);
    if (arrays[k].ndim() != 1) {
      throw agrimot::InvalidArgument(std::string("sparse_assignment: ") + names[k] +
                                     " must be a 1-D array, not one of shape " +
                                     shape_text(arrays[k]));
    }
  }
  if (arrays[1].size() != arrays[0].size() || arrays[2].size() != arrays[0].size()) {
    throw agrimot::InvalidArgument(
        "sparse_assignment: rows, cols and costs must have the same length, not " +
        std::to_string(arrays[0].size()) + ", " + std::to_string(arrays[1].size()) + " and " +
        std::to_string(arrays[2].size()));
  }
  if (!py::isinstance<py::sequence>(shape) || py::isinstance<py::str>(shape)) {
    throw py::type_error("sparse_assignment: shape must be a pair (n_rows, n_cols)");
  }
  const auto extents = py::reinterpret_borrow<py::sequence>(shape);
  if (extents.size() != 2) {
    throw agrimot::InvalidArgument(
        "sparse_assignment: shape must be a pair (n_rows, n_cols), not " +
        std::to_string(extents.size()) + " values");
  }
  SparseInput in;
  in.n_rows = shape_extent(extents[0], "n_rows");
  in.n_cols = shape_extent(extents[1], "n_cols");
  // The entries are copied into the solver's list (16 bytes each) and sorted (a few int each).
  require_allocatable(arrays[0].size(), 32, "sparse_assignment's pairs");
  in.rows = index_array(arrays[0], "rows");
  in.cols = index_array(arrays[1], "cols");
  // Read here: with the GIL released, no Python object may be made (dtype() makes one).
  in.rows_unsigned = in.rows.dtype().kind() == 'u';
  in.cols_unsigned = in.cols.dtype().kind() == 'u';
  require_real_dtype(arrays[2], "costs");
  in.costs = as_float64_contiguous(arrays[2], "costs", false);
  return in;
}

/// Index k of the 1-D int64 (uint64 when `is_unsigned`) array at `data`, checked to lie in
/// [0, extent); `name` names the array, `axis` what it indexes.
int index_at(const void* data, bool is_unsigned, py::ssize_t k, int extent, const char* name,
             const char* axis) {
  std::string value;
  if (is_unsigned) {
    const std::uint64_t u = static_cast<const std::uint64_t*>(data)[k];
    if (u < static_cast<std::uint64_t>(extent)) return static_cast<int>(u);
    value = std::to_string(u);
  } else {
    const std::int64_t i = static_cast<const std::int64_t*>(data)[k];
    if (i >= 0 && i < extent) return static_cast<int>(i);
    value = std::to_string(i);
  }
  throw agrimot::InvalidArgument("sparse_assignment: " + std::string(name) + "[" +
                                 std::to_string(k) + "] = " + value + " is outside 0 <= " + axis +
                                 " < " + std::to_string(extent));
}

/// The listed pairs as the solver's entries, checked: indices in range, costs finite with
/// |c| <= 1e300 or the forbidden infinity (+inf; -inf under maximize, the costs then negated).
std::vector<Entry> sparse_entries(const SparseInput& in, bool maximise) {
  const py::ssize_t n = in.costs.size();
  const double* costs = static_cast<const double*>(in.costs.data());
  std::vector<Entry> entries(static_cast<std::size_t>(n));
  for (py::ssize_t k = 0; k < n; ++k) {
    Entry& e = entries[static_cast<std::size_t>(k)];
    e.row = index_at(in.rows.data(), in.rows_unsigned, k, in.n_rows, "rows", "row");
    e.col = index_at(in.cols.data(), in.cols_unsigned, k, in.n_cols, "cols", "col");
    const double x = costs[k];
    bool ok = true;
    if (maximise) {
      ok = maximised_cost(x, e.cost);
    } else {
      e.cost = x;
      ok = std::abs(x) <= max_abs_cost || x == inf;
    }
    if (!ok) {
      throw agrimot::InvalidArgument("sparse_assignment: costs[" + std::to_string(k) + "] " +
                                     invalid_cost_text(x) + allowed_costs_text(maximise));
    }
  }
  return entries;
}

/// Sorted distinct values of one index of the entries (rows when `of_rows`, else columns), and
/// the entries relabelled to their positions among them: an order-preserving renumbering that
/// drops the rows (or columns) no pair names, so that work and memory follow the pairs and not
/// the shape.
std::vector<int> compress(std::vector<Entry>& entries, bool of_rows) {
  std::vector<int> labels(entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    labels[k] = of_rows ? entries[k].row : entries[k].col;
  }
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  for (Entry& e : entries) {
    int& index = of_rows ? e.row : e.col;
    index =
        static_cast<int>(std::lower_bound(labels.begin(), labels.end(), index) - labels.begin());
  }
  return labels;
}

/// Throws InvalidArgument for a pair listed twice (forbidden or not), named by `row_label` and
/// `col_label` (the caller's indices). Counting sort of the entries by row, then one pass over
/// each row's columns: O(pairs + rows + cols).
void require_distinct_pairs(const std::vector<Entry>& entries, int rows, int cols,
                            const std::vector<int>& row_labels,
                            const std::vector<int>& col_labels) {
  std::vector<int> start(static_cast<std::size_t>(rows) + 1, 0);
  for (const Entry& e : entries) ++start[static_cast<std::size_t>(e.row) + 1];
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  std::vector<int> by_row(entries.size());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    by_row[static_cast<std::size_t>(fill[static_cast<std::size_t>(entries[k].row)]++)] =
        static_cast<int>(k);
  }
  std::vector<int> seen(static_cast<std::size_t>(cols), -1);
  for (int i = 0; i < rows; ++i) {
    for (int s = start[static_cast<std::size_t>(i)]; s < start[static_cast<std::size_t>(i) + 1];
         ++s) {
      const int j = entries[static_cast<std::size_t>(by_row[static_cast<std::size_t>(s)])].col;
      int& last = seen[static_cast<std::size_t>(j)];
      if (last == i) {
        const int r = row_labels.empty() ? i : row_labels[static_cast<std::size_t>(i)];
        const int c = col_labels.empty() ? j : col_labels[static_cast<std::size_t>(j)];
        throw agrimot::InvalidArgument("sparse_assignment: pair (" + std::to_string(r) + ", " +
                                       std::to_string(c) + ") is listed twice");
      }
      last = i;
    }
  }
}

/// The solver's answer for the listed pairs, as (row, col) pairs in row order, in the caller's
/// indices.
struct SparseAnswer {
  std::vector<int> rows;
  std::vector<int> cols;
};

SparseAnswer solve_sparse(const SparseInput& in, bool maximise) {
  std::vector<Entry> entries = sparse_entries(in, maximise);
  // A shape far larger than the pairs (a million tracks named by three pairs) is renumbered to
  // the rows and columns the pairs name; otherwise the pairs go to the solver as they are.
  const auto pairs = static_cast<long long>(entries.size());
  const bool compressed =
      static_cast<long long>(in.n_rows) + static_cast<long long>(in.n_cols) > 8 * pairs + 4096;
  std::vector<int> row_labels;
  std::vector<int> col_labels;
  agrimot::SparseCost cost;
  cost.rows = in.n_rows;
  cost.cols = in.n_cols;
  if (compressed) {
    row_labels = compress(entries, true);
    col_labels = compress(entries, false);
    cost.rows = static_cast<int>(row_labels.size());
    cost.cols = static_cast<int>(col_labels.size());
  }
  require_distinct_pairs(entries, cost.rows, cost.cols, row_labels, col_labels);
  cost.entries = std::move(entries);
  agrimot::Assignment result;
  try {
    result = agrimot::solve_assignment(cost);
  } catch (const agrimot::InvalidArgument& e) {
    rethrow_as(e, "sparse_assignment");
  }
  SparseAnswer answer;
  for (int i = 0; i < cost.rows; ++i) {
    const int j = result.row_to_col[static_cast<std::size_t>(i)];
    if (j < 0) continue;
    answer.rows.push_back(compressed ? row_labels[static_cast<std::size_t>(i)] : i);
    answer.cols.push_back(compressed ? col_labels[static_cast<std::size_t>(j)] : j);
  }
  return answer;
}

py::tuple sparse_assignment(const py::object& rows, const py::object& cols, const py::object& costs,
                            const py::object& shape, const py::object& maximize) {
  const bool maximise = truth(maximize);
  SparseInput in;
  if (cols.is_none() && costs.is_none() && shape.is_none()) {
    if (!py::hasattr(rows, "tocoo")) {
      throw py::type_error(
          "sparse_assignment takes rows, cols, costs and shape, or one scipy.sparse matrix (an "
          "object with tocoo()); for a dense array, use linear_sum_assignment");
    }
    const py::object coo = rows.attr("tocoo")();
    in = sparse_input(coo.attr("row"), coo.attr("col"), coo.attr("data"), coo.attr("shape"));
  } else if (cols.is_none() || costs.is_none() || shape.is_none()) {
    throw py::type_error(
        "sparse_assignment takes rows, cols, costs and shape, or one scipy.sparse matrix");
  } else {
    in = sparse_input(rows, cols, costs, shape);
  }
  SparseAnswer answer;
  {
    py::gil_scoped_release release;
    answer = solve_sparse(in, maximise);
  }
  const auto n = static_cast<py::ssize_t>(answer.rows.size());
  IndexArray row_ind(n);
  IndexArray col_ind(n);
  std::copy(answer.rows.begin(), answer.rows.end(), row_ind.mutable_data());
  std::copy(answer.cols.begin(), answer.cols.end(), col_ind.mutable_data());
  return py::make_tuple(std::move(row_ind), std::move(col_ind));
}

constexpr const char* linear_sum_assignment_doc = R"doc(
linear_sum_assignment(cost_matrix, maximize=False) -> tuple[numpy.ndarray, numpy.ndarray]

Solve the linear sum assignment problem: scipy.optimize.linear_sum_assignment's
signature and semantics on agrimot's solver.

Assigns each row of the cost matrix to a distinct column (each column to a distinct
row when there are fewer columns) so that the sum of the assigned costs is minimal
(maximal with ``maximize=True``). Releases the GIL while it solves.

Parameters
----------
cost_matrix : array_like, shape (n_rows, n_cols)
    Any shape, 0 x k and k x 0 too; any bool, integer or float (up to 64 bits) dtype,
    converted to float64 as numpy casts safely. C- or Fortran-ordered float64 arrays are
    solved in place; others (strided views, other dtypes) are copied once. ``+inf``
    marks a forbidden pair (``-inf`` with ``maximize=True``).
maximize : bool, optional
    Maximise the sum instead (the costs are negated, as scipy does). Default False.

Returns
-------
row_ind, col_ind : numpy.ndarray of int64
    The assigned pairs ``(row_ind[k], col_ind[k])``, ``min(n_rows, n_cols)`` of them,
    sorted by row; ``row_ind`` is ``arange(n_rows)`` when ``n_rows <= n_cols``. The total
    is ``cost_matrix[row_ind, col_ind].sum()``.

Raises
------
ValueError
    ``agrimot.InvalidArgument``: the input is not 2-D; it holds NaN, ``-inf`` (``+inf``
    with ``maximize=True``) or a finite cost with ``|c| > 1e300`` (scipy accepts those
    up to the largest double; agrimot keeps every sum of dual potentials far from
    overflow); or the forbidden pairs leave no assignment of ``min(n_rows, n_cols)`` pairs
    (message "cost matrix is infeasible", as scipy).
TypeError
    A dtype numpy does not cast safely to float64 (complex, object, str, float128).
MemoryError
    A copy that could not fit in memory (a view claiming 2**40 entries).

See Also
--------
sparse_assignment : the same problem given by its allowed pairs.

Examples
--------
>>> import numpy as np, agrimot
>>> cost = np.array([[4, 1, 3], [2, 0, 5], [3, 2, 2]])
>>> row_ind, col_ind = agrimot.linear_sum_assignment(cost)
>>> col_ind
array([1, 0, 2])
>>> int(cost[row_ind, col_ind].sum())
5
)doc";

constexpr const char* sparse_assignment_doc = R"doc(
sparse_assignment(rows, cols, costs, shape, *, maximize=False) -> tuple[numpy.ndarray, numpy.ndarray]
sparse_assignment(matrix, *, maximize=False) -> tuple[numpy.ndarray, numpy.ndarray]

Minimum-cost assignment of a matrix given by its allowed pairs (a gated problem).

The n_rows x n_cols matrix has cost ``costs[k]`` at ``(rows[k], cols[k])``; every pair
not listed is forbidden, as is a listed pair of cost ``+inf`` (``-inf`` with
``maximize=True``). The answer is a maximum-cardinality matching of minimum total cost
among those (maximum with ``maximize=True``): as many pairs as the allowed pairs permit,
never an error for a problem with no full assignment (the tracker's semantics: a track
with no detection in its gate stays unassigned). Work and memory grow with the listed
pairs and with the connected components they form, never with n_rows x n_cols: a
shape far larger than the pairs is renumbered to the rows and columns they name.
Releases the GIL while it solves.

Parameters
----------
rows, cols : array_like of int, shape (n_pairs,)
    Row and column index of each allowed pair, ``0 <= rows[k] < n_rows`` and
    ``0 <= cols[k] < n_cols``; each pair listed at most once.
costs : array_like of float, shape (n_pairs,)
    Cost of each pair: finite with ``|c| <= 1e300``, or the forbidden infinity.
shape : tuple of int
    ``(n_rows, n_cols)``, each non-negative.
matrix : scipy.sparse matrix or array (any format with ``tocoo()``)
    Instead of the four above: its explicitly stored entries are the allowed pairs, an
    explicit zero being an allowed pair of cost 0. Unlike
    scipy.sparse.csgraph.min_weight_full_bipartite_matching, explicit zeros are kept,
    infinite entries are forbidden pairs, no full matching is required, and duplicate
    COO entries are an error instead of being summed (call ``sum_duplicates()`` first).
maximize : bool, keyword-only
    Maximise the total instead (costs negated). Default False.

Returns
-------
row_ind, col_ind : numpy.ndarray of int64
    The assigned pairs, sorted by row; there may be fewer than ``min(n_rows, n_cols)``.

Raises
------
ValueError
    ``agrimot.InvalidArgument``: arrays not 1-D or of different lengths, an index out of
    range, a pair listed twice, a negative extent in shape, a NaN, ``-inf`` (``+inf``
    with ``maximize=True``) or ``|c| > 1e300`` cost.
TypeError
    Index arrays that do not hold integers, costs of a dtype numpy does not cast safely
    to float64, a shape that is not a pair of integers, a lone argument without
    ``tocoo()``.

Examples
--------
>>> import agrimot
>>> agrimot.sparse_assignment([0, 0, 1], [0, 1, 0], [1.0, 2.0, 5.0], (3, 2))
(array([0, 1]), array([1, 0]))
)doc";

}  // namespace

void bind_assignment(py::module_& m) {
  // The docstrings carry the signatures in scipy's words (pybind11's would say `object`).
  py::options options;
  options.disable_function_signatures();
  m.def("linear_sum_assignment", &linear_sum_assignment, py::arg("cost_matrix"),
        py::arg("maximize") = false, linear_sum_assignment_doc + 1);
  m.def("sparse_assignment", &sparse_assignment, py::arg("rows"), py::arg("cols") = py::none(),
        py::arg("costs") = py::none(), py::arg("shape") = py::none(), py::kw_only(),
        py::arg("maximize") = false, sparse_assignment_doc + 1);
}

}  // namespace agrimot_python
