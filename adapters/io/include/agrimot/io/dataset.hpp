#pragma once
/// \file
/// Sequence folders on disk (docs/dataset-format.md): writing one from any SequenceSource, reading
/// one frame by frame, and finding the sequences of a dataset root.
///
///     <sequence>/sequence.json            name, camera, frames (sequence_json.hpp)
///     <sequence>/clouds/000001.pcd        organized binary PCD, x y z float32, NaN = no return
///     <sequence>/detections/000001.json   2D detections with COCO RLE masks
///     <sequence>/gt/000001.json           ground truth (labelled sequences only)
///     <sequence>/gt/gt.txt                the same ground truth for TrackEval

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/dataset/frame_record.hpp"
#include "agrimot/dataset/sequence.hpp"
#include "agrimot/dataset/sequence_source.hpp"
#include "agrimot/io/detail/json_file.hpp"
#include "agrimot/io/ground_truth_json.hpp"
#include "agrimot/io/ground_truth_txt.hpp"
#include "agrimot/io/image_detections_json.hpp"
#include "agrimot/io/pcd.hpp"
#include "agrimot/io/sequence_json.hpp"

namespace agrimot::io {

/// The name of the file that makes a folder a sequence folder.
inline constexpr const char* sequence_file_name = "sequence.json";

/// Whether write_sequence_folder writes ground truth.
enum class GroundTruth {
  write,  ///< gt/<frame>.json for every frame and gt/gt.txt; sequence.json says labelled
  omit,   ///< no gt/ folder; sequence.json says "labelled": false
};

namespace detail {

inline std::string join_path(const std::string& dir, const std::string& relative) {
  return (std::filesystem::path(dir) / relative).string();
}

/// Whether `path` is a regular file (false when it cannot be examined).
inline bool is_file(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

inline void create_folder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder: " + ec.message());
}

/// Runs `write` and reports the InvalidArgument("<json path>: ...") it throws for `file`.
template <class Write>
void write_checked(const std::string& file, Write&& write) {
  try {
    write();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(file + ": " + e.what());
  }
}

}  // namespace detail

/// A sequence folder read lazily: the constructor reads and validates sequence.json alone, frame(k)
/// reads that frame's files. Every frame must have its cloud and detections file; a labelled
/// sequence (the default) also a ground-truth file, an unlabelled one ("labelled": false) none,
/// and its frames have empty truth.
class SequenceFolder : public SequenceSource {
 public:
  /// Reads `dir`/sequence.json; ParseError naming the file and field when it is missing or bad.
  explicit SequenceFolder(const std::string& dir)
      : dir_(dir),
        description_(parse_sequence_description(
            detail::read_text_file(detail::join_path(dir, sequence_file_name)),
            detail::join_path(dir, sequence_file_name))) {}

  const Sequence& sequence() const override { return description_.sequence; }

  /// Frame k's cloud, detections and ground truth. Throws InvalidArgument for k out of range and
  /// ParseError naming the file (and the field) when one is missing, malformed, or disagrees with
  /// sequence.json: another frame index, a cloud or image size other than the camera's.
  FrameRecord frame(std::size_t k) const override {
    const auto& frames = description_.sequence.frames;
    if (k >= frames.size()) {
      throw InvalidArgument("SequenceFolder::frame: k = " + std::to_string(k) +
                            " is out of range for " + std::to_string(frames.size()) +
                            " frames of " + dir_);
    }
    const SequenceFrame& f = frames[k];
    const FrameFiles& files = description_.files[k];
    FrameRecord record;
    record.cloud = read_cloud(f, detail::join_path(dir_, files.cloud));

    const std::string detections_file = detail::join_path(dir_, files.detections);
    const PinholeCamera& c = description_.sequence.camera;
    // The camera's size is checked before the masks are decoded.
    ImageDetections detections =
        parse_image_detections_json(read_frame_file(f, detections_file, "detections"),
                                    detections_file, ImageSize{c.height, c.width});
    check_frame(f, detections.frame, detections_file);
    record.detections = std::move(detections.detections);

    if (description_.labelled) {
      const std::string gt_file = detail::join_path(dir_, files.gt);
      FrameTruth truth =
          parse_ground_truth_json(read_frame_file(f, gt_file, "ground truth"), gt_file);
      check_frame(f, truth.frame, gt_file);
      record.truth = std::move(truth.objects);
    }
    return record;
  }

  /// The folder.
  const std::string& dir() const noexcept { return dir_; }
  /// Whether the frames have ground truth.
  bool labelled() const noexcept { return description_.labelled; }
  /// Frame k's files, relative to dir(); InvalidArgument for k out of range, as frame(k).
  const FrameFiles& files(std::size_t k) const {
    if (k >= description_.files.size()) {
      throw InvalidArgument("SequenceFolder::files: k = " + std::to_string(k) +
                            " is out of range for " + std::to_string(description_.files.size()) +
                            " frames of " + dir_);
    }
    return description_.files[k];
  }

