#pragma once
/// \file
/// Resizing storage kept from call to call with headroom, so that a call slightly larger than
/// every earlier one does not allocate.

#include <cstddef>
#include <vector>

namespace agrimot {
namespace detail {

/// v.resize(n), reserving twice what is needed whenever the storage must grow.
template <class T>
void resize_with_headroom(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) v.reserve(2 * n);
  v.resize(n);
}

/// v.assign(n, value), reserving twice what is needed whenever the storage must grow.
template <class T>
void assign_with_headroom(std::vector<T>& v, std::size_t n, const T& value) {
  if (v.capacity() < n) v.reserve(2 * n);
  v.assign(n, value);
}

}  // namespace detail
}  // namespace agrimot
