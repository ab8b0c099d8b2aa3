#pragma once
/// \file
/// Association cost between a predicted track and a detection: a squared Mahalanobis distance.

#include <cstdint>

#include <Eigen/Core>

#include "agrimot/core/gaussian.hpp"
#include "agrimot/core/small_cholesky.hpp"

namespace agrimot {

/// Which covariance the squared Mahalanobis distance is measured in.
enum class CostModel : std::uint8_t {
  /// Eq. (2) of the paper: the track's predicted position covariance alone. A track that missed
  /// frames grows uncertain and becomes cheap to match, and the detection's own noise is ignored.
  paper,
  /// The innovation covariance S = H P Hᵀ + R: the distance is χ²-distributed with 3 DoF when the
  /// association is true, so the gate means what it says.
  innovation,
};

namespace detail {

/// Squared Mahalanobis distance dᵀ Σ⁻¹ d given the Cholesky factor of Σ.
template <class Scalar>
Scalar squared_mahalanobis(const SmallCholesky<Scalar, 3>& cov_llt,
                           const Eigen::Matrix<Scalar, 3, 1>& d) {
  return cov_llt.solve_lower(d).squaredNorm();
}

/// Cost of pairing a predicted track position with a detection; `track_llt` is the Cholesky factor
/// of the track's predicted position covariance (used by CostModel::paper).
template <class Scalar>
Scalar association_cost(CostModel model, const Gaussian<Scalar, 3>& track,
                        const SmallCholesky<Scalar, 3>& track_llt,
                        const Gaussian<Scalar, 3>& detection) {
  const Eigen::Matrix<Scalar, 3, 1> d = detection.mean - track.mean;
  if (model == CostModel::paper) return squared_mahalanobis(track_llt, d);
  const SmallCholesky<Scalar, 3> innovation_llt(track.cov + detection.cov);
  return squared_mahalanobis(innovation_llt, d);
}

}  // namespace detail
}  // namespace agrimot
