#pragma once
// Expect an exception of a given type whose message contains a given text.
#include <gtest/gtest.h>

#include <string>

namespace stria::test {

// Runs `f`, expecting an exception of type E whose message contains `needle`.
template <typename E, typename F>
void expectThrowWith(F f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one containing \"" << needle << "\"";
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

}  // namespace stria::test
