#pragma once
/// \file
/// A sequence's ground truth as a MOTChallenge gt.txt, the file TrackEval reads: one line per
/// object and frame, `frame,id,x,y,w,h,1,1,1` — considered (1), class 1 (the one class TrackEval's
/// MOTChallenge reader evaluates by default) and visibility 1. The per-frame JSON files stay the
/// reference; gt.txt is derived from them.

#include <cstdint>
#include <string>
#include <vector>

#include "agrimot/dataset/frame_record.hpp"
#include "agrimot/io/detail/number_text.hpp"

namespace agrimot::io {

/// The gt.txt lines of frame `frame`'s objects, in their order, every number in its shortest
/// exact form.
inline std::string ground_truth_txt_lines(std::int64_t frame,
                                          const std::vector<TruthObject>& objects) {
  using detail::format_number;
  std::string out;
  const std::string prefix = format_number(frame) + ",";
  for (const TruthObject& o : objects) {
    out += prefix + format_number(o.id) + "," + format_number(o.box.x) + "," +
           format_number(o.box.y) + "," + format_number(o.box.w) + "," + format_number(o.box.h) +
           ",1,1,1\n";
  }
  return out;
}

}  // namespace agrimot::io
