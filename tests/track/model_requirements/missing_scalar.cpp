// A model that names no scalar: one sentence, not the consequences of every use of it.
#include <agrimot/track/tracker.hpp>

struct NoScalar {
  static constexpr int state_dim = 3;
  static constexpr int measurement_dim = 3;
};

int main() {
  agrimot::Tracker<NoScalar> tracker;
  return static_cast<int>(tracker.confirmed_count());
}
