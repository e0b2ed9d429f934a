#include "core/robot/dh_robot.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <random>
#include <stdexcept>
#include <string>

namespace stria {
namespace {

constexpr double kTwoPi = 2 * M_PI;

Pose dhTransform(const DhJoint& j, double q) {
  Pose T = Pose::Identity();
  T.rotate(Eigen::AngleAxisd(q + j.theta_offset_rad, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(j.a_mm, 0, j.d_mm));  // Tz(d) * Tx(a) commute
  T.rotate(Eigen::AngleAxisd(j.alpha_rad, Eigen::Vector3d::UnitX()));
  return T;
}

// Position error (mm) and rotation error (axis * angle, rad), both in base, target minus current.
Eigen::Matrix<double, 6, 1> poseError(const Pose& target, const Pose& current) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd aa(target.linear() * current.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

// Uniform in [0, 1) from the raw generator (distributions are implementation-defined).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

DhRobot::DhRobot(std::vector<DhJoint> joints, Pose T_base_link0, Pose T_lastlink_flange)
    : joints_(std::move(joints)),
      T_base_link0_(T_base_link0),
      T_lastlink_flange_(T_lastlink_flange) {
  if (joints_.empty()) throw std::invalid_argument("DhRobot: joints must not be empty");
  for (size_t i = 0; i < joints_.size(); ++i) {
    const DhJoint& j = joints_[i];
    const std::string where = "DhRobot: joint " + std::to_string(i + 1);
    if (!std::isfinite(j.a_mm) || !std::isfinite(j.alpha_rad) || !std::isfinite(j.d_mm) ||
        !std::isfinite(j.theta_offset_rad) || !std::isfinite(j.min_rad) ||
        !std::isfinite(j.max_rad))
      throw std::invalid_argument(where + " has a non-finite parameter");
    if (j.min_rad > j.max_rad) throw std::invalid_argument(where + ": min_rad > max_rad");
  }
  if (!T_base_link0_.matrix().allFinite() || !T_lastlink_flange_.matrix().allFinite())
    throw std::invalid_argument("DhRobot: T_base_link0 / T_lastlink_flange must be finite");
}

void DhRobot::checkSize(const Eigen::VectorXd& q, const char* where) const {
  if (q.size() != dof())
    throw std::invalid_argument(std::string("DhRobot::") + where + ": q has " +
                                std::to_string(q.size()) + " values, the robot has " +
                                std::to_string(dof()) + " joints");
  if (!q.allFinite())
    throw std::invalid_argument(std::string("DhRobot::") + where + ": q is not finite");
}

Pose DhRobot::forward(const Eigen::VectorXd& q) const {
  checkSize(q, "forward");
  Pose T = T_base_link0_;
  for (int i = 0; i < dof(); ++i) T = T * dhTransform(joints_[i], q[i]);
  return T * T_lastlink_flange_;
}

std::vector<Pose> DhRobot::linkFrames(const Eigen::VectorXd& q) const {
  checkSize(q, "linkFrames");
  std::vector<Pose> frames{T_base_link0_};
  for (int i = 0; i < dof(); ++i) frames.push_back(frames.back() * dhTransform(joints_[i], q[i]));
  frames.push_back(frames.back() * T_lastlink_flange_);
  return frames;
}

Eigen::MatrixXd DhRobot::jacobian(const Eigen::VectorXd& q) const {
  checkSize(q, "jacobian");
  // Joint i turns about z of frame i-1; record those axes and origins, then the flange origin.
  Eigen::Matrix3Xd z(3, dof()), p(3, dof());
  Pose T = T_base_link0_;
  for (int i = 0; i < dof(); ++i) {
    z.col(i) = T.linear().col(2);
    p.col(i) = T.translation();
    T = T * dhTransform(joints_[i], q[i]);
  }
  const Eigen::Vector3d pe = (T * T_lastlink_flange_).translation();
  Eigen::MatrixXd J(6, dof());
  for (int i = 0; i < dof(); ++i) {
    J.block<3, 1>(0, i) = z.col(i).cross(pe - p.col(i));
    J.block<3, 1>(3, i) = z.col(i);
  }
  return J;
}

bool DhRobot::withinLimits(const Eigen::VectorXd& q) const {
  checkSize(q, "withinLimits");
  for (int i = 0; i < dof(); ++i)
    if (q[i] < joints_[i].min_rad || q[i] > joints_[i].max_rad) return false;
  return true;
}

Eigen::VectorXd DhRobot::project(Eigen::VectorXd q) const {
  for (int i = 0; i < dof(); ++i) {
    const DhJoint& j = joints_[i];
    if (q[i] < j.min_rad || q[i] > j.max_rad) {
      // The same joint angle a whole turn away may be inside the range.
      const double k = std::ceil((j.min_rad - q[i]) / kTwoPi);
      const double shifted = q[i] + k * kTwoPi;
      q[i] = shifted <= j.max_rad ? shifted : std::clamp(q[i], j.min_rad, j.max_rad);
    }
  }
  return q;
}

std::optional<Eigen::VectorXd> DhRobot::solveFrom(const Pose& target, const Eigen::VectorXd& start,
                                                  double tol_mm, double tol_rad) const {
  // Rotation error is weighted by a length so mm and rad are comparable in the cost.
  double length = 0;
  for (const DhJoint& j : joints_) length += std::abs(j.a_mm) + std::abs(j.d_mm);
  const double L = std::max(length * 0.5, 1.0);
  const auto weighted = [L](Eigen::Matrix<double, 6, 1> e) {
    e.tail<3>() *= L;
    return e;
  };

  Eigen::VectorXd q = project(start);
  Eigen::Matrix<double, 6, 1> e = poseError(target, forward(q));
  double cost = weighted(e).squaredNorm();
  double lambda = 1e-3;
  for (int iter = 0; iter < 200; ++iter) {
    if (e.head<3>().norm() < tol_mm && e.tail<3>().norm() < tol_rad) return q;
    Eigen::MatrixXd J = jacobian(q);
    J.bottomRows(3) *= L;
    const Eigen::MatrixXd H = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * weighted(e);
    const Eigen::VectorXd scale = H.diagonal().array() + 1e-9 * H.diagonal().maxCoeff() + 1e-12;
    bool improved = false;
    while (!improved) {
      Eigen::MatrixXd A = H;
      A.diagonal() += lambda * scale;
      const Eigen::VectorXd qn = project(q + A.ldlt().solve(g));
      const Eigen::Matrix<double, 6, 1> en = poseError(target, forward(qn));
      const double cn = weighted(en).squaredNorm();
      if (cn < cost) {
        q = qn, e = en, cost = cn;
        lambda = std::max(lambda * 0.1, 1e-12);
        improved = true;
      } else {
        lambda *= 10;
        if (lambda > 1e10) return std::nullopt;  // stuck: local minimum, limit or out of reach
      }
    }
  }
  if (e.head<3>().norm() < tol_mm && e.tail<3>().norm() < tol_rad) return q;
  return std::nullopt;
}

std::optional<Eigen::VectorXd> DhRobot::inverse(const Pose& T_base_flange,
                                                const Eigen::VectorXd& seed, double tol_mm,
                                                double tol_rad) const {
  checkSize(seed, "inverse (seed)");
  if (!T_base_flange.matrix().allFinite())
    throw std::invalid_argument("DhRobot::inverse: T_base_flange is not finite");
  if (!(tol_mm > 0) || !(tol_rad > 0))
    throw std::invalid_argument("DhRobot::inverse: tol_mm and tol_rad must be > 0");

  // Among equivalent solutions a whole turn apart, keep the one nearest the seed.
  const auto nearSeed = [&](Eigen::VectorXd q) {
    for (int i = 0; i < dof(); ++i) {
      while (q[i] - seed[i] > M_PI && q[i] - kTwoPi >= joints_[i].min_rad) q[i] -= kTwoPi;
      while (seed[i] - q[i] > M_PI && q[i] + kTwoPi <= joints_[i].max_rad) q[i] += kTwoPi;
    }
    return q;
  };
  if (auto q = solveFrom(T_base_flange, seed, tol_mm, tol_rad)) return nearSeed(*q);

  // Restarts: growing perturbations of the seed, then uniform samples of the joint ranges.
  std::mt19937_64 rng(0x5eed);
  std::vector<Eigen::VectorXd> found;
  constexpr int kRestarts = 40;
  for (int k = 0; k < kRestarts && found.size() < 3; ++k) {
    Eigen::VectorXd start(dof());
    for (int i = 0; i < dof(); ++i) {
      if (k < 8) {
        start[i] = seed[i] + 0.25 * (k + 1) * (2 * unit(rng) - 1);
      } else {
        const double lo = std::max(joints_[i].min_rad, -M_PI);
        const double hi = std::min(joints_[i].max_rad, M_PI);
        start[i] = lo + (hi - lo) * unit(rng);
      }
    }
    if (auto q = solveFrom(T_base_flange, start, tol_mm, tol_rad)) found.push_back(nearSeed(*q));
  }
  if (found.empty()) return std::nullopt;
  return *std::min_element(found.begin(), found.end(), [&](const auto& a, const auto& b) {
    return (a - seed).squaredNorm() < (b - seed).squaredNorm();
  });
}

DhRobot makeGeneric6AxisRobot() {
  const double deg = M_PI / 180;
  std::vector<DhJoint> j(6);
  j[0] = {150, -M_PI / 2, 450, 0, -170 * deg, 170 * deg};  // A1 base turn
  j[1] = {610, 0, 0, -M_PI / 2, -100 * deg, 135 * deg};    // A2 shoulder (0 = vertical)
  j[2] = {120, -M_PI / 2, 0, 0, -200 * deg, 65 * deg};     // A3 elbow (0 = forearm level)
  j[3] = {0, M_PI / 2, 560, 0, -185 * deg, 185 * deg};     // A4 forearm roll
  j[4] = {0, -M_PI / 2, 0, 0, -120 * deg, 120 * deg};      // A5 wrist bend
  j[5] = {0, 0, 100, 0, -350 * deg, 350 * deg};            // A6 flange turn
  return DhRobot(std::move(j));
}

}  // namespace stria
