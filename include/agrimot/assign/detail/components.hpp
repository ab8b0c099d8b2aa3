#pragma once
/// \file
/// Connected components of the bipartite graph of allowed (row, column) pairs.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "agrimot/core/detail/int_index.hpp"
#include "agrimot/core/detail/lowest_bit.hpp"
#include "agrimot/core/detail/vector_headroom.hpp"

namespace agrimot {
namespace detail {

/// A run of `count` indices; with no data, the identity 0, 1, ..., count - 1.
struct IndexSpan {
  const int* first;  ///< the indices, or nullptr for the identity
  int count;         ///< number of indices

  /// Number of indices.
  int size() const { return count; }
  /// The k-th index.
  int operator[](int k) const { return first != nullptr ? first[k] : k; }
};

/// Stable counting sort of the items item_of(0 .. n-1) by their labels label_of(i) in
/// [0, count), items labelled -1 left out: `out` holds the items of label k, in their order, at
/// [offsets[k], offsets[k + 1]). `next` is scratch.
template <class Item, class ItemOf, class LabelOf>
void sort_by_label(int n, int count, ItemOf item_of, LabelOf label_of, std::vector<int>& offsets,
                   std::vector<int>& next, std::vector<Item>& out) {
  if (count == 1) {
    // One label, the common case of a gated frame: the items that hold it, in one pass. Each
    // item is written and kept or not by the advance, without a branch on its label.
    resize_with_headroom(out, static_cast<std::size_t>(n));
    int kept = 0;
    for (int i = 0; i < n; ++i) {
      at(out, kept) = item_of(i);
      kept += label_of(i) >= 0 ? 1 : 0;
    }
    out.resize(static_cast<std::size_t>(kept));
    resize_with_headroom(offsets, 2);
    offsets[0] = 0;
    offsets[1] = kept;
    return;
  }
  assign_with_headroom(offsets, static_cast<std::size_t>(count) + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int k = label_of(i);
    if (k >= 0) ++at(offsets, k + 1);
  }
  for (int k = 0; k < count; ++k) at(offsets, k + 1) += at(offsets, k);
  resize_with_headroom(next, static_cast<std::size_t>(count));
  std::copy(offsets.begin(), offsets.end() - 1, next.begin());
  resize_with_headroom(out, static_cast<std::size_t>(offsets.back()));
  for (int i = 0; i < n; ++i) {
    const int k = label_of(i);
    if (k >= 0) at(out, at(next, k)++) = item_of(i);
  }
}

/// The components of rows and columns joined by allowed pairs (by union–find, or by bit masks
/// with at most 64 rows); then each component's rows and columns in increasing order. Rows and
/// columns with no allowed pair belong to no component. Storage persists, so a reused object
/// allocates only when a problem outgrows earlier ones.
class BipartiteComponents {
 public:
  /// Starts over with `rows` rows and `cols` columns, none joined.
  void reset(int rows, int cols) {
    rows_count_ = rows;
    const auto n = static_cast<std::size_t>(rows) + static_cast<std::size_t>(cols);
    nodes_ = static_cast<int>(n);
    by_masks_ = rows <= 64;
    if (by_masks_) {
      assign_with_headroom(col_rows_, static_cast<std::size_t>(cols), std::uint64_t{0});
      return;
    }
    resize_with_headroom(parent_, n);
    assign_with_headroom(size_, n, 1);
    for (std::size_t x = 0; x < n; ++x) parent_[x] = static_cast<int>(x);
  }

  /// Records that (row, col) is an allowed pair.
  void join(int row, int col) {
    if (by_masks_) {
      at(col_rows_, col) |= std::uint64_t{1} << row;
      return;
    }
    int a = find(row);
    int b = find(rows_count_ + col);
    if (a == b) return;
    if (at(size_, a) < at(size_, b)) std::swap(a, b);
    at(parent_, b) = a;
    at(size_, a) += at(size_, b);
  }

