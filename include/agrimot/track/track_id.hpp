#pragma once
/// \file
/// The identity of a track, on its own so that the types that only name tracks need no more.

#include <cstdint>

namespace agrimot {

/// Stable identity of a track: positive, increasing in order of birth, never reused.
using TrackId = std::uint64_t;

}  // namespace agrimot
