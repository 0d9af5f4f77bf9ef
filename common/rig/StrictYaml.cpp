#include "common/rig/StrictYaml.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace thermolio::rig {

YAML::Node parse_yaml_text(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source, "",
                      "not valid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
}

YAML::Node parse_yaml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot open the file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path, "", "read error");
  return parse_yaml_text(text.str(), path);
}

struct StrictMap::State {
  YAML::Node node;
  std::string source;
  std::string path;
  std::set<std::string> read;
  std::vector<std::shared_ptr<State>> children;
};

namespace {

std::string kind_of(const YAML::Node& node) {
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a list";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  return "a null value";
}

}  // namespace

StrictMap::StrictMap(YAML::Node node, std::string source, std::string path, bool allow_null)
    : state_(std::make_shared<State>()) {
  state_->source = std::move(source);
  state_->path = std::move(path);
  if (node.IsNull() && allow_null) node = YAML::Node(YAML::NodeType::Map);
  if (!node.IsMap()) {
    throw ConfigError(state_->source, state_->path, "expected a mapping, got " + kind_of(node));
  }
  state_->node = node;
}

const std::string& StrictMap::source() const { return state_->source; }

std::string StrictMap::key_path(const std::string& key) const {
  return state_->path.empty() ? key : state_->path + "." + key;
}

void StrictMap::fail(const std::string& key, const std::string& why) const {
  throw ConfigError(state_->source, key_path(key), why);
}

bool StrictMap::has(const std::string& key) const {
  const YAML::Node n = state_->node[key];
  return n.IsDefined() && !n.IsNull();
}

YAML::Node StrictMap::required(const std::string& key) const {
  state_->read.insert(key);
  const YAML::Node n = state_->node[key];
  if (!n.IsDefined() || n.IsNull()) fail(key, "missing (required)");
  return n;
}

YAML::Node StrictMap::raw(const std::string& key) const {
  state_->read.insert(key);
  return state_->node[key];
}

static double to_number(const StrictMap& m, const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) m.fail(key, "expected a number, got " + kind_of(n));
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    m.fail(key, "expected a number, got " + kind_of(n));
  }
  if (!std::isfinite(v)) m.fail(key, "expected a finite number, got " + kind_of(n));
  return v;
}

double StrictMap::number(const std::string& key) const { return to_number(*this, key, required(key)); }

int64_t StrictMap::integer(const std::string& key) const {
  const YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, "expected an integer, got " + kind_of(n));
  try {
    return n.as<int64_t>();
  } catch (const YAML::Exception&) {
    fail(key, "expected an integer, got " + kind_of(n));
  }
}

std::string StrictMap::string(const std::string& key) const {
  const YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, "expected a string, got " + kind_of(n));
  return n.Scalar();
}

bool StrictMap::boolean(const std::string& key) const {
  const YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, "expected true or false, got " + kind_of(n));
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false, got " + kind_of(n));
  }
}

std::vector<double> StrictMap::numbers(const std::string& key, std::size_t count) const {
  const YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers, got " + kind_of(n));
  if (count != 0 && n.size() != count) {
    fail(key, "expected a list of " + std::to_string(count) + " numbers, got " + std::to_string(n.size()));
  }
  if (n.size() == 0) fail(key, "expected a non-empty list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(to_number(*this, key + "[" + std::to_string(i) + "]", n[i]));
  return out;
}

std::vector<double> StrictMap::numbers_any_of(const std::string& key,
                                              std::vector<std::size_t> allowed_counts) const {
  std::vector<double> v = numbers(key);
  for (std::size_t c : allowed_counts) {
    if (v.size() == c) return v;
  }
  std::string allowed;
  for (std::size_t i = 0; i < allowed_counts.size(); ++i) {
    allowed += (i ? " or " : "") + std::to_string(allowed_counts[i]);
  }
  fail(key, "expected a list of " + allowed + " numbers, got " + std::to_string(v.size()));
}

std::optional<double> StrictMap::optional_number(const std::string& key) const {
  state_->read.insert(key);
  if (!has(key)) return std::nullopt;
  return number(key);
}

std::optional<std::string> StrictMap::optional_string(const std::string& key) const {
  state_->read.insert(key);
  if (!has(key)) return std::nullopt;
  return string(key);
}

double StrictMap::number_or(const std::string& key, double fallback) const {
  return optional_number(key).value_or(fallback);
}

std::string StrictMap::string_or(const std::string& key, const std::string& fallback) const {
  return optional_string(key).value_or(fallback);
}

StrictMap StrictMap::map(const std::string& key) const {
  StrictMap child(required(key), state_->source, key_path(key));
  state_->children.push_back(child.state_);
  return child;
}

std::vector<StrictMap> StrictMap::map_list(const std::string& key) const {
  const YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, "expected a list of mappings, got " + kind_of(n));
  std::vector<StrictMap> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    StrictMap child(n[i], state_->source, key_path(key) + "[" + std::to_string(i) + "]");
    state_->children.push_back(child.state_);
    out.push_back(child);
  }
  return out;
}

void StrictMap::finish() const {
  std::vector<std::string> known(state_->read.begin(), state_->read.end());
  for (const auto& item : state_->node) {
    const std::string key = item.first.Scalar();
    if (state_->read.count(key) == 0) {
      std::string allowed;
      for (std::size_t i = 0; i < known.size(); ++i) allowed += (i ? ", " : "") + known[i];
      fail(key, "unknown key" + (allowed.empty() ? std::string() : "; allowed here: " + allowed));
    }
  }
  for (const auto& child : state_->children) {
    StrictMap m(*this);
    m.state_ = child;
    m.finish();
  }
}

}  // namespace thermolio::rig
