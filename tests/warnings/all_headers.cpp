// A user's program that includes every public header of agrimot and of its components (the list
// is generated from the include trees) and runs the double and the float tracker: built by
// tests/warnings/CMakeLists.txt with GCC and with Clang at the strictest warnings a user may turn
// on, as errors, with the headers on ordinary -I paths.
#include "agrimot_all_public_headers.hpp"

#include <cstdio>
#include <vector>

namespace {

/// Two frames of one fruit at (0, 0.6, 1) m: the tracker ends with one confirmed track, which
/// the JSON world model reports as confirmed.
template <class Tracker>
bool confirms_one_fruit() {
  using Scalar = typename Tracker::Scalar;
  using Vector = Eigen::Matrix<Scalar, 3, 1>;
  using Matrix = Eigen::Matrix<Scalar, 3, 3>;
  typename Tracker::DetectionType fruit;
  fruit.position.mean = Vector(Scalar(0), Scalar(0.6), Scalar(1));
  fruit.position.cov = Scalar(1e-4) * Matrix::Identity();
  fruit.box = {Scalar(10), Scalar(20), Scalar(30), Scalar(40)};
  fruit.score = Scalar(0.9);
  Tracker tracker(agrimot::TrackerConfig::paper());
  const std::vector<typename Tracker::DetectionType> frame = {fruit};
  tracker.step(frame, Scalar(0));
  const agrimot::FrameResult second = tracker.step(frame, Scalar(1));
  const auto json = agrimot::io::world_model_to_json(tracker.tracks());
  return second.detection_track.size() == 1 && tracker.confirmed_count() == 1 &&
         json.at("tracks").at(0).at("status") == "confirmed";
}

}  // namespace

int main() {
  if (!confirms_one_fruit<agrimot::Tracker3d>()) {
    std::puts("Tracker3d did not confirm the fruit");
    return 1;
  }
  if (!confirms_one_fruit<agrimot::Tracker3f>()) {
    std::puts("Tracker3f did not confirm the fruit");
    return 1;
  }
  std::puts("Tracker3d and Tracker3f each confirmed the fruit");
  return 0;
}
