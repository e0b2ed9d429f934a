#include "core/sim/board_presentation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

namespace stria::sim {

BoardPresentation galvoBoardPresentation(int k) {
  // Near and far alternate so every voltage's stripe crosses boards at different depths; the
  // tilts turn about varied axes. Small tilts: the board stays in view without a hand-eye
  // calibration to turn it about its own centre.
  static const std::array<BoardPresentation, 6> table{
      {{750, 0, 0}, {680, 8, 0}, {860, 8, 90}, {800, 8, 200}, {710, 6, 290}, {900, 6, 45}}};
  return table[static_cast<size_t>(std::max(k, 0)) % table.size()];
}

std::optional<Eigen::VectorXd> presentationJoints(const sim::VirtualCell& cell,
                                                  devices::Robot& robot,
                                                  const BoardPresentation& p) {
  const DhRobot& kin = robot.kinematics();
  // The operator keeps the board 15 mm clear of the table and the prism at the pose and 5 mm on
  // the way there (the joints move along a line): the asked tilt, the other way, half of it,
  // square-on; then a little nearer the camera (higher) if no tilt gets there cleanly.
  constexpr double kClearMm = 15, kOnTheWayMm = 5;
  const Eigen::VectorXd now = robot.status().joints;
  auto clearWay = [&](const Eigen::VectorXd& q) {
    if (now.size() != q.size()) return true;
    const double dq = (q - now).cwiseAbs().maxCoeff() * 180 / M_PI;
    const int n = std::max(2, static_cast<int>(std::ceil(dq)));
    for (int i = 1; i <= n; ++i)
      if (!cell.boardClearAt(now + (q - now) * (double(i) / n), kOnTheWayMm)) return false;
    return true;
  };
  for (const double nearer : {0.0, 40.0, 80.0, 120.0}) {
    const auto square = cell.boardPresentationJoints(p.distance_mm - nearer);
    if (!square) continue;
    for (const double tilt : {p.tilt_deg, -p.tilt_deg, p.tilt_deg / 2, -p.tilt_deg / 2, 0.0}) {
      std::optional<Eigen::VectorXd> q = square;
      if (tilt != 0) {
        const double a = p.tilt_axis_deg * M_PI / 180;
        Pose T = kin.forward(*square);
        T.linear() = T.linear() * Eigen::AngleAxisd(tilt * M_PI / 180,
                                                    Eigen::Vector3d(std::cos(a), std::sin(a), 0))
                                      .matrix();
        q = kin.inverse(T, *square);
        if (!q || !kin.withinLimits(*q)) continue;
      }
      if (cell.boardClearAt(*q, kClearMm) && clearWay(*q)) return q;
    }
  }
  return cell.boardPresentationJoints(p.distance_mm);  // the move may then be refused, named
}

}  // namespace stria::sim
