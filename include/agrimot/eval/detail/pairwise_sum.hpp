#pragma once
/// \file
/// Summation in the order NumPy uses for a contiguous array of doubles, so that averages over
/// the HOTA thresholds round exactly as TrackEval's np.mean does.

#include <cstddef>

namespace agrimot {
namespace detail {

/// NumPy's pairwise summation: below 8 values a plain running sum; up to 128 values eight
/// interleaved partial sums combined as a tree, then the remainder; above that the two halves
/// (split at a multiple of 8) summed separately.
inline double pairwise_sum(const double* a, std::size_t n) {
  if (n < 8) {
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += a[i];
    return sum;
  }
  if (n <= 128) {
    double r[8];
    for (std::size_t j = 0; j < 8; ++j) r[j] = a[j];
    std::size_t i = 8;
    for (; i < n - n % 8; i += 8) {
      for (std::size_t j = 0; j < 8; ++j) r[j] += a[i + j];
    }
    double sum = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) sum += a[i];
    return sum;
  }
  std::size_t half = n / 2;
  half -= half % 8;
  return pairwise_sum(a, half) + pairwise_sum(a + half, n - half);
}

}  // namespace detail
}  // namespace agrimot
