#include "core/ops/predicted_error.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <functional>

#include "core/galvo/galvo_model.h"
#include "core/handeye/pose_math.h"

namespace stria::ops {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

double sqrtTrace(const Eigen::Matrix3d& C) { return std::sqrt(std::max(0.0, C.trace())); }

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

// Where the ray along `dir` (from the camera centre) meets `plane`; nullopt when parallel.
std::optional<Eigen::Vector3d> rayPlane(const Eigen::Vector3d& dir, const Plane& plane) {
  const double den = plane.normal.dot(dir);
  if (std::abs(den) < 1e-12) return std::nullopt;
  return dir * (-plane.d / den);
}

// The galvo voltage whose model plane passes through p (within the calibrated range widened by
// half of it); nullopt when no plane of that range does.
std::optional<double> voltageThrough(const GalvoModel& model, const std::vector<double>& volts,
                                     const Eigen::Vector3d& p) {
  const auto [lo_it, hi_it] = std::minmax_element(volts.begin(), volts.end());
  const double span = *hi_it - *lo_it;
  const double lo = *lo_it - 0.5 * span, hi = *hi_it + 0.5 * span;
  const int n = 400;
  auto f = [&](double u) { return model.planeAt(u).signedDistance(p); };
  double a = lo, fa = f(a);
  std::optional<double> best;
  for (int i = 1; i <= n; ++i) {
    const double b = lo + (hi - lo) * i / n, fb = f(b);
    if ((fa <= 0) != (fb <= 0)) {
      double x0 = a, x1 = b, f0 = fa;
      for (int k = 0; k < 60; ++k) {
        const double m = 0.5 * (x0 + x1), fm = f(m);
        if ((f0 <= 0) == (fm <= 0)) {
          x0 = m;
          f0 = fm;
        } else {
          x1 = m;
        }
      }
      const double u = 0.5 * (x0 + x1);
      if (!best || std::abs(u - 0.5 * (lo + hi)) < std::abs(*best - 0.5 * (lo + hi))) best = u;
    }
    a = b;
    fa = fb;
  }
  return best;
}

struct Share {
  std::string source;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
};

// Camera and laser planes at p_cam, in the camera frame; a reason when a covariance is missing.
std::string cameraAndLaser(const RigCalibration& calib, const Eigen::Vector3d& p_cam,
                           std::vector<Share>* shares) {
  if (!calib.camera) return "the calibration has no camera section";
  const CameraSection& cs = *calib.camera;
  const CameraModel& cam = cs.model;
  if (!(cs.std_fx + cs.std_fy > 0))
    return "the camera section has no standard deviations (std_fx, std_fy both 0)";

  // The plane the target lies on, and the laser's share.
  Plane plane;
  Share laser{"laser_planes"};
  if (calib.galvo) {
    const GalvoSection& g = *calib.galvo;
    const size_t V = g.voltages.size(), P = g.model.phi_coeffs.size();
    if (g.phi_residuals_rad.size() != V || V <= P)
      return "the galvo section has too few per-voltage plane angle residuals for the model's "
             "standard error (phi_residuals_rad: " +
             std::to_string(g.phi_residuals_rad.size()) + ", need more than " + std::to_string(P) +
             ")";
    const auto u = voltageThrough(g.model, g.voltages, p_cam);
    if (!u) return "no laser plane of the galvo model passes through the target";
    plane = g.model.planeAt(*u);
    // The residuals' scale, robustly (1.4826 x the median absolute residual, with the degrees of
    // freedom correction): one badly supported voltage (wide12: 3 mrad among 0.1 mrad) would
    // otherwise set the whole curve's error.
    Eigen::MatrixXd H(V, P);
    std::vector<double> abs_r;
    for (size_t i = 0; i < V; ++i) {
      for (size_t k = 0; k < P; ++k) H(i, k) = std::pow(g.voltages[i] - g.model.u0, k);
      abs_r.push_back(std::abs(g.phi_residuals_rad[i]));
    }
    std::nth_element(abs_r.begin(), abs_r.begin() + V / 2, abs_r.end());
    const double robust = 1.4826 * abs_r[V / 2];
    const double s2 = robust * robust * static_cast<double>(V) / static_cast<double>(V - P);
    Eigen::VectorXd h(P);
    for (size_t k = 0; k < P; ++k) h(k) = std::pow(*u - g.model.u0, k);
    const double var_phi = s2 * h.dot((H.transpose() * H).ldlt().solve(h));
    GalvoModel turned = g.model;
    turned.phi_coeffs[0] += std::sqrt(std::max(0.0, var_phi));
    const auto q = rayPlane(p_cam.normalized(), turned.planeAt(*u));
    if (!q) return "the camera ray to the target runs along the laser plane";
    const Eigen::Vector3d d = *q - p_cam;
    laser.C = d * d.transpose();
  } else if (calib.laser) {
    const LaserSection& l = *calib.laser;
    if (!(l.std_offset_mm > 0)) return "the laser section has no plane standard deviation";
    plane = l.plane();
    const Eigen::Vector3d r = p_cam.normalized();
    const double den = std::abs(l.normal.dot(r));
    if (den < 1e-9) return "the camera ray to the target runs along the laser plane";
    const Eigen::Vector3d d = r * (l.std_offset_mm / den);
    laser.C = d * d.transpose();
  } else {
    return "the calibration has neither a galvo nor a laser section";
  }

  // Camera: fx and fy each by its std, the pixel held, the ray turned, the plane the same. Left
  // out: cx and cy, whose error turns the whole camera frame, which the laser planes and the
  // hand-eye, calibrated through the same camera model, absorb (docs/accuracy.md: 0.05 px of cx
  // turns everything by 24 urad); and the distortion coefficients, whose marginal stds without
  // their strong correlations (not in the file) overstate their effect many times. Kept in,
  // these gave 0.5 mm at the paper rig's targets against 0.2 mm actual.
  Share camera{"camera"};
  const Eigen::Vector2d uv = cam.project(p_cam);
  const std::array<double, 2> stds = {cs.std_fx, cs.std_fy};
  for (int j = 0; j < 2; ++j) {
    if (!(stds[j] > 0)) continue;
    CameraModel c = cam;
    double* params[2] = {&c.fx, &c.fy};
    *params[j] += stds[j];
    const auto q = rayPlane(c.ray(uv), plane);
    if (!q) continue;
    const Eigen::Vector3d d = *q - p_cam;
    camera.C += d * d.transpose();
  }
  shares->push_back(camera);
  shares->push_back(laser);
  return "";
}

std::string handEyeAt(const RigCalibration& calib, const Eigen::Vector3d& p_cam,
                      std::vector<Share>* shares) {
  if (!calib.handeye || !calib.handeye->eyeToHand())
    return "the calibration has no eye-to-hand handeye section";
  const HandEyeSection& h = *calib.handeye;
  if (!h.covariance)
    return "the handeye section has no covariance (solved before Stria stored one, or not "
           "refined)";
  const Pose& X = h.X;
  for (auto& s : *shares) s.C = X.linear() * s.C * X.linear().transpose();  // cam -> base
  const Eigen::Vector3d p = X * p_cam;
  Eigen::Matrix<double, 3, 6> J;
  J.leftCols<3>() = -skew(p - X.translation());
  J.rightCols<3>() = Eigen::Matrix3d::Identity();
  shares->push_back({"handeye", J * h.covariance->topLeftCorner<6, 6>() * J.transpose()});
  return "";
}

std::string toolAndRobot(const RigCalibration& calib, const Pose& T_base_tool,
                         std::vector<Share>* shares) {
  if (!calib.tool) return "the calibration has no tool section";
  if (!calib.tool->covariance)
    return "the tool section has no covariance (solved before Stria stored one, or not refined)";
  if (!calib.handeye) return "the calibration has no handeye section (robot pose noise)";
  if (!(calib.handeye->robot_sigma_trans_mm > 0))
    return "the handeye section has no robot pose noise estimate (robot_sigma_trans_mm)";
  const Pose& tool = calib.tool->T_flange_tool;
  // The planned flange with a perturbed tool: T_base_tool * inverse(tool(d)).
  auto flange = [&](const Vec6& d) -> Eigen::Vector3d {
    const Pose F = T_base_tool * handeye::perturbed(tool, d).inverse();
    return F.translation();
  };
  Eigen::Matrix<double, 3, 6> J;
  for (int k = 0; k < 6; ++k) {
    const double step = k < 3 ? 1e-6 : 1e-4;
    Vec6 d = Vec6::Zero();
    d(k) = step;
    J.col(k) = (flange(d) - flange(-d)) / (2 * step);
  }
  shares->push_back({"tool", J * *calib.tool->covariance * J.transpose()});
  const double s = calib.handeye->robot_sigma_trans_mm;
  shares->push_back({"robot", s * s * Eigen::Matrix3d::Identity()});
  return "";
}

PredictedError combine(const std::vector<Share>& shares, const std::string& reason) {
  PredictedError e;
  if (!reason.empty()) {
    e.reason = reason;
    return e;
  }
  double best = -1;
  for (const auto& s : shares) {
    e.covariance += s.C;
    const double mm = sqrtTrace(s.C);
    e.contributions.push_back({s.source, mm});
    if (mm > best) {
      best = mm;
      e.largest = s.source;
    }
  }
  e.mm = sqrtTrace(e.covariance);
  return e;
}

}  // namespace

PredictedError predictTargetError(const RigCalibration& calib, const Eigen::Vector3d& p_cam) {
  std::vector<Share> shares;
  std::string reason = cameraAndLaser(calib, p_cam, &shares);
  if (reason.empty()) reason = handEyeAt(calib, p_cam, &shares);
  return combine(shares, reason);
}

PredictedError predictFlangeError(const RigCalibration& calib, const Eigen::Vector3d& p_cam,
                                  const Pose& T_base_tool) {
  std::vector<Share> shares;
  std::string reason = cameraAndLaser(calib, p_cam, &shares);
  if (reason.empty()) reason = handEyeAt(calib, p_cam, &shares);
  if (reason.empty()) reason = toolAndRobot(calib, T_base_tool, &shares);
  return combine(shares, reason);
}

PredictedError predictFlangeErrorForBaseTarget(const RigCalibration& calib,
                                               const Pose& T_base_tool) {
  std::vector<Share> shares;
  return combine(shares, toolAndRobot(calib, T_base_tool, &shares));
}

}  // namespace stria::ops