  /// Groups rows and columns by component; call once after the last join().
  void group() {
    const int n = nodes_;
    assign_with_headroom(component_, static_cast<std::size_t>(n), -1);
    count_ = 0;
    if (by_masks_) {
      label_by_masks();
    } else {
      label_by_union_find();
    }
    const auto component_of = [&](int x) { return at(component_, x); };
    sort_by_label(
        rows_count_, count_, [](int x) { return x; }, component_of, row_offsets_, fill_, rows_);
    sort_by_label(
        n - rows_count_, count_, [](int c) { return c; },
        [&](int c) { return component_of(rows_count_ + c); }, col_offsets_, fill_, cols_);
    // A node's place within its component: its place in rows_ or cols_ less its component's
    // offset there.
    resize_with_headroom(local_, static_cast<std::size_t>(n));
    for (int p = 0; p < row_offsets_.back(); ++p) {
      const int x = at(rows_, p);
      at(local_, x) = p - at(row_offsets_, component_of(x));
    }
    for (int p = 0; p < col_offsets_.back(); ++p) {
      const int x = rows_count_ + at(cols_, p);
      at(local_, x) = p - at(col_offsets_, component_of(x));
    }
  }

  /// Number of components (each with at least one allowed pair).
  int count() const { return count_; }
  /// Rows of component k, increasing.
  IndexSpan rows(int k) const {
    return {rows_.data() + at(row_offsets_, k), at(row_offsets_, k + 1) - at(row_offsets_, k)};
  }
  /// Columns of component k, increasing.
  IndexSpan cols(int k) const {
    return {cols_.data() + at(col_offsets_, k), at(col_offsets_, k + 1) - at(col_offsets_, k)};
  }
  /// Component of a row, or -1 when the row has no allowed pair.
  int component_of_row(int row) const { return at(component_, row); }
  /// Position of a row of a component within its component's rows().
  int local_row(int row) const { return at(local_, row); }
  /// Position of a column of a component within its component's cols().
  int local_col(int col) const { return at(local_, rows_count_ + col); }

 private:
  /// Numbers the components in the order of their first node; each node's component is that of
  /// its root.
  void label_by_union_find() {
    for (int x = 0; x < nodes_; ++x) {
      const int r = find(x);
      if (at(size_, r) == 1) continue;
      if (at(component_, r) < 0) at(component_, r) = count_++;
      at(component_, x) = at(component_, r);
    }
  }

  /// With at most 64 rows, each column's rows are a bit mask (col_rows_), and the components'
  /// row sets are the masks merged wherever they meet: merging a column's rows with every set
  /// they meet keeps the sets disjoint, so a set that missed the column's rows misses the merged
  /// set too, and one pass over the sets per column suffices. A column belongs to the set of any
  /// of its rows. These few word operations replace the union-find's chains of parent links:
  /// under the paper's model (BM_StepPlant, preset paper: 29 rows, 15 columns, nearly all of about
  /// 100 pairs in one component) a step took 8.98 µs with the union-find and 8.21 µs with the
  /// masks (the smallest of six medians, the two builds run in turn); under `recommended`, whose
  /// components are mostly one row, the two are alike.
  void label_by_masks() {
    row_sets_.clear();
    for (const std::uint64_t rows : col_rows_) {
      std::uint64_t merged = rows;
      if (merged == 0) continue;
      for (std::size_t k = 0; k < row_sets_.size();) {
        if ((row_sets_[k] & merged) != 0) {
          merged |= row_sets_[k];
          row_sets_[k] = row_sets_.back();
          row_sets_.pop_back();
        } else {
          ++k;
        }
      }
      row_sets_.push_back(merged);
    }
    for (const std::uint64_t set : row_sets_) {
      for (std::uint64_t rest = set; rest != 0; rest &= rest - 1) {
        at(component_, lowest_bit(rest)) = count_;
      }
      ++count_;
    }
    for (int c = 0; c < nodes_ - rows_count_; ++c) {
      const std::uint64_t rows = at(col_rows_, c);
      if (rows != 0) at(component_, rows_count_ + c) = at(component_, lowest_bit(rows));
    }
  }

  int find(int x) {
    while (at(parent_, x) != x) {
      at(parent_, x) = at(parent_, at(parent_, x));
      x = at(parent_, x);
    }
    return x;
  }

  int rows_count_ = 0;
  int nodes_ = 0;  ///< rows and columns
  int count_ = 0;
  bool by_masks_ = false;
  std::vector<std::uint64_t> col_rows_, row_sets_;  ///< with at most 64 rows
  std::vector<int> parent_, size_, component_, local_;
  std::vector<int> row_offsets_, col_offsets_, rows_, cols_, fill_;
};

}  // namespace detail
}  // namespace agrimot
