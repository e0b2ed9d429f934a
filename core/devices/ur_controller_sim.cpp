#include "core/devices/ur_controller_sim.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <functional>
#include <list>
#include <locale>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/devices/ur_kinematics.h"
#include "core/devices/ur_robot.h"
#include "core/devices/ur_rtde.h"

namespace stria::devices {

using Clock = std::chrono::steady_clock;
using ur::RtdeType;
using ur::RtdeValue;
constexpr double kDeg = M_PI / 180.0;

namespace {

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
Clock::duration toDuration(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// What the backend reports at one instant, plus rates from the previous sample of the same
// connection.
struct Sample {
  double t = 0;  // s since the controller started
  bool connected = false, moving = false;
  std::string mode;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6), qd = Eigen::VectorXd::Zero(6);
  Pose T = Pose::Identity();
  Eigen::Matrix<double, 6, 1> tcp_speed = Eigen::Matrix<double, 6, 1>::Zero();  // m/s, rad/s
};

int32_t safetyMode(const Sample& s) {
  if (s.mode.find("emergency") != std::string::npos) return 7;  // ROBOT_EMERGENCY_STOP
  if (s.mode.find("protective") != std::string::npos) return 3;
  return 1;  // NORMAL
}
int32_t robotMode(const Sample& s) { return s.connected ? 7 : 3; }  // RUNNING / POWER_OFF

std::vector<double> toVector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// The output variables the simulator knows, with the controller's types.
struct OutputVariable {
  const char* name;
  RtdeType type;
  std::function<RtdeValue(const Sample&)> value;
};
const std::vector<OutputVariable>& outputVariables() {
  static const std::vector<OutputVariable> vars = {
      {"timestamp", RtdeType::Double, [](const Sample& s) { return RtdeValue::real(s.t); }},
      {"actual_q", RtdeType::Vector6d,
       [](const Sample& s) { return RtdeValue::vector(RtdeType::Vector6d, toVector(s.q)); }},
      {"target_q", RtdeType::Vector6d,
       [](const Sample& s) { return RtdeValue::vector(RtdeType::Vector6d, toVector(s.q)); }},
      {"actual_qd", RtdeType::Vector6d,
       [](const Sample& s) { return RtdeValue::vector(RtdeType::Vector6d, toVector(s.qd)); }},
      {"target_qd", RtdeType::Vector6d,
       [](const Sample& s) { return RtdeValue::vector(RtdeType::Vector6d, toVector(s.qd)); }},
      {"actual_TCP_pose", RtdeType::Vector6d,
       [](const Sample& s) { return RtdeValue::vector(RtdeType::Vector6d, ur::poseToUr(s.T)); }},
      {"target_TCP_pose", RtdeType::Vector6d,
       [](const Sample& s) { return RtdeValue::vector(RtdeType::Vector6d, ur::poseToUr(s.T)); }},
      {"actual_TCP_speed", RtdeType::Vector6d,
       [](const Sample& s) {
         return RtdeValue::vector(RtdeType::Vector6d, toVector(s.tcp_speed));
       }},
      {"robot_mode", RtdeType::Int32,
       [](const Sample& s) { return RtdeValue::integer(RtdeType::Int32, robotMode(s)); }},
      {"safety_mode", RtdeType::Int32,
       [](const Sample& s) { return RtdeValue::integer(RtdeType::Int32, safetyMode(s)); }},
      {"safety_status", RtdeType::Int32,
       [](const Sample& s) { return RtdeValue::integer(RtdeType::Int32, safetyMode(s)); }},
      {"runtime_state", RtdeType::Uint32,
       [](const Sample& s) {
         return RtdeValue::integer(RtdeType::Uint32, s.moving ? 2 : 1);  // PLAYING / STOPPED
       }},
      {"joint_mode", RtdeType::Vector6Int32,
       [](const Sample&) {
         return RtdeValue::integers6(RtdeType::Vector6Int32, std::vector<int64_t>(6, 253));
       }},
      {"speed_scaling", RtdeType::Double, [](const Sample&) { return RtdeValue::real(1.0); }},
      {"target_speed_fraction", RtdeType::Double,
       [](const Sample&) { return RtdeValue::real(1.0); }},
      {"robot_status_bits", RtdeType::Uint32,
       [](const Sample& s) {
         return RtdeValue::integer(RtdeType::Uint32, (s.connected ? 1 : 0) | (s.moving ? 2 : 0));
       }},
      {"safety_status_bits", RtdeType::Uint32,
       [](const Sample& s) {
         return RtdeValue::integer(RtdeType::Uint32, safetyMode(s) == 1 ? 1 : 0);
       }},
      {"actual_digital_input_bits", RtdeType::Uint64,
       [](const Sample&) { return RtdeValue::unsigned64(0); }},
      {"actual_digital_output_bits", RtdeType::Uint64,
       [](const Sample&) { return RtdeValue::unsigned64(0); }},
  };
  return vars;
}
const OutputVariable* findOutput(const std::string& name) {
  for (const auto& v : outputVariables())
    if (name == v.name) return &v;
  return nullptr;
}

std::vector<std::string> splitCommas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// ---- URScript subset ----------------------------------------------------------------------------

struct ScriptError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Call {
  std::string name;
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> named;
};

// "name(arg, [..], p[..], k=v)" -> Call; nullopt when the line is not a single call.
std::optional<Call> parseCall(const std::string& text) {
  const std::string s = trim(text);
  size_t i = 0;
  while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_')) ++i;
  if (i == 0 || i >= s.size() || s[i] != '(' || s.back() != ')') return std::nullopt;
  Call c;
  c.name = s.substr(0, i);
  const std::string inner = s.substr(i + 1, s.size() - i - 2);
  std::vector<std::string> args;
  int depth = 0;
  std::string cur;
  for (char ch : inner) {
    if (ch == '[' || ch == '(') ++depth;
    if (ch == ']' || ch == ')') --depth;
    if (depth < 0) return std::nullopt;
    if (ch == ',' && depth == 0) {
      args.push_back(trim(cur));
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (depth != 0) return std::nullopt;
  if (!trim(cur).empty() || !args.empty()) args.push_back(trim(cur));
  for (const auto& a : args) {
    const auto eq = a.find('=');
    if (eq != std::string::npos && a.find('[') == std::string::npos)
      c.named.emplace_back(trim(a.substr(0, eq)), trim(a.substr(eq + 1)));
    else if (c.named.empty())
      c.positional.push_back(a);
    else
      return std::nullopt;  // positional after named
  }
  return c;
}

double parseNumber(const std::string& s) {
  std::istringstream in(trim(s));
  in.imbue(std::locale::classic());
  double v;
  if (!(in >> v) || !in.eof() || !std::isfinite(v))
    throw ScriptError("'" + s + "' is not a number");
  return v;
}

// "[a,b,...]" or "p[a,b,...]" -> numbers; `is_pose` tells which.
std::vector<double> parseList(const std::string& text, bool& is_pose) {
  std::string s = trim(text);
  is_pose = !s.empty() && s[0] == 'p';
  if (is_pose) s = trim(s.substr(1));
  if (s.size() < 2 || s.front() != '[' || s.back() != ']')
    throw ScriptError("'" + text + "' is not a list or a pose");
  std::vector<double> v;
  for (const auto& item : splitCommas(s.substr(1, s.size() - 2))) v.push_back(parseNumber(item));
  if (v.size() != 6) throw ScriptError("'" + text + "' does not have 6 values");
  return v;
}

// The argument at `index` or named `name`, or nullopt.
std::optional<std::string> argument(const Call& c, size_t index, const std::string& name) {
  for (const auto& [k, v] : c.named)
    if (k == name) return v;
  if (index < c.positional.size()) return c.positional[index];
  return std::nullopt;
}

bool isMotion(const std::string& name) {
  return name == "movej" || name == "movel" || name == "stopj" || name == "stopl";
}

}  // namespace

// ---- the simulator ------------------------------------------------------------------------------

struct UrControllerSim::Impl {
  struct Connection {
    ur::TcpSocket socket;
    std::thread thread;
    std::atomic<bool> done{false};
  };

  Robot& backend;
  UrControllerSimOptions options;
  Clock::time_point t0 = Clock::now();
  std::unique_ptr<ur::TcpListener> rtde_listener, secondary_listener;
  std::thread rtde_accept, secondary_accept;
  std::atomic<bool> running{true};

  mutable std::mutex connections_mutex;
  std::list<std::unique_ptr<Connection>> connections;
  std::mutex backend_mutex;  // the backend is called from every connection thread
  mutable std::mutex log_mutex;
  std::vector<std::string> lines;

  Impl(Robot& b, UrControllerSimOptions o) : backend(b), options(std::move(o)) {}

  uint64_t micros() const {
    return static_cast<uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - t0).count());
  }

