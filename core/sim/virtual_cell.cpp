#include "core/sim/virtual_cell.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include "core/devices/host_clock.h"
#include "core/sim/galvo_sim.h"
#include "core/sim/renderer.h"
#include "core/sim/rig_collision.h"
#include "core/sim/robot_sim.h"
#include "core/sim/scene.h"
#include "core/sim/view_plan.h"

namespace stria::sim {
using namespace stria::devices;  // the interfaces this file implements
// Everything the four devices share, under one mutex: the camera renders the robot's and the
// galvo's current state.
struct VirtualCell::State {
  Rig rig;
  VirtualCellOptions options;
  Renderer renderer;
  RobotSim robot;
  GalvoSim galvo;
  std::mutex mutex;
  bool board_mounted = true;
  // Camera settings.
  double exposure_us = 10000, gain_db = 0;
  uint64_t frame_id = 0;
  // Galvo and laser.
  double voltage = 0;
  LaserSheet sheet;
  bool laser_on = false;
  double laser_power = 1.0;
  // Robot motion: joint-space interpolation from q_from to q_to over [t0, t0 + duration].
  bool moving = false;
  Eigen::VectorXd q_from, q_to;
  double t0 = 0, duration = 0;
  std::string robot_error;
  std::string robot_mode = "idle";
  // Settling after a move (the robot description's SettlingDynamics): the joints ring about
  // ring_q along ring_dir from ring_t0 on, while the controller already reports "not moving".
  bool ringing = false;
  Eigen::VectorXd ring_q, ring_dir;
  double ring_t0 = 0;
  std::mt19937_64 ring_rng;
  int moves_total = 0, moves_unscoped = 0;
  // The static part of the last rendered scene, kept while nothing in it moves.
  std::optional<StaticScene> cached_scene;
  Pose cached_flange = Pose::Identity();
  bool cached_board = false;

  State(Rig r, VirtualCellOptions o)
      : rig(std::move(r)),
        options(o),
        renderer(rig.camera),
        robot(rig.robot, o.seed * 17 + 1),
        galvo(rig, o.seed * 31 + 7),
        ring_rng(o.seed * 53 + 11) {
    robot.setRepeatabilityEnabled(o.noise);
    galvo.setJitterEnabled(o.noise);
    exposure_us = o.nominal_exposure_us;
    sheet = galvo.command(0.0);
  }

