#pragma once
/// \file
/// A priority queue of items (small integer handles) keyed by a frame number, whose keys can be
/// changed in place: the spatial index's agenda of tracks whose bound will outgrow their level.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace agrimot {
namespace detail {

/// Binary min-heap of handles 0, 1, 2, ... by an int64 key, with each handle's place in the heap
/// kept so that a handle is listed at most once and its key can change in O(log n). Storage only
/// grows, so a queue in steady use does not allocate.
class IndexedMinHeap {
 public:
  /// Marks a handle that is not listed.
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  /// Whether no handle is listed.
  bool empty() const noexcept { return keys_.empty(); }
  /// Number of handles listed.
  std::size_t size() const noexcept { return keys_.size(); }
  /// The smallest key (heap not empty).
  std::int64_t top_key() const noexcept { return keys_.front(); }
  /// The handle of the smallest key (heap not empty).
  std::uint32_t top() const noexcept { return items_.front(); }

  /// Whether `item` is listed.
  bool contains(std::uint32_t item) const noexcept {
    return item < where_.size() && where_[item] != none;
  }
  /// The key of a listed handle.
  std::int64_t key(std::uint32_t item) const noexcept { return keys_[where_[item]]; }

  /// Lists `item` with `key`, or moves it to `key` if it is listed.
  void set(std::uint32_t item, std::int64_t key) {
    if (item >= where_.size()) where_.resize(static_cast<std::size_t>(item) + 1, none);
    if (where_[item] == none) {
      where_[item] = static_cast<std::uint32_t>(keys_.size());
      keys_.push_back(key);
      items_.push_back(item);
      sift_up(where_[item]);
      return;
    }
    const std::uint32_t at = where_[item];
    const std::int64_t old = keys_[at];
    keys_[at] = key;
    if (key < old) {
      sift_up(at);
    } else {
      sift_down(at);
    }
  }

  /// Removes `item` if it is listed.
  void erase(std::uint32_t item) noexcept {
    if (!contains(item)) return;
    const std::uint32_t at = where_[item];
    const std::uint32_t last = static_cast<std::uint32_t>(keys_.size() - 1);
    where_[item] = none;
    if (at != last) {
      const std::int64_t moved_key = keys_[last];
      place(at, moved_key, items_[last]);
      keys_.pop_back();
      items_.pop_back();
      if (at > 0 && moved_key < keys_[(at - 1) / 2]) {
        sift_up(at);
      } else {
        sift_down(at);
      }
      return;
    }
    keys_.pop_back();
    items_.pop_back();
  }

  /// Bytes in use, for memory accounting.
  std::size_t bytes() const noexcept {
    return keys_.size() * sizeof(std::int64_t) + items_.size() * sizeof(std::uint32_t) +
           where_.size() * sizeof(std::uint32_t);
  }

 private:
  void place(std::uint32_t at, std::int64_t key, std::uint32_t item) noexcept {
    keys_[at] = key;
    items_[at] = item;
    where_[item] = at;
  }

  void sift_up(std::uint32_t at) noexcept {
    const std::int64_t key = keys_[at];
    const std::uint32_t item = items_[at];
    while (at > 0) {
      const std::uint32_t parent = (at - 1) / 2;
      if (!(key < keys_[parent])) break;
      place(at, keys_[parent], items_[parent]);
      at = parent;
    }
    place(at, key, item);
  }

  void sift_down(std::uint32_t at) noexcept {
    const std::int64_t key = keys_[at];
    const std::uint32_t item = items_[at];
    const auto n = static_cast<std::uint32_t>(keys_.size());
    while (true) {
      std::uint32_t child = 2 * at + 1;
      if (child >= n) break;
      if (child + 1 < n && keys_[child + 1] < keys_[child]) ++child;
      if (!(keys_[child] < key)) break;
      place(at, keys_[child], items_[child]);
      at = child;
    }
    place(at, key, item);
  }

  std::vector<std::int64_t> keys_;    ///< heap order
  std::vector<std::uint32_t> items_;  ///< heap order
  std::vector<std::uint32_t> where_;  ///< per handle: its place in the heap, or none
};

}  // namespace detail
}  // namespace agrimot
