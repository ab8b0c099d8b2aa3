#pragma once
/// \file
/// Connected components of the bipartite graph of allowed (row, column) pairs.

#include <utility>
#include <vector>

namespace agrimot {
namespace detail {

/// A run of `count` indices; with no data, the identity 0, 1, ..., count - 1.
struct IndexSpan {
  const int* first;
  int count;

  int size() const { return count; }
  int operator[](int k) const { return first != nullptr ? first[k] : k; }
};

/// Union–find over rows and columns, joined by allowed pairs; then each component's rows and
/// columns in increasing order. Rows and columns with no allowed pair belong to no component.
class BipartiteComponents {
 public:
  /// Starts over with `rows` rows and `cols` columns, none joined.
  void reset(int rows, int cols) {
    nr_ = rows;
    const int n = rows + cols;
    parent_.resize(n);
    size_.assign(n, 1);
    for (int x = 0; x < n; ++x) parent_[x] = x;
  }

  /// Records that (row, col) is an allowed pair.
  void join(int row, int col) {
    int a = find(row);
    int b = find(nr_ + col);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

  /// Groups rows and columns by component; call once after the last join().
  void group() {
    const int n = static_cast<int>(parent_.size());
    std::vector<int> id(n, -1);
    component_.assign(n, -1);
    count_ = 0;
    for (int x = 0; x < n; ++x) {
      const int r = find(x);
      if (size_[r] == 1) continue;
      if (id[r] < 0) id[r] = count_++;
      component_[x] = id[r];
    }
    row_offsets_.assign(count_ + 1, 0);
    col_offsets_.assign(count_ + 1, 0);
    for (int x = 0; x < n; ++x) {
      if (component_[x] >= 0) ++(x < nr_ ? row_offsets_ : col_offsets_)[component_[x] + 1];
    }
    for (int k = 0; k < count_; ++k) {
      row_offsets_[k + 1] += row_offsets_[k];
      col_offsets_[k + 1] += col_offsets_[k];
    }
    rows_.resize(row_offsets_[count_]);
    cols_.resize(col_offsets_[count_]);
    local_.assign(n, -1);
    std::vector<int> row_fill(row_offsets_.begin(), row_offsets_.end() - 1);
    std::vector<int> col_fill(col_offsets_.begin(), col_offsets_.end() - 1);
    for (int x = 0; x < n; ++x) {
      const int k = component_[x];
      if (k < 0) continue;
      if (x < nr_) {
        local_[x] = row_fill[k] - row_offsets_[k];
        rows_[row_fill[k]++] = x;
      } else {
        local_[x] = col_fill[k] - col_offsets_[k];
        cols_[col_fill[k]++] = x - nr_;
      }
    }
  }

  /// Number of components (each with at least one allowed pair).
  int count() const { return count_; }
  /// Rows of component k, increasing.
  IndexSpan rows(int k) const {
    return {rows_.data() + row_offsets_[k], row_offsets_[k + 1] - row_offsets_[k]};
  }
  /// Columns of component k, increasing.
  IndexSpan cols(int k) const {
    return {cols_.data() + col_offsets_[k], col_offsets_[k + 1] - col_offsets_[k]};
  }
  /// Component of a row, or -1 when the row has no allowed pair.
  int component_of_row(int row) const { return component_[row]; }
  /// Position of a row within its component's rows().
  int local_row(int row) const { return local_[row]; }
  /// Position of a column within its component's cols().
  int local_col(int col) const { return local_[nr_ + col]; }

 private:
  int find(int x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

  int nr_ = 0;
  int count_ = 0;
  std::vector<int> parent_, size_, component_, local_;
  std::vector<int> row_offsets_, col_offsets_, rows_, cols_;
};

}  // namespace detail
}  // namespace agrimot
