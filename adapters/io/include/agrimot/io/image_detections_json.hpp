#pragma once
/// \file
/// One frame of 2D instance segmentations as JSON (docs/schema/image_detections.schema.json), the
/// form detectron2 and pycocotools export: `{"frame": 1, "image_size": [h, w], "detections":
/// [{"box": [x, y, w, h], "score": s, "label": l, "mask": {"size": [h, w], "counts": "<RLE>"}}]}`.
/// Masks are COCO run-length encodings over the whole frame; "counts" is the compressed string
/// (as written) or the uncompressed list of run lengths (also read). In memory a mask is stored
/// for the region around its box and its true pixels.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "agrimot/core/box.hpp"
#include "agrimot/core/error.hpp"
#include "agrimot/io/detail/box_json.hpp"
#include "agrimot/io/detail/json_fields.hpp"
#include "agrimot/io/detail/json_file.hpp"
#include "agrimot/io/detail/mask_rle.hpp"
#include "agrimot/io/limits.hpp"
#include "agrimot/perception/coco_rle.hpp"
#include "agrimot/perception/detection2d.hpp"
#include "agrimot/perception/mask.hpp"

namespace agrimot::io {

/// The content of one detections file.
struct ImageDetections {
  std::int64_t frame = 0;  ///< the frame index the file belongs to
  int image_height = 0;    ///< of the colour image the masks cover
  int image_width = 0;
  std::vector<Detection2d> detections;
};

namespace detail {

/// [h, w] of an image or mask, each >= 1, of at most Limits::max_image_pixels pixels.
inline void size_from_json(const nlohmann::json& j, const std::string& path, int& height,
                           int& width) {
  require(j.is_array() && j.size() == 2, path, "must be [height, width]");
  height = integer<int>(j[0], element_path(path, 0), 1);
  width = integer<int>(j[1], element_path(path, 1), 1);
  const std::size_t pixels = static_cast<std::size_t>(height) * static_cast<std::size_t>(width);
  require(pixels <= Limits::max_image_pixels, path,
          std::to_string(height) + " x " + std::to_string(width) + " = " + std::to_string(pixels) +
              " pixels exceed the reader's limit of " + std::to_string(Limits::max_image_pixels) +
              " (agrimot::io::Limits::max_image_pixels)");
}

inline std::vector<std::uint32_t> rle_counts_from_json(const nlohmann::json& j,
                                                       const std::string& path) {
  if (j.is_string()) {
    // decompress_coco_rle_counts names its source first: the JSON path, as every message here.
    try {
      return decompress_coco_rle_counts(j.get_ref<const std::string&>(), path);
    } catch (const ParseError& e) {
      throw InvalidArgument(e.what());
    }
  }
  require(j.is_array(), path, "must be a compressed RLE string or an array of run lengths");
  std::vector<std::uint32_t> counts;
  counts.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    counts.push_back(integer<std::uint32_t>(j[i], element_path(path, i), 0));
  }
  return counts;
}

/// A detection read but for its mask, and what its mask decodes from.
struct PendingDetection {
  Detection2d detection;              ///< everything but the mask
  std::vector<std::uint32_t> counts;  ///< the mask's COCO run lengths
  std::string counts_path;            ///< their JSON path, for errors
  Box<int> region;                    ///< mask_region of the counts: what the mask will store
};

inline PendingDetection image_detection_from_json(const nlohmann::json& j, const std::string& path,
                                                  int image_height, int image_width) {
  object(j, path);
  PendingDetection p;
  Detection2d& d = p.detection;
  d.box = box_from_json(field(j, "box", path), member_path(path, "box"));
  d.score = finite_number(field(j, "score", path), member_path(path, "score"));
  d.label = integer<int>(field(j, "label", path), member_path(path, "label"));
  const std::string mask_path = member_path(path, "mask");
  const auto& mask = object(field(j, "mask", path), mask_path);
  const std::string size_path = member_path(mask_path, "size");
  int height = 0;
  int width = 0;
  size_from_json(field(mask, "size", mask_path), size_path, height, width);
  require(height == image_height && width == image_width, size_path,
          "the mask is " + std::to_string(height) + " x " + std::to_string(width) +
              " (h x w), the image_size " + std::to_string(image_height) + " x " +
              std::to_string(image_width));
  p.counts_path = member_path(mask_path, "counts");
  p.counts = rle_counts_from_json(field(mask, "counts", mask_path), p.counts_path);
  try {
    p.region = mask_region(height, width, p.counts, d.box);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(p.counts_path + ": " + e.what());
  }
  return p;
}

}  // namespace detail

/// The height × width a detections file's image must have, where the caller knows it (a camera's).
struct ImageSize {
  int height = 0;  ///< pixels
  int width = 0;   ///< pixels
};

