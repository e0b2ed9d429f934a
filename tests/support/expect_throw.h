#pragma once
// Expect an exception of a given type whose message contains a given text.
#include <gtest/gtest.h>

#include <exception>
#include <functional>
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

// The message of whatever `f` throws; "(no error)" when it does not throw.
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace stria::test
