#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/ops/simulate.h"

namespace stria::cli {

int runSimulate(Args& args) {
  ops::SimulateOptions o;
  o.rig = rigOption(args);
  o.out_dir = args.required("--out");
  o.seed = static_cast<uint64_t>(args.integer("--seed", 1));
  o.camera_views = static_cast<int>(args.integer("--views", 20));
  o.noise = !args.flag("--no-noise");
  const bool json = args.flag("--json");
  args.finish();
  const auto r = ops::simulate(o, terminalProgress(json));
  if (json) {
    printJson({{"session", r.session_dir.string()},
               {"camera_views", r.camera_views},
               {"seconds", r.seconds},
               {"rig", o.rig.name},
               {"seed", o.seed}});
  } else {
    std::printf("wrote session %s: %d camera views from rig '%s' (seed %llu) in %.1f s\n",
                r.session_dir.c_str(), r.camera_views, o.rig.name.c_str(),
                static_cast<unsigned long long>(o.seed), r.seconds);
  }
  return 0;
}

}  // namespace stria::cli
