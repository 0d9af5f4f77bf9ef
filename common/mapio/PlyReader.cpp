#include "common/mapio/PlyReader.hpp"

#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>

namespace thermolio::mapio {
namespace {

enum class Format { kAscii, kBinaryLittle, kBinaryBig };
enum class ScalarType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

// Which VoxelRecord field a vertex property fills.
enum class Field {
  kIgnore,
  kX,
  kY,
  kZ,
  kTemperature,
  kTemperatureStd,
  kTemperatureMin,
  kTemperatureMax,
  kWeightSum,
  kObservations,
  kFirstTime,
  kLastTime,
  kSession,
  kVoxelSize,
  kRed,
  kGreen,
  kBlue
};

struct Property {
  std::string name;
  ScalarType type = ScalarType::kFloat32;
  bool is_list = false;
  ScalarType count_type = ScalarType::kUint8;
  Field field = Field::kIgnore;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

std::size_t type_size(ScalarType t) {
  switch (t) {
    case ScalarType::kInt8:
    case ScalarType::kUint8:
      return 1;
    case ScalarType::kInt16:
    case ScalarType::kUint16:
      return 2;
    case ScalarType::kInt32:
    case ScalarType::kUint32:
    case ScalarType::kFloat32:
      return 4;
    case ScalarType::kFloat64:
      return 8;
  }
  return 1;
}

std::optional<ScalarType> parse_type(std::string_view s) {
  if (s == "char" || s == "int8") return ScalarType::kInt8;
  if (s == "uchar" || s == "uint8") return ScalarType::kUint8;
  if (s == "short" || s == "int16") return ScalarType::kInt16;
  if (s == "ushort" || s == "uint16") return ScalarType::kUint16;
  if (s == "int" || s == "int32") return ScalarType::kInt32;
  if (s == "uint" || s == "uint32") return ScalarType::kUint32;
  if (s == "float" || s == "float32") return ScalarType::kFloat32;
  if (s == "double" || s == "float64") return ScalarType::kFloat64;
  return std::nullopt;
}

Field field_of(std::string_view name) {
  // CloudCompare saves scalar fields as "scalar_<name>": a map edited there reads back the same.
  if (name.starts_with("scalar_") && name != "scalar_") name.remove_prefix(7);
  if (name == "x") return Field::kX;
  if (name == "y") return Field::kY;
  if (name == "z") return Field::kZ;
  if (name == "temperature") return Field::kTemperature;
  if (name == "temperature_std") return Field::kTemperatureStd;
  if (name == "temperature_min") return Field::kTemperatureMin;
  if (name == "temperature_max") return Field::kTemperatureMax;
  if (name == "weight_sum") return Field::kWeightSum;
  if (name == "observations") return Field::kObservations;
  if (name == "first_time") return Field::kFirstTime;
  if (name == "last_time") return Field::kLastTime;
  if (name == "session") return Field::kSession;
  if (name == "voxel_size") return Field::kVoxelSize;
  if (name == "red") return Field::kRed;
  if (name == "green") return Field::kGreen;
  if (name == "blue") return Field::kBlue;
  return Field::kIgnore;
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

class Parser {
 public:
  Parser(std::span<const uint8_t> bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  PlyCloud parse() {
    parse_header();
    for (const Element& e : elements_) {
      if (&e == vertex_) {
        read_vertices(e);
      } else {
        skip_element(e);
      }
    }
    return std::move(cloud_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(name_ + ": " + what + " (byte offset " + std::to_string(pos_) + ")");
  }

  std::string_view next_header_line() {
    const auto* begin = reinterpret_cast<const char*>(bytes_.data());
    std::size_t end = pos_;
    while (end < bytes_.size() && begin[end] != '\n') ++end;
    if (end >= bytes_.size()) fail("PLY header ends without end_header");
    std::string_view line(begin + pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    return line;
  }

  void parse_header() {
    if (next_header_line() != "ply") {
      pos_ = 0;
      fail("not a PLY file (first line is not 'ply')");
    }
    bool have_format = false;
    for (;;) {
      const std::string_view line = next_header_line();
      const auto words = split_words(line);
      if (words.empty()) continue;
      if (words[0] == "end_header") break;
      if (words[0] == "comment" || words[0] == "obj_info") {
        if (words[0] == "comment") {
          const std::size_t at = line.find("comment") + 7;
          std::string_view text = line.substr(at);
          while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
          cloud_.comments.emplace_back(text);
        }
        continue;
      }
      if (words[0] == "format") {
        if (words.size() != 3) fail("bad format line '" + std::string(line) + "'");
        if (words[1] == "ascii")
          format_ = Format::kAscii;
        else if (words[1] == "binary_little_endian")
          format_ = Format::kBinaryLittle;
        else if (words[1] == "binary_big_endian")
          format_ = Format::kBinaryBig;
        else
          fail("unknown PLY format '" + std::string(words[1]) + "'");
        have_format = true;
        continue;
      }
      if (words[0] == "element") {
        if (words.size() != 3) fail("bad element line '" + std::string(line) + "'");
        Element e;
        e.name = words[1];
        const auto r = std::from_chars(words[2].data(), words[2].data() + words[2].size(), e.count);
        if (r.ec != std::errc() || r.ptr != words[2].data() + words[2].size()) {
          fail("bad element count '" + std::string(words[2]) + "'");
        }
        elements_.push_back(std::move(e));
        continue;
      }
      if (words[0] == "property") {
        if (elements_.empty()) fail("property before any element");
        Property p;
        if (words.size() == 5 && words[1] == "list") {
          const auto count_type = parse_type(words[2]);
          const auto item_type = parse_type(words[3]);
          if (!count_type || !item_type) fail("bad list property '" + std::string(line) + "'");
          p.is_list = true;
          p.count_type = *count_type;
          p.type = *item_type;
          p.name = words[4];
        } else if (words.size() == 3) {
          const auto type = parse_type(words[1]);
          if (!type) fail("unknown property type '" + std::string(words[1]) + "'");
          p.type = *type;
          p.name = words[2];
        } else {
          fail("bad property line '" + std::string(line) + "'");
        }
        if (!p.is_list) p.field = field_of(p.name);
        elements_.back().properties.push_back(std::move(p));
        continue;
      }
      fail("unknown PLY header line '" + std::string(line) + "'");
    }
    if (!have_format) fail("PLY header has no format line");
    for (const Element& e : elements_) {
      if (e.name == "vertex") {
        vertex_ = &e;
        break;
      }
    }
    if (!vertex_) fail("PLY file has no vertex element");
    for (Field required : {Field::kX, Field::kY, Field::kZ, Field::kTemperature}) {
      bool found = false;
      for (const Property& p : vertex_->properties) found = found || p.field == required;
      if (!found) {
        static constexpr const char* kNames[] = {"", "x", "y", "z", "temperature"};
        fail(std::string("vertex element has no property '") + kNames[static_cast<int>(required)] + "'");
      }
    }
    bool red = false, green = false, blue = false;
    for (const Property& p : vertex_->properties) {
      red = red || p.field == Field::kRed;
      green = green || p.field == Field::kGreen;
      blue = blue || p.field == Field::kBlue;
    }
    with_rgb_ = red && green && blue;
  }

  // One scalar of the body, as a double.
  double read_scalar(ScalarType type) {
    if (format_ == Format::kAscii) return read_ascii_number();
    const std::size_t size = type_size(type);
    if (bytes_.size() - pos_ < size) fail("data ends inside a value (truncated file)");
    uint8_t raw[8];
    std::memcpy(raw, bytes_.data() + pos_, size);
    pos_ += size;
    const bool swap = (format_ == Format::kBinaryBig) != (std::endian::native == std::endian::big);
    if (swap) {
      for (std::size_t i = 0; i < size / 2; ++i) std::swap(raw[i], raw[size - 1 - i]);
    }
    switch (type) {
      case ScalarType::kInt8: {
        int8_t v;
        std::memcpy(&v, raw, 1);
        return v;
      }
      case ScalarType::kUint8:
        return raw[0];
      case ScalarType::kInt16: {
        int16_t v;
        std::memcpy(&v, raw, 2);
        return v;
      }
      case ScalarType::kUint16: {
        uint16_t v;
        std::memcpy(&v, raw, 2);
        return v;
      }
      case ScalarType::kInt32: {
        int32_t v;
        std::memcpy(&v, raw, 4);
        return v;
      }
      case ScalarType::kUint32: {
        uint32_t v;
        std::memcpy(&v, raw, 4);
        return v;
      }
      case ScalarType::kFloat32: {
        float v;
        std::memcpy(&v, raw, 4);
        return v;
      }
      case ScalarType::kFloat64: {
        double v;
        std::memcpy(&v, raw, 8);
        return v;
      }
    }
    return 0;
  }

  double read_ascii_number() {
    const auto* text = reinterpret_cast<const char*>(bytes_.data());
    while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(text[pos_]))) ++pos_;
    if (pos_ >= bytes_.size()) fail("data ends before the last value (truncated file)");
    std::size_t end = pos_;
    while (end < bytes_.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
    std::string_view word(text + pos_, end - pos_);
    if (!word.empty() && word.front() == '+') word.remove_prefix(1);
    double value = 0;
    const auto r = std::from_chars(word.data(), word.data() + word.size(), value);
    if (r.ec != std::errc() || r.ptr != word.data() + word.size()) {
      fail("'" + std::string(text + pos_, std::min<std::size_t>(end - pos_, 40)) + "' is not a number");
    }
    pos_ = end;
    return value;
  }

  uint64_t read_list_count(ScalarType type) {
    const double count = read_scalar(type);
    if (!(count >= 0) || count > static_cast<double>(bytes_.size())) fail("bad list length");
    return static_cast<uint64_t>(count);
  }

  // The smallest number of bytes one record of e can take: bounds element counts before reserving memory.
  std::size_t min_record_bytes(const Element& e) const {
    if (format_ == Format::kAscii) return e.properties.empty() ? 0 : 2 * e.properties.size();
    std::size_t n = 0;
    for (const Property& p : e.properties) n += p.is_list ? type_size(p.count_type) : type_size(p.type);
    return n;
  }

  void check_count(const Element& e) const {
    const std::size_t min_bytes = min_record_bytes(e);
    const std::size_t remaining = bytes_.size() - pos_;
    if (min_bytes > 0 && e.count > remaining / min_bytes + (format_ == Format::kAscii ? 1 : 0)) {
      throw std::runtime_error(name_ + ": element '" + e.name + "' declares " + std::to_string(e.count) +
                               " records but only " + std::to_string(remaining) +
                               " bytes follow (truncated file)");
    }
  }

  void skip_element(const Element& e) {
    if (e.properties.empty()) return;  // records of no bytes: nothing to skip, however many
    check_count(e);
    for (uint64_t i = 0; i < e.count; ++i) {
      for (const Property& p : e.properties) {
        if (p.is_list) {
          const uint64_t n = read_list_count(p.count_type);
          for (uint64_t k = 0; k < n; ++k) read_scalar(p.type);
        } else {
          read_scalar(p.type);
        }
      }
    }
  }

  float to_float(double v, const Property& p) const {
    if (std::isfinite(v) && std::fabs(v) > std::numeric_limits<float>::max()) {
      fail("property '" + p.name + "' value " + std::to_string(v) + " is out of range of a float");
    }
    return static_cast<float>(v);
  }
  uint32_t to_uint32(double v, const Property& p) const {
    if (!(v >= 0 && v <= 4294967295.0) || v != std::floor(v)) {
      fail("property '" + p.name + "' value " + std::to_string(v) + " is not an unsigned 32-bit integer");
    }
    return static_cast<uint32_t>(v);
  }
  int64_t to_ns(double seconds, const Property& p) const {
    if (!(std::fabs(seconds) < 9.2e9)) {
      fail("property '" + p.name + "' value " + std::to_string(seconds) +
           " s is not a time within ±292 years of 1970");
    }
    return std::llround(seconds * 1e9);
  }
  uint8_t to_uint8(double v, const Property& p) const {
    if (!(v >= 0 && v <= 255))
      fail("property '" + p.name + "' value " + std::to_string(v) + " is not a colour 0..255");
    return static_cast<uint8_t>(std::lround(v));
  }

  void read_vertices(const Element& e) {
    check_count(e);
    cloud_.voxels.reserve(e.count);
    if (with_rgb_) cloud_.rgb.reserve(e.count);
    for (uint64_t i = 0; i < e.count; ++i) {
      fusion::VoxelRecord v;
      std::array<uint8_t, 3> rgb{0, 0, 0};
      for (const Property& p : e.properties) {
        if (p.is_list) {
          const uint64_t n = read_list_count(p.count_type);
          for (uint64_t k = 0; k < n; ++k) read_scalar(p.type);
          continue;
        }
        const double value = read_scalar(p.type);
        switch (p.field) {
          case Field::kIgnore:
            break;
          case Field::kX:
            v.position_m.x() = to_float(value, p);
            break;
          case Field::kY:
            v.position_m.y() = to_float(value, p);
            break;
          case Field::kZ:
            v.position_m.z() = to_float(value, p);
            break;
          case Field::kTemperature:
            v.temperature_c = to_float(value, p);
            break;
          case Field::kTemperatureStd:
            v.temperature_std_c = to_float(value, p);
            break;
          case Field::kTemperatureMin:
            v.temperature_min_c = to_float(value, p);
            break;
          case Field::kTemperatureMax:
            v.temperature_max_c = to_float(value, p);
            break;
          case Field::kWeightSum:
            v.weight_sum = to_float(value, p);
            break;
          case Field::kObservations:
            v.observations = to_uint32(value, p);
            break;
          case Field::kFirstTime:
            v.first_ns = to_ns(value, p);
            break;
          case Field::kLastTime:
            v.last_ns = to_ns(value, p);
            break;
          case Field::kSession:
            v.session_index = to_uint32(value, p);
            break;
          case Field::kVoxelSize:
            v.voxel_size_m = to_float(value, p);
            break;
          case Field::kRed:
            rgb[0] = to_uint8(value, p);
            break;
          case Field::kGreen:
            rgb[1] = to_uint8(value, p);
            break;
          case Field::kBlue:
            rgb[2] = to_uint8(value, p);
            break;
        }
      }
      cloud_.voxels.push_back(v);
      if (with_rgb_) cloud_.rgb.push_back(rgb);
    }
  }

  std::span<const uint8_t> bytes_;
  const std::string& name_;
  std::size_t pos_ = 0;
  Format format_ = Format::kAscii;
  std::vector<Element> elements_;
  const Element* vertex_ = nullptr;
  bool with_rgb_ = false;
  PlyCloud cloud_;
};

}  // namespace

PlyCloud parse_ply(std::span<const uint8_t> bytes, const std::string& name) {
  return Parser(bytes, name).parse();
}

PlyCloud read_ply_cloud(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size < 0) throw std::runtime_error(path + ": cannot determine the file size");
  std::vector<uint8_t> bytes(static_cast<std::size_t>(size));
  if (!in.read(reinterpret_cast<char*>(bytes.data()), size)) throw std::runtime_error(path + ": read error");
  return parse_ply(bytes, path);
}

std::vector<fusion::VoxelRecord> read_ply(const std::string& path) { return read_ply_cloud(path).voxels; }

}  // namespace thermolio::mapio
