#pragma once
/// \file
/// An open-addressing hash table from grid cells to the first track of each cell's list, for the
/// spatial index. It stores 8 bytes per cell: the head's handle and the cell's 32-bit hash; the
/// cell itself is recovered from the head (the caller knows where its tracks are), which keeps the
/// table small enough for a world model of hundreds of thousands of tracks.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace agrimot {
namespace detail {

/// The 32-bit hash of a packed cell key.
inline std::uint32_t cell_hash(std::uint64_t key) noexcept {
  key ^= key >> 31;
  key *= 0x7fb5d329728ea185ULL;
  key ^= key >> 27;
  key *= 0x81dadef4bc2dd44dULL;
  key ^= key >> 33;
  return static_cast<std::uint32_t>(key);
}

/// Linear probing with backward-shift deletion (no tombstones), at most 70 % full; capacity only
/// grows, so a table in steady use does not allocate.
class CellHeadMap {
 public:
  /// Marks no track: an empty slot of the table, or the end of a cell's list.
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  /// Cells listed.
  std::size_t size() const noexcept { return size_; }
  /// Bytes of the table, spare slots included.
  std::size_t bytes() const noexcept { return entries_.capacity() * sizeof(Entry); }

  /// What find() gives for a cell that is not listed.
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  /// Where cell `key` (hash `hash`) is listed, or npos. `key_of(head)` gives the packed key of a
  /// listed cell from its head.
  template <class KeyOf>
  std::size_t find(std::uint64_t key, std::uint32_t hash, const KeyOf& key_of) const noexcept {
    if (size_ == 0) return npos;
    for (std::size_t at = hash & mask_;; at = (at + 1) & mask_) {
      const Entry& e = entries_[at];
      if (e.head == none) return npos;
      if (e.hash == hash && key_of(e.head) == key) return at;
    }
  }

  /// The first track of the cell listed at `at`.
  std::uint32_t head(std::size_t at) const noexcept { return entries_[at].head; }
  /// Makes `head` the first track of the cell listed at `at`.
  void set_head(std::size_t at, std::uint32_t head) noexcept { entries_[at].head = head; }

  /// Lists a cell that is not listed yet, with `head` as its first track.
  void insert(std::uint32_t hash, std::uint32_t head) {
    if (10 * (size_ + 1) > 7 * entries_.size()) grow();
    place({head, hash});
    ++size_;
  }

  /// Removes the cell listed at `hole`.
  void erase(std::size_t hole) noexcept {
    entries_[hole].head = none;
    --size_;
    // Move back every later entry of the run that may not sit after the hole.
    for (std::size_t at = (hole + 1) & mask_; entries_[at].head != none; at = (at + 1) & mask_) {
      const std::size_t home = entries_[at].hash & mask_;
      const bool home_after_hole = ((at - home) & mask_) < ((at - hole) & mask_);
      if (home_after_hole) continue;
      entries_[hole] = entries_[at];
      entries_[at].head = none;
      hole = at;
    }
  }

  /// Calls visit(head) for every listed cell.
  template <class Visit>
  void for_each(const Visit& visit) const {
    for (const Entry& e : entries_) {
      if (e.head != none) visit(e.head);
    }
  }

 private:
  struct Entry {
    std::uint32_t head;
    std::uint32_t hash;
  };

  void place(Entry e) noexcept {
    std::size_t at = e.hash & mask_;
    while (entries_[at].head != none) at = (at + 1) & mask_;
    entries_[at] = e;
  }

  void grow() {
    std::vector<Entry> old(entries_.empty() ? 16 : 2 * entries_.size(), Entry{none, 0});
    old.swap(entries_);
    mask_ = entries_.size() - 1;
    for (const Entry& e : old) {
      if (e.head != none) place(e);
    }
  }

  std::vector<Entry> entries_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

}  // namespace detail
}  // namespace agrimot
