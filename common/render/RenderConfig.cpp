#include "common/render/RenderConfig.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace thermolio::render {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

void require(bool ok, const std::string& where, const char* field, const std::string& rule, double value) {
  if (!ok) throw std::invalid_argument(where + "." + field + " must be " + rule + ", got " + number(value));
}

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

void RenderConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  require(up.norm() > 1e-9, where, "up", "a non-zero vector (norm)", up.norm());
  if (eye_m) require(finite(*eye_m), where, "eye_m", "finite (norm)", eye_m->norm());
  if (target_m) require(finite(*target_m), where, "target_m", "finite (norm)", target_m->norm());
  if (eye_m && target_m) {
    require((*eye_m - *target_m).norm() > 1e-6, where, "eye_m", "away from target_m (distance m)",
            (*eye_m - *target_m).norm());
  }
  if (range) {
    require(std::isfinite(range->min_c) && std::isfinite(range->max_c) && range->max_c > range->min_c, where,
            "range.max_c", "finite and > range.min_c (" + number(range->min_c) + ")", range->max_c);
  }
}

}  // namespace thermolio::render
