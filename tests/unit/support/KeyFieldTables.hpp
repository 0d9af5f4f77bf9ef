#pragma once
// Test support for the tests that read a Config struct's fields through a table of their own, written apart
// from the schema's bindings (key -> a function of the struct giving the field). declared_keys(): the keys
// the struct declares (common/config/Key.hpp), named as a program's schema binds them under `prefix`; a table
// checked against them fails as soon as a key is added to the struct and not to the table.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "common/config/ConfigSchema.hpp"

namespace thermolio::test {

template <class Config>
std::set<std::string> declared_keys(const std::string& prefix) {
  Config config;
  config::ConfigSchema schema;
  schema.add_group(prefix, &config);
  std::set<std::string> keys;
  for (const auto& k : schema.keys()) keys.insert(k.key);
  return keys;
}

// A test's table of a Config struct's fields by key (a map from key to anything) against the struct's own
// declarations and the program's schema: exactly the declared keys, each bound in the schema, documented,
// and not changeable at run time.
template <class Config, class Table>
void expect_table_reads_every_declared_key(const Table& table, const std::string& prefix,
                                           const config::ConfigSchema& schema) {
  std::set<std::string> table_keys;
  for (const auto& entry : table) table_keys.insert(entry.first);
  const std::set<std::string> declared = declared_keys<Config>(prefix);
  for (const auto& key : declared)
    EXPECT_TRUE(table_keys.count(key)) << "a declared key the table lacks: " << key;
  for (const auto& key : table_keys) EXPECT_TRUE(declared.count(key)) << "not a declared key: " << key;
  std::map<std::string, config::ConfigSchema::KeyInfo> bound;
  for (const auto& k : schema.keys()) {
    if (table_keys.count(k.key)) bound.emplace(k.key, k);
  }
  for (const auto& key : table_keys) {
    const auto it = bound.find(key);
    if (it == bound.end()) {
      ADD_FAILURE() << "no key for " << key;
      continue;
    }
    EXPECT_GT(it->second.help.size(), 20u) << key;
    EXPECT_FALSE(it->second.runtime) << key;
  }
}

// After one key was set to `text`: its field in `after` differs from `defaults` and every other field of the
// table is as in `defaults`, i.e. the key reached its own field and no other.
template <class Table, class Config>
void expect_only_its_field_changed(const Table& table, const std::string& key, const std::string& text,
                                   const Config& after, const Config& defaults) {
  for (const auto& [other, field] : table) {
    if (other == key) {
      EXPECT_NE(field(after), field(defaults)) << key << " = " << text << " did not reach its field";
    } else {
      EXPECT_EQ(field(after), field(defaults)) << "setting " << key << " changed " << other;
    }
  }
}

}  // namespace thermolio::test
