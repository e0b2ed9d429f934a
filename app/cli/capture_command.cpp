// `stria capture camera|handeye|scan`: captures from real or virtual devices with the same plans
// and capture code as the wizards (core/ops/capture_plans.h, core/ops/capture.h), so a
// recalibration can be scripted and repeated. Every image and pose is on disk as it is taken.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/devices/device_config_file.h"
#include "core/io/calibration_file.h"
#include "core/ops/capture_plans.h"
#include "core/ops/galvo_pose_folders.h"
#include "core/ops/galvo_settings.h"
#include "core/ops/galvo_stripe_range.h"
#include "core/sim/board_presentation.h"
#include "core/sim/virtual_cell.h"

namespace stria::cli {
namespace {

// The devices of --devices: "virtual" (the rig in process) or a devices file.
struct CaptureSetup {
  std::unique_ptr<devices::DeviceSet> set;
  ops::CaptureDevices devices;
  sim::VirtualCell* cell = nullptr;  // the virtual rig's operator actions, when its robot is used
};

CaptureSetup openDevices(const std::string& spec, const sim::Rig& rig, uint64_t seed) {
  devices::DeviceConfig config;
  if (spec != "virtual") {
    if (!std::filesystem::exists(spec))
      throw UsageError("capture: --devices must be 'virtual' or a devices file; '" + spec +
                       "' does not exist");
    config = devices::readDeviceConfig(spec);
  }
  sim::VirtualCellOptions vo;
  vo.seed = seed;
  CaptureSetup s;
  s.set = std::make_unique<devices::DeviceSet>(config, sim::virtualRigFactory(rig, vo));
  s.devices = {s.set->camera(), s.set->galvo(), s.set->laser(), s.set->robot()};
  if (config.robot == "virtual") s.cell = sim::virtualCellOf(*s.set);
  return s;
}

// What an engineer does first on the virtual rig by jogging: the board square to the camera.
void presentBoardOnTheVirtualRig(const CaptureSetup& s) {
  if (!s.cell) return;
  s.cell->setBoardMounted(true);
  const auto q = s.cell->boardPresentationJoints(750);
  if (!q) throw std::runtime_error("capture: the virtual robot cannot present the board");
  ops::requireArrived(ops::moveAndSettle(s.cell->robot(), ops::MotionCommand::toJoints(*q, 30)));
}

std::string boardOption(Args& args, const std::string& devices, const sim::Rig& rig) {
  if (auto b = args.value("--board")) return *b;
  if (devices == "virtual") return rig.board.spec.toString();
  throw UsageError("capture: --board SPEC is required with real devices");
}

nlohmann::json planJson(const std::filesystem::path& session, const ops::PlanCaptureResult& r) {
  return {{"session", session.string()},
          {"planned", r.planned},
          {"captured", r.captured},
          {"skipped", r.skipped},
          {"keep_out_refused", r.keep_out_refused}};
}

void printKeepOutRefusals(const ops::PlanCaptureResult& r) {
  if (r.keep_out_refused > 0)
    std::printf("  %d candidate(s) refused near a keep-out volume (last: %s)\n", r.keep_out_refused,
                r.last_keep_out.c_str());
}

}  // namespace

int runCaptureCamera(Args& args) {
  const std::string devices = args.required("--devices");
  const std::filesystem::path session = args.required("--session");
  const sim::Rig rig = rigOption(args);
  ops::CameraPlanCaptureOptions o;
  o.board_spec = boardOption(args, devices, rig);
  o.views = static_cast<int>(args.integer("--plan", o.views));
  const uint64_t seed = static_cast<uint64_t>(args.integer("--seed", 1));
  const bool json = args.flag("--json");
  args.finish();
  checkUsage(o);
  CaptureSetup s = openDevices(devices, rig, seed);
  presentBoardOnTheVirtualRig(s);
  const ops::PlanCaptureResult r =
      ops::capturePlannedCameraViews(s.devices, session, o, terminalProgress(json));
  if (json) {
    nlohmann::json j = planJson(session, r);
    j["views"] = r.captured.size();
    printJson(j);
  } else {
    std::printf("%zu of %d planned views captured in %s\n", r.captured.size(), r.planned,
                (session / "camera").string().c_str());
    for (const auto& k : r.skipped) std::printf("  skipped: %s\n", k.c_str());
    printKeepOutRefusals(r);
  }
  return 0;
}

int runCaptureHandEye(Args& args) {
  const std::string devices = args.required("--devices");
  const std::filesystem::path session = args.required("--session");
  const std::filesystem::path calib = args.required("--calib");
  const sim::Rig rig = rigOption(args);
  ops::HandEyePlanCaptureOptions o;
  o.board_spec = boardOption(args, devices, rig);
  o.poses = static_cast<int>(args.integer("--plan", o.poses));
  if (auto v = args.value("--setup")) {
    try {
      o.setup = tableParse(handeye::setups(), *v, "capture handeye: --setup");
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  const uint64_t seed = static_cast<uint64_t>(args.integer("--seed", 1));
  const bool json = args.flag("--json");
  args.finish();
  checkUsage(o);
  const RigCalibration c = readCalibration(calib);
  if (!c.camera)
    throw std::runtime_error("capture handeye: '" + calib.string() +
                             "' has no camera section; run `stria calibrate camera` first");
  CaptureSetup s = openDevices(devices, rig, seed);
  presentBoardOnTheVirtualRig(s);
  const ops::PlanCaptureResult r = ops::capturePlannedHandEyePoses(
      s.devices, session, c.camera->model, o, terminalProgress(json));
  if (json) {
    nlohmann::json j = planJson(session, r);
    j["poses"] = r.captured.size();
    printJson(j);
  } else {
    std::printf("%zu of %d planned poses captured in %s\n", r.captured.size(), r.planned,
                (session / "handeye").string().c_str());
    for (const auto& k : r.skipped) std::printf("  skipped: %s\n", k.c_str());
    printKeepOutRefusals(r);
  }
  return 0;
}

int runCaptureGalvo(Args& args) {
  const std::string devices = args.required("--devices");
  const std::filesystem::path session = args.required("--session");
  const sim::Rig rig = rigOption(args);
  ops::GalvoWizardSettings settings;  // the galvo wizard's defaults
  const auto from = args.value("--from"), to = args.value("--to");
  settings.from_volts = args.number("--from", settings.from_volts);
  settings.to_volts = args.number("--to", settings.to_volts);
  const auto calib = args.value("--calib");
  settings.voltage_count = static_cast<int>(args.integer("--voltages", settings.voltage_count));
  settings.laser_exposure_factor = args.number("--laser-exposure", settings.laser_exposure_factor);
  const int poses = static_cast<int>(args.integer("--poses", devices == "virtual" ? 4 : 1));
  const std::string board = boardOption(args, devices, rig);
  const uint64_t seed = static_cast<uint64_t>(args.integer("--seed", 1));
  const bool json = args.flag("--json");
  args.finish();
  if (settings.voltage_count < 2) throw UsageError("capture galvo: --voltages must be >= 2");
  if (poses < 1) throw UsageError("capture galvo: --poses must be >= 1");
  CaptureSetup s = openDevices(devices, rig, seed);
  if (!s.devices.galvo || !s.devices.laser)
    throw std::runtime_error("capture galvo: needs the galvo and the laser");
  if (poses > 1 && !s.cell)
    throw UsageError(
        "capture galvo: with a real robot each call captures the board where it is (--poses 1); "
        "move the board between calls");
  ops::openCaptureSession(session, s.devices, board);
  const Progress progress = terminalProgress(json);
  auto presentNext = [&] {  // the virtual rig: the operator presents the next board pose
    if (!s.cell) return;
    s.cell->setBoardMounted(true);
    const auto q = sim::presentationJoints(
        *s.cell, s.cell->robot(),
        sim::galvoBoardPresentation(static_cast<int>(ops::listGalvoPoses(session).size())));
    if (!q) throw std::runtime_error("capture galvo: the virtual robot cannot present the board");
    ops::requireArrived(ops::moveAndSettle(s.cell->robot(), ops::MotionCommand::toJoints(*q, 30)));
  };
  // With the camera calibration and no range given: the voltages whose stripe crosses the board,
  // found by a coarse sweep on the first board pose (as the wizard's setup page does).
  std::optional<std::pair<double, double>> found_range;
  if (calib && !from && !to) {
    const RigCalibration c = readCalibration(*calib);
    if (!c.camera)
      throw std::runtime_error("capture galvo: '" + *calib + "' has no camera section");
    presentNext();
    ops::StripeRangeOptions ro;
    const auto [lo, hi] = s.devices.galvo->voltageRange();
    constexpr int kCoarse = 21;
    for (int i = 0; i < kCoarse; ++i) ro.voltages.push_back(lo + (hi - lo) * i / (kCoarse - 1));
    ro.laser_exposure_factor = settings.laser_exposure_factor;
    found_range =
        ops::findStripeRange(s.devices, c.camera->model, BoardSpec::parse(board), ro, progress)
            .range;
    if (!found_range)
      throw std::runtime_error("capture galvo: the stripe crosses the board at no voltage");
    std::tie(settings.from_volts, settings.to_volts) = *found_range;
  }
  const ops::GalvoPosePlan plan = settings.posePlan();
  std::vector<std::string> folders;
  for (int k = 0; k < poses; ++k) {
    if (k > 0 || !found_range) presentNext();
    folders.push_back(
        ops::captureGalvoPose(s.devices, session, plan,
                              scaledProgress(progress, double(k) / poses, double(k + 1) / poses))
            .filename()
            .string());
  }
  if (json)
    printJson(
        {{"session", session.string()},
         {"poses", folders},
         {"voltages", plan.voltages},
         {"stripe_range", found_range ? nlohmann::json{found_range->first, found_range->second}
                                      : nlohmann::json()}});
  else
    std::printf("%zu board pose(s) x %zu voltages in %s\n", folders.size(), plan.voltages.size(),
                (session / "galvo").string().c_str());
  return 0;
}

int runCaptureScan(Args& args) {
  const std::string devices = args.required("--devices");
  const std::filesystem::path session = args.required("--session");
  const sim::Rig rig = rigOption(args);
  ops::ScanSweepPlan plan;
  if (auto n = args.value("--name")) plan.name = *n;
  plan.from_volts = args.number("--from", plan.from_volts);
  plan.to_volts = args.number("--to", plan.to_volts);
  plan.steps = static_cast<int>(args.integer("--steps", plan.steps));
  plan.auto_exposure = !args.flag("--fixed-exposure");
  const uint64_t seed = static_cast<uint64_t>(args.integer("--seed", 1));
  const bool json = args.flag("--json");
  args.finish();
  if (plan.steps < 2) throw UsageError("capture scan: --steps must be >= 2");
  CaptureSetup s = openDevices(devices, rig, seed);
  if (!s.devices.galvo || !s.devices.laser)
    throw std::runtime_error("capture scan: needs the galvo and the laser");
  if (s.cell) {  // the virtual rig: the board off the tool and the robot out of view
    s.cell->setBoardMounted(false);
    if (const auto park = s.cell->parkJoints())
      ops::requireArrived(
          ops::moveAndSettle(s.cell->robot(), ops::MotionCommand::toJoints(*park, 30)));
  }
  ops::openCaptureSession(session, s.devices, "");
  const std::filesystem::path folder =
      ops::captureScanSweep(s.devices, session, plan, terminalProgress(json));
  if (json)
    printJson({{"session", session.string()}, {"folder", folder.string()}, {"frames", plan.steps}});
  else
    std::printf("%d frames in %s\n", plan.steps, folder.string().c_str());
  return 0;
}

}  // namespace stria::cli
