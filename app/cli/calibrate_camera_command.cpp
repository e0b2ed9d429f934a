#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/ops/calibrate_camera.h"

namespace stria::cli {
namespace {

nlohmann::json rangeJson(const CoverageRange& r) {
  return {{"min", r.min}, {"max", r.max}, {"range", r.range()}};
}

nlohmann::json resultJson(const ops::CalibrateCameraOptions& o,
                          const ops::CalibrateCameraResult& r) {
  const auto& c = r.calibration;
  const auto& m = c.model;
  nlohmann::json j;
  j["rms_px"] = c.rms_px;
  j["fx"] = m.fx;
  j["fy"] = m.fy;
  j["cx"] = m.cx;
  j["cy"] = m.cy;
  j["dist"] = {m.dist.k1, m.dist.k2, m.dist.p1, m.dist.p2, m.dist.k3};
  j["std_fx"] = c.std_fx;
  j["std_fy"] = c.std_fy;
  j["std_cx"] = c.std_cx;
  j["std_cy"] = c.std_cy;
  j["std_dist"] = c.std_dist;
  j["image_width"] = r.image_size.width;
  j["image_height"] = r.image_size.height;
  j["board"] = o.board.toString();
  j["flags"] = ops::flagsText(o.flags);
  j["views_used"] = r.used_files.size();
  j["views_rejected"] = nlohmann::json::array();
  for (const auto& v : r.rejected)
    j["views_rejected"].push_back({{"file", v.file}, {"reason", v.reason}});
  j["per_view_rms_px"] = nlohmann::json::object();
  for (const auto& v : c.views) j["per_view_rms_px"][v.name] = v.rms_px;
  j["outliers"] = r.outliers;
  j["coverage"] = {{"cell_fraction", c.coverage.cell_fraction},
                   {"cells", c.coverage.cell_counts},
                   {"grid", {kCoverageCols, kCoverageRows}},
                   {"x", rangeJson(c.coverage.x)},
                   {"y", rangeJson(c.coverage.y)},
                   {"size", rangeJson(c.coverage.size)},
                   {"skew", rangeJson(c.coverage.skew)}};
  if (r.cross_validation) {
    j["loo_rms_px"] = r.cross_validation->mean_rms_px;
    j["loo_per_view_rms_px"] = nlohmann::json::object();
    for (size_t k = 0; k < c.views.size(); ++k)
      j["loo_per_view_rms_px"][c.views[k].name] = r.cross_validation->per_view_rms_px[k];
  }
  if (o.out) j["out"] = o.out->string();
  return j;
}

void printHuman(const ops::CalibrateCameraOptions& o, const ops::CalibrateCameraResult& r) {
  const auto& c = r.calibration;
  const auto& m = c.model;
  std::printf("camera calibration: %zu views used, %zu rejected, image %dx%d, board %s\n",
              r.used_files.size(), r.rejected.size(), r.image_size.width, r.image_size.height,
              o.board.toString().c_str());
  std::printf("  RMS reprojection error  %.4f px\n", c.rms_px);
  if (r.cross_validation)
    std::printf("  leave-one-out RMS       %.4f px\n", r.cross_validation->mean_rms_px);
  std::printf("  fx %12.4f  +- %.4f px\n  fy %12.4f  +- %.4f px\n", m.fx, c.std_fx, m.fy, c.std_fy);
  std::printf("  cx %12.4f  +- %.4f px\n  cy %12.4f  +- %.4f px\n", m.cx, c.std_cx, m.cy, c.std_cy);
  const char* names[5] = {"k1", "k2", "p1", "p2", "k3"};
  const double d[5] = {m.dist.k1, m.dist.k2, m.dist.p1, m.dist.p2, m.dist.k3};
  for (int i = 0; i < 5; ++i) std::printf("  %s %12.6f  +- %.6f\n", names[i], d[i], c.std_dist[i]);
  std::printf("  coverage: %.0f%% of 10x8 image cells; ranges x %.2f y %.2f size %.2f skew %.2f\n",
              c.coverage.cell_fraction * 100, c.coverage.x.range(), c.coverage.y.range(),
              c.coverage.size.range(), c.coverage.skew.range());
  std::printf("  per view RMS (px):\n");
  for (size_t k = 0; k < c.views.size(); ++k) {
    const bool outlier =
        std::find(r.outliers.begin(), r.outliers.end(), c.views[k].name) != r.outliers.end();
    std::printf("    %-40s %.4f%s", c.views[k].name.c_str(), c.views[k].rms_px,
                outlier ? "  OUTLIER (> 3x median)" : "");
    if (r.cross_validation) std::printf("   held out %.4f", r.cross_validation->per_view_rms_px[k]);
    std::printf("\n");
  }
  for (const auto& v : r.rejected)
    std::printf("  rejected %s: %s\n", v.file.c_str(), v.reason.c_str());
  if (!r.outliers.empty() && !o.exclude_outliers)
    std::printf("  %zu outlier view(s) flagged; re-run with --exclude-outliers to drop them\n",
                r.outliers.size());
  if (o.out) std::printf("wrote %s\n", o.out->c_str());
}

}  // namespace

int runCalibrateCamera(Args& args) {
  ops::CalibrateCameraOptions o;
  try {
    o.board = BoardSpec::parse(args.required("--board"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("calibrate camera: --board: ") + e.what());
  }
  for (const auto& f : expandGlobs(args.list("--images"))) o.images.emplace_back(f);
  if (o.images.empty()) throw UsageError("calibrate camera: --images is required");
  o.flags.fix_aspect_ratio = args.flag("--fix-aspect-ratio");
  o.flags.zero_tangent = args.flag("--zero-tangent");
  o.flags.use_k3 = args.flag("--k3");
  o.flags.fix_principal_point = args.flag("--fix-principal-point");
  o.cross_validate = args.flag("--cross-validate");
  o.exclude_outliers = args.flag("--exclude-outliers");
  if (auto det = args.value("--detector")) {
    if (*det == "auto")
      o.detector = ChessboardDetector::Auto;
    else if (*det == "sb")
      o.detector = ChessboardDetector::SectorBased;
    else if (*det == "classic")
      o.detector = ChessboardDetector::Classic;
    else
      throw UsageError("calibrate camera: --detector must be auto, sb or classic");
  }
  if (auto out = args.value("--out")) o.out = *out;
  const bool json = args.flag("--json");
  args.finish();
  if (!o.out) throw UsageError("calibrate camera: --out CALIB.yaml is required");
  const auto r = ops::calibrateCameraFromImages(o, terminalProgress(json));
  if (json)
    printJson(resultJson(o, r));
  else
    printHuman(o, r);
  return 0;
}

}  // namespace stria::cli
