// agrimot.lift (the paper's Algorithm 1), its result agrimot.LiftResult, and agrimot.lift_config.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "agrimot/perception/lift.hpp"
#include "lift_options.hpp"
#include "perception_inputs.hpp"
#include "perception_parts.hpp"

namespace agrimot_python {
namespace {

/// What agrimot.lift returns: M kept detections, K input detections.
struct LiftOutput {
  py::array means;         // (M, 3)
  py::array covs;          // (M, 3, 3)
  py::array boxes;         // (M, 4)
  py::array scores;        // (M,)
  py::array labels;        // (M,) int64
  py::array radius;        // (M,)
  py::array source;        // (M,) str
  py::array input_index;   // (M,) int64
  py::array status;        // (K,) str
  py::array output_index;  // (K,) int64
  py::dict counts;
  std::size_t kept = 0;
};

/// The Python name of a lift status.
const char* status_name(agrimot::LiftStatus s) {
  switch (s) {
    case agrimot::LiftStatus::sphere:
      return "sphere";
    case agrimot::LiftStatus::centroid:
      return "centroid";
    case agrimot::LiftStatus::no_points:
      return "no_points";
    case agrimot::LiftStatus::outside_roi:
      return "outside_roi";
  }
  return "unknown";
}

/// A (n,) numpy array of fixed-width strings.
py::array string_array(const std::vector<const char*>& values) {
  py::list items;
  for (const char* v : values) items.append(v);
  return py::module_::import("numpy").attr("array")(items, py::arg("dtype") = "<U11");
}

/// lift on the cloud's float32 or float64 points in place, with the GIL released.
template <class Scalar>
agrimot::LiftResult run_lift(const std::vector<agrimot::Detection2d>& detections,
                             const CloudInput& cloud, const Eigen::Isometry3d& T,
                             const agrimot::LiftConfig& config) {
  const auto* data = static_cast<const Scalar*>(cloud.array.data());
  const agrimot::PointCloudView<Scalar> view(data, cloud.width, cloud.height);
  py::gil_scoped_release release;
  return agrimot::lift(detections, view, T, config);
}

/// The numpy arrays of a lift result; output_index inverts input_index.
LiftOutput lift_output(const agrimot::LiftResult& r) {
  const auto m = static_cast<py::ssize_t>(r.detections.size());
  const auto k = static_cast<py::ssize_t>(r.status.size());
  py::array_t<double> means = new_float64_array({m, 3});
  py::array_t<double> covs = new_float64_array({m, 3, 3});
  py::array_t<double> boxes = new_float64_array({m, 4});
  py::array_t<double> scores = new_float64_array({m});
  py::array_t<double> radius = new_float64_array({m});
  py::array_t<std::int64_t> labels(m);
  py::array_t<std::int64_t> input_index(m);
  py::array_t<std::int64_t> output_index(k);
  std::vector<const char*> source;
  std::vector<const char*> status;
  auto mean = means.mutable_unchecked<2>();
  auto cov = covs.mutable_unchecked<3>();
  auto box = boxes.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < m; ++i) {
    const agrimot::Detection3d& d = r.detections[static_cast<std::size_t>(i)];
    for (int a = 0; a < 3; ++a) {
      mean(i, a) = d.position.mean(a);
      for (int b = 0; b < 3; ++b) cov(i, a, b) = d.position.cov(a, b);
    }
    box(i, 0) = d.box.x;
    box(i, 1) = d.box.y;
    box(i, 2) = d.box.w;
    box(i, 3) = d.box.h;
    scores.mutable_at(i) = d.score;
    radius.mutable_at(i) = d.radius;
    labels.mutable_at(i) = d.label;
    input_index.mutable_at(i) =
        static_cast<std::int64_t>(r.input_index[static_cast<std::size_t>(i)]);
    source.push_back(d.source == agrimot::PositionSource::sphere ? "sphere" : "centroid");
  }
  for (py::ssize_t j = 0; j < k; ++j) output_index.mutable_at(j) = -1;
  for (py::ssize_t i = 0; i < m; ++i) output_index.mutable_at(input_index.at(i)) = i;
  for (const agrimot::LiftStatus s : r.status) status.push_back(status_name(s));
  LiftOutput out;
  out.means = means;
  out.covs = covs;
  out.boxes = boxes;
  out.scores = scores;
  out.labels = labels;
  out.radius = radius;
  out.source = string_array(source);
  out.input_index = input_index;
  out.status = string_array(status);
  out.output_index = output_index;
  out.counts["in"] = r.counts.in;
  out.counts["rejected"] = r.counts.rejected;
  out.counts["non_valid_sphere"] = r.counts.non_valid_sphere;
  out.counts["outside_roi"] = r.counts.outside_roi;
  out.counts["out"] = r.counts.out();
  out.kept = r.detections.size();
  return out;
}

/// agrimot.lift: every input converted and checked, then lift with the GIL released.
LiftOutput lift_py(const py::object& cloud, const py::object& masks, const py::object& boxes,
                   const py::object& scores, const py::object& labels, const py::object& pose,
                   const py::object& camera, double depth_scale, const std::string& preset,
                   const py::kwargs& overrides) {
  const agrimot::LiftConfig config = lift_config_from(preset, overrides);
  const Eigen::Isometry3d T = pose_from(pose, "pose");
  const std::vector<agrimot::Detection2d> detections =
      detections_from(masks, boxes, scores, labels);
  const CloudInput in = camera.is_none() ? cloud_input(cloud)
                                         : cloud_input(depth_to_cloud(cloud, camera, depth_scale));
  const agrimot::LiftResult r = in.single ? run_lift<float>(detections, in, T, config)
                                          : run_lift<double>(detections, in, T, config);
  return lift_output(r);
}

}  // namespace

