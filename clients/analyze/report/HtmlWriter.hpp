#pragma once
// The pieces the report's HTML is written with: text escaped for HTML, PNG files as data: URIs (the report is
// one self-contained file: no network, no files beside it needed to read it), tables and figures.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace thermolio::analyze::report {

// `text` with & < > " ' replaced by their character references: safe as element content and in a quoted
// attribute value.
std::string html_escape(std::string_view text);

// RFC 4648 base64 with padding.
std::string base64_encode(std::span<const uint8_t> bytes);

// "data:image/png;base64,..." of a PNG file. Throws std::runtime_error naming the path when it cannot be read
// or does not start with the PNG signature.
std::string png_data_uri(const std::filesystem::path& png);

// printf into a std::string.
std::string printf_string(const char* format, ...) __attribute__((format(printf, 1, 2)));

// A table of text: cells are HTML (escape text with html_escape); numeric columns are right-aligned.
class HtmlTable {
 public:
  struct Column {
    std::string header;  // HTML
    bool numeric = false;
  };
  explicit HtmlTable(std::vector<Column> columns, std::string css_class = "");
  // Throws std::invalid_argument when the row has another number of cells than there are columns.
  void add_row(std::vector<std::string> cells);
  std::size_t rows() const { return rows_.size(); }
  std::string html() const;

 private:
  std::vector<Column> columns_;
  std::string css_class_;
  std::vector<std::vector<std::string>> rows_;
};

// <figure> with the PNG embedded and its caption (text, escaped here).
std::string html_figure(const std::filesystem::path& png, std::string_view alt, std::string_view caption,
                        std::string_view css_class = "");

}  // namespace thermolio::analyze::report
