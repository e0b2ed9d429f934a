#pragma once
// The virtual rig as devices, in process: a camera that renders what it would see now (the
// rig's objects, the board on the robot's tool where the robot really holds it, the laser sheet
// at the galvo's current angle), a galvo with the rig's jitter, a laser, and a robot that moves
// at its commanded speed with the rig's true kinematics while it reports the nominal ones.
// This is the default backend of the workbench; real backends implement the same interfaces.
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>

#include "core/devices/camera.h"
#include "core/devices/device_set.h"
#include "core/devices/galvo_laser.h"
#include "core/devices/robot.h"
#include "core/sim/rig.h"

namespace stria::sim {

struct VirtualCellOptions {
  uint64_t seed = 1;
  bool noise = true;                   // sensor noise, robot repeatability, galvo jitter
  double nominal_exposure_us = 10000;  // exposure at which the rig's exposure factor applies
  double galvo_settle_ms = 0;          // sleep after each voltage command (0: instant)
};

class VirtualCell : public devices::VirtualDevices {
 public:
  explicit VirtualCell(Rig rig, VirtualCellOptions options = {});
  ~VirtualCell() override;
  VirtualCell(const VirtualCell&) = delete;
  VirtualCell& operator=(const VirtualCell&) = delete;

  devices::Camera& camera() override;
  devices::Galvo& galvo() override;
  devices::Laser& laser() override;
  devices::Robot& robot() override;

  // The calibration board on the tool (the rig's mount). Off: the tool alone, e.g. for scans
  // with the robot in view.
  void setBoardMounted(bool mounted);
  bool boardMounted() const;
  const std::string& rigName() const;

  // Operator actions on the virtual rig (what an engineer does first by jogging the real robot):
  // joints that hold the board square to the camera with its centre on the optical axis at
  // `distance_mm`, and joints that take the robot out of the camera's view (before a scan).
  // These use the simulator's truth, so they are only for driving the virtual cell (GUI actions,
  // tests, the screenshot tour), never for estimation. nullopt when no such pose is reachable.
  std::optional<Eigen::VectorXd> boardPresentationJoints(double distance_mm = 750) const;
  // True when the true board and flange at nominal joints `q` stay `margin_mm` clear of the
  // cell's objects (checked with the board lowered and shifted sideways by the margin): the
  // operator's presentations keep that much room.
  bool boardClearAt(const Eigen::VectorXd& q, double margin_mm) const;
  std::optional<Eigen::VectorXd> parkJoints() const;

  // Robot commands that did not come through the motion executor (ops/motion.h): a test of the
  // rule that every motion goes through it.
  int movesOutsideExecutor() const;
  // Robot commands received in all.
  int movesCommanded() const;

 private:
  struct State;
  class VirtualCamera;
  class VirtualGalvo;
  class VirtualLaser;
  class VirtualRobot;
  std::shared_ptr<State> state_;
  std::unique_ptr<VirtualCamera> camera_;
  std::unique_ptr<VirtualGalvo> galvo_;
  std::unique_ptr<VirtualLaser> laser_;
  std::unique_ptr<VirtualRobot> robot_;
};

// The factory a DeviceSet calls for its "virtual" devices: this rig in process.
devices::VirtualDevicesFactory virtualRigFactory(const Rig& rig,
                                                 const VirtualCellOptions& options = {});
// The set's virtual cell, when it has one.
VirtualCell* virtualCellOf(const devices::DeviceSet& set);

}  // namespace stria::sim
