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
#include "common/radiometry/SpectralResponse.hpp"

namespace thermolio::sim {

struct MicrobolometerResponseConfig {
  double cut_on_um = 7.7;          // 50 % point of the rising edge
  double cut_on_width_um = 0.16;   // logistic scale: 10-90 % over 0.70 um
  double cut_off_um = 13.6;        // 50 % point of the falling edge
  double cut_off_width_um = 0.23;  // 10-90 % over 1.0 um
  double ripple_amplitude = 0.03;  // relative, coating interference
  double ripple_period_um = 1.3;
  double cavity_gap_um = 2.5;  // absorption peak at 4 * gap
  double table_min_um = 6.5;
  double table_max_um = 15.5;
  double table_step_um = 0.05;
};

// The curve above as a tabulated SpectralResponse. Throws std::invalid_argument naming the field when a
// width, period, gap or step is not positive and finite, the ripple is not in [0, 1), or the table range
// is empty or not positive.
radiometry::SpectralResponse microbolometer_response(const MicrobolometerResponseConfig& config = {});

}  // namespace thermolio::sim