  Sample sample(const Sample* previous) {
    RobotStatus st;
    {
      std::lock_guard lock(backend_mutex);
      st = backend.status();
    }
    Sample s;
    s.t = seconds(Clock::now() - t0);
    s.connected = st.connected;
    s.moving = st.moving;
    s.mode = st.mode;
    if (st.joints.size() == 6) s.q = st.joints;
    s.T = st.T_base_flange * options.tcp_offset;  // the controller reports its TCP
    if (previous && s.t > previous->t) {
      const double dt = s.t - previous->t;
      s.qd = (s.q - previous->q) / dt;
      s.tcp_speed.head<3>() = (s.T.translation() - previous->T.translation()) / 1000 / dt;
      const Eigen::AngleAxisd w(s.T.linear() * previous->T.linear().transpose());
      s.tcp_speed.tail<3>() = w.axis() * w.angle() / dt;
    }
    return s;
  }

  void accept(ur::TcpListener& listener, void (Impl::*serve)(Connection&)) {
    while (running) {
      auto socket = listener.accept(0.05);
      if (!socket) continue;
      std::lock_guard lock(connections_mutex);
      // Joins finished connections as new ones come, so the list stays short.
      for (auto it = connections.begin(); it != connections.end();) {
        if ((*it)->done) {
          (*it)->thread.join();
          it = connections.erase(it);
        } else {
          ++it;
        }
      }
      if (!running) break;
      auto c = std::make_unique<Connection>();
      c->socket = std::move(*socket);
      Connection* raw = c.get();
      c->thread = std::thread([this, serve, raw] {
        try {
          (this->*serve)(*raw);
        } catch (const std::exception&) {
          // A malformed or broken stream ends this connection only.
        }
        raw->done = true;
      });
      connections.push_back(std::move(c));
    }
  }

