#include "clients/analyze/report/PdfPrinter.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

namespace thermolio::analyze::report {

namespace {

bool is_executable_file(const std::filesystem::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}

// The last lines of the browser's output, for the error message.
std::string tail_of(const std::filesystem::path& log, std::size_t max_lines) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  std::string out;
  for (std::size_t i = lines.size() > max_lines ? lines.size() - max_lines : 0; i < lines.size(); ++i)
    out += (out.empty() ? "" : " | ") + lines[i];
  return out;
}

}  // namespace

std::filesystem::path find_chromium(const std::string& given) {
  if (!given.empty()) {
    if (!is_executable_file(given)) throw PdfError("--chromium " + given + ": not an executable file");
    return given;
  }
  const char* path_env = std::getenv("PATH");
  const std::string path = path_env ? path_env : "/usr/local/bin:/usr/bin:/bin";
  for (const char* name : {"chromium", "chromium-browser"}) {
    std::stringstream dirs(path);
    for (std::string dir; std::getline(dirs, dir, ':');) {
      if (dir.empty()) continue;
      const std::filesystem::path candidate = std::filesystem::path(dir) / name;
      if (is_executable_file(candidate)) return candidate;
    }
  }
  throw PdfError("no chromium or chromium-browser on PATH (install Debian's chromium, or give --chromium PATH)");
}

std::string file_url(const std::filesystem::path& path) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string url = "file://";
  for (const char c : path.string()) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '/' || c == '.' || c == '_' || c == '~' || c == '-') {
      url += c;
    } else {
      url += '%';
      url += kHex[u >> 4];
      url += kHex[u & 15];
    }
  }
  return url;
}

void print_pdf(const std::filesystem::path& chromium, const std::filesystem::path& html,
               const std::filesystem::path& pdf, double timeout_s) {
  const std::filesystem::path html_abs = std::filesystem::absolute(html), pdf_abs = std::filesystem::absolute(pdf);
  std::error_code ec;
  std::filesystem::remove(pdf_abs, ec);
  std::string profile_template = (std::filesystem::temp_directory_path() / "thermolio-report-chromium.XXXXXX").string();
  if (::mkdtemp(profile_template.data()) == nullptr)
    throw PdfError("cannot create a browser profile folder in " + std::filesystem::temp_directory_path().string() +
                   ": " + std::strerror(errno));
  const std::filesystem::path profile = profile_template;
  const std::filesystem::path log = profile / "chromium.log";
  std::vector<std::string> args{chromium.string(),
                                "--headless",
                                "--no-sandbox",
                                "--disable-gpu",
                                "--no-first-run",
                                "--no-pdf-header-footer",
                                "--user-data-dir=" + profile.string(),
                                "--print-to-pdf=" + pdf_abs.string(),
                                file_url(html_abs)};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const pid_t pid = ::fork();
  if (pid < 0) {
    std::filesystem::remove_all(profile, ec);
    throw PdfError(std::string("cannot start ") + chromium.string() + ": fork: " + std::strerror(errno));
  }
  if (pid == 0) {
    // Its own process group: the browser's helpers end with it on a timeout.
    ::setpgid(0, 0);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    const int null_in = ::open("/dev/null", O_RDONLY);
    if (null_in >= 0) ::dup2(null_in, STDIN_FILENO);
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "exec %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  bool timed_out = false;
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) break;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  // Helpers the browser left behind in its group (it normally takes them along).
  ::kill(-pid, SIGKILL);
  const std::string output = tail_of(log, 4);
  std::filesystem::remove_all(profile, ec);
  const std::string what = chromium.string() + " printing " + html_abs.string();
  if (timed_out) throw PdfError(what + ": no PDF within " + std::to_string(static_cast<int>(timeout_s)) + " s");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw PdfError(what + ": " +
                   (WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status))
                                      : "killed by signal " + std::to_string(WTERMSIG(status))) +
                   (output.empty() ? "" : ": " + output));
  if (std::filesystem::file_size(pdf_abs, ec) == 0 || ec)
    throw PdfError(what + ": it wrote no PDF to " + pdf_abs.string() + (output.empty() ? "" : " (" + output + ")"));
}

}  // namespace thermolio::analyze::report
