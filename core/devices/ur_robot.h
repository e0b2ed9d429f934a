#pragma once
// Universal Robots (e-Series and CB3) as a Stria Robot: state from RTDE (ur_rtde.h), motion as
// one-line URScript commands on the secondary client interface (TCP 30002), whose binary message
// stream (version handshake, robot-state packages, robot messages) is parsed for errors. Written
// from UR's public "Client interfaces" (primary/secondary) and RTDE documents.
//
// Kinematics: the controller's own calibrated DH table (KINEMATICS_INFO in the first robot-state
// message, ur_kinematics.h), checked against the model the controller reports (robot type) and
// against the model the user chose; without the table, the user's model; without either, no
// joint is planned (kinematics() throws, every move is refused). A rig file never enters here.
// TCP: the controller's active TCP offset (CARTESIAN_INFO, every state message) converts between
// its TCP poses (actual_TCP_pose, movel targets) and Stria's flange poses, so the pendant's TCP
// may be anything. UR poses are x, y, z in metres and a rotation vector in radians; they are
// converted to millimetres and a rotation at this boundary.
#include <Eigen/Core>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/devices/robot.h"
#include "core/devices/ur_kinematics.h"
#include "core/devices/ur_rtde.h"
#include "core/robot/robot_model.h"

namespace stria::devices {

namespace ur {

// ---- primary/secondary interface message framing (int32 size incl. header, uint8 type) --------

enum SecondaryMessageType : uint8_t { kRobotState = 16, kRobotMessage = 20 };
enum RobotMessageType : uint8_t {
  kRobotMessageText = 0,
  kRobotMessageVersion = 3,
  kRobotMessageErrorCode = 6,
  kRobotMessageKey = 7,
  kRobotMessageRuntimeException = 10,
};
enum RobotStateSubpackage : uint8_t { kRobotModeData = 0, kJointData = 1, kCartesianInfo = 4 };

struct SecondaryMessage {
  uint8_t type = 0;
  std::string body;  // after the 5-byte header
};
std::string encodeSecondaryMessage(uint8_t type, const std::string& body);
// One complete message off the front of `buffer`; false when incomplete. Throws
// std::runtime_error on an impossible size (below 5 or above 1 MB: a desynchronised stream).
bool takeSecondaryMessage(std::string& buffer, SecondaryMessage& out);

// A ROBOT_MESSAGE (type 20): uint64 timestamp, int8 source, uint8 robot message type, then per
// type. Only the fields Stria uses are decoded.
struct RobotMessage {
  uint64_t timestamp = 0;
  int8_t source = 0;
  uint8_t kind = 0;  // RobotMessageType
  std::string text;  // text / runtime exception text / error code's text / key text
  // VERSION: project name and version; RUNTIME_EXCEPTION: script line and column; ERROR_CODE:
  // code, argument, report level.
  std::string project_name;
  int major = 0, minor = 0, bugfix = 0, build = 0;
  int line = 0, column = 0;
  int code = 0, argument = 0, report_level = 0;
};
RobotMessage decodeRobotMessage(const std::string& body);
std::string encodeVersionMessage(uint64_t timestamp, const std::string& project_name, int major,
                                 int minor, int bugfix, int build, const std::string& build_date);
std::string encodeRuntimeExceptionMessage(uint64_t timestamp, int line, int column,
                                          const std::string& text);
std::string encodeTextRobotMessage(uint64_t timestamp, const std::string& text);
// A ROBOT_STATE (type 16) message made of sub-packages (int32 size incl. header, uint8 type);
// checks the framing of each sub-package, throws std::runtime_error when it does not add up.
struct RobotStateSubpackageData {
  uint8_t type = 0;
  std::string body;
};
std::vector<RobotStateSubpackageData> decodeRobotState(const std::string& body);
std::string encodeRobotState(const std::vector<RobotStateSubpackageData>& subpackages);

// UR pose (metres, rotation vector) <-> Pose (mm).
Pose poseFromUr(const std::vector<double>& x_y_z_rx_ry_rz);
std::vector<double> poseToUr(const Pose& T);

}  // namespace ur

struct UrRobotOptions {
  int rtde_port = 30004;
  int secondary_port = 30002;
  SpeedLimits speed_limits;
  WorkspaceBox workspace;
  double rtde_frequency_hz = 125;  // works on CB3 (max 125) and e-Series (max 500)
  double connect_timeout_s = 3;    // TCP connect and each handshake step
  double data_timeout_s = 1.0;     // no RTDE package this long = connection lost
  double joint_acceleration_deg_s2 = 60;
  double linear_acceleration_mm_s2 = 500;
  double stop_joint_deceleration_deg_s2 = 120;   // stopj(a)
  double stop_linear_deceleration_mm_s2 = 1000;  // stopl(a)
  // A move just sent counts as moving until the controller reports it (program start latency),
  // at most this long.
  double motion_start_timeout_s = 1.0;
  double moving_joint_speed_deg_s = 0.05;  // |actual_qd| above this on any joint = moving
  std::string convention = "rotvec";       // what the pendant shows
  // The robot description the user chose (--robot-model, the device settings): planned with when
  // the controller sends no kinematics, and checked against the controller's when it does.
  std::optional<RobotModel> model;
  // The controller's table against a description of the same arm: calibration moves a UR's DH
  // values by well under these; beyond them the description is of another arm.
  double model_check_mm = 10, model_check_deg = 1;
  void check() const;  // throws std::invalid_argument
};

class UrRobot : public Robot {
 public:
  // Nothing connects until connect(); the kinematics come from the controller then.
  explicit UrRobot(std::string host, UrRobotOptions options = {});
  ~UrRobot() override;
  UrRobot(const UrRobot&) = delete;
  UrRobot& operator=(const UrRobot&) = delete;

