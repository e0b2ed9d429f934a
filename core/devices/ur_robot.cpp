#include "core/devices/ur_robot.h"

#include <algorithm>
#include <cmath>
#include <locale>
#include <sstream>
#include <stdexcept>

#include "core/geometry/rotation.h"
#include "core/io/robot_model_file.h"

namespace stria::devices {

using Clock = std::chrono::steady_clock;
constexpr double kDeg = M_PI / 180.0;

// ---- secondary interface framing ----------------------------------------------------------------

namespace ur {

std::string encodeSecondaryMessage(uint8_t type, const std::string& body) {
  ByteWriter w;
  w.i32(static_cast<int32_t>(body.size() + 5)).u8(type).raw(body);
  return w.bytes();
}

bool takeSecondaryMessage(std::string& buffer, SecondaryMessage& out) {
  if (buffer.size() < 5) return false;
  ByteReader r(buffer, "secondary interface");
  const int64_t size = r.i32();
  if (size < 5 || size > (1 << 20))
    throw std::runtime_error("secondary interface: impossible message size " +
                             std::to_string(size) + " (stream out of step)");
  if (buffer.size() < static_cast<size_t>(size)) return false;
  out.type = r.u8();
  out.body = buffer.substr(5, static_cast<size_t>(size) - 5);
  buffer.erase(0, static_cast<size_t>(size));
  return true;
}

namespace {
ByteWriter robotMessageHeader(uint64_t timestamp, int8_t source, uint8_t kind) {
  ByteWriter w;
  w.u64(timestamp).u8(static_cast<uint8_t>(source)).u8(kind);
  return w;
}
}  // namespace

RobotMessage decodeRobotMessage(const std::string& body) {
  ByteReader r(body, "secondary interface robot message");
  RobotMessage m;
  m.timestamp = r.u64();
  m.source = static_cast<int8_t>(r.u8());
  m.kind = r.u8();
  switch (m.kind) {
    case kRobotMessageVersion:
      m.project_name = r.raw(r.u8());
      m.major = r.u8();
      m.minor = r.u8();
      m.bugfix = r.i32();
      m.build = r.i32();
      m.text = r.rest();  // build date
      break;
    case kRobotMessageRuntimeException:
      m.line = r.i32();
      m.column = r.i32();
      m.text = r.rest();
      break;
    case kRobotMessageErrorCode:
      m.code = r.i32();
      m.argument = r.i32();
      m.report_level = r.i32();
      r.u8();   // data type
      r.u32();  // data
      m.text = r.rest();
      break;
    case kRobotMessageKey:
      m.code = r.i32();
      m.argument = r.i32();
      m.project_name = r.raw(r.u8());  // title
      m.text = r.rest();
      break;
    case kRobotMessageText:
      m.text = r.rest();
      break;
    default:
      break;  // other kinds (labels, variable updates, safety mode ...) are not used
  }
  return m;
}

std::string encodeVersionMessage(uint64_t timestamp, const std::string& project_name, int major,
                                 int minor, int bugfix, int build, const std::string& build_date) {
  ByteWriter w = robotMessageHeader(timestamp, -2, kRobotMessageVersion);
  w.u8(static_cast<uint8_t>(project_name.size()))
      .raw(project_name)
      .u8(static_cast<uint8_t>(major))
      .u8(static_cast<uint8_t>(minor))
      .i32(bugfix)
      .i32(build)
      .raw(build_date);
  return encodeSecondaryMessage(kRobotMessage, w.bytes());
}

std::string encodeRuntimeExceptionMessage(uint64_t timestamp, int line, int column,
                                          const std::string& text) {
  ByteWriter w = robotMessageHeader(timestamp, -2, kRobotMessageRuntimeException);
  w.i32(line).i32(column).raw(text);
  return encodeSecondaryMessage(kRobotMessage, w.bytes());
}

std::string encodeTextRobotMessage(uint64_t timestamp, const std::string& text) {
  ByteWriter w = robotMessageHeader(timestamp, -2, kRobotMessageText);
  w.raw(text);
  return encodeSecondaryMessage(kRobotMessage, w.bytes());
}

std::vector<RobotStateSubpackageData> decodeRobotState(const std::string& body) {
  std::vector<RobotStateSubpackageData> out;
  ByteReader r(body, "secondary interface robot state");
  while (r.remaining() > 0) {
    const int64_t size = r.i32();
    if (size < 5 || static_cast<size_t>(size - 4) > r.remaining())
      throw std::runtime_error("secondary interface robot state: sub-package size " +
                               std::to_string(size) + " does not fit the message");
    RobotStateSubpackageData s;
    s.type = r.u8();
    s.body = r.raw(static_cast<size_t>(size) - 5);
    out.push_back(std::move(s));
  }
  return out;
}

std::string encodeRobotState(const std::vector<RobotStateSubpackageData>& subpackages) {
  ByteWriter w;
  for (const auto& s : subpackages)
    w.i32(static_cast<int32_t>(s.body.size() + 5)).u8(s.type).raw(s.body);
  return encodeSecondaryMessage(kRobotState, w.bytes());
}

Pose poseFromUr(const std::vector<double>& v) {
  if (v.size() != 6)
    throw std::runtime_error("UR pose: expected 6 values, got " + std::to_string(v.size()));
  return poseFromXYZValues(RotationConvention::RotationVector, v[0] * 1000, v[1] * 1000,
                           v[2] * 1000, {v[3], v[4], v[5]});
}

std::vector<double> poseToUr(const Pose& T) {
  const auto r = valuesFromRotation(RotationConvention::RotationVector, T.linear());
  const Eigen::Vector3d p = T.translation() / 1000;
  return {p.x(), p.y(), p.z(), r[0], r[1], r[2]};
}

}  // namespace ur

// ---- UrRobot ------------------------------------------------------------------------------------

namespace {

// robot_mode, safety_mode (RTDE Guide / client interface enumerations) to Stria's mode words;
// empty when the robot can take motion commands.
std::string blockingMode(int64_t robot_mode, int64_t safety_mode) {
  switch (safety_mode) {
    case 3:
      return "protective stop";
    case 4:
      return "safety recovery";
    case 5:
    case 12:
    case 13:
      return "safeguard stop";
    case 6:
    case 7:
      return "emergency stop";
    case 8:
      return "safety violation";
    case 9:
      return "safety fault";
    default:
      break;
  }
  switch (robot_mode) {
    case -1:
      return "no controller";
    case 0:
      return "arm disconnected";
    case 1:
      return "confirm safety";
    case 2:
      return "booting";
    case 3:
      return "power off";
    case 4:
      return "brakes engaged";
    case 5:
      return "idle (brakes engaged)";
    case 6:
      return "backdrive";
    case 8:
      return "updating firmware";
    default:
      return "";  // 7 = RUNNING: powered, brakes released
  }
}

std::string numbers(const std::vector<double>& v, int decimals) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.setf(std::ios::fixed);
  s.precision(decimals);
  for (size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  return s.str();
}
std::string number(double v, int decimals) { return numbers({v}, decimals); }

bool finite(const Eigen::VectorXd& v) { return v.allFinite(); }

}  // namespace

void UrRobotOptions::check() const {
  auto port_ok = [](int p) { return p > 0 && p <= 65535; };
  if (!port_ok(rtde_port) || !port_ok(secondary_port))
    throw std::invalid_argument("UR options: ports must be in 1..65535");
  if (!(speed_limits.max_joint_deg_s > 0) || !(speed_limits.max_linear_mm_s > 0))
    throw std::invalid_argument("UR options: speed limits must be positive");
  for (double v : {rtde_frequency_hz, connect_timeout_s, data_timeout_s, joint_acceleration_deg_s2,
                   linear_acceleration_mm_s2, stop_joint_deceleration_deg_s2,
                   stop_linear_deceleration_mm_s2, motion_start_timeout_s})
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(
          "UR options: frequencies, timeouts and accelerations must be "
          "positive and finite");
  if (rtde_frequency_hz > 500) throw std::invalid_argument("UR options: RTDE above 500 Hz");
}

namespace {
ur::RtdeClientOptions rtdeOptions(const UrRobotOptions& o) {
  ur::RtdeClientOptions r;
  r.port = o.rtde_port;
  r.frequency_hz = o.rtde_frequency_hz;
  r.connect_timeout_s = o.connect_timeout_s;
  r.data_timeout_s = o.data_timeout_s;
  return r;
}
const UrRobotOptions& checked(const UrRobotOptions& o) {
  o.check();
  return o;
}
}  // namespace

UrRobot::UrRobot(std::string host, UrRobotOptions options)
    : host_(std::move(host)),
      options_(std::move(options)),
      workspace_(options_.workspace),
      rtde_(rtdeOptions(checked(options_))) {
  if (options_.model && options_.model->kinematics.dof() != 6)
    throw std::invalid_argument("UR robot at " + host_ + ": robot model '" + options_.model->name +
                                "' has " + std::to_string(options_.model->kinematics.dof()) +
                                " joints, a UR has 6");
}

UrRobot::~UrRobot() { disconnect(); }

std::string UrRobot::description() const { return "UR robot at " + host_; }

void UrRobot::connect() {
  disconnect();
  try {
    rtde_.connect(host_);
    // The first data package, so status() has joints from the start.
    const auto deadline = Clock::now() + std::chrono::duration<double>(options_.connect_timeout_s);
    while (!rtde_.latest()) {
      if (!rtde_.connected()) throw std::runtime_error("RTDE: " + rtde_.lostReason());
      if (Clock::now() > deadline) throw std::runtime_error("RTDE: no data package arrived");
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }

    ur::TcpSocket socket =
        ur::TcpSocket::connect(host_, options_.secondary_port, options_.connect_timeout_s);
    // Version handshake: the controller opens the stream with a VERSION robot message; the
    // first ROBOT_STATE follows with the kinematics info and the configuration data (sent only
    // then and after a configuration change) and the TCP offset (in every state message).
    std::string rx;
    std::string version;
    {
      std::lock_guard lock(mutex_);
      state_seen_ = false;
      controller_kinematics_.reset();
      controller_configuration_.reset();
      T_flange_tcp_.reset();
      kinematics_changed_.clear();
    }
    for (bool state = false; version.empty() || !state;) {
      const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left <= 0)
        throw std::runtime_error(
            "secondary port " + std::to_string(options_.secondary_port) +
            (version.empty() ? ": no VERSION message" : ": no robot-state message") +
            " within the timeout");
      if (socket.receive(rx, left) < 0)
        throw std::runtime_error("secondary port " + std::to_string(options_.secondary_port) +
                                 ": " + socket.error());
      ur::SecondaryMessage m;
      while ((version.empty() || !state) && ur::takeSecondaryMessage(rx, m)) {
        if (m.type == ur::kRobotState && !version.empty()) {
          handleSecondary(m);
          state = true;
          continue;
        }
        if (m.type != ur::kRobotMessage) continue;
        const ur::RobotMessage rm = ur::decodeRobotMessage(m.body);
        if (rm.kind == ur::kRobotMessageVersion) {
          version = rm.project_name + " " + std::to_string(rm.major) + "." +
                    std::to_string(rm.minor) + "." + std::to_string(rm.bugfix) + "." +
                    std::to_string(rm.build);
          std::lock_guard lock(mutex_);
          secondary_major_ = rm.major;
        }
      }
    }
    settleKinematics();
    std::lock_guard lock(mutex_);
    secondary_ = std::move(socket);
    secondary_version_ = version;
    secondary_up_ = true;
    stop_secondary_ = false;
    ever_connected_ = true;
    lost_reason_.clear();
    error_.clear();
    motion_pending_ = false;
    stopped_by_us_ = false;
    secondary_reader_ = std::thread([this, rest = std::move(rx)] { secondaryLoop(rest); });
  } catch (const std::exception& e) {
    rtde_.disconnect();
    std::lock_guard lock(mutex_);
    lost_reason_ = e.what();
    throw std::runtime_error(description() + ": cannot connect: " + e.what());
  }
}

