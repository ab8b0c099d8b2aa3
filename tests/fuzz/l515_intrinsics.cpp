// RealSense / OAK intrinsics JSON (parse_intrinsics_json), at the document and at "/color_int" as
// OAK configs hold it. Property: intrinsics read write back (intrinsics_to_json) and read again
// equal.
#include "agrimot/l515/intrinsics_json.hpp"
#include "fuzz_contract.hpp"
#include "targets.hpp"

void agrimot::fuzz::l515_intrinsics(const std::uint8_t* data, std::size_t size) {
  const std::string json = text(data, size);
  for (const char* pointer : {"", "/color_int"}) {
    check_contract([&] {
      const l515::Intrinsics a =
          l515::parse_intrinsics_json(json, "fuzz.json", pointer, l515::ForeignDistortion::ignore);
      const l515::Intrinsics b = l515::intrinsics_from_json(l515::intrinsics_to_json(a));
      require(a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
                  a.ppx == b.ppx && a.ppy == b.ppy && a.model == b.model && a.coeffs == b.coeffs &&
                  a.depth_scale == b.depth_scale,
              "intrinsics read back equal");
    });
  }
}
