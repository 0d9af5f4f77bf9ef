#include "clients/calib/sim_input/SimProgram.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace thermolio::calib_cli {

void add_sim_program_option(CLI::App& app, std::string& path) {
  app.add_option(
      "--sim-program", path,
      "--sim: the simulator's program (default: $THERMOLIO_SIM, else thermolio-sim beside thermolio-calib)");
}

std::string find_sim_program(const std::string& given) {
  namespace fs = std::filesystem;
  auto runnable = [](const fs::path& p) { return fs::is_regular_file(p) && ::access(p.c_str(), X_OK) == 0; };
  if (!given.empty()) {
    if (!runnable(given)) throw SimProgramError("--sim-program " + given + ": not an executable file");
    return given;
  }
  if (const char* env = std::getenv("THERMOLIO_SIM"); env != nullptr && *env != '\0') {
    if (!runnable(env))
      throw SimProgramError(std::string("$THERMOLIO_SIM ") + env + ": not an executable file");
    return env;
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path beside = ec ? fs::path() : self.parent_path() / "thermolio-sim";
  if (!beside.empty() && runnable(beside)) return beside.string();
  throw SimProgramError("--sim needs the simulator's program thermolio-sim: not found beside this program (" +
                        (beside.empty() ? std::string("/proc/self/exe unreadable") : beside.string()) +
                        "); give --sim-program PATH or set THERMOLIO_SIM");
}

void run_sim_program(const std::string& program, const std::vector<std::string>& args) {
  std::vector<std::string> words{program};
  words.insert(words.end(), args.begin(), args.end());
  std::string command;
  for (const std::string& w : words) command += (command.empty() ? "" : " ") + w;
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::fprintf(stderr, "thermolio-calib: running %s\n", command.c_str());
  std::fflush(stdout);
  std::fflush(stderr);
  pid_t pid = 0;
  if (const int rc = ::posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ); rc != 0)
    throw SimProgramError(program + ": cannot be started: " + std::strerror(rc));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw SimProgramError(program + ": waitpid: " + std::strerror(errno));
  }
  if (WIFSIGNALED(status))
    throw SimProgramError(command + ": killed by signal " + std::to_string(WTERMSIG(status)));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw SimProgramError(command + ": exit status " + std::to_string(WEXITSTATUS(status)));
}

std::string exact_number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace thermolio::calib_cli