void UrRobot::settleKinematics() {
  std::optional<ur::KinematicsInfo> info;
  std::optional<ur::ConfigurationData> config;
  bool tcp_known;
  int major;
  {
    std::lock_guard lock(mutex_);
    info = controller_kinematics_;
    config = controller_configuration_;
    tcp_known = T_flange_tcp_.has_value();
    major = secondary_major_;
  }
  kinematics_.reset();
  kinematics_source_ = "none";
  model_.clear();
  if (!tcp_known) {
    kinematics_refusal_ = "the controller's state has no TCP offset";
    throw std::runtime_error(
        "the controller's robot state carries no TCP offset (cartesian info), so its TCP poses "
        "cannot be converted to flange poses (UR software before 3.0?)");
  }
  const std::string reported = config ? ur::modelNameForRobotType(config->robot_type, major) : "";
  const RobotModel* chosen = options_.model ? &*options_.model : nullptr;
  if (chosen && !reported.empty() && chosen->vendor == "universal-robots" &&
      chosen->name != reported)
    throw std::runtime_error("the controller reports a " + reported +
                             ", the chosen robot model is " + chosen->name + "; choose " +
                             reported + " (or no model)");
  // The description to check the controller's table against, and to take joint limits from.
  std::optional<RobotModel> reference;
  if (chosen)
    reference = *chosen;
  else if (!reported.empty() && isBuiltinRobotModel(reported))
    reference = builtinRobotModel(reported);
  if (info) {
    const DhRobot dh =
        ur::dhFromKinematicsInfo(*info, reference ? &reference->kinematics : nullptr);
    if (reference) {
      const std::string mismatch = ur::dhMismatch(
          dh, reference->kinematics, options_.model_check_mm, options_.model_check_deg);
      if (!mismatch.empty())
        throw std::runtime_error(
            "the controller's calibrated kinematics are not those of a " + reference->name + " (" +
            mismatch + "); " +
            (chosen ? "choose the model of this arm" : "the controller reports a " + reported));
    }
    kinematics_ = dh;
    kinematics_source_ = "controller";
    model_ = reported.empty() && chosen ? chosen->name : reported;
    kinematics_refusal_.clear();
    return;
  }
  if (chosen) {
    kinematics_ = chosen->kinematics;
    kinematics_source_ = (chosen->source == "built-in" ? "builtin:" : "file:") +
                         (chosen->source == "built-in" ? chosen->name : chosen->source);
    model_ = chosen->name;
    kinematics_refusal_.clear();
    return;
  }
  model_ = reported;
  kinematics_refusal_ =
      "the controller sent no kinematics info (UR software before 3.6?) and no robot model was "
      "chosen (--robot-model NAME|FILE, or the device settings); no joint is planned with a "
      "guessed arm";
}