  // Advances the motion to now; the caller holds the mutex.
  void updateMotion() {
    if (!moving) return;
    const double t = duration > 0 ? (hostSeconds() - t0) / duration : 1.0;
    if (t >= 1.0) {
      robot.arriveAt(q_to);
      moving = false;
      robot_mode = "idle";
      startRinging(q_to, t0 + duration);
    }
  }
  // The arm rings after it stops (a damped oscillation in a random joint-space direction).
  void startRinging(const Eigen::VectorXd& q, double from_s) {
    const SettlingDynamics& d = rig.robot.settling;
    ringing = d.enabled();
    if (!ringing) return;
    std::normal_distribution<double> n(0.0, 1.0);
    ring_dir = Eigen::VectorXd(q.size());
    for (Eigen::Index i = 0; i < q.size(); ++i) ring_dir[i] = n(ring_rng);
    ring_dir.normalize();
    ring_q = q;
    ring_t0 = from_s;
  }
  // Joints and true flange now (mid-motion: smooth-step interpolation, no repeatability; after
  // it: the arrival with its repeatability, plus the ringing while it lasts).
  std::pair<Eigen::VectorXd, Pose> currentTrue() {
    updateMotion();
    if (!moving && ringing) {
      const SettlingDynamics& d = rig.robot.settling;
      const double dt = hostSeconds() - ring_t0;
      if (dt > 12 * d.time_constant_s) {
        ringing = false;
      } else {
        const double a = d.amplitude_deg * M_PI / 180.0 * std::exp(-dt / d.time_constant_s) *
                         std::sin(2 * M_PI * d.frequency_hz * dt);
        const Eigen::VectorXd q = ring_q + a * ring_dir;
        // The repeatability offset of this arrival stays with the flange while it rings.
        const Pose offset =
            rig.robot.truth.forward(ring_q).inverse() * robot.state().T_base_flange_true;
        return {q, rig.robot.truth.forward(q) * offset};
      }
    }
    if (!moving) return {robot.state().joints, robot.state().T_base_flange_true};
    const double t = std::clamp((hostSeconds() - t0) / duration, 0.0, 1.0);
    const double s = t * t * (3 - 2 * t);
    const Eigen::VectorXd q = q_from + s * (q_to - q_from);
    return {q, rig.robot.truth.forward(q)};
  }
};

class VirtualCell::VirtualCamera : public Camera {
 public:
  explicit VirtualCamera(std::shared_ptr<State> s) : s_(std::move(s)) {}
  std::string description() const override { return "virtual rig '" + s_->rig.name + "' camera"; }
  cv::Size size() const override {
    return {s_->rig.camera.model.width, s_->rig.camera.model.height};
  }
  int bitDepth() const override { return s_->rig.camera.bit_depth; }
  double exposureUs() const override {
    std::lock_guard lock(s_->mutex);
    return s_->exposure_us;
  }
  std::pair<double, double> exposureRangeUs() const override { return {20, 1e6}; }
  void setExposureUs(double us) override {
    const auto [lo, hi] = exposureRangeUs();
    if (!(us >= lo && us <= hi)) {
      std::ostringstream m;
      m << description() << ": exposure " << us << " us is outside [" << lo << ", " << hi << "] us";
      throw DeviceError(m.str());
    }
    std::lock_guard lock(s_->mutex);
    s_->exposure_us = us;
  }
  double gainDb() const override {
    std::lock_guard lock(s_->mutex);
    return s_->gain_db;
  }
  void setGainDb(double db) override {
    if (!(db >= 0 && db <= 24))
      throw DeviceError(description() + ": gain " + std::to_string(db) +
                        " dB is outside [0, 24] dB");
    std::lock_guard lock(s_->mutex);
    s_->gain_db = db;
  }
  Frame grab(int /*timeout_ms*/) override {
    std::unique_lock lock(s_->mutex);
    State& s = *s_;
    // The state the frame shows is sampled now, under the lock; the rendering runs without it
    // (the rig never changes after construction), so status() and stop() never wait for a frame.
    const auto [q, T_base_flange] = s.currentTrue();
    (void)q;
    const double taken_s = hostSeconds();
    const bool board = s.board_mounted;
    std::optional<StaticScene> scene;     // shares the prepared scene when nothing moved
    std::optional<StaticScene> previous;  // else renders only the tiles that changed
    if (s.cached_scene && s.cached_board == board && s.cached_flange.isApprox(T_base_flange, 1e-12))
      scene = *s.cached_scene;
    else
      previous = s.cached_scene;
    LaserSheet sheet = s.sheet;
    sheet.power *= s.laser_power;
    const bool laser = s.laser_on;
    const double exposure_us = s.exposure_us, gain_db = s.gain_db;
    const double exposure =
        exposure_us / s.options.nominal_exposure_us * std::pow(10.0, gain_db / 20.0);
    const uint64_t id = ++s.frame_id;
    const uint64_t seed = s.options.seed * 1000003 + id;
    lock.unlock();  // render without blocking the robot and galvo
    if (!scene) {
      Scene surfaces;
      const Pose T_cam_base = s.rig.camera.T_base_cam.inverse();
      if (board)
        surfaces.surfaces.push_back(
            boardSurface(s.rig.board, T_cam_base * T_base_flange * s.rig.robot.T_flange_board));
      for (const auto& obj : s.rig.objects) addObjectSurfaces(obj, T_cam_base, surfaces);
      // Only what moved (the board) is rendered again: tiles without it are copied.
      if (previous)
        scene.emplace(s.renderer, std::move(surfaces), *previous);
      else
        scene.emplace(s.renderer, std::move(surfaces));
      lock.lock();
      s.cached_scene = *scene;
      s.cached_flange = T_base_flange;
      s.cached_board = board;
      lock.unlock();
    }
    Frame frame;
    frame.image = s_->renderer.expose(laser ? scene->radiance(sheet) : scene->baseRadiance(), seed,
                                      s_->options.noise, exposure);
    frame.bit_depth = s_->rig.camera.bit_depth;
    frame.timestamp_s = taken_s;  // when the scene was as shown, not when rendering ended
    frame.id = id;
    frame.exposure_us = exposure_us;
    frame.gain_db = gain_db;
    frame.pixel_format = pixelFormat();
    return frame;
  }

