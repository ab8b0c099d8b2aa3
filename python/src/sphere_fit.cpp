// agrimot.fit_sphere and its result, agrimot.SphereFit.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/io/limits.hpp"
#include "agrimot/perception/sphere_fit.hpp"
#include "arrays.hpp"
#include "lift_options.hpp"
#include "perception_parts.hpp"

namespace agrimot_python {
namespace {

using agrimot::InvalidArgument;

/// What agrimot.fit_sphere returns.
struct FitResult {
  py::array_t<double> center;
  double radius = 0;
  double rms = 0;
  std::string status;
  py::array_t<std::int64_t> inliers;
  py::array_t<double> center_cov;
  int iterations = 0;
};

/// The Python name of a sphere fit status.
const char* status_name(agrimot::SphereFitStatus s) {
  switch (s) {
    case agrimot::SphereFitStatus::ok:
      return "ok";
    case agrimot::SphereFitStatus::too_few_points:
      return "too_few_points";
    case agrimot::SphereFitStatus::collinear:
      return "collinear";
    case agrimot::SphereFitStatus::coplanar:
      return "coplanar";
    case agrimot::SphereFitStatus::no_consensus:
      return "no_consensus";
    case agrimot::SphereFitStatus::out_of_range:
      return "out_of_range";
  }
  return "unknown";
}

/// agrimot.fit_sphere: the options and points checked, then the fit with the GIL released.
FitResult fit_sphere_py(const py::object& points, const std::string& residual, int max_iterations,
                        double step_tolerance, double degeneracy_tolerance, bool ransac,
                        double inlier_threshold, int ransac_max_samples, double ransac_confidence,
                        double min_radius, double max_radius, std::uint64_t seed) {
  agrimot::SphereFitOptions o;
  o.residual = residual_from(residual);
  o.max_iterations = max_iterations;
  o.step_tolerance = step_tolerance;
  o.degeneracy_tolerance = degeneracy_tolerance;
  o.ransac = ransac;
  o.inlier_threshold = inlier_threshold;
  o.ransac_max_samples = ransac_max_samples;
  o.ransac_confidence = ransac_confidence;
  o.min_radius = min_radius;
  o.max_radius = max_radius;
  o.seed = seed;
  check_fit_options(o);
  py::array a = py::array::ensure(points);
  if (!a) throw py::type_error("points must be an array of numbers");
  require_shape(a, "points", {-1, 3});
  if (static_cast<std::size_t>(a.shape(0)) > agrimot::io::Limits::max_cloud_points) {
    throw InvalidArgument("points: " + std::to_string(a.shape(0)) + " points exceed the limit of " +
                          std::to_string(agrimot::io::Limits::max_cloud_points) +
                          " (agrimot::io::Limits::max_cloud_points)");
  }
  const Float64Array p = as_float64(a, "points");
  require_finite(p, "points");
  std::vector<Eigen::Vector3d> pts(static_cast<std::size_t>(p.shape(0)));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pts[i] = Eigen::Vector3d(p.data() + 3 * i);
  }
  agrimot::SphereFit fit;
  {
    py::gil_scoped_release release;
    fit = agrimot::fit_sphere(pts, o);
  }
  FitResult r;
  r.center = new_float64_array({3});
  r.center_cov = new_float64_array({3, 3});
  for (int i = 0; i < 3; ++i) {
    r.center.mutable_at(i) = fit.center(i);
    for (int j = 0; j < 3; ++j) r.center_cov.mutable_at(i, j) = fit.center_cov(i, j);
  }
  r.radius = fit.radius;
  r.rms = fit.rms;
  r.status = status_name(fit.status);
  r.inliers = py::array_t<std::int64_t>(static_cast<py::ssize_t>(fit.inliers.size()));
  for (std::size_t i = 0; i < fit.inliers.size(); ++i) {
    r.inliers.mutable_at(static_cast<py::ssize_t>(i)) = static_cast<std::int64_t>(fit.inliers[i]);
  }
  r.iterations = fit.iterations;
  return r;
}

}  // namespace

