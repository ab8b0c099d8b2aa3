#pragma once
/// \file
/// Where an experiment reads a sequence from: a dataset folder or the simulator, frame by frame,
/// so that a sequence never has to fit in memory at once.

#include <cstddef>

#include "agrimot/dataset/frame_record.hpp"
#include "agrimot/dataset/sequence.hpp"

namespace agrimot {

/// A sequence whose frames are produced on demand.
class SequenceSource {
 public:
  virtual ~SequenceSource() = default;
  /// The sequence description: camera and frames, without their data.
  virtual const Sequence& sequence() const = 0;
  /// The data of frame k (0-based position in sequence().frames).
  virtual FrameRecord frame(std::size_t k) const = 0;

 protected:
  SequenceSource() = default;
  SequenceSource(const SequenceSource&) = default;
  SequenceSource& operator=(const SequenceSource&) = default;
};

}  // namespace agrimot