/// The detections in a parsed detections file; throws InvalidArgument naming the JSON path of the
/// first field that is missing, of the wrong type or out of range (a box of negative size, a mask
/// whose size differs from image_size or whose counts do not cover it exactly, an image_size
/// beyond Limits::max_image_pixels or other than `expected` where given, masks that need more
/// than Limits::max_mask_pixels together). Sizes are checked before any mask is decoded.
inline ImageDetections image_detections_from_json(const nlohmann::json& j,
                                                  const std::optional<ImageSize>& expected = {}) {
  detail::object(j, "");
  ImageDetections out;
  out.frame = detail::integer<std::int64_t>(detail::field(j, "frame", ""), "frame", 1);
  detail::size_from_json(detail::field(j, "image_size", ""), "image_size", out.image_height,
                         out.image_width);
  if (expected) {
    detail::require(out.image_height == expected->height && out.image_width == expected->width,
                    "image_size",
                    "is " + std::to_string(out.image_height) + " x " +
                        std::to_string(out.image_width) + " (h x w), the camera's " +
                        std::to_string(expected->height) + " x " + std::to_string(expected->width));
  }
  const auto& list = detail::array(detail::field(j, "detections", ""), "detections");
  // Every detection is read and its mask's region sized before any mask is decoded.
  std::vector<detail::PendingDetection> pending;
  pending.reserve(list.size());
  std::size_t mask_pixels = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    pending.push_back(detail::image_detection_from_json(
        list[i], detail::element_path("detections", i), out.image_height, out.image_width));
    const Box<int>& r = pending.back().region;
    mask_pixels += static_cast<std::size_t>(r.w) * static_cast<std::size_t>(r.h);
    detail::require(mask_pixels <= Limits::max_mask_pixels, pending.back().counts_path,
                    "the masks up to this one are stored for " + std::to_string(mask_pixels) +
                        " pixels, beyond the reader's limit of " +
                        std::to_string(Limits::max_mask_pixels) +
                        " for one file (agrimot::io::Limits::max_mask_pixels)");
  }
  out.detections.reserve(pending.size());
  for (detail::PendingDetection& p : pending) {
    p.detection.mask =
        detail::mask_from_counts(out.image_height, out.image_width, p.counts, p.detection.box);
    out.detections.push_back(std::move(p.detection));
  }
  return out;
}

/// Parses the text of a detections file; `file` names it in errors (ParseError). `expected`: see
/// image_detections_from_json.
inline ImageDetections parse_image_detections_json(const std::string& text, const std::string& file,
                                                   const std::optional<ImageSize>& expected = {}) {
  const nlohmann::json j = detail::parse_json_text(text, file);
  return detail::parse_in_file(file, [&] { return image_detections_from_json(j, expected); });
}

/// The detections file of frame `frame`, whose image is image_height × image_width. Throws
/// InvalidArgument naming the detection when a box is not finite or of negative size, a score is
/// not finite, or a mask's frame is not the image.
inline nlohmann::ordered_json image_detections_to_json(std::int64_t frame, int image_height,
                                                       int image_width,
                                                       const std::vector<Detection2d>& detections) {
  detail::require(frame >= 1, "frame", "must be >= 1, is " + std::to_string(frame));
  detail::require(image_height >= 1 && image_width >= 1, "image_size", "must be >= 1 x 1");
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const Detection2d& d = detections[i];
    const std::string path = detail::element_path("detections", i);
    detail::check_box(d.box, path + ".box");
    detail::require(std::isfinite(d.score), path + ".score", "must be a finite number");
    detail::require(d.mask.frame_height() == image_height && d.mask.frame_width() == image_width,
                    path + ".mask.size",
                    "the mask's frame is " + std::to_string(d.mask.frame_height()) + " x " +
                        std::to_string(d.mask.frame_width()) + " (h x w), the image " +
                        std::to_string(image_height) + " x " + std::to_string(image_width));
    list.push_back({{"box", {d.box.x, d.box.y, d.box.w, d.box.h}},
                    {"score", d.score},
                    {"label", d.label},
                    {"mask",
                     {{"size", {image_height, image_width}},
                      {"counts", compress_coco_rle_counts(detail::region_rle_counts(d.mask))}}}});
  }
  return {{"frame", frame},
          {"image_size", {image_height, image_width}},
          {"detections", std::move(list)}};
}

/// The text of the detections file of `frame`: one detection per line.
inline std::string image_detections_json_text(std::int64_t frame, int image_height, int image_width,
                                              const std::vector<Detection2d>& detections) {
  return detail::json_text(image_detections_to_json(frame, image_height, image_width, detections));
}

}  // namespace agrimot::io
