// One agrimot-track input line (parse_detection_frame). Property: every number read is finite.
#include <cmath>

#include "agrimot/io/detection_frame_json.hpp"
#include "fuzz_contract.hpp"
#include "targets.hpp"

void agrimot::fuzz::detection_frame(const std::uint8_t* data, std::size_t size) {
  check_contract([&] {
    const io::DetectionFrame frame = io::parse_detection_frame(text(data, size), "fuzz.ndjson", 1);
    require(std::isfinite(frame.stamp), "the stamp is finite");
    for (const Detection3d& d : frame.detections) {
      require(d.position.mean.allFinite() && d.position.cov.allFinite(),
              "mean and covariance are finite");
      require(std::isfinite(d.box.x) && std::isfinite(d.box.y) && std::isfinite(d.box.w) &&
                  std::isfinite(d.box.h) && std::isfinite(d.score),
              "box and score are finite");
    }
  });
}
