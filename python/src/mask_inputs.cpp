// Masks for lift from numpy arrays and COCO RLE dicts, each cropped to the box of its pixels.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/io/limits.hpp"
#include "agrimot/perception/coco_rle.hpp"
#include "arrays.hpp"
#include "input_checks.hpp"
#include "perception_inputs.hpp"

namespace agrimot_python {

using agrimot::InvalidArgument;
using agrimot::io::Limits;

namespace {

/// The mask of a frame of height x width pixels whose pixel (row, col) is inside when
/// `inside(row, col)`, stored for the tight box of its true pixels (0 x 0 when none is).
template <class Inside>
agrimot::Mask cropped_mask(int height, int width, const Inside& inside) {
  int row0 = height, row1 = -1, col0 = width, col1 = -1;
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      if (!inside(row, col)) continue;
      row0 = std::min(row0, row);
      row1 = std::max(row1, row);
      col0 = std::min(col0, col);
      col1 = std::max(col1, col);
    }
  }
  if (row1 < 0) return agrimot::Mask(height, width, agrimot::Box<int>{0, 0, 0, 0});
  const agrimot::Box<int> region{col0, row0, col1 - col0 + 1, row1 - row0 + 1};
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(region.w) *
                                   static_cast<std::size_t>(region.h));
  std::size_t k = 0;
  for (int row = row0; row <= row1; ++row) {
    for (int col = col0; col <= col1; ++col) pixels[k++] = inside(row, col) ? 1 : 0;
  }
  return agrimot::Mask(height, width, region, std::move(pixels));
}

/// Keeps a running total of mask pixels below Limits::max_mask_pixels.
class MaskBudget {
 public:
  void take(std::size_t pixels, const std::string& name) {
    if (pixels > Limits::max_mask_pixels - used_) {
      throw InvalidArgument(name + ": the masks' pixels exceed the limit of " +
                            std::to_string(Limits::max_mask_pixels) +
                            " for all masks together (agrimot::io::Limits::max_mask_pixels)");
    }
    used_ += pixels;
  }

 private:
  std::size_t used_ = 0;
};

/// Raises TypeError unless `a` holds bools or integers (what numpy casts to bool losslessly).
void require_mask_dtype(const py::array& a, const std::string& name) {
  const char kind = a.dtype().kind();
  if (kind != 'b' && kind != 'i' && kind != 'u') {
    throw py::type_error(name +
                         " must hold bool or integer values (non-zero = inside), not dtype " +
                         std::string(py::str(a.dtype())) + "; threshold float masks first");
  }
}

/// The mask of one COCO RLE dict (as pycocotools writes it).
agrimot::Mask rle_mask(const py::dict& rle, const std::string& name, MaskBudget& budget) {
  if (!rle.contains("size") || !rle.contains("counts")) {
    throw InvalidArgument(name + ": a COCO RLE dict needs the keys 'size' and 'counts'");
  }
  const py::object size = rle["size"];
  if (!py::isinstance<py::sequence>(size) || py::isinstance<py::str>(size) || py::len(size) != 2) {
    throw InvalidArgument(name + ": 'size' must be [height, width]");
  }
  const py::sequence hw = size;
  const int height = non_negative_int(hw[0], name + " size[0]");
  const int width = non_negative_int(hw[1], name + " size[1]");
  const std::size_t pixels =
      product(static_cast<std::size_t>(height), static_cast<std::size_t>(width));
  require_image_size(pixels, name);
  budget.take(pixels, name);
  const py::object counts = rle["counts"];
  agrimot::Mask full;
  if (py::isinstance<py::str>(counts) || py::isinstance<py::bytes>(counts)) {
    const std::string text = py::isinstance<py::str>(counts)
                                 ? counts.cast<std::string>()
                                 : std::string(counts.cast<py::bytes>());
    full = agrimot::decode_coco_rle(height, width, text, name + " counts");
  } else {
    const py::array_t<std::int64_t, py::array::c_style> runs =
        as_int64(counts, (name + " counts").c_str());
    if (runs.ndim() != 1) throw InvalidArgument(name + ": 'counts' must be a flat list");
    if (static_cast<std::size_t>(runs.size()) > pixels + 1) {
      throw InvalidArgument(name + ": more counts than the mask has pixels");
    }
    full = agrimot::mask_from_coco_rle_counts(
        height, width, std::vector<std::int64_t>(runs.data(), runs.data() + runs.size()));
  }
  return cropped_mask(height, width, [&](int row, int col) { return full(row, col); });
}

/// The cropped masks of the K planes of a (K, H, W) bool array.
void plane_masks(const py::array& a, const std::string& name, MaskBudget& budget,
                 std::vector<agrimot::Mask>& out) {
  require_mask_dtype(a, name);
  const auto k = static_cast<std::size_t>(a.shape(0));
  const auto h = static_cast<std::size_t>(a.shape(1));
  const auto w = static_cast<std::size_t>(a.shape(2));
  require_image_size(product(h, w), name);
  if (k != 0) budget.take(element_count(a), name);
  // numpy casts integers to bool only on request (not a "safe" cast): non-zero is inside.
  const py::array as_bool =
      a.dtype().kind() == 'b' ? a : py::array(py::module_::import("numpy").attr("not_equal")(a, 0));
  const auto pixels = py::array_t<bool, py::array::c_style>::ensure(as_bool);
  if (!pixels) throw std::bad_alloc();
  const bool* p = pixels.data();
  for (std::size_t j = 0; j < k; ++j) {
    const bool* plane = p + j * h * w;
    out.push_back(cropped_mask(static_cast<int>(h), static_cast<int>(w), [&](int row, int col) {
      return plane[static_cast<std::size_t>(row) * w + static_cast<std::size_t>(col)];
    }));
  }
}

}  // namespace

std::vector<agrimot::Mask> masks_from(py::handle masks) {
  std::vector<agrimot::Mask> out;
  MaskBudget budget;
  if (py::isinstance<py::list>(masks) || py::isinstance<py::tuple>(masks)) {
    const py::sequence items = py::reinterpret_borrow<py::sequence>(masks);
    const std::size_t k = py::len(items);
    out.reserve(k);
    for (std::size_t j = 0; j < k; ++j) {
      const std::string name = "masks[" + std::to_string(j) + "]";
      const py::object item = items[j];
      if (py::isinstance<py::dict>(item)) {
        out.push_back(rle_mask(py::reinterpret_borrow<py::dict>(item), name, budget));
        continue;
      }
      py::array plane = py::array::ensure(item);
      if (!plane) throw py::type_error(name + " must be an (H, W) array or a COCO RLE dict");
      if (plane.ndim() != 2) {
        throw InvalidArgument(name + " must be an (H, W) array or a COCO RLE dict, not shape " +
                              shape_text(plane));
      }
      const py::array stacked = plane.attr("reshape")(1, plane.shape(0), plane.shape(1));
      plane_masks(stacked, name, budget, out);
    }
    return out;
  }
  py::array a = py::array::ensure(masks);
  if (!a) throw py::type_error("masks must be a (K, H, W) array or a list of masks");
  if (a.ndim() != 3) {
    throw InvalidArgument("masks must have shape (K, H, W) or be a list of masks, not " +
                          shape_text(a));
  }
  plane_masks(a, "masks", budget, out);
  return out;
}

}  // namespace agrimot_python
