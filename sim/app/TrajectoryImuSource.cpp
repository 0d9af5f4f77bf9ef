#include "sim/app/TrajectoryImuSource.hpp"

namespace thermolio::sim {

TrajectoryImuSource::TrajectoryImuSource(const SimulatedWorld& world, const ImuNoiseModelConfig& noise)
    : world_(world), noise_(noise) {}

livox::ImuSample TrajectoryImuSource::sample(double t_s) {
  const TrajectorySample truth = world_.trajectory().at(t_s);
  const double dt = last_t_s_ < 0 || t_s <= last_t_s_ ? 1.0 / noise_.config().sample_rate_hz : t_s - last_t_s_;
  last_t_s_ = t_s;
  const ImuMeasurement m = noise_.sample(truth.angular_velocity_body_rad_s, truth.specific_force_body_m_s2, dt);
  return {float(m.angular_velocity_rad_s.x()), float(m.angular_velocity_rad_s.y()),
          float(m.angular_velocity_rad_s.z()), float(m.acceleration_g.x()),
          float(m.acceleration_g.y()),         float(m.acceleration_g.z())};
}

}  // namespace thermolio::sim
