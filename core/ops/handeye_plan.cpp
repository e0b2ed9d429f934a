#include "core/ops/handeye_plan.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace stria::ops {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Vector3d boardCentre(const BoardSpec& board) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  const auto points = board.objectPoints();
  for (const auto& p : points) c += Eigen::Vector3d(p.x, p.y, p.z);
  return points.empty() ? c : c / static_cast<double>(points.size());
}

// The flange pose that turns the flange (and whatever it carries) by `R` about `pivot` (base),
// then shifts it by `offset`.
Pose turnAbout(const Pose& T_base_flange, const Eigen::Matrix3d& R, const Eigen::Vector3d& pivot,
               const Eigen::Vector3d& offset) {
  Pose T = Pose::Identity();
  T.linear() = R * T_base_flange.linear();
  T.translation() = R * (T_base_flange.translation() - pivot) + pivot + offset;
  return T;
}

// Axes spread evenly over a hemisphere (a turn about -a is a turn about a the other way).
Eigen::Vector3d spiralAxis(int k, int n) {
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  const double z = 1.0 - (k + 0.5) / n;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Eigen::Vector3d(r * std::cos(k * golden), r * std::sin(k * golden), z);
}

// Visits the poses nearest-first in joint space, from the centre joints; drops a pose whose
// move from the previous one would enter a keep-out volume.
void orderByTravel(std::vector<PlannedPose>& poses, Eigen::VectorXd from, const DhRobot& robot,
                   const KeepOut& keep_out, const std::vector<Eigen::Vector3d>& carried,
                   HandEyePlan& plan) {
  std::vector<PlannedPose> ordered;
  while (!poses.empty()) {
    size_t best = 0;
    for (size_t j = 0; j < poses.size(); ++j)
      if ((poses[j].joints - from).norm() < (poses[best].joints - from).norm()) best = j;
    if (auto hit = jointPathKeepOutHit(keep_out, robot, from, poses[best].joints, carried,
                                       "the carried part")) {
      ++plan.keep_out;
      plan.last_keep_out = "on the way: " + *hit;
    } else {
      from = poses[best].joints;
      ordered.push_back(poses[best]);
    }
    poses.erase(poses.begin() + static_cast<std::ptrdiff_t>(best));
  }
  poses = std::move(ordered);
}

// What the flange carries, as far as the estimate tells: the board's printed area (eye-to-hand:
// Y is the board on the flange) or the camera and a straight bracket to it (eye-in-hand: X is
// the camera on the flange), plus what the caller gave.
std::vector<Eigen::Vector3d> carriedPoints(const HandEyePlanInput& in) {
  std::vector<Eigen::Vector3d> out = in.carried_flange;
  if (!in.estimate) return out;
  if (in.estimate->setup == handeye::Setup::EyeToHand) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : in.board.objectPoints()) {
      x0 = std::min(x0, double(p.x)), x1 = std::max(x1, double(p.x));
      y0 = std::min(y0, double(p.y)), y1 = std::max(y1, double(p.y));
    }
    // The outer squares and a white margin beyond the points, as printed boards have.
    const double s = 1.6 * in.board.spacing_mm;
    for (const auto& p : rectanglePoints(in.estimate->Y, x0 - s, y0 - s, x1 + s, y1 + s))
      out.push_back(p);
  } else {
    const Eigen::Vector3d camera = in.estimate->X.translation();
    for (int i = 1; i <= 4; ++i) out.push_back(camera * (i / 4.0));
  }
  return out;
}

}  // namespace

void HandEyePlanOptions::check() const {
  if (poses < 3) throw std::invalid_argument("hand-eye plan: poses must be >= 3");
  if (!(min_rotation_deg >= 1 && min_rotation_deg <= max_rotation_deg && max_rotation_deg <= 60))
    throw std::invalid_argument("hand-eye plan: rotations must satisfy 1 <= min <= max <= 60 deg");
  if (!(max_offset_mm >= 0))
    throw std::invalid_argument("hand-eye plan: max_offset_mm must be >= 0");
  if (!(margin_px >= 0)) throw std::invalid_argument("hand-eye plan: margin_px must be >= 0");
  if (!(max_tilt_deg > 0 && max_tilt_deg < 90))
    throw std::invalid_argument("hand-eye plan: max_tilt_deg must be in (0, 90)");
}

Pose predictedCamBoard(const HandEyeEstimate& e, const Pose& T_base_flange) {
  if (e.setup == handeye::Setup::EyeToHand) return e.X.inverse() * T_base_flange * e.Y;
  return (T_base_flange * e.X).inverse() * e.Y;
}

