#pragma once
// The report's PDF: its HTML printed by headless Chromium (Debian's `chromium`), which lays out the print CSS
// (A4, page breaks) exactly as a browser's print dialogue would. The browser is found at run time; the HTML
// does not need it.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace thermolio::analyze::report {

// No browser, or it failed: the message says which and how (its last lines of output).
class PdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `given` when not empty (it must be an executable file), else the first of chromium, chromium-browser on
// PATH. Throws PdfError naming what was looked for.
std::filesystem::path find_chromium(const std::string& given);

// Prints `html` to `pdf` (replaced) with `chromium --headless --no-sandbox --disable-gpu --print-to-pdf
// --no-pdf-header-footer` and a profile folder of its own (removed afterwards). The browser runs in its own
// process group, killed when it takes longer than `timeout_s`. Throws PdfError when it fails, times out or
// leaves no PDF.
void print_pdf(const std::filesystem::path& chromium, const std::filesystem::path& html,
               const std::filesystem::path& pdf, double timeout_s);

// `path` (absolute) as a file:// URL, its bytes outside [A-Za-z0-9/._~-] percent-encoded.
std::string file_url(const std::filesystem::path& path);

}  // namespace thermolio::analyze::report
