#include "common/config/ConfigSchema.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

namespace thermolio::config {

ConfigError::ConfigError(std::string source, std::string key, std::string message)
    : std::runtime_error(source + ": " + (key.empty() ? std::string() : "key '" + key + "': ") + message),
      source_(std::move(source)),
      key_(std::move(key)),
      reason_(std::move(message)) {}

namespace {
// "a number", "an integer".
std::string a(const std::string& noun) { return (noun.find_first_of("aeiou") == 0 ? "an " : "a ") + noun; }
}  // namespace

struct ConfigSchema::Entry {
  std::string key;
  std::string help;
  bool runtime = false;
  void* field = nullptr;
  std::shared_ptr<const KeyKind> kind;
  unsigned required_parts = 0;  // as KeyDecl's

  std::string allowed_or_any() const {
    const std::string a = kind->allowed();
    return a.empty() ? "any " + kind->type() : a;
  }
  // `where` names the key in messages (its full path when it belongs to an item of a list).
  void require(const std::string& why, const std::string& source, const std::string& where = "") const {
    if (!why.empty()) throw ConfigError(source, where.empty() ? key : where, why);
  }
  // Parses, checks and assigns a YAML value; assigns nothing when it is refused.
  void assign(const YAML::Node& node, const std::string& source, const std::string& where = "") const {
    if (node.IsSequence()) {
      if (!kind->is_list())
        require("expected " + a(kind->type()) + " (" + allowed_or_any() + "), got a list", source, where);
      if (kind->takes_rows() && node.size() > 0 && node[0].IsSequence()) {
        std::vector<std::vector<std::string>> rows;
        std::size_t bad = node.size();
        for (std::size_t r = 0; r < node.size() && bad == node.size(); ++r) {
          const YAML::Node row = node[r];
          if (!row.IsSequence()) bad = r;
          rows.emplace_back();
          for (const auto& item : row) {
            if (!item.IsScalar()) bad = r;
            rows.back().push_back(item.IsScalar() ? item.Scalar() : "");
          }
        }
        const std::string why =
            bad < node.size() ? "expected a list of values" : kind->assign_rows(field, rows, &bad);
        if (bad < node.size())
          require(why, source, (where.empty() ? key : where) + "[" + std::to_string(bad) + "]");
        require(why, source, where);
        return;
      }
      std::vector<std::string> items;
      for (const auto& item : node) {
        if (!item.IsScalar()) require("every list item must be " + a(kind->item_type()), source, where);
        items.push_back(item.Scalar());
      }
      std::size_t bad = items.size();
      const std::string why = kind->assign_list(field, items, &bad);
      if (bad < items.size())
        require(why, source, (where.empty() ? key : where) + "[" + std::to_string(bad) + "]");
      require(why, source, where);
      return;
    }
    if (!node.IsScalar()) {
      if (kind->is_list()) require("expected " + a(kind->type()) + ", e.g. [a, b]", source, where);
      require("expected " + a(kind->type()) + " (" + allowed_or_any() + "), got a " +
                  (node.IsMap() ? "mapping" : "null value"),
              source, where);
    }
    require(kind->assign_scalar(field, node.Scalar()), source, where);
  }
  void assign_text(std::string_view text, const std::string& source) const {
    if (kind->type() == "string") {
      // A bare string needs no YAML parsing (and must not be turned into a number or boolean).
      require(kind->assign_scalar(field, std::string(text)), source);
      return;
    }
    YAML::Node node;
    try {
      node = YAML::Load(std::string(text));
    } catch (const YAML::Exception& e) {
      throw ConfigError(source, key, "value '" + std::string(text) + "' is not valid YAML: " + e.msg);
    }
    assign(node, source);
  }
};

namespace {

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// Refuses every key of the mapping `node` (at `prefix` among the entries' keys) that no entry declares;
// messages name the key below `path`.
// Groups present go to `given`.
void collect_unknown(const YAML::Node& node, const std::string& prefix, const std::set<std::string>& keys,
                     const std::set<std::string>& groups, const std::string& source, const std::string& path,
                     std::map<std::string, std::size_t, std::less<>>& given) {
  std::set<std::string> seen;  // yaml-cpp accepts duplicate keys (first wins): refuse them instead
  for (const auto& item : node) {
    if (!item.first.IsScalar())
      throw ConfigError(source, join(path, prefix), "mapping keys must be plain names");
    const std::string key = join(prefix, item.first.Scalar());
    if (!seen.insert(key).second) throw ConfigError(source, join(path, key), "duplicate key");
    if (keys.count(key)) continue;
    if (groups.count(key)) {
      if (!item.second.IsMap())
        throw ConfigError(source, join(path, key), "expected a mapping (a group of keys)");
      given[join(path, key)] = item.second.size();
      collect_unknown(item.second, key, keys, groups, source, path, given);
      continue;
    }
    std::string known;
    for (const auto& k : keys) {
      if (k.rfind(prefix, 0) == 0) known += (known.empty() ? "" : ", ") + k;
    }
    throw ConfigError(source, join(path, key), "unknown key (known keys here: " + known + ")");
  }
}

// The node at the dotted key below the mapping `map`, if there is one.
std::optional<YAML::Node> find_node(const YAML::Node& map, std::string_view key) {
  if (!map.IsMap()) return std::nullopt;
  const size_t dot = key.find('.');
  const YAML::Node child = map[std::string(key.substr(0, dot))];
  if (!child.IsDefined()) return std::nullopt;
  if (dot == std::string_view::npos) return child;
  return find_node(child, key.substr(dot + 1));
}

// Reads the mapping `root` into the entries, whose keys are relative to it; `path` (the mapping's own key,
// "" at the top) prefixes the keys in messages.
void load_mapping(const YAML::Node& root, const std::vector<ConfigSchema::Entry>& entries,
                  const std::string& source, const std::string& path,
                  std::map<std::string, std::size_t, std::less<>>& given) {
  const YAML::Node map = root.IsNull() ? YAML::Node(YAML::NodeType::Map) : root;
  if (!map.IsMap()) throw ConfigError(source, path, "expected a mapping of keys");
  // Required keys first: a misspelt required key is reported as missing rather than as unknown.
  for (const auto& e : entries) {
    YAML::Node node = map;
    size_t begin = 0;
    for (unsigned part = 0; e.required_parts >> part != 0 && node.IsMap(); ++part) {
      const size_t end = e.key.find('.', begin);
      const YAML::Node child = std::as_const(node)[e.key.substr(begin, end - begin)];
      if (!child.IsDefined()) {
        if (e.required_parts & (1u << part))
          throw ConfigError(source, join(path, e.key.substr(0, end)), "required key is missing");
        break;
      }
      node.reset(child);
      if (end == std::string::npos) break;
      begin = end + 1;
    }
  }
  std::set<std::string> keys, groups;
  for (const auto& e : entries) {
    keys.insert(e.key);
    for (size_t dot = e.key.find('.'); dot != std::string::npos; dot = e.key.find('.', dot + 1)) {
      groups.insert(e.key.substr(0, dot));
    }
  }
  collect_unknown(map, "", keys, groups, source, path, given);

  for (const auto& e : entries) {
    const std::optional<YAML::Node> node = find_node(map, e.key);
    if (!node) continue;
    const std::string where = join(path, e.key);
    given[where] = node->IsScalar() ? 0 : node->size();
    const std::vector<KeyDecl>* item_keys = e.kind->item_keys();
    if (item_keys == nullptr) {
      e.assign(*node, source, where);
      continue;
    }
    // A list of groups: each item read through the item's keys, bound to its place in the list.
    const std::string& name_key = e.kind->keyed_by();
    if (name_key.empty() ? !node->IsSequence() : !node->IsMap())
      throw ConfigError(source, where, "expected " + a(e.kind->type()));
    auto* first = static_cast<unsigned char*>(e.kind->resize(e.field, node->size()));
    std::set<std::string> names;
    std::size_t i = 0;
    for (auto it = node->begin(); it != node->end(); ++it, ++i) {
      unsigned char* item = first + i * e.kind->item_size();
      std::vector<ConfigSchema::Entry> item_entries;
      for (const KeyDecl& k : *item_keys)
        item_entries.push_back({k.name, k.help, k.runtime, item + k.offset, k.kind, k.required_parts});
      if (name_key.empty()) {
        load_mapping(*it, item_entries, source, where + "[" + std::to_string(i) + "]", given);
        continue;
      }
      const std::string name = it->first.Scalar();
      if (!names.insert(name).second) throw ConfigError(source, join(where, name), "duplicate key");
      const auto named = std::find_if(item_entries.begin(), item_entries.end(),
                                      [&](const ConfigSchema::Entry& k) { return k.key == name_key; });
      named->require(named->kind->assign_scalar(named->field, name), source, join(where, name));
      item_entries.erase(named);
      load_mapping(it->second, item_entries, source, join(where, name), given);
    }
  }
}

}  // namespace

ConfigSchema::ConfigSchema() = default;
ConfigSchema::~ConfigSchema() = default;
ConfigSchema::ConfigSchema(ConfigSchema&&) noexcept = default;
ConfigSchema& ConfigSchema::operator=(ConfigSchema&&) noexcept = default;

void ConfigSchema::add_entry(std::string key, void* field, std::string help, bool settable_at_run_time,
                             std::shared_ptr<const KeyKind> kind, unsigned required_parts) {
  if (find(key) != nullptr) throw std::logic_error("configuration key '" + key + "' is bound twice");
  auto e = std::make_unique<Entry>();
  e->key = std::move(key);
  e->help = std::move(help);
  e->runtime = settable_at_run_time;
  e->field = field;
  e->kind = std::move(kind);
  e->required_parts = required_parts;
  entries_.push_back(std::move(e));
}

void ConfigSchema::check(const std::string& source) const {
  for (const auto& e : entries_) e->require(e->kind->refusal(e->field), source);
}

const ConfigSchema::Entry* ConfigSchema::find(std::string_view key) const {
  for (const auto& e : entries_) {
    if (e->key == key) return e.get();
  }
  return nullptr;
}

void ConfigSchema::load_yaml(std::string_view text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source, "", "not valid YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsNull() && !root.IsMap())
    throw ConfigError(source, "", "the top level must be a mapping of keys");
  std::vector<Entry> entries;
  for (const auto& e : entries_) entries.push_back(*e);
  given_.clear();
  load_mapping(root, entries, source, "", given_);  // an empty file: all defaults
}

void ConfigSchema::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, "", "cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  load_yaml(text.str(), path);
}

