#pragma once
/// \file
/// Indexing a std::vector by int, the index type of Assignment and of the solvers' arrays.

#include <cstddef>

namespace agrimot {
namespace detail {

/// v[i] for an index i >= 0 held as int; the conversion is written once here instead of at every
/// subscript.
template <class Vector>
auto& at(Vector& v, int i) {
  return v[static_cast<std::size_t>(i)];
}

}  // namespace detail
}  // namespace agrimot
