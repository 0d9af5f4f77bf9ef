#include "clients/view/StaticFiles.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "clients/view/UrlText.hpp"

namespace thermolio::view {

std::optional<std::string> safe_relative_path(std::string_view path) {
  if (path.empty() || path.front() != '/') return std::nullopt;
  const std::optional<std::string> unescaped = percent_decode(path);
  if (!unescaped || unescaped->find('\\') != std::string::npos) return std::nullopt;
  const std::string& decoded = *unescaped;
  // Segment by segment: no "." or ".." segments, no empty ones but a trailing slash.
  std::string out;
  std::size_t start = 1;
  while (start <= decoded.size()) {
    const std::size_t slash = decoded.find('/', start);
    const std::size_t end = slash == std::string::npos ? decoded.size() : slash;
    const std::string_view segment(decoded.data() + start, end - start);
    if (segment == "." || segment == "..") return std::nullopt;
    if (segment.empty() && end != decoded.size()) return std::nullopt;
    if (!segment.empty()) {
      if (!out.empty()) out.push_back('/');
      out.append(segment);
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  if (out.empty() || decoded.back() == '/') out += out.empty() ? "index.html" : "/index.html";
  return out;
}

std::string_view content_type_of(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".wasm") return "application/wasm";
  if (ext == ".json" || ext == ".map") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".ico") return "image/x-icon";
  return "application/octet-stream";
}

StaticFiles::StaticFiles(const std::filesystem::path& root) {
  std::error_code ec;
  root_ = std::filesystem::canonical(root, ec);
  if (ec || !std::filesystem::is_regular_file(root_ / "index.html"))
    throw std::runtime_error("web app folder " + root.string() +
                             " has no index.html (build the target thermolio-view-web, or pass --web-root)");
}

HttpResponse StaticFiles::serve(std::string_view path) const {
  const std::optional<std::string> relative = safe_relative_path(path);
  if (!relative) return error_response(400, "refused path " + std::string(path.substr(0, 200)));
  std::error_code ec;
  const std::filesystem::path file = std::filesystem::weakly_canonical(root_ / *relative, ec);
  const auto [root_end, file_it] = std::mismatch(root_.begin(), root_.end(), file.begin(), file.end());
  if (ec || root_end != root_.end() || !std::filesystem::is_regular_file(file, ec))
    return error_response(404, "no file " + std::string(path.substr(0, 200)));
  std::ifstream in(file, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  if (!in.good() && !in.eof()) return error_response(500, "cannot read " + *relative);
  HttpResponse r;
  r.content_type = std::string(content_type_of(file));
  r.body = std::move(content).str();
  // The bundle's names do not change between builds: pages revalidate instead of running a stale app.
  r.headers.emplace_back("Cache-Control", "no-cache");
  return r;
}

}  // namespace thermolio::view