void ConfigSchema::set(std::string_view key, std::string_view value, bool allow_non_runtime) {
  const std::string source = "set " + std::string(key);
  const Entry* e = find(key);
  if (e == nullptr) {
    if (!allow_non_runtime) {
      std::string runtime_keys;
      for (const auto& entry : entries_) {
        if (entry->runtime) runtime_keys += (runtime_keys.empty() ? "" : ", ") + entry->key;
      }
      throw ConfigError(source, std::string(key),
                        "unknown key (keys settable at run time: " +
                            (runtime_keys.empty() ? std::string("none") : runtime_keys) + ")");
    }
    // A command line may set any key: name those whose last part is the one given, as a misplaced group is
    // the likely mistake, else point at the reference.
    const std::string_view leaf =
        key.substr(key.rfind('.') == std::string_view::npos ? 0 : key.rfind('.') + 1);
    std::string alike;
    for (const auto& entry : entries_) {
      const std::string& k = entry->key;
      if (k.size() >= leaf.size() && k.compare(k.size() - leaf.size(), leaf.size(), leaf) == 0 &&
          (k.size() == leaf.size() || k[k.size() - leaf.size() - 1] == '.')) {
        alike += (alike.empty() ? "" : ", ") + k;
      }
    }
    throw ConfigError(source, std::string(key),
                      alike.empty() ? "unknown key (the program's --print-config-reference lists its keys)"
                                    : "unknown key; did you mean " + alike + "?");
  }
  if (!e->runtime && !allow_non_runtime) {
    throw ConfigError(source, e->key, "cannot be changed while running; edit the config file and restart");
  }
  e->assign_text(value, source);
}