void UrRobot::disconnect() {
  {
    std::lock_guard lock(mutex_);
    stop_secondary_ = true;
    if (secondary_up_) lost_reason_ = "disconnected by Stria";
    secondary_up_ = false;
  }
  secondary_.shutdown();
  if (secondary_reader_.joinable()) secondary_reader_.join();
  {
    // No script line may be in flight on the descriptor while it is closed (numbers are reused).
    std::lock_guard send_lock(send_mutex_);
    secondary_.close();
  }
  rtde_.disconnect();
}

bool UrRobot::connected() const {
  {
    std::lock_guard lock(mutex_);
    if (!secondary_up_) return false;
  }
  return rtde_.connected();
}

std::string UrRobot::controllerVersion() const { return rtde_.controllerVersion().text(); }
std::string UrRobot::secondaryVersion() const {
  std::lock_guard lock(mutex_);
  return secondary_version_;
}

void UrRobot::secondaryLoop(std::string rx) {
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stop_secondary_) return;
    }
    std::string why;
    try {
      if (secondary_.receive(rx, 0.05) < 0) {
        why =
            "secondary port " + std::to_string(options_.secondary_port) + ": " + secondary_.error();
      } else {
        ur::SecondaryMessage m;
        while (ur::takeSecondaryMessage(rx, m)) handleSecondary(m);
      }
    } catch (const std::exception& e) {
      why = e.what();
    }
    if (!why.empty()) {
      std::lock_guard lock(mutex_);
      if (secondary_up_) lost_reason_ = why;
      secondary_up_ = false;
      return;
    }
  }
}