  // ---- RTDE ----

  void serveRtde(Connection& c) {
    using ur::RtdeCommand;
    std::string rx;
    int protocol = 1;
    std::vector<const OutputVariable*> recipe;
    double period = 1.0 / 125;
    bool started = false;
    uint8_t recipe_id = 0;
    Clock::time_point next_tick;
    std::optional<Sample> previous;
    auto reply = [&](RtdeCommand type, const std::string& payload) {
      c.socket.sendAll(ur::encodeRtdePacket(type, payload));
    };
    auto text = [&](const std::string& message, ur::RtdeWarningLevel level) {
      if (protocol >= 2)
        reply(RtdeCommand::TextMessage, ur::encodeRtdeTextMessage({message, "URControl", level}));
    };
    while (running) {
      double wait = 0.05;
      if (started) wait = std::min(wait, std::max(0.0, seconds(next_tick - Clock::now())));
      if (c.socket.receive(rx, wait) < 0) return;
      ur::RtdePacket p;
      while (ur::takeRtdePacket(rx, p)) {
        ur::ByteReader r(p.payload, "RTDE request");
        switch (static_cast<RtdeCommand>(p.type)) {
          case RtdeCommand::RequestProtocolVersion: {
            const int requested = r.u16();
            const bool ok = requested == 1 || requested == 2;
            if (ok) protocol = requested;
            reply(RtdeCommand::RequestProtocolVersion, ur::ByteWriter().u8(ok ? 1 : 0).bytes());
            break;
          }
          case RtdeCommand::GetUrcontrolVersion:
            reply(RtdeCommand::GetUrcontrolVersion,
                  ur::ByteWriter()
                      .u32(static_cast<uint32_t>(options.version_major))
                      .u32(static_cast<uint32_t>(options.version_minor))
                      .u32(static_cast<uint32_t>(options.version_bugfix))
                      .u32(static_cast<uint32_t>(options.version_build))
                      .bytes());
            break;
          case RtdeCommand::ControlPackageSetupOutputs: {
            double frequency = 125;
            if (protocol >= 2) frequency = r.f64();
            const std::vector<std::string> names = splitCommas(r.rest());
            std::vector<const OutputVariable*> found;
            std::string types;
            for (const auto& n : names) {
              const OutputVariable* v = findOutput(n);
              found.push_back(v);
              types += (types.empty() ? "" : ",") +
                       (v ? ur::rtdeTypeName(v->type) : std::string("NOT_FOUND"));
            }
            const bool ok = !names.empty() && frequency > 0 &&
                            std::find(found.begin(), found.end(), nullptr) == found.end();
            if (ok) {
              recipe = found;
              recipe_id = 1;
              period = 1.0 / std::min(frequency, options.max_frequency_hz);
            }
            if (frequency <= 0)
              text("output frequency must be positive", ur::RtdeWarningLevel::Error);
            reply(RtdeCommand::ControlPackageSetupOutputs,
                  ur::ByteWriter().u8(ok ? 1 : 0).raw(types).bytes());
            break;
          }
          case RtdeCommand::ControlPackageSetupInputs: {
            std::string types;
            for (size_t i = 0; i < splitCommas(r.rest()).size(); ++i)
              types += std::string(i ? "," : "") + "NOT_FOUND";
            reply(RtdeCommand::ControlPackageSetupInputs,
                  ur::ByteWriter().u8(0).raw(types).bytes());
            break;
          }
          case RtdeCommand::ControlPackageStart:
            started = !recipe.empty();
            next_tick = Clock::now();
            reply(RtdeCommand::ControlPackageStart, ur::ByteWriter().u8(started ? 1 : 0).bytes());
            break;
          case RtdeCommand::ControlPackagePause:
            started = false;
            reply(RtdeCommand::ControlPackagePause, ur::ByteWriter().u8(1).bytes());
            break;
          case RtdeCommand::TextMessage:
            break;  // a client's log line; nothing to do
          default:
            text("unknown RTDE command " + std::to_string(p.type), ur::RtdeWarningLevel::Error);
            break;
        }
      }
      const auto now = Clock::now();
      if (started && now >= next_tick) {
        const Sample s = sample(previous ? &*previous : nullptr);
        previous = s;
        ur::ByteWriter w;
        w.u8(recipe_id);
        for (const OutputVariable* v : recipe) ur::encodeRtdeValue(w, v->value(s));
        reply(RtdeCommand::DataPackage, w.bytes());
        next_tick += toDuration(period);
        if (next_tick < now) next_tick = now + toDuration(period);  // fell behind: no burst
      }
    }
  }

