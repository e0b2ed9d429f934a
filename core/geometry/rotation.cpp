#include "core/geometry/rotation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace stria {
namespace {

// Below this, the middle Euler angle is treated as gimbal-locked and the last angle is set to 0.
constexpr double kGimbalEps = 1e-10;

Eigen::Matrix3d Rx(double t) { return Eigen::AngleAxisd(t, Eigen::Vector3d::UnitX()).matrix(); }
Eigen::Matrix3d Ry(double t) { return Eigen::AngleAxisd(t, Eigen::Vector3d::UnitY()).matrix(); }
Eigen::Matrix3d Rz(double t) { return Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()).matrix(); }

// atan2 may return -pi (for -0.0); the documented range is (-pi, pi].
double halfOpen(double angle) { return angle == -M_PI ? M_PI : angle; }

const char* const kNames[] = {"kuka-abc", "fanuc-wpr", "zyz", "quat-wxyz", "rotvec"};

// Returns {A, B, C} with R = Rz(A) Ry(B) Rx(C).
std::vector<double> zyxFromMatrix(const Eigen::Matrix3d& R) {
  const double cb = std::hypot(R(0, 0), R(1, 0));
  const double B = std::atan2(-R(2, 0), cb);
  // At lock only A - C (B = pi/2) or A + C (B = -pi/2) is defined; column 1 gives A with C = 0.
  const double A = cb < kGimbalEps ? std::atan2(-R(0, 1), R(1, 1)) : std::atan2(R(1, 0), R(0, 0));
  // C from the residual rotation, so any error in A is absorbed and R round-trips near lock too.
  const Eigen::Matrix3d Rc = Ry(B).transpose() * Rz(A).transpose() * R;
  const double C = cb < kGimbalEps ? 0.0 : std::atan2(Rc(2, 1), Rc(1, 1));
  return {halfOpen(A), B, halfOpen(C)};
}

// Returns {a, b, c} with R = Rz(a) Ry(b) Rz(c).
std::vector<double> zyzFromMatrix(const Eigen::Matrix3d& R) {
  const double sb = std::hypot(R(0, 2), R(1, 2));
  const double b = std::atan2(sb, R(2, 2));
  // At lock (b = 0 or pi) column 1 of R is (-sin a, cos a, 0) when c = 0.
  const double a = sb < kGimbalEps ? std::atan2(-R(0, 1), R(1, 1)) : std::atan2(R(1, 2), R(0, 2));
  const Eigen::Matrix3d Rc = Ry(b).transpose() * Rz(a).transpose() * R;
  const double c = sb < kGimbalEps ? 0.0 : std::atan2(Rc(1, 0), Rc(0, 0));
  return {halfOpen(a), b, halfOpen(c)};
}

// Unit quaternion with w >= 0 (and a sign rule for w == 0) so equal rotations give equal values.
Eigen::Quaterniond canonicalQuaternion(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  bool flip = q.w() < 0;
  if (q.w() == 0) {
    const double first = q.x() != 0 ? q.x() : (q.y() != 0 ? q.y() : q.z());
    flip = first < 0;
  }
  if (flip) q.coeffs() = -q.coeffs();
  return q;
}

void checkCount(RotationConvention convention, const std::vector<double>& values) {
  const int n = valueCount(convention);
  if (static_cast<int>(values.size()) != n)
    throw std::invalid_argument("rotation values for " + conventionName(convention) +
                                ": expected " + std::to_string(n) + " values, got " +
                                std::to_string(values.size()));
  for (double v : values)
    if (!std::isfinite(v))
      throw std::invalid_argument("rotation values for " + conventionName(convention) +
                                  ": non-finite value");
}

}  // namespace

