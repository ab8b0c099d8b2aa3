#pragma once
/// \file
/// The world model's spatial index: for each detection, the tracks that can pass the gate with
/// it, found without looking at the tracks far from it (docs/performance.md, "The spatial index").

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "agrimot/core/detail/lowest_bit.hpp"
#include "agrimot/core/detail/vector_headroom.hpp"
#include "agrimot/core/gaussian.hpp"
#include "agrimot/track/detail/cell_head_map.hpp"
#include "agrimot/track/detail/indexed_min_heap.hpp"
#include "agrimot/track/detail/probe_columns.hpp"
#include "agrimot/track/detection.hpp"

namespace agrimot {
namespace detail {

/// Gershgorin bound max_i Σ_j |A_ij| on the largest eigenvalue of a symmetric 3x3 matrix.
template <class Scalar>
Scalar gershgorin_bound(const Eigen::Matrix<Scalar, 3, 3>& A) noexcept {
  return A.cwiseAbs().rowwise().sum().maxCoeff();
}

/// What the index keeps of one track; the tracker names tracks by slot numbers.
template <class Scalar>
struct IndexRecord {
  static constexpr std::uint8_t wide = 21;   ///< level of tracks beyond the coarsest grid
  static constexpr std::uint8_t loose = 22;  ///< kept, but the grid is not built yet
  static constexpr std::uint8_t free = 23;   ///< slot not in use

  Eigen::Matrix<Scalar, 3, 1> mean = Eigen::Matrix<Scalar, 3, 1>::Zero();  ///< position mean
  /// Bound on the largest eigenvalue of the position covariance at `frame` (gershgorin_bound).
  Scalar variance_bound = 0;
  std::int64_t frame =
      0;          ///< the frame `mean` and `variance_bound` belong to: the track's last update
  int label = 0;  ///< the track's class label
  std::uint32_t next = CellHeadMap::none;  ///< next track in the list of the track's cell
  std::uint32_t prev = CellHeadMap::none;  ///< previous track in that list
  std::uint8_t level = free;               ///< grid level, or wide, loose or free
};

/// A hierarchy of uniform grids over track position means, one per reach class, after the
/// hierarchical grids of C. Ericson, *Real-Time Collision Detection* (2005), §7.2.
///
/// Why a pair far apart cannot pass the gate: for cost = dᵀ Σ⁻¹ d ≤ g, |d|² ≤ g · λmax(Σ), with
/// Σ = P (paper cost) or P + R (innovation cost), and λmax(P + R) ≤ λmax(P) + λmax(R). Each λmax
/// is bounded by Gershgorin (gershgorin_bound). A track of a model with DeferredPrediction gains q
/// per axis and frame, so k frames after its last update its bound is variance_bound + k·q
/// (times 1 + k·ε for the rounding of k additions): the index knows every track's reach without
/// touching it.
///
/// Level l holds the tracks whose bound is at most B_l = (h_l / 2)² / g, in cells of edge
/// h_l = h_0 · 2^l; beyond the last level a track is "wide" and checked against every detection.
/// Level changes are scheduled in an IndexedMinHeap by the frame at which the bound will exceed
/// B_l, so a track that grows while nobody looks at it still moves up in time. A detection looks
/// into each level's cells within sqrt(g (B_l + λmax(R))) of it; detections that share a cell of
/// the level are looked up together. Every bound has a relative margin of 1024 ε on top, far above
/// the rounding of the costs it guards, so the pairs it lets through are a superset of those the
/// gate accepts, whatever the rounding.
template <class Scalar>
class SpatialIndex {
 public:
  /// What the index keeps of a track.
  using Record = IndexRecord<Scalar>;
  /// A point in space.
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  /// Number of grid levels.
  static constexpr int levels = 21;
  /// Below this many tracks every track is checked against every detection (no grid).
  static constexpr std::size_t grid_threshold = 128;

  /// `gate`: the widest gate on the cost; `cell`: h_0 (m); `noise`: process noise variance per
  /// axis and frame; `innovation`: whether the cost includes the detection covariance.
  SpatialIndex(Scalar gate, Scalar cell, Scalar noise, bool innovation)
      : scaled_gate_(gate * (1 + margin)),
        inv_cell_(Scalar(1) / cell),
        noise_(noise),
        innovation_(innovation) {
    for (int l = 0; l < levels; ++l) {
      const Scalar half = std::ldexp(cell, l) / 2;
      bound_[static_cast<std::size_t>(l)] = half * half / gate;
    }
  }