  // ---- secondary ----

  std::string robotState(const Sample& s, bool first) {
    std::vector<ur::RobotStateSubpackageData> subs;
    ur::ByteWriter mode;
    mode.u64(micros())
        .u8(1)                                   // real robot connected
        .u8(1)                                   // real robot enabled
        .u8(s.connected ? 1 : 0)                 // power on
        .u8(safetyMode(s) == 7 ? 1 : 0)          // emergency stopped
        .u8(safetyMode(s) == 3 ? 1 : 0)          // protective stopped
        .u8(s.moving ? 1 : 0)                    // program running
        .u8(0)                                   // program paused
        .u8(static_cast<uint8_t>(robotMode(s)))  // robot mode
        .u8(0)                                   // control mode: position
        .f64(1)
        .f64(1)
        .f64(1)
        .u8(0);
    subs.push_back({ur::kRobotModeData, mode.bytes()});
    ur::ByteWriter joints;
    for (int j = 0; j < 6; ++j)
      joints.f64(s.q[j]).f64(s.q[j]).f64(s.qd[j]).f32(0).f32(48).f32(30).f32(0).u8(253);
    subs.push_back({ur::kJointData, joints.bytes()});
    subs.push_back({ur::kCartesianInfo,
                    ur::encodeCartesianInfo(ur::poseToUr(s.T), ur::poseToUr(options.tcp_offset))});
    if (first) {
      std::lock_guard lock(backend_mutex);
      const DhRobot& dh = backend.kinematics();
      if (options.send_kinematics_info)
        subs.push_back({ur::kKinematicsInfoSubpackage,
                        ur::encodeKinematicsInfo(ur::kinematicsInfoFromDh(dh))});
      ur::ConfigurationData c;
      const ur::KinematicsInfo k = ur::kinematicsInfoFromDh(dh);
      for (size_t i = 0; i < 6; ++i) {
        c.joint_min[i] = dh.joints()[i].min_rad;
        c.joint_max[i] = dh.joints()[i].max_rad;
      }
      c.a = k.a;
      c.d = k.d;
      c.alpha = k.alpha;
      c.theta = k.theta;
      c.masterboard_version = 6;
      c.controller_box_type = 4;
      c.robot_type = ur::robotTypeForModelName(options.robot_model).value_or(0);
      c.robot_sub_type = 3;
      subs.push_back({ur::kConfigurationDataSubpackage, ur::encodeConfigurationData(c)});
    }
    return ur::encodeRobotState(subs);
  }

