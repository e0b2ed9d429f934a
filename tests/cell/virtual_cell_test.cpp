// `stria virtual-cell` out of process, driven only through the real drivers (Aravis GigE
// Vision camera, the galvo/laser line protocol over TCP, the UR RTDE + secondary interface):
// the whole method gives the same result as on the in-process virtual rig; and a camera that
// dies mid-scan stops the scan cleanly, keeps the frames and lets a retry work.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "cell/cell_workflow.h"
#include "cell/fake_gige_camera.h"
#include "core/devices/device_config_file.h"
#include "core/devices/device_set.h"
#include "core/io/laser_capture.h"
#include "core/ops/capture.h"
#include "core/ops/motion.h"
#include "core/sim/virtual_cell.h"
#include "support/board_stations.h"
#include "support/child_process.h"
#include "support/test_support.h"

namespace stria::test {
namespace {
namespace fs = std::filesystem;

size_t countOf(const std::string& text, const std::string& needle) {
  size_t n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// The virtual cell as a separate process, and the endpoints it printed.
class VirtualCellProcess {
 public:
  explicit VirtualCellProcess(const fs::path& log)
      : process_({STRIA_BINARY, "virtual-cell", "--galvo-port", "0", "--rtde-port", "0",
                  "--secondary-port", "0", "--json"},
                 log) {
    if (!process_.waitForOutput("\"pid\"", 30))
      throw std::runtime_error("stria virtual-cell did not start: " + process_.output());
    // The endpoints are the line that starts with '{' (GLib may log other lines around it).
    std::istringstream lines(process_.output());
    for (std::string line; std::getline(lines, line);)
      if (!line.empty() && line[0] == '{') endpoints_ = nlohmann::json::parse(line);
  }
  devices::DeviceConfig config() const {
    devices::DeviceConfig c;
    c.camera = endpoints_["camera"];
    c.galvo = endpoints_["galvo"];
    // The cell renders every camera frame on the same 2 cores as the test: allow the RTDE
    // stream a longer pause than the 1 s default before the link counts as lost.
    c.ur.data_timeout_s = 5;
    // The cell's table and prism, declared as a cell engineer declares theirs.
    c.ur.workspace.keep_out.declared = true;
    for (const auto& b : endpoints_.at("keep_out")) {
      KeepOutBox box;
      box.name = b.at("name");
      for (int k = 0; k < 3; ++k) {
        box.min[k] = b.at("min")[k];
        box.max[k] = b.at("max")[k];
      }
      c.ur.workspace.keep_out.boxes.push_back(box);
    }
    c.robot = "ur://" + endpoints_["robot_host"].get<std::string>() + ":" +
              std::to_string(endpoints_["rtde_port"].get<int>()) + ":" +
              std::to_string(endpoints_["secondary_port"].get<int>());
    return c;
  }
  // The operator mounts or removes the board; returns when the cell has done it.
  void setBoard(bool mounted) {
    const std::string done = mounted ? "board mounted" : "board removed";
    const size_t before = countOf(process_.output(), done);
    process_.writeLine(mounted ? "board on" : "board off");
    for (int i = 0; i < 1000 && countOf(process_.output(), done) == before; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (countOf(process_.output(), done) == before)
      throw std::runtime_error("virtual cell did not answer '" + done + "'");
  }
  ChildProcess& process() { return process_; }

 private:
  ChildProcess process_;
  nlohmann::json endpoints_;
};

void printResult(const char* name, const CellWorkflowResult& r) {
  std::printf(
      "%s: fx %.3f fy %.3f rms %.4f px, galvo rms %.4f mm, %d valid points, vertex (%.4f, %.4f, "
      "%.4f) mm\n  timings: %s\n",
      name, r.fx, r.fy, r.camera_rms_px, r.galvo_rms_mm, r.valid_points, r.vertex_base.x(),
      r.vertex_base.y(), r.vertex_base.z(), r.timings.c_str());
}

TEST(VirtualCellProcess, RealDriversAgreeWithTheInProcessRig) {
  const sim::Rig rig = sim::builtinPaperRig();
  TempDir tmp("stria-cell");

  sim::VirtualCell local(rig);
  const auto park = local.parkJoints();
  ASSERT_TRUE(park.has_value());
  const CellWorkflowResult in_process = runCellWorkflow(
      {&local.camera(), &local.galvo(), &local.laser(), &local.robot()}, rig,
      [&](bool on) { local.setBoardMounted(on); }, *park, tmp / "in_process");
  printResult("in process", in_process);

  VirtualCellProcess cell(tmp / "virtual_cell.log");
  devices::DeviceSet real(cell.config(), sim::virtualRigFactory(rig));
  ASSERT_EQ(sim::virtualCellOf(real), nullptr) << "every device must go through a real driver";
  const CellWorkflowResult remote = runCellWorkflow(
      {real.camera(), real.galvo(), real.laser(), real.robot()}, rig,
      [&](bool on) { cell.setBoard(on); }, *park, tmp / "remote");
  printResult("through the virtual cell", remote);
  std::printf("%s\n", real.summary().c_str());

  EXPECT_LT((remote.vertex_base - in_process.vertex_base).norm(), 0.1);
  EXPECT_LT(
      (remote.T_base_flange_planned.translation() - in_process.T_base_flange_planned.translation())
          .norm(),
      0.1);
  EXPECT_LT((remote.T_base_cam.translation() - in_process.T_base_cam.translation()).norm(), 0.1);
  EXPECT_NEAR(remote.fx, in_process.fx, 1e-3 * in_process.fx);
  // The robot got there (within its repeatability), and the vertex is the prism's.
  EXPECT_LT(
      (remote.T_base_flange_reached.translation() - remote.T_base_flange_planned.translation())
          .norm(),
      0.5);
  EXPECT_GT(remote.valid_points, 1000);

  // The CLI drives the same controller: `stria move --robot ur://...` plans from the robot's
  // current joints and moves there (here back onto the vertex from 50 mm above it).
  const Eigen::Vector3d above = remote.vertex_base + Eigen::Vector3d(0, 0, 50);
  const devices::DeviceConfig c = cell.config();
  char vertex[128];
  std::snprintf(vertex, sizeof vertex, "%.4f,%.4f,%.4f", above.x(), above.y(), above.z());
  const CliResult refused =
      runStria("move --calib " + (tmp / "remote" / "calibration.yaml").string() + " --vertex " +
               vertex + " --frame base --orientation kuka-abc:0,180,0 --robot " + c.robot);
  EXPECT_EQ(refused.exit_code, 2) << "a real robot needs --yes";
  const CliResult moved =
      runStria("move --calib " + (tmp / "remote" / "calibration.yaml").string() + " --vertex " +
               vertex + " --frame base --orientation kuka-abc:0,180,0 --robot " + c.robot +
               " --yes --joint-speed 30 --json");
  ASSERT_EQ(moved.exit_code, 0) << moved.err;
  const auto j = nlohmann::json::parse(moved.out);
  EXPECT_TRUE(j.at("executed").get<bool>());
  Eigen::Vector3d reported(j["reported_T_base_flange"][3], j["reported_T_base_flange"][7],
                           j["reported_T_base_flange"][11]);
  Eigen::Vector3d planned(j["T_base_flange"][3], j["T_base_flange"][7], j["T_base_flange"][11]);
  EXPECT_LT((reported - planned).norm(), 0.5);
  EXPECT_NEAR((planned - remote.T_base_flange_planned.translation()).norm(), 50, 0.5);
  EXPECT_LT((real.robot()->status().T_base_flange.translation() - reported).norm(), 0.01);

  EXPECT_EQ(cell.process().stop(), 0) << "the virtual cell stops cleanly on SIGTERM";
}

// A recalibration scripted against real drivers: `stria capture camera --devices FILE` with the
// devices file of a `stria virtual-cell` (GigE Vision camera, TCP galvo board, UR controller)
// takes the planned views, and `stria calibrate camera` calibrates from them.
TEST(VirtualCellProcess, CaptureCameraFromTheCliThroughTheCellCalibrates) {
  TempDir tmp("stria-cell-capture");
  VirtualCellProcess cell(tmp / "virtual_cell.log");
  devices::writeDeviceConfig(tmp / "cell.yaml", cell.config());
  {
    // The operator jogs the arm until the camera sees the board (the plan starts from there),
    // low over the table: from a start at 650-880 mm, before the keep-out volumes, one planned
    // view pushed the board into the prism. The devices file declares the table and the prism,
    // and the cell stops any move that would hit them, so a collision ends the run here.
    const sim::Rig rig = sim::builtinPaperRig();
    devices::DeviceSet real(cell.config(), sim::virtualRigFactory(rig));
    sim::BoardViewPlanOptions views;
    views.views = 1;
    views.min_distance_mm = 650;
    views.max_distance_mm = 880;
    views.min_tilt_deg = 10;
    views.max_tilt_deg = 20;
    views.seed = 5;
    const Eigen::VectorXd q = boardStations(rig, views).front();
    ops::requireArrived(ops::moveAndSettle(
        *real.robot(),
        ops::MotionCommand::toJoints(q, real.robot()->speedLimits().max_joint_deg_s)));
  }
  const std::string s = (tmp / "s").string();
  CliResult r = runStria("capture camera --devices " + (tmp / "cell.yaml").string() +
                         " --session " + s + " --board chessboard:11x8:25 --plan 12 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  // From this low, tilted start the keep-out leaves fewer than the 12 asked (10 when measured),
  // and none of them touches the table or the prism on the way.
  const size_t captured = j.at("captured").size();
  EXPECT_GE(captured, 8u) << r.out;
  EXPECT_EQ(captured, j.at("planned").get<size_t>()) << r.out;
  EXPECT_TRUE(j.at("skipped").empty()) << r.out;
  r = runStria("calibrate camera --board chessboard:11x8:25 --images '" + s +
               "/camera/*.png' --out " + (tmp / "calib.yaml").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("views_used").get<size_t>(), captured) << j.at("views_rejected").dump();
  EXPECT_LT(j.at("rms_px").get<double>(), 0.1);
  EXPECT_NEAR(j.at("fx").get<double>(), 2268.5, 0.005 * 2268.5);  // the paper rig's camera
  EXPECT_EQ(cell.process().stop(), 0);
}

// The scan's camera is a GigE Vision camera that is killed mid-sweep (the galvo and laser are the
// in-process virtual ones): the sweep ends with a clear error naming the camera, the frames
// taken stay on disk and in the index, and once the camera is back a retry completes.
TEST(VirtualCellProcess, CameraKilledMidScanKeepsTheFramesAndARetryWorks) {
  TempDir tmp("stria-cell-fault");
  FakeGigeCamera fake(tmp / "fake.log");
  devices::AravisCamera camera(kFakeCameraId);
  sim::VirtualCell cell(sim::builtinPaperRig());
  const ops::CaptureDevices d{&camera, &cell.galvo(), &cell.laser(), nullptr};
  const fs::path session = tmp / "session";
  ops::openCaptureSession(session, d, "chessboard:9x6:25");
  ops::ScanSweepPlan plan;
  plan.name = "scan_000";
  plan.steps = 60;
  std::atomic<int> frames{0};
  std::string error;
  try {
    ops::captureScanSweep(d, session, plan, {}, [&](int, double, const cv::Mat&) {
      if (++frames == 20) fake.stop();  // the camera dies (power, cable) after 20 frames
    });
  } catch (const devices::DeviceError& e) {
    error = e.what();
  }
  std::printf("error: %s\n", error.c_str());
  ASSERT_FALSE(error.empty()) << "the sweep must stop with an error";
  EXPECT_NE(error.find("GV01"), std::string::npos) << error;
  EXPECT_NE(error.find("lost"), std::string::npos) << error;
  EXPECT_FALSE(cell.laser().isOn()) << "the laser is switched off when the sweep fails";
  // The session is readable and the index lists exactly the frames on disk.
  const fs::path sweep = session / "scan" / "scan_000";
  const LaserCaptureIndex index = readLaserCaptureIndex(sweep / "scan.yaml");
  int on_disk = 0;
  for (const auto& e : fs::directory_iterator(sweep))
    if (e.path().filename().string().rfind("frame_", 0) == 0) ++on_disk;
  EXPECT_EQ(static_cast<int>(index.files.size()), on_disk);
  EXPECT_GE(on_disk, 20);
  EXPECT_LT(on_disk, 60);

  fake.start();
  plan.name = "scan_001";
  const fs::path retry = ops::captureScanSweep(d, session, plan);
  EXPECT_EQ(readLaserCaptureIndex(retry / "scan.yaml").files.size(), 60u);
  EXPECT_GE(camera.statistics().reconnects, 1);
}

}  // namespace
}  // namespace stria::test