  /// Records the state of the track in `slot` after its birth or update at `frame`.
  void set(std::uint32_t slot, const Gaussian<Scalar, 3>& position, int label, std::int64_t frame) {
    if (slot >= records_.size()) records_.resize(static_cast<std::size_t>(slot) + 1);
    Record& r = records_[slot];
    const bool is_new = r.level == Record::free;
    if (is_new) ++live_;
    if (gridded_ && !is_new) unlink(slot);
    r.mean = position.mean;
    r.variance_bound = gershgorin_bound(position.cov);
    r.frame = frame;
    r.label = label;
    r.level = Record::loose;
    if (gridded_) place(slot, frame + 1);
  }

  /// Forgets the track in `slot`.
  void erase(std::uint32_t slot) noexcept {
    if (gridded_) {
      unlink(slot);
      queue_.erase(slot);
    }
    records_[slot].level = Record::free;
    --live_;
  }

  /// Brings the grid to frame `now`: builds it once the world model is large enough, and moves
  /// up the tracks whose bound has outgrown their level. Call at the start of each frame.
  void advance(std::int64_t now) {
    if (!gridded_) {
      if (live_ < grid_threshold) return;
      gridded_ = true;
      for (std::uint32_t slot = 0; slot < records_.size(); ++slot) {
        if (records_[slot].level != Record::free) place(slot, now);
      }
      return;
    }
    while (!queue_.empty() && queue_.top_key() <= now) {
      const std::uint32_t slot = queue_.top();
      const Record& r = records_[slot];
      if (level_for(bound_at(r, now)) == r.level) {
        queue_.set(slot, outgrows(r, bound_[r.level]));  // an early look: the track still fits
        continue;
      }
      unlink(slot);
      place(slot, now);
    }
  }

  /// Calls visit(slot, j) for every pair of a track and detection j of the same label that can
  /// pass the gate at frame `now`, each pair once. advance(now) must have been called.
  template <class Visit>
  void pairs(const std::vector<Detection<Scalar>>& detections, std::int64_t now, Visit&& visit) {
    load(detections);
    if (probes_.empty()) return;
    if (!gridded_) {
      for (std::uint32_t slot = 0; slot < records_.size(); ++slot) {
        if (records_[slot].level != Record::free) visit_probes(slot, 0, probes_.size(), now, visit);
      }
      return;
    }
    for (int l = 0; l < levels; ++l) {
      if (level_tracks_[static_cast<std::size_t>(l)] == 0) continue;
      const int shift = 3 * l;
      for (std::size_t begin = 0; begin < probes_.size();) {
        const std::uint64_t cell = probes_[begin].code >> shift;
        std::size_t end = begin + 1;
        while (end < probes_.size() && (probes_[end].code >> shift) == cell) ++end;
        visit_level(l, group_of(begin, end), now, visit);
        begin = end;
      }
    }
    const Group all = group_of(0, probes_.size());
    for (std::uint32_t slot = wide_head_; slot != CellHeadMap::none; slot = records_[slot].next) {
      visit_track(slot, all, now, visit);
    }
  }

  /// Bytes of the index's per-track storage in use: records, agenda, and the cell tables whole
  /// (their spare room is part of the design); per-frame scratch excluded.
  std::size_t bytes() const noexcept {
    std::size_t n = records_.size() * sizeof(Record) + queue_.bytes();
    for (const CellHeadMap& t : tables_) n += t.bytes();
    return n;
  }

 private:
  /// What a detection query needs of a detection, compact and in query order.
  struct Probe {
    Vector3 mean;
    /// g (1 + margin) · gershgorin_bound(R) under the innovation cost, 0 under the paper cost.
    Scalar reach;
    int label;
    std::uint32_t index;  ///< in the frame's detections
    std::uint64_t code;   ///< Morton code of the finest cell (with the grid only)
  };

