// A detections file with COCO RLE masks (parse_image_detections_json). Property: the detections
// read write back (image_detections_json_text, compressed RLE) and read again to the same boxes,
// scores, labels and mask pixels.
#include "agrimot/io/image_detections_json.hpp"
#include "fuzz_contract.hpp"
#include "targets.hpp"

void agrimot::fuzz::image_detections(const std::uint8_t* data, std::size_t size) {
  check_contract([&] {
    const io::ImageDetections d = io::parse_image_detections_json(text(data, size), "fuzz.json");
    const io::ImageDetections again = io::parse_image_detections_json(
        io::image_detections_json_text(d.frame, d.image_height, d.image_width, d.detections),
        "rewritten.json");
    require(again.frame == d.frame && again.image_height == d.image_height &&
                again.image_width == d.image_width &&
                again.detections.size() == d.detections.size(),
            "frame, image size and detection count read back equal");
    for (std::size_t i = 0; i < d.detections.size(); ++i) {
      const Detection2d& a = d.detections[i];
      const Detection2d& b = again.detections[i];
      require(a.box.x == b.box.x && a.box.y == b.box.y && a.box.w == b.box.w &&
                  a.box.h == b.box.h && a.score == b.score && a.label == b.label,
              "box, score and label read back equal");
      require(a.mask == b.mask, "the mask reads back with the same pixels");
    }
  });
}
