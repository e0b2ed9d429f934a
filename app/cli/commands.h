#pragma once
// The `stria` subcommands. Each parses its arguments, calls one core/ops operation and prints
// human-readable text or, with --json, one JSON object on stdout. Return value = exit code.
#include <string>
#include <vector>

#include "app/cli/args.h"

namespace stria::cli {

struct Command {
  const char* name;     // "simulate", "calibrate camera", ...
  const char* summary;  // one line for `stria --help`
  const char* help;     // full text for `stria NAME --help`
  int (*run)(Args& args);
};

const std::vector<Command>& commands();

int runSimulate(Args& args);
int runCalibrateCamera(Args& args);
int runDemo(Args& args);
int runCalibrateGalvo(Args& args);
int runCalibrateLaser(Args& args);
int runExtractStripe(Args& args);
int runBenchStripe(Args& args);
int runScan(Args& args);
int runBenchScan(Args& args);
int runBenchDetect(Args& args);
int runBenchRender(Args& args);
int runBenchHandEye(Args& args);
int runExportCamera(Args& args);
int runImportCamera(Args& args);
int runCalibrateHandEye(Args& args);
int runLocate(Args& args);
int runMove(Args& args);
int runGui(Args& args);
int runCameraList(Args& args);
int runCameraGrab(Args& args);
int runBenchAcquisition(Args& args);
int runVirtualCell(Args& args);
int runRobotInfo(Args& args);
int runCaptureCamera(Args& args);
int runCaptureHandEye(Args& args);
int runCaptureGalvo(Args& args);
int runCaptureScan(Args& args);
int runRobotModels(Args& args);
int runStatus(Args& args);

}  // namespace stria::cli