void UrRobot::handleSecondary(const ur::SecondaryMessage& m) {
  if (m.type == ur::kRobotState) {
    // The joints and poses come from RTDE; from here the TCP offset and what the controller says
    // about its arm.
    for (const auto& sub : ur::decodeRobotState(m.body)) {
      if (sub.type == ur::kCartesianInfo) {
        const ur::CartesianInfo c = ur::decodeCartesianInfo(sub.body);
        std::lock_guard lock(mutex_);
        if (c.tcp_offset) T_flange_tcp_ = ur::poseFromUr(*c.tcp_offset);
      } else if (sub.type == ur::kKinematicsInfoSubpackage) {
        const ur::KinematicsInfo k = ur::decodeKinematicsInfo(sub.body);
        std::lock_guard lock(mutex_);
        if (!state_seen_)
          controller_kinematics_ = k;
        else if (!controller_kinematics_ || controller_kinematics_->checksum != k.checksum)
          kinematics_changed_ =
              "the controller's kinematics changed since Stria connected (a new calibration?); "
              "reconnect before moving";
      } else if (sub.type == ur::kConfigurationDataSubpackage) {
        const ur::ConfigurationData c = ur::decodeConfigurationData(sub.body);
        std::lock_guard lock(mutex_);
        if (!state_seen_) controller_configuration_ = c;
      }
    }
    std::lock_guard lock(mutex_);
    state_seen_ = true;
    return;
  }
  if (m.type != ur::kRobotMessage) return;  // program state, safety setup ... not used
  const ur::RobotMessage rm = ur::decodeRobotMessage(m.body);
  std::string error;
  if (rm.kind == ur::kRobotMessageRuntimeException)
    error = "controller: runtime exception at script line " + std::to_string(rm.line) +
            ", column " + std::to_string(rm.column) + ": " + rm.text;
  // Levels 3 violation and 4 fault; the developer levels (128+) carry the same low bits.
  else if (rm.kind == ur::kRobotMessageErrorCode && (rm.report_level & 0x7f) >= 3 &&
           (rm.report_level & 0x7f) <= 4)
    error = "controller: error C" + std::to_string(rm.code) + "A" + std::to_string(rm.argument) +
            (rm.text.empty() ? "" : ": " + rm.text);
  if (error.empty()) return;
  std::lock_guard lock(mutex_);
  error_ = error;
  motion_pending_ = false;
}