  /// Probes [begin, end) and what bounds them.
  struct Group {
    std::size_t begin, end;
    Vector3 low, high;  ///< bounding box of the means
    Scalar widest;      ///< largest reach
  };

  static constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();
  static constexpr Scalar margin = 1024 * eps;
  static constexpr std::int64_t never = std::numeric_limits<std::int64_t>::max();
  static constexpr std::uint32_t half_range = 1u << 20;

  /// The bound of `r` `now`: variance_bound + k·q over the k frames since its update, times 1 + k·ε
  /// for the rounding of k additions; +inf once k·ε > 1, where that factor no longer bounds it.
  Scalar bound_at(const Record& r, std::int64_t now) const noexcept {
    return grown(r.variance_bound, now - r.frame);
  }
  Scalar grown(Scalar variance_bound, std::int64_t k) const noexcept {
    const Scalar ke = static_cast<Scalar>(k) * eps;
    if (ke > 1) return std::numeric_limits<Scalar>::infinity();
    return (variance_bound + static_cast<Scalar>(k) * noise_) * (1 + ke);
  }

  /// The first frame at which the bound of `r` exceeds `limit` (>= frame at which it does not).
  std::int64_t outgrows(const Record& r, Scalar limit) const noexcept {
    if (noise_ == 0) return never;
    const auto cut = static_cast<std::int64_t>(1 / eps) + 1;  // grown() is +inf from here on
    // Root of (s + k q)(1 + k ε) = limit, in the form without cancellation.
    const Scalar room = limit - r.variance_bound;
    const Scalar a = noise_ + r.variance_bound * eps;
    const Scalar root = 2 * room / (a + std::sqrt(a * a + 4 * noise_ * eps * room));
    std::int64_t k = root < static_cast<Scalar>(cut) ? static_cast<std::int64_t>(root) : cut;
    while (k > 0 && grown(r.variance_bound, k) > limit) --k;
    while (k < cut && grown(r.variance_bound, k) <= limit) ++k;
    return r.frame + k;
  }

  std::uint8_t level_for(Scalar bound) const noexcept {
    for (std::size_t l = 0; l < bound_.size(); ++l) {
      if (bound <= bound_[l]) return static_cast<std::uint8_t>(l);
    }
    return Record::wide;
  }

  /// Cell coordinate of x in the finest grid, clamped to [0, 2^21) (far points share the edge
  /// cells, which costs time, never a pair); level l's coordinate is this >> l.
  std::uint32_t base_cell(Scalar x) const noexcept {
    constexpr Scalar low = -static_cast<Scalar>(half_range);
    constexpr Scalar high = static_cast<Scalar>(half_range - 1);
    Scalar v = x * inv_cell_;
    if (!(v >= low)) v = low;
    if (v > high) v = high;
    auto t = static_cast<std::int64_t>(v);
    if (static_cast<Scalar>(t) > v) --t;  // floor
    return static_cast<std::uint32_t>(t + static_cast<std::int64_t>(half_range));
  }

  static std::uint64_t pack(std::uint32_t x, std::uint32_t y, std::uint32_t z) noexcept {
    return (std::uint64_t{x} << 42) | (std::uint64_t{y} << 21) | std::uint64_t{z};
  }
  std::uint64_t key_at(const Vector3& p, int l) const noexcept {
    return pack(base_cell(p.x()) >> l, base_cell(p.y()) >> l, base_cell(p.z()) >> l);
  }

  /// The low 21 bits of x with two zero bits after each (the bit dilation of a Morton code: the
  /// codes of x, y and z, shifted by 2, 1 and 0, interleave).
  static std::uint64_t dilate_bits(std::uint32_t x) noexcept {
    std::uint64_t v = x & 0x1fffffu;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  }

