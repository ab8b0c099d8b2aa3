// MOTChallenge text (parse_mot_txt). Property: what is read writes back (write_mot_txt) and
// reads again to the same records, every number exact.
#include <sstream>
#include <vector>

#include "agrimot/io/mot_txt.hpp"
#include "fuzz_contract.hpp"
#include "targets.hpp"

void agrimot::fuzz::mot_txt(const std::uint8_t* data, std::size_t size) {
  check_contract([&] {
    std::istringstream in(text(data, size));
    const std::vector<io::MotRecord> records = io::parse_mot_txt(in, "fuzz.txt");
    std::ostringstream out;
    io::write_mot_txt(out, records);
    std::istringstream back(out.str());
    const std::vector<io::MotRecord> again = io::parse_mot_txt(back, "rewritten.txt");
    require(again.size() == records.size(), "rewritten MOT txt holds as many records");
    for (std::size_t i = 0; i < records.size(); ++i) {
      const io::MotRecord& a = records[i];
      const io::MotRecord& b = again[i];
      require(a.frame == b.frame && a.id == b.id && a.box.x == b.box.x && a.box.y == b.box.y &&
                  a.box.w == b.box.w && a.box.h == b.box.h && a.conf == b.conf && a.x == b.x &&
                  a.y == b.y && a.z == b.z,
              "a rewritten MOT record reads back equal");
    }
  });
}
