#include "common/radiometry/RadiometricModel.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace thermolio::radiometry {
namespace {

double checked_gain(double gain) {
  if (!std::isfinite(gain) || gain <= 0.0) {
    throw std::invalid_argument(
        "RadiometricParameters.gain_k must be positive and finite (DN per W/(m^2 sr)), got " +
        std::to_string(gain));
  }
  return gain;
}

double checked_offset(double offset) {
  if (!std::isfinite(offset)) {
    throw std::invalid_argument("RadiometricParameters.offset_b must be finite, got " +
                                std::to_string(offset));
  }
  return offset;
}

SpectralResponse band_of(const RadiometricParameters& p) {
  if (!std::isfinite(p.band_min_um) || p.band_min_um <= 0.0) {
    throw std::invalid_argument("RadiometricParameters.band_min_um must be positive and finite, got " +
                                std::to_string(p.band_min_um));
  }
  if (!std::isfinite(p.band_max_um) || p.band_max_um <= p.band_min_um) {
    throw std::invalid_argument(
        "RadiometricParameters.band_max_um must be finite and above band_min_um, got " +
        std::to_string(p.band_max_um));
  }
  if (!std::isfinite(p.default_emissivity) || p.default_emissivity <= 0.0 || p.default_emissivity > 1.0) {
    throw std::invalid_argument("RadiometricParameters.default_emissivity must be in (0, 1], got " +
                                std::to_string(p.default_emissivity));
  }
  if (p.response_wavelengths_um.empty() && p.response_relative.empty()) {
    return SpectralResponse::rectangular(p.band_min_um, p.band_max_um);
  }
  try {
    return SpectralResponse::tabulated(p.response_wavelengths_um, p.response_relative);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("RadiometricParameters.response_*: ") + e.what());
  }
}

void check_emissivity(double emissivity, const char* where) {
  if (!std::isfinite(emissivity) || emissivity <= 0.0 || emissivity > 1.0) {
    throw std::invalid_argument(std::string(where) + ": emissivity must be in (0, 1], got " +
                                std::to_string(emissivity));
  }
}

}  // namespace

RadiometricModel::RadiometricModel(const RadiometricParameters& parameters,
                                   const BandRadianceTableConfig& table)
    : RadiometricModel(parameters.gain_k, parameters.offset_b, band_of(parameters), table) {}

RadiometricModel::RadiometricModel(double gain, double offset, const SpectralResponse& response,
                                   const BandRadianceTableConfig& table)
    : gain_(checked_gain(gain)), offset_(checked_offset(offset)), table_(response, table) {}

double RadiometricModel::dn_from_temperature_c(double temperature_c) const {
  return dn_from_radiance(table_.radiance_w_m2_sr(temperature_c));
}

double RadiometricModel::dn_from_scene(double object_c, double emissivity, double reflected_c) const {
  check_emissivity(emissivity, "RadiometricModel::dn_from_scene");
  return dn_from_radiance(emissivity * table_.radiance_w_m2_sr(object_c) +
                          (1.0 - emissivity) * table_.radiance_w_m2_sr(reflected_c));
}

double RadiometricModel::temperature_from_dn(double dn) const {
  return object_temperature_from_dn(dn, 1.0, 0.0);
}

double RadiometricModel::object_temperature_from_dn(double dn, double emissivity, double reflected_c) const {
  check_emissivity(emissivity, "RadiometricModel::object_temperature_from_dn");
  const double observed = radiance_from_dn(dn);
  const double reflected = emissivity < 1.0 ? (1.0 - emissivity) * table_.radiance_w_m2_sr(reflected_c) : 0.0;
  const double object = (observed - reflected) / emissivity;
  if (!(object >= table_.min_radiance_w_m2_sr() && object <= table_.max_radiance_w_m2_sr())) {
    throw std::out_of_range("RadiometricModel: DN " + std::to_string(dn) + " (emissivity " +
                            std::to_string(emissivity) + ") gives an object radiance " +
                            std::to_string(object) + " W/(m^2 sr) outside " +
                            std::to_string(table_.min_temperature_c()) + " .. " +
                            std::to_string(table_.max_temperature_c()) + " C");
  }
  return table_.temperature_c_from_radiance(object);
}

double RadiometricModel::dn_per_kelvin(double temperature_c) const {
  return gain_ * table_.radiance_derivative_w_m2_sr_k(temperature_c);
}

}  // namespace thermolio::radiometry