  /// Puts `slot` into the level its bound at frame `from` calls for, and schedules its next move.
  void place(std::uint32_t slot, std::int64_t from) {
    Record& r = records_[slot];
    r.level = level_for(bound_at(r, from));
    r.prev = CellHeadMap::none;
    if (r.level == Record::wide) {
      r.next = wide_head_;
      if (wide_head_ != CellHeadMap::none) records_[wide_head_].prev = slot;
      wide_head_ = slot;
      queue_.erase(slot);
      return;
    }
    const int l = r.level;
    ++level_tracks_[r.level];
    CellHeadMap& table = tables_[r.level];
    const std::uint64_t key = key_at(r.mean, l);
    const std::uint32_t hash = cell_hash(key);
    const std::size_t at = table.find(key, hash, key_of(l));
    if (at == CellHeadMap::npos) {
      r.next = CellHeadMap::none;
      table.insert(hash, slot);
    } else {
      r.next = table.head(at);
      records_[r.next].prev = slot;
      table.set_head(at, slot);
    }
    const std::int64_t due = outgrows(r, bound_[r.level]);
    // A later move only needs a later key; a key that comes too early costs one more look.
    if (due == never) {
      queue_.erase(slot);
    } else if (!queue_.contains(slot) || due < queue_.key(slot) || queue_.key(slot) <= from) {
      queue_.set(slot, due);
    }
  }

  /// Takes `slot` out of its cell's list (or the wide list).
  void unlink(std::uint32_t slot) noexcept {
    Record& r = records_[slot];
    if (r.level > Record::wide) return;
    if (r.next != CellHeadMap::none) records_[r.next].prev = r.prev;
    if (r.prev != CellHeadMap::none) {
      records_[r.prev].next = r.next;
    } else if (r.level == Record::wide) {
      wide_head_ = r.next;
    } else {
      CellHeadMap& table = tables_[r.level];
      const std::uint64_t key = key_at(r.mean, r.level);
      const std::size_t at = table.find(key, cell_hash(key), key_of(r.level));
      if (r.next == CellHeadMap::none) {
        table.erase(at);
      } else {
        table.set_head(at, r.next);
      }
    }
    if (r.level != Record::wide) --level_tracks_[r.level];
    r.level = Record::loose;
  }

  auto key_of(int l) const noexcept {
    return [this, l](std::uint32_t head) { return key_at(records_[head].mean, l); };
  }

  /// Loads the frame's detections as probes; with the grid, in Morton order of their finest
  /// cells, so that the detections sharing a cell of any level are consecutive.
  void load(const std::vector<Detection<Scalar>>& detections) {
    resize_with_headroom(probes_, detections.size());
    for (std::size_t j = 0; j < detections.size(); ++j) {
      const Detection<Scalar>& d = detections[j];
      Probe& p = probes_[j];
      p.mean = d.position.mean;
      p.reach = innovation_ ? scaled_gate_ * gershgorin_bound(d.position.cov) : Scalar(0);
      p.label = d.label;
      p.index = static_cast<std::uint32_t>(j);
      p.code = gridded_ ? dilate_bits(base_cell(p.mean.x())) << 2 |
                              dilate_bits(base_cell(p.mean.y())) << 1 |
                              dilate_bits(base_cell(p.mean.z()))
                        : 0;
    }
    if (gridded_) {
      std::sort(probes_.begin(), probes_.end(),
                [](const Probe& a, const Probe& b) { return a.code < b.code; });
    }
    columns_.resize(probes_.size());
    for (std::size_t k = 0; k < probes_.size(); ++k) {
      columns_.set(k, probes_[k].mean, probes_[k].reach, probes_[k].label);
    }
  }

  Group group_of(std::size_t begin, std::size_t end) const noexcept {
    Group g{begin, end, probes_[begin].mean, probes_[begin].mean, 0};
    for (std::size_t k = begin; k < end; ++k) {
      g.low = g.low.cwiseMin(probes_[k].mean);
      g.high = g.high.cwiseMax(probes_[k].mean);
      g.widest = std::max(g.widest, probes_[k].reach);
    }
    return g;
  }

