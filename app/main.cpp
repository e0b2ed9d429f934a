#include <cstdio>

#include "stria/version.h"

int main() {
  std::printf("stria %s\n", stria::kVersion);
  return 0;
}
