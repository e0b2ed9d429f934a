#pragma once
// `stria demo`: the whole method on the virtual rig, from rendered images only, then an accuracy
// report against the rig's ground truth (this is the one place besides tests that reads it).
#include <cstdint>
#include <filesystem>
#include <optional>

#include "core/camera/camera_model.h"
#include "core/geometry/progress.h"
#include "core/ops/accuracy.h"
#include "core/ops/calibrate_camera.h"
#include "core/sim/rig.h"

namespace stria::ops {

struct DemoOptions {
  sim::Rig rig;
  uint64_t seed = 1;
  int camera_views = 20;
  bool cross_validate = true;  // leave-one-out RMS (20 extra solves)
  int galvo_poses = 4;         // 0 skips the galvo and scan steps
  int galvo_voltages = 11;
  int scan_steps = 400;  // 0 skips the scan
  GalvoModelType galvo_model = GalvoModelType::Paper;
  bool galvo_choose_better = true;  // keep the model with the lower held-out RMS
  std::filesystem::path work_dir;   // session and calibration go here; must be empty or absent
  void check() const;
};

struct CameraAccuracy {
  CameraModel truth, estimated;
  double rms_px = 0;
  double loo_rms_px = 0;
  double fx_error_pct = 0, fy_error_pct = 0;  // (estimated - true) / true * 100
  double cx_error_px = 0, cy_error_px = 0;
  // Pixel displacement between the estimated and the true model over the image (max over a grid
  // of points at the true working distance): what a wrong model costs in practice.
  double max_model_difference_px = 0;
  int views_used = 0;
};

struct GalvoAccuracy {
  std::string model, other_model;
  int voltages = 0;
  double rms_mm = 0, holdout_rms_mm = 0, other_rms_mm = 0, other_holdout_rms_mm = 0;
  PlaneErrors calibrated, between;  // at the calibrated voltages and midway between them
  double seconds = 0;
};

struct ScanAccuracy {
  int frames = 0;
  size_t points = 0, valid_points = 0;
  double frames_per_second = 0;
  SurfaceErrors table;  // the rig's table, a flat plate across the field
  std::filesystem::path cloud_file;
};

struct DemoResult {
  std::filesystem::path session_dir;
  std::filesystem::path calibration_file;
  CameraAccuracy camera;
  std::optional<GalvoAccuracy> galvo;
  std::optional<ScanAccuracy> scan;
  double simulate_seconds = 0, calibrate_seconds = 0;
};

DemoResult runDemo(const DemoOptions& options, const Progress& progress = {});

}  // namespace stria::ops
