#pragma once
// Test support: the project's errors name the input and what was wrong (shared/STYLE.md). expect_throw_naming
// runs `call` and expects it to throw an Exception (std::invalid_argument unless said) whose what() names
// `name`: a field, a key, a pixel.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace thermolio::test {

template <class Exception = std::invalid_argument, class Call>
void expect_throw_naming(Call&& call, const std::string& name) {
  try {
    call();
    ADD_FAILURE() << "no exception naming " << name;
  } catch (const Exception& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

}  // namespace thermolio::test
