// A model without F(dt): the tracker must stop at one sentence naming it.
#include <agrimot/track/tracker.hpp>

struct NoTransition {
  using ScalarType = double;
  static constexpr int state_dim = 3;
  static constexpr int measurement_dim = 3;
  using StateMatrix = Eigen::Matrix3d;
  using MeasurementMatrix = Eigen::Matrix3d;
  void set_process_noise(double) {}
  StateMatrix Q(double) const { return StateMatrix::Identity(); }
  MeasurementMatrix H() const { return MeasurementMatrix::Identity(); }
  agrimot::Gaussian3d initial_state(const agrimot::Gaussian3d& z) const { return z; }
};

int main() {
  agrimot::Tracker<NoTransition> tracker;
  return static_cast<int>(tracker.confirmed_count());
}
