#include "core/handeye/motion_check.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/handeye/pose_math.h"

namespace stria::handeye {

namespace {

constexpr double kDeg = M_PI / 180;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  return buf;
}

struct Stats {
  double max_rotation_deg = 0;
  double axis_spread_deg = 0;
  int axes = 0;  // relative motions with a defined axis
};

// Over all pairs (i, j): the largest relative rotation, and the spread of the rotation axes
// (as lines: the sign of an axis does not matter) about their principal direction.
Stats statsOf(const std::vector<Pose>& T, double min_axis_rotation_deg) {
  Stats s;
  std::vector<Eigen::Vector3d> axes;
  for (size_t i = 0; i < T.size(); ++i)
    for (size_t j = i + 1; j < T.size(); ++j) {
      const Eigen::AngleAxisd aa(Eigen::Matrix3d(T[i].linear().transpose() * T[j].linear()));
      s.max_rotation_deg = std::max(s.max_rotation_deg, aa.angle() / kDeg);
      if (aa.angle() >= min_axis_rotation_deg * kDeg) axes.push_back(aa.axis());
    }
  s.axes = static_cast<int>(axes.size());
  if (axes.empty()) return s;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (const auto& a : axes) S += a * a.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
  const Eigen::Vector3d principal = es.eigenvectors().col(2);
  for (const auto& a : axes) {
    const double c = std::min(1.0, std::abs(a.dot(principal)));
    s.axis_spread_deg = std::max(s.axis_spread_deg, std::acos(c) / kDeg);
  }
  return s;
}

}  // namespace

void MotionCheckOptions::check() const {
  if (!(min_rotation_deg >= 0) || !(min_axis_spread_deg >= 0) || !(min_axis_rotation_deg >= 0))
    throw std::invalid_argument(
        "motion check options: min_rotation_deg, min_axis_spread_deg and min_axis_rotation_deg "
        "must be >= 0");
}

MotionStats motionStats(const Problem& p, const MotionCheckOptions& o) {
  const Stats a = statsOf(p.A, o.min_axis_rotation_deg), b = statsOf(p.B, o.min_axis_rotation_deg);
  return {std::min(a.max_rotation_deg, b.max_rotation_deg),
          std::min(a.axis_spread_deg, b.axis_spread_deg)};
}

void checkMotion(const Problem& p, const MotionCheckOptions& o) {
  o.check();
  if (p.A.size() < 3 || p.B.size() < 3)
    throw HandEyeMotionError(
        "hand-eye motion: " + std::to_string(std::min(p.A.size(), p.B.size())) +
        " pose pairs are too few: capture at least 3 (better 10-20) robot "
        "poses with the board in view");
  checkProblem(p);
  const char* who[] = {"camera (board poses)", "robot (flange poses)"};
  const std::vector<Pose>* poses[] = {&p.A, &p.B};
  for (int k = 1; k >= 0; --k) {  // the robot first: its poses are what the user controls
    const Stats s = statsOf(*poses[k], o.min_axis_rotation_deg);
    if (s.max_rotation_deg < o.min_rotation_deg)
      throw HandEyeMotionError(
          std::string("hand-eye motion is degenerate: the largest rotation between any two ") +
          who[k] + " poses is " + fmt(s.max_rotation_deg) + " deg (need at least " +
          fmt(o.min_rotation_deg) +
          " deg; pure translations do not determine the hand-eye rotation): tilt the flange "
          "between poses by 15-30 deg about at least two different axes");
    if (s.axis_spread_deg < o.min_axis_spread_deg)
      throw HandEyeMotionError(
          std::string("hand-eye motion is degenerate: all rotations between ") + who[k] +
          " poses are about nearly the same axis (spread " + fmt(s.axis_spread_deg) +
          " deg, need at least " + fmt(o.min_axis_spread_deg) +
          " deg), so the translation along that axis is undetermined: add poses that rotate "
          "the flange about a different axis (e.g. tilt as well as turn the wrist)");
  }
}

}  // namespace stria::handeye
