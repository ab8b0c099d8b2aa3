// fit_sphere at every scale a double (or float) can hold: far-away and tiny point sets are fitted
// through an exact power-of-two scaling, so that an ok() fit is finite and within a stated
// tolerance of the true sphere, and a fit the scalar cannot hold is out_of_range, never ok()
// with a non-finite value; degenerate sets keep their status at every scale.
#include "agrimot/perception/sphere_fit.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

namespace sphere_scale {

/// Whether every number of the fit is finite.
template <class Scalar>
bool all_finite(const agrimot::BasicSphereFit<Scalar>& f) {
  return f.center.allFinite() && std::isfinite(f.radius) && std::isfinite(f.rms) &&
         f.center_cov.allFinite();
}

/// `n` noise-free points of the sphere (c, r) that face the origin (the camera), as the range
/// residual needs, or all around it.
template <class Scalar>
std::vector<Eigen::Matrix<Scalar, 3, 1>> sphere_points(const Eigen::Vector3d& c, double r, int n,
                                                       bool facing, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0, 1);
  std::vector<Eigen::Matrix<Scalar, 3, 1>> pts;
  while (static_cast<int>(pts.size()) < n) {
    const Eigen::Vector3d d = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    // c / |c| without squaring c, which overflows at the largest scales.
    const Eigen::Vector3d towards = (c / c.cwiseAbs().maxCoeff()).normalized();
    if (facing && d.dot(towards) > -0.3) continue;
    pts.push_back((c + r * d).template cast<Scalar>());
  }
  return pts;
}

/// Fits spheres of centre scale * (0.1, 0.2, 1) and radius 0.05 * scale over decades of scale
/// with each residual and with RANSAC. Requires: never ok() with a non-finite value; ok() within
/// `tolerance` * r of the true centre and radius, and ok() for scales within [must_low,
/// must_high], with 5 or more points (4 random points of a sphere may be nearly coplanar, their
/// sphere as ill-conditioned as they are).
template <class Scalar>
void sweep(int low, int high, double must_low, double must_high, double tolerance) {
  std::mt19937_64 rng(1234);
  int fitted = 0;
  for (int e = low; e <= high; e += 2) {
    const double scale = std::pow(10.0, e);
    const Eigen::Vector3d c = scale * Eigen::Vector3d(0.1, 0.2, 1);
    const double r = 0.05 * scale;
    for (int mode = 0; mode < 3; ++mode) {
      agrimot::SphereFitOptions o;
      if (mode == 1) o.residual = agrimot::SphereResidual::range;
      if (mode == 2) {
        o.ransac = true;
        o.inlier_threshold = 1e-3 * r;
      }
      for (const int n : {4, 5, 40}) {
        if (mode == 2 && n < 40) continue;  // RANSAC draws its samples from many points
        const auto pts = sphere_points<Scalar>(c, r, n, mode == 1, rng);
        const agrimot::BasicSphereFit<Scalar> f = agrimot::fit_sphere(pts, o);
        INFO("scale 1e" << e << ", mode " << mode << ", " << n << " points: status "
                        << static_cast<int>(f.status) << ", centre " << f.center.transpose()
                        << ", radius " << f.radius);
        REQUIRE(f.center.allFinite());  // defined for every status
        if (n > 4 && scale >= must_low && scale <= must_high) REQUIRE(f.ok());
        if (!f.ok()) continue;
        ++fitted;
        REQUIRE(all_finite(f));
        if (n == 4) continue;
        // In units of r, whose squares do not overflow.
        REQUIRE(((f.center.template cast<double>() - c) / r).norm() <= tolerance);
        REQUIRE(std::abs(static_cast<double>(f.radius) / r - 1) <= tolerance);
      }
    }
  }
  CHECK(fitted > 0);
}

}  // namespace sphere_scale

TEST_CASE("fit_sphere_overflow: far-away and tiny double point sets fit within 1e-9 r",
          "[perception][sphere_fit][numerics]") {
  // The covariance, s² (JᵀJ)⁻¹ with s the rounding of the points, holds in a double up to about
  // 1e150; beyond, out_of_range (or ok() while it still fits).
  sphere_scale::sweep<double>(-306, 306, 1e-290, 1e150, 1e-9);
}

TEST_CASE("fit_sphere_overflow: far-away and tiny float point sets fit within 1e-3 r",
          "[perception][sphere_fit][numerics]") {
  sphere_scale::sweep<float>(-36, 36, 1e-30, 1e15, 1e-3);
}

