// HtmlWriter: escaping, base64 (RFC 4648's test vectors), data: URIs of PNG files only, tables.
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "clients/analyze/report/HtmlWriter.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::analyze::report {
namespace {

std::string b64(const std::string& s) {
  const std::vector<uint8_t> bytes(s.begin(), s.end());
  return base64_encode(bytes);
}

TEST(HtmlEscape, ReplacesTheFiveSpecialCharacters) {
  EXPECT_EQ(html_escape("a<b>&\"c\"'d'"), "a&lt;b&gt;&amp;&quot;c&quot;&#39;d&#39;");
  EXPECT_EQ(html_escape("ΔT −2.5 °C"), "ΔT −2.5 °C");  // UTF-8 passes through
}

TEST(Base64, Rfc4648Vectors) {
  EXPECT_EQ(b64(""), "");
  EXPECT_EQ(b64("f"), "Zg==");
  EXPECT_EQ(b64("fo"), "Zm8=");
  EXPECT_EQ(b64("foo"), "Zm9v");
  EXPECT_EQ(b64("foob"), "Zm9vYg==");
  EXPECT_EQ(b64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
  const std::vector<uint8_t> high{0xff, 0xfe, 0x00};
  EXPECT_EQ(base64_encode(high), "//4A");
}

TEST(PngDataUri, EmbedsPngFilesAndRefusesOthers) {
  const test::ScratchDir dir("report-html");
  const std::string png = dir.file("a.png"), txt = dir.file("a.txt");
  {
    std::ofstream(png, std::ios::binary) << "\x89PNG\r\n\x1a\nrest";
    std::ofstream(txt) << "not an image";
  }
  EXPECT_EQ(png_data_uri(png), "data:image/png;base64," + b64("\x89PNG\r\n\x1a\nrest"));
  try {
    png_data_uri(txt);
    FAIL() << "a text file was embedded as PNG";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a.txt: not a PNG"), std::string::npos) << e.what();
  }
  EXPECT_THROW(png_data_uri(dir.file("missing.png")), std::runtime_error);
}

TEST(HtmlTable, RowsOfTheColumnsCountAndNumericCellsRightAligned) {
  HtmlTable t({{"id", true}, {"kind"}}, "anomalies");
  t.add_row({"1", "crack"});
  EXPECT_THROW(t.add_row({"2"}), std::invalid_argument);
  EXPECT_EQ(t.rows(), 1u);
  const std::string html = t.html();
  EXPECT_NE(html.find("<table class=\"anomalies\">"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\">1</td><td>crack</td>"), std::string::npos) << html;
}

TEST(PrintfString, FormatsLongText) {
  const std::string long_text(500, 'x');
  EXPECT_EQ(printf_string("%s-%d", long_text.c_str(), 7), long_text + "-7");
}

}  // namespace
}  // namespace thermolio::analyze::report
