// A complete model without set_process_noise: Tracker(config, model) builds (first tracker), but
// Tracker(config) cannot give it config.process_noise and says so.
#include <agrimot/track/tracker.hpp>

struct FixedNoise {
  using ScalarType = double;
  static constexpr int state_dim = 3;
  static constexpr int measurement_dim = 3;
  using StateMatrix = Eigen::Matrix3d;
  using MeasurementMatrix = Eigen::Matrix3d;
  StateMatrix F(double) const { return StateMatrix::Identity(); }
  StateMatrix Q(double) const { return 1e-6 * StateMatrix::Identity(); }
  MeasurementMatrix H() const { return MeasurementMatrix::Identity(); }
  agrimot::Gaussian3d initial_state(const agrimot::Gaussian3d& z) const { return z; }
};

int main() {
  agrimot::Tracker<FixedNoise> with_model(agrimot::TrackerConfig::paper(), FixedNoise{});
  agrimot::Tracker<FixedNoise> from_config(agrimot::TrackerConfig::paper());
  return static_cast<int>(with_model.confirmed_count() + from_config.confirmed_count());
}
