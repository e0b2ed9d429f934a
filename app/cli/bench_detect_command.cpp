// `stria bench detect`: board detection speed against OpenCV's classic detector.
#include <cstdio>
#include <stdexcept>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/ops/bench_detect.h"

namespace stria::cli {

int runBenchDetect(Args& args) {
  ops::DetectBenchOptions o;
  o.images = static_cast<int>(args.integer("--images", o.images));
  const bool json = args.flag("--json");
  args.finish();
  try {
    o.check();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const ops::DetectBenchResult r = ops::measureDetectSpeed(o);
  if (json) {
    printJson({{"images", r.images},
               {"seconds_per_image", r.seconds_per_image},
               {"reference_seconds_per_image", r.reference_seconds_per_image},
               {"ratio", r.ratio},
               {"found", r.found},
               {"reference_found", r.reference_found},
               {"rms_px", r.rms_px},
               {"reference_rms_px", r.reference_rms_px},
               {"method", r.method},
               {"board", o.board},
               {"width", o.width},
               {"height", o.height}});
    return 0;
  }
  std::printf("board detection, %d rendered %s views at %dx%d, one image at a time:\n", r.images,
              o.board.c_str(), o.width, o.height);
  const std::string stria = "Stria (default detector, " + r.method + ")";
  std::printf("  %-34s %8.4f s/image  found %d/%d  rms %.4f px\n", stria.c_str(),
              r.seconds_per_image, r.found, r.images, r.rms_px);
  std::printf("  %-34s %8.4f s/image  found %d/%d  rms %.4f px\n", "OpenCV classic + cornerSubPix",
              r.reference_seconds_per_image, r.reference_found, r.images, r.reference_rms_px);
  std::printf("  %-34s %8.2f\n", "ratio (Stria / OpenCV)", r.ratio);
  return 0;
}

}  // namespace stria::cli