  // (Re)connects RTDE and the secondary interface, waits for the first robot state and settles
  // the kinematics (see above). Throws std::runtime_error naming the host, the port and the
  // failed step, or the mismatch between the controller's kinematics and the chosen model.
  void connect();
  void disconnect();
  bool connected() const;
  const std::string& host() const { return host_; }
  std::string controllerVersion() const;  // RTDE GET_URCONTROL_VERSION, "5.11.0.0"
  std::string secondaryVersion() const;   // VERSION message: "URControl 5.11.0.0"

  // Sends URScript as is (a line or a def ... end program). NOT checked against the limits or
  // the workspace: for service use only. Throws when disconnected.
  void sendUncheckedScript(const std::string& script);

  // What the controller said about its arm at connect().
  std::optional<ur::KinematicsInfo> controllerKinematics() const;

  std::string description() const override;
  RobotStatus status() override;
  const DhRobot& kinematics() const override;
  std::string kinematicsSource() const override;
  std::string model() const override;
  Pose tcpOffset() const override;
  std::string convention() const override { return options_.convention; }
  const SpeedLimits& speedLimits() const override { return options_.speed_limits; }
  const WorkspaceBox& workspace() const override { return workspace_; }
  void setWorkspace(const WorkspaceBox& box) override;
  void moveJoints(const Eigen::VectorXd& q, double joint_speed_deg_s) override;
  void moveLinear(const Pose& T_base_flange, double speed_mm_s) override;
  // Sends stopj/stopl when connected; when not, records the failure in status().error (the
  // robot's own safety system must stop it then).
  void stop() override;

 private:
  [[noreturn]] void refuse(const std::string& why);
  const DhRobot& plannable(const char* what);  // the kinematics, or refuse
  void requireReady(const char* what);
  void sendLine(const std::string& line);
  void secondaryLoop(std::string rx);
  void handleSecondary(const ur::SecondaryMessage& m);
  void settleKinematics();  // at connect(), under no lock; throws on a mismatch

  std::string host_;
  // Settled at connect(); none = refuse to plan (kinematics_refusal_ says why).
  std::optional<DhRobot> kinematics_;
  std::string kinematics_source_ = "none";
  std::string kinematics_refusal_ = "not connected yet";
  std::string model_;
  UrRobotOptions options_;
  WorkspaceBox workspace_;
  ur::RtdeClient rtde_;
  ur::TcpSocket secondary_;
  std::thread secondary_reader_;

  mutable std::mutex mutex_;
  std::mutex send_mutex_;
  bool secondary_up_ = false;
  bool stop_secondary_ = false;
  bool ever_connected_ = false;
  std::string lost_reason_;
  std::string secondary_version_;
  std::string error_;
  bool stopped_by_us_ = false;
  bool last_move_linear_ = false;
  // A move sent but not yet seen in the data stream.
  bool motion_pending_ = false;
  std::chrono::steady_clock::time_point motion_sent_;
  // From the secondary interface's robot-state messages.
  int secondary_major_ = 0;
  bool state_seen_ = false;
  std::optional<ur::KinematicsInfo> controller_kinematics_;
  std::optional<ur::ConfigurationData> controller_configuration_;
  std::optional<Pose> T_flange_tcp_;  // the controller's active TCP
  std::string kinematics_changed_;    // set when the controller's table changes after connect()
};

}  // namespace stria::devices
