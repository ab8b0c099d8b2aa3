// A ground-truth file (parse_ground_truth_json). Property: the objects read write back
// (ground_truth_json_text) and read again equal.
#include "agrimot/io/ground_truth_json.hpp"
#include "fuzz_contract.hpp"
#include "targets.hpp"

void agrimot::fuzz::ground_truth_json(const std::uint8_t* data, std::size_t size) {
  check_contract([&] {
    const io::FrameTruth t = io::parse_ground_truth_json(text(data, size), "fuzz.json");
    const io::FrameTruth again =
        io::parse_ground_truth_json(io::ground_truth_json_text(t.frame, t.objects), "again.json");
    require(again.frame == t.frame && again.objects.size() == t.objects.size(),
            "frame and object count read back equal");
    for (std::size_t i = 0; i < t.objects.size(); ++i) {
      const TruthObject& a = t.objects[i];
      const TruthObject& b = again.objects[i];
      require(a.id == b.id && a.box.x == b.box.x && a.box.y == b.box.y && a.box.w == b.box.w &&
                  a.box.h == b.box.h && a.center == b.center && a.radius == b.radius,
              "an object reads back equal");
    }
  });
}
