// The program every consumer test builds: a fruit seen twice becomes one confirmed track.
#include <agrimot/agrimot.hpp>

#include <cstring>
#include <iostream>

#ifdef AGRIMOT_CONSUMER_USES_IO
#include <agrimot/io/world_model_json.hpp>
#endif

int main() {
  agrimot::Detection3d fruit;
  fruit.position = {Eigen::Vector3d(0.0, 0.6, 1.0), 1e-4 * Eigen::Matrix3d::Identity()};
  agrimot::Tracker3d tracker(agrimot::TrackerConfig::paper());
  tracker.step({fruit}, 0.0);
  tracker.step({fruit}, 1.0);
  if (tracker.confirmed_count() != 1) return 1;
  if (std::strcmp(agrimot::version(), AGRIMOT_VERSION_STRING) != 0) return 1;
#ifdef AGRIMOT_CONSUMER_USES_IO
  const auto json = agrimot::io::world_model_to_json(tracker.tracks());
  if (json.at("tracks").at(0).at("status") != "confirmed") return 1;
#endif
  std::cout << "agrimot " << agrimot::version() << ": 1 confirmed track\n";
  return 0;
}