bool boardInView(const CameraModel& camera, const BoardSpec& board, const Pose& T_cam_board,
                 double margin_px, double max_tilt_deg) {
  const auto points = board.objectPoints();
  if (points.empty()) return false;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& p : points) {
    x0 = std::min(x0, double(p.x)), x1 = std::max(x1, double(p.x));
    y0 = std::min(y0, double(p.y)), y1 = std::max(y1, double(p.y));
  }
  const double s = board.spacing_mm;  // the outer squares (or one spacing beyond the circles)
  const Eigen::Vector3d centre_cam = T_cam_board * Eigen::Vector3d((x0 + x1) / 2, (y0 + y1) / 2, 0);
  const Eigen::Vector3d normal = T_cam_board.linear().col(2);
  if (centre_cam.z() <= 0) return false;
  if (std::abs(normal.dot(centre_cam.normalized())) < std::cos(max_tilt_deg * kDeg)) return false;
  for (double x : {x0 - s, x1 + s})
    for (double y : {y0 - s, y1 + s}) {
      const Eigen::Vector3d p = T_cam_board * Eigen::Vector3d(x, y, 0);
      if (p.z() <= 1) return false;
      const Eigen::Vector2d uv = camera.project(p);
      if (!(uv.x() >= margin_px && uv.y() >= margin_px && uv.x() <= camera.width - 1 - margin_px &&
            uv.y() <= camera.height - 1 - margin_px))
        return false;
    }
  return true;
}

HandEyePlan planHandEyePoses(const HandEyePlanInput& in, const HandEyePlanOptions& o) {
  o.check();
  if (!in.kinematics) throw std::invalid_argument("hand-eye plan: no robot kinematics");
  if (in.centre_joints.size() != in.kinematics->dof())
    throw std::invalid_argument("hand-eye plan: the centre joints do not match the robot");
  requireKeepOutDeclared(in.workspace.keep_out, "hand-eye plan");
  HandEyePlan plan;
  const Pose& B0 = in.T_base_centre;
  const std::vector<Eigen::Vector3d> carried = carriedPoints(in);
  auto reach = [&](const Pose& T) {
    // The keep-out test first: it is cheap, the inverse kinematics is not.
    if (auto hit = keepOutHit(in.workspace.keep_out, T, carried, "the carried part")) {
      ++plan.keep_out;
      plan.last_keep_out = *hit;
      ReachResult r;
      r.message = *hit;
      return r;
    }
    ReachResult r = checkReach(*in.kinematics, T, in.centre_joints, in.workspace);
    if (!r.reachable) ++plan.unreachable;
    return r;
  };

  if (!in.estimate) {
    // Probes: the centre and two small turns about the flange's own x and y axes.
    const Eigen::Vector3d pivot = B0 * Eigen::Vector3d(0, 0, in.probe_pivot_mm);
    PlannedPose centre;
    centre.T_base_flange = B0;
    centre.joints = in.centre_joints;
    centre.angle_deg = 0;
    centre.probe = true;
    plan.poses.push_back(centre);
    for (int axis = 0; axis < 3 && plan.poses.size() < 3; ++axis) {
      for (double sign : {1.0, -1.0}) {
        const Eigen::Vector3d a = B0.linear().col(axis);
        const double angle = sign * o.min_rotation_deg * kDeg;
        const Pose T = turnAbout(B0, Eigen::AngleAxisd(angle, a).matrix(), pivot, {0, 0, 0});
        const ReachResult r = reach(T);
        if (!r.reachable) continue;
        if (auto hit = jointPathKeepOutHit(in.workspace.keep_out, *in.kinematics,
                                           plan.poses.back().joints, r.joints, carried)) {
          ++plan.keep_out;
          plan.last_keep_out = "on the way: " + *hit;
          continue;
        }
        plan.poses.push_back({T, r.joints, o.min_rotation_deg, sign * a, true});
        break;
      }
    }
    plan.deferred = std::max(0, o.poses - static_cast<int>(plan.poses.size()));
    return plan;
  }

  const HandEyeEstimate& e = *in.estimate;
  const Eigen::Vector3d centre_board = boardCentre(in.board);
  const Eigen::Vector3d pivot =
      e.setup == handeye::Setup::EyeToHand ? B0 * e.Y * centre_board : e.Y * centre_board;
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < o.poses; ++k) {
    const Eigen::Vector3d base_axis = spiralAxis(k, o.poses);
    const double frac = std::fmod(0.5 + k * 0.6180339887, 1.0);
    const double base_angle = o.min_rotation_deg + frac * (o.max_rotation_deg - o.min_rotation_deg);
    const double sign = k % 2 ? -1.0 : 1.0;
    bool found = false;
    for (int attempt = 0; attempt < 80 && !found; ++attempt) {
      // Later attempts wander further from the spiral axis and turn and shift less.
      const double shrink = std::min(1.0, attempt / 50.0);
      Eigen::Vector3d axis = base_axis;
      if (attempt > 0) axis += 0.5 * shrink * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
      axis.normalize();
      const double angle_deg = std::max(o.min_rotation_deg, base_angle * (1.0 - 0.6 * shrink));
      const Eigen::Vector3d offset =
          o.max_offset_mm * (1.0 - shrink) * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      const Pose T =
          turnAbout(B0, Eigen::AngleAxisd(sign * angle_deg * kDeg, axis).matrix(), pivot, offset);
      if (!boardInView(in.camera, in.board, predictedCamBoard(e, T), o.margin_px, o.max_tilt_deg)) {
        ++plan.out_of_view;
        continue;
      }
      const ReachResult r = reach(T);
      if (!r.reachable) continue;
      plan.poses.push_back({T, r.joints, angle_deg, sign * axis, false});
      found = true;
    }
  }
  orderByTravel(plan.poses, in.centre_joints, *in.kinematics, in.workspace.keep_out, carried, plan);
  return plan;
}

}  // namespace stria::ops
