#pragma once
// What one configuration key allows beyond its type: a range for numbers, a list of choices for strings and
// enums, or a rule (a predicate with the text that describes it). A Check<T> is data, declared once with its
// key (common/config/Key.hpp); loading, `set`, the generated help and the range test of a Config built in
// code (config::check_keys) all read it.
//
// Bounds are inclusive, except `positive` (> 0). `or_exactly(v)` admits one value outside the range (0 = off,
// -1 = any): the key's help says what that value means.
#include <cmath>
#include <concepts>
#include <functional>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/config/ValueText.hpp"

namespace thermolio::config {

// A number > 0 (no upper bound): `config::key(&sigma_m, "sigma_m", 0.03, config::positive, "...")`.
struct Positive {};
inline constexpr Positive positive{};
// A number >= 0 (no upper bound).
struct NonNegative {};
inline constexpr NonNegative non_negative{};

template <class T>
class Check {
 public:
  // No constraint beyond the type (integers still within the type's own limits).
  Check() = default;

  // [min, max], inclusive; for arithmetic types other than bool.
  Check(T min, T max) requires((std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) || is_duration<T>::value)
      : min_(min), max_(max) {}

  Check(Positive) requires(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>)
      : min_(T{0}), min_exclusive_(true) {}
  // (0, max]
  Check(Positive, T max) requires(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>)
      : min_(T{0}), max_(max), min_exclusive_(true) {}
  Check(NonNegative) requires(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) : min_(T{0}) {}

  // One of these values; for strings and enums (an enum's names are the YAML text).
  Check(std::initializer_list<std::string> choices) requires std::same_as<T, std::string>
      : choices_(choices.begin(), choices.end()) {}
  Check(std::initializer_list<std::pair<T, const char*>> names) requires std::is_enum_v<T> {
    for (const auto& [value, name] : names) names_.emplace_back(value, name);
  }

  // A rule no range expresses: `rule` says what is allowed, in messages and help.
  Check(std::string rule, std::function<bool(const T&)> valid)
      : rule_(std::move(rule)), valid_(std::move(valid)) {}

  // Admits `value` besides the range (e.g. 0 = off).
  Check or_exactly(T value) && {
    exception_ = value;
    return std::move(*this);
  }

  // "" when `value` is allowed, else why not ("is out of range; allowed 1 .. 64").
  std::string refusal(const T& value) const;
  // What is allowed, for help and messages: "1 .. 64", "0 or 576 .. 65000", "one of: a, b", the rule; "" if
  // anything of the type is.
  std::string allowed() const;

  // Enums: the value of a name and the name of a value.
  std::optional<T> value_named(const std::string& name) const;
  std::string name_of(const T& value) const;

 private:
  std::optional<T> min_, max_, exception_;
  bool min_exclusive_ = false;
  std::vector<std::string> choices_;
  std::vector<std::pair<T, std::string>> names_;
  std::string rule_;
  std::function<bool(const T&)> valid_;
};

// A list (std::vector, or one of a fixed length: common/config/ValueText.hpp's fixed_list): every item
// checked by the item's Check (an empty vector is allowed).
template <class L, class U>
class ListCheck {
 public:
  ListCheck() = default;
  ListCheck(Check<U> item) : item_(std::move(item)) {}  // NOLINT: a list's check is its items' check

  std::string refusal(const L& items) const {
    for (size_t i = 0; i < static_cast<size_t>(items.size()); ++i) {
      const std::string why = item_.refusal(items[i]);
      if (!why.empty()) {
        const std::string allowed = item_.allowed();
        return "item '" + format_plain(items[i]) + "' is not allowed" +
               (allowed.empty() ? "" : "; " + allowed);
      }
    }
    return "";
  }
  std::string allowed() const {
    const std::string a = item_.allowed();
    return a.empty() ? "" : "every item " + a;
  }
  const Check<U>& item() const { return item_; }
  // A list of a fixed length may give only its first n items (the others keep their value): a plane's size
  // [x, y] in a vector [x, y, z].
  ListCheck at_least(std::size_t n) && {
    min_items_ = n;
    return std::move(*this);
  }
  std::size_t min_items() const { return min_items_; }

