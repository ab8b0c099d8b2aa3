#include "agrimot/core/validation.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/core/gaussian.hpp"

namespace {

const double not_a_number = std::numeric_limits<double>::quiet_NaN();
const double infinity = std::numeric_limits<double>::infinity();

Eigen::Matrix3d spd() {
  Eigen::Matrix3d m;
  m << 4, 1, 0.5,  //
      1, 3, 0.25,  //
      0.5, 0.25, 2;
  return m;
}

}  // namespace

using Catch::Contains;

TEST_CASE("require_non_negative: finite values >= 0 pass, the rest throw") {
  CHECK_NOTHROW(agrimot::require_non_negative(0.0, "dt"));
  CHECK_NOTHROW(agrimot::require_non_negative(2.5f, "dt"));
  for (double v : {-1e-300, -1.0, not_a_number, infinity, -infinity}) {
    CHECK_THROWS_AS(agrimot::require_non_negative(v, "dt"), agrimot::InvalidArgument);
  }
  CHECK_THROWS_WITH(agrimot::require_non_negative(-2.0, "model dt"),
                    Contains("model dt") && Contains("-2"));
}

TEST_CASE("require_finite: names the first non-finite entry") {
  Eigen::Vector3d v(1, 2, 3);
  CHECK_NOTHROW(agrimot::require_finite(v, "mean"));
  v(1) = not_a_number;
  CHECK_THROWS_AS(agrimot::require_finite(v, "mean"), agrimot::InvalidArgument);
  CHECK_THROWS_WITH(agrimot::require_finite(v, "mean"), Contains("mean") && Contains("(1, 0)"));
  Eigen::Matrix3d m = spd();
  m(2, 0) = -infinity;
  CHECK_THROWS_WITH(agrimot::require_finite(m, "cov"), Contains("(2, 0)") && Contains("inf"));
}

TEST_CASE("require_symmetric: relative tolerance on max |A - A^T|") {
  Eigen::Matrix3d m = spd();
  CHECK_NOTHROW(agrimot::require_symmetric(m, "cov"));
  // max |A| = 4; the default tolerance is sqrt(eps) = 1.49e-8, so a bound of 5.96e-8.
  m(0, 1) += 4e-8;
  CHECK_NOTHROW(agrimot::require_symmetric(m, "cov"));
  m(0, 1) += 4e-8;
  CHECK_THROWS_AS(agrimot::require_symmetric(m, "cov"), agrimot::InvalidArgument);
  CHECK_THROWS_WITH(agrimot::require_symmetric(m, "cov"),
                    Contains("cov") && Contains("not symmetric"));
  CHECK_NOTHROW(agrimot::require_symmetric(m, "cov", 1e-6));

  Eigen::Matrix3d with_nan = spd();
  with_nan(2, 1) = not_a_number;
  CHECK_THROWS_AS(agrimot::require_symmetric(with_nan, "cov"), agrimot::InvalidArgument);

  const Eigen::MatrixXd rectangular = Eigen::MatrixXd::Zero(2, 3);
  CHECK_THROWS_WITH(agrimot::require_symmetric(rectangular, "cov"), Contains("2x3"));
}

TEST_CASE("require_positive_definite: Cholesky must succeed") {
  CHECK_NOTHROW(agrimot::require_positive_definite(spd(), "cov"));
  CHECK_NOTHROW(agrimot::require_positive_definite(Eigen::Matrix3d::Identity() * 1e-300, "cov"));

  const Eigen::Matrix3d singular = Eigen::Vector3d(1, 0, 1).asDiagonal();
  const Eigen::Matrix3d negative = Eigen::Vector3d(1, -1e-9, 1).asDiagonal();
  Eigen::Matrix2d indefinite;  // eigenvalues 3 and -1
  indefinite << 1, 2, 2, 1;
  Eigen::Matrix3d nan_lower = spd();
  nan_lower(2, 0) = not_a_number;
  nan_lower(0, 2) = not_a_number;
  Eigen::Matrix3d inf_diagonal = spd();
  inf_diagonal(0, 0) = infinity;

  CHECK_THROWS_AS(agrimot::require_positive_definite(singular, "cov"), agrimot::InvalidArgument);
  CHECK_THROWS_AS(agrimot::require_positive_definite(negative, "cov"), agrimot::InvalidArgument);
  CHECK_THROWS_AS(agrimot::require_positive_definite(indefinite, "cov"), agrimot::InvalidArgument);
  CHECK_THROWS_AS(agrimot::require_positive_definite(nan_lower, "cov"), agrimot::InvalidArgument);
  CHECK_THROWS_AS(agrimot::require_positive_definite(inf_diagonal, "cov"),
                  agrimot::InvalidArgument);
  CHECK_THROWS_WITH(agrimot::require_positive_definite(singular, "track 7"),
                    Contains("track 7") && Contains("not positive definite"));
}