RobotStatus UrRobot::status() {
  RobotStatus st;
  const auto data = rtde_.latest();
  std::lock_guard lock(mutex_);
  st.error = error_;
  st.connected = secondary_up_ && rtde_.connected();
  if (data) {
    try {
      const auto q = data->reals("actual_q");
      st.joints = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
      // The controller reports its TCP; Stria's poses are the flange's.
      st.T_base_flange = ur::poseFromUr(data->reals("actual_TCP_pose")) *
                         T_flange_tcp_.value_or(Pose::Identity()).inverse();
    } catch (const std::exception& e) {
      st.error = e.what();
    }
  }
  if (!st.connected || !data) {
    st.connected = false;
    st.mode = "disconnected";
    motion_pending_ = false;
    if (st.error.empty() && ever_connected_) {
      const std::string why = lost_reason_.empty() ? rtde_.lostReason() : lost_reason_;
      st.error = description() + ": disconnected" + (why.empty() ? "" : " (" + why + ")");
    }
    return st;
  }
  const int64_t robot_mode = data->integer("robot_mode");
  const int64_t safety_mode = data->integer("safety_mode");
  const int64_t runtime_state = data->integer("runtime_state");
  bool moving_now = runtime_state == 2 /* PLAYING */;
  if (data->values.count("actual_qd")) {
    const auto qd = data->reals("actual_qd");
    for (double v : qd) moving_now |= std::abs(v) > options_.moving_joint_speed_deg_s * kDeg;
  }
  if (motion_pending_) {
    const double since = std::chrono::duration<double>(Clock::now() - motion_sent_).count();
    if ((moving_now && data->received > motion_sent_) || since > options_.motion_start_timeout_s)
      motion_pending_ = false;
  }
  st.moving = moving_now || motion_pending_;
  const std::string blocked = blockingMode(robot_mode, safety_mode);
  if (!blocked.empty())
    st.mode = blocked;
  else if (st.moving)
    st.mode = "moving";
  else
    st.mode = stopped_by_us_ ? "stopped" : "idle";
  return st;
}