 private:
  std::shared_ptr<State> s_;
};

class VirtualCell::VirtualGalvo : public Galvo {
 public:
  explicit VirtualGalvo(std::shared_ptr<State> s) : s_(std::move(s)) {}
  std::string description() const override { return "virtual rig '" + s_->rig.name + "' galvo"; }
  std::pair<double, double> voltageRange() const override {
    return {s_->rig.galvo.voltage_min, s_->rig.galvo.voltage_max};
  }
  void setVoltage(double volts) override {
    checkVoltage(volts, voltageRange());
    {
      std::lock_guard lock(s_->mutex);
      s_->sheet = s_->galvo.command(volts);
      s_->voltage = volts;
    }
    if (s_->options.galvo_settle_ms > 0)
      std::this_thread::sleep_for(
          std::chrono::duration<double, std::milli>(s_->options.galvo_settle_ms));
  }
  double voltage() const override {
    std::lock_guard lock(s_->mutex);
    return s_->voltage;
  }

 private:
  std::shared_ptr<State> s_;
};

class VirtualCell::VirtualLaser : public Laser {
 public:
  explicit VirtualLaser(std::shared_ptr<State> s) : s_(std::move(s)) {}
  std::string description() const override { return "virtual rig '" + s_->rig.name + "' laser"; }
  void setOn(bool on) override {
    std::lock_guard lock(s_->mutex);
    s_->laser_on = on;
  }
  bool isOn() const override {
    std::lock_guard lock(s_->mutex);
    return s_->laser_on;
  }
  void setPower(double fraction) override {
    if (!(fraction >= 0 && fraction <= 1))
      throw std::out_of_range(description() + ": power " + std::to_string(fraction) +
                              " is outside [0, 1]");
    std::lock_guard lock(s_->mutex);
    s_->laser_power = fraction;
  }
  double power() const override {
    std::lock_guard lock(s_->mutex);
    return s_->laser_power;
  }

 private:
  std::shared_ptr<State> s_;
};

class VirtualCell::VirtualRobot : public Robot {
 public:
  // The cell's objects are its declared keep-out volumes, as a user of this cell would declare
  // them; a devices file may replace them (setWorkspace).
  explicit VirtualRobot(std::shared_ptr<State> s) : s_(std::move(s)) {
    workspace_.keep_out = rigKeepOut(s_->rig);
  }
  std::string description() const override {
    return "virtual rig '" + s_->rig.name + "' robot (" + std::to_string(kinematics().dof()) +
           " axes)";
  }
  RobotStatus status() override {
    std::lock_guard lock(s_->mutex);
    const auto [q, T_true] = s_->currentTrue();
    (void)T_true;
    RobotStatus st;
    st.connected = true;
    st.moving = s_->moving;
    st.joints = q;
    st.T_base_flange = s_->rig.robot.nominal.forward(q);
    st.mode = s_->robot_mode;
    st.error = s_->robot_error;
    return st;
  }
  const DhRobot& kinematics() const override { return s_->rig.robot.nominal; }
  std::string kinematicsSource() const override { return "virtual:" + s_->rig.robot.model_name; }
  std::string model() const override { return s_->rig.robot.model_name; }
  std::string convention() const override { return s_->rig.robot.convention; }
  const SpeedLimits& speedLimits() const override { return limits_; }
  const WorkspaceBox& workspace() const override { return workspace_; }
  void setWorkspace(const WorkspaceBox& box) override { workspace_ = box; }

  void moveJoints(const Eigen::VectorXd& q, double joint_speed_deg_s) override {
    std::lock_guard lock(s_->mutex);
    count();
    const DhRobot& nominal = s_->rig.robot.nominal;
    if (q.size() != nominal.dof())
      refuse("moveJoints: expected " + std::to_string(nominal.dof()) + " joints, got " +
             std::to_string(q.size()));
    if (!nominal.withinLimits(q)) refuse("moveJoints: target outside the joint limits");
    const Eigen::Vector3d p = nominal.forward(q).translation();
    if ((p.array() < workspace_.min.array()).any() || (p.array() > workspace_.max.array()).any())
      refuse("moveJoints: flange target outside the workspace box");
    const auto [q_now, T_now] = s_->currentTrue();
    (void)T_now;
    if (auto hit = jointPathKeepOutHit(workspace_.keep_out, nominal, q_now, q, {}))
      refuse("moveJoints: " + *hit);
    refuseCollision("moveJoints", q_now, q);
    start(q, joint_speed_deg_s, limits_.max_linear_mm_s);
  }
  void moveLinear(const Pose& T_base_flange, double speed_mm_s) override {
    std::lock_guard lock(s_->mutex);
    count();
    const auto [q_now, T] = s_->currentTrue();
    (void)T;
    const ReachResult reach = checkReach(s_->rig.robot.nominal, T_base_flange, q_now, workspace_);
    if (!reach.reachable) refuse("moveLinear: " + reach.message);
    if (auto hit = linearPathKeepOutHit(workspace_.keep_out, s_->rig.robot.nominal.forward(q_now),
                                        T_base_flange, {}))
      refuse("moveLinear: " + *hit);
    // The simulated arm moves its joints along a line (start()), so that is the path checked.
    refuseCollision("moveLinear", q_now, reach.joints);
    start(reach.joints, limits_.max_joint_deg_s, speed_mm_s);
  }
  void stop() override {
    std::lock_guard lock(s_->mutex);
    if (!s_->moving) return;
    const auto [q, T] = s_->currentTrue();
    (void)T;
    s_->moving = false;
    s_->robot.arriveAt(q);
    s_->robot_mode = "stopped";
    s_->startRinging(q, hostSeconds());
  }

