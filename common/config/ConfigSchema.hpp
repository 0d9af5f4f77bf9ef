#pragma once
// A program's configuration as a table of keys bound to the fields of Config objects: every key with its
// type, allowed values, help and whether it may change at run time.
//
// The keys come from their declarations (common/config/Key.hpp): add_group() binds every key a Config type
// declares; add() binds one key declared here (for a program's own few top-level settings). One table drives
// loading (unknown key, wrong type or refused value -> ConfigError naming the key and what is allowed),
// --print-default-config (commented YAML), `set KEY=VALUE` at run time and from command-line overrides, the
// key reference tables, and the canonical text whose hash identifies the configuration in force.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/config/Check.hpp"
#include "common/config/ConfigError.hpp"
#include "common/config/Key.hpp"

namespace thermolio::config {

class ConfigSchema {
 public:
  ConfigSchema();
  ~ConfigSchema();
  ConfigSchema(ConfigSchema&&) noexcept;
  ConfigSchema& operator=(ConfigSchema&&) noexcept;

  // Binds every key Config type C declares to the fields of *config, under `prefix.` (or at the top when
  // prefix is empty). Keys are dotted paths ("dds.domain_id"); they map onto nested YAML mappings. The
  // object must outlive the schema and stay where it is.
  template <class C>
  ConfigSchema& add_group(const std::string& prefix, C* config) {
    auto* base = reinterpret_cast<unsigned char*>(config);
    const unsigned shift = prefix.empty() ? 0 : detail::depth_of(prefix) + 1;
    for (const KeyDecl& k : keys_of<C>()) {
      add_entry(prefix.empty() ? k.name : prefix + "." + k.name, base + k.offset, k.help, k.runtime, k.kind,
                k.required_parts << shift);
    }
    return *this;
  }
  // Binds one key to *field.
  template <class T>
  ConfigSchema& add(std::string key, T* field, Check<T> check, std::string help,
                    KeyFlags flags = KeyFlags::none) {
    const unsigned required_parts = has(flags, required) ? 1u << detail::depth_of(key) : 0u;
    add_entry(std::move(key), field, std::move(help), has(flags, runtime),
              std::make_shared<detail::TypedKind<T>>(std::move(check)), required_parts);
    return *this;
  }
  template <class T>
  ConfigSchema& add(std::string key, T* field, std::string help, KeyFlags flags = KeyFlags::none) {
    return add(std::move(key), field, Check<T>{}, std::move(help), flags);
  }

  // Loads YAML text; keys absent from the text keep their current (default) values, except that a required
  // key (or group) must be there when the mapping it belongs in is. Lists of groups are read item by item,
  // their keys named with the index ("surfaces[2].size_m"). Throws ConfigError(source, key, why) for the
  // first problem: a missing required key, an unknown key, a wrong type or a refused value.
  void load_yaml(std::string_view text, const std::string& source);
  void load_file(const std::string& path);
  // Every key and group the last load read, by its full path ("surfaces[2].size_m"), with the number of
  // items of a list or mapping (0 for a scalar): for rules that depend on which keys a file gives.
  const std::map<std::string, std::size_t, std::less<>>& given() const { return given_; }
  // Sets one key from its textual value, as `set KEY=VALUE` does. Throws ConfigError when the key is
  // unknown, not changeable at run time (unless allow_non_runtime), or the value invalid.
  void set(std::string_view key, std::string_view value, bool allow_non_runtime = false);
  // One command-line override, "KEY=VALUE" (`--set lio.max_iterations=3`), as set(KEY, VALUE, true); keys
  // without a dot are looked for under `default_group` first when one is given ("max_iterations" is
  // "lio.max_iterations" with default_group "lio"). Throws ConfigError naming `option` when the text is not
  // KEY=VALUE, and as set() does.
  void set_assignment(std::string_view assignment, const std::string& option = "--set",
                      const std::string& default_group = "");
  // Checks that every bound field holds a value its key allows (after code changed fields directly);
  // throws ConfigError(source, key, why) for the first that does not.
  void check(const std::string& source) const;

  // Commented YAML of the current values (with help, ranges and units), loadable again.
  std::string to_yaml() const;
  // One "key: value" per line in schema order: stable text for hashing.
  std::string canonical() const;

  struct KeyInfo {
    std::string key;
    std::string type;     // "string", "integer", "number", "boolean", "list of strings", ...
    std::string allowed;  // "0 .. 232", "one of: info, debug", ""
    std::string help;
    std::string value;  // current value as YAML text
    bool runtime;
  };
  std::vector<KeyInfo> keys() const;
  // The keys as a Markdown table (key, type, allowed, default, run time, meaning): a program's
  // --print-config-reference and the README key tables.
  std::string reference_table() const;

  struct Entry;  // one bound key: defined in ConfigSchema.cpp

 private:
  std::vector<std::unique_ptr<Entry>> entries_;
  std::map<std::string, std::size_t, std::less<>> given_;
  void add_entry(std::string key, void* field, std::string help, bool settable_at_run_time,
                 std::shared_ptr<const KeyKind> kind, unsigned required_parts);
  const Entry* find(std::string_view key) const;
};

}  // namespace thermolio::config
