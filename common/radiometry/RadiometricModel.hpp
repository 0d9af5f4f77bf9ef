#pragma once
// DN <-> temperature of a radiometrically calibrated thermal camera (paper §3.2): DN = K * L(T) + B, with L
// the band radiance over the camera's spectral response; and the emissivity / reflected-temperature
// correction of a real (grey, opaque) surface: the camera sees
//   L_observed = eps * L(T_object) + (1 - eps) * L(T_reflected),
// so T_object = L^-1((L_observed - (1 - eps) L(T_reflected)) / eps). Temperatures in degrees Celsius.
// L comes from a BandRadianceTable (inverse accurate far below 1 mK).
#include "common/radiometry/BandRadianceTable.hpp"
#include "common/radiometry/RadiometricParameters.hpp"
#include "common/radiometry/SpectralResponse.hpp"

namespace thermolio::radiometry {

class RadiometricModel {
 public:
  // The calibration's model: a rectangular band parameters.band_min_um .. band_max_um, or the measured
  // response when the parameters carry one.
  // Throws std::invalid_argument naming the field when gain_k is not positive and finite, offset_b is not
  // finite, the band is invalid or default_emissivity is not in (0, 1].
  explicit RadiometricModel(const RadiometricParameters& parameters,
                            const BandRadianceTableConfig& table = {});
  // Any response (e.g. a simulated camera's true one). Same checks on gain and offset.
  RadiometricModel(double gain_dn_per_w_m2_sr, double offset_dn, const SpectralResponse& response,
                   const BandRadianceTableConfig& table = {});

  double gain_dn_per_w_m2_sr() const { return gain_; }
  double offset_dn() const { return offset_; }
  const BandRadianceTable& table() const { return table_; }

  double dn_from_radiance(double radiance_w_m2_sr) const { return gain_ * radiance_w_m2_sr + offset_; }
  double radiance_from_dn(double dn) const { return (dn - offset_) / gain_; }

  // Blackbody at temperature_c. Throws std::out_of_range outside the table.
  double dn_from_temperature_c(double temperature_c) const;
  // A grey surface at object_temperature_c with the given emissivity reflecting surroundings at
  // reflected_temperature_c. Throws std::invalid_argument when emissivity is not in (0, 1], std::out_of_range
  // outside the table.
  double dn_from_scene(double object_temperature_c, double emissivity, double reflected_temperature_c) const;
  // Blackbody temperature (emissivity 1) that gives this DN. Throws std::out_of_range naming the DN when its
  // radiance is outside the table.
  double temperature_from_dn(double dn) const;
  // Object temperature from DN corrected for emissivity and reflected temperature (the inverse of
  // dn_from_scene). Throws std::invalid_argument for an emissivity outside (0, 1], std::out_of_range naming
  // the DN when the corrected radiance is outside the table.
  double object_temperature_from_dn(double dn, double emissivity, double reflected_temperature_c) const;
  // dDN/dT of a blackbody at temperature_c (DN per kelvin): converts a DN noise to a temperature noise.
  double dn_per_kelvin(double temperature_c) const;

 private:
  double gain_;
  double offset_;
  BandRadianceTable table_;
};

}  // namespace thermolio::radiometry
