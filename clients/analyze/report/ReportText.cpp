#include "clients/analyze/report/ReportText.hpp"

#include <cmath>
#include <cstdlib>
#include <ctime>

#include "clients/analyze/report/HtmlWriter.hpp"

namespace thermolio::analyze::report {

std::string local_time_text(int64_t utc_ns, double utc_offset_h) {
  const auto offset_s = static_cast<int64_t>(std::llround(utc_offset_h * 3600.0));
  const std::time_t local = static_cast<std::time_t>(utc_ns / 1'000'000'000 + offset_s);
  std::tm tm{};
  gmtime_r(&local, &tm);
  char day[32];
  std::strftime(day, sizeof day, "%Y-%m-%d %H:%M", &tm);
  const int64_t minutes = std::abs(offset_s) / 60;
  std::string zone = std::string("UTC") + (offset_s < 0 ? "\u2212" : "+") + std::to_string(minutes / 60);
  if (minutes % 60) zone += printf_string(":%02d", static_cast<int>(minutes % 60));
  return std::string(day) + " (" + zone + ")";
}

std::string duration_text(double seconds) {
  if (!(seconds >= 0)) return "unknown";
  const auto s = static_cast<long long>(std::llround(seconds));
  if (s < 60) return printf_string("%lld s", s);
  if (s < 3600) return printf_string("%lld min %02lld s", s / 60, s % 60);
  return printf_string("%lld h %02lld min", s / 3600, (s % 3600) / 60);
}

std::string number_text(double v, int decimals) {
  const std::string t = printf_string("%.*f", decimals, std::abs(v));
  const bool negative = v < 0 && t.find_first_not_of("0.") != std::string::npos;
  return (negative ? "\u2212" : "") + t;
}

std::string signed_number_text(double v, int decimals) { return (v >= 0 ? "+" : "") + number_text(v, decimals); }

}  // namespace thermolio::analyze::report
