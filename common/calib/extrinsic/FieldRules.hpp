#pragma once
// How the extrinsic procedure's Configs refuse a field in validate():
//
//   const FieldRules require("EdgeMatchingConfig");
//   require(k_neighbours >= 2, "k_neighbours", "must be >= 2", k_neighbours);
//
// throws std::invalid_argument("EdgeMatchingConfig.k_neighbours must be >= 2, got 1.000000").
#include <stdexcept>
#include <string>

namespace thermolio::calib {

class FieldRules {
 public:
  explicit FieldRules(const char* config) : config_(config) {}
  void operator()(bool ok, const char* field, const std::string& rule, double value) const {
    if (!ok) {
      throw std::invalid_argument(std::string(config_) + "." + field + " " + rule + ", got " +
                                  std::to_string(value));
    }
  }

 private:
  const char* config_;
};

}  // namespace thermolio::calib
