#pragma once
/// \file
/// The frame's detections as the spatial index tests them against a track: one array per
/// coordinate, so that one instruction tests a track against two detections.

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "agrimot/core/detail/vector_headroom.hpp"

namespace agrimot {
namespace detail {

/// Probe k: mean (x, y, z), reach and label. The test of a track against probe k is
/// (label_k == label) and |mean_k − m|² ≤ reach + reach_k, the squared norm summed x, y, z.
template <class Scalar>
class ProbeColumns {
 public:
  /// A point in space.
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;

  /// Holds n probes, whose values are unspecified until set().
  void resize(std::size_t n) {
    resize_with_headroom(x_, n);
    resize_with_headroom(y_, n);
    resize_with_headroom(z_, n);
    resize_with_headroom(reach_, n);
    resize_with_headroom(label_, n);
  }

  /// Sets probe k.
  void set(std::size_t k, const Vector3& mean, Scalar reach, int label) noexcept {
    x_[k] = mean.x();
    y_[k] = mean.y();
    z_[k] = mean.z();
    reach_[k] = reach;
    label_[k] = label;
  }

  /// Bit i is set when probe first + i passes the test against a track at m of `label` and
  /// `reach`; count <= 64. No branch depends on the data: which probes pass is as good as random.
  std::uint64_t passing(std::size_t first, std::size_t count, const Vector3& m, int label,
                        Scalar reach) const noexcept {
    std::size_t i = 0;
    std::uint64_t mask = 0;
#if defined(__SSE2__)
    if constexpr (std::is_same_v<Scalar, double>) {
      const __m128d mx = _mm_set1_pd(m.x());
      const __m128d my = _mm_set1_pd(m.y());
      const __m128d mz = _mm_set1_pd(m.z());
      const __m128d mr = _mm_set1_pd(reach);
      const __m128i ml = _mm_set1_epi32(label);
      for (const std::size_t even = count & ~std::size_t{1}; i < even; i += 2) {
        const std::size_t k = first + i;
        const __m128d dx = _mm_sub_pd(_mm_loadu_pd(&x_[k]), mx);
        const __m128d dy = _mm_sub_pd(_mm_loadu_pd(&y_[k]), my);
        const __m128d dz = _mm_sub_pd(_mm_loadu_pd(&z_[k]), mz);
        const __m128d d2 =
            _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz));
        const __m128d near = _mm_cmple_pd(d2, _mm_add_pd(mr, _mm_loadu_pd(&reach_[k])));
        // The two 32-bit labels, compared, then each widened to its lane of 64 bits.
        __m128i same = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(&label_[k]));
        same = _mm_cmpeq_epi32(same, ml);
        same = _mm_unpacklo_epi32(same, same);
        const int bits = _mm_movemask_pd(_mm_and_pd(near, _mm_castsi128_pd(same)));
        mask |= static_cast<std::uint64_t>(bits) << i;
      }
    }
#endif
    for (; i < count; ++i) {
      mask |= static_cast<std::uint64_t>(passes(first + i, m, label, reach)) << i;
    }
    return mask;
  }

 private:
  bool passes(std::size_t k, const Vector3& m, int label, Scalar reach) const noexcept {
    const Scalar dx = x_[k] - m.x();
    const Scalar dy = y_[k] - m.y();
    const Scalar dz = z_[k] - m.z();
    // Both tests evaluated and combined by `&`, not `&&`: no branch on the data.
    const bool same_label = label_[k] == label;
    const bool near = dx * dx + dy * dy + dz * dz <= reach + reach_[k];
    return same_label & near;
  }

  std::vector<Scalar> x_, y_, z_, reach_;
  std::vector<int> label_;
};

}  // namespace detail
}  // namespace agrimot
