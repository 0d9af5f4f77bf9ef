#pragma once
// The text of a configuration value of each kind a key may have (numbers, booleans, strings, durations in
// seconds, lists of these) in YAML: written so that it reads back as exactly the same value, and read with
// nothing left over. Enums are text through their Check's names (common/config/Check.hpp).
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

namespace thermolio::config {

template <class T>
struct is_duration : std::false_type {};
template <class Rep, class Period>
struct is_duration<std::chrono::duration<Rep, Period>> : std::true_type {};

template <class T>
struct is_vector : std::false_type {};
template <class U>
struct is_vector<std::vector<U>> : std::true_type {};

// A list of a fixed number of values: std::array<U, N>, or a fixed-size column vector such as Eigen's
// Vector3d (recognised by its members, so that this header needs no Eigen).
template <class T>
struct fixed_list : std::false_type {
  static constexpr std::size_t size = 0;
};
template <class U, std::size_t N>
struct fixed_list<std::array<U, N>> : std::true_type {
  using item = U;
  static constexpr std::size_t size = N;
};
template <class T>
requires(T::ColsAtCompileTime == 1 && T::RowsAtCompileTime > 0) struct fixed_list<T> : std::true_type {
  using item = typename T::Scalar;
  static constexpr std::size_t size = T::RowsAtCompileTime;
};
// A value a file may leave out (no default): std::optional<U>.
template <class T>
struct is_optional : std::false_type {};
template <class U>
struct is_optional<std::optional<U>> : std::true_type {};

template <class T>
inline constexpr bool is_list_v = is_vector<T>::value || fixed_list<T>::value;

// YAML double-quoted scalar with escapes: safe and exact whatever the content (line breaks included).
inline std::string quote_yaml(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char esc[8];
          std::snprintf(esc, sizeof(esc), "\\x%02x", c);
          out += esc;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

// Shortest text that reads back as exactly the same double: the canonical text (and its hash) then tells any
// two different values apart, and --print-default-config round-trips. Always a YAML float ("2.0", not "2").
inline std::string format_double(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  std::string s(buf, ec == std::errc() ? end : buf);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// A value as YAML text (strings quoted).
template <class T>
std::string format_value(const T& v) {
  if constexpr (is_optional<T>::value) {
    return v ? format_value(*v) : "null";
  } else if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (std::is_floating_point_v<T>) {
    return format_double(static_cast<double>(v));
  } else if constexpr (std::is_integral_v<T>) {
    return std::to_string(v);
  } else if constexpr (std::is_same_v<T, std::string>) {
    return quote_yaml(v);
  } else if constexpr (is_duration<T>::value) {
    return format_double(std::chrono::duration<double>(v).count());
  } else if constexpr (is_list_v<T>) {
    std::string s = "[";
    for (size_t i = 0; i < static_cast<size_t>(v.size()); ++i) s += (i ? ", " : "") + format_value(v[i]);
    return s + "]";
  } else {
    static_assert(sizeof(T) == 0, "no text for this type of configuration value");
  }
}

// A value as a message shows it (strings as they are).
template <class T>
std::string format_plain(const T& v) {
  if constexpr (std::is_same_v<T, std::string>) {
    return v;
  } else {
    return format_value(v);
  }
}

// The name of a key's type, for help and messages.
template <class T>
std::string type_name() {
  if constexpr (is_optional<T>::value) {
    return type_name<typename T::value_type>();
  } else if constexpr (std::is_same_v<T, bool>) {
    return "boolean";
  } else if constexpr (std::is_enum_v<T>) {
    return "name";
  } else if constexpr (std::is_integral_v<T>) {
    return "integer";
  } else if constexpr (std::is_floating_point_v<T>) {
    return "number";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "string";
  } else if constexpr (is_duration<T>::value) {
    return "duration in seconds";
  } else if constexpr (is_vector<T>::value) {
    const std::string item = type_name<typename T::value_type>();
    return "list of " + (item == "boolean" ? std::string("booleans") : item + "s");
  } else if constexpr (fixed_list<T>::value) {
    return "list of " + std::to_string(fixed_list<T>::size) + " " +
           type_name<typename fixed_list<T>::item>() + "s";
  } else {
    static_assert(sizeof(T) == 0, "no type name for this type of configuration value");
  }
}

// Reads a scalar value (not an enum, not a list). nullopt when the text is not a value of the type (an
// integer outside the type's limits included); the caller says so, naming the key.
template <class T>
std::optional<T> parse_scalar(std::string_view s) {
  if constexpr (std::is_same_v<T, bool>) {
    if (s == "true") return true;
    if (s == "false") return false;
    return std::nullopt;
  } else if constexpr (std::is_integral_v<T>) {
    T v{};
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
  } else if constexpr (std::is_floating_point_v<T>) {
    T v{};
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  } else if constexpr (std::is_same_v<T, std::string>) {
    return std::string(s);
  } else if constexpr (is_duration<T>::value) {
    const auto seconds = parse_scalar<double>(s);
    if (!seconds || !std::isfinite(*seconds)) return std::nullopt;
    return std::chrono::duration_cast<T>(std::chrono::duration<double>(*seconds));
  } else {
    static_assert(sizeof(T) == 0, "no parser for this type of configuration value");
  }
}

}  // namespace thermolio::config
