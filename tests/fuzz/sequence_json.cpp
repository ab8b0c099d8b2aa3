// sequence.json (parse_sequence_description). Property: the sequence read writes back
// (sequence_json_text) and reads again to the same name, camera and frames, bit for bit.
#include "agrimot/io/sequence_json.hpp"
#include "fuzz_contract.hpp"
#include "targets.hpp"

void agrimot::fuzz::sequence_json(const std::uint8_t* data, std::size_t size) {
  check_contract([&] {
    const io::SequenceDescription d = io::parse_sequence_description(text(data, size), "fuzz.json");
    require(d.files.size() == d.sequence.frames.size(), "one set of files per frame");
    const Sequence again =
        io::parse_sequence_json(io::sequence_json_text(d.sequence, d.labelled), "rewritten.json");
    const Sequence& s = d.sequence;
    const PinholeCamera& a = s.camera;
    const PinholeCamera& b = again.camera;
    require(again.name == s.name && a.width == b.width && a.height == b.height && a.fx == b.fx &&
                a.fy == b.fy && a.cx == b.cx && a.cy == b.cy,
            "name and camera read back equal");
    require(again.frames.size() == s.frames.size(), "as many frames read back");
    for (std::size_t k = 0; k < s.frames.size(); ++k) {
      const SequenceFrame& f = s.frames[k];
      const SequenceFrame& g = again.frames[k];
      require(f.index == g.index && f.stamp == g.stamp && f.height_step == g.height_step &&
                  f.T_rob_cam.matrix() == g.T_rob_cam.matrix(),
              "a frame reads back equal");
    }
  });
}
