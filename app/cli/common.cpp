#include "app/cli/common.h"

#include "core/geometry/rotation.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace stria::cli {

sim::Rig rigOption(Args& args) {
  const auto path = args.value("--rig");
  return path ? sim::loadRigByName(*path) : sim::builtinPaperRig();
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

Eigen::Vector3d parseVec3(const std::string& text, const std::string& flag) {
  Eigen::Vector3d v;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &v.x(), &v.y(), &v.z(), &tail) != 3 ||
      !v.allFinite())
    throw UsageError(flag + " must be x,y,z in mm (three numbers, commas, no spaces), got '" +
                     text + "'");
  return v;
}

Pose parseUrPose(const std::string& text, const std::string& flag) {
  double v[6];
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &v[4],
                  &v[5], &tail) != 6)
    throw UsageError(flag + " must be x,y,z,rx,ry,rz (mm and a rotation vector in rad), got '" +
                     text + "'");
  try {
    return poseFromXYZValues(RotationConvention::RotationVector, v[0], v[1], v[2],
                             {v[3], v[4], v[5]});
  } catch (const std::invalid_argument& e) {
    throw UsageError(flag + ": " + e.what());
  }
}

std::vector<double> urPoseValues(const Pose& T) {
  const auto r = valuesFromRotation(RotationConvention::RotationVector, T.linear());
  return {T.translation().x(), T.translation().y(), T.translation().z(), r[0], r[1], r[2]};
}

nlohmann::json rowMajorJson(const Pose& T) {
  const auto m = toRowMajor(T);
  return nlohmann::json(std::vector<double>(m.begin(), m.end()));
}

nlohmann::json vec3Json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void printJson(const nlohmann::json& j) { std::cout << j.dump(2) << std::endl; }

void predictedErrorJson(const ops::PredictedError& e, nlohmann::json& j) {
  j["predicted_error_mm"] = e.mm ? nlohmann::json(*e.mm) : nlohmann::json(nullptr);
  j["predicted_error_largest"] = e.mm ? nlohmann::json(e.largest) : nlohmann::json(nullptr);
  nlohmann::json parts = nlohmann::json::object();
  for (const auto& c : e.contributions) parts[c.source] = c.mm;
  j["predicted_error_contributions"] = parts;
  if (!e.mm) j["predicted_error_reason"] = e.reason;
}

void printPredictedError(const ops::PredictedError& e, const char* what) {
  if (!e.mm) {
    std::printf("  predicted error at the %s: unknown (%s)\n", what, e.reason.c_str());
    return;
  }
  std::printf("  predicted error at the %s: %.3f mm (1 sigma, 3D); largest: %s", what, *e.mm,
              e.largest.c_str());
  for (const auto& c : e.contributions) std::printf(", %s %.3f", c.source.c_str(), c.mm);
  std::printf("\n");
}

}  // namespace stria::cli
