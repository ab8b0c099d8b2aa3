// Grouping of boxes by frame, id renumbering and the overlaps a MotSequence precomputes.
#include <catch2/catch.hpp>
#include <cmath>

#include "agrimot/core/error.hpp"
#include "agrimot/eval/frame_boxes.hpp"
#include "agrimot/eval/mot_sequence.hpp"
#include "sequence_builder.hpp"

using agrimot::FrameBoxes;
using agrimot::InvalidArgument;
using agrimot::test::frame_boxes;

TEST_CASE("FrameBoxes groups by frame and keeps the input order within a frame",
          "[eval][frame_boxes]") {
  const FrameBoxes f = frame_boxes(
      {{3, 40, 0, 0, 1, 1}, {1, 7, 0, 0, 1, 1}, {3, -2, 1, 0, 1, 1}, {1, 40, 2, 0, 1, 1}});
  REQUIRE(f.num_frames() == 3);
  CHECK(f.num_boxes() == 4);
  CHECK(f.count(0) == 2);
  CHECK(f.count(1) == 0);
  CHECK(f.count(2) == 2);
  // ids renumbered in increasing order of the originals: -2 -> 0, 7 -> 1, 40 -> 2
  CHECK(f.num_ids() == 3);
  CHECK(f.ids()[f.offset(0)] == 1);
  CHECK(f.ids()[f.offset(0) + 1] == 2);
  CHECK(f.ids()[f.offset(2)] == 2);
  CHECK(f.ids()[f.offset(2) + 1] == 0);
  CHECK(f.boxes()[f.offset(2) + 1].x == 1);
  CHECK(f.original_id(0) == -2);
}

TEST_CASE("FrameBoxes rejects bad boxes", "[eval][frame_boxes]") {
  CHECK_THROWS_AS(frame_boxes({{0, 1, 0, 0, 1, 1}}), InvalidArgument);
  CHECK_THROWS_AS(frame_boxes({{1, 1, 0, 0, -1, 1}}), InvalidArgument);
  CHECK_THROWS_AS(frame_boxes({{1, 1, 0, std::nan(""), 1, 1}}), InvalidArgument);
  CHECK_THROWS_AS(frame_boxes({{2, 5, 0, 0, 1, 1}, {1, 5, 0, 0, 1, 1}, {2, 5, 3, 0, 1, 1}}),
                  InvalidArgument);
}

TEST_CASE("FrameBoxes rejects a frame above max_frames before allocating for it",
          "[eval][frame_boxes]") {
  // Frame 2^53 would need 2^53 offsets (64 PiB); the check comes first.
  CHECK_THROWS_WITH(frame_boxes({{9007199254740992, 1, 0, 0, 1, 1}}),
                    Catch::Contains("frame 9007199254740992 is above the limit of 16777216"));
  CHECK_THROWS_AS(frame_boxes({{FrameBoxes::max_frames + 1, 1, 0, 0, 1, 1}}), InvalidArgument);
  CHECK_THROWS_AS(FrameBoxes({}, FrameBoxes::max_frames + 1), InvalidArgument);
  FrameBoxes small = frame_boxes({{2, 1, 0, 0, 1, 1}});
  CHECK_THROWS_AS(small.extend_to(FrameBoxes::max_frames + 1), InvalidArgument);
  CHECK(small.num_frames() == 2);
}

TEST_CASE("MotSequence keeps the overlapping pairs of each frame", "[eval][frame_boxes]") {
  const auto seq = agrimot::test::sequence(
      {{1, 1, 0, 0, 10, 10}, {1, 2, 100, 0, 10, 10}, {3, 1, 0, 0, 10, 10}},
      {{1, 5, 5, 0, 10, 10}, {1, 6, 500, 0, 10, 10}, {2, 5, 0, 0, 10, 10}, {4, 5, 0, 0, 1, 1}});
  REQUIRE(seq.num_frames() == 4);
  CHECK(seq.gt().num_frames() == 4);
  REQUIRE(seq.overlap_count(0) == 1);
  const agrimot::BoxOverlap& o = seq.overlaps()[seq.overlap_offset(0)];
  CHECK(o.gt == 0);
  CHECK(o.tracker == 0);
  CHECK(o.iou == Approx(50.0 / 150.0).margin(1e-15));
  CHECK(seq.overlap_count(1) == 0);  // no ground truth in frame 2
  CHECK(seq.num_pairs() == 1);
  CHECK(seq.max_gt_per_frame() == 2);
  CHECK(seq.max_tracker_per_frame() == 2);
  CHECK(seq.clamp({1, 99}).end == 4);
}
