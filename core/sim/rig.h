#pragma once
// The virtual rig: everything the simulator needs to render what a real cell would see, and the
// ground truth behind it. Estimation code never includes this header (only sim/, tests and
// accuracy reports do). The file format is documented in docs/rig-file.md.
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "core/camera/board.h"
#include "core/camera/camera_model.h"
#include "core/geometry/transform.h"
#include "core/robot/dh_robot.h"
#include "core/robot/robot_model.h"

namespace stria::sim {

inline constexpr int kRigFormatVersion = 1;

struct SimCamera {
  CameraModel model;               // true intrinsics and distortion
  int bit_depth = 8;               // 8, 12 or 16 (12-bit images are stored in 16-bit PNGs)
  double read_noise_dn = 2.0;      // 1 sigma, in DN of this bit depth
  double full_well_electrons = 0;  // shot noise from this well depth; 0 disables it
  double blur_sigma_px = 0.7;      // Gaussian optical blur
  double exposure = 1.0;           // scales every radiance
  double white_level = 0.8;        // fraction of full scale for albedo 1 facing the light
  double black_level_dn = 4.0;     // sensor offset in DN
  double ambient = 0.15;           // fraction of light that does not depend on the incidence angle
  int edge_samples = 12;           // N x N samples in pixels that straddle an edge
  Pose T_base_cam = Pose::Identity();
};

// Galvo frame: origin on the mirror's rotation axis, x along the axis. At mechanical angle theta
// the mirror normal is (0, cos theta, sin theta) and the mirror surface lies mirror_offset_mm
// from the axis along that normal.
struct SimGalvo {
  Pose T_cam_galvo = Pose::Identity();
  double mirror_offset_mm = 0;
  double angle_at_zero_deg = 45;  // mechanical mirror angle at 0 V
  double deg_per_volt = 1.0;      // mechanical degrees per volt (the beam turns twice as much)
  double voltage_min = -5, voltage_max = 5;
  double angle_jitter_deg = 0.001;  // 1 sigma per command, of the beam (optical) angle
};

// A fan laser: emits from `origin_galvo_mm` toward the mirror along `direction_galvo`, fanned
// along the galvo axis (x). On a rig without galvo (a fixed line laser) it emits from the
// origin of `T_cam_laser` along that frame's z, fanned along its x.
struct SimLaser {
  Eigen::Vector3d origin_galvo_mm{0, 0, -60};
  Eigen::Vector3d direction_galvo{0, 0, 1};
  Pose T_cam_laser = Pose::Identity();  // fixed laser only
  double sheet_sigma_mm = 0.6;          // 1 sigma Gaussian thickness of the sheet
  double power = 1.2;  // peak radiance on albedo 1 at normal incidence, in white units
};

struct SimBoard {
  BoardSpec spec;
  double margin_mm = 15;  // white border around the pattern's outermost squares / circles
  double white_albedo = 0.85;
  double black_albedo = 0.06;
};

enum class ObjectType { Plane, Prism };

// Plane: size_x by size_y rectangle centred at the object origin, normal +z.
// Prism: a triangular prism lying on its rectangular face on the object's xy plane; the
// triangle (base width, height) spans x and z, extruded along y by `length_mm`; its apex ridge
// is at x = 0, z = height. The vertex targets are the ridge's ends (y = +-length/2); the demo
// uses the one whose end face the camera sees.
struct SimObject {
  ObjectType type = ObjectType::Plane;
  std::string name;
  Pose T_base_object = Pose::Identity();
  double size_x_mm = 0, size_y_mm = 0;                // plane
  double width_mm = 0, height_mm = 0, length_mm = 0;  // prism
  double albedo = 0.6;
};

// [da_mm, dalpha_deg, dd_mm, dtheta_deg] of one joint: the real arm = nominal + error.
using DhError = std::array<double, 4>;

struct SimRobot {
  std::string model_name;                  // the robot description (resources/robots/NAME.yaml)
  DhRobot nominal;                         // what the controller believes
  DhRobot truth;                           // nominal + kinematic error: what the arm really does
  double repeatability_mm = 0.02;          // 1 sigma per axis at the flange
  std::string convention = "kuka-abc";     // how the controller reports orientations
  Pose T_flange_board = Pose::Identity();  // true board mount
  Pose T_tool_board = Pose::Identity();    // board in the tool frame, as on the mount drawing
  // The tolerance the mount drawing states, 1 sigma per axis (mm; deg): what the engineer knows
  // of the drawing's accuracy (board_mount_error is the truth, drawn from it). 0: none stated.
  double board_mount_tolerance_mm = 0, board_mount_tolerance_deg = 0;
  Pose T_flange_tool = Pose::Identity();  // true tool
  Eigen::VectorXd home_joints;            // radians
  std::vector<DhError> dh_error;          // truth = nominal + dh_error (empty: exact)
  SettlingDynamics settling;              // residual motion after each move (virtual cell)
};

struct Rig {
  int format_version = kRigFormatVersion;
  std::string name;
  std::string source;  // file it was read from, or "built-in"
  SimCamera camera;
  bool has_galvo = true;  // false: `galvo: none`, a fixed line laser (laser.T_cam_laser)
  SimGalvo galvo;         // unused without a galvo
  SimLaser laser;
  SimBoard board;
  std::vector<SimObject> objects;
  SimRobot robot;
};

// Parses a rig from YAML text (cv::FileStorage syntax). `source` names it in error messages.
Rig parseRig(const std::string& yaml, const std::string& source);
Rig loadRig(const std::filesystem::path& path);
// The rig shipped as resources/rigs/paper.yaml, compiled into the program.
Rig builtinPaperRig();
// Every rig shipped in resources/rigs (paper, wide12, ur10e-cell, fixed-laser, ...), by file name.
const std::vector<std::string>& builtinRigNames();
Rig builtinRig(const std::string& name);  // std::invalid_argument listing the names
const std::string& builtinRigYaml(const std::string& name);
// A rig file, or a built-in rig's name when no such file exists (`--rig NAME|FILE`).
Rig loadRigByName(const std::string& name_or_file);
// The nominal table plus the per-joint error (degrees for the angles).
DhRobot applyDhError(const DhRobot& nominal, const std::vector<DhError>& error);
// A virtual robot built from a robot description: nominal = the description, truth = nominal +
// `dh_error`; convention, home and settling from the description.
SimRobot simRobotFromModel(const RobotModel& model, const std::vector<DhError>& dh_error = {});
// Swaps the rig's arm for `model` (stria virtual-cell --robot-model): the rig's DH error is kept
// when the joint counts match, as are repeatability, tool and board mount.
void useRobotModel(Rig& rig, const RobotModel& model);
const std::string& builtinPaperRigYaml();

}  // namespace stria::sim