void bind_fit_sphere(py::module_& m) {
  py::class_<FitResult>(m, "SphereFit", R"doc(
A sphere fitted by agrimot.fit_sphere.

When status is not "ok", center holds the mean of the points (zero for none) and radius, rms and
center_cov are zero and inliers is empty: defined, never NaN.
)doc")
      .def_readonly("center", &FitResult::center, "Centre of the sphere, shape (3,).")
      .def_readonly("radius", &FitResult::radius, "Radius of the sphere.")
      .def_readonly("rms", &FitResult::rms,
                    "Root mean square of the inliers' residuals at the solution.")
      .def_readonly("status", &FitResult::status,
                    "'ok', or why no sphere was fitted: 'too_few_points' (under 4), 'collinear', "
                    "'coplanar', 'no_consensus' (RANSAC found no sphere within the radius bounds "
                    "with 4 or more inliers) or 'out_of_range'.")
      .def_property_readonly(
          "ok", [](const FitResult& r) { return r.status == "ok"; }, "Whether status is 'ok'.")
      .def_readonly("inliers", &FitResult::inliers,
                    "Indices (int64) of the points the fit used: all of them without RANSAC.")
      .def_readonly("center_cov", &FitResult::center_cov,
                    "Covariance (3, 3) of the centre: residual variance times the centre block "
                    "of the inverse Gauss-Newton matrix at the solution.")
      .def_readonly("iterations", &FitResult::iterations, "Refinement iterations of the final fit.")
      .def("__repr__", [](const FitResult& r) {
        const py::object c = r.center.attr("tolist")();
        return "SphereFit(status='" + r.status + "', center=" + std::string(py::repr(c)) +
               ", radius=" + std::string(py::repr(py::float_(r.radius))) + ")";
      });
  const agrimot::SphereFitOptions d;
  m.def("fit_sphere", &fit_sphere_py, py::arg("points"), py::kw_only(),
        py::arg("residual") = "surface", py::arg("max_iterations") = d.max_iterations,
        py::arg("step_tolerance") = d.step_tolerance,
        py::arg("degeneracy_tolerance") = d.degeneracy_tolerance, py::arg("ransac") = d.ransac,
        py::arg("inlier_threshold") = d.inlier_threshold,
        py::arg("ransac_max_samples") = d.ransac_max_samples,
        py::arg("ransac_confidence") = d.ransac_confidence, py::arg("min_radius") = d.min_radius,
        py::arg("max_radius") = d.max_radius, py::arg("seed") = d.seed, R"doc(
Fit a sphere to points: algebraic least squares, then the geometric refinement (Newton's method
on the surface distances, Levenberg-Marquardt on the range residuals); with ransac=True, a seeded
MSAC search for the inliers first.

The keywords are the fields of agrimot::SphereFitOptions, with its defaults. Releases the GIL
while it fits.

Parameters
----------
points : array_like, shape (N, 3)
    The points, any real dtype (computed in float64); N up to 2**26.
residual : {'surface', 'range'}
    What the refinement minimizes: the distance to the surface, or the distance along the ray
    from the origin (the camera centre) for points of a depth camera in its own frame.
max_iterations : int
    Refinement iterations at most, each ending with an accepted step (0: the algebraic fit alone).
step_tolerance, degeneracy_tolerance : float
    Stop when a step moves by less than this fraction of the radius; eigenvalue fraction below
    which the points count as coplanar or collinear.
ransac : bool
    Search for inliers by RANSAC first.
inlier_threshold : float
    RANSAC: a point is an inlier within this distance of the surface (the points' unit).
ransac_max_samples : int
    RANSAC: samples of 4 points drawn at most.
ransac_confidence : float
    RANSAC: stop once an all-inlier sample was drawn with this probability, in (0, 1).
min_radius, max_radius : float
    RANSAC: candidate spheres outside these radii are skipped.
seed : int
    RANSAC's seed: equal seeds and points give equal results on every platform.

Returns
-------
SphereFit
    center (3,), radius, rms, status, ok, inliers, center_cov (3, 3), iterations.

Raises
------
agrimot.InvalidArgument
    For a wrong shape, a non-finite point, more than 2**26 points, an option out of its domain,
    or, with residual='range', a point at the origin.
TypeError
    For a dtype that is not real.
)doc");
}

}  // namespace agrimot_python