 private:
  void count() {  // caller holds the mutex
    ++s_->moves_total;
    if (!MotionScope::active()) ++s_->moves_unscoped;
  }
  // The board or the flange would hit the rig's table or prism on the way (true kinematics):
  // refused as a protective stop before anything moves. Caller holds the mutex.
  void refuseCollision(const std::string& what, const Eigen::VectorXd& q0,
                       const Eigen::VectorXd& q1) {
    const DhRobot& truth = s_->rig.robot.truth;
    const double dq = (q1 - q0).cwiseAbs().maxCoeff() * 180 / M_PI;
    const int n = std::max(2, static_cast<int>(std::ceil(dq)));
    if (rigCollision(s_->rig, truth.forward(q0))) return;  // already in contact: may back out
    for (int i = 1; i <= n; ++i)
      if (auto hit = rigCollision(s_->rig, truth.forward(q0 + (q1 - q0) * (double(i) / n))))
        refuse(what + ": protective stop, collision: " + *hit);
  }
  [[noreturn]] void refuse(const std::string& why) {
    s_->robot_error = why;
    throw std::runtime_error(description() + ": " + why);
  }
  // Starts a joint-space motion whose peak speeds stay within the limits. Caller holds the mutex.
  void start(const Eigen::VectorXd& q, double joint_speed_deg_s, double linear_speed_mm_s) {
    const double joint_speed =
        std::clamp(joint_speed_deg_s, 1e-3, limits_.max_joint_deg_s) * M_PI / 180.0;
    const double linear_speed = std::clamp(linear_speed_mm_s, 1e-3, limits_.max_linear_mm_s);
    const auto [q_now, T_now] = s_->currentTrue();
    (void)T_now;
    const DhRobot& nominal = s_->rig.robot.nominal;
    const double dq = (q - q_now).cwiseAbs().maxCoeff();
    // The flange moves along p(s(t)), s the smooth step of t = time / duration. Its speed varies
    // along the path (|dp/ds| is not constant: the path is not a line), so the duration is set by
    // the peak of |d p(s(t)) / dt|, sampled finely (1 % margin), not by the mean path speed
    // (which let the flange run ~10 % over the limit mid-path).
    constexpr int kSamples = 64;
    double peak_mm = 0;  // max |dp/dt| for a unit duration
    Eigen::Vector3d last = nominal.forward(q_now).translation();
    for (int i = 1; i <= kSamples; ++i) {
      const double t = static_cast<double>(i) / kSamples;
      const Eigen::Vector3d p =
          nominal.forward(q_now + (q - q_now) * (t * t * (3 - 2 * t))).translation();
      peak_mm = std::max(peak_mm, (p - last).norm() * kSamples);
      last = p;
    }
    // Joints move along a line: their peak speed is 1.5 dq / duration.
    s_->duration = std::max(1.5 * dq / joint_speed, 1.01 * peak_mm / linear_speed);
    s_->q_from = q_now;
    s_->q_to = q;
    s_->t0 = hostSeconds();
    s_->ringing = false;  // the new motion starts from where the ringing had the arm
    s_->moving = true;
    s_->robot_mode = "moving";
    s_->robot_error.clear();
  }

