#pragma once
/// \file
/// HOTA, CLEAR-MOT and identity metrics of a sequence together: what MOT benchmarks report.

#include <vector>

#include "agrimot/eval/clear_mot.hpp"
#include "agrimot/eval/frame_range.hpp"
#include "agrimot/eval/hota.hpp"
#include "agrimot/eval/identity.hpp"
#include "agrimot/eval/mot_sequence.hpp"

namespace agrimot {

/// The three metric families of one sequence, or of several combined.
struct MotResult {
  HotaResult hota;
  ClearResult clear;
  IdentityResult identity;
};

/// All metrics of the frames `range` of `seq`.
inline MotResult evaluate_mot(const MotSequence& seq, FrameRange range) {
  return {evaluate_hota(seq, range), evaluate_clear(seq, range), evaluate_identity(seq, range)};
}

/// All metrics of every frame of `seq`.
inline MotResult evaluate_mot(const MotSequence& seq) {
  return evaluate_mot(seq, FrameRange::first(seq.num_frames()));
}

/// Several sequences together, each family combined as TrackEval combines it.
inline MotResult combine_mot(const std::vector<MotResult>& parts) {
  std::vector<HotaResult> hota;
  std::vector<ClearResult> clear;
  std::vector<IdentityResult> identity;
  for (const MotResult& p : parts) {
    hota.push_back(p.hota);
    clear.push_back(p.clear);
    identity.push_back(p.identity);
  }
  return {combine_hota(hota), combine_clear(clear), combine_identity(identity)};
}

}  // namespace agrimot
