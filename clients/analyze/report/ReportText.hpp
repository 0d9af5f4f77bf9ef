#pragma once
// How the report words times and numbers: the site's local date and time of a stamp, durations, numbers with
// a real minus sign.
#include <cstdint>
#include <string>

namespace thermolio::analyze::report {

// "2026-07-19 22:10 (UTC+8)": the site's local date and time of a UTC stamp.
std::string local_time_text(int64_t utc_ns, double utc_offset_h);
// "45 s", "3 min 05 s", "1 h 02 min"; "unknown" for a negative or NaN duration.
std::string duration_text(double seconds);
// "1.25", "−0.40" (U+2212, not a hyphen; "0.00" for a negative that rounds to zero).
std::string number_text(double v, int decimals);
// "+1.25", "−0.40".
std::string signed_number_text(double v, int decimals);

}  // namespace thermolio::analyze::report
