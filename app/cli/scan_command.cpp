#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/ops/bench_scan.h"
#include "core/ops/scan.h"

namespace stria::cli {

StripeOptions stripeOptions(Args& args);  // stripe_command.cpp

int runScan(Args& args) {
  ops::ScanOptions o;
  o.calib = args.required("--calib");
  o.session = args.required("--session");
  o.out = args.required("--out");
  if (auto name = args.value("--scan")) o.scan_name = *name;
  if (auto f = args.value("--frame")) o.frame = *f;
  o.stripe = stripeOptions(args);
  const bool json = args.flag("--json");
  args.finish();
  checkUsage(o);
  const auto r = ops::scanSession(o, terminalProgress(json));
  const size_t valid = r.cloud.validCount();
  if (json) {
    printJson({{"points", r.cloud.size()},
               {"valid_points", valid},
               {"frames", r.frames},
               {"width", r.cloud.width},
               {"height", r.cloud.height},
               {"frame", r.cloud.frame},
               {"seconds", r.seconds},
               {"frames_per_second", r.frames_per_second},
               {"out", o.out.string()}});
    return 0;
  }
  std::printf(
      "scanned %d frames into a %d x %d organized cloud (%zu valid points of %zu) in "
      "%.2f s (%.0f frames/s), frame %s\nwrote %s\n",
      r.frames, r.cloud.width, r.cloud.height, valid, r.cloud.size(), r.seconds,
      r.frames_per_second, r.cloud.frame.c_str(), o.out.c_str());
  return 0;
}

int runBenchScan(Args& args) {
  const int frames = static_cast<int>(args.integer("--frames", 400));
  const bool json = args.flag("--json");
  args.finish();
  if (frames < 10) throw UsageError("bench scan: --frames must be >= 10");
  const auto r = ops::measureScanSpeed(1280, 1024, frames);
  if (json) {
    printJson({{"fps", r.fps},
               {"width", r.width},
               {"height", r.height},
               {"frames", r.frames},
               {"threads", r.threads},
               {"valid_fraction", r.valid_fraction}});
    return 0;
  }
  std::printf(
      "scan processing, %dx%d Mono8 frames in memory, %d threads: %.0f frames/s "
      "(extract + triangulate into the organized cloud; %.0f%% of cells valid)\n",
      r.width, r.height, r.threads, r.fps, 100 * r.valid_fraction);
  return 0;
}

}  // namespace stria::cli
