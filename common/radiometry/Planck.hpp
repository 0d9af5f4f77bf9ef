#pragma once
// Planck's law for a blackbody (paper §3.2: the theoretical radiance L(T) of the calibration). Wavelengths
// in micrometres, temperatures in kelvin here (the interfaces above this one take degrees Celsius).
namespace thermolio::radiometry {

inline constexpr double kZeroCelsius_K = 273.15;
inline double kelvin_from_celsius(double temperature_c) { return temperature_c + kZeroCelsius_K; }
inline double celsius_from_kelvin(double temperature_k) { return temperature_k - kZeroCelsius_K; }

// CODATA 2018 exact SI constants.
inline constexpr double kPlanck_J_s = 6.62607015e-34;
inline constexpr double kSpeedOfLight_m_s = 299792458.0;
inline constexpr double kBoltzmann_J_K = 1.380649e-23;
inline constexpr double kStefanBoltzmann_W_m2_K4 = 5.670374419e-8;
// Wien's displacement constant b = lambda_max * T.
inline constexpr double kWienDisplacement_um_K = 2897.771955;
// First radiation constant for radiance, 2 h c^2, with wavelengths in um: W um^4 / (m^2 sr).
inline constexpr double kC1L_W_um4_m2_sr = 2.0 * kPlanck_J_s * kSpeedOfLight_m_s * kSpeedOfLight_m_s * 1e24;
// Second radiation constant h c / k in um K.
inline constexpr double kC2_um_K = kPlanck_J_s * kSpeedOfLight_m_s / kBoltzmann_J_K * 1e6;

// Spectral radiance B(lambda, T) in W / (m^2 sr um). Zero where the exponent overflows (far Wien tail);
// callers validate their inputs (positive wavelength and temperature).
double planck_spectral_radiance_w_m2_sr_um(double wavelength_um, double temperature_k);
// dB/dT in W / (m^2 sr um K).
double planck_spectral_radiance_derivative_w_m2_sr_um_k(double wavelength_um, double temperature_k);

}  // namespace thermolio::radiometry
