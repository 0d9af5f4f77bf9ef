#include "common/calib/radiometric/EffectiveBandFit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/radiometry/BandRadiance.hpp"
#include "common/radiometry/Planck.hpp"

namespace thermolio::calib {
namespace {

struct Projection {
  double gain = 0, offset = 0;
  Eigen::VectorXd residual_k;  // per fit sample
};

// K, B for the band [a, b] by weighted least squares, and the residuals in kelvin.
Projection project(const std::vector<CalibrationSample>& fit, const BlackbodySource& source, double a, double b) {
  const auto band = radiometry::SpectralResponse::rectangular(a, b);
  const double ambient =
      radiometry::band_radiance_w_m2_sr(band, radiometry::kelvin_from_celsius(source.ambient_temperature_c));
  const auto n = static_cast<Eigen::Index>(fit.size());
  Eigen::VectorXd l(n), w(n), dn(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto both =
        radiometry::band_radiance_with_derivative(band, radiometry::kelvin_from_celsius(fit[static_cast<std::size_t>(i)].temperature_c));
    l(i) = source.emissivity * both.radiance_w_m2_sr + (1.0 - source.emissivity) * ambient;
    w(i) = 1.0 / (source.emissivity * both.derivative_w_m2_sr_k);
    dn(i) = fit[static_cast<std::size_t>(i)].dn;
  }
  // Weighted line through (l, dn), centred for conditioning.
  const double sw = w.array().square().sum();
  const double ml = (w.array().square() * l.array()).sum() / sw;
  const double md = (w.array().square() * dn.array()).sum() / sw;
  const Eigen::ArrayXd dl = l.array() - ml, dd = dn.array() - md;
  const double sll = (w.array().square() * dl * dl).sum();
  const double sld = (w.array().square() * dl * dd).sum();
  Projection p;
  p.gain = sld / sll;
  p.offset = md - p.gain * ml;
  p.residual_k = (dn.array() - p.gain * l.array() - p.offset) * w.array() / p.gain;
  return p;
}

}  // namespace

void EffectiveBandFitConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  using config::refuse;
  if (upper_limit_um <= lower_limit_um)
    refuse(where, "upper_limit_um", upper_limit_um, "must be above lower_limit_um");
  if (jacobian_step_um >= min_band_width_um) {
    refuse(where, "jacobian_step_um", jacobian_step_um, "must be below min_band_width_um");
  }
}

EffectiveBandFit fit_effective_band(const std::vector<CalibrationSample>& samples, const BlackbodySource& source,
                                    const radiometry::RadiometricParameters& template_parameters,
                                    const EffectiveBandFitConfig& config) {
  config.validate();
  source.validate();
  std::vector<CalibrationSample> fit;
  for (const CalibrationSample& s : samples) {
    if (!std::isfinite(s.temperature_c) || !std::isfinite(s.dn) || s.temperature_c <= -273.15)
      throw std::invalid_argument("fit_effective_band: sample " + std::to_string(s.temperature_c) + " C, " +
                                  std::to_string(s.dn) + " DN is not finite");
    if (!s.validation) fit.push_back(s);
  }
  if (fit.size() < 4) {
    throw std::invalid_argument("fit_effective_band: needs at least 4 fitted set points (K, B and two band edges), got " +
                                std::to_string(fit.size()));
  }
  const auto [tmin, tmax] = std::minmax_element(fit.begin(), fit.end(), [](const auto& x, const auto& y) {
    return x.temperature_c < y.temperature_c;
  });
  if (tmax->temperature_c - tmin->temperature_c < 10.0) {
    throw std::invalid_argument("fit_effective_band: the fitted set points span only " +
                                std::to_string(tmax->temperature_c - tmin->temperature_c) +
                                " K; the band's shape needs a wide range (tens of kelvin)");
  }
  double a = config.initial_band_min_um.value_or(template_parameters.band_min_um);
  double b = config.initial_band_max_um.value_or(template_parameters.band_max_um);
  auto feasible = [&](double x, double y) {
    return x >= config.lower_limit_um && y <= config.upper_limit_um && y - x >= config.min_band_width_um;
  };
  if (!feasible(a, b)) throw std::invalid_argument("fit_effective_band: the initial band is outside the limits");

  EffectiveBandFit result;
  Projection current = project(fit, source, a, b);
  if (!(current.gain > 0.0))
    throw std::invalid_argument("fit_effective_band: the DN does not rise with the temperature");
  double cost = current.residual_k.squaredNorm();
  double lambda = 1e-3;
  const double h = config.jacobian_step_um;
  for (result.iterations = 0; result.iterations < config.max_iterations; ++result.iterations) {
    Eigen::MatrixXd jac(current.residual_k.size(), 2);
    jac.col(0) = (project(fit, source, a + h, b).residual_k - project(fit, source, a - h, b).residual_k) / (2 * h);
    jac.col(1) = (project(fit, source, a, b + h).residual_k - project(fit, source, a, b - h).residual_k) / (2 * h);
    const Eigen::Matrix2d jtj = jac.transpose() * jac;
    const Eigen::Vector2d g = jac.transpose() * current.residual_k;
    bool accepted = false;
    Eigen::Vector2d step = Eigen::Vector2d::Zero();
    for (int tries = 0; tries < 30 && !accepted; ++tries) {
      Eigen::Matrix2d damped = jtj;
      damped.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-12);
      step = -damped.ldlt().solve(g);
      const double na = a + step(0), nb = b + step(1);
      if (step.allFinite() && feasible(na, nb)) {
        Projection trial = project(fit, source, na, nb);
        const double trial_cost = trial.residual_k.squaredNorm();
        if (trial.gain > 0.0 && trial_cost <= cost) {
          a = na, b = nb, current = std::move(trial), cost = trial_cost;
          lambda = std::max(lambda / 10.0, 1e-12);
          accepted = true;
          break;
        }
      }
      lambda *= 10.0;
    }
    if (!accepted || step.cwiseAbs().maxCoeff() < config.step_tolerance_um) {
      // No step lowers the cost any more (or it is below the tolerance): a minimum.
      result.converged = true;
      ++result.iterations;
      break;
    }
  }
  if (!result.converged) {
    result.verdict = "the effective band did not converge in " + std::to_string(config.max_iterations) + " iterations";
  }
  result.parameters = template_parameters;
  result.parameters.response_wavelengths_um.clear();
  result.parameters.response_relative.clear();
  result.parameters.band_min_um = a;
  result.parameters.band_max_um = b;
  result.parameters.gain_k = current.gain;
  result.parameters.offset_b = current.offset;
  result.rms_error_fit_k = std::sqrt(cost / static_cast<double>(fit.size()));
  result.evaluation = evaluate_calibration(result.parameters, samples, source);
  return result;
}

}  // namespace thermolio::calib