  // Runs one interpreted call; throws ScriptError / std::exception with the reason.
  void execute(const Call& c) {
    const auto speed = [&](size_t index, double fallback) {
      const auto v = argument(c, index, "v");
      return v ? parseNumber(*v) : fallback;
    };
    std::lock_guard lock(backend_mutex);
    if (c.name == "stopj" || c.name == "stopl") {
      backend.stop();
      return;
    }
    const auto target_text = argument(c, 0, "q");
    const auto pose_text = target_text ? target_text : argument(c, 0, "pose");
    if (!pose_text) throw ScriptError(c.name + ": no target");
    bool is_pose = false;
    const std::vector<double> target = parseList(*pose_text, is_pose);
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(target.data(), 6);
    if (c.name == "movej") {
      const double v = speed(2, 1.05);  // rad/s
      Eigen::VectorXd joints = q;
      if (is_pose) {
        const auto ik = backend.kinematics().inverse(
            ur::poseFromUr(target) * options.tcp_offset.inverse(), backend.status().joints);
        if (!ik) throw ScriptError("movej: no inverse kinematics solution for the pose");
        joints = *ik;
      }
      backend.moveJoints(joints, v / kDeg);
    } else {                            // movel
      const double v = speed(2, 0.25);  // m/s
      // movel moves the TCP; the backend moves the flange.
      const Pose T = is_pose ? ur::poseFromUr(target) * options.tcp_offset.inverse()
                             : backend.kinematics().forward(q);
      backend.moveLinear(T, v * 1000);
    }
  }

  // One statement or a whole program; returns the runtime exception to send (empty when fine).
  struct Failure {
    int line = 0;
    std::string text;
  };
  std::optional<Failure> run(const std::vector<std::string>& statements, bool program) {
    std::optional<Call> motion;
    int motion_line = 0;
    for (size_t i = 0; i < statements.size(); ++i) {
      const int line = static_cast<int>(i) + (program ? 2 : 1);  // after "def ...:"
      const std::string s = trim(statements[i]);
      if (s.empty() || s[0] == '#') continue;
      const auto call = parseCall(s);
      if (!call || !isMotion(call->name))
        return Failure{line, "not interpretable by the Stria UR controller simulator: '" + s +
                                 "' (it runs movej, movel, stopj, stopl)"};
      if (motion) return Failure{line, "the simulator runs programs with one motion command only"};
      motion = call;
      motion_line = line;
    }
    if (!motion) return std::nullopt;
    try {
      execute(*motion);
    } catch (const std::exception& e) {
      return Failure{motion_line, motion->name + ": " + e.what()};
    }
    return std::nullopt;
  }

