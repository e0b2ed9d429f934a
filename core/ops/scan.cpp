#include "core/ops/scan.h"

#include <algorithm>
#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "core/io/calibration_file.h"
#include "core/io/laser_capture.h"
#include "core/scan/cloud_io.h"
#include "core/scan/scan_processor.h"
#include "core/stripe/background.h"
#include "core/stripe/laser_channel.h"

namespace stria::ops {
namespace fs = std::filesystem;

void ScanOptions::check() const {
  if (calib.empty()) throw std::invalid_argument("scan: --calib is required");
  if (session.empty()) throw std::invalid_argument("scan: --session is required");
  if (out.empty()) throw std::invalid_argument("scan: --out is required");
  std::string ext = out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (ext != ".ply" && ext != ".pcd" && ext != ".xyz")
    throw std::invalid_argument("scan: --out must end in .ply, .pcd or .xyz (got '" + out.string() +
                                "')");
  if (frame != "cam" && frame != "base")
    throw std::invalid_argument("scan: --frame must be cam or base (got '" + frame + "')");
  stripe.check();
}

ScanSweep readScanSweep(const fs::path& session, const std::string& scan_name, LaserChannel channel,
                        int camera_width, int camera_height, const Progress& progress) {
  fs::path dir;
  if (scan_name.empty()) {
    const auto sweeps = listIndexedFolders(session / kScanDir, kScanIndexFile);
    if (sweeps.empty())
      throw std::runtime_error("scan: no scan sweeps in '" + (session / kScanDir).string() + "'");
    dir = sweeps.front();
  } else {
    dir = session / kScanDir / scan_name;
  }
  const LaserCaptureIndex index = readLaserCaptureIndex(dir / kScanIndexFile);
  // A laser-off frame, when the sweep has one, is subtracted from every frame: object edges
  // and ambient light then cannot pass for the stripe.
  cv::Mat off;
  if (!index.laser_off.empty()) {
    off = cv::imread((dir / index.laser_off).string(), cv::IMREAD_UNCHANGED);
    if (off.empty())
      throw std::runtime_error("scan: laser-off frame '" + (dir / index.laser_off).string() +
                               "' is not a readable image");
  }
  // Colour frames: the laser's channel, the same for the whole sweep (auto: where the first
  // frame outshines the laser-off frame most; without a laser-off frame it must be given).
  ScanSweep sweep;
  sweep.dir = dir;
  auto mono = [&](const cv::Mat& image, const fs::path& file) {
    if (image.channels() == 1) return image;
    if (image.channels() != 3 && image.channels() != 4)
      throw std::runtime_error("scan: '" + file.string() + "' is neither mono nor colour (" +
                               std::to_string(image.channels()) + " channels)");
    if (channel == LaserChannel::Auto) {
      if (off.empty())
        throw std::runtime_error("scan: '" + file.string() +
                                 "' is a colour frame and the sweep has no laser-off frame to "
                                 "tell the laser's colour: give the channel (--channel " +
                                 laserChannelNames() + ", not auto)");
      if (off.size() != image.size() || off.type() != image.type())
        throw std::runtime_error("scan: '" + file.string() + "' differs in size or type from " +
                                 "the laser-off frame " + index.laser_off);
      channel = pickLaserChannel(image, off);
    }
    sweep.channel = toString(channel);
    return laserChannelImage(image, channel);
  };
  cv::Mat off_mono;  // the laser-off frame in the frames' channel
  for (size_t i = 0; i < index.files.size(); ++i) {
    if (i % 20 == 0)
      reportProgress(progress, static_cast<double>(i) / index.files.size(),
                     "reading " + index.files[i]);
    const fs::path file = dir / index.files[i];
    cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    if (image.empty())
      throw std::runtime_error("scan: '" + file.string() + "' is not a readable image");
    const cv::Mat raw = image;
    image = mono(raw, file);
    if (image.cols != camera_width || image.rows != camera_height)
      throw std::runtime_error("scan: '" + file.string() +
                               "' does not match the calibrated camera size");
    if (!off.empty()) {
      if (off.size() != raw.size() || off.type() != raw.type())
        throw std::runtime_error("scan: '" + file.string() + "' differs in size or depth from " +
                                 "the laser-off frame " + index.laser_off);
      if (off_mono.empty()) off_mono = mono(off, dir / index.laser_off);
      if (off_mono.size() != image.size() || off_mono.type() != image.type())
        throw std::runtime_error("scan: '" + file.string() + "' differs in size or depth from " +
                                 "the laser-off frame " + index.laser_off);
      image = subtractLaserOff(image, off_mono, index.exposure, index.laser_off_exposure);
    }
    sweep.frames.push_back({std::move(image), index.voltages[i]});
  }
  return sweep;
}

ScanResult scanFrames(const ScanSweep& sweep, const RigCalibration& calib, const std::string& frame,
                      const StripeOptions& stripe, const Progress& progress) {
  if (!calib.camera) throw std::runtime_error("scan: the calibration has no camera section");
  if (!calib.galvo && !calib.laser)
    throw std::runtime_error("scan: the calibration has neither a galvo nor a laser section");
  if (frame == "base" && !(calib.handeye && calib.handeye->eyeToHand()))
    throw std::runtime_error("scan: a cloud in base needs an eye-to-hand calibration");
  ScanResult r;
  r.channel = sweep.channel;
  reportProgress(progress, 0.0, "extracting and triangulating");
  const auto start = std::chrono::steady_clock::now();
  // A galvo calibration takes each frame's voltage; a fixed laser has one plane for all.
  r.cloud =
      calib.galvo
          ? processScanFrames(sweep.frames, calib.camera->model, calib.galvo->model, stripe)
          : processScanFrames(sweep.frames, calib.camera->model, calib.laser->plane(), stripe);
  if (frame == "base") r.cloud = transformCloud(r.cloud, calib.handeye->X, "base");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.frames = static_cast<int>(sweep.frames.size());
  r.frames_per_second = r.seconds > 0 ? r.frames / r.seconds : 0;
  reportProgress(progress, 1.0, "done");
  return r;
}

ScanResult scanSession(const ScanOptions& o, const Progress& progress) {
  o.check();
  const RigCalibration calib = readCalibration(o.calib);
  if (!calib.camera)
    throw std::runtime_error("scan: '" + o.calib.string() + "' has no camera section");
  if (!calib.galvo && !calib.laser)
    throw std::runtime_error("scan: '" + o.calib.string() +
                             "' has no galvo section (nor a fixed laser's laser section); run "
                             "`stria calibrate galvo` (or `stria calibrate laser`) first");
  if (o.frame == "base" && !calib.handeye)
    throw std::runtime_error(
        "scan: '" + o.calib.string() +
        "' has no hand-eye calibration (handeye section), so the cloud can only be given in "
        "cam; "
        "run `stria calibrate handeye` first");
  if (o.frame == "base" && !calib.handeye->eyeToHand())
    throw std::runtime_error(
        "scan: --frame base needs an eye-to-hand calibration (with the "
        "camera on the flange the base pose depends on the robot pose)");
  const ScanSweep sweep =
      readScanSweep(o.session, o.scan_name, o.channel, calib.camera->model.width,
                    calib.camera->model.height, scaledProgress(progress, 0, 0.5));
  ScanResult r = scanFrames(sweep, calib, o.frame, o.stripe, scaledProgress(progress, 0.5, 1.0));
  writeCloud(o.out, r.cloud);
  reportProgress(progress, 1.0, "done");
  return r;
}

}  // namespace stria::ops