void bind_lift(py::module_& m) {
  py::class_<LiftOutput>(m, "LiftResult", R"doc(
What agrimot.lift made of a frame's K detections: M kept 3D detections in the robot frame, and
what became of each input.

The kept detections' arrays (means, covs, boxes, labels, scores) go straight into
agrimot.Tracker.step(means, covs, stamp, boxes=boxes, labels=labels, scores=scores).
)doc")
      .def_readonly("means", &LiftOutput::means,
                    "(M, 3) float64: positions in the robot frame, metres.")
      .def_readonly("covs", &LiftOutput::covs,
                    "(M, 3, 3) float64: their covariances in the robot frame, m^2.")
      .def_readonly("boxes", &LiftOutput::boxes,
                    "(M, 4) float64: the image boxes (x, y, w, h) of the input detections.")
      .def_readonly("scores", &LiftOutput::scores, "(M,) float64: detector scores.")
      .def_readonly("labels", &LiftOutput::labels, "(M,) int64: class labels.")
      .def_readonly("radius", &LiftOutput::radius,
                    "(M,) float64: fitted sphere radius in metres, 0 for a centroid.")
      .def_readonly("source", &LiftOutput::source,
                    "(M,) str: 'sphere' (a valid sphere fit) or 'centroid' (the fallback, NSF).")
      .def_readonly("input_index", &LiftOutput::input_index,
                    "(M,) int64: the input detection each kept one came from.")
      .def_readonly("status", &LiftOutput::status,
                    "(K,) str, one per input detection: 'sphere', 'centroid' (kept), "
                    "'no_points' (RD: no valid cloud point under the mask) or 'outside_roi'.")
      .def_readonly("output_index", &LiftOutput::output_index,
                    "(K,) int64: the row of each input detection in the kept arrays, -1 when "
                    "dropped.")
      .def_readonly("counts", &LiftOutput::counts,
                    "The frame's counts (Table 2 of the paper): dict with 'in', 'rejected' (RD), "
                    "'non_valid_sphere' (NSF, counted before the ROI), 'outside_roi' and 'out'.")
      .def("__len__", [](const LiftOutput& r) { return r.kept; })
      .def("__repr__", [](const LiftOutput& r) {
        return "LiftResult(" + std::to_string(r.kept) + " of " +
               std::string(py::str(r.counts["in"])) +
               " detections kept, counts=" + std::string(py::repr(r.counts)) + ")";
      });
  m.def("lift", &lift_py, py::arg("cloud"), py::arg("masks"), py::arg("boxes") = py::none(),
        py::arg("scores") = py::none(), py::arg("labels") = py::none(), py::kw_only(),
        py::arg("pose"), py::arg("camera") = py::none(), py::arg("depth_scale") = 1.0,
        py::arg("preset") = "recommended", R"doc(
Algorithm 1 of the paper: lift a frame's 2D detections to 3D detections in the robot frame.

For each detection, in input order: the valid cloud points under its mask (finite, z > 0);
none -> dropped ('no_points', RD). Otherwise a sphere fit; a valid one (radius within
[radius_min, radius_max], centre behind the visible surface) gives the centre ('sphere'), else
the centroid of the points ('centroid', NSF). Position and covariance go to the robot frame with
`pose`, and detections outside the ROI are dropped ('outside_roi'). docs/perception.md has the
details. Releases the GIL while it lifts.

Parameters
----------
cloud : array_like, shape (H, W, 3), or (H, W) with `camera`
    The organized cloud registered to the masks, camera frame, metres (float32 and float64 are
    read in place; NaN or z <= 0 = no point). With `camera`, a depth image instead, as
    agrimot.depth_to_cloud reads it.
masks : array_like, shape (K, H, W), or list
    Boolean (or integer, non-zero = inside) masks over the whole frame, or a list of K items,
    each an (H, W) array or a COCO RLE dict {'size': [H, W], 'counts': str | bytes | list of
    int} as pycocotools writes it.
boxes : array_like, shape (K, 4), optional
    Image boxes (x, y, w, h): left column, top row, width, height in pixels (COCO's and
    MOTChallenge's convention; convert (x1, y1, x2, y2) boxes with w = x2 - x1, h = y2 - y1).
    None: the tight box of each mask's pixels. Carried to the output as they are.
scores : array_like, shape (K,), optional
    Detector scores (default 1).
labels : array_like of int, shape (K,), optional
    Class labels (default 0): integers, or floats that are whole numbers.
pose : array_like, shape (4, 4)
    Camera-to-robot transform T_rob_cam (rigid: rotation orthonormal to 1e-6, last row
    (0, 0, 0, 1)).
camera : PinholeCamera or mapping or sequence, optional
    Intrinsics of the depth image `cloud` (see agrimot.depth_to_cloud).
depth_scale : float, optional
    Metres per depth unit of the depth image (default 1).
preset : {'recommended', 'paper'}
    The settings to start from: 'paper' is the paper as published (least-squares fit, plain
    centroid, fixed R = 0.01 I m^2), 'recommended' adds RANSAC and range residuals, the sensor
    noise model and the centroid offset (docs/perception.md).
**overrides
    Settings that replace the preset's, named as the fields of agrimot::LiftConfig:
    radius_min, radius_max (m), fit (dict of fit_sphere's keywords to change), max_fit_points
    (0: all), covariance ('fixed' | 'sensor'), fixed_covariance ((3, 3) m^2), noise (dict of
    range_sigma_offset, range_sigma_slope, lateral_sigma_slope, extrinsic_sigma),
    centroid_offset_factor, centroid_sigma_factor, roi ((2, 3) [lower, upper] in the robot
    frame, +-inf for an open side; None: no ROI). agrimot.lift_config shows them all. Changing
    radius_min or radius_max does not change the fit's RANSAC radius bounds: pass
    fit={'min_radius': ..., 'max_radius': ...} too.

Returns
-------
LiftResult
    means (M, 3), covs (M, 3, 3), boxes (M, 4), scores (M,), labels (M,), radius (M,),
    source (M,), input_index (M,); status (K,), output_index (K,); counts (dict).

Raises
------
agrimot.InvalidArgument
    For a wrong shape, masks of another size than the cloud, K differing among masks, boxes,
    scores and labels, a non-finite score, box or pose, a label that is not a whole number in
    the range of int, a pose that is not rigid, a malformed
    RLE dict or count list, a setting out of its domain, an image beyond 2**26 pixels or masks
    beyond 2**28 pixels in all.
agrimot.ParseError
    For a malformed COCO RLE counts string.
TypeError
    For a dtype that cannot be read (float masks, complex or object arrays), an unknown setting
    or a setting of the wrong type.
)doc");
  m.def(
      "lift_config",
      [](const std::string& preset, const py::kwargs& overrides) {
        return lift_config_dict(lift_config_from(preset, overrides));
      },
      py::arg("preset") = "recommended", R"doc(
Every setting of agrimot.lift for a preset with overrides, as a dict.

Parameters
----------
preset : {'recommended', 'paper'}
    The preset.
**overrides
    As agrimot.lift takes them.

Returns
-------
dict
    radius_min, radius_max, fit (dict), max_fit_points, covariance, fixed_covariance (3, 3),
    noise (dict), centroid_offset_factor, centroid_sigma_factor, roi (2, 3). lift(...,
    **lift_config(preset)) uses exactly these settings.

Raises
------
agrimot.InvalidArgument, TypeError
    As agrimot.lift for the settings.
)doc");
}

}  // namespace agrimot_python
