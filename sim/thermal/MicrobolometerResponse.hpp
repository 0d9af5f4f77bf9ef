#pragma once
// The TRUE relative spectral response of the simulated LWIR camera: deliberately not the 8-14 um rectangle
// the calibration assumes (paper §3.2), so that a calibration fitted with that assumption is tested against
// a camera that does not share it, as a real one would not.
//
// Model (a shape, not a measured curve; every number below is a documented assumption):
//   R(lambda) = T_optics(lambda) * A_detector(lambda), normalised to a peak of 1, where
//   T_optics   = S((lambda - cut_on) / w_on) * S((cut_off - lambda) / w_off) * (1 + a sin(2 pi (lambda - 10
//   um) / P))
//     S is the logistic function. A germanium lens and window with broadband LWIR anti-reflection coatings
//     (and the long-pass filter that removes the MWIR) pass roughly 7.5-14 um; their edges are not steps:
//     a logistic of scale w rises from 10 % to 90 % over 4.39 w, here 0.7 um at the cut-on (7.7 um) and
//     1.0 um at the cut-off (13.6 um), where Ge's multiphonon absorption and the coating's design edge take
//     the transmission down. The thin-film coatings leave an interference ripple of a few percent
//     (here +-3 % with a 1.3 um period).
//   A_detector = sin^2(2 pi d / lambda): the absorption of a VOx membrane suspended a quarter wave
//     (d = 2.5 um) above a reflector, the resonant-cavity design of uncooled microbolometers (Niklaus,
//     Vieider, Jakobsen, "MEMS-based uncooled infrared bolometer arrays: a review", Proc. SPIE 6836, 2007):
//     full absorption at 4 d = 10 um, falling to ~80 % at the band edges.
// The product resembles the published 7.5-13.5 um responses of VOx camera cores (e.g. FLIR Tau 2 / Boson
// datasheets "7.5 - 13.5 um"). Tabulated every 0.05 um from 6.5 to 15.5 um (beyond which it is < 0.2 %);
// the tabulated, linearly interpolated curve is the truth (it is within 0.2 % of the formula).
#include <string>

#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"
#include "common/radiometry/SpectralResponse.hpp"

namespace thermolio::sim {

struct MicrobolometerResponseConfig {
  double cut_on_um = config::key(&cut_on_um, "cut_on_um", 7.7, config::positive,
                                 "50 % point of the optics' rising edge, micrometres");
  double cut_on_width_um = config::key(&cut_on_width_um, "cut_on_width_um", 0.16, config::positive,
                                       "Logistic scale of the rising edge, micrometres (10-90 % over 4.39x)");
  double cut_off_um = config::key(&cut_off_um, "cut_off_um", 13.6, config::positive,
                                  "50 % point of the optics' falling edge, micrometres");
  double cut_off_width_um =
      config::key(&cut_off_width_um, "cut_off_width_um", 0.23, config::positive,
                  "Logistic scale of the falling edge, micrometres (10-90 % over 4.39x)");
  double ripple_amplitude =
      config::key(&ripple_amplitude, "ripple_amplitude", 0.03, config::interval(0, true, 1, false),
                  "Relative amplitude of the coatings' interference ripple (0.03: +-3 %)");
  double ripple_period_um = config::key(&ripple_period_um, "ripple_period_um", 1.3, config::positive,
                                        "Period of the coatings' interference ripple, micrometres");
  double cavity_gap_um =
      config::key(&cavity_gap_um, "cavity_gap_um", 2.5, config::positive,
                  "Membrane-to-reflector gap of the detector, micrometres (absorption peak "
                  "at 4x)");
  double table_min_um = config::key(&table_min_um, "table_min_um", 6.5, config::positive,
                                    "Shortest wavelength of the tabulated response, micrometres");
  double table_max_um = config::key(&table_max_um, "table_max_um", 15.5, config::positive,
                                    "Longest wavelength of the tabulated response, micrometres; above "
                                    "table_min_um + table_step_um");
  double table_step_um = config::key(&table_step_um, "table_step_um", 0.05, config::positive,
                                     "Spacing of the tabulated response, micrometres");

  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key>.
  void validate(const std::string& where = "MicrobolometerResponseConfig") const;
};

// The curve above as a tabulated SpectralResponse. Throws std::invalid_argument naming the field for a
// config validate() refuses: a width, period, gap or step not positive and finite, the ripple not in [0, 1),
// or the table range empty or not positive.
radiometry::SpectralResponse microbolometer_response(const MicrobolometerResponseConfig& config = {});

}  // namespace thermolio::sim
