#pragma once
#include <cstdint>
#include <initializer_list>
#include <string_view>

#include "common/livox/ByteOrder.hpp"

namespace thermolio::livox::test {

inline Bytes bytes_of(std::initializer_list<int> values) {
  Bytes out;
  for (int v : values) out.push_back(static_cast<std::byte>(v));
  return out;
}

inline Bytes bytes_of(std::string_view text) {
  Bytes out;
  for (char c : text) out.push_back(static_cast<std::byte>(c));
  return out;
}

}  // namespace thermolio::livox::test
