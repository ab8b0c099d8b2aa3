#pragma once
// A hand-made three-frame sequence for the dataset-format tests: a 5 × 4 camera, clouds with NaN
// holes, detections with box-cropped masks and truth with and without centre and radius, every
// number one that needs all 17 digits to round-trip.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "agrimot/dataset/frame_record.hpp"
#include "agrimot/dataset/sequence.hpp"
#include "agrimot/dataset/sequence_source.hpp"

namespace agrimot::test {

class SmallSequence : public SequenceSource {
 public:
  static constexpr int kWidth = 5;
  static constexpr int kHeight = 4;

  SmallSequence() {
    sequence_.name = "plant_07";
    sequence_.camera = {kWidth,
                        kHeight,
                        3.1415926535897931,
                        2.7182818284590451,
                        2.4999999999999996,
                        1.0000000000000002};
    const double stamps[3] = {0.1, 0.30000000000000004, 0.30000000000000004};
    const std::int64_t indices[3] = {1, 2, 5};
    const int steps[3] = {1, 1, 3};
    for (int k = 0; k < 3; ++k) {
      SequenceFrame f;
      f.index = indices[k];
      f.stamp = stamps[k];
      f.height_step = steps[k];
      f.T_rob_cam = Eigen::Translation3d(0.1 * k, -0.6000000000000001, 1.2345678901234567) *
                    Eigen::AngleAxisd(0.3 + k / 7.0, Eigen::Vector3d(1, -2, 3).normalized());
      sequence_.frames.push_back(f);
    }
  }

  const Sequence& sequence() const override { return sequence_; }

  FrameRecord frame(std::size_t k) const override {
    FrameRecord r;
    r.cloud = PointCloud<float>(kWidth, kHeight);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int row = 0; row < kHeight; ++row) {
      for (int col = 0; col < kWidth; ++col) {
        const float z = 0.4f + 0.1f * static_cast<float>(row) + 1.0f / 3.0f * static_cast<float>(k);
        // Holes at (row + col + k) % 3 == 0, and one with only z missing.
        const bool hole = (row + col + static_cast<int>(k)) % 3 == 0;
        r.cloud.set(row, col,
                    hole ? Eigen::Vector3f(nan, nan, nan)
                         : Eigen::Vector3f(static_cast<float>(col) / 7.0f,
                                           -static_cast<float>(row) / 11.0f, z));
      }
    }
    r.cloud.set(3, 4, Eigen::Vector3f(0.25f, 0.5f, nan));
    if (k == 0) {
      // A mask inside its box, and one with a pixel outside its box (detectors allow that).
      Mask a(kHeight, kWidth, Box<int>{1, 1, 3, 2}, {1, 1, 0, 0, 1, 1});
      r.detections.push_back({{1.25, 0.5, 2.5000000000000004, 2.0}, a, 0.91234567890123456, 0});
      Mask b(kHeight, kWidth);
      b.set(0, 0, true);
      b.set(3, 4, true);
      b.set(2, 4, true);
      r.detections.push_back({{3.0, 2.0, 2.0, 2.0}, b, 0.5, 2});
      r.truth.push_back({7, {1.0, 0.5, 3.0, 2.0}, Eigen::Vector3d(0.01, -0.6, 1.1), 0.033});
      r.truth.push_back({3, {3.5, 2.0, 1.5, 2.0}, std::nullopt, std::nullopt});
    } else if (k == 1) {
      r.truth.push_back({7, {0.0, 0.0, 0.0, 0.0}, Eigen::Vector3d(0.1, 0.2, 0.3), std::nullopt});
    } else {
      // A mask with runs across column boundaries and an empty one.
      Mask a(kHeight, kWidth, Box<int>{0, 0, 5, 4},
             {0, 0, 1, 1, 1, 1, 0, 0, 1, 1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 0});
      r.detections.push_back({{0.0, 0.0, 5.0, 4.0}, a, 1.0, 1});
      r.detections.push_back({{2.0, 1.0, 0.0, 0.0}, Mask(kHeight, kWidth), 0.0, 0});
    }
    return r;
  }

  Sequence& mutable_sequence() { return sequence_; }

 private:
  Sequence sequence_;
};

}  // namespace agrimot::test