  /// The tracks of level l that may pair with the probes of `group`, which share one cell of
  /// that level.
  template <class Visit>
  void visit_level(int l, const Group& group, std::int64_t now, Visit& visit) {
    const std::size_t li = static_cast<std::size_t>(l);
    const Scalar w = std::sqrt(scaled_gate_ * bound_[li] + group.widest) * (1 + 8 * eps);
    std::array<std::uint32_t, 3> lo, hi;
    std::uint64_t cells = 1;
    for (std::size_t a = 0; a < 3; ++a) {
      const Scalar x0 = group.low[static_cast<Eigen::Index>(a)];
      const Scalar x1 = group.high[static_cast<Eigen::Index>(a)];
      lo[a] = base_cell(x0 - w - 8 * eps * std::abs(x0)) >> l;
      hi[a] = base_cell(x1 + w + 8 * eps * std::abs(x1)) >> l;
      cells *= hi[a] - lo[a] + 1;
    }
    const CellHeadMap& table = tables_[li];
    const auto visit_cell = [&](std::uint32_t head) {
      for (std::uint32_t slot = head; slot != CellHeadMap::none; slot = records_[slot].next) {
        visit_track(slot, group, now, visit);
      }
    };
    if (cells > table.size()) {
      // Fewer cells listed than in the box: look at each listed cell instead.
      table.for_each([&](std::uint32_t head) {
        const Vector3& p = records_[head].mean;
        const std::array<std::uint32_t, 3> c = {base_cell(p.x()) >> l, base_cell(p.y()) >> l,
                                                base_cell(p.z()) >> l};
        for (std::size_t a = 0; a < 3; ++a) {
          if (c[a] < lo[a] || c[a] > hi[a]) return;
        }
        visit_cell(head);
      });
      return;
    }
    const auto key_fn = key_of(l);
    for (std::uint32_t x = lo[0]; x <= hi[0]; ++x) {
      for (std::uint32_t y = lo[1]; y <= hi[1]; ++y) {
        for (std::uint32_t z = lo[2]; z <= hi[2]; ++z) {
          const std::uint64_t key = pack(x, y, z);
          const std::size_t at = table.find(key, cell_hash(key), key_fn);
          if (at != CellHeadMap::npos) visit_cell(table.head(at));
        }
      }
    }
  }

  /// The probes of `group` that the track in `slot` may pair with, after a test against their
  /// bounding box when there are several.
  template <class Visit>
  void visit_track(std::uint32_t slot, const Group& group, std::int64_t now, Visit& visit) {
    const Record& r = records_[slot];
    const Scalar reach = scaled_gate_ * bound_at(r, now);
    if (group.end - group.begin > 1) {
      const Vector3 gap = (group.low - r.mean).cwiseMax(r.mean - group.high).cwiseMax(Scalar(0));
      if (gap.squaredNorm() > (reach + group.widest) * (1 + 8 * eps)) return;
    }
    visit_probes(slot, group.begin, group.end, reach, visit);
  }

  template <class Visit>
  void visit_probes(std::uint32_t slot, std::size_t begin, std::size_t end, std::int64_t now,
                    Visit& visit) {
    visit_probes(slot, begin, end, scaled_gate_ * bound_at(records_[slot], now), visit);
  }

  /// The probes [begin, end) that the track in `slot`, of reach g (1 + margin) · bound, may pair
  /// with: |d|² <= g (1 + margin) (bound + gershgorin_bound(R)), d as the cost computes it. The
  /// tests come first, as bit masks, and the visits after.
  template <class Visit>
  void visit_probes(std::uint32_t slot, std::size_t begin, std::size_t end, Scalar reach,
                    Visit& visit) {
    const Record& r = records_[slot];
    for (std::size_t first = begin; first < end; first += 64) {
      const std::size_t count = std::min<std::size_t>(64, end - first);
      for (std::uint64_t m = columns_.passing(first, count, r.mean, r.label, reach); m != 0;
           m &= m - 1) {
        visit(slot, probes_[first + static_cast<std::size_t>(lowest_bit(m))].index);
      }
    }
  }

  Scalar scaled_gate_;  ///< the gate times 1 + margin
  Scalar inv_cell_;
  Scalar noise_;
  bool innovation_;
  std::array<Scalar, levels> bound_{};
  bool gridded_ = false;
  std::size_t live_ = 0;

  std::vector<Record> records_;
  std::array<CellHeadMap, levels> tables_;
  std::array<std::size_t, levels> level_tracks_{};
  std::uint32_t wide_head_ = CellHeadMap::none;
  IndexedMinHeap queue_;

  std::vector<Probe> probes_;     ///< per-frame scratch
  ProbeColumns<Scalar> columns_;  ///< probes_ in columns, for visit_probes
};

}  // namespace detail
}  // namespace agrimot
