#pragma once
// The hand-eye methods Stria offers: one table (methods.h holds each one's solver), one name each.
namespace stria::handeye {

enum class Method { Linear, Shah, Li, Refined };

}  // namespace stria::handeye
