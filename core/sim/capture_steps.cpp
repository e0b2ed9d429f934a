#include "core/sim/capture_steps.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/io/session.h"
#include "core/sim/scene.h"
#include "core/sim/view_plan.h"

namespace stria::sim::capture_steps {
namespace fs = std::filesystem;

namespace {
std::vector<double> degrees(const Eigen::VectorXd& q) {
  std::vector<double> out;
  for (Eigen::Index i = 0; i < q.size(); ++i) out.push_back(q[i] * 180.0 / M_PI);
  return out;
}
}  // namespace

void writeFlangePose(const CaptureContext& ctx, const RobotState& state, const fs::path& file) {
  RobotPoseRecord pose;
  pose.convention = ctx.rig.robot.convention;
  pose.T_base_flange = state.T_base_flange_reported;
  pose.joints_deg = degrees(state.joints);
  writeRobotPose(file, pose);
}

// The board must stay above the table (base z = 0) and within the robot's reach.
bool boardPlaceable(const CaptureContext& ctx, const Pose& T_cam_board) {
  const Rig& rig = ctx.rig;
  for (const auto& p : boardOutline(rig.board))
    if ((rig.camera.T_base_cam * T_cam_board * p).z() < 20) return false;
  const Pose target = rig.camera.T_base_cam * T_cam_board * rig.robot.T_flange_board.inverse();
  return rig.robot.truth.inverse(target, ctx.robot.state().joints).has_value();
}

// Moves the robot so the board is at `T_cam_board_planned`; returns where it really is.
std::pair<RobotState, Pose> holdBoard(CaptureContext& ctx, const Pose& T_cam_board_planned,
                                      const std::string& what) {
  const Rig& rig = ctx.rig;
  const Pose target =
      rig.camera.T_base_cam * T_cam_board_planned * rig.robot.T_flange_board.inverse();
  const auto state = ctx.robot.placeTrueFlange(target);
  if (!state) throw std::runtime_error("simulate: robot cannot reach " + what);
  const Pose T_cam_board =
      rig.camera.T_base_cam.inverse() * state->T_base_flange_true * rig.robot.T_flange_board;
  return {*state, T_cam_board};
}

Scene sceneWithBoard(const Rig& rig, const Pose& T_cam_board) {
  Scene scene;
  scene.surfaces.push_back(boardSurface(rig.board, T_cam_board));
  const Pose T_cam_base = rig.camera.T_base_cam.inverse();
  for (const auto& obj : rig.objects) addObjectSurfaces(obj, T_cam_base, scene);
  return scene;
}

namespace {
// The region of the board a stripe length is measured on, in the board frame.
std::vector<Eigen::Vector3d> boardRegion(const SimBoard& board, BoardRegion region) {
  if (region == BoardRegion::Outline) return boardOutline(board);
  std::vector<Eigen::Vector3d> out;
  for (const auto& c : board.spec.patternCorners()) out.emplace_back(c.x, c.y, 0.0);
  return out;
}
}  // namespace

double stripeLengthOnBoard(const Rig& rig, const Pose& T_cam_board, const LaserSheet& sheet,
                           BoardRegion region) {
  const std::vector<Eigen::Vector3d> outline = boardRegion(rig.board, region);
  // The sheet in board coordinates: n.p + d = 0 with p = (x, y, 0).
  const Eigen::Vector3d n = T_cam_board.linear().transpose() * sheet.normal;
  const double d = sheet.normal.dot(T_cam_board.translation()) + sheet.d;
  std::vector<Eigen::Vector2d> crossings;
  for (size_t i = 0; i < outline.size(); ++i) {
    const Eigen::Vector3d a = outline[i], b = outline[(i + 1) % outline.size()];
    const double fa = n.dot(a) + d, fb = n.dot(b) + d;
    if ((fa < 0) == (fb < 0)) continue;
    const Eigen::Vector3d p = a + (b - a) * (fa / (fa - fb));
    crossings.emplace_back(p.x(), p.y());
  }
  return crossings.size() == 2 ? (crossings[0] - crossings[1]).norm() : 0.0;
}

void saveTruth(const CaptureContext& ctx) {
  writeGroundTruth(ctx.session / session_files::kGroundTruth, ctx.truth);
}

}  // namespace stria::sim::capture_steps
