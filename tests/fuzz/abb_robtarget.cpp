// RAPID robtarget text (parse_robtarget_data). Property: the pose is finite and its rotation
// orthonormal.
#include <string_view>

#include "agrimot/abb/robtarget.hpp"
#include "fuzz_contract.hpp"
#include "targets.hpp"

void agrimot::fuzz::abb_robtarget(const std::uint8_t* data, std::size_t size) {
  check_contract([&] {
    const std::string_view view(reinterpret_cast<const char*>(data), size);
    const abb::RobTarget t = abb::parse_robtarget_data(view, "fuzz.mod", 1);
    require(t.pose.matrix().allFinite(), "the pose is finite");
    const Eigen::Matrix3d r = t.pose.linear();
    require((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9,
            "the rotation is orthonormal");
  });
}