void ConfigSchema::set_assignment(std::string_view assignment, const std::string& option,
                                  const std::string& default_group) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw ConfigError(option + " " + std::string(assignment), "",
                      "expected KEY=VALUE, e.g. " + option + " " +
                          (entries_.empty() ? std::string("key") : entries_.front()->key) + "=...");
  }
  std::string key(assignment.substr(0, eq));
  if (!default_group.empty() && find(key) == nullptr && find(default_group + "." + key) != nullptr) {
    key = default_group + "." + key;
  }
  set(key, assignment.substr(eq + 1), true);
}

std::string ConfigSchema::reference_table() const {
  std::string out = "| key | type | allowed | default | run time | meaning |\n|---|---|---|---|---|---|\n";
  for (const KeyInfo& k : keys()) {
    out += "| `" + k.key + "` | " + k.type + " | " + k.allowed + " | `" + k.value + "` | " +
           (k.runtime ? "yes" : "") + " | " + k.help + " |\n";
  }
  return out;
}

namespace {
// Entries arranged as nested groups, each group at the place of its first key, so that keys of one group
// declared apart still come out under a single mapping.
struct YamlGroup {
  std::string name;
  std::vector<std::pair<std::string, const ConfigSchema::Entry*>> items;  // leaf name -> entry, or group
  std::vector<std::unique_ptr<YamlGroup>> groups;
  std::vector<int> order;  // >= 0: index into items; < 0: -(index into groups) - 1
  YamlGroup& group(const std::string& child) {
    for (auto& g : groups) {
      if (g->name == child) return *g;
    }
    groups.push_back(std::make_unique<YamlGroup>());
    groups.back()->name = child;
    order.push_back(-static_cast<int>(groups.size()));
    return *groups.back();
  }
  void write(std::ostringstream& out, size_t depth) const {
    const std::string indent(2 * depth, ' ');
    for (int o : order) {
      if (o < 0) {
        const YamlGroup& g = *groups[static_cast<size_t>(-o - 1)];
        out << indent << g.name << ":\n";
        g.write(out, depth + 1);
        continue;
      }
      const auto& [leaf, e] = items[static_cast<size_t>(o)];
      out << indent << "# " << e->help;
      const std::string allowed = e->kind->allowed();
      if (!allowed.empty()) out << " [" << allowed << "]";
      if (e->runtime) out << " (settable at run time)";
      out << "\n" << indent << leaf << ": " << e->kind->format(e->field) << "\n";
    }
  }
};
}  // namespace

std::string ConfigSchema::to_yaml() const {
  YamlGroup root;
  for (const auto& e : entries_) {
    YamlGroup* g = &root;
    std::string_view rest = e->key;
    for (size_t dot; (dot = rest.find('.')) != std::string_view::npos; rest.remove_prefix(dot + 1)) {
      g = &g->group(std::string(rest.substr(0, dot)));
    }
    g->items.emplace_back(std::string(rest), e.get());
    g->order.push_back(static_cast<int>(g->items.size()) - 1);
  }
  std::ostringstream out;
  root.write(out, 0);
  return out.str();
}

std::string ConfigSchema::canonical() const {
  std::string out;
  for (const auto& e : entries_) out += e->key + ": " + e->kind->format(e->field) + "\n";
  return out;
}

std::vector<ConfigSchema::KeyInfo> ConfigSchema::keys() const {
  std::vector<KeyInfo> out;
  for (const auto& e : entries_)
    out.push_back(
        {e->key, e->kind->type(), e->kind->allowed(), e->help, e->kind->format(e->field), e->runtime});
  return out;
}

}  // namespace thermolio::config
