// Files shaped as trees (the rig file, scene files): required keys and groups, lists of a fixed length,
// lists of groups and mappings from names to groups, and messages that name the dotted key with its index.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>

#include "common/config/ConfigSchema.hpp"

namespace thermolio::config {
namespace {

using ::testing::HasSubstr;

struct Item {
  std::string name = key(&name, "name", "", "Name", required);
  std::array<double, 3> size_m = key(&size_m, "size_m", {1.0, 1.0, 1.0}, Check<double>{0.0, 10.0}, "Size, m");
  int count = key(&count, "repeat.count", 1, {1, 9}, "Copies");
};

struct Tree {
  std::string version = key(&version, "version", "1", "Format version", required);
  Item single = group(&single, "single", required);
  Item optional = group(&optional, "optional");
  std::vector<Item> items = group_list(&items, "items");
  std::vector<Item> named = group_list(&named, "named", KeyFlags::none, "name");
};

Tree load_tree(const std::string& yaml) {
  Tree tree;
  ConfigSchema schema;
  schema.add_group("", &tree).load_yaml(yaml, "tree.yaml");
  return tree;
}

std::string error_of(const std::string& yaml) {
  try {
    (void)load_tree(yaml);
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.source(), "tree.yaml");
    return e.key() + ": " + e.reason();
  }
  return "(no error)";
}

const std::string kSingle = "version: '1'\nsingle: {name: s}\n";

TEST(Tree, ReadsListsOfGroupsAndNamedGroups) {
  const Tree tree = load_tree(kSingle +
                         "items:\n  - {name: a, size_m: [1, 2, 3]}\n  - {name: b, repeat: {count: 4}}\n"
                         "named:\n  first: {size_m: [4, 5, 6]}\n  second: {}\n");
  EXPECT_EQ(tree.single.name, "s");
  ASSERT_EQ(tree.items.size(), 2u);
  EXPECT_EQ(tree.items[0].size_m, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(tree.items[1].name, "b");
  EXPECT_EQ(tree.items[1].size_m, (std::array<double, 3>{1, 1, 1}));
  EXPECT_EQ(tree.items[1].count, 4);
  ASSERT_EQ(tree.named.size(), 2u);
  EXPECT_EQ(tree.named[0].name, "first");
  EXPECT_EQ(tree.named[0].size_m[2], 6.0);
  EXPECT_EQ(tree.named[1].name, "second");
  EXPECT_EQ(tree.optional.name, "") << "an optional group left out keeps its defaults";
}

TEST(Tree, RequiredKeysAndGroupsMustBeThere) {
  EXPECT_EQ(error_of("single: {name: s}\n"), "version: required key is missing");
  EXPECT_EQ(error_of("version: '1'\n"), "single: required key is missing");
  EXPECT_EQ(error_of("version: '1'\nsingle: {}\n"), "single.name: required key is missing");
  EXPECT_EQ(error_of(kSingle + "optional: {size_m: [1, 1, 1]}\n"), "optional.name: required key is missing");
  EXPECT_EQ(error_of(kSingle + "items: [{name: a}, {size_m: [1, 1, 1]}]\n"),
            "items[1].name: required key is missing");
  // A misspelt required key is reported as missing, before the unknown key.
  EXPECT_EQ(error_of("version: '1'\nsingle: {nmae: s}\n"), "single.name: required key is missing");
}

TEST(Tree, ErrorsNameTheKeyWithTheListIndex) {
  EXPECT_EQ(error_of(kSingle + "items: [{name: a}, {name: b, sise: 2}]\n").substr(0, 22),
            "items[1].sise: unknown");
  EXPECT_EQ(error_of(kSingle + "items: [{name: a, size_m: [1, 2]}]\n"),
            "items[0].size_m: expected a list of 3 numbers, got 2");
  EXPECT_EQ(error_of(kSingle + "items: [{name: a, size_m: [1, x, 2]}]\n"),
            "items[0].size_m[1]: item 'x' is not a number");
  EXPECT_THAT(error_of(kSingle + "items: [{name: a, size_m: [1, 20, 2]}]\n"),
              HasSubstr("items[0].size_m: item '20.0' is not allowed"));
  EXPECT_THAT(error_of(kSingle + "named: {first: {size_m: [1, 1]}}\n"),
              HasSubstr("named.first.size_m: expected"));
  EXPECT_THAT(error_of(kSingle + "named: {first: {name: x}}\n"), HasSubstr("named.first.name: unknown key"));
  EXPECT_THAT(error_of(kSingle + "items: {a: 1}\n"), HasSubstr("items: expected a list of mappings"));
  EXPECT_THAT(error_of(kSingle + "items: [3]\n"), HasSubstr("items[0]: expected a mapping"));
}

TEST(Tree, ListsOfGroupsAreCheckedAndFormatted) {
  Tree tree = load_tree(kSingle + "items: [{name: a}]\n");
  ConfigSchema schema;
  schema.add_group("", &tree);
  EXPECT_THAT(schema.canonical(),
              HasSubstr("items: [{name: \"a\", size_m: [1.0, 1.0, 1.0], repeat.count: 1}]"));
  tree.items[0].count = 10;
  EXPECT_THROW(schema.check("code"), ConfigError);
}

}  // namespace
}  // namespace thermolio::config