 private:
  static std::string read_frame_file(const SequenceFrame& f, const std::string& file,
                                     const char* what) {
    if (!detail::is_file(file)) {
      throw ParseError(
          file, 0,
          std::string("missing: the ") + what + " file of frame " + std::to_string(f.index));
    }
    return detail::read_text_file(file);
  }

  static void check_frame(const SequenceFrame& f, std::int64_t frame, const std::string& file) {
    if (frame != f.index) {
      throw ParseError(file, 0,
                       "frame: is " + std::to_string(frame) + ", sequence.json lists it as frame " +
                           std::to_string(f.index));
    }
  }

  PointCloud<float> read_cloud(const SequenceFrame& f, const std::string& file) const {
    if (!detail::is_file(file)) {
      throw ParseError(file, 0, "missing: the cloud of frame " + std::to_string(f.index));
    }
    PointCloud<float> cloud = read_pcd<float>(file);
    const PinholeCamera& c = description_.sequence.camera;
    if (cloud.width() != c.width || cloud.height() != c.height) {
      throw ParseError(file, 0,
                       "the cloud is " + std::to_string(cloud.width()) + " x " +
                           std::to_string(cloud.height()) + " (WIDTH x HEIGHT), the camera's " +
                           "image " + std::to_string(c.width) + " x " + std::to_string(c.height));
    }
    return cloud;
  }

  std::string dir_;
  SequenceDescription description_;
};

/// Writes the sequence folder `dir` (created with its parents) for `source`: every frame's cloud
/// (binary PCD), detections and, unless `ground_truth` is omit, ground truth as JSON and gt.txt;
/// sequence.json last, so an interrupted write leaves no sequence folder. Throws agrimot::Error
/// naming the file that cannot be written, InvalidArgument naming it and the field for a value the
/// format cannot hold (a non-rigid pose, a cloud or mask of another size than the camera's, ...).
inline void write_sequence_folder(const std::string& dir, const SequenceSource& source,
                                  GroundTruth ground_truth = GroundTruth::write) {
  const Sequence& sequence = source.sequence();
  const std::string sequence_file = detail::join_path(dir, sequence_file_name);
  const bool labelled = ground_truth == GroundTruth::write;
  std::string sequence_text;
  detail::write_checked(sequence_file,
                        [&] { sequence_text = sequence_json_text(sequence, labelled); });
  detail::create_folder(detail::join_path(dir, "clouds"));
  detail::create_folder(detail::join_path(dir, "detections"));
  if (labelled) detail::create_folder(detail::join_path(dir, "gt"));

  const PinholeCamera& c = sequence.camera;
  std::string gt_txt;
  for (std::size_t k = 0; k < sequence.frames.size(); ++k) {
    const std::int64_t index = sequence.frames[k].index;
    const FrameFiles files = default_frame_files(index);
    const FrameRecord record = source.frame(k);

    const std::string cloud_file = detail::join_path(dir, files.cloud);
    if (record.cloud.width() != c.width || record.cloud.height() != c.height) {
      throw InvalidArgument(cloud_file + ": the cloud is " + std::to_string(record.cloud.width()) +
                            " x " + std::to_string(record.cloud.height()) +
                            " (width x height), the camera's image " + std::to_string(c.width) +
                            " x " + std::to_string(c.height));
    }
    write_pcd(cloud_file, record.cloud, PcdFormat::binary);

    const std::string detections_file = detail::join_path(dir, files.detections);
    std::string text;
    detail::write_checked(detections_file, [&] {
      text = image_detections_json_text(index, c.height, c.width, record.detections);
    });
    detail::write_text_file(detections_file, text);

    if (labelled) {
      const std::string gt_file = detail::join_path(dir, files.gt);
      detail::write_checked(gt_file, [&] { text = ground_truth_json_text(index, record.truth); });
      detail::write_text_file(gt_file, text);
      gt_txt += ground_truth_txt_lines(index, record.truth);
    }
  }
  if (labelled) detail::write_text_file(detail::join_path(dir, "gt/gt.txt"), gt_txt);
  detail::write_text_file(sequence_file, sequence_text);
}

/// The sequence folders (those holding sequence.json) directly under `root`, sorted by name, or
/// `root` alone when it is one. Throws Error when `root` is not a folder or holds none.
inline std::vector<std::string> list_sequence_folders(const std::string& root) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  try {
    if (!fs::is_directory(root)) throw Error(root + ": not a folder");
    if (detail::is_file(detail::join_path(root, sequence_file_name))) return {root};
    for (const fs::directory_entry& entry : fs::directory_iterator(root)) {
      std::error_code ec;
      if (entry.is_directory(ec) && detail::is_file((entry.path() / sequence_file_name).string())) {
        out.push_back(entry.path().string());
      }
    }
  } catch (const fs::filesystem_error& e) {
    throw Error(root + ": cannot list the folder: " + e.what());
  }
  if (out.empty()) {
    throw Error(root + ": no sequence folder (a folder holding " + std::string(sequence_file_name) +
                ") in it");
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace agrimot::io
