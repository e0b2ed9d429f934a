#include "app/cli/common.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace stria::cli {

sim::Rig rigOption(Args& args) {
  const auto path = args.value("--rig");
  return path ? sim::loadRig(*path) : sim::builtinPaperRig();
}

Progress terminalProgress(bool quiet) {
  if (quiet || !isatty(STDERR_FILENO)) return {};
  return [](double fraction, std::string_view what) {
    std::fprintf(stderr, "\r\033[K[%3.0f%%] %.*s", fraction * 100, static_cast<int>(what.size()),
                 what.data());
    if (fraction >= 1.0) std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    return true;
  };
}

nlohmann::json cameraJson(const CameraModel& m) {
  return {{"width", m.width},
          {"height", m.height},
          {"fx", m.fx},
          {"fy", m.fy},
          {"cx", m.cx},
          {"cy", m.cy},
          {"dist", {m.dist.k1, m.dist.k2, m.dist.p1, m.dist.p2, m.dist.k3}}};
}

void printJson(const nlohmann::json& j) { std::cout << j.dump(2) << std::endl; }

}  // namespace stria::cli
