#pragma once
// Pieces several commands share: the --rig option, progress on stderr, JSON of core types.
#include <nlohmann/json.hpp>
#include <string_view>

#include "app/cli/args.h"
#include "core/camera/camera_model.h"
#include "core/geometry/progress.h"
#include "core/geometry/transform.h"
#include "core/ops/predicted_error.h"
#include "core/sim/rig.h"

namespace stria::cli {

// --rig FILE, or the built-in paper rig.
sim::Rig rigOption(Args& args);
// Progress lines on stderr when it is a terminal (and not in --json mode), nothing otherwise.
Progress terminalProgress(bool quiet);
nlohmann::json cameraJson(const CameraModel& model);
// Runs `options.check()`; a bad option value is bad usage (exit code 2), not a failure.
template <class Options>
void checkUsage(const Options& options) {
  try {
    options.check();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

// "x,y,z" (mm) from option `flag`; a malformed value is bad usage naming the flag.
Eigen::Vector3d parseVec3(const std::string& text, const std::string& flag);
// "x,y,z,rx,ry,rz": mm and a rotation vector in rad (UR's pose form, in mm), from `flag`.
Pose parseUrPose(const std::string& text, const std::string& flag);
// The same 6 numbers of a pose.
std::vector<double> urPoseValues(const Pose& T);
// 16 numbers, row-major.
nlohmann::json rowMajorJson(const Pose& T);
nlohmann::json vec3Json(const Eigen::Vector3d& v);

// predicted_error_mm (1 sigma, 3D; null without a covariance), predicted_error_largest,
// predicted_error_contributions {source: mm}, and predicted_error_reason when it is null.
void predictedErrorJson(const ops::PredictedError& e, nlohmann::json& j);
// One line "  predicted error at the <what>: ..." (or why there is none).
void printPredictedError(const ops::PredictedError& e, const char* what);

// Prints `j` on stdout, pretty, followed by a newline.
void printJson(const nlohmann::json& j);

}  // namespace stria::cli