void UrRobot::setWorkspace(const WorkspaceBox& box) {
  if (!(box.min.array() <= box.max.array()).all())
    throw std::invalid_argument(description() + ": workspace box min must be <= max");
  workspace_ = box;
}

void UrRobot::refuse(const std::string& why) {
  {
    std::lock_guard lock(mutex_);
    error_ = why;
  }
  throw std::runtime_error(description() + ": " + why);
}

void UrRobot::requireReady(const char* what) {
  if (!connected()) {
    std::string why;
    {
      std::lock_guard lock(mutex_);
      why = lost_reason_.empty() ? rtde_.lostReason() : lost_reason_;
    }
    refuse(std::string(what) + ": disconnected" + (why.empty() ? "" : " (" + why + ")") +
           "; nothing was sent (call connect())");
  }
  const RobotStatus st = status();
  if (st.mode != "idle" && st.mode != "moving" && st.mode != "stopped")
    refuse(std::string(what) + ": the robot is in '" + st.mode + "'; nothing was sent");
}

void UrRobot::sendLine(const std::string& line) {
  std::lock_guard send_lock(send_mutex_);
  try {
    secondary_.sendAll(line);
  } catch (const std::exception& e) {
    {
      std::lock_guard lock(mutex_);
      secondary_up_ = false;
      lost_reason_ = e.what();
    }
    refuse(std::string("disconnected while sending (") + e.what() + ")");
  }
}

void UrRobot::sendUncheckedScript(const std::string& script) {
  requireReady("script");
  sendLine(script.empty() || script.back() != '\n' ? script + "\n" : script);
}

const DhRobot& UrRobot::kinematics() const {
  if (!kinematics_)
    throw std::runtime_error(description() +
                             ": no kinematics to plan with: " + kinematics_refusal_);
  return *kinematics_;
}
std::string UrRobot::kinematicsSource() const { return kinematics_source_; }
std::string UrRobot::model() const { return model_; }
Pose UrRobot::tcpOffset() const {
  std::lock_guard lock(mutex_);
  return T_flange_tcp_.value_or(Pose::Identity());
}
std::optional<ur::KinematicsInfo> UrRobot::controllerKinematics() const {
  std::lock_guard lock(mutex_);
  return controller_kinematics_;
}
const DhRobot& UrRobot::plannable(const char* what) {
  if (!kinematics_)
    refuse(std::string(what) + ": no kinematics to plan with: " + kinematics_refusal_ +
           "; nothing was sent");
  std::string changed;
  {
    std::lock_guard lock(mutex_);
    changed = kinematics_changed_;
  }
  if (!changed.empty()) refuse(std::string(what) + ": " + changed + "; nothing was sent");
  return *kinematics_;
}

