// agrimot.simulate_plant: one plant of the simulated greenhouse (agrimot::sim) seen along the
// paper's camera path, its frames rendered on demand as numpy arrays, with the ground truth.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "agrimot/core/error.hpp"
#include "agrimot/dataset/pinhole_camera.hpp"
#include "agrimot/io/limits.hpp"
#include "agrimot/sim/simulated_sequence.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "perception_inputs.hpp"

namespace agrimot_python {
namespace {

using agrimot::InvalidArgument;
using agrimot::sim::SimulatedSequence;
using agrimot::sim::SimulationConfig;

/// One rendered frame, every array owned by Python.
struct SimulatedFrame {
  std::int64_t index = 0;
  double stamp = 0;
  int height_step = 0;
  py::array pose, cloud, masks, boxes, scores, labels;
  py::array truth_ids, truth_boxes, truth_centers, truth_radii, mot_gt;
};

/// A simulated plant: the greenhouse and path of a config, frames rendered when asked for.
struct SimulatedPlant {
  SimulationConfig config;
  std::shared_ptr<const SimulatedSequence> sequence;

  std::size_t size() const { return sequence->sequence().frames.size(); }
};

/// Python's iterator over a plant's frames, rendering each when it is reached.
struct FrameIterator {
  SimulatedPlant plant;
  std::size_t next = 0;
};

/// The cloud as an (H, W, 3) float32 array that owns it (no copy).
py::array cloud_array(agrimot::PointCloud<float>&& cloud) {
  auto* owned = new agrimot::PointCloud<float>(std::move(cloud));
  const py::capsule release(owned,
                            [](void* p) { delete static_cast<agrimot::PointCloud<float>*>(p); });
  return py::array_t<float>({static_cast<py::ssize_t>(owned->height()),
                             static_cast<py::ssize_t>(owned->width()), static_cast<py::ssize_t>(3)},
                            owned->data(), release);
}

/// Frame k (negative: from the end) of `plant`, rendered with the GIL released.
SimulatedFrame frame_of(const SimulatedPlant& plant, py::ssize_t k) {
  const auto n = static_cast<py::ssize_t>(plant.size());
  if (k < 0) k += n;
  if (k < 0 || k >= n) throw py::index_error("frame index out of range");
  agrimot::FrameRecord r;
  {
    py::gil_scoped_release release;
    r = plant.sequence->frame(static_cast<std::size_t>(k));
  }
  const agrimot::SequenceFrame& f = plant.sequence->sequence().frames[static_cast<std::size_t>(k)];
  SimulatedFrame out;
  out.index = f.index;
  out.stamp = f.stamp;
  out.height_step = f.height_step;
  out.pose = pose_array(f.T_rob_cam);
  const int h = r.cloud.height();
  const int w = r.cloud.width();
  out.cloud = cloud_array(std::move(r.cloud));

  const auto nd = static_cast<py::ssize_t>(r.detections.size());
  py::array_t<bool> masks({nd, static_cast<py::ssize_t>(h), static_cast<py::ssize_t>(w)});
  bool* m = masks.mutable_data();
  std::fill(m, m + masks.size(), false);
  py::array_t<double> boxes = new_float64_array({nd, 4});
  py::array_t<double> scores = new_float64_array({nd});
  py::array_t<std::int64_t> labels(nd);
  for (py::ssize_t j = 0; j < nd; ++j) {
    const agrimot::Detection2d& d = r.detections[static_cast<std::size_t>(j)];
    const agrimot::Box<int>& region = d.mask.region();
    bool* plane = m + j * h * w;
    for (int row = region.y; row < region.y + region.h; ++row) {
      for (int col = region.x; col < region.x + region.w; ++col) {
        plane[static_cast<std::ptrdiff_t>(row) * w + col] = d.mask(row, col);
      }
    }
    boxes.mutable_at(j, 0) = d.box.x;
    boxes.mutable_at(j, 1) = d.box.y;
    boxes.mutable_at(j, 2) = d.box.w;
    boxes.mutable_at(j, 3) = d.box.h;
    scores.mutable_at(j) = d.score;
    labels.mutable_at(j) = d.label;
  }
  out.masks = masks;
  out.boxes = boxes;
  out.scores = scores;
  out.labels = labels;

  const auto nt = static_cast<py::ssize_t>(r.truth.size());
  py::array_t<std::int64_t> ids(nt);
  py::array_t<double> tboxes = new_float64_array({nt, 4});
  py::array_t<double> centers = new_float64_array({nt, 3});
  py::array_t<double> radii = new_float64_array({nt});
  py::array_t<double> gt = new_float64_array({nt, 10});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (py::ssize_t i = 0; i < nt; ++i) {
    const agrimot::TruthObject& t = r.truth[static_cast<std::size_t>(i)];
    ids.mutable_at(i) = t.id;
    const double b[4] = {t.box.x, t.box.y, t.box.w, t.box.h};
    const double row[10] = {static_cast<double>(f.index),
                            static_cast<double>(t.id),
                            b[0],
                            b[1],
                            b[2],
                            b[3],
                            1,
                            -1,
                            -1,
                            -1};
    for (int c = 0; c < 4; ++c) tboxes.mutable_at(i, c) = b[c];
    for (int c = 0; c < 10; ++c) gt.mutable_at(i, c) = row[c];
    for (int c = 0; c < 3; ++c) centers.mutable_at(i, c) = t.center ? (*t.center)(c) : nan;
    radii.mutable_at(i) = t.radius ? *t.radius : nan;
  }
  out.truth_ids = ids;
  out.truth_boxes = tboxes;
  out.truth_centers = centers;
  out.truth_radii = radii;
  out.mot_gt = gt;
  return out;
}

/// agrimot.simulate_plant: the config checked and the greenhouse grown (GIL released).
SimulatedPlant simulate_plant(std::uint64_t seed, int plant, int heights, int viewpoints,
                              const std::string& detector, const py::object& camera,
                              int min_visible_pixels, double max_range) {
  SimulationConfig c;
  c.seed = seed;
  c.plant = plant;
  c.heights = heights;
  c.viewpoints = viewpoints;
  if (detector == "calibrated") {
    c.detector = agrimot::sim::DetectorMode::calibrated;
  } else if (detector == "oracle") {
    c.detector = agrimot::sim::DetectorMode::oracle;
  } else {
    throw InvalidArgument("detector must be 'calibrated' or 'oracle', not '" + detector + "'");
  }
  if (!camera.is_none()) {
    if (!py::isinstance<agrimot::PinholeCamera>(camera)) {
      throw py::type_error("camera must be an agrimot.PinholeCamera or None");
    }
    c.camera = camera.cast<agrimot::PinholeCamera>();
    const auto pixels =
        static_cast<std::size_t>(c.camera.width) * static_cast<std::size_t>(c.camera.height);
    if (pixels > agrimot::io::Limits::max_image_pixels) {
      throw InvalidArgument("camera: " + std::to_string(pixels) + " pixels exceed the limit of " +
                            std::to_string(agrimot::io::Limits::max_image_pixels));
    }
  }
  c.min_visible_pixels = min_visible_pixels;
  c.max_range = max_range;
  if (viewpoints > 100) {
    throw InvalidArgument("viewpoints must be at most 100 (as agrimot-sim's --viewpoints)");
  }
  SimulatedPlant out;
  out.config = c;
  py::gil_scoped_release release;
  out.sequence = std::make_shared<const SimulatedSequence>(c);
  return out;
}

/// agrimot.SimulatedFrame.
void bind_frame(py::module_& m) {
  py::class_<SimulatedFrame>(m, "SimulatedFrame", R"doc(
One rendered frame of a simulated plant: what the camera and the detector give, and the truth.

Feed it to agrimot.lift(frame.cloud, frame.masks, frame.boxes, frame.scores, frame.labels,
pose=frame.pose); stack frame.mot_gt of every frame for agrimot.evaluate_mot.
)doc")
      .def_readonly("index", &SimulatedFrame::index, "MOTChallenge frame number: 1, 2, ...")
      .def_readonly("stamp", &SimulatedFrame::stamp, "Time stamp in seconds.")
      .def_readonly("height_step", &SimulatedFrame::height_step,
                    "Level of the camera path: 1, 2, ..., non-decreasing.")
      .def_readonly("pose", &SimulatedFrame::pose, "(4, 4) camera-to-robot transform T_rob_cam.")
      .def_readonly("cloud", &SimulatedFrame::cloud,
                    "(H, W, 3) float32 organized cloud, camera frame, metres; NaN = no return.")
      .def_readonly("masks", &SimulatedFrame::masks,
                    "(K, H, W) bool: the detector's masks, registered to the cloud.")
      .def_readonly("boxes", &SimulatedFrame::boxes, "(K, 4) float64 boxes (x, y, w, h), pixels.")
      .def_readonly("scores", &SimulatedFrame::scores, "(K,) float64 detector scores.")
      .def_readonly("labels", &SimulatedFrame::labels, "(K,) int64 class labels (all 0).")
      .def_readonly("truth_ids", &SimulatedFrame::truth_ids,
                    "(T,) int64 ids of the tomatoes of the plant of interest in view (at least "
                    "min_visible_pixels visible), as SimulatedPlant.fruit_ids.")
      .def_readonly("truth_boxes", &SimulatedFrame::truth_boxes,
                    "(T, 4) float64 tight boxes (x, y, w, h) of their visible pixels.")
      .def_readonly("truth_centers", &SimulatedFrame::truth_centers,
                    "(T, 3) float64 centres in the robot frame, metres.")
      .def_readonly("truth_radii", &SimulatedFrame::truth_radii, "(T,) float64 radii, metres.")
      .def_readonly("mot_gt", &SimulatedFrame::mot_gt,
                    "(T, 10) float64 MOTChallenge ground-truth rows of this frame: frame, id, x, "
                    "y, w, h, 1, -1, -1, -1.")
      .def("__repr__", [](const SimulatedFrame& f) {
        return "SimulatedFrame(index=" + std::to_string(f.index) +
               ", height_step=" + std::to_string(f.height_step) + ", " +
               std::to_string(f.masks.shape(0)) + " detections, " +
               std::to_string(f.truth_ids.shape(0)) + " tomatoes in view)";
      });
}

/// agrimot.SimulatedPlant and its frame iterator.
void bind_plant(py::module_& m) {
  py::class_<FrameIterator>(m, "_SimulatedFrameIterator")
      .def("__iter__", [](FrameIterator& it) -> FrameIterator& { return it; })
      .def("__next__", [](FrameIterator& it) {
        if (it.next >= it.plant.size()) throw py::stop_iteration();
        return frame_of(it.plant, static_cast<py::ssize_t>(it.next++));
      });
  py::class_<SimulatedPlant>(m, "SimulatedPlant", R"doc(
One plant of the simulated greenhouse and its recording along the paper's camera path.

A sequence of SimulatedFrame: len(plant) frames, plant[k] renders frame k (0-based; negative
indices count from the end) on demand, the same frame for the same settings every time;
`for frame in plant` renders them in order. The path's poses, stamps and height steps and the
plant's tomatoes are known without rendering.
)doc")
      .def("__len__", &SimulatedPlant::size)
      .def(
          "__iter__",
          [](const SimulatedPlant& p) {
            return FrameIterator{p, 0};
          },
          "The frames in order, each rendered when it is reached.")
      .def("__getitem__", &frame_of, py::arg("k"),
           "Frame k (0-based), rendered now. Releases the GIL while it renders.")
      .def_property_readonly(
          "name", [](const SimulatedPlant& p) { return p.sequence->sequence().name; },
          "Sequence name: 'plant_01' for plant 0, ...")
      .def_property_readonly(
          "camera", [](const SimulatedPlant& p) { return p.config.camera; },
          "The agrimot.PinholeCamera of every frame.")
      .def_property_readonly(
          "seed", [](const SimulatedPlant& p) { return p.config.seed; }, "Greenhouse seed.")
      .def_property_readonly(
          "plant", [](const SimulatedPlant& p) { return p.config.plant; },
          "Index of the plant of interest in its row.")
      .def_property_readonly(
          "poses",
          [](const SimulatedPlant& p) {
            const auto& frames = p.sequence->sequence().frames;
            py::array_t<double> out(
                {static_cast<py::ssize_t>(frames.size()), py::ssize_t{4}, py::ssize_t{4}});
            auto o = out.mutable_unchecked<3>();
            for (std::size_t k = 0; k < frames.size(); ++k) {
              for (int r = 0; r < 4; ++r) {
                for (int c = 0; c < 4; ++c) {
                  o(static_cast<py::ssize_t>(k), r, c) = frames[k].T_rob_cam.matrix()(r, c);
                }
              }
            }
            return out;
          },
          "(N, 4, 4) camera-to-robot transform of every frame.")
      .def_property_readonly(
          "stamps",
          [](const SimulatedPlant& p) {
            const auto& frames = p.sequence->sequence().frames;
            py::array_t<double> out(static_cast<py::ssize_t>(frames.size()));
            for (std::size_t k = 0; k < frames.size(); ++k) {
              out.mutable_at(static_cast<py::ssize_t>(k)) = frames[k].stamp;
            }
            return out;
          },
          "(N,) time stamps in seconds.")
      .def_property_readonly(
          "height_steps",
          [](const SimulatedPlant& p) {
            const auto& frames = p.sequence->sequence().frames;
            py::array_t<std::int64_t> out(static_cast<py::ssize_t>(frames.size()));
            for (std::size_t k = 0; k < frames.size(); ++k) {
              out.mutable_at(static_cast<py::ssize_t>(k)) = frames[k].height_step;
            }
            return out;
          },
          "(N,) int64 height step (path level) of every frame.")
      .def_property_readonly(
          "fruit_ids",
          [](const SimulatedPlant& p) {
            const auto& fruits = p.sequence->fruits();
            py::array_t<std::int64_t> out(static_cast<py::ssize_t>(fruits.size()));
            for (std::size_t i = 0; i < fruits.size(); ++i) {
              out.mutable_at(static_cast<py::ssize_t>(i)) = fruits[i].id;
            }
            return out;
          },
          "(F,) int64 ids of every tomato of the plant of interest: 1, 2, ..., F.")
      .def_property_readonly(
          "fruit_centers",
          [](const SimulatedPlant& p) {
            const auto& fruits = p.sequence->fruits();
            py::array_t<double> out =
                new_float64_array({static_cast<py::ssize_t>(fruits.size()), 3});
            for (std::size_t i = 0; i < fruits.size(); ++i) {
              for (int c = 0; c < 3; ++c) {
                out.mutable_at(static_cast<py::ssize_t>(i), c) = fruits[i].center(c);
              }
            }
            return out;
          },
          "(F, 3) their centres in the robot frame, metres.")
      .def_property_readonly(
          "fruit_radii",
          [](const SimulatedPlant& p) {
            const auto& fruits = p.sequence->fruits();
            py::array_t<double> out(static_cast<py::ssize_t>(fruits.size()));
            for (std::size_t i = 0; i < fruits.size(); ++i) {
              out.mutable_at(static_cast<py::ssize_t>(i)) = fruits[i].radius;
            }
            return out;
          },
          "(F,) their radii, metres.")
      .def("__repr__", [](const SimulatedPlant& p) {
        return "SimulatedPlant(name='" + p.sequence->sequence().name +
               "', seed=" + std::to_string(p.config.seed) + ", " + std::to_string(p.size()) +
               " frames, " + std::to_string(p.sequence->fruits().size()) + " tomatoes)";
      });
}

}  // namespace

void bind_simulation(py::module_& m) {
  bind_frame(m);
  bind_plant(m);
  const SimulationConfig d;
  m.def("simulate_plant", &simulate_plant, py::arg("seed") = d.seed, py::arg("plant") = d.plant,
        py::kw_only(), py::arg("heights") = d.heights, py::arg("viewpoints") = d.viewpoints,
        py::arg("detector") = "calibrated", py::arg("camera") = py::none(),
        py::arg("min_visible_pixels") = d.min_visible_pixels, py::arg("max_range") = d.max_range,
        R"doc(
One plant of the simulated greenhouse seen along the paper's camera path, as agrimot-sim and
the experiment simulate it (docs/simulation.md).

Frames are rendered when asked for (plant[k], or iterating), each a SimulatedFrame with the
organized cloud, the detector's masks, boxes and scores, the pose, and the ground truth of the
plant of interest. The same arguments give the same frames on every run.

Parameters
----------
seed : int
    Greenhouse seed: the same seed grows the same rows.
plant : int
    Plant of interest, 0 ... 6.
heights : int
    Levels of the path, 1 ... 10 (the first `heights` of the paper's 10).
viewpoints : int
    Viewpoints per level, 2 ... 100.
detector : {'calibrated', 'oracle'}
    'calibrated' misses, bleeds and fires falsely as the paper's Mask R-CNN did, over a noisy
    depth camera; 'oracle' detects exactly the tomatoes of the ground truth, over exact depth.
camera : PinholeCamera, optional
    The camera (default: PinholeCamera.l515_colour_960x540()). A smaller one, say
    PinholeCamera.l515_colour_960x540().scaled(0.25), renders much faster; the calibrated
    detector's sizes are in pixels and were calibrated at 960 x 540.
min_visible_pixels : int
    A tomato is in a frame's ground truth (and the oracle's detections) from this many visible
    pixels on.
max_range : float
    Returns beyond this range (metres) are missing.

Returns
-------
SimulatedPlant

Raises
------
agrimot.InvalidArgument
    For a setting out of its domain (plant, heights, viewpoints, detector, min_visible_pixels,
    max_range, an image beyond 2**26 pixels).
TypeError
    For a camera that is not a PinholeCamera.
)doc");
}

}  // namespace agrimot_python
