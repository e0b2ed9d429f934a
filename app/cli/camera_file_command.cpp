#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/io/calibration_file.h"
#include "core/io/camera_export.h"

namespace stria::cli {
namespace {

enum class CameraFormat { OpenCv, Ros };

CameraFormat formatOption(Args& args) {
  const std::string f = args.required("--format");
  if (f == "opencv") return CameraFormat::OpenCv;
  if (f == "ros") return CameraFormat::Ros;
  throw UsageError(args.command() + ": --format must be opencv or ros");
}

}  // namespace

int runExportCamera(Args& args) {
  const std::string calib = args.required("--calib");
  const CameraFormat format = formatOption(args);
  const std::string out = args.required("--out");
  const std::string name = args.value("--camera-name").value_or("stria_camera");
  args.finish();
  const RigCalibration rig = readCalibration(calib);
  if (!rig.camera) throw std::runtime_error("'" + calib + "' has no camera section");
  if (format == CameraFormat::OpenCv)
    writeOpenCvCameraYaml(out, rig.camera->model, rig.camera->rms_px);
  else
    writeRosCameraInfo(out, rig.camera->model, name);
  std::printf("wrote %s (%s)\n", out.c_str(),
              format == CameraFormat::OpenCv ? "OpenCV YAML" : "ROS camera_info");
  return 0;
}

int runImportCamera(Args& args) {
  const std::string from = args.required("--from");
  const CameraFormat format = formatOption(args);
  const std::string out = args.required("--out");
  args.finish();
  double rms = 0;
  CameraSection section;
  if (format == CameraFormat::OpenCv) {
    section.model = readOpenCvCameraYaml(from, &rms);
    section.rms_px = std::isfinite(rms) ? rms : 0.0;
  } else {
    section.model = readRosCameraInfo(from);
  }
  section.solved_at = utcNowIso8601();
  section.flags = "imported";
  // Keep the other sections of an existing calibration file.
  RigCalibration rig = std::filesystem::exists(out) ? readCalibration(out) : RigCalibration{};
  rig.camera = section;
  rig.software_version.clear();
  writeCalibration(out, rig);
  std::printf("imported the camera of %s into %s\n", from.c_str(), out.c_str());
  return 0;
}

}  // namespace stria::cli
