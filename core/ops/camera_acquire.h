#pragma once
// Streaming frames from a camera: to a folder (`stria camera grab`, the workbench's device
// settings), and the acquisition benchmark (frames from a real camera through Stria's
// acquisition into the stripe extractor, against Aravis's own arv-camera-test on the same
// camera in the same run).
#include <filesystem>
#include <string>
#include <vector>

#include "core/devices/camera.h"
#include "core/geometry/progress.h"

namespace stria::ops {

struct GrabResult {
  int frames = 0;
  uint64_t dropped = 0;  // frames the camera sent that did not arrive complete
  double seconds = 0, fps = 0;
  int width = 0, height = 0;
  std::string pixel_format;
  std::vector<std::filesystem::path> files;  // frame_NNNN.png, in order
};

// Grabs `count` frames and writes OUT/frame_NNNN.png (atomically, on a writer thread so disk
// speed does not limit the frame rate) and OUT/frames.yaml (timestamps, ids, exposure).
// Frames grabbed before a cancel or a device error stay on disk and in frames.yaml.
GrabResult grabToFolder(devices::Camera& camera, int count, const std::filesystem::path& out,
                        const Progress& progress = {});

struct AcquisitionBenchOptions {
  std::string device;  // an Aravis device id, IP or serial
  int width = 1280, height = 1024;
  double frame_rate_hz = 100;  // asked of the camera (AcquisitionFrameRate)
  double seconds = 5;          // per round and side
  int rounds = 3;              // Stria and the reference take turns this many times
  std::string reference_program = "arv-camera-test-0.8";  // empty: skip the reference
};
struct AcquisitionBenchResult {
  double fps = 0;            // frames/s through Stria's acquisition + stripe extraction (median)
  double reference_fps = 0;  // arv-camera-test on the same camera (median; 0 when skipped)
  std::vector<double> fps_samples, reference_fps_samples;  // one per round
  double ratio = 0;                                        // fps / reference_fps
  double requested_fps = 0;
  int frames = 0;        // over all rounds
  uint64_t dropped = 0;  // over all rounds
  double stripe_points_per_frame = 0;
  int width = 0, height = 0;
  std::string reference_command;
};
AcquisitionBenchResult measureAcquisition(const AcquisitionBenchOptions& options);

}  // namespace stria::ops
