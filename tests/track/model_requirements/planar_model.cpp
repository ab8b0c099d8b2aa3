// A complete motion model of a 2D position: fine for predict() and update(), not for the tracker,
// which measures 3D positions.
#include <agrimot/filter/constant_position.hpp>
#include <agrimot/track/tracker.hpp>

static_assert(agrimot::is_motion_model_v<agrimot::ConstantPosition<double, 2>>);

int main() {
  agrimot::Tracker<agrimot::ConstantPosition<double, 2>> tracker;
  return static_cast<int>(tracker.confirmed_count());
}