  std::shared_ptr<State> s_;
  SpeedLimits limits_;
  WorkspaceBox workspace_;
};

VirtualCell::VirtualCell(Rig rig, VirtualCellOptions options)
    : state_(std::make_shared<State>(std::move(rig), options)),
      camera_(std::make_unique<VirtualCamera>(state_)),
      galvo_(std::make_unique<VirtualGalvo>(state_)),
      laser_(std::make_unique<VirtualLaser>(state_)),
      robot_(std::make_unique<VirtualRobot>(state_)) {}

VirtualCell::~VirtualCell() = default;

Camera& VirtualCell::camera() { return *camera_; }
Galvo& VirtualCell::galvo() { return *galvo_; }
Laser& VirtualCell::laser() { return *laser_; }
Robot& VirtualCell::robot() { return *robot_; }
const std::string& VirtualCell::rigName() const { return state_->rig.name; }

void VirtualCell::setBoardMounted(bool mounted) {
  std::lock_guard lock(state_->mutex);
  state_->board_mounted = mounted;
}
std::optional<Eigen::VectorXd> VirtualCell::boardPresentationJoints(double distance_mm) const {
  const Rig& rig = state_->rig;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  const auto outline = boardOutline(rig.board);
  for (const auto& p : outline) centre += p / static_cast<double>(outline.size());
  Eigen::VectorXd seed;
  {
    std::lock_guard lock(state_->mutex);
    seed = state_->robot.state().joints;
  }
  // Board z away from the camera (printed face towards it); try the in-plane turns in 90 deg
  // steps and keep the first the robot reaches.
  for (int k = 0; k < 4; ++k) {
    Pose T_cam_board = Pose::Identity();
    T_cam_board.linear() = Eigen::AngleAxisd(k * M_PI / 2, Eigen::Vector3d::UnitZ()).matrix();
    T_cam_board.translation() = Eigen::Vector3d(0, 0, distance_mm) - T_cam_board.linear() * centre;
    if (!boardFullyVisible(rig, T_cam_board, 8)) continue;
    const Pose T_base_flange =
        rig.camera.T_base_cam * T_cam_board * rig.robot.T_flange_board.inverse();
    if (auto q = rig.robot.nominal.inverse(T_base_flange, seed)) return q;
  }
  return std::nullopt;
}

bool VirtualCell::boardClearAt(const Eigen::VectorXd& q, double margin_mm) const {
  const Rig& rig = state_->rig;
  const Pose T = rig.robot.truth.forward(q);
  for (const Eigen::Vector3d& d :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, -margin_mm),
        Eigen::Vector3d(margin_mm, 0, 0), Eigen::Vector3d(-margin_mm, 0, 0),
        Eigen::Vector3d(0, margin_mm, 0), Eigen::Vector3d(0, -margin_mm, 0)}) {
    Pose moved = T;
    moved.translation() += d;
    if (rigCollision(rig, moved)) return false;
  }
  return true;
}

std::optional<Eigen::VectorXd> VirtualCell::parkJoints() const {
  const Rig& rig = state_->rig;
  const Pose T_cam_base = rig.camera.T_base_cam.inverse();
  Eigen::VectorXd q = rig.robot.home_joints;
  // Turn the first axis until no link origin, the flange or the board projects into the image.
  for (int step = 0; step <= 12; ++step) {
    for (int sign : {1, -1}) {
      Eigen::VectorXd candidate = q;
      candidate[0] += sign * step * M_PI / 12;
      if (!rig.robot.nominal.withinLimits(candidate)) continue;
      bool in_view = false;
      auto frames = rig.robot.nominal.linkFrames(candidate);
      for (const auto& p : boardOutline(rig.board))
        frames.push_back(frames.back() * rig.robot.T_flange_board * Pose(Eigen::Translation3d(p)));
      for (size_t i = 2; i < frames.size() && !in_view; ++i) {
        const Eigen::Vector3d pc = T_cam_base * frames[i].translation();
        if (pc.z() <= 0) continue;
        const Eigen::Vector2d uv = rig.camera.model.project(pc);
        in_view = uv.x() > -100 && uv.y() > -100 && uv.x() < rig.camera.model.width + 100 &&
                  uv.y() < rig.camera.model.height + 100;
      }
      if (!in_view) return candidate;
    }
  }
  return std::nullopt;
}

int VirtualCell::movesOutsideExecutor() const {
  std::lock_guard lock(state_->mutex);
  return state_->moves_unscoped;
}
int VirtualCell::movesCommanded() const {
  std::lock_guard lock(state_->mutex);
  return state_->moves_total;
}

devices::VirtualDevicesFactory virtualRigFactory(const Rig& rig,
                                                 const VirtualCellOptions& options) {
  return [rig, options] { return std::make_unique<VirtualCell>(rig, options); };
}

VirtualCell* virtualCellOf(const devices::DeviceSet& set) {
  return dynamic_cast<VirtualCell*>(set.virtualDevices());
}

bool VirtualCell::boardMounted() const {
  std::lock_guard lock(state_->mutex);
  return state_->board_mounted;
}

}  // namespace stria::sim
