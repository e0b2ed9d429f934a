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
  o.galvo_poses = static_cast<int>(args.integer("--galvo-poses", 4));
  o.galvo_voltages = static_cast<int>(args.integer("--galvo-voltages", 11));
  o.handeye_poses = static_cast<int>(args.integer("--handeye-poses", 20));
  o.scan_steps = static_cast<int>(args.integer("--scan-steps", 400));
  o.noise = !args.flag("--no-noise");
  const bool json = args.flag("--json");
  args.finish();
  checkUsage(o);
  const auto r = ops::simulate(o, terminalProgress(json));
  if (json) {
    printJson({{"session", r.session_dir.string()},
               {"camera_views", r.camera_views},
               {"galvo_images", r.galvo_images},
               {"handeye_poses", r.handeye_poses},
               {"scan_frames", r.scan_frames},
               {"galvo_voltage_range", {r.galvo_from_volts, r.galvo_to_volts}},
               {"galvo_uncovered", r.galvo_uncovered},
               {"laser_images", r.laser_images},
               {"plates", r.plates},
               {"fixed_laser", !o.rig.has_galvo},
               {"seconds", r.seconds},
               {"rig", o.rig.name},
               {"seed", o.seed}});
  } else if (!o.rig.has_galvo) {
    std::printf(
        "wrote session %s from rig '%s' (seed %llu, a fixed line laser) in %.1f s:\n  %d camera "
        "views, %d laser images (%d board poses, laser off and on), %d hand-eye poses, %d "
        "plates under the line (scan/plate_NNN)\n",
        r.session_dir.c_str(), o.rig.name.c_str(), static_cast<unsigned long long>(o.seed),
        r.seconds, r.camera_views, r.laser_images, o.galvo_poses, r.handeye_poses, r.plates);
  } else {
    std::printf(
        "wrote session %s from rig '%s' (seed %llu) in %.1f s:\n  %d camera views, %d galvo "
        "images (%d board poses x %d voltages + laser-off), %d hand-eye poses, %d scan frames\n",
        r.session_dir.c_str(), o.rig.name.c_str(), static_cast<unsigned long long>(o.seed),
        r.seconds, r.camera_views, r.galvo_images, o.galvo_poses, o.galvo_voltages, r.handeye_poses,
        r.scan_frames);
    if (r.galvo_images > 0)
      std::printf("  galvo voltages over %+.3f to %+.3f V%s%s\n", r.galvo_from_volts,
                  r.galvo_to_volts,
                  r.galvo_uncovered.empty() ? "" : "; fewer than two boards' patterns at ",
                  r.galvo_uncovered.c_str());
  }
  return 0;
}

}  // namespace stria::cli