 private:
  Check<U> item_;
  std::size_t min_items_ = fixed_list<L>::value ? fixed_list<L>::size : 0;
};
template <class U>
class Check<std::vector<U>> : public ListCheck<std::vector<U>, U> {
 public:
  using ListCheck<std::vector<U>, U>::ListCheck;
  Check(ListCheck<std::vector<U>, U> list) : ListCheck<std::vector<U>, U>(std::move(list)) {}  // NOLINT
};
template <class T>
requires fixed_list<T>::value class Check<T> : public ListCheck<T, typename fixed_list<T>::item> {
 public:
  using ListCheck<T, typename fixed_list<T>::item>::ListCheck;
  Check(ListCheck<T, typename fixed_list<T>::item> list)  // NOLINT: at_least() returns the list check
      : ListCheck<T, typename fixed_list<T>::item>(std::move(list)) {}
};

// A value that may be absent: checked as the value when it is there.
template <class U>
class Check<std::optional<U>> {
 public:
  Check() = default;
  Check(Check<U> value) : value_(std::move(value)) {}  // NOLINT: an optional's check is its value's
  Check(U min, U max) : value_(min, max) {}
  Check(Positive p, U max) : value_(p, max) {}
  std::string refusal(const std::optional<U>& v) const { return v ? value_.refusal(*v) : ""; }
  std::string allowed() const { return value_.allowed(); }
  const Check<U>& value() const { return value_; }

 private:
  Check<U> value_;
};

// ---------------------------------------------------------------------------------------------------------

template <class T>
std::string Check<T>::allowed() const {
  if constexpr (std::is_enum_v<T>) {
    std::string s = "one of: ";
    for (size_t i = 0; i < names_.size(); ++i) s += (i ? ", " : "") + names_[i].second;
    return s;
  } else if constexpr (std::is_same_v<T, bool>) {
    return "true or false";
  } else {
    if (!rule_.empty()) return rule_;
    if (!choices_.empty()) {
      std::string s = "one of: ";
      for (size_t i = 0; i < choices_.size(); ++i) s += (i ? ", " : "") + choices_[i];
      return s;
    }
    if constexpr ((std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) || is_duration<T>::value) {
      std::string range;
      if (min_ && max_) {
        range = (min_exclusive_ ? "> " + format_value(*min_) + " and <= " : format_value(*min_) + " .. ") +
                format_value(*max_);
      } else if (min_) {
        range = (min_exclusive_ ? "> " : ">= ") + format_value(*min_);
      }
      if (!range.empty()) return exception_ ? format_value(*exception_) + " or " + range : range;
    }
    return "";
  }
}

template <class T>
std::string Check<T>::refusal(const T& value) const {
  if constexpr (std::is_enum_v<T>) {
    for (const auto& [v, name] : names_) {
      if (v == value) return "";
    }
    return "value " + std::to_string(static_cast<long long>(value)) + " is not allowed; " + allowed();
  } else {
    if (exception_ && value == *exception_) return "";
    if (valid_ && !valid_(value)) return "value '" + format_plain(value) + "' is not allowed; " + rule_;
    if (!choices_.empty()) {
      for (const auto& c : choices_) {
        if constexpr (std::same_as<T, std::string>) {
          if (c == value) return "";
        }
      }
      return "value '" + format_plain(value) + "' is not allowed; " + allowed();
    }
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(value)) return "value " + format_value(value) + " is not a finite number";
    }
    if constexpr ((std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) || is_duration<T>::value) {
      if ((min_ && (value < *min_ || (min_exclusive_ && value == *min_))) || (max_ && value > *max_)) {
        return "value " + format_value(value) + " is out of range; allowed " + allowed();
      }
    }
    return "";
  }
}

template <class T>
std::optional<T> Check<T>::value_named(const std::string& name) const {
  for (const auto& [v, n] : names_) {
    if (n == name) return v;
  }
  return std::nullopt;
}

template <class T>
std::string Check<T>::name_of(const T& value) const {
  for (const auto& [v, n] : names_) {
    if (v == value) return n;
  }
  return std::to_string(static_cast<long long>(value));
}

}  // namespace thermolio::config
