#include "tests/bench/fusion_accuracy/VoxelPly.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace thermolio::bench {
namespace {

struct Property {
  std::string name;
  std::string type;
  std::size_t offset = 0;
  std::size_t size = 0;
};

std::size_t type_size(const std::string& type, const std::string& path) {
  static const std::map<std::string, std::size_t> sizes = {
      {"char", 1},  {"uchar", 1},  {"int8", 1},   {"uint8", 1},   {"short", 2},   {"ushort", 2},
      {"int16", 2}, {"uint16", 2}, {"int", 4},    {"uint", 4},    {"int32", 4},   {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  if (it == sizes.end()) throw std::runtime_error(path + ": unknown PLY property type '" + type + "'");
  return it->second;
}

// One value of any scalar type as a double (doubles keep UTC seconds to ~0.2 us).
double read_value(const char* p, const std::string& type) {
  auto get = [p]<typename T>(T) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return double(v);
  };
  if (type == "char" || type == "int8") return get(int8_t{});
  if (type == "uchar" || type == "uint8") return get(uint8_t{});
  if (type == "short" || type == "int16") return get(int16_t{});
  if (type == "ushort" || type == "uint16") return get(uint16_t{});
  if (type == "int" || type == "int32") return get(int32_t{});
  if (type == "uint" || type == "uint32") return get(uint32_t{});
  if (type == "float" || type == "float32") return get(float{});
  return get(double{});
}

}  // namespace

std::vector<fusion::VoxelRecord> read_voxel_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string line;
  std::getline(in, line);
  if (line != "ply") throw std::runtime_error(path + ": not a PLY file (first line '" + line + "')");
  std::string current_element;
  std::size_t vertex_count = 0;
  bool vertex_seen = false;
  std::vector<Property> vertex_props;
  std::size_t stride = 0;
  // Elements before the vertex element would have to be skipped; the contract has vertex first.
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream s(line);
    std::string word;
    s >> word;
    if (word == "format") {
      std::string format;
      s >> format;
      if (format != "binary_little_endian")
        throw std::runtime_error(path + ": PLY format '" + format + "' (only binary_little_endian is read)");
    } else if (word == "element") {
      std::size_t count = 0;
      s >> current_element >> count;
      if (current_element == "vertex") {
        if (vertex_seen) throw std::runtime_error(path + ": two vertex elements");
        vertex_seen = true;
        vertex_count = count;
      } else if (!vertex_seen && count > 0) {
        throw std::runtime_error(path + ": element '" + current_element + "' before the vertices");
      }
    } else if (word == "property" && current_element == "vertex") {
      Property p;
      s >> p.type;
      if (p.type == "list") throw std::runtime_error(path + ": list property in the vertex element");
      s >> p.name;
      p.size = type_size(p.type, path);
      p.offset = stride;
      stride += p.size;
      vertex_props.push_back(p);
    } else if (word == "end_header") {
      break;
    }
  }
  if (!vertex_seen) throw std::runtime_error(path + ": no vertex element");
  auto find = [&](const std::string& name) -> const Property* {
    for (const Property& p : vertex_props)
      if (p.name == name) return &p;
    return nullptr;
  };
  const Property* x = find("x");
  const Property* y = find("y");
  const Property* z = find("z");
  const Property* t = find("temperature");
  if (!x || !y || !z || !t) throw std::runtime_error(path + ": vertex needs properties x, y, z and temperature");
  const Property* t_std = find("temperature_std");
  const Property* t_min = find("temperature_min");
  const Property* t_max = find("temperature_max");
  const Property* obs = find("observations");
  const Property* first = find("first_time");
  const Property* last = find("last_time");
  const Property* session = find("session");
  const Property* size = find("voxel_size");
  const Property* weight = find("weight_sum");

  std::vector<char> data(vertex_count * stride);
  in.read(data.data(), std::streamsize(data.size()));
  if (std::size_t(in.gcount()) != data.size())
    throw std::runtime_error(path + ": truncated: " + std::to_string(vertex_count) + " vertices of " +
                             std::to_string(stride) + " bytes announced, " + std::to_string(in.gcount()) +
                             " bytes of data");
  std::vector<fusion::VoxelRecord> out(vertex_count);
  auto value = [](const char* row, const Property* p, double fallback) {
    return p ? read_value(row + p->offset, p->type) : fallback;
  };
  auto to_ns = [](double seconds) { return std::isfinite(seconds) ? int64_t(std::llround(seconds * 1e9)) : int64_t(0); };
  for (std::size_t i = 0; i < vertex_count; ++i) {
    const char* row = data.data() + i * stride;
    fusion::VoxelRecord& v = out[i];
    v.position_m = {float(value(row, x, 0)), float(value(row, y, 0)), float(value(row, z, 0))};
    v.temperature_c = float(value(row, t, 0));
    v.temperature_std_c = float(value(row, t_std, 0));
    v.temperature_min_c = float(value(row, t_min, v.temperature_c));
    v.temperature_max_c = float(value(row, t_max, v.temperature_c));
    v.weight_sum = float(value(row, weight, 0));
    v.observations = uint32_t(value(row, obs, 0));
    v.first_ns = to_ns(value(row, first, 0));
    v.last_ns = to_ns(value(row, last, 0));
    v.session_index = uint32_t(value(row, session, 0));
    v.voxel_size_m = float(value(row, size, 0));
  }
  return out;
}

}  // namespace thermolio::bench
