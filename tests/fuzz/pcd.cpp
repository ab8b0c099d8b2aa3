// PCD clouds in all three encodings, which the header picks (read_pcd_cloud). Property: the cloud
// read writes back as binary_compressed (so the LZF encoder runs on it too) and reads again to
// the same grid, coordinate bits (NaN included), colours and viewpoint.
#include <cstring>
#include <sstream>

#include "agrimot/io/pcd.hpp"
#include "fuzz_contract.hpp"
#include "targets.hpp"

void agrimot::fuzz::pcd(const std::uint8_t* data, std::size_t size) {
  check_contract([&] {
    std::istringstream in(text(data, size));
    const io::PcdCloudf cloud = io::read_pcd_cloud<float>(in, "fuzz.pcd");
    require(cloud.colors.size() == (cloud.color == io::PcdColor::none ? 0 : cloud.points.size()),
            "one colour per point, or none");
    std::ostringstream out;
    io::write_pcd(out, cloud, io::PcdFormat::binary_compressed);
    std::istringstream back(out.str());
    const io::PcdCloudf again = io::read_pcd_cloud<float>(back, "rewritten.pcd");
    require(again.points.width() == cloud.points.width() &&
                again.points.height() == cloud.points.height(),
            "the grid reads back equal");
    const std::size_t floats = 3 * cloud.points.size();
    require(floats == 0 ||
                std::memcmp(again.points.data(), cloud.points.data(), floats * sizeof(float)) == 0,
            "the coordinates read back bit for bit");
    require(again.color == cloud.color && again.colors == cloud.colors,
            "the colours read back equal");
    require(again.viewpoint.translation == cloud.viewpoint.translation &&
                again.viewpoint.rotation.coeffs() == cloud.viewpoint.rotation.coeffs(),
            "the viewpoint reads back equal");
  });
}
