// The one-statement key declarations (common/config/Key.hpp): what keys_of<T>() records, nested groups,
// the kinds beyond the test widget's (enums, durations, unsigned and narrow integers, lists of numbers with
// item checks, a value admitted outside a range), check_keys() on a Config built in code, and the
// declaration mistakes that are refused when the keys are recorded.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/config/ConfigSchema.hpp"
#include "common/config/KeyHelp.hpp"
#include "tests/unit/common/config/TestSchema.hpp"

namespace thermolio::config {
namespace {

using ::testing::HasSubstr;

enum class Mode { off, fast, precise };

struct Inner {
  uint16_t port = key(&port, "port", 56000, {1024, 65535}, "UDP port");
};

struct KindsConfig {
  Mode mode = key(&mode, "mode", Mode::fast,
                  {{Mode::off, "off"}, {Mode::fast, "fast"}, {Mode::precise, "precise"}}, "How hard to try");
  std::chrono::nanoseconds timeout =
      key(&timeout, "timeout_s", std::chrono::milliseconds(250),
          {std::chrono::nanoseconds(0), std::chrono::seconds(60)}, "Timeout, s");
  int packet_size_bytes = key(&packet_size_bytes, "packet_size_bytes", 0, Check<int>{576, 9000}.or_exactly(0),
                              "GVSP packet size; 0: the camera's");
  std::size_t max_voxels = key(&max_voxels, "max_voxels", 1000, {1, 1'000'000}, "Voxel bound");
  std::vector<double> weights =
      key(&weights, "weights", {0.5, 1.0}, Check<double>{0.0, 1.0}, "Weights, 0..1");
  double not_a_key = 3.0;  // a plain field: no key
  Inner inner = group(&inner, "inner");
  int trailing = key(&trailing, "trailing", 7, {0, 9}, "A key after a group");
};

TEST(Key, RecordsEveryDeclaredKeyInOrderWithItsFieldOffset) {
  const auto& keys = keys_of<KindsConfig>();
  ASSERT_EQ(keys.size(), 7u);
  const char* names[] = {"mode",    "timeout_s",  "packet_size_bytes", "max_voxels",
                         "weights", "inner.port", "trailing"};
  const std::size_t offsets[] = {offsetof(KindsConfig, mode),
                                 offsetof(KindsConfig, timeout),
                                 offsetof(KindsConfig, packet_size_bytes),
                                 offsetof(KindsConfig, max_voxels),
                                 offsetof(KindsConfig, weights),
                                 offsetof(KindsConfig, inner) + offsetof(Inner, port),
                                 offsetof(KindsConfig, trailing)};
  for (size_t i = 0; i < keys.size(); ++i) {
    EXPECT_EQ(keys[i].name, names[i]);
    EXPECT_EQ(keys[i].offset, offsets[i]) << names[i];
  }
  // The test widget: two nested groups and a key after them.
  const auto& widget = keys_of<testing::WidgetConfig>();
  ASSERT_EQ(widget.size(), 10u);
  EXPECT_EQ(widget[8].name, "limits.inner.depth_m");
  EXPECT_EQ(widget[9].name, "limits.speed_m_s");
  EXPECT_EQ(widget[8].offset, offsetof(testing::WidgetConfig, limits) + offsetof(testing::Limits, inner));
}

TEST(Key, ADeclaredKeyIsAPlainFieldWithItsDefault) {
  const KindsConfig c;
  EXPECT_EQ(c.mode, Mode::fast);
  EXPECT_EQ(c.timeout, std::chrono::milliseconds(250));
  EXPECT_EQ(c.inner.port, 56000);
  EXPECT_EQ(c.weights, (std::vector<double>{0.5, 1.0}));
  KindsConfig copy = c;
  copy.inner.port = 1234;
  EXPECT_EQ(c.inner.port, 56000);  // a copy is a copy
}

TEST(Key, LoadsEveryKindThroughTheSchema) {
  KindsConfig c;
  ConfigSchema s;
  s.add_group("k", &c);
  s.load_yaml(
      "k:\n  mode: precise\n  timeout_s: 1.5\n  packet_size_bytes: 1400\n  max_voxels: 20\n  weights: [0, "
      "0.25]\n"
      "  inner: {port: 2000}\n  trailing: 9\n",
      "kinds.yaml");
  EXPECT_EQ(c.mode, Mode::precise);
  EXPECT_EQ(c.timeout, std::chrono::milliseconds(1500));
  EXPECT_EQ(c.packet_size_bytes, 1400);
  EXPECT_EQ(c.max_voxels, 20u);
  EXPECT_EQ(c.weights, (std::vector<double>{0.0, 0.25}));
  EXPECT_EQ(c.inner.port, 2000);
  EXPECT_EQ(c.trailing, 9);
  EXPECT_THAT(s.canonical(), HasSubstr("k.mode: precise\nk.timeout_s: 1.5\n"));
  // The value admitted outside the range.
  s.set("k.packet_size_bytes", "0", true);
  EXPECT_EQ(c.packet_size_bytes, 0);
}

std::string refusal(const std::string& yaml) {
  KindsConfig c;
  const KindsConfig before = c;
  ConfigSchema s;
  s.add_group("k", &c);
  try {
    s.load_yaml(yaml, "kinds.yaml");
  } catch (const ConfigError& e) {
    EXPECT_EQ(c.inner.port, before.inner.port);
    return e.what();
  }
  return "";
}

TEST(Key, RefusesWhatEachKindDoesNotAllowNamingKeyAndAllowedValues) {
  EXPECT_THAT(refusal("k: {mode: turbo}\n"),
              HasSubstr("key 'k.mode': value 'turbo' is not a name; allowed one of: off, fast, precise"));
  EXPECT_THAT(refusal("k: {timeout_s: 61}\n"),
              HasSubstr("key 'k.timeout_s': value 61.0 is out of range; allowed 0.0 .. 60.0"));
  EXPECT_THAT(refusal("k: {timeout_s: soon}\n"), HasSubstr("not a duration in seconds"));
  EXPECT_THAT(refusal("k: {packet_size_bytes: 100}\n"), HasSubstr("allowed 0 or 576 .. 9000"));
  EXPECT_THAT(refusal("k: {max_voxels: -1}\n"),
              HasSubstr("key 'k.max_voxels': value -1 is out of range; allowed 1 .. 1000000"));
  EXPECT_THAT(refusal("k: {max_voxels: 1.5}\n"),
              HasSubstr("key 'k.max_voxels': value '1.5' is not an integer"));
  EXPECT_THAT(refusal("k: {max_voxels: 99999999999999999999999}\n"),
              HasSubstr("is out of range; allowed 1 .. 1000000"));
  EXPECT_THAT(refusal("k: {weights: [0.5, 2]}\n"),
              HasSubstr("key 'k.weights': item '2.0' is not allowed; 0.0 .. 1.0"));
  EXPECT_THAT(refusal("k: {weights: [x]}\n"), HasSubstr("item 'x' is not a number"));
  EXPECT_THAT(refusal("k: {weights: 0.5}\n"), HasSubstr("expected a list of numbers"));
  EXPECT_THAT(refusal("k: {inner: {port: 70000}}\n"),
              HasSubstr("key 'k.inner.port': value 70000 is out of range; allowed 1024 .. 65535"));
  EXPECT_THAT(refusal("k: {inner: {port: 80}}\n"),
              HasSubstr("key 'k.inner.port': value 80 is out of range; allowed 1024 .. 65535"));
  EXPECT_THAT(refusal("k: {trailing: [1]}\n"),
              HasSubstr("key 'k.trailing': expected an integer (0 .. 9), got a list"));
}

TEST(Key, ValidateKeysRefusesAConfigBuiltInCodeWithAValueItsKeyDoesNotAllow) {
  KindsConfig c;
  EXPECT_NO_THROW(validate_keys(c, "k"));
  c.inner.port = 80;
  try {
    validate_keys(c, "k");
    FAIL() << "port 80 accepted";
  } catch (const KeyRefused& e) {
    EXPECT_EQ(e.key(), "k.inner.port");
    EXPECT_EQ(e.reason(), "value 80 is out of range; allowed 1024 .. 65535");
    EXPECT_STREQ(e.what(), "k.inner.port: value 80 is out of range; allowed 1024 .. 65535");
  }
  c = KindsConfig{};
  c.weights = {0.1, -1.0};
  EXPECT_THROW(validate_keys(c, ""), std::invalid_argument);
}

struct Bounds {
  double sigma_m = key(&sigma_m, "sigma_m", 0.03, positive, "Noise, m");
  double window_s = key(&window_s, "window_s", 0.1, {positive, 1.0}, "Window, s");
  double leaf_m = key(&leaf_m, "leaf_m", 0.0, non_negative, "Leaf, m; 0: off");
};

TEST(Key, PositiveAndNonNegativeBoundsExcludeAndIncludeZero) {
  Bounds b;
  ConfigSchema s;
  s.add_group("", &b);
  EXPECT_THROW(s.set("sigma_m", "0", true), ConfigError);
  EXPECT_NO_THROW(s.set("sigma_m", "1e-300", true));
  EXPECT_NO_THROW(s.set("sigma_m", "1e300", true));
  EXPECT_THROW(s.set("window_s", "0", true), ConfigError);
  EXPECT_THROW(s.set("window_s", "1.0001", true), ConfigError);
  EXPECT_NO_THROW(s.set("window_s", "1", true));
  EXPECT_NO_THROW(s.set("leaf_m", "0", true));
  EXPECT_THROW(s.set("leaf_m", "-1e-9", true), ConfigError);
  const auto keys = s.keys();
  EXPECT_EQ(keys[0].allowed, "> 0.0");
  EXPECT_EQ(keys[1].allowed, "> 0.0 and <= 1.0");
  EXPECT_EQ(keys[2].allowed, ">= 0.0");
}

struct DefaultOutOfRange {
  int n = key(&n, "n", 20, {0, 10}, "n");
};
struct Repeated {
  Inner a;  // no group: its key lands at the top, twice
  Inner b;
};

TEST(Key, DeclarationMistakesAreRefusedWhenTheKeysAreRecorded) {
  try {
    keys_of<DefaultOutOfRange>();
    FAIL() << "a default out of its own range was recorded";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("'n': the default value 20 is out of range"));
  }
  try {
    keys_of<Repeated>();
    FAIL() << "two keys of one name were recorded";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("'port' is declared twice"));
  }
}