TEST_CASE("fit_sphere_overflow: points whose differences overflow are out_of_range, not NaN",
          "[perception][sphere_fit][numerics]") {
  using Eigen::Vector3d;
  for (const double R : {1e200, 1e300, 1.5e308}) {
    // The unit sphere scaled to R: differences of 2R and squared norms overflow unscaled.
    const std::vector<Vector3d> pts{Vector3d(R, 0, 0),  Vector3d(-R, 0, 0),
                                    Vector3d(0, R, 0),  Vector3d(0, 0, R),
                                    Vector3d(0, 0, -R), Vector3d(0, -0.6 * R, 0.8 * R)};
    const agrimot::SphereFit f = agrimot::fit_sphere(pts);
    INFO("R = " << R << ": status " << static_cast<int>(f.status));
    CHECK(sphere_scale::all_finite(f));
    if (f.ok()) {
      CHECK(f.center.norm() <= 1e-12 * R);
      CHECK(std::abs(f.radius - R) <= 1e-12 * R);
    } else {
      // (JᵀJ)⁻¹ s² with s about 1e-16 R is beyond a double: the sphere cannot be reported.
      CHECK(f.status == agrimot::SphereFitStatus::out_of_range);
      CHECK(f.radius == 0);
      CHECK(f.inliers.empty());
    }
  }
}

TEST_CASE("fit_sphere_overflow: a small sphere far from the origin within rounding of its range",
          "[perception][sphere_fit][numerics]") {
  std::mt19937_64 rng(77);
  for (const double range : {1e3, 1e6}) {
    const Eigen::Vector3d c(0.1, 0.2, range);
    const auto pts = sphere_scale::sphere_points<double>(c, 0.05, 200, false, rng);
    const agrimot::SphereFit f = agrimot::fit_sphere(pts);
    REQUIRE(f.ok());
    // The points carry a rounding of about eps * range each; the centre is within a thousand of
    // those (the cap is the whole sphere, so the fit is well conditioned).
    const double rounding = std::numeric_limits<double>::epsilon() * range;
    CHECK((f.center - c).norm() <= 1e3 * rounding);
    CHECK(std::abs(f.radius - 0.05) <= 1e3 * rounding);
  }
  // Beyond 1e17 the 5 cm sphere is below the points' rounding: flat or a line, never ok().
  for (const double range : {1e100, 1e200}) {
    const auto pts =
        sphere_scale::sphere_points<double>(Eigen::Vector3d(0.1, 0.2, range), 0.05, 50, false, rng);
    const agrimot::SphereFit f = agrimot::fit_sphere(pts);
    CHECK_FALSE(f.ok());
    CHECK(sphere_scale::all_finite(f));
  }
}

TEST_CASE("fit_sphere_overflow: degenerate sets keep their status at every scale",
          "[perception][sphere_fit][numerics]") {
  using agrimot::SphereFitStatus;
  using Eigen::Vector3d;
  for (int e = -300; e <= 300; e += 25) {
    const double s = std::pow(10.0, e);
    INFO("scale 1e" << e);
    const auto check = [&](const std::vector<Vector3d>& pts, SphereFitStatus expected) {
      const agrimot::SphereFit f = agrimot::fit_sphere(pts);
      CHECK(f.status == expected);
      CHECK(sphere_scale::all_finite(f));
      CHECK(f.radius == 0);
    };
    check({}, SphereFitStatus::too_few_points);
    check({s * Vector3d(1, 2, 3)}, SphereFitStatus::too_few_points);
    check({s * Vector3d(1, 2, 3), s * Vector3d(1, 0, 3)}, SphereFitStatus::too_few_points);
    check({s * Vector3d(1, 2, 3), s * Vector3d(1, 0, 3), s * Vector3d(0, 0, 1)},
          SphereFitStatus::too_few_points);
    check(std::vector<Vector3d>(7, s * Vector3d(0.1, 0.2, 0.3)), SphereFitStatus::collinear);
    std::vector<Vector3d> line, circle;
    for (int k = 0; k < 9; ++k) {
      line.push_back(s * Vector3d(0.25 * k, 0.5 * k, 1 + 0.125 * k));
      const double phi = 0.7 * k;
      circle.push_back(s * Vector3d(0.5 + std::cos(phi), std::sin(phi), 2));
    }
    check(line, SphereFitStatus::collinear);
    check(circle, SphereFitStatus::coplanar);
  }
  // Non-finite points are rejected at every scale.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : {nan, inf, -inf}) {
    std::vector<Vector3d> pts(5, Vector3d(1e300, 0, 0));
    pts[3].y() = bad;
    CHECK_THROWS_AS(agrimot::fit_sphere(pts), agrimot::InvalidArgument);
  }
}
