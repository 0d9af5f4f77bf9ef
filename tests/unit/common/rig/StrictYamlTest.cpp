#include <gtest/gtest.h>

#include "common/rig/StrictYaml.hpp"

namespace thermolio::rig {
namespace {

TEST(StrictYaml, ReadsTypedValuesAndRejectsUnreadKeys) {
  const StrictMap root(parse_yaml_text("a: 1.5\nb: [1, 2, 3]\nc: {d: hello}\ne: [{f: 1}, {f: 2}]\n", "t"),
                       "t");
  EXPECT_DOUBLE_EQ(root.number("a"), 1.5);
  EXPECT_EQ(root.numbers("b", 3), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(root.map("c").string("d"), "hello");
  const auto list = root.map_list("e");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].integer("f"), 1);
  EXPECT_EQ(list[1].integer("f"), 2);
  EXPECT_NO_THROW(root.finish());
  EXPECT_EQ(root.number_or("absent", 7.0), 7.0);
}

TEST(StrictYaml, UnknownNestedKeyIsNamedWithItsPath) {
  const StrictMap root(parse_yaml_text("c: {d: 1, x: 2}\ne: [{f: 1}, {f: 2, g: 3}]\n", "file.yaml"),
                       "file.yaml");
  root.map("c").number("d");
  for (const auto& m : root.map_list("e")) m.number("f");
  try {
    root.finish();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "c.x");
    EXPECT_NE(std::string(e.what()).find("allowed here: d"), std::string::npos) << e.what();
  }
  const StrictMap root2(parse_yaml_text("e: [{f: 1}, {f: 2, g: 3}]\n", "file.yaml"), "file.yaml");
  for (const auto& m : root2.map_list("e")) m.number("f");
  try {
    root2.finish();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "e[1].g");
  }
}

TEST(StrictYaml, WrongTypesAreErrors) {
  const StrictMap root(parse_yaml_text("a: yes\nb: .inf\nc: [1, x]\nd: 3\n", "t"), "t");
  EXPECT_THROW(root.number("a"), ConfigError);
  EXPECT_THROW(root.number("b"), ConfigError);
  EXPECT_THROW(root.numbers("c"), ConfigError);
  EXPECT_THROW(root.numbers_any_of("d", {2, 3}), ConfigError);
  EXPECT_THROW(root.map("d"), ConfigError);
  EXPECT_THROW(root.number("missing"), ConfigError);
  EXPECT_TRUE(root.boolean("a"));
}

}  // namespace
}  // namespace thermolio::rig