// A Config holding another Config as wiring: the member's own keys are not the holder's.
struct Holder {
  int level = key(&level, "level", 2, {0, 9}, "A key of the holder");
  Inner wired = unbound<Inner>();  // its "port" key is not the holder's
  Inner grouped = group(&grouped, "grouped");
  Inner plain;  // a mistake: its key lands unprefixed among the holder's
};

TEST(Key, AnUnboundMemberKeepsItsDefaultsButNotItsKeys) {
  const auto& keys = keys_of<Holder>();
  ASSERT_EQ(keys.size(), 3u);
  EXPECT_EQ(keys[0].name, "level");
  EXPECT_EQ(keys[1].name, "grouped.port");
  EXPECT_EQ(keys[2].name, "port");  // from `plain`
  EXPECT_EQ(keys[2].offset, offsetof(Holder, plain) + offsetof(Inner, port));
  EXPECT_EQ(Holder{}.wired.port, 56000);  // its default all the same
  // (grouped.port, declared after the unbound member, is recorded: the recorder is back after it.)
  Holder h;
  h.wired.port = 1;  // outside any key's range: not checked, not the holder's
  EXPECT_NO_THROW(validate_keys(h, "holder"));
}

TEST(Key, ASchemaCheckFindsAFieldChangedInCodeAfterBinding) {
  KindsConfig c;
  ConfigSchema s;
  s.add_group("k", &c);
  EXPECT_NO_THROW(s.check("after"));
  c.mode = static_cast<Mode>(7);
  EXPECT_THROW(s.check("after"), ConfigError);
}

TEST(Key, OneKeyBoundTwiceIsADeclarationError) {
  KindsConfig c;
  ConfigSchema s;
  s.add_group("k", &c);
  EXPECT_THROW(s.add_group("k", &c), std::logic_error);
}

struct HelpConfig {
  int level = key(&level, "level", 3, {0, 10}, "How loud");
  std::string label = key(&label, "label", "x", "Free text");
  Inner inner = group(&inner, "inner");
};

TEST(Key, HelpLinesNameEachKeyWithWhatItAllowsAndItsHelp) {
  EXPECT_EQ(key_help_lines(keys_of<HelpConfig>()),
            "\n  level (0 .. 10): How loud"
            "\n  label: Free text"
            "\n  inner.port (1024 .. 65535): UDP port");
  EXPECT_EQ(key_help_lines(keys_of<HelpConfig>(), "curves."),
            "\n  curves.level (0 .. 10): How loud"
            "\n  curves.label: Free text"
            "\n  curves.inner.port (1024 .. 65535): UDP port");
  EXPECT_EQ(key_help_lines({}), "");
}

}  // namespace
}  // namespace thermolio::config