void UrRobot::moveJoints(const Eigen::VectorXd& q, double joint_speed_deg_s) {
  const DhRobot& kin = plannable("moveJoints");
  if (q.size() != kin.dof())
    refuse("moveJoints: expected " + std::to_string(kin.dof()) + " joints, got " +
           std::to_string(q.size()));
  if (!finite(q) || !std::isfinite(joint_speed_deg_s) || joint_speed_deg_s <= 0)
    refuse("moveJoints: joints and speed must be finite, the speed positive");
  if (!kin.withinLimits(q)) refuse("moveJoints: target outside the joint limits");
  const Eigen::Vector3d p = kin.forward(q).translation();
  if ((p.array() < workspace_.min.array()).any() || (p.array() > workspace_.max.array()).any())
    refuse("moveJoints: flange target outside the workspace box");
  requireReady("moveJoints");
  const Eigen::VectorXd q_now = status().joints;
  if (q_now.size() != q.size()) refuse("moveJoints: no joint reading from the controller yet");
  if (auto hit = jointPathKeepOutHit(workspace_.keep_out, kin, q_now, q, {}))
    refuse("moveJoints: " + *hit);
  const double v = std::min(joint_speed_deg_s, options_.speed_limits.max_joint_deg_s) * kDeg;
  const double a = options_.joint_acceleration_deg_s2 * kDeg;
  const std::vector<double> target(q.data(), q.data() + q.size());
  {
    std::lock_guard lock(mutex_);
    motion_pending_ = true;
    motion_sent_ = Clock::now();
    stopped_by_us_ = false;
    last_move_linear_ = false;
    error_.clear();
  }
  sendLine("movej([" + numbers(target, 10) + "], a=" + number(a, 6) + ", v=" + number(v, 6) +
           ")\n");
}

void UrRobot::moveLinear(const Pose& T_base_flange, double speed_mm_s) {
  if (!T_base_flange.matrix().allFinite() || !std::isfinite(speed_mm_s) || speed_mm_s <= 0)
    refuse("moveLinear: pose and speed must be finite, the speed positive");
  const DhRobot& kin = plannable("moveLinear");
  requireReady("moveLinear");
  const RobotStatus now = status();
  const ReachResult reach = checkReach(kin, T_base_flange, now.joints, workspace_);
  if (!reach.reachable) refuse("moveLinear: " + reach.message);
  if (auto hit = linearPathKeepOutHit(workspace_.keep_out, now.T_base_flange, T_base_flange, {}))
    refuse("moveLinear: " + *hit);
  const double v = std::min(speed_mm_s, options_.speed_limits.max_linear_mm_s) / 1000;
  const double a = options_.linear_acceleration_mm_s2 / 1000;
  {
    std::lock_guard lock(mutex_);
    motion_pending_ = true;
    motion_sent_ = Clock::now();
    stopped_by_us_ = false;
    last_move_linear_ = true;
    error_.clear();
  }
  // movel moves the controller's TCP: the flange target times the active TCP offset.
  // 1e-9 m and 1e-10 rad: well below the controller's resolution.
  const std::vector<double> pose = ur::poseToUr(T_base_flange * tcpOffset());
  sendLine("movel(p[" + numbers({pose[0], pose[1], pose[2]}, 9) + "," +
           numbers({pose[3], pose[4], pose[5]}, 10) + "], a=" + number(a, 6) +
           ", v=" + number(v, 6) + ")\n");
}

void UrRobot::stop() {
  if (!connected()) {
    std::lock_guard lock(mutex_);
    error_ = "stop: not sent, disconnected from " + host_;
    return;
  }
  bool linear;
  {
    std::lock_guard lock(mutex_);
    linear = last_move_linear_;
    motion_pending_ = false;
    stopped_by_us_ = true;
  }
  try {
    if (linear)
      sendLine("stopl(" + number(options_.stop_linear_deceleration_mm_s2 / 1000, 6) + ")\n");
    else
      sendLine("stopj(" + number(options_.stop_joint_deceleration_deg_s2 * kDeg, 6) + ")\n");
  } catch (const std::runtime_error&) {
    // refuse() recorded the failure in status().error; stop() itself does not throw.
  }
}

}  // namespace stria::devices
