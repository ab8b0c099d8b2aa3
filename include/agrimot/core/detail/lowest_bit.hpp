#pragma once
/// \file
/// The index of the lowest set bit of a 64-bit mask.

#include <cstdint>

namespace agrimot {
namespace detail {

/// Index of the lowest set bit of m != 0.
inline int lowest_bit(std::uint64_t m) noexcept {
#if defined(__GNUC__)
  return __builtin_ctzll(m);
#else
  int i = 0;
  for (; (m & 1) == 0; m >>= 1) ++i;
  return i;
#endif
}

}  // namespace detail
}  // namespace agrimot
