#include "support/board_stations.h"

#include <algorithm>
#include <cmath>

namespace stria::test {

std::optional<Eigen::VectorXd> jointsForBoard(const sim::Rig& rig, const Pose& T_cam_board,
                                              const Eigen::VectorXd& seed, double max_change_rad) {
  for (const auto& p : sim::boardOutline(rig.board))
    if ((rig.camera.T_base_cam * T_cam_board * p).z() < 30) return std::nullopt;
  const Pose T_base_flange =
      rig.camera.T_base_cam * T_cam_board * rig.robot.T_flange_board.inverse();
  const auto q = rig.robot.nominal.inverse(T_base_flange, seed);
  if (!q || !rig.robot.nominal.withinLimits(*q)) return std::nullopt;
  if ((*q - seed).cwiseAbs().maxCoeff() > max_change_rad) return std::nullopt;
  return q;
}

std::vector<Eigen::VectorXd> boardStations(const sim::Rig& rig,
                                           const sim::BoardViewPlanOptions& plan) {
  constexpr double kDeg = M_PI / 180.0;
  const double max_change = 100 * kDeg;
  // The arm configuration of a square-on central view seeds all the others.
  sim::BoardViewPlanOptions square = plan;
  square.views = 1;
  square.min_tilt_deg = square.max_tilt_deg = 0;
  const Eigen::VectorXd home = rig.robot.home_joints;
  const Pose T_square = sim::planBoardViews(rig, square, [&](const Pose& T) {
                          return jointsForBoard(rig, T, home, max_change).has_value();
                        }).at(0);
  const Eigen::VectorXd seed = *jointsForBoard(rig, T_square, home, max_change);
  std::vector<Eigen::VectorXd> left;
  for (const Pose& T : sim::planBoardViews(rig, plan, [&](const Pose& T) {
         return jointsForBoard(rig, T, seed, max_change).has_value();
       }))
    left.push_back(*jointsForBoard(rig, T, seed, max_change));
  // Greedy nearest-next order by move time at 30 deg/s and 250 mm/s.
  const DhRobot& robot = rig.robot.nominal;
  auto cost = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const double mm = (robot.forward(a).translation() - robot.forward(b).translation()).norm();
    return std::max((a - b).cwiseAbs().maxCoeff() / (30 * kDeg), mm / 250);
  };
  std::vector<Eigen::VectorXd> order{left[0]};
  left.erase(left.begin());
  while (!left.empty()) {
    size_t best = 0;
    for (size_t i = 1; i < left.size(); ++i)
      if (cost(order.back(), left[i]) < cost(order.back(), left[best])) best = i;
    order.push_back(left[best]);
    left.erase(left.begin() + static_cast<long>(best));
  }
  return order;
}

}  // namespace stria::test
