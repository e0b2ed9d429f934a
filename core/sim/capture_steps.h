#pragma once
// Steps shared by the capture sets (capture.cpp, handeye_capture.cpp): placing the board with the
// robot, rendering it among the rig's objects, and writing what the controller reports.
#include <filesystem>
#include <string>
#include <utility>

#include "core/sim/capture.h"
#include "core/sim/scene.h"

namespace stria::sim::capture_steps {

// The flange pose file as the controller reports it (nominal kinematics, rig's convention).
void writeFlangePose(const CaptureContext& ctx, const RobotState& state,
                     const std::filesystem::path& file);
// The board stays above the table (base z = 20 mm) and the robot can reach the pose.
bool boardPlaceable(const CaptureContext& ctx, const Pose& T_cam_board);
// Moves the robot so the board is at `T_cam_board_planned`; returns the state and where the
// board really is (repeatability moves it a little). Throws naming `what` when unreachable.
std::pair<RobotState, Pose> holdBoard(CaptureContext& ctx, const Pose& T_cam_board_planned,
                                      const std::string& what);
Scene sceneWithBoard(const Rig& rig, const Pose& T_cam_board);
// Where a stripe on the board is measured: the whole printed plate, or its pattern (one spacing
// beyond the corners or circle centres, where calibration takes stripe points).
enum class BoardRegion { Outline, Pattern };
// Length (mm) of the laser line across that region of the board (0 when the sheet misses it).
double stripeLengthOnBoard(const Rig& rig, const Pose& T_cam_board, const LaserSheet& sheet,
                           BoardRegion region);
void saveTruth(const CaptureContext& ctx);

}  // namespace stria::sim::capture_steps