  void serveSecondary(Connection& c) {
    c.socket.sendAll(ur::encodeVersionMessage(micros(), "URControl", options.version_major,
                                              options.version_minor, options.version_bugfix,
                                              options.version_build, "simulated"));
    std::string rx;
    auto next_state = Clock::now();
    std::optional<Sample> previous;
    // A def/sec program being received: its body and block depth.
    bool in_program = false;
    int depth = 0;
    std::vector<std::string> body;
    while (running) {
      const double wait = std::min(0.05, std::max(0.0, seconds(next_state - Clock::now())));
      if (c.socket.receive(rx, wait) < 0) return;
      for (size_t nl; (nl = rx.find('\n')) != std::string::npos;) {
        const std::string line = trim(rx.substr(0, nl));
        rx.erase(0, nl + 1);
        if (line.empty()) continue;
        {
          std::lock_guard lock(log_mutex);
          lines.push_back(line);
        }
        std::optional<Failure> failure;
        const bool opens =
            line.back() == ':' && (line.rfind("def ", 0) == 0 || line.rfind("sec ", 0) == 0 ||
                                   line.rfind("if ", 0) == 0 || line.rfind("while ", 0) == 0 ||
                                   line.rfind("thread ", 0) == 0 || line.rfind("for ", 0) == 0);
        if (!in_program) {
          if (opens && (line.rfind("def ", 0) == 0 || line.rfind("sec ", 0) == 0)) {
            in_program = true;
            depth = 1;
            body.clear();
            continue;
          }
          failure = run({line}, false);
        } else {
          if (opens) ++depth;
          if (line == "end") --depth;
          if (depth > 0) {
            body.push_back(line);
            continue;
          }
          in_program = false;
          failure = run(body, true);
        }
        if (failure) {
          c.socket.sendAll(
              ur::encodeRuntimeExceptionMessage(micros(), failure->line, 0, failure->text));
        }
      }
      if (Clock::now() >= next_state) {
        const bool first = !previous;
        const Sample s = sample(previous ? &*previous : nullptr);
        previous = s;
        c.socket.sendAll(robotState(s, first));
        next_state += toDuration(options.state_period_s);
        if (next_state < Clock::now())
          next_state = Clock::now() + toDuration(options.state_period_s);
      }
    }
  }

  void closeConnections(bool join) {
    std::lock_guard lock(connections_mutex);
    for (auto& c : connections) c->socket.shutdown();
    if (!join) return;
    for (auto& c : connections)
      if (c->thread.joinable()) c->thread.join();
    connections.clear();
  }
};

UrControllerSim::UrControllerSim(Robot& backend, UrControllerSimOptions options)
    : impl_(std::make_unique<Impl>(backend, std::move(options))) {
  if (backend.kinematics().dof() != 6)
    throw std::invalid_argument("UR controller simulator: the backend robot has " +
                                std::to_string(backend.kinematics().dof()) + " joints, not 6");
  if (!(impl_->options.max_frequency_hz > 0) || !(impl_->options.state_period_s > 0))
    throw std::invalid_argument("UR controller simulator: frequency and period must be positive");
  impl_->rtde_listener =
      std::make_unique<ur::TcpListener>(impl_->options.bind_address, impl_->options.rtde_port);
  impl_->secondary_listener =
      std::make_unique<ur::TcpListener>(impl_->options.bind_address, impl_->options.secondary_port);
  Impl* impl = impl_.get();
  impl_->rtde_accept =
      std::thread([impl] { impl->accept(*impl->rtde_listener, &Impl::serveRtde); });
  impl_->secondary_accept =
      std::thread([impl] { impl->accept(*impl->secondary_listener, &Impl::serveSecondary); });
}

UrControllerSim::~UrControllerSim() { stop(); }

void UrControllerSim::stop() {
  if (!impl_->running.exchange(false)) return;
  if (impl_->rtde_accept.joinable()) impl_->rtde_accept.join();
  if (impl_->secondary_accept.joinable()) impl_->secondary_accept.join();
  impl_->closeConnections(true);
  impl_->rtde_listener.reset();
  impl_->secondary_listener.reset();
}

void UrControllerSim::dropConnections() { impl_->closeConnections(false); }

int UrControllerSim::openConnections() const {
  std::lock_guard lock(impl_->connections_mutex);
  return static_cast<int>(std::count_if(impl_->connections.begin(), impl_->connections.end(),
                                        [](const auto& c) { return !c->done; }));
}

UrControllerSimPorts UrControllerSim::ports() const {
  UrControllerSimPorts p;
  if (impl_->rtde_listener) p.rtde = impl_->rtde_listener->port();
  if (impl_->secondary_listener) p.secondary = impl_->secondary_listener->port();
  return p;
}

int UrControllerSim::scriptLinesReceived() const {
  std::lock_guard lock(impl_->log_mutex);
  return static_cast<int>(impl_->lines.size());
}
std::vector<std::string> UrControllerSim::scriptLines() const {
  std::lock_guard lock(impl_->log_mutex);
  return impl_->lines;
}
}  // namespace stria::devices
