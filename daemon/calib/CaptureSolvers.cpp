#include "daemon/calib/CaptureSolvers.hpp"

#include <algorithm>
#include <stdexcept>

namespace thermolio::daemon {

const std::vector<std::string>& CaptureSolvers::procedures() {
  static const std::vector<std::string> names{"extrinsic", "intrinsic", "radiometric"};
  return names;
}

bool CaptureSolvers::is_procedure(const std::string& name) {
  const auto& p = procedures();
  return std::find(p.begin(), p.end(), name) != p.end();
}

void CaptureSolvers::add(const std::string& procedure, CaptureSolver solver) {
  if (!is_procedure(procedure)) {
    throw std::invalid_argument("capture solver: unknown procedure '" + procedure +
                                "' (extrinsic, intrinsic, radiometric)");
  }
  if (!solver) throw std::invalid_argument("capture solver for '" + procedure + "': empty function");
  solvers_[procedure] = std::move(solver);
}

const CaptureSolver* CaptureSolvers::find(const std::string& procedure) const {
  const auto it = solvers_.find(procedure);
  return it == solvers_.end() ? nullptr : &it->second;
}

std::vector<std::string> CaptureSolvers::registered() const {
  std::vector<std::string> out;
  for (const auto& [name, solver] : solvers_) out.push_back(name);
  return out;
}

CaptureSolvers& capture_solvers() {
  static CaptureSolvers solvers;
  return solvers;
}

}  // namespace thermolio::daemon
