// The hand-eye capture set: the robot turns the board (mounted beside the tool) about varied axes
// in front of the camera, as an engineer would teach it for a hand-eye calibration.
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/camera/board_pose.h"
#include "core/camera/detect.h"
#include "core/io/atomic_write.h"
#include "core/io/pose_pairs_file.h"
#include "core/io/session.h"
#include "core/io/tool_board_file.h"
#include "core/sim/capture.h"
#include "core/sim/capture_steps.h"
#include "core/sim/view_plan.h"

namespace stria::sim {
namespace fs = std::filesystem;

namespace {

constexpr double kDeg = M_PI / 180.0;

// Board poses around a central one (board centre on the optical axis ~780 mm away, facing the
// camera): rotations of min..max degrees about axes spread over the sphere, offsets of up to
// ~100 mm, each fully visible and reachable.
std::vector<Pose> planHandEyeBoards(CaptureContext& ctx, const HandEyeCapturePlan& plan) {
  const Rig& rig = ctx.rig;
  std::mt19937_64 rng(ctx.seed * 53 + 17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : boardOutline(rig.board)) centre += p / 4.0;
  const Eigen::Vector3d centre_cam(0, 0, 780);
  std::vector<Pose> out;
  for (int k = 0; k < plan.poses; ++k) {
    bool found = false;
    for (int attempt = 0; attempt < 600 && !found; ++attempt) {
      const double shrink = 1.0 - 0.7 * std::min(1.0, attempt / 400.0);
      Eigen::Vector3d axis(gauss(rng), gauss(rng), gauss(rng));
      axis.normalize();
      const double angle =
          (plan.min_rotation_deg + unit(rng) * (plan.max_rotation_deg - plan.min_rotation_deg)) *
          kDeg;
      const Eigen::Vector3d offset(100 * shrink * (2 * unit(rng) - 1),
                                   80 * shrink * (2 * unit(rng) - 1),
                                   60 * shrink * (2 * unit(rng) - 1));
      Pose T = Pose::Identity();
      T.linear() = Eigen::AngleAxisd(angle, axis).matrix();
      T.translation() = centre_cam + offset - T.linear() * centre;
      if (boardFullyVisible(rig, T, 10) && capture_steps::boardPlaceable(ctx, T)) {
        out.push_back(T);
        found = true;
      }
    }
    if (!found)
      throw std::runtime_error("simulate: cannot place hand-eye board " + viewName("pose", k));
  }
  return out;
}

}  // namespace

void captureHandEyeSet(CaptureContext& ctx, const HandEyeCapturePlan& plan,
                       const Progress& progress) {
  const Rig& rig = ctx.rig;
  if (plan.poses < 3) throw std::invalid_argument("simulate: the hand-eye set needs >= 3 poses");
  if (!(plan.min_rotation_deg >= 0 && plan.min_rotation_deg <= plan.max_rotation_deg &&
        plan.max_rotation_deg <= 60))
    throw std::invalid_argument("simulate: hand-eye rotations must satisfy 0 <= min <= max <= 60");
  const fs::path dir = ctx.session / "handeye";
  fs::create_directories(dir);
  // The mount drawing, as the engineer would type it in: the nominal mount, not its error.
  writeToolBoard(dir / "tool_board.yaml", rig.robot.T_tool_board);
  const std::vector<Pose> boards = planHandEyeBoards(ctx, plan);
  PosePairsFile pairs;
  pairs.setup = "eye-to-hand";
  for (int k = 0; k < plan.poses; ++k) {
    const std::string name = viewName("pose", k);
    reportProgress(progress, static_cast<double>(k) / plan.poses, "hand-eye " + name);
    const auto [state, T_cam_board] = capture_steps::holdBoard(ctx, boards[k], name);
    const cv::Mat image = ctx.renderer.render(capture_steps::sceneWithBoard(rig, T_cam_board),
                                              ctx.seed * 2000003 + k, nullptr, ctx.noise);
    writeImageAtomic(dir / (name + ".png"), image);
    capture_steps::writeFlangePose(ctx, state, dir / (name + ".yaml"));
    ctx.truth.handeye_views.push_back({name, T_cam_board, state.T_base_flange_true});
    capture_steps::saveTruth(ctx);
    // The pose-pairs route: the board pose measured in this image with exact intrinsics.
    const Detection d = detectBoard(image, rig.board.spec);
    if (d.found && d.orientation_unique) {
      const BoardPose measured = estimateBoardPose(rig.camera.model, rig.board.spec, d);
      pairs.pairs.push_back({name, state.T_base_flange_reported, measured.T_cam_board});
      writePosePairs(dir / "pairs.yaml", pairs);
    }
  }
  reportProgress(progress, 1.0, "hand-eye set done");
}

}  // namespace stria::sim
