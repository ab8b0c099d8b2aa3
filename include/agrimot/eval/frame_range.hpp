#pragma once
/// \file
/// A run of consecutive frames of a sequence, the unit every evaluation works on.

#include <cstddef>

namespace agrimot {

/// The frames with 0-based index in [begin, end), i.e. the frames numbered begin + 1 ... end in a
/// MOTChallenge file. An end past the last frame of a sequence is clamped to it.
struct FrameRange {
  std::size_t begin = 0;
  std::size_t end = 0;

  /// Frames 1 ... n: what the height-step evaluation of the world model uses.
  static FrameRange first(std::size_t n) { return {0, n}; }
};

}  // namespace agrimot
