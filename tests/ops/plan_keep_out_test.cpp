// The safety defect a cell test found: the camera view plan knew the arm's reach, not the table,
// and from a board station 650-880 mm from the camera one planned view drove the board through
// the table. Now the plans keep the board (and the flange) out of the declared keep-out volumes,
// at every view and on the way there; the virtual robot refuses a move that would put the board
// into the table or the prism (a protective stop), so a plan that ignores them shows up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/ops/capture.h"
#include "core/ops/capture_plans.h"
#include "core/ops/motion.h"
#include "core/sim/rig_collision.h"
#include "core/sim/view_plan.h"
#include "core/sim/virtual_cell.h"
#include "support/board_stations.h"
#include "support/test_support.h"

namespace stria::ops {
namespace {
namespace fs = std::filesystem;

// Board stations low over the table, where the defect was seen; as an operator would jog it,
// the board at a start is at least 40 mm clear of the table and the prism (the probe moves
// before any plan are 15 mm).
std::vector<Eigen::VectorXd> lowStations(const sim::Rig& rig) {
  sim::BoardViewPlanOptions views;
  views.views = 10;
  views.min_distance_mm = 650;
  views.max_distance_mm = 880;
  views.min_tilt_deg = 10;
  views.max_tilt_deg = 25;
  views.seed = 3;
  std::vector<Eigen::VectorXd> out;
  for (const Eigen::VectorXd& q : test::boardStations(rig, views)) {
    const Pose T = rig.robot.truth.forward(q);
    bool clear = true;
    for (const Eigen::Vector3d& d :
         {Eigen::Vector3d(0, 0, -40), Eigen::Vector3d(30, 0, -30), Eigen::Vector3d(-30, 0, -30),
          Eigen::Vector3d(0, 30, -30), Eigen::Vector3d(0, -30, -30)}) {
      Pose moved = T;
      moved.translation() += d;
      clear = clear && !sim::rigCollision(rig, moved);
    }
    if (clear) out.push_back(q);
    if (out.size() == 3) break;
  }
  return out;
}

// The first contact of the true board or flange with the rig's objects along the joint move
// (true kinematics, every half degree), as the virtual robot checks it.
std::optional<std::string> contactOnTheWay(const sim::Rig& rig, const Eigen::VectorXd& q0,
                                           const Eigen::VectorXd& q1) {
  const double dq = (q1 - q0).cwiseAbs().maxCoeff() * 180 / M_PI;
  const int n = std::max(2, static_cast<int>(std::ceil(2 * dq)));
  for (int i = 0; i <= n; ++i)
    if (auto hit =
            sim::rigCollision(rig, rig.robot.truth.forward(q0 + (q1 - q0) * (double(i) / n))))
      return hit;
  return std::nullopt;
}

// Plans from each low start (probing through the virtual devices) with the cell's keep-out
// boxes, and from the same probes without them, and checks every planned view and the move to
// it against the true board.
TEST(PlanKeepOut, CameraViewsNeverDriveTheBoardIntoTheTable) {
  const sim::Rig rig = sim::builtinPaperRig();
  int with_contacts = 0, without_contacts = 0, planned = 0, refused = 0;
  const std::vector<Eigen::VectorXd> starts = lowStations(rig);
  ASSERT_GE(starts.size(), 3u);
  sim::VirtualCellOptions options;
  options.noise = false;
  sim::VirtualCell cell(rig, options);
  const CaptureDevices d{&cell.camera(), nullptr, nullptr, &cell.robot()};
  WorkspaceBox nothing = cell.robot().workspace();
  nothing.keep_out.boxes.clear();  // declared as "nothing to avoid": the plan as it was before
  auto contacts = [&](const std::vector<PlannedView>& plan, Eigen::VectorXd at, bool print) {
    int n = 0;
    for (size_t k = 0; k < plan.size(); ++k) {
      const auto hit = contactOnTheWay(rig, at, plan[k].joints);
      at = plan[k].joints;
      if (!hit) continue;
      ++n;
      if (print) std::printf("  view %zu: %s\n", k + 1, hit->c_str());
    }
    return n;
  };
  for (const Eigen::VectorXd& start : starts) {
    requireArrived(moveAndSettle(cell.robot(), MotionCommand::toJoints(start, 60)));
    CameraPlanCaptureOptions o;
    o.board_spec = rig.board.spec.toString();
    o.views = 12;
    o.motion.settle_s = 0;
    const CameraViewPlanFromHere p =
        planCameraViewsFromHere(d, cv::Size(rig.camera.model.width, rig.camera.model.height), o);
    planned += static_cast<int>(p.plan.size());
    refused += p.refusals.keep_out;
    with_contacts += contacts(p.plan, p.start_joints, true);
    ViewPlanOptions plan_options = o.plan;
    plan_options.views = o.views;
    without_contacts += contacts(
        planCameraViews(p.model, cell.robot().kinematics(), nothing, p.start_joints, plan_options),
        p.start_joints, false);
  }
  std::printf(
      "%zu low starts: %d views planned, %d candidates refused near a keep-out; views "
      "reached through a contact with the keep-out %d, without it %d\n",
      starts.size(), planned, refused, with_contacts, without_contacts);
  EXPECT_EQ(with_contacts, 0);
  EXPECT_GT(without_contacts, 0) << "these starts should show the defect without keep-out";
  // Safe costs views from such low starts (22 of 36 asked when measured); a calibration needs 6+.
  EXPECT_GE(planned, 6 * static_cast<int>(starts.size()));
  EXPECT_GT(refused, 0);
}

TEST(PlanKeepOut, ARealRobotWithoutDeclaredKeepOutIsNotPlannedFor) {
  const sim::Rig rig = sim::builtinPaperRig();
  sim::VirtualCell cell(rig);
  WorkspaceBox box = cell.robot().workspace();
  box.keep_out = KeepOut{};  // as a real robot whose devices file says nothing
  cell.robot().setWorkspace(box);
  const CaptureDevices d{&cell.camera(), nullptr, nullptr, &cell.robot()};
  CameraPlanCaptureOptions o;
  o.board_spec = rig.board.spec.toString();
  test::TempDir tmp("stria-keep-out-undeclared");
  const Eigen::VectorXd before = cell.robot().status().joints;
  try {
    capturePlannedCameraViews(d, tmp / "s", o);
    ADD_FAILURE() << "planned without keep-out volumes";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("keep_out"), std::string::npos) << e.what();
  }
  EXPECT_LT((cell.robot().status().joints - before).norm(), 1e-12) << "a probe moved";
}

TEST(PlanKeepOut, TheVirtualRobotStopsABoardHeadingIntoTheTable) {
  const sim::Rig rig = sim::builtinPaperRig();
  sim::VirtualCell cell(rig);
  WorkspaceBox box = cell.robot().workspace();
  box.keep_out.boxes.clear();  // only the cell's physics is left
  cell.robot().setWorkspace(box);
  const Eigen::VectorXd start = lowStations(rig).front();
  requireArrived(moveAndSettle(cell.robot(), MotionCommand::toJoints(start, 60)));
  // Straight down until the board's lowest corner is 40 mm into the table (the true board, to
  // drive the simulation).
  Pose down = cell.robot().status().T_base_flange;
  double lowest = 1e300;
  for (const Eigen::Vector3d& c : sim::boardOutline(rig.board))
    lowest = std::min(lowest, (down * rig.robot.T_flange_board * c).z());
  ASSERT_GT(lowest, 0) << "the start is above the table";
  down.translation().z() -= lowest + 40;
  const MotionResult m = moveAndSettle(cell.robot(), MotionCommand::toPose(down, 100));
  EXPECT_FALSE(m.arrived());
  EXPECT_NE(m.message.find("collision"), std::string::npos) << m.message;
  EXPECT_NE(m.message.find("mm into '"), std::string::npos) << m.message;  // table or prism
  EXPECT_TRUE(sim::rigKeepOut(rig).declared);
  EXPECT_EQ(sim::rigKeepOut(rig).boxes.size(), rig.objects.size());
}

}  // namespace
}  // namespace stria::ops