TEST_CASE("validate: mean and covariance of a Gaussian") {
  const agrimot::Gaussian3d good{Eigen::Vector3d(0.1, -0.2, 1.5), spd()};
  CHECK_NOTHROW(agrimot::validate(good, "detection"));
  CHECK_NOTHROW(agrimot::validate(
      agrimot::Gaussian3f{good.mean.cast<float>(), good.cov.cast<float>()}, "detection"));
  // In float the symmetry tolerance is √ε = 3.5e-4 of the largest entry: an asymmetry of 1e-5
  // of it passes, one of 1e-3 does not.
  agrimot::Gaussian3f single{good.mean.cast<float>(), good.cov.cast<float>()};
  const float largest = single.cov.cwiseAbs().maxCoeff();
  single.cov(1, 0) += 1e-5f * largest;
  CHECK_NOTHROW(agrimot::validate(single, "detection"));
  single.cov(1, 0) += 1e-3f * largest;
  CHECK_THROWS_WITH(agrimot::validate(single, "detection 5"),
                    Contains("detection 5 covariance") && Contains("not symmetric"));

  agrimot::Gaussian3d bad_mean = good;
  bad_mean.mean(2) = not_a_number;
  CHECK_THROWS_WITH(agrimot::validate(bad_mean, "detection 4"),
                    Contains("detection 4 mean") && Contains("(2, 0)"));

  agrimot::Gaussian3d bad_cov = good;
  bad_cov.cov(1, 1) = infinity;
  CHECK_THROWS_WITH(agrimot::validate(bad_cov, "detection"), Contains("detection covariance"));

  agrimot::Gaussian3d asymmetric = good;
  asymmetric.cov(0, 2) = 0.6;
  CHECK_THROWS_WITH(agrimot::validate(asymmetric, "detection"), Contains("not symmetric"));

  agrimot::Gaussian3d indefinite = good;
  indefinite.cov(2, 2) = -2;
  CHECK_THROWS_WITH(agrimot::validate(indefinite, "detection"), Contains("not positive definite"));

  CHECK_THROWS_AS(agrimot::validate(agrimot::Gaussian3d{}, "zero"), agrimot::InvalidArgument);
  CHECK_THROWS_WITH(agrimot::validate(bad_mean, nullptr), Contains("value mean"));
}

TEST_CASE("validate: the fast path accepts exactly what the separate checks accept") {
  // detail::is_valid decides validate()'s common case; the require_* checks are the
  // specification. Each case is a good Gaussian with one thing changed.
  const auto accepted = [](const agrimot::Gaussian3d& g) {
    try {
      agrimot::require_finite(g.mean, "mean");
      agrimot::require_finite(g.cov, "covariance");
      agrimot::require_symmetric(g.cov, "covariance");
      agrimot::require_positive_definite(g.cov, "covariance");
      return true;
    } catch (const agrimot::InvalidArgument&) {
      return false;
    }
  };
  const double tolerance = agrimot::default_symmetry_tolerance<double>();
  const agrimot::Gaussian3d good{Eigen::Vector3d(0.1, -0.2, 1.5), spd()};
  std::vector<agrimot::Gaussian3d> cases{good, agrimot::Gaussian3d{}};
  for (int k = 0; k < 3; ++k) {
    for (const double bad : {not_a_number, infinity, -infinity}) {
      cases.push_back(good);
      cases.back().mean(k) = bad;
    }
  }
  for (int k = 0; k < 9; ++k) {
    for (const double bad : {not_a_number, infinity, -infinity}) {
      cases.push_back(good);
      cases.back().cov(k) = bad;  // in either triangle
    }
  }
  // Asymmetry at the tolerance, max |A| = 4 and A(1, 0) = 1: a difference of exactly 4·tol = 2⁻²⁴
  // passes, the next larger double A(0, 1) fails (both differences are exact, by Sterbenz).
  const double at_bound = 1 + tolerance * 4;
  for (const double upper : {at_bound, std::nextafter(at_bound, 2.0), 1 + 8 * tolerance}) {
    cases.push_back(good);
    cases.back().cov(0, 1) = upper;
  }
  for (const double d22 : {2.0, 0.0, -2.0}) {
    cases.push_back(good);
    cases.back().cov(2, 2) = d22;
  }
  int valid = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    CAPTURE(c);
    const bool expected = accepted(cases[c]);
    CHECK(agrimot::detail::is_valid(cases[c], tolerance) == expected);
    valid += expected ? 1 : 0;
  }
  // The good Gaussian, the asymmetry at the bound and d22 = 2 (the good one again).
  CHECK(valid == 3);
}
