#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/stripe/stripe.h"
#include "core/stripe/stripe_bench.h"

namespace stria::cli {

StripeOptions stripeOptions(Args& args) {
  StripeOptions o;
  if (auto m = args.value("--method")) {
    if (*m == "steger")
      o.method = StripeMethod::Steger;
    else if (*m == "gravity")
      o.method = StripeMethod::Gravity;
    else
      throw UsageError(args.command() + ": --method must be steger or gravity");
  }
  if (auto d = args.value("--direction")) {
    if (*d == "rows")
      o.direction = ScanDirection::Rows;
    else if (*d == "cols")
      o.direction = ScanDirection::Cols;
    else if (*d == "auto")
      o.direction = ScanDirection::Auto;
    else
      throw UsageError(args.command() + ": --direction must be rows, cols or auto");
  }
  o.sigma_px = args.number("--sigma", o.sigma_px);
  o.min_peak = args.number("--min-peak", o.min_peak);
  return o;
}

int runExtractStripe(Args& args) {
  const std::string file = args.required("--image");
  StripeOptions o = stripeOptions(args);
  const bool json = args.flag("--json");
  args.finish();
  const cv::Mat image = cv::imread(file, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw std::runtime_error("'" + file + "' is missing or not an image");
  if (image.channels() != 1) throw std::runtime_error("'" + file + "' is not a mono image");
  const StripeResult r = extractStripe(image, o);
  const char* dir = r.direction_used == ScanDirection::Rows ? "rows" : "cols";
  if (json) {
    nlohmann::json j;
    j["count"] = r.points.size();
    j["direction"] = dir;
    j["rejected_candidates"] = r.rejected_candidates;
    j["border_rejected"] = r.border_rejected;
    j["points"] = nlohmann::json::array();
    for (const auto& p : r.points)
      j["points"].push_back(
          {{"u", p.u}, {"v", p.v}, {"width", p.width}, {"peak", p.peak}, {"quality", p.quality}});
    printJson(j);
    return 0;
  }
  std::printf(
      "%zu stripe centres in %s (scanned along %s; %d other candidates rejected, %d centres at "
      "the image border dropped)\n",
      r.points.size(), file.c_str(), dir, r.rejected_candidates, r.border_rejected);
  std::printf("%12s %12s %8s %8s %8s\n", "u", "v", "width", "peak", "quality");
  for (const auto& p : r.points)
    std::printf("%12.4f %12.4f %8.3f %8.1f %8.1f\n", p.u, p.v, p.width, p.peak, p.quality);
  return 0;
}

int runBenchStripe(Args& args) {
  const int width = static_cast<int>(args.integer("--width", 2048));
  const int height = static_cast<int>(args.integer("--height", 1536));
  const double seconds = args.number("--seconds", 1.0);
  const bool json = args.flag("--json");
  args.finish();
  if (width < 64 || height < 64)
    throw UsageError("bench stripe: --width and --height must be >= 64");
  const StripeBenchResult r = measureStripeSpeed(width, height, seconds);
  if (json) {
    printJson({{"fps", r.fps},
               {"reference_fps", r.reference_fps},
               {"ratio", r.ratio},
               {"limit_fps", r.limit_fps},
               {"width", r.width},
               {"height", r.height}});
    return 0;
  }
  std::printf("stripe extraction, %dx%d Mono8, one stripe, one thread:\n", r.width, r.height);
  std::printf("  Steger (Stria)              %10.1f frames/s  (%.2f Gpx/s)\n", r.fps,
              r.fps * r.width * r.height / 1e9);
  std::printf("  full-frame Hessian reference %9.1f frames/s  -> Stria is %.1fx faster\n",
              r.reference_fps, r.ratio);
  std::printf("  plain per-pixel max (limit)  %9.1f frames/s  -> Stria runs at %.0f%% of it\n",
              r.limit_fps, 100 * r.fps / r.limit_fps);
  return 0;
}

}  // namespace stria::cli
