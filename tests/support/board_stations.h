#pragma once
// Where a test drives the robot so it holds the calibration board in view: planned with the
// rig's truth (camera pose, board mount), as an engineer would jog the real robot. Only for
// driving the virtual devices, never for estimation.
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

#include "core/geometry/transform.h"
#include "core/sim/rig.h"
#include "core/sim/view_plan.h"

namespace stria::test {

// Nominal joints that hold the board at T_cam_board with the whole board above the table (base
// z >= 30 mm) and within the joint limits; nullopt when unreachable or when a joint would turn
// more than `max_change_rad` from `seed` (keeps the arm configuration).
std::optional<Eigen::VectorXd> jointsForBoard(
    const sim::Rig& rig, const Pose& T_cam_board, const Eigen::VectorXd& seed,
    double max_change_rad = std::numeric_limits<double>::infinity());

// `plan.views` stations on the arm configuration of a square-on central view, ordered so that
// each move from one to the next is short.
std::vector<Eigen::VectorXd> boardStations(const sim::Rig& rig,
                                           const sim::BoardViewPlanOptions& plan);

}  // namespace stria::test
