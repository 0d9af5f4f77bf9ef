#include "common/lio/ImuIntegration.hpp"

namespace thermolio::lio {

void propagate_through(NavState& x, ErrorCovariance& P, int64_t from_ns, int64_t to_ns, const ImuBuffer& imu,
                       const ImuNoise& noise, std::vector<ImuPose>* track) {
  std::vector<int64_t> ends;
  imu.stamps_between(from_ns, to_ns, ends);
  ends.push_back(to_ns);
  int64_t t = from_ns;
  ImuInput at_t = imu.at(t);
  ImuPose pose;
  if (to_ns <= from_ns) {
    if (track) track->push_back({from_ns, x.R, x.p, x.v, at_t.gyro_rad_s - x.bg,
                                 x.R * (at_t.acc_m_s2 - x.ba) + x.g});
    return;
  }
  for (const int64_t end : ends) {
    const ImuInput at_end = imu.at(end);
    const ImuInput u{0.5 * (at_t.gyro_rad_s + at_end.gyro_rad_s), 0.5 * (at_t.acc_m_s2 + at_end.acc_m_s2)};
    const double dt = double(end - t) * 1e-9;
    pose = {t, x.R, x.p, x.v, u.gyro_rad_s - x.bg, x.R * (u.acc_m_s2 - x.ba) + x.g};
    if (track) track->push_back(pose);
    propagate_covariance(P, x, u, dt, noise);
    x = propagate_state(x, u, dt);
    t = end;
    at_t = at_end;
  }
  if (track) track->push_back({to_ns, x.R, x.p, x.v, pose.omega_body_rad_s, pose.acc_world_m_s2});
}

}  // namespace thermolio::lio
