#include "core/handeye/problem.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

namespace stria::handeye {

namespace {

std::string pairLabel(const std::string& name, size_t index) {
  return "hand-eye pair '" + name + "' (index " + std::to_string(index) + ")";
}

std::string defaultName(size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "pose_%03zu", index);
  return buf;
}

}  // namespace

const std::vector<NamedValue<Setup>>& setups() {
  static const std::vector<NamedValue<Setup>> table = {
      {Setup::EyeToHand, "eye-to-hand"},
      {Setup::EyeInHand, "eye-in-hand"},
  };
  return table;
}

std::string setupName(Setup setup) { return tableName(setups(), setup); }

Setup parseSetup(const std::string& name) {
  std::string s = name;
  s.erase(0, s.find_first_not_of(" \t\r\n"));
  s.erase(s.find_last_not_of(" \t\r\n") + 1);
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::string valid;
  for (const auto& e : setups()) {
    if (s == e.name) return e.value;
    valid += std::string(valid.empty() ? "'" : "' and '") + e.name;
  }
  throw std::invalid_argument("unknown hand-eye setup '" + name + "': valid names are " + valid +
                              "'");
}

void checkRigid(const Pose& T, const std::string& what) {
  const Eigen::Matrix4d M = T.matrix();
  if (!M.allFinite()) throw std::invalid_argument(what + ": the pose has a non-finite entry");
  if (std::abs(M(3, 0)) > 1e-9 || std::abs(M(3, 1)) > 1e-9 || std::abs(M(3, 2)) > 1e-9 ||
      std::abs(M(3, 3) - 1) > 1e-9)
    throw std::invalid_argument(what + ": the last row of the 4x4 pose is not 0 0 0 1");
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  if (err > 1e-6)
    throw std::invalid_argument(what + ": the rotation block is not orthonormal (|R^T R - I| = " +
                                std::to_string(err) + ")");
  if (R.determinant() < 0)
    throw std::invalid_argument(what + ": the rotation block is a reflection (det R < 0)");
}

Problem makeProblem(Setup setup, const std::vector<PosePair>& pairs) {
  if (pairs.size() < 3)
    throw std::invalid_argument("hand-eye calibration needs at least 3 pose pairs (got " +
                                std::to_string(pairs.size()) + ")");
  Problem p;
  p.setup = setup;
  std::set<std::string> seen;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const std::string name = pairs[i].name.empty() ? defaultName(i) : pairs[i].name;
    const std::string label = pairLabel(name, i);
    if (!seen.insert(name).second)
      throw std::invalid_argument(label + ": the name is used by an earlier pair");
    checkRigid(pairs[i].T_base_flange, label + ": T_base_flange");
    checkRigid(pairs[i].T_cam_board, label + ": T_cam_board");
    Pose flange = pairs[i].T_base_flange, board = pairs[i].T_cam_board;
    flange.linear() = orthonormalize(flange.linear());
    board.linear() = orthonormalize(board.linear());
    p.names.push_back(name);
    p.A.push_back(board);
    p.B.push_back(setup == Setup::EyeToHand ? flange : Pose(flange.inverse()));
  }
  return p;
}

void checkProblem(const Problem& p) {
  if (p.A.size() != p.B.size() || p.names.size() != p.A.size())
    throw std::invalid_argument("hand-eye problem: " + std::to_string(p.names.size()) + " names, " +
                                std::to_string(p.A.size()) + " A poses and " +
                                std::to_string(p.B.size()) + " B poses (must be equal)");
  if (p.A.size() < 3)
    throw std::invalid_argument("hand-eye calibration needs at least 3 pose pairs (got " +
                                std::to_string(p.A.size()) + ")");
  for (size_t i = 0; i < p.A.size(); ++i) {
    checkRigid(p.A[i], pairLabel(p.names[i], i) + ": A");
    checkRigid(p.B[i], pairLabel(p.names[i], i) + ": B");
  }
}

std::vector<PoseResidual> poseResiduals(const Problem& p, const Pose& X, const Pose& Y) {
  checkProblem(p);
  std::vector<PoseResidual> out;
  for (size_t i = 0; i < p.A.size(); ++i) {
    const Pose lhs = X * p.A[i], rhs = p.B[i] * Y;
    PoseResidual r;
    r.name = p.names[i];
    r.rot_deg = rotationDistance(lhs, rhs) * 180 / M_PI;
    r.trans_mm = translationDistance(lhs, rhs);
    out.push_back(r);
  }
  return out;
}

std::vector<PoseResidual> poseResiduals(const Problem& p, const Pose& X, const Pose& Y,
                                        const std::vector<double>& view_rms_px) {
  if (view_rms_px.size() != p.A.size())
    throw std::invalid_argument("hand-eye residuals: " + std::to_string(view_rms_px.size()) +
                                " view RMS values for " + std::to_string(p.A.size()) + " pairs");
  auto out = poseResiduals(p, X, Y);
  for (size_t i = 0; i < out.size(); ++i) out[i].reproj_px = view_rms_px[i];
  return out;
}

ResidualRms residualRms(const std::vector<PoseResidual>& residuals) {
  ResidualRms rms;
  if (residuals.empty()) return rms;
  for (const auto& r : residuals) {
    rms.rot_deg += r.rot_deg * r.rot_deg;
    rms.trans_mm += r.trans_mm * r.trans_mm;
  }
  rms.rot_deg = std::sqrt(rms.rot_deg / residuals.size());
  rms.trans_mm = std::sqrt(rms.trans_mm / residuals.size());
  return rms;
}

}  // namespace stria::handeye
