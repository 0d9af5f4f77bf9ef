#pragma once
// The web app's files, served from one folder (the build's share/thermolio/web). A request path is decoded
// and checked before it touches the file system: percent-escapes decoded once, then refused if it holds "..",
// a backslash, a NUL or any control byte, or does not start with "/"; the resolved file must lie inside the
// folder (symbolic links included). Files are read whole per request (the app is a few MB).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "clients/view/HttpTypes.hpp"

namespace thermolio::view {

// Percent-decodes `path` (no query) and validates it as above; nullopt when it must be refused.
std::optional<std::string> safe_relative_path(std::string_view path);
std::string_view content_type_of(const std::filesystem::path& file);

class StaticFiles {
 public:
  // Throws std::runtime_error naming the folder when it is not a folder holding index.html.
  explicit StaticFiles(const std::filesystem::path& root);
  // 200 with the file, 400 for a refused path, 404 for a missing one. "/" is index.html.
  HttpResponse serve(std::string_view path) const;
  const std::filesystem::path& root() const { return root_; }

 private:
  std::filesystem::path root_;
};

}  // namespace thermolio::view
