// ABB flange pose logs as CSV (read_pose_log). Property: every stamp and pose is finite.
#include <cmath>
#include <sstream>
#include <vector>

#include "agrimot/abb/pose_log.hpp"
#include "fuzz_contract.hpp"
#include "targets.hpp"

void agrimot::fuzz::abb_pose_log(const std::uint8_t* data, std::size_t size) {
  check_contract([&] {
    std::istringstream in(text(data, size));
    const std::vector<abb::StampedPose> poses = abb::read_pose_log(in, "fuzz.csv");
    for (const abb::StampedPose& p : poses) {
      require(std::isfinite(p.stamp) && p.pose.matrix().allFinite(), "stamp and pose are finite");
    }
  });
}
