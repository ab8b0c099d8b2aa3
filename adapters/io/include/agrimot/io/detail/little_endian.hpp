#pragma once
/// \file
/// Little-endian binary values assembled byte by byte, so files read and write the same on any
/// host: PCD data sections and PLY bodies.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace agrimot::io::detail {

/// The unsigned integer stored little-endian at p.
template <class U>
U load_le(const std::uint8_t* p) noexcept {
  U value = 0;
  for (std::size_t k = sizeof(U); k-- > 0;) value = static_cast<U>(value << 8 | p[k]);
  return value;
}

/// Stores `value` little-endian at p[0, sizeof(U)).
template <class U>
void store_le(U value, std::uint8_t* p) noexcept {
  for (std::size_t k = 0; k < sizeof(U); ++k) p[k] = static_cast<std::uint8_t>(value >> (8 * k));
}

/// The value whose object representation is `bits` (std::bit_cast before C++20).
template <class Float, class Bits>
Float bit_cast_to(Bits bits) noexcept {
  static_assert(sizeof(Float) == sizeof(Bits), "bit_cast_to needs equal sizes");
  Float value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

}  // namespace agrimot::io::detail