Eigen::Matrix3d rotationFromValues(RotationConvention convention,
                                   const std::vector<double>& values) {
  checkCount(convention, values);
  const std::vector<double>& v = values;
  switch (convention) {
    case RotationConvention::KukaABC:
      return Rz(v[0]) * Ry(v[1]) * Rx(v[2]);
    case RotationConvention::FanucWPR:
      return Rz(v[2]) * Ry(v[1]) * Rx(v[0]);
    case RotationConvention::ZYZ:
      return Rz(v[0]) * Ry(v[1]) * Rz(v[2]);
    case RotationConvention::QuaternionWXYZ: {
      Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
      const double n = q.norm();
      if (!(n > 1e-12))
        throw std::invalid_argument("rotation values for quat-wxyz: quaternion has zero norm");
      q.coeffs() /= n;
      return q.toRotationMatrix();
    }
    case RotationConvention::RotationVector: {
      const Eigen::Vector3d r(v[0], v[1], v[2]);
      const double angle = r.norm();
      if (angle == 0) return Eigen::Matrix3d::Identity();
      return Eigen::AngleAxisd(angle, r / angle).matrix();
    }
  }
  throw std::invalid_argument("rotationFromValues: unknown rotation convention");
}

std::vector<double> valuesFromRotation(RotationConvention convention, const Eigen::Matrix3d& R_in) {
  if (!R_in.allFinite() || (R_in.transpose() * R_in - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
      R_in.determinant() < 0)
    throw std::invalid_argument("valuesFromRotation: R is not a rotation matrix");
  const Eigen::Matrix3d R = orthonormalize(R_in);
  switch (convention) {
    case RotationConvention::KukaABC:
      return zyxFromMatrix(R);
    case RotationConvention::FanucWPR: {
      const std::vector<double> abc = zyxFromMatrix(R);
      return {abc[2], abc[1], abc[0]};
    }
    case RotationConvention::ZYZ:
      return zyzFromMatrix(R);
    case RotationConvention::QuaternionWXYZ: {
      const Eigen::Quaterniond q = canonicalQuaternion(R);
      return {q.w(), q.x(), q.y(), q.z()};
    }
    case RotationConvention::RotationVector: {
      const Eigen::Quaterniond q = canonicalQuaternion(R);
      const double s = q.vec().norm();
      if (s == 0) return {0.0, 0.0, 0.0};
      // atan2 form stays accurate for both tiny angles and angles near pi.
      const Eigen::Vector3d r = (2 * std::atan2(s, q.w()) / s) * q.vec();
      return {r.x(), r.y(), r.z()};
    }
  }
  throw std::invalid_argument("valuesFromRotation: unknown rotation convention");
}

RotationConvention parseRotationConvention(const std::string& name) {
  std::string s = name;
  s.erase(s.begin(),
          std::find_if(s.begin(), s.end(), [](unsigned char c) { return !std::isspace(c); }));
  s.erase(
      std::find_if(s.rbegin(), s.rend(), [](unsigned char c) { return !std::isspace(c); }).base(),
      s.end());
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (int i = 0; i < 5; ++i)
    if (s == kNames[i]) return static_cast<RotationConvention>(i);
  std::string valid;
  for (const char* n : kNames) valid += std::string(valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown rotation convention '" + name + "' (valid: " + valid + ")");
}

const std::vector<NamedValue<RotationConvention>>& rotationConventions() {
  static const std::vector<NamedValue<RotationConvention>> table = [] {
    std::vector<NamedValue<RotationConvention>> t;
    for (int i = 0; i < 5; ++i) t.push_back({static_cast<RotationConvention>(i), kNames[i]});
    return t;
  }();
  return table;
}

std::string conventionName(RotationConvention convention) {
  const int i = static_cast<int>(convention);
  if (i < 0 || i >= 5) throw std::invalid_argument("conventionName: unknown rotation convention");
  return kNames[i];
}

int valueCount(RotationConvention convention) {
  return convention == RotationConvention::QuaternionWXYZ ? 4 : 3;
}

bool conventionUsesAngles(RotationConvention convention) {
  return convention != RotationConvention::QuaternionWXYZ;
}

Pose poseFromXYZValues(RotationConvention convention, double x, double y, double z,
                       const std::vector<double>& values) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    throw std::invalid_argument("poseFromXYZValues: x, y, z must be finite");
  Pose T = Pose::Identity();
  T.linear() = rotationFromValues(convention, values);
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

}  // namespace stria
