#pragma once
// `stria scan`: a session's scan sweep -> organized point cloud file (PLY or PCD).
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/progress.h"
#include "core/io/calibration_file.h"
#include "core/scan/cloud.h"
#include "core/scan/scan_processor.h"
#include "core/stripe/laser_channel.h"
#include "core/stripe/stripe.h"

namespace stria::ops {

struct ScanOptions {
  std::filesystem::path calib;    // with camera and galvo (or a fixed laser's laser) sections
  std::filesystem::path session;  // with scan/NAME/scan.yaml
  std::string scan_name;          // empty: the first sweep in the session
  std::filesystem::path out;      // .ply, .pcd or .xyz
  std::string frame = "cam";      // cam, or base (needs a hand-eye calibration)
  StripeOptions stripe;
  // Colour frames: the channel that carries the laser (auto: picked from the first frame minus
  // the laser-off frame; a sweep without a laser-off frame needs it given). Mono frames as they
  // are.
  LaserChannel channel = LaserChannel::Auto;
  void check() const;
};

struct ScanResult {
  OrganizedCloud cloud;
  int frames = 0;
  double seconds = 0;            // processing, without reading the images
  double frames_per_second = 0;  // of that processing
  std::string channel;           // the frames were read in: mono, red, green, blue or gray
};

// A sweep's frames as the processing takes them: laser-off subtracted, in the laser's channel.
struct ScanSweep {
  std::vector<ScanFrame> frames;
  std::string channel = "mono";
  std::filesystem::path dir;  // the sweep's folder
};

// Reads sweep `scan_name` (empty: the first) of `session`, checking every frame against the
// camera's size. Errors name the file.
ScanSweep readScanSweep(const std::filesystem::path& session, const std::string& scan_name,
                        LaserChannel channel, int camera_width, int camera_height,
                        const Progress& progress = {});

// The operation on data: frames and a calibration in memory -> the cloud, in `frame` (cam, or
// base with an eye-to-hand section). Throws std::runtime_error naming the missing section.
ScanResult scanFrames(const ScanSweep& sweep, const RigCalibration& calib, const std::string& frame,
                      const StripeOptions& stripe, const Progress& progress = {});

// The file adapter behind `stria scan`: reads the calibration and the sweep, writes the cloud.
ScanResult scanSession(const ScanOptions& options, const Progress& progress = {});

}  // namespace stria::ops
