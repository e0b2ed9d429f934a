// `stria virtual-cell`: the virtual rig served over the real device protocols until SIGINT /
// SIGTERM (or "quit" on stdin). Operator actions arrive on stdin, one per line: "board on" and
// "board off" mount and remove the calibration board on the tool.
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/io/robot_model_file.h"
#include "core/sim/rig_collision.h"
#include "core/sim/virtual_cell_service.h"

namespace stria::cli {
namespace {

// The next line of stdin, or nullopt at EOF or when `stop` is set (polled every 100 ms, so the
// thread can be joined before the service it drives is destroyed).
std::optional<std::string> readLine(const std::atomic<bool>& stop) {
  std::string line;
  while (!stop) {
    pollfd p{0, POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;
    char c;
    if (read(0, &c, 1) != 1) return std::nullopt;
    if (c == '\n') return line;
    if (c == '\r') continue;
    line += c;
  }
  return std::nullopt;
}

// Reads operator commands until EOF or stop (EOF itself changes nothing: the cell may run
// detached from a terminal).
void operatorLoop(sim::VirtualCellService& service, const std::atomic<bool>& stop) {
  sim::VirtualCell& cell = service.cell();
  while (const auto next = readLine(stop)) {
    const std::string& line = *next;
    if (line == "board on" || line == "board off") {
      cell.setBoardMounted(line == "board on");
      std::printf("board %s\n", cell.boardMounted() ? "mounted" : "removed");
    } else if (line == "status") {
      std::printf("%s\n", service.statusLine().c_str());
    } else if (line == "quit") {
      kill(getpid(), SIGTERM);
      return;
    } else if (!line.empty()) {
      std::printf("unknown operator command '%s' (board on, board off, status, quit)\n",
                  line.c_str());
    }
    std::fflush(stdout);
  }
}

}  // namespace

int runVirtualCell(Args& args) {
  sim::Rig rig = rigOption(args);
  sim::VirtualCellServiceOptions o;
  if (auto i = args.value("--interface")) o.interface = *i;
  auto port = [&](const char* flag, int fallback) {
    const long long p = args.integer(flag, fallback);
    if (p < 0 || p > 65535)
      throw UsageError(std::string("virtual-cell: ") + flag +
                       " must be 0..65535 (0: any free port)");
    return static_cast<int>(p);
  };
  o.galvo_port = port("--galvo-port", o.galvo_port);
  o.rtde_port = port("--rtde-port", o.rtde_port);
  o.secondary_port = port("--secondary-port", o.secondary_port);
  if (auto s = args.value("--camera-serial")) o.camera_serial = *s;
  o.cell.seed = static_cast<uint64_t>(args.integer("--seed", 1));
  o.cell.noise = !args.flag("--no-noise");
  // The arm the UR controller serves: a robot description (its true kinematics = the model plus
  // the rig's DH error), which it reports as its robot type and sends as its kinematics info.
  if (auto m = args.value("--robot-model")) {
    RobotModel model;
    try {
      model = loadRobotModel(*m);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("virtual-cell: --robot-model: ") + e.what());
    }
    sim::useRobotModel(rig, model);
  }
  o.robot.robot_model = rig.robot.model_name;
  o.robot.send_kinematics_info = !args.flag("--no-kinematics-info");
  if (auto t = args.value("--tcp-offset")) o.robot.tcp_offset = parseUrPose(*t, "--tcp-offset");
  const bool board_off = args.flag("--board-off");
  const bool json = args.flag("--json");
  args.finish();

  // Block the stop signals before any server thread starts (threads inherit the mask), so
  // sigwait below is the only place they arrive.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  const std::string rig_name = rig.name;
  const std::string robot_model = rig.robot.model_name;
  // What stands in this cell, as its users declare it in their devices file (keep_out).
  const KeepOut keep_out = sim::rigKeepOut(rig);
  nlohmann::json keep_out_json = nlohmann::json::array();
  for (const KeepOutBox& b : keep_out.boxes)
    keep_out_json.push_back({{"name", b.name},
                             {"min", {b.min.x(), b.min.y(), b.min.z()}},
                             {"max", {b.max.x(), b.max.y(), b.max.z()}}});
  sim::VirtualCellService service(std::move(rig), o);
  service.cell().setBoardMounted(!board_off);
  const sim::VirtualCellEndpoints e = service.endpoints();
  if (json) {
    std::printf("%s\n", nlohmann::json{{"rig", rig_name},
                                       {"camera", e.camera_id},
                                       {"camera_address", e.camera_address},
                                       {"galvo", e.galvo_url},
                                       {"robot_host", e.robot_host},
                                       {"rtde_port", e.rtde_port},
                                       {"secondary_port", e.secondary_port},
                                       {"robot_model", robot_model},
                                       {"keep_out", keep_out_json},
                                       {"pid", getpid()}}
                            .dump()
                            .c_str());
  } else {
    std::printf("virtual cell '%s' serving (pid %d):\n", rig_name.c_str(), getpid());
    std::printf("  camera  %s  (GigE Vision at %s)\n", e.camera_id.c_str(),
                e.camera_address.c_str());
    std::printf("  galvo   %s  (galvo/laser line protocol)\n", e.galvo_url.c_str());
    std::printf("  robot   %s  RTDE %d, secondary %d  (Universal Robots controller, arm %s)\n",
                e.robot_host.c_str(), e.rtde_port, e.secondary_port, robot_model.c_str());
    for (const KeepOutBox& b : keep_out.boxes)
      std::printf("  keep-out %s  (declare it in the devices file: keep_out)\n",
                  b.toString().c_str());
    std::printf("stdin: 'board on' / 'board off' / 'status' / 'quit'; Ctrl-C stops\n");
  }
  std::fflush(stdout);
  std::atomic<bool> stop{false};
  std::thread operator_thread(operatorLoop, std::ref(service), std::cref(stop));
  int signal = 0;
  sigwait(&stop_signals, &signal);
  stop = true;
  operator_thread.join();
  std::printf("virtual cell stopping (%s)\n", signal == SIGINT ? "SIGINT" : "SIGTERM");
  std::fflush(stdout);
  return 0;
}

}  // namespace stria::cli
