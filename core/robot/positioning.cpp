#include "core/robot/positioning.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace stria {

namespace {
constexpr double kDeg = M_PI / 180.0;

std::vector<double> parseNumbers(const std::string& text, const std::string& whole) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || item.find_first_not_of(" \t", used) != std::string::npos || !std::isfinite(v))
      throw std::invalid_argument("orientation '" + whole + "': '" + item + "' is not a number");
    out.push_back(v);
  }
  return out;
}
}  // namespace

ApproachOrientation ApproachOrientation::parse(const std::string& text) {
  ApproachOrientation o;
  if (text == "target") {
    o.use_target_frame = true;
    return o;
  }
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw std::invalid_argument("orientation '" + text +
                                "': expected CONV:a,b,c (e.g. kuka-abc:0,180,0, degrees) or "
                                "'target'");
  o.convention = parseRotationConvention(text.substr(0, colon));
  o.values = parseNumbers(text.substr(colon + 1), text);
  if (static_cast<int>(o.values.size()) != valueCount(o.convention))
    throw std::invalid_argument("orientation '" + text + "': " + conventionName(o.convention) +
                                " needs " + std::to_string(valueCount(o.convention)) +
                                " values, got " + std::to_string(o.values.size()));
  if (conventionUsesAngles(o.convention))
    for (double& v : o.values) v *= kDeg;
  rotationFromValues(o.convention, o.values);  // validates (e.g. a zero quaternion)
  return o;
}

std::string ApproachOrientation::toString() const {
  if (use_target_frame) return "target";
  std::string s = conventionName(convention) + ":";
  for (size_t i = 0; i < values.size(); ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.6g", i ? "," : "",
                  conventionUsesAngles(convention) ? values[i] / kDeg : values[i]);
    s += buf;
  }
  return s;
}

Pose flangePoseForTarget(const Pose& T_base_target, const ApproachOrientation& o,
                         const Pose& T_flange_tool) {
  Pose T_base_tool = Pose::Identity();
  if (o.use_target_frame) {
    // Tool z into the surface (the target's z is the outward normal), x kept.
    T_base_tool.linear() =
        T_base_target.linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix();
  } else {
    // The orientation names the flange; Eq. 13 gives the tool's.
    T_base_tool.linear() = rotationFromValues(o.convention, o.values) * T_flange_tool.linear();
  }
  T_base_tool.translation() = T_base_target.translation();
  return T_base_tool * T_flange_tool.inverse();
}

ReachResult checkReach(const DhRobot& robot, const Pose& T_base_flange,
                       const Eigen::VectorXd& current, const WorkspaceBox& box) {
  ReachResult r;
  const Eigen::Vector3d p = T_base_flange.translation();
  if ((p.array() < box.min.array()).any() || (p.array() > box.max.array()).any()) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "flange position (%.1f, %.1f, %.1f) mm is outside the workspace box", p.x(),
                  p.y(), p.z());
    r.message = buf;
    return r;
  }
  if (auto hit = keepOutHit(box.keep_out, T_base_flange, {})) {
    r.message = *hit;
    return r;
  }
  const auto q = robot.inverse(T_base_flange, current, 1e-6, 1e-8);
  if (!q) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "the robot cannot reach the flange pose (%.1f, %.1f, %.1f) mm with that "
                  "orientation within its joint limits",
                  p.x(), p.y(), p.z());
    r.message = buf;
    return r;
  }
  r.reachable = true;
  r.joints = *q;
  return r;
}

std::vector<double> poseValues(const Pose& T, RotationConvention convention) {
  std::vector<double> out{T.translation().x(), T.translation().y(), T.translation().z()};
  for (double v : valuesFromRotation(convention, T.linear()))
    out.push_back(conventionUsesAngles(convention) ? v / kDeg : v);
  return out;
}

std::string formatPose(const Pose& T, RotationConvention convention) {
  const auto v = poseValues(T, convention);
  char buf[200];
  const int n = std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f) mm, (", v[0], v[1], v[2]);
  std::string s(buf, static_cast<size_t>(n));
  for (size_t i = 3; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.4f", i > 3 ? ", " : "", v[i]);
    s += buf;
  }
  s += conventionUsesAngles(convention) ? ") deg " : ") ";
  return s + conventionName(convention);
}

}  // namespace stria
