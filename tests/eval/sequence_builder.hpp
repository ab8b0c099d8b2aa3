#pragma once
/// \file
/// Builds small ground-truth / tracker sequences for the evaluation tests.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "agrimot/eval/frame_boxes.hpp"
#include "agrimot/eval/mot_sequence.hpp"

namespace agrimot::test {

/// One MOTChallenge row: frame (1-based), id, box.
struct Row {
  std::size_t frame;
  std::int64_t id;
  double x, y, w, h;
};

inline FrameBoxes frame_boxes(const std::vector<Row>& rows) {
  std::vector<TrackedBox> boxes;
  for (const Row& r : rows) boxes.push_back({r.frame, r.id, {r.x, r.y, r.w, r.h}});
  return FrameBoxes(boxes);
}

inline MotSequence sequence(const std::vector<Row>& gt, const std::vector<Row>& tracker) {
  return MotSequence(frame_boxes(gt), frame_boxes(tracker));
}

}  // namespace agrimot::test
