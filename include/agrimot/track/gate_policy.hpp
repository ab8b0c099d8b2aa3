#pragma once
/// \file
/// How the χ² gate enters the assignment problem.

#include <cstdint>

namespace agrimot {

/// Both policies forbid pairs whose cost exceeds the gate before the assignment is solved; solving
/// on raw costs and discarding pairs afterwards would let one far false positive displace a true
/// association.
enum class GatePolicy : std::uint8_t {
  /// The paper with DeepSORT's gate: match as many allowed pairs as possible, at least total cost.
  forbid,
  /// Leaving a track or a detection unmatched costs gate / 2 each, so a pair is matched only when
  /// that is cheaper than leaving both out (the min-cost formulation; it may match fewer pairs).
  unassigned_cost,
};

}  // namespace agrimot
